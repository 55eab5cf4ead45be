#!/usr/bin/env python3
"""Where a trailing pantograph's spacing should be good or bad, from the line data and the speed
(the derivation is docs/spacing-theory.md).

The trailing pantograph's span-passing force at the harmonic k v/L and the wave the leading
pantograph left at the same frequency meet with a phase difference
2 pi k d / Lambda + psi_k, Lambda = L (1 + v/c): a pattern in the spacing d of period Lambda / k
(and a(1 + v/c) for the dropper-passing harmonic, a = dropper spacing). The period follows from
the line; the phase psi_k (the pantograph-catenary response) and the amplitude do not, so the
good/bad windows need one measured anchor (`--anchor-good D`, optionally taken at another tension
`--anchor-tension N` of the wire whose tension is varied).

    python3 examples/spacing_prediction.py LINE.toml --speed-kmh 378 [--from 150 --to 260]
        [--wire messenger|contact|coupled] [--tension N] [--anchor-good D [--anchor-tension N]]
        [--cases cases.csv | --measured 190:41.0,195:34.6,...] [--fit]

`--tension N` sets the tension of the wire a cases.csv varies (its column
line.wires.<wire>.tension; the messenger without a cases.csv) and selects those rows. `--fit`
fits a + b cos(2 pi (d - d_max) / Lambda) with the predicted Lambda to every tension's row of the
cases.csv and prints where the fitted maximum lies against the anchor's transfer. Standard
library + numpy.
"""

import argparse
import csv
import math
import re
import sys
import tomllib

import numpy as np

WIRES = ("contact", "messenger")
# Half-width of a good or bad window, in periods: the quarter of the period around the
# cancellation (good) or the addition (bad).
WINDOW_HALF_WIDTH = 0.125
# Below this coverage (data span / period) a fixed-period fit of mean, amplitude and phase is an
# extrapolation of a curvature, not a measurement of a phase: not printed.
MIN_FIT_COVERAGE = 0.3


class LineError(ValueError):
    """A line file the prediction cannot use; the message names the problem."""


def wave_speed(tension, mass_per_length):
    """Transverse wave speed of a string, c = sqrt(T / rho), m/s."""
    if not tension > 0 or not mass_per_length > 0:
        raise LineError(f"wave speed needs a positive tension and mass per length "
                        f"(got T = {tension} N, rho = {mass_per_length} kg/m)")
    return math.sqrt(tension / mass_per_length)


def coupled_wave_speed(t_contact, t_messenger, rho_contact, rho_messenger, rho_droppers):
    """Both wires moving together (droppers rigid, waves much longer than a dropper spacing):
    sqrt((T_c + T_m) / (rho_c + rho_m + rho_d)), m/s."""
    return math.sqrt((t_contact + t_messenger) / (rho_contact + rho_messenger + rho_droppers))


def spacing_period(length, speed, c):
    """Period in the spacing of the interference at the passing frequency v/length:
    length (1 + v/c) (docs/spacing-theory.md, eq. for Lambda)."""
    if not 0 < speed < c:
        raise LineError(f"the theory needs 0 < v < c (v = {speed:.3f} m/s, c = {c:.3f} m/s)")
    return length * (1.0 + speed / c)


def _number(table, key, where):
    value = table.get(key) if isinstance(table, dict) else None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise LineError(f"{where}.{key}: missing or not a number")
    if not value > 0:
        raise LineError(f"{where}.{key} = {value}: must be positive")
    return float(value)


def load_line(path):
    """The numbers the prediction needs from a line TOML (docs/line-format.md)."""
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except OSError as e:
        raise LineError(f"{path}: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise LineError(f"{path}: not valid TOML ({e})") from None
    wires = data.get("wires")
    if not isinstance(wires, dict):
        raise LineError(f"{path}: no [wires] table")
    line = {"name": data.get("name", str(path))}
    for wire in WIRES:
        table = wires.get(wire)
        if not isinstance(table, dict):
            raise LineError(f"{path}: no [wires.{wire}] table (the prediction needs the "
                            f"contact wire and the messenger)")
        line[wire] = {"tension": _number(table, "tension", f"wires.{wire}"),
                      "mass_per_length": _number(table, "mass_per_length", f"wires.{wire}")}
    spans = data.get("spans")
    types = data.get("span_types")
    if not isinstance(spans, list) or not spans or not isinstance(types, dict):
        raise LineError(f"{path}: needs [span_types.*] and at least one [[spans]]")
    used = []
    for i, span in enumerate(spans):
        name = span.get("type") if isinstance(span, dict) else None
        if name not in types:
            raise LineError(f"{path}: spans[{i}].type = {name!r} is not a [span_types] entry")
        used.append(name)
    lengths = {_number(types[n], "length", f"span_types.{n}") for n in used}
    if len(lengths) != 1:
        raise LineError(f"{path}: spans of different lengths ({sorted(lengths)} m); the "
                        f"prediction assumes one span length")
    span_type = types[used[0]]
    length = lengths.pop()
    xs = span_type.get("dropper_x")
    if not isinstance(xs, list) or len(xs) < 2 or not all(
            isinstance(x, (int, float)) and not isinstance(x, bool) for x in xs):
        raise LineError(f"{path}: span_types.{used[0]}.dropper_x needs at least two positions")
    if any(b <= a for a, b in zip(xs, xs[1:])) or xs[0] <= 0 or xs[-1] >= length:
        raise LineError(f"{path}: span_types.{used[0]}.dropper_x must increase strictly inside "
                        f"the span (0, {length}) m")
    dropper = (data.get("droppers") or {}).get(span_type.get("dropper"))
    if not isinstance(dropper, dict):
        raise LineError(f"{path}: span_types.{used[0]}.dropper = {span_type.get('dropper')!r} "
                        f"is not a [droppers] entry")
    encumbrance = _number(data.get("supports") or {}, "encumbrance", "supports")
    # A dropper's mass with its length taken as the encumbrance (the longest dropper; the
    # mid-span ones are shorter by the pre-sag, a few cm): an upper bound, 3-5 % of the wires.
    one = (dropper.get("clamp_mass_contact", 0.0) + dropper.get("clamp_mass_messenger", 0.0)
           + dropper.get("mass_per_length", 0.0) * encumbrance)
    supports = data.get("supports") or {}
    springs = {}
    arm, stagger = supports.get("steady_arm"), supports.get("stagger")
    if isinstance(arm, dict) and isinstance(stagger, list) and len(stagger) >= 2:
        # The steady arm's vertical stiffness is geometric: the zig-zag pull on it,
        # 2 T_c |s_0 - s_1| / L, over its length (examples/lines/en50318.toml, [supports]).
        pull = 2.0 * line["contact"]["tension"] * abs(stagger[0] - stagger[1]) / length
        springs["contact"] = pull / _number(arm, "length", "supports.steady_arm")
    ms = supports.get("messenger_support")
    if isinstance(ms, dict):
        springs["messenger"] = _number(ms, "vertical_stiffness", "supports.messenger_support")
    gaps = np.diff(np.asarray(xs, dtype=float))
    line.update(span_length=length, dropper_x=[float(x) for x in xs],
                dropper_spacing=float(gaps.mean()), dropper_spacing_uniform=bool(np.ptp(gaps) < 1e-9),
                dropper_mass_per_length=one * len(xs) / length, support_springs=springs)
    return line


def wave_speeds(line, tensions=None):
    """Contact-wire, messenger and coupled wave speeds, m/s; `tensions` overrides {wire: N}."""
    t = {w: line[w]["tension"] for w in WIRES}
    t.update(tensions or {})
    rho = {w: line[w]["mass_per_length"] for w in WIRES}
    return {"contact": wave_speed(t["contact"], rho["contact"]),
            "messenger": wave_speed(t["messenger"], rho["messenger"]),
            "coupled": coupled_wave_speed(t["contact"], t["messenger"], rho["contact"],
                                          rho["messenger"], line["dropper_mass_per_length"])}


def windows(anchor_good, period, start, end):
    """Good (cancellation) and bad (addition) windows in [start, end]: centres anchor + n period
    and anchor + (n + 1/2) period, half-width WINDOW_HALF_WIDTH periods."""
    out = []
    n = math.floor((start - anchor_good) / period) - 1
    while True:
        for kind, offset in (("good", 0.0), ("bad", 0.5)):
            centre = anchor_good + (n + offset) * period
            lo, hi = centre - WINDOW_HALF_WIDTH * period, centre + WINDOW_HALF_WIDTH * period
            if hi >= start and lo <= end:
                out.append((kind, centre, max(lo, start), min(hi, end)))
        n += 1
        if anchor_good + n * period - WINDOW_HALF_WIDTH * period > end:
            return out


def classify(d, anchor_good, period):
    """'good', 'bad' or '' for the spacing d, and its phase (d - anchor)/period mod 1."""
    phase = ((d - anchor_good) / period) % 1.0
    if min(phase, 1.0 - phase) <= WINDOW_HALF_WIDTH:
        return "good", phase
    if abs(phase - 0.5) <= WINDOW_HALF_WIDTH:
        return "bad", phase
    return "", phase


def fit_fixed_period(d, sigma, period):
    """Least squares a + b cos(2 pi (d - d_max)/period): (a, b >= 0, d_max, rms)."""
    d = np.asarray(d, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    if len(d) < 4:
        raise LineError(f"a fit of mean, amplitude and phase needs at least 4 spacings, got {len(d)}")
    w = 2.0 * np.pi * d / period
    a = np.column_stack([np.ones_like(d), np.cos(w), np.sin(w)])
    coef, *_ = np.linalg.lstsq(a, sigma, rcond=None)
    d_max = (math.atan2(coef[2], coef[1]) / (2.0 * math.pi)) * period
    d_max += period * math.floor((d.mean() - d_max) / period + 0.5)
    rms = float(np.sqrt(np.mean((a @ coef - sigma) ** 2)))
    return float(coef[0]), float(math.hypot(coef[1], coef[2])), float(d_max), rms


def read_cases(path):
    """(tension column or None, rows with spacing, tension, trailing and leading sigma)."""
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, csv.Error, UnicodeDecodeError) as e:
        raise LineError(f"{path}: {e}") from None
    need = ["train.pantograph_spacing_m", "trailing.std_N"]
    if not rows or any(c not in rows[0] for c in need):
        raise LineError(f"{path}: needs the columns {', '.join(need)} (a cases.csv of "
                        f"contactline sweep with a trailing pantograph)")
    tension_cols = [c for c in rows[0] if re.fullmatch(r"line\.wires\.(\w+)\.tension", c)]
    if len(tension_cols) > 1:
        raise LineError(f"{path}: several tension axes ({', '.join(tension_cols)}); one expected")
    col = tension_cols[0] if tension_cols else None
    out = []
    for row in rows:
        if row.get("status", "done") != "done":
            continue
        try:
            out.append({"d": float(row["train.pantograph_spacing_m"]),
                        "tension": float(row[col]) if col else None,
                        "trailing": float(row["trailing.std_N"]),
                        "leading": float(row["leading.std_N"]) if row.get("leading.std_N") else None})
        except ValueError as e:
            raise LineError(f"{path}: case {row.get('case')}: {e}") from None
    return col, out


def parse_measured(text):
    rows = []
    for item in text.split(","):
        try:
            d, s = item.split(":")
            rows.append({"d": float(d), "tension": None, "trailing": float(s), "leading": None})
        except ValueError:
            raise LineError(f"--measured: {item!r} is not SPACING:SIGMA") from None
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("line")
    p.add_argument("--speed-kmh", type=float, required=True)
    p.add_argument("--from", dest="start", type=float, default=150.0)
    p.add_argument("--to", dest="end", type=float, default=260.0)
    p.add_argument("--wire", choices=("messenger", "contact", "coupled"), default="messenger",
                   help="whose wave speed sets the period (docs/spacing-theory.md: the 378 km/h "
                        "grid's phase moves with the messenger tension as the messenger's does)")
    p.add_argument("--tension", type=float, help="tension of the varied wire, N")
    p.add_argument("--anchor-good", type=float, help="a measured good spacing, m")
    p.add_argument("--anchor-tension", type=float,
                   help="the varied wire's tension at which the anchor was measured, N")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--cases")
    src.add_argument("--measured")
    p.add_argument("--fit", action="store_true")
    a = p.parse_args(argv)
    try:
        run(a)
    except LineError as e:
        sys.exit(f"error: {e}")


def run(a):
    if not a.speed_kmh > 0 or not a.end > a.start:
        raise LineError("--speed-kmh must be positive and --to larger than --from")
    line = load_line(a.line)
    v = a.speed_kmh / 3.6
    col, rows = (read_cases(a.cases) if a.cases else
                 (None, parse_measured(a.measured)) if a.measured else (None, []))
    varied = re.fullmatch(r"line\.wires\.(\w+)\.tension", col).group(1) if col else "messenger"
    if varied not in WIRES:
        raise LineError(f"the cases vary the tension of an unknown wire {varied!r}")
    if a.tension is not None and not a.tension > 0:
        raise LineError(f"--tension = {a.tension}: must be positive")
    override = {varied: a.tension} if a.tension is not None else {}
    c = wave_speeds(line, override)
    length, gap = line["span_length"], line["dropper_spacing"]

    def period(tension=None, base=length):
        speeds = wave_speeds(line, {varied: tension} if tension is not None else override)
        return spacing_period(base, v, speeds[a.wire])

    lam = period()
    print(f"# {line['name']}")
    print(f"v = {v:.3f} m/s ({a.speed_kmh:g} km/h); span L = {length:g} m; dropper spacing "
          f"a = {gap:g} m{'' if line['dropper_spacing_uniform'] else ' (mean, not uniform)'}; "
          f"tension {varied} = {a.tension if a.tension is not None else line[varied]['tension']:g} N")
    f1, fa = v / length, v / gap
    print(f"span passing f1 = v/L = {f1:.4f} Hz; dropper passing v/a = {fa:.3f} Hz; lag "
          f"dt = d/v = {a.start / v:.4f}-{a.end / v:.4f} s over d = {a.start:g}-{a.end:g} m")
    print("| wave | c (m/s) | beta = v/c | Doppler ahead 1/(1-beta) | behind 1/(1+beta) "
          "| lambda ahead (c-v)/f1 (m) | lambda behind (c+v)/f1 (m) | Lambda_1 = L(1+beta) (m) "
          "| Lambda_2 (m) | Lambda_a = a(1+beta) (m) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name in ("contact", "messenger", "coupled"):
        cw = c[name]
        b = v / cw
        print(f"| {name}{' (used)' if name == a.wire else ''} | {cw:.2f} | {b:.4f} | "
              f"{1 / (1 - b):.3f} | {1 / (1 + b):.4f} | {(cw - v) / f1:.2f} | {(cw + v) / f1:.2f} | "
              f"{spacing_period(length, v, cw):.2f} | {spacing_period(length, v, cw) / 2:.2f} | "
              f"{spacing_period(gap, v, cw):.2f} |")
    if line["support_springs"]:
        # A point spring k on a string of impedance Z = sqrt(T rho) at angular frequency w:
        # r = -k / (k + 2 i w Z), t = 2 i w Z / (k + 2 i w Z).
        print(f"support springs at f1 = {f1:.4f} Hz (which wire carries the wave past a support):")
        for wire, k in line["support_springs"].items():
            tension = override.get(wire, line[wire]["tension"])
            two_wz = 2.0 * (2.0 * math.pi * f1) * math.sqrt(tension * line[wire]["mass_per_length"])
            r = k / math.hypot(k, two_wz)
            print(f"  {wire}: k = {k:.0f} N/m, 2 w Z = {two_wz:.0f} N/m, |r| = {r:.4f}, "
                  f"|t| = {two_wz / math.hypot(k, two_wz):.4f}")
    print(f"predicted period in the spacing: Lambda_1 = {lam:.2f} m (span harmonic k = 1), "
          f"{lam / 2:.2f} m (k = 2), {period(base=gap):.2f} m (dropper harmonic)")

    anchor = None
    if a.anchor_good is not None:
        # The phase psi is taken as independent of the tension: the good centres sit at the
        # same fraction of the period from d = 0.
        anchor = (a.anchor_good if a.anchor_tension is None
                  else a.anchor_good / period(a.anchor_tension) * lam)
        print(f"good windows (cancellation) and bad windows (addition), +/- {WINDOW_HALF_WIDTH:g} "
              f"period, anchor {a.anchor_good:g} m"
              + (f" at {a.anchor_tension:g} N -> {anchor:.2f} m here" if a.anchor_tension else "")
              + f", period {lam:.2f} m (anchor phase d_good / Lambda_1 mod 1 = "
              f"{(anchor / lam) % 1:.3f}):")
        for kind, centre, lo, hi in windows(anchor, lam, a.start, a.end):
            print(f"  {kind:4s} centre {centre:7.2f} m   window {lo:7.2f}-{hi:7.2f} m")
    else:
        print("good/bad windows: the phase is not predicted; give a measured good spacing with "
              "--anchor-good D")

    if not rows:
        return
    if col and a.tension is not None:
        sel = [r for r in rows if r["tension"] is not None and abs(r["tension"] - a.tension) < 1e-6]
        if not sel:
            have = sorted({r["tension"] for r in rows})
            raise LineError(f"no cases at {col} = {a.tension:g} (the file has {have})")
    elif col:
        have = sorted({r["tension"] for r in rows})
        if len(have) > 1:
            raise LineError(f"the cases vary {col} ({have}): choose one with --tension")
        sel = rows
    else:
        sel = rows
    sel = sorted(sel, key=lambda r: r["d"])
    print()
    print("| d (m) | dt = d/v (s) | (d - d_good)/Lambda_1 | predicted | trailing sigma (N) "
          "| leading sigma (N) |")
    print("|---|---|---|---|---|---|")
    for r in sel:
        kind, phase = classify(r["d"], anchor, lam) if anchor is not None else ("", None)
        lead = f"{r['leading']:.1f}" if r["leading"] is not None else "–"
        print(f"| {r['d']:g} | {r['d'] / v:.4f} | {'–' if phase is None else f'{phase:.3f}'} | "
              f"{kind or '–'} | {r['trailing']:.1f} | {lead} |")
    span = sel[-1]["d"] - sel[0]["d"]
    if len(sel) < 4 or span / lam < MIN_FIT_COVERAGE:
        print(f"not fitted: the data cover {span:g} m = {span / lam:.2f} periods "
              f"(a phase needs at least 4 spacings over {MIN_FIT_COVERAGE:g} periods)")
    else:
        mean, amp, d_max, rms = fit_fixed_period([r["d"] for r in sel],
                                                 [r["trailing"] for r in sel], lam)
        print(f"fit with Lambda_1 = {lam:.2f} m: mean {mean:.1f} N, amplitude {amp:.1f} N, "
              f"maximum at {d_max:.1f} m, minimum at {d_max - lam / 2:.1f} m, rms {rms:.1f} N "
              f"(the data cover {span:g} m = {span / lam:.2f} periods)")
        scan = [(t, fit_fixed_period([r["d"] for r in sel], [r["trailing"] for r in sel], t)[3])
                for t in (20, 30, 40, 50, 60, 70, 80, 90, 100, 120, 150, 200)]
        print("rms of the fit against the period (m: N): "
              + ", ".join(f"{t}: {e:.1f}" for t, e in scan))

    if a.fit:
        if not col:
            raise LineError("--fit needs a cases.csv with a tension axis")
        ref = a.tension if a.tension is not None else min(r["tension"] for r in rows)
        print()
        print(f"| {col} (N) | c {a.wire} (m/s) | Lambda_1 (m) | fitted maximum (m) "
              f"| leave-one-out range (m) | d_max / Lambda_1 mod 1 | amplitude (N) | rms (N) "
              f"| transferred from {ref:g} N (m) |")
        print("|---|---|---|---|---|---|---|---|---|")
        fits = {}
        for t in sorted({r["tension"] for r in rows}):
            rr = sorted((r for r in rows if r["tension"] == t), key=lambda r: r["d"])
            lt = period(t)
            d, sig = [r["d"] for r in rr], [r["trailing"] for r in rr]
            # Leave-one-out: how much one case moves the fitted maximum (the grid's scatter).
            loo = [fit_fixed_period(d[:i] + d[i + 1:], sig[:i] + sig[i + 1:], lt)[2]
                   for i in range(len(d))] if len(d) >= 5 else [float("nan")]
            fits[t] = (lt, fit_fixed_period(d, sig, lt), (min(loo), max(loo)))
        if ref not in fits:
            raise LineError(f"no cases at {col} = {ref:g}")
        lam_ref, (_, _, dmax_ref, _), _ = fits[ref]
        for t, (lt, (mean, amp, d_max, rms), (lo, hi)) in fits.items():
            cw = wave_speeds(line, {varied: t})[a.wire]
            print(f"| {t:g} | {cw:.2f} | {lt:.2f} | {d_max:.1f} | {lo:.1f}-{hi:.1f} | "
                  f"{(d_max / lt) % 1:.3f} | "
                  f"{amp:.1f} | {rms:.1f} | {dmax_ref / lam_ref * lt:.1f} |")


if __name__ == "__main__":
    main()
