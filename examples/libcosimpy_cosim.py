#!/usr/bin/env python3
"""Couple the Catenary FMU with a pantograph FMU in OSP libcosim (PyPI `libcosimpy`, FMI 1.0
and 2.0 co-simulation ONLY: loading an FMI 3.0 FMU crashes libcosim 0.0.6, so this script
refuses one), and compute the EN 50318 statistics with the numpy/scipy code of
examples/fmpy_cosim.py.

libcosim's fixed-step algorithm steps every slave from the values exchanged at t_n (Jacobi);
time is integer nanoseconds. The system and parameters are those of examples/ecospy_cosim.py;
compare with `fmpy_cosim.py --master jacobi` or the host's `--master jacobi`.

Example (short 3-span line):

    python examples/libcosimpy_cosim.py --line examples/lines/short-3span.toml \
        --stop-time 1.3 --analysis-start 55 --analysis-end 110 --out out/libcosim-short
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from fmpy import read_model_description

sys.path.insert(0, str(Path(__file__).resolve().parent))
from fmpy_cosim import (  # noqa: E402  (the statistics and helpers are shared with the fmpy host)
    compare,
    contact_statistics,
    default_fmu,
    parse_assignments,
    pantograph_static_force,
    print_statistics,
)

from libcosimpy import CosimConstants  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

NANOSECONDS = 1_000_000_000


def check_fmi2(path: Path) -> None:
    if not path.is_file():
        raise SystemExit(f"error: FMU not found: {path} (build the FMUs with `cargo xtask fmus`)")
    version = read_model_description(str(path)).fmiVersion
    if not version.startswith("2"):
        raise SystemExit(f"error: {path} is FMI {version}; libcosim 0.0.6 only loads FMI 1.0/2.0 FMUs")


def run(args: argparse.Namespace) -> dict:
    catenary_fmu = (args.catenary or default_fmu(2, "Catenary")).resolve()
    pantograph_fmu = (args.pantograph or default_fmu(2, "PantographLumped")).resolve()
    check_fmi2(catenary_fmu)
    check_fmi2(pantograph_fmu)
    speed = args.speed / 3.6
    pantograph_parameters = {k: float(v) for k, v in parse_assignments(args.pantograph_parameter).items()}
    pantograph_parameters.setdefault("speed", speed)
    catenary_parameters: dict = {"speed": speed, "pantograph_count": 1, "pantograph[1].offset": args.offset}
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

    log_output_level(CosimLogLevel.WARNING if args.quiet else CosimLogLevel.INFO)
    step_ns = round(args.step * NANOSECONDS)
    if abs(step_ns - args.step * NANOSECONDS) > 1e-6:
        raise SystemExit("error: libcosim needs a step that is a whole number of nanoseconds")
    steps = round((args.stop_time - args.start_time) / args.step)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    catenary = execution.add_local_slave(CosimLocalSlave(fmu_path=str(catenary_fmu), instance_name="catenary"))
    pantograph = execution.add_local_slave(
        CosimLocalSlave(fmu_path=str(pantograph_fmu), instance_name="pantograph")
    )
    variables = {
        slave: {v.name.decode(): v for v in execution.slave_variables(slave)} for slave in (catenary, pantograph)
    }

    def vr(slave: int, name: str) -> int:
        try:
            return variables[slave][name].reference
        except KeyError:
            raise SystemExit(f"error: no variable '{name}' in slave {slave}") from None

    def set_initial(slave: int, name: str, value) -> None:
        kind = variables[slave][name].type  # 0 real, 1 integer, 2 string, 3 boolean
        setter = {
            0: execution.real_initial_value,
            1: execution.integer_initial_value,
            2: execution.string_initial_value,
            3: execution.boolean_initial_value,
        }[kind]
        converted = {0: float, 1: int, 2: str, 3: bool}[kind](value)
        if not setter(slave, vr(slave, name), converted):
            raise SystemExit(f"error: libcosim refused the initial value {name} = {value!r}")

    for name, value in catenary_parameters.items():
        set_initial(catenary, name, value)
    for name, value in pantograph_parameters.items():
        if name in variables[pantograph]:
            set_initial(pantograph, name, value)
    connections = [
        (catenary, "pantograph[1].contact_force", pantograph, "contact_force"),
        (pantograph, "head_position", catenary, "pantograph[1].head_position"),
        (pantograph, "head_velocity", catenary, "pantograph[1].head_velocity"),
    ]
    for source, output, target, input_ in connections:
        status = execution.connect_real_variables(source, vr(source, output), target, vr(target, input_))
        if status != CosimConstants.success:
            raise SystemExit(f"error: libcosim cannot connect {output} -> {input_}")
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)

    catenary_reads = [vr(catenary, "pantograph[1].contact_force"), vr(catenary, "pantograph[1].x")]
    head = vr(pantograph, "head_position")
    # libcosim initialises the slaves in its first step and its observer has no values before
    # one, so the t0 sample is the static state both FMUs start in by construction: head at 0,
    # contact force = the static force, x = the offset (the other hosts read 169 - 3e-12 N).
    static_force = catenary_parameters.get("pantograph[1].static_force")
    if static_force is None:  # the catenary's own default
        declared = read_model_description(str(catenary_fmu)).modelVariables
        static_force = float(next(v.start for v in declared if v.name == "pantograph[1].static_force"))
    t0_sample = (0.0, static_force, 0.0, args.offset)
    if not execution.step(1):
        raise SystemExit("error: libcosim step 1 failed")
    supports = observer.last_integer_values(catenary, [vr(catenary, "support_count")])[0]
    support_x = np.array(
        observer.last_real_values(catenary, [vr(catenary, f"support[{j + 1}].x") for j in range(supports)])
    )
    uplift_vrs = [vr(catenary, f"support[{j + 1}].uplift") for j in range(supports)]
    rows = np.zeros((steps + 1, 4))
    uplift = np.zeros((steps + 1, supports))

    def sample(n: int) -> None:
        force, x = observer.last_real_values(catenary, catenary_reads)
        head_position = observer.last_real_values(pantograph, [head])[0]
        rows[n] = (execution.status().current_time / NANOSECONDS, force, head_position, x)
        if supports:
            uplift[n] = observer.last_real_values(catenary, uplift_vrs)

    rows[0] = t0_sample
    sample(1)
    began = time.perf_counter()
    for n in range(1, steps):
        if not execution.step(1):
            raise SystemExit(f"error: libcosim step {n + 1} failed")
        sample(n + 1)
    wall = time.perf_counter() - began
    return {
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--catenary", type=Path, help="FMI 2.0 Catenary FMU (default target/fmu/fmi2/Catenary.fmu)")
    parser.add_argument("--pantograph", type=Path, help="FMI 2.0 pantograph FMU (default .../PantographLumped.fmu)")
    parser.add_argument("--line", help="catenary `line`: built-in name (en50318) or path to a line TOML")
    parser.add_argument("--speed", type=float, default=320.0, help="km/h (default 320)")
    parser.add_argument("--start-time", type=float, default=0.0, help="s (libcosim starts at 0)")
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
    if args.start_time != 0.0:
        raise SystemExit("error: this script starts libcosim at t = 0")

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
        "host": "libcosimpy (OSP libcosim fixed-step master)",
        "speed_kmh": args.speed,
        "simulated_time_s": simulated,
        "wall_time_s": record["wall_time_s"],
        "master": "libcosim-fixed-step",
        "step_s": args.step,
        "filter": args.filter,
        "analysis_m": [args.analysis_start, args.analysis_end],
    }
    if not args.quiet:
        print(
            f"libcosimpy: {record['catenary_fmu'].name} + {record['pantograph_fmu'].name} (FMI 2.0), "
            f"h = {args.step} s, {simulated:.3f} s simulated in {record['wall_time_s']:.1f} s"
        )
        print(f"statistics over {args.analysis_start}..{args.analysis_end} m ({args.filter}):")
        print_statistics(stats)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        columns = [record["time"], record["contact_force"], record["head_position"], record["x"]]
        names = ["time_s", "contact_force_N", "head_position_m", "x_m"]
        names += [f"support[{j + 1}].uplift_m" for j in range(record["support_uplift"].shape[1])]
        np.savetxt(
            args.out / "timeseries.csv",
            np.column_stack(columns + [record["support_uplift"]]),
            delimiter=",",
            header=",".join(names),
            comments="",
            fmt="%.17g",
        )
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
