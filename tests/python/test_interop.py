"""Interoperability: the same Catenary + PantographLumped system co-simulated by third-party
hosts agrees with the Rust host `contactline run` (issue 5, item 8).

* fmpy alone (examples/fmpy_cosim.py, FMI 2.0 and 3.0 FMUs) against the host (FMI 3.0), both with
  the host's default Gauss-Seidel master: Fm, sigma (0-20, 0-2, 0-5, 5-20 Hz), max and min
  within 0.5 %;
* Ecos (examples/ecospy_cosim.py, FMI 2.0 and 3.0) and OSP libcosim
  (examples/libcosimpy_cosim.py, FMI 2.0) against the host with `--master jacobi` (their
  fixed-step masters are Jacobi-type), same tolerance;
* the Python statistics code (examples/cosim_common.py) against signals with known answers,
  so the comparison is made with an independent, checked implementation.

The catenary is slow, so the tests use a short case: the EN 50318 line shortened to 3 spans
(examples/lines/short-3span.toml), 320 km/h, 0.5 ms steps, the central span 55-110 m analysed
(1.3 s simulated) for Gauss-Seidel and 10-50 m (0.6 s) for the Jacobi comparisons.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import FMU_DIR, ROOT

sys.path.insert(0, str(ROOT / "examples"))
import cosim_common  # noqa: E402
import fmpy_cosim  # noqa: E402

SHORT_LINE = ROOT / "examples" / "lines" / "short-3span.toml"
SPEED_KMH = 320.0
STEP_S = 5e-4
GAUSS_SEIDEL_CASE = {"stop_time": 1.3, "window": (55.0, 110.0)}
JACOBI_CASE = {"stop_time": 0.6, "window": (10.0, 50.0)}
TOLERANCE_PCT = 0.5


def fmu(version: int, model: str) -> Path:
    path = FMU_DIR / f"fmi{version}" / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo xtask fmus` first")
    return path


# --------------------------------------------------------------------------------------------
# The Rust host on the same case
# --------------------------------------------------------------------------------------------


def run_host(binary: Path, out: Path, master: str, case: dict, fmi_version: int) -> dict:
    """Runs `contactline run` on the short case and returns its stats.json."""
    start, end = case["window"]
    scenario = out / "scenario.toml"
    out.mkdir(parents=True, exist_ok=True)
    scenario.write_text(
        f"""title = "interoperability test: short 3-span line"
[simulation]
speed_kmh = {SPEED_KMH}
stop_time_s = {case["stop_time"]}
step_s = {STEP_S}
master = "{master}"
# the third-party masters hand over the newest output sample
hold = "sample"
[catenary]
fmu = "{fmu(fmi_version, "Catenary")}"
[catenary.parameters]
line = "{SHORT_LINE}"
[[pantograph]]
name = "leading"
fmu = "{fmu(fmi_version, "PantographLumped")}"
[analysis]
start_m = {start}
end_m = {end}
filter = "butterworth"
[output]
dir = "{out / "results"}"
"""
    )
    done = subprocess.run([str(binary), "run", str(scenario), "--quiet"], capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(
            f"the host could not run the short case (exit {done.returncode}):\n{done.stderr[-3000:]}\n"
            f"scenario:\n{scenario.read_text()}"
        )
    stats = json.loads((out / "results" / "stats.json").read_text())
    assert stats["master"] == master
    assert math.isclose(stats["simulated_time_s"], case["stop_time"], rel_tol=1e-9)
    return stats


@pytest.fixture(scope="session")
def host_gauss_seidel(host_binary, tmp_path_factory) -> dict:
    return run_host(host_binary, tmp_path_factory.mktemp("host-gs"), "gauss-seidel", GAUSS_SEIDEL_CASE, 3)


@pytest.fixture(scope="session")
def host_jacobi(host_binary, tmp_path_factory) -> dict:
    return run_host(host_binary, tmp_path_factory.mktemp("host-jacobi"), "jacobi", JACOBI_CASE, 3)


def assert_agree(ours: dict, host: dict, label: str) -> None:
    """Every compared statistic within TOLERANCE_PCT of the host's; prints the table."""
    rows = cosim_common.compare(ours, host)
    print(f"\n{label} vs host:")
    for key, value, reference, percent in rows:
        print(f"  {key:<11} {value:12.6f} {reference:12.6f} {percent:+.2e} %")
    # The case must be a real dynamic test, not a flat line that agrees trivially.
    assert host["std_N"] > 5.0 and host["max_N"] - host["min_N"] > 30.0, host
    worst = max(rows, key=lambda r: abs(r[3]))
    assert abs(worst[3]) <= TOLERANCE_PCT, f"{label}: {worst[0]} differs by {worst[3]:.3f} % from the host"
    assert ours["loss_of_contact_pct"] == pytest.approx(host["loss_of_contact_pct"], abs=0.1)
    if host.get("max_support_uplift_mm") is not None:
        assert ours["max_support_uplift_mm"] == pytest.approx(host["max_support_uplift_mm"], rel=5e-3)


# --------------------------------------------------------------------------------------------
# fmpy
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("version", [2, 3])
def test_fmpy_alone_matches_the_host_gauss_seidel(version, host_gauss_seidel):
    settings = fmpy_cosim.Settings(
        catenary=fmu(version, "Catenary"),
        pantograph=fmu(version, "PantographLumped"),
        line=str(SHORT_LINE),
        speed_kmh=SPEED_KMH,
        stop_time=GAUSS_SEIDEL_CASE["stop_time"],
        step=STEP_S,
        master="gauss-seidel",
        progress=False,
    )
    record = fmpy_cosim.run(settings)
    assert len(record.time) == round(GAUSS_SEIDEL_CASE["stop_time"] / STEP_S) + 1
    assert record.contact_force[0] == pytest.approx(169.0, abs=1e-6), "both FMUs start in static equilibrium"
    stats = cosim_common.contact_statistics(
        record.contact_force,
        record.position,
        1.0 / STEP_S,
        *GAUSS_SEIDEL_CASE["window"],
        "butterworth",
        record.support_uplift,
        record.support_x,
    )
    simulated = record.time[-1]
    print(f"fmpy (FMI {version}.0): {simulated:.2f} s simulated in {record.wall_time_s:.1f} s")
    assert_agree(stats, host_gauss_seidel["pantographs"][0], f"fmpy Gauss-Seidel (FMI {version}.0)")


# --------------------------------------------------------------------------------------------
# Ecos and libcosim (subprocesses: a crash in a third-party library must not take pytest down)
# --------------------------------------------------------------------------------------------


def run_script(script: str, out: Path, extra: list[str]) -> dict:
    start, end = JACOBI_CASE["window"]
    command = [
        sys.executable,
        str(ROOT / "examples" / script),
        "--line",
        str(SHORT_LINE),
        "--speed",
        str(SPEED_KMH),
        "--stop-time",
        str(JACOBI_CASE["stop_time"]),
        "--step",
        str(STEP_S),
        "--analysis-start",
        str(start),
        "--analysis-end",
        str(end),
        "--out",
        str(out),
        "--quiet",
        *extra,
    ]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.fail(f"{script} failed (exit {done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}")
    stats = json.loads((out / "stats.json").read_text())
    print(f"{script} {' '.join(extra)}: {stats['simulated_time_s']:.2f} s simulated in {stats['wall_time_s']:.1f} s")
    return stats


@pytest.mark.parametrize("version", [2, 3])
def test_ecospy_matches_the_host_jacobi(version, host_jacobi, tmp_path):
    stats = run_script("ecospy_cosim.py", tmp_path, ["--fmi-version", str(version)])
    assert stats["simulated_time_s"] == pytest.approx(JACOBI_CASE["stop_time"], abs=1e-9)
    assert_agree(stats["pantographs"][0], host_jacobi["pantographs"][0], f"ecospy (FMI {version}.0)")


def test_libcosimpy_matches_the_host_jacobi(host_jacobi, tmp_path):
    stats = run_script("libcosimpy_cosim.py", tmp_path, [])
    assert stats["simulated_time_s"] == pytest.approx(JACOBI_CASE["stop_time"], abs=1e-9)
    assert_agree(stats["pantographs"][0], host_jacobi["pantographs"][0], "libcosimpy (FMI 2.0)")


def test_libcosimpy_script_refuses_fmi3_instead_of_crashing(tmp_path):
    command = [
        sys.executable,
        str(ROOT / "examples" / "libcosimpy_cosim.py"),
        "--catenary",
        str(fmu(3, "Catenary")),
        "--stop-time",
        "0.001",
        "--quiet",
    ]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 1
    assert "only loads FMI 1.0/2.0" in done.stderr


# --------------------------------------------------------------------------------------------
# The Python statistics against known answers
# --------------------------------------------------------------------------------------------


def zero_phase_gain(f: float, corner: float, fs: float, high_pass: bool = False) -> float:
    """Amplitude gain of a 4th-order Butterworth applied forward and backward: |H|^2 =
    1 / (1 + r^8) with the bilinear-transform ratio r = tan(pi f/fs) / tan(pi fc/fs)."""
    r = math.tan(math.pi * f / fs) / math.tan(math.pi * corner / fs)
    return 1.0 / (1.0 + (1.0 / r if high_pass else r) ** 8)


def test_python_statistics_on_signals_with_known_answers():
    fs = 2000.0
    t = np.arange(0.0, 6.0, 1.0 / fs)
    x = 90.0 * t  # positions along the line, m
    slow, fast, mean = 30.0, 20.0, 150.0
    force = mean + slow * np.sin(2 * np.pi * 1.0 * t) + fast * np.sin(2 * np.pi * 10.0 * t)
    stats = cosim_common.contact_statistics(force, x, fs, 90.0, 450.0)  # 1 s .. 5 s: whole periods
    root2 = math.sqrt(2.0)
    assert stats["mean_N"] == pytest.approx(mean, abs=1e-3)
    slow_0_20 = slow * zero_phase_gain(1.0, 20.0, fs)
    fast_0_20 = fast * zero_phase_gain(10.0, 20.0, fs)
    assert stats["std_N"] == pytest.approx(math.hypot(slow_0_20, fast_0_20) / root2, rel=1e-4)
    # 1 Hz passes the low-pass bands (0.4 % down at 2 Hz), 10 Hz is ~1e-6 (0-2) / 4e-3 (0-5) left.
    assert stats["std_0_2_N"] == pytest.approx(slow * zero_phase_gain(1.0, 2.0, fs) / root2, rel=1e-4)
    assert stats["std_0_5_N"] == pytest.approx(slow * zero_phase_gain(1.0, 5.0, fs) / root2, rel=1e-4)
    # 10 Hz through the 5 Hz high-pass and the 20 Hz low-pass; the 1 Hz tone is gone (4e-6).
    band = zero_phase_gain(10.0, 5.0, fs, high_pass=True) * zero_phase_gain(10.0, 20.0, fs)
    assert stats["std_5_20_N"] == pytest.approx(fast * band / root2, rel=1e-4)
    assert stats["stat_max_N"] == pytest.approx(stats["mean_N"] + 3 * stats["std_N"])
    assert stats["max_N"] == pytest.approx(np.max(force[(x >= 90) & (x < 450)]), abs=0.5)
    assert stats["loss_of_contact_pct"] == 0.0
    # A 40 Hz tone is one octave above the corner: the 8th-order zero-phase roll-off leaves 1/258.
    tone = cosim_common.contact_statistics(100.0 + 10.0 * np.sin(2 * np.pi * 40.0 * t), x, fs, 90.0, 450.0)
    assert tone["std_N"] == pytest.approx(10.0 * zero_phase_gain(40.0, 20.0, fs) / root2, rel=1e-3)
    # Loss of contact counts unfiltered samples with F <= 0: a sine of amplitude 2 Fm dips below
    # zero for 1/3 of each period (sin < -1/2).
    dipping = cosim_common.contact_statistics(50.0 + 100.0 * np.sin(2 * np.pi * 1.0 * t), x, fs, 90.0, 450.0)
    assert dipping["loss_of_contact_pct"] == pytest.approx(100.0 / 3.0, abs=0.1)
    with pytest.raises(ValueError, match="did not cover"):
        cosim_common.contact_statistics(force, x, fs, 90.0, 1000.0)
