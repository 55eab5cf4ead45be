"""examples/compare_force_windows.py: the rms difference of two runs' 0-20 Hz contact force
window by window (a constant offset of 3 N between two otherwise equal slow forces gives 3.0 N
in every window, the filter passing it unchanged), and a clear refusal of an unknown
pantograph and of runs whose samples differ."""

from __future__ import annotations

import subprocess
import sys

import numpy as np

from conftest import ROOT

SCRIPT = ROOT / "examples" / "compare_force_windows.py"


def timeseries(path, offset_n, speed=100.0, samples=2000):
    t = np.arange(samples) * 5e-4
    x = speed * t
    force = 150.0 + 30.0 * np.sin(2 * np.pi * 2.0 * t) + offset_n
    with open(path, "w", encoding="utf-8") as f:
        f.write("time_s,trailing.contact_force_N,trailing.x_m\n")
        for row in zip(t, force, x):
            f.write(",".join(f"{v:.9g}" for v in row) + "\n")
    return path


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)],
                          capture_output=True, text=True)


def test_a_constant_offset_is_its_own_rms_difference_in_every_window(tmp_path):
    a = timeseries(tmp_path / "a.csv", 3.0)
    b = timeseries(tmp_path / "b.csv", 0.0)
    out = run(a, b, "--pantograph", "trailing", "--window", "25")
    assert out.returncode == 0, out.stderr
    rows = [line for line in out.stdout.splitlines() if line.startswith("| ") and "–" in line]
    assert len(rows) == 4  # 0-100 m in 25 m windows
    for row in rows:
        assert row.split("|")[2].strip() == "3.0", row


def test_an_unknown_pantograph_is_refused_with_the_ones_there_are(tmp_path):
    a = timeseries(tmp_path / "a.csv", 0.0)
    out = run(a, a, "--pantograph", "leading")
    assert out.returncode != 0
    assert "'leading'" in out.stderr and "trailing" in out.stderr


def test_runs_with_different_samples_are_refused(tmp_path):
    a = timeseries(tmp_path / "a.csv", 0.0)
    b = timeseries(tmp_path / "b.csv", 0.0, speed=90.0)
    out = run(a, b, "--pantograph", "trailing")
    assert out.returncode != 0
    assert "samples" in out.stderr
