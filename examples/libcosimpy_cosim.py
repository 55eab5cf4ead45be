#!/usr/bin/env python3
"""Couple the Catenary FMU with a pantograph FMU in OSP libcosim (PyPI `libcosimpy`, FMI 1.0
and 2.0 co-simulation ONLY: loading an FMI 3.0 FMU crashes libcosim 0.0.6, so this script
refuses one), and compute the EN 50318 statistics with the numpy/scipy code of
examples/cosim_common.py.

libcosim's fixed-step algorithm steps every slave from the values exchanged at t_n (Jacobi);
time is integer nanoseconds. The system and parameters are those of examples/ecospy_cosim.py;
compare with `fmpy_cosim.py --master jacobi` or the host's `--master jacobi`.

Example (short 3-span line):

    python examples/libcosimpy_cosim.py --line examples/lines/short-3span.toml \
        --stop-time 1.3 --analysis-start 55 --analysis-end 110 --out out/libcosim-short
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from fmpy import read_model_description

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cosim_common as common  # noqa: E402  (shared with the other third-party scripts)

from libcosimpy import CosimConstants  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

NANOSECONDS = 1_000_000_000


def check_fmi2(path: Path) -> None:
    version = read_model_description(str(path)).fmiVersion
    if not version.startswith("2"):
        raise SystemExit(f"error: {path} is FMI {version}; libcosim 0.0.6 only loads FMI 1.0/2.0 FMUs")


def run(args: argparse.Namespace, catenary_fmu: Path, pantograph_fmu: Path) -> common.Record:
    check_fmi2(catenary_fmu)
    check_fmi2(pantograph_fmu)
    catenary_parameters, pantograph_parameters = common.system_parameters(args, pantograph_fmu)

    log_output_level(CosimLogLevel.WARNING if args.quiet else CosimLogLevel.INFO)
    step_ns = round(args.step * NANOSECONDS)
    if abs(step_ns - args.step * NANOSECONDS) > 1e-6:
        raise SystemExit("error: libcosim needs a step that is a whole number of nanoseconds")
    steps = common.step_count(args.start_time, args.stop_time, args.step)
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
    static_force = catenary_parameters.get(common.STATIC_FORCE_INPUT)
    if static_force is None:  # the catenary's own default
        declared = read_model_description(str(catenary_fmu)).modelVariables
        static_force = float(next(v.start for v in declared if v.name == common.STATIC_FORCE_INPUT))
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
    return common.Record.from_rows(rows, support_x, uplift, wall)


def main(argv: list[str] | None = None) -> int:
    args = common.argument_parser(__doc__, fmi_versions=(2,), default_version=2).parse_args(argv)
    if args.start_time != 0.0:
        raise SystemExit("error: this script starts libcosim at t = 0")
    fmus = common.chosen_fmus(args)
    record = run(args, *fmus)
    return common.report(args, record, "libcosimpy (OSP libcosim fixed-step master)", "libcosim-fixed-step", fmus)


if __name__ == "__main__":
    sys.exit(main())
