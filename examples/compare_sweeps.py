#!/usr/bin/env python3
"""Compare two sweeps of the same study grid (two `cases.csv` files written by `contactline
sweep`), case by case, for one pantograph: its statistical minimum, actual minimum and actual
maximum in both, the verdict of both, and whether the verdicts agree; then a summary of the
cases finished in both.

    python3 examples/compare_sweeps.py SWEEP/cases.csv REFERENCE/cases.csv \
        [--pantograph trailing] [--verdict minima_positive] [--labels A B]

Used in docs/study-378.md for the 54 cases on the linearised catenary against the same cases on
the nonlinear one. The sweeps must vary the same parameters; a case id with other parameter
values in the two files is refused, and so is a verdict column a file does not have (the seed's
`seed_criteria_pass` and `minima_positive` are there only for a study with `compare =
"seed-378"`; `en50367_pass` always). Standard library only.
"""

import argparse
import csv
import sys

# (column suffix in cases.csv, label)
QUANTITIES = [("stat_min_N", "Fm−3σ"), ("min_N", "min"), ("max_N", "max")]
VERDICTS = ("minima_positive", "seed_criteria_pass", "en50367_pass")
FIXED = {"case", "status", "error"}


def load(path, pantograph):
    try:
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, csv.Error, UnicodeDecodeError) as e:
        sys.exit(f"{path}: {e}")
    if not rows or "case" not in rows[0] or "status" not in rows[0]:
        sys.exit(f"{path}: no 'case' and 'status' columns (not a cases.csv of contactline sweep?)")
    columns = list(rows[0])
    names = {c.split(".")[0] for c in columns if c.endswith(".mean_N")}
    if pantograph not in names:
        known = ", ".join(sorted(names)) or "none"
        sys.exit(f"{path}: no pantograph '{pantograph}' (it has {known})")
    parameters = [c for c in columns if c not in FIXED and c.split(".")[0] not in names]
    return parameters, columns, {row["case"]: row for row in rows}


def require_verdict(path, columns, pantograph, verdict):
    # The seed's verdict columns are there only when the study asked for its comparison
    # (`compare = "seed-378"`); a missing column is never read as "false".
    if f"{pantograph}.{verdict}" not in columns:
        known = ", ".join(v for v in VERDICTS if f"{pantograph}.{v}" in columns) or "none"
        sys.exit(f"{path}: no column '{pantograph}.{verdict}' (its verdicts: {known}; the seed's "
                 f"columns are written only for a study with compare = \"seed-378\")")


def number(row, column):
    try:
        return float(row[column])
    except (KeyError, TypeError, ValueError):
        return None


def compare(path_a, path_b, pantograph, verdict, labels):
    params_a, columns_a, cases_a = load(path_a, pantograph)
    params_b, columns_b, cases_b = load(path_b, pantograph)
    require_verdict(path_a, columns_a, pantograph, verdict)
    require_verdict(path_b, columns_b, pantograph, verdict)
    if params_a != params_b:
        sys.exit(f"the sweeps vary different parameters: {params_a} and {params_b}")
    a, b = labels
    done = []
    for case, row_b in cases_b.items():
        row_a = cases_a.get(case)
        if row_a is None:
            continue
        for p in params_a:
            if number(row_a, p) != number(row_b, p):
                sys.exit(f"{case}: {p} is {row_a[p]} in {path_a} but {row_b[p]} in {path_b}")
        if row_a["status"] == "done" and row_b["status"] == "done":
            done.append((case, row_a, row_b))
    if not done:
        sys.exit(f"no case is finished in both {path_a} and {path_b}")

    head = [f"| case | {' | '.join(params_a)} |"]
    rule = ["|---|" + "---:|" * len(params_a)]
    for _, label in QUANTITIES:
        head.append(f" {a} {label} | {b} {label} |")
        rule.append("---:|---:|")
    head.append(f" {a} {verdict} | {b} {verdict} | agree |")
    rule.append("---|---|---|")
    lines = ["".join(head), "".join(rule)]
    agree = 0
    differences = {suffix: [] for suffix, _ in QUANTITIES}
    for case, row_a, row_b in done:
        cells = [case] + [f"{number(row_a, p):g}" for p in params_a]
        for suffix, _ in QUANTITIES:
            x, y = (number(row, f"{pantograph}.{suffix}") for row in (row_a, row_b))
            cells += ["–" if v is None else f"{v:.1f}" for v in (x, y)]
            if x is not None and y is not None:
                differences[suffix].append(x - y)
        va = row_a.get(f"{pantograph}.{verdict}") == "true"
        vb = row_b.get(f"{pantograph}.{verdict}") == "true"
        agree += va == vb
        cells += ["yes" if va else "**no**", "yes" if vb else "**no**",
                  "yes" if va == vb else "**no**"]
        lines.append("| " + " | ".join(cells) + " |")
    n = len(done)
    lines.append("")
    lines.append(
        f"{n} cases finished in both (of {len(cases_b)} in {b}); the {pantograph} pantograph's "
        f"{verdict} verdicts agree in {agree} of {n}."
    )
    for suffix, label in QUANTITIES:
        d = differences[suffix]
        if d:
            lines.append(
                f"{a} {label} minus {b} {label}: {min(d):+.1f} to {max(d):+.1f} N "
                f"(mean {sum(d) / len(d):+.1f} N), higher in {sum(x > 0 for x in d)} and "
                f"lower in {sum(x < 0 for x in d)} of {len(d)} cases."
            )
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", help="cases.csv of the sweep to compare")
    parser.add_argument("reference", help="cases.csv of the reference sweep")
    parser.add_argument("--pantograph", default="trailing",
                        help="pantograph name (default: trailing)")
    parser.add_argument("--verdict", default="minima_positive", choices=VERDICTS,
                        help="verdict column to compare (default: minima_positive)")
    parser.add_argument("--labels", nargs=2, metavar=("SWEEP", "REFERENCE"),
                        default=("sweep", "reference"), help="column names")
    args = parser.parse_args()
    print(compare(args.sweep, args.reference, args.pantograph, args.verdict, args.labels))


if __name__ == "__main__":
    main()
