"""Shared fixtures: the packaged FMUs under <workspace>/target/fmu (built by `cargo xtask fmus`)."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"


def packaged_fmus():
    """Every (model, fmi_version, path) packaged by `cargo xtask fmus`."""
    found = sorted(FMU_DIR.glob("fmi[23]/*.fmu"))
    return [(p.stem, int(p.parent.name[-1]), p) for p in found]


@pytest.fixture(scope="session")
def fmu_dir():
    if not packaged_fmus():
        pytest.fail(f"no FMUs under {FMU_DIR}: run `cargo xtask fmus` first")
    return FMU_DIR
