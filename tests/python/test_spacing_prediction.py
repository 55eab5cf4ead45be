"""examples/spacing_prediction.py: wave speeds, the spacing period L(1 + v/c) and the good/bad
windows on a synthetic line whose numbers are known by hand (c = 100 m/s, v = 50 m/s, L = 40 m:
Lambda = 60 m), a fixed-period fit that recovers a known cosine, and clear refusals of bad
input."""

from __future__ import annotations

import importlib.util
import math
import subprocess
import sys

import pytest

from conftest import ROOT

SCRIPT = ROOT / "examples" / "spacing_prediction.py"
_spec = importlib.util.spec_from_file_location("spacing_prediction", SCRIPT)
sp = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sp)

# Contact wire and messenger 10 kN on 1 kg/m: c = 100 m/s; massless droppers so the coupled wave
# is 100 m/s too; 40 m spans, droppers 8 m apart.
SYNTHETIC = """
name = "synthetic"
[wires.contact]
mass_per_length = 1.0
tension = 10000.0
[wires.messenger]
mass_per_length = 1.0
tension = {messenger_tension}
[droppers.d]
axial_stiffness = 2.0e5
mass_per_length = 0.0
clamp_mass_contact = 0.0
clamp_mass_messenger = 0.0
[span_types.s]
length = 40.0
dropper = "d"
dropper_x = [4.0, 12.0, 20.0, 28.0, 36.0]
[[spans]]
type = "s"
count = 10
[supports]
encumbrance = 1.2
"""


def line_file(tmp_path, text=None, messenger_tension=10000.0):
    path = tmp_path / "line.toml"
    path.write_text(text if text is not None else
                    SYNTHETIC.format(messenger_tension=messenger_tension))
    return path


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)],
                          capture_output=True, text=True)


def test_wave_speed_of_each_wire_is_sqrt_tension_over_mass():
    line = sp.load_line(ROOT / "examples" / "lines" / "chengdu-chongqing.toml")
    c = sp.wave_speeds(line)
    assert abs(c["contact"] - math.sqrt(30000.0 / 1.35)) <= 1e-12 * c["contact"]
    assert abs(c["messenger"] - math.sqrt(21000.0 / 1.068)) <= 1e-12 * c["messenger"]
    # A tension override changes only that wire.
    c23 = sp.wave_speeds(line, {"messenger": 23000.0})
    assert abs(c23["messenger"] - math.sqrt(23000.0 / 1.068)) <= 1e-12 * c23["messenger"]
    assert c23["contact"] == c["contact"]


def test_coupled_wave_speed_includes_the_dropper_mass():
    line = sp.load_line(ROOT / "examples" / "lines" / "en50318.toml")
    # 9 droppers per 55 m, each 0.165 + 0.195 kg clamps + 0.117 kg/m x 1.2 m encumbrance.
    rho_d = 9 * (0.165 + 0.195 + 0.117 * 1.2) / 55.0
    assert abs(line["dropper_mass_per_length"] - rho_d) < 1e-12
    expected = math.sqrt(38000.0 / (1.35 + 1.08 + rho_d))
    assert abs(sp.wave_speeds(line)["coupled"] - expected) <= 1e-12 * expected


def test_period_of_synthetic_line_is_hand_computed(tmp_path):
    line = sp.load_line(line_file(tmp_path))
    c = sp.wave_speeds(line)
    assert c == pytest.approx({"contact": 100.0, "messenger": 100.0, "coupled": 100.0}, rel=1e-12)
    # v = 180 km/h = 50 m/s, beta = 0.5: Lambda = 40 m x 1.5 = 60 m, dropper 8 m x 1.5 = 12 m.
    assert sp.spacing_period(40.0, 50.0, c["messenger"]) == pytest.approx(60.0, rel=1e-12)
    out = run(line_file(tmp_path), "--speed-kmh", 180)
    assert out.returncode == 0, out.stderr
    assert ("predicted period in the spacing: Lambda_1 = 60.00 m (span harmonic k = 1), "
            "30.00 m (k = 2), 12.00 m (dropper harmonic)") in out.stdout
    # Doppler factors and wavelengths behind/ahead at f1 = v/L = 1.25 Hz: (c -/+ v)/f1 = 40/120 m.
    assert "| contact | 100.00 | 0.5000 | 2.000 | 0.6667 | 40.00 | 120.00 | 60.00 | 30.00 | 12.00 |" \
        in out.stdout


def test_support_springs_reflect_as_a_point_spring_on_a_string():
    line = sp.load_line(ROOT / "examples" / "lines" / "chengdu-chongqing.toml")
    # Steady arm: 2 x 30 kN x 0.6 m / 50 m = 720 N over 1.2 m = 600 N/m (the line file's comment).
    assert line["support_springs"]["contact"] == pytest.approx(600.0, rel=1e-12)
    assert line["support_springs"]["messenger"] == 5.0e5
    out = run(ROOT / "examples" / "lines" / "chengdu-chongqing.toml", "--speed-kmh", 378)
    assert out.returncode == 0, out.stderr
    two_wz = 2 * 2 * math.pi * 2.1 * math.sqrt(30000 * 1.35)
    assert f"contact: k = 600 N/m, 2 w Z = {two_wz:.0f} N/m, |r| = " \
           f"{600 / math.hypot(600, two_wz):.4f}" in out.stdout


def test_messenger_tension_moves_the_period(tmp_path):
    # Messenger 40 kN on 1 kg/m: c = 200 m/s, beta = 0.25, Lambda = 50 m.
    out = run(line_file(tmp_path), "--speed-kmh", 180, "--tension", 40000)
    assert out.returncode == 0, out.stderr
    assert "Lambda_1 = 50.00 m" in out.stdout
    out = run(line_file(tmp_path), "--speed-kmh", 180, "--tension", 40000, "--wire", "contact")
    assert "Lambda_1 = 60.00 m" in out.stdout


def test_windows_sit_at_the_anchor_and_half_a_period_later():
    got = sp.windows(100.0, 60.0, 90.0, 230.0)
    assert [(k, c) for k, c, _, _ in got] == [("good", 100.0), ("bad", 130.0), ("good", 160.0),
                                              ("bad", 190.0), ("good", 220.0)]
    # Quarter-period windows, clipped to the range.
    assert got[0][2:] == (92.5, 107.5)
    assert got[-1][2:] == (212.5, 227.5)
    assert sp.classify(130.0, 100.0, 60.0)[0] == "bad"
    assert sp.classify(145.0, 100.0, 60.0)[0] == ""


def test_anchor_taken_at_another_tension_keeps_its_phase(tmp_path):
    # Anchor 100 m measured at 10 kN (Lambda 60 m, phase 100/60 mod 1 = 2/3); at 40 kN
    # (Lambda 50 m) the good centre at the same phase is 100/60 x 50 = 83.33 m, next 133.33 m.
    out = run(line_file(tmp_path), "--speed-kmh", 180, "--tension", 40000, "--anchor-good", 100,
              "--anchor-tension", 10000, "--from", 120, "--to", 140)
    assert out.returncode == 0, out.stderr
    assert "good centre  133.33 m" in out.stdout


def test_fit_recovers_a_known_cosine():
    d = [190.0 + 5.0 * i for i in range(9)]
    sigma = [60.0 + 20.0 * math.cos(2 * math.pi * (x - 215.0) / 60.0) for x in d]
    mean, amp, d_max, rms = sp.fit_fixed_period(d, sigma, 60.0)
    assert mean == pytest.approx(60.0, abs=1e-9)
    assert amp == pytest.approx(20.0, abs=1e-9)
    assert d_max == pytest.approx(215.0, abs=1e-9)
    assert rms < 1e-9


def test_cases_table_and_fit_over_tensions(tmp_path):
    line = line_file(tmp_path)
    rows = ["case,status,train.pantograph_spacing_m,line.wires.messenger.tension,"
            "leading.std_N,trailing.std_N,error"]
    i = 0
    for tension, lam in ((10000.0, 60.0), (40000.0, 50.0)):
        for k in range(9):
            d = 190.0 + 5.0 * k
            # Maximum at the phase 0.5 of each tension's own period: 210 m and 225 m.
            s = 60.0 + 20.0 * math.cos(2 * math.pi * (d / lam - 0.5))
            rows.append(f"case-{i:03d},done,{d:g},{tension:g},40.0,{s:.9f},")
            i += 1
    cases = tmp_path / "cases.csv"
    cases.write_text("\n".join(rows) + "\n")
    out = run(line, "--speed-kmh", 180, "--cases", cases, "--tension", 10000, "--fit",
              "--anchor-good", 180)
    assert out.returncode == 0, out.stderr
    assert "| 210 | 4.2000 | 0.500 | bad | 80.0 | 40.0 |" in out.stdout
    assert "| 10000 | 100.00 | 60.00 | 210.0 | 210.0-210.0 | 0.500 | 20.0 | 0.0 | 210.0 |" in out.stdout
    assert "| 40000 | 200.00 | 50.00 | 225.0 | 225.0-225.0 | 0.500 | 20.0 | 0.0 | 175.0 |" in out.stdout
    # Without --tension the two tensions cannot be put in one column.
    out = run(line, "--speed-kmh", 180, "--cases", cases)
    assert out.returncode != 0
    assert "choose one with --tension" in out.stderr


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("tension = 10000.0\n[wires.messenger]", "[wires.messenger]"),
     "wires.contact.tension: missing or not a number"),
    (lambda t: t.replace("mass_per_length = 1.0\ntension = 10000.0", "mass_per_length = -1.0\n"
                         "tension = 10000.0", 1), "wires.contact.mass_per_length = -1.0: must be positive"),
    (lambda t: t.replace('type = "s"', 'type = "t"'), "spans[0].type = 't' is not a [span_types] entry"),
    (lambda t: t.replace("[4.0, 12.0, 20.0, 28.0, 36.0]", "[4.0, 12.0, 44.0]"),
     "dropper_x must increase strictly inside the span"),
    (lambda t: t + '[span_types.u]\nlength = 55.0\ndropper = "d"\ndropper_x = [5.0, 50.0]\n'
                   '[[spans]]\ntype = "u"\ncount = 1\n', "spans of different lengths"),
    (lambda t: t.replace("[wires.contact]", "[wires.contact"), "not valid TOML"),
])
def test_malformed_line_is_refused_with_a_clear_message(tmp_path, edit, message):
    path = line_file(tmp_path, edit(SYNTHETIC.format(messenger_tension=10000.0)))
    out = run(path, "--speed-kmh", 180)
    assert out.returncode != 0
    assert message in out.stderr
    assert "Traceback" not in out.stderr


def test_speed_at_or_above_the_wave_speed_is_refused(tmp_path):
    out = run(line_file(tmp_path), "--speed-kmh", 360)  # 100 m/s = c
    assert out.returncode != 0
    assert "the theory needs 0 < v < c" in out.stderr
