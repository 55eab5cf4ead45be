"""The fmi-export self-test FMU AllTypes (Int32, Boolean, String variables, calculated parameters,
termination requests) through fmpy: validate and simulate with start values of every type."""

from pathlib import Path

import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

SELFTEST = Path(__file__).resolve().parents[2] / "target" / "fmu-selftest"


@pytest.mark.parametrize("version", [2, 3])
def test_selftest_validates_and_simulates_every_type(version):
    path = SELFTEST / f"fmi{version}" / "AllTypes.fmu"
    assert path.is_file(), f"{path} missing: run `cargo xtask fmus`"
    assert validate_fmu(str(path)) == []
    result = simulate_fmu(
        str(path),
        start_values={"label": "hello", "limit": 50, "enabled": True, "offset": 2, "u": 1.0, "gain": 3.0},
        output=["integral", "steps", "limit_reached"],
    )
    # Terminates at steps == limit: 50 steps of 0.01 s, integral of 3*1 + 2 over 0.5 s.
    assert result["time"][-1] == pytest.approx(0.5)
    assert result["steps"][-1] == 50
    assert bool(result["limit_reached"][-1])
    assert result["integral"][-1] == pytest.approx(2.5, rel=1e-12)
