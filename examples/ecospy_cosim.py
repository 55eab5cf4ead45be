#!/usr/bin/env python3
"""Couple the Catenary FMU with a pantograph FMU in Ecos (PyPI `ecospy`, FMI 2.0 and 3.0
co-simulation; needs the Debian package `libtbb12`), and compute the EN 50318 statistics with
the numpy/scipy code of examples/fmpy_cosim.py.

Ecos is a third-party master with its own FMI importer (C++). Its fixed-step algorithm is
Jacobi-type: every instance steps from the values exchanged at t_n, then the connections are
copied. The system is the same as in `contactline run` and examples/fmpy_cosim.py:

    catenary::pantograph[1].contact_force -> pantograph::contact_force
    pantograph::head_position             -> catenary::pantograph[1].head_position
    pantograph::head_velocity             -> catenary::pantograph[1].head_velocity

with `speed`, `pantograph_count`, `pantograph[1].offset`, `line` and `pantograph[1].static_force`
(the pantograph's calculated `static_contact_force`, read beforehand through fmpy) set as
parameters, so both FMUs start in static equilibrium. Compare it with
`fmpy_cosim.py --master jacobi` (the same master) or with the host's `--master jacobi`.

Example (short 3-span line, FMI 2.0 FMUs):

    python examples/ecospy_cosim.py --fmi-version 2 --line examples/lines/short-3span.toml \
        --stop-time 1.3 --analysis-start 55 --analysis-end 110 --out out/ecospy-short
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fmpy_cosim import (  # noqa: E402  (the statistics and helpers are shared with the fmpy host)
    compare,
    contact_statistics,
    default_fmu,
    parse_assignments,
    pantograph_static_force,
    print_statistics,
)

try:
    from ecospy import EcosSimulation, EcosSimulationStructure
except OSError as error:  # the wheel's libecosc.so links against libtbb.so.12
    raise SystemExit(f"error: ecospy cannot load its library ({error}); install it with `apt-get install libtbb12`")

CATENARY = "catenary"
PANTOGRAPH = "pantograph"


def run(args: argparse.Namespace) -> dict:
    catenary_fmu = (args.catenary or default_fmu(args.fmi_version, "Catenary")).resolve()
    pantograph_fmu = (args.pantograph or default_fmu(args.fmi_version, "PantographLumped")).resolve()
    for path in (catenary_fmu, pantograph_fmu):
        if not path.is_file():
            raise SystemExit(f"error: FMU not found: {path} (build the FMUs with `cargo xtask fmus`)")
    speed = args.speed / 3.6
    pantograph_parameters = {k: float(v) for k, v in parse_assignments(args.pantograph_parameter).items()}
    pantograph_parameters.setdefault("speed", speed)
    catenary_parameters: dict = {
        "speed": speed,
        "pantograph_count": 1,
        "pantograph[1].offset": args.offset,
    }
    if args.line is not None:
        line = args.line
        if line.endswith(".toml") or "/" in line:
            line = str(Path(line).resolve())
        catenary_parameters["line"] = line
    for name, value in parse_assignments(args.catenary_parameter).items():
        catenary_parameters[name] = value if name == "line" else float(value)
    if "pantograph[1].static_force" not in catenary_parameters:
        static = pantograph_static_force(pantograph_fmu, speed, pantograph_parameters)
        if static is not None:
            catenary_parameters["pantograph[1].static_force"] = static

    parameters = {f"{CATENARY}::{k}": v for k, v in catenary_parameters.items()}
    parameters.update({f"{PANTOGRAPH}::{k}": v for k, v in pantograph_parameters.items()})
    steps = round((args.stop_time - args.start_time) / args.step)
    force_id = f"{CATENARY}::pantograph[1].contact_force"
    x_id = f"{CATENARY}::pantograph[1].x"
    head_id = f"{PANTOGRAPH}::head_position"
    with EcosSimulationStructure() as structure:
        structure.add_model(CATENARY, str(catenary_fmu))
        structure.add_model(PANTOGRAPH, str(pantograph_fmu))
        structure.make_real_connection(force_id, f"{PANTOGRAPH}::contact_force")
        structure.make_real_connection(head_id, f"{CATENARY}::pantograph[1].head_position")
        structure.make_real_connection(f"{PANTOGRAPH}::head_velocity", f"{CATENARY}::pantograph[1].head_velocity")
        structure.add_parameter_set("initial", parameters)
        with EcosSimulation(structure=structure, step_size=args.step) as sim:
            sim.init(start_time=args.start_time, parameter_set="initial")
            supports = sim.get_integer(f"{CATENARY}::support_count")
            support_x = np.array([sim.get_real(f"{CATENARY}::support[{j + 1}].x") for j in range(supports)])
            uplift_ids = [f"{CATENARY}::support[{j + 1}].uplift" for j in range(supports)]
            rows = np.zeros((steps + 1, 4))
            uplift = np.zeros((steps + 1, supports))

            def sample(n: int) -> None:
                rows[n] = (sim.get_time(), sim.get_real(force_id), sim.get_real(head_id), sim.get_real(x_id))
                uplift[n] = [sim.get_real(u) for u in uplift_ids]

            sample(0)
            began = time.perf_counter()
            for n in range(steps):
                sim.step(1)
                sample(n + 1)
            wall = time.perf_counter() - began
            sim.terminate()
    record = {
        "time": rows[:, 0],
        "contact_force": rows[:, 1],
        "head_position": rows[:, 2],
        "x": rows[:, 3],
        "support_x": support_x,
        "support_uplift": uplift,
        "wall_time_s": wall,
        "catenary_fmu": catenary_fmu,
        "pantograph_fmu": pantograph_fmu,
    }
    return record


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmi-version", type=int, choices=(2, 3), default=2, help="FMI version of the default FMUs")
    parser.add_argument("--catenary", type=Path, help="Catenary FMU (default target/fmu/fmi<V>/Catenary.fmu)")
    parser.add_argument("--pantograph", type=Path, help="pantograph FMU (default .../PantographLumped.fmu)")
    parser.add_argument("--line", help="catenary `line`: built-in name (en50318) or path to a line TOML")
    parser.add_argument("--speed", type=float, default=320.0, help="km/h (default 320)")
    parser.add_argument("--start-time", type=float, default=0.0, help="s")
    parser.add_argument("--stop-time", type=float, default=4.0, help="s (default 4.0: the EN 50318 case)")
    parser.add_argument("--step", type=float, default=5e-4, help="communication step, s (default 5e-4)")
    parser.add_argument("--offset", type=float, default=0.0, help="pantograph start x on the line, m")
    parser.add_argument("--analysis-start", type=float, default=220.0, help="m (default 220)")
    parser.add_argument("--analysis-end", type=float, default=330.0, help="m (default 330)")
    parser.add_argument("--filter", choices=("butterworth", "brick-wall"), default="butterworth")
    parser.add_argument("--catenary-parameter", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--pantograph-parameter", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--out", type=Path, help="write stats.json and timeseries.csv here")
    parser.add_argument("--compare", type=Path, metavar="STATS_JSON", help="stats.json to compare with")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)

    record = run(args)
    stats = contact_statistics(
        record["contact_force"],
        record["x"],
        1.0 / args.step,
        args.analysis_start,
        args.analysis_end,
        args.filter,
        record["support_uplift"],
        record["support_x"],
    )
    simulated = record["time"][-1] - record["time"][0]
    header = {
        "host": "ecospy (Ecos fixed-step master)",
        "speed_kmh": args.speed,
        "simulated_time_s": simulated,
        "wall_time_s": record["wall_time_s"],
        "master": "ecos-fixed-step",
        "step_s": args.step,
        "filter": args.filter,
        "analysis_m": [args.analysis_start, args.analysis_end],
    }
    if not args.quiet:
        print(
            f"ecospy: {record['catenary_fmu'].name} + {record['pantograph_fmu'].name} "
            f"(FMI {args.fmi_version if args.catenary is None else '?'}), h = {args.step} s, "
            f"{simulated:.3f} s simulated in {record['wall_time_s']:.1f} s"
        )
        print(f"statistics over {args.analysis_start}..{args.analysis_end} m ({args.filter}):")
        print_statistics(stats)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        with open(args.out / "timeseries.csv", "w", newline="") as f:
            writer = csv.writer(f)
            supports = record["support_uplift"].shape[1]
            writer.writerow(
                ["time_s", "contact_force_N", "head_position_m", "x_m"]
                + [f"support[{j + 1}].uplift_m" for j in range(supports)]
            )
            columns = [record["time"], record["contact_force"], record["head_position"], record["x"]]
            writer.writerows(np.column_stack(columns + [record["support_uplift"]]).tolist())
        header["pantographs"] = [dict(name="leading", **stats)]
        (args.out / "stats.json").write_text(json.dumps(header, indent=2) + "\n")
    if args.compare:
        reference = json.loads(args.compare.read_text())["pantographs"][0]
        print(f"difference from {args.compare}:")
        for key, ours, theirs, percent in compare(stats, reference):
            print(f"  {key:<12} {ours:10.3f} {theirs:10.3f} {percent:+8.4f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
