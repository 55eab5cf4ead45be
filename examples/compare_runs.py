#!/usr/bin/env python3
"""Compare the statistics of two runs of the same scenario (two `stats.json` files written by
`contactline run`), pantograph by pantograph: a Markdown table of both values and the
difference of the first to the second (the reference), in N or mm and in percent.

    python3 examples/compare_runs.py RUN/stats.json REFERENCE/stats.json [--labels A B]

Used in docs/study-378.md for the linearised catenary model against the nonlinear one.
Standard library only.
"""

import argparse
import json
import sys

# (key in stats.json, label, unit)
QUANTITIES = [
    ("mean_N", "Fm", "N"),
    ("std_N", "σ 0–20 Hz", "N"),
    ("std_0_2_N", "σ 0–2 Hz", "N"),
    ("std_0_5_N", "σ 0–5 Hz", "N"),
    ("std_5_20_N", "σ 5–20 Hz", "N"),
    ("stat_max_N", "Fm + 3σ", "N"),
    ("stat_min_N", "Fm − 3σ", "N"),
    ("max_N", "max", "N"),
    ("min_N", "min", "N"),
    ("loss_of_contact_pct", "loss of contact", "%"),
    ("max_support_uplift_mm", "support uplift while passing", "mm"),
    ("panhead_range_mm", "panhead range", "mm"),
]


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            stats = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"{path}: {e}")
    pantographs = stats.get("pantographs")
    if not isinstance(pantographs, list) or not pantographs:
        sys.exit(f"{path}: no 'pantographs' list (not a stats.json of contactline run?)")
    return stats, {p.get("name"): p for p in pantographs}


def model(stats):
    return stats.get("catenary_model", "catenary model not recorded")


def table(run_path, reference_path, labels):
    run, run_p = load(run_path)
    reference, ref_p = load(reference_path)
    if list(run_p) != list(ref_p):
        sys.exit(f"the runs have different pantographs: {list(run_p)} and {list(ref_p)}")
    a, b = labels or (model(run), model(reference))
    lines = [
        f"| pantograph | quantity | {a} | {b} | difference | difference (%) |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for name in run_p:
        for key, label, unit in QUANTITIES:
            x, y = run_p[name].get(key), ref_p[name].get(key)
            if not isinstance(x, (int, float)) or not isinstance(y, (int, float)):
                continue
            percent = f"{100.0 * (x - y) / abs(y):+.1f} %" if y != 0 else "–"
            lines.append(
                f"| {name} | {label} ({unit}) | {x:.2f} | {y:.2f} | {x - y:+.2f} | {percent} |"
            )
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="stats.json of the run to compare")
    parser.add_argument("reference", help="stats.json of the reference run")
    parser.add_argument("--labels", nargs=2, metavar=("RUN", "REFERENCE"),
                        help="column names (default: the runs' catenary models)")
    args = parser.parse_args()
    print(table(args.run, args.reference, args.labels))


if __name__ == "__main__":
    main()
