"""examples/compare_runs.py: the table of two runs' statistics, pantograph by pantograph, with
the differences computed from the two stats.json files (values chosen so every difference is
known exactly), and a clear refusal of files that are not contactline statistics."""

from __future__ import annotations

import json
import subprocess
import sys

from conftest import ROOT

SCRIPT = ROOT / "examples" / "compare_runs.py"


def stats(path, model, trailing_max):
    pantographs = [
        {"name": "leading", "mean_N": 190.0, "std_N": 40.0, "max_N": 300.0, "min_N": 80.0},
        {"name": "trailing", "mean_N": 190.0, "std_N": 80.0, "max_N": trailing_max, "min_N": -10.0},
    ]
    path.write_text(json.dumps({"catenary_model": model, "pantographs": pantographs}))
    return path


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)],
                          capture_output=True, text=True)


def test_the_table_gives_each_pantographs_values_and_their_differences(tmp_path):
    a = stats(tmp_path / "a.json", "linearised", 500.0)
    b = stats(tmp_path / "b.json", "nonlinear", 400.0)
    out = run(a, b)
    assert out.returncode == 0, out.stderr
    rows = [line for line in out.stdout.splitlines() if line.startswith("| trailing | max")]
    assert rows == ["| trailing | max (N) | 500.00 | 400.00 | +100.00 | +25.0 % |"]
    assert "| linearised | nonlinear |" in out.stdout
    assert "| leading | Fm (N) | 190.00 | 190.00 | +0.00 | +0.0 % |" in out.stdout


def test_a_file_without_pantographs_is_refused_with_its_name(tmp_path):
    a = stats(tmp_path / "a.json", "linearised", 500.0)
    bad = tmp_path / "bad.json"
    bad.write_text("{}")
    out = run(a, bad)
    assert out.returncode != 0
    assert "bad.json" in out.stderr and "pantographs" in out.stderr
