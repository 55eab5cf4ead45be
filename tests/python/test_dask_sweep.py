"""examples/dask_sweep.py runs a study on a Dask cluster (here a LocalCluster of two worker
processes) and writes the same cases.csv as `contactline sweep` on the same study.

The study is the 2 x 2 test study of host/tests/sweep.rs: two lumped pantographs 20 or 30 m
apart on the EN 50318 data shortened to 4 spans, messenger tension 14 or 16 kN, 1.15 s at
320 km/h. The CSVs must be identical (same cases, same binary: the runs are deterministic), and
the Dask run must also resume: a second call with --resume runs nothing and keeps the file.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import FMU_DIR, ROOT

STUDY = """title = "dask test"
scenario = "base.toml"

[[axis]]
parameter = "train.pantograph_spacing_m"
values = [20.0, 30.0]

[[axis]]
parameter = "line.wires.messenger.tension"
values = [14000.0, 16000.0]
display_unit = "kN"
display_factor = 0.001
"""


def write_study(dir: Path) -> Path:
    three = (ROOT / "examples" / "lines" / "short-3span.toml").read_text()
    four = three.replace("count = 3", "count = 4", 1).replace("last_support = 3", "last_support = 4", 1)
    assert four != three, "short-3span.toml changed its layout"
    (dir / "line-4.toml").write_text(four)
    catenary = FMU_DIR / "fmi3" / "Catenary.fmu"
    pantograph = FMU_DIR / "fmi3" / "PantographLumped.fmu"
    for fmu in (catenary, pantograph):
        if not fmu.is_file():
            pytest.fail(f"{fmu} is missing: run `cargo xtask fmus` first")
    (dir / "base.toml").write_text(
        f"""title = "dask test: two pantographs on 4 spans"
[simulation]
speed_kmh = 320.0
stop_time_s = 1.15
step_s = 0.0005
[catenary]
fmu = "{catenary}"
[catenary.parameters]
line = "line-4.toml"
[[pantograph]]
name = "leading"
fmu = "{pantograph}"
[[pantograph]]
name = "trailing"
fmu = "{pantograph}"
[train]
pantograph_spacing_m = 20.0
[analysis]
start_m = 40.0
end_m = 100.0
[output]
dir = "unused"
"""
    )
    study = dir / "study.toml"
    study.write_text(STUDY)
    return study


def test_dask_sweep_writes_the_same_cases_csv_as_contactline_sweep(tmp_path, host_binary):
    study = write_study(tmp_path)
    native = tmp_path / "native"
    run = subprocess.run(
        [str(host_binary), "sweep", str(study), "--out", str(native), "--jobs", "2", "--quiet"],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr

    dask_out = tmp_path / "dask"
    script = [sys.executable, str(ROOT / "examples" / "dask_sweep.py"), str(study), "--out", str(dask_out)]
    script += ["--workers", "2", "--contactline", str(host_binary)]
    run = subprocess.run(script, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "4 cases, 0 already done, 4 to run" in run.stdout

    expected = (native / "cases.csv").read_text()
    assert expected.count("\n") == 5 and ",done," in expected
    assert (dask_out / "cases.csv").read_text() == expected
    for plot in ("heatmap_actual_min.svg", "heatmap_stat_min.svg"):
        assert (dask_out / plot).is_file()

    # Resuming a finished Dask sweep runs nothing and writes the same file.
    run = subprocess.run(script + ["--resume"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "4 cases, 4 already done, 0 to run" in run.stdout
    assert (dask_out / "cases.csv").read_text() == expected

    # A folder of this study is refused without --resume, before any task runs.
    run = subprocess.run(script, capture_output=True, text=True)
    assert run.returncode == 2
    assert "--resume" in run.stderr
