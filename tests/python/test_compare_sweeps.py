"""examples/compare_sweeps.py: two sweeps' cases.csv compared case by case for one pantograph
(values chosen so every difference and the verdict agreement are known exactly), unfinished
cases left out, and a clear refusal of grids that do not match."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT

SCRIPT = ROOT / "examples" / "compare_sweeps.py"
HEADER = ("case,status,train.pantograph_spacing_m,line.wires.messenger.tension,"
          "trailing.mean_N,trailing.stat_min_N,trailing.max_N,trailing.min_N,"
          "trailing.minima_positive,error")


def cases_csv(path, rows):
    path.write_text("\n".join([HEADER, *rows]) + "\n")
    return path


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)],
                          capture_output=True, text=True)


def test_cases_finished_in_both_are_compared_and_summarised(tmp_path):
    screen = cases_csv(tmp_path / "a.csv", [
        "case-000,done,190,21000,189,-10.0,450.0,-5.0,false,",
        "case-001,done,190,23000,189,20.0,400.0,10.0,true,",
        "case-002,done,195,21000,189,-30.0,500.0,-8.0,false,",
    ])
    reference = cases_csv(tmp_path / "b.csv", [
        "case-000,done,190,21000,189,15.0,350.0,5.0,true,",
        "case-001,done,190,23000,189,30.0,380.0,12.0,true,",
        "case-002,pending,195,21000,,,,,,",
    ])
    out = run(screen, reference, "--labels", "lin", "nl")
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].startswith("| case | train.pantograph_spacing_m | line.wires.messenger.tension |"
                               " lin Fm−3σ | nl Fm−3σ |")
    assert "| case-000 | 190 | 21000 | -10.0 | 15.0 | -5.0 | 5.0 | 450.0 | 350.0 "\
           "| **no** | yes | **no** |" in lines
    assert not any(line.startswith("| case-002") for line in lines)
    assert ("2 cases finished in both (of 3 in nl); the trailing pantograph's minima_positive "
            "verdicts agree in 1 of 2.") in lines
    assert ("lin Fm−3σ minus nl Fm−3σ: -25.0 to -10.0 N (mean -17.5 N), higher in 0 and lower "
            "in 2 of 2 cases.") in lines
    assert ("lin min minus nl min: -10.0 to -2.0 N (mean -6.0 N), higher in 0 and lower in 2 "
            "of 2 cases.") in lines
    assert ("lin max minus nl max: +20.0 to +100.0 N (mean +60.0 N), higher in 2 and lower in 0 "
            "of 2 cases.") in lines


def test_a_case_with_other_parameter_values_is_refused(tmp_path):
    a = cases_csv(tmp_path / "a.csv", ["case-000,done,190,21000,189,-10.0,450.0,-5.0,false,"])
    b = cases_csv(tmp_path / "b.csv", ["case-000,done,195,21000,189,15.0,350.0,5.0,true,"])
    out = run(a, b)
    assert out.returncode != 0
    assert "case-000: train.pantograph_spacing_m is 190" in out.stderr


def test_an_unknown_pantograph_is_refused_with_the_names_there_are(tmp_path):
    a = cases_csv(tmp_path / "a.csv", ["case-000,done,190,21000,189,-10.0,450.0,-5.0,false,"])
    out = run(a, a, "--pantograph", "rear")
    assert out.returncode != 0
    assert "no pantograph 'rear'" in out.stderr and "trailing" in out.stderr


def test_a_verdict_column_a_sweep_does_not_have_is_refused_and_en50367_is_always_there(tmp_path):
    # A study without the seed's comparison writes our EN 50367 verdict and not the seed's.
    plain_header = HEADER.replace("trailing.minima_positive", "trailing.en50367_pass")
    plain = tmp_path / "plain.csv"
    plain.write_text(plain_header + "\ncase-000,done,190,21000,189,-10.0,450.0,-5.0,false,\n")
    out = run(plain, plain)
    assert out.returncode != 0
    assert "no column 'trailing.minima_positive' (its verdicts: en50367_pass;" in out.stderr
    out = run(plain, plain, "--verdict", "en50367_pass")
    assert out.returncode == 0, out.stderr
    assert "en50367_pass verdicts agree in 1 of 1." in out.stdout
