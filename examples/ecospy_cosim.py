#!/usr/bin/env python3
"""Couple the Catenary FMU with a pantograph FMU in Ecos (PyPI `ecospy`, FMI 2.0 and 3.0
co-simulation; needs the Debian package `libtbb12`), and compute the EN 50318 statistics with
the numpy/scipy code of examples/cosim_common.py.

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
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cosim_common as common  # noqa: E402  (shared with the other third-party scripts)

try:
    from ecospy import EcosSimulation, EcosSimulationStructure
except OSError as error:  # the wheel's libecosc.so links against libtbb.so.12
    raise SystemExit(f"error: ecospy cannot load its library ({error}); install it with `apt-get install libtbb12`")

CATENARY = "catenary"
PANTOGRAPH = "pantograph"


def run(args: argparse.Namespace, catenary_fmu: Path, pantograph_fmu: Path) -> common.Record:
    catenary_parameters, pantograph_parameters = common.system_parameters(args, pantograph_fmu)
    parameters = {f"{CATENARY}::{k}": v for k, v in catenary_parameters.items()}
    parameters.update({f"{PANTOGRAPH}::{k}": v for k, v in pantograph_parameters.items()})
    steps = common.step_count(args.start_time, args.stop_time, args.step)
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
    return common.Record.from_rows(rows, support_x, uplift, wall)


def main(argv: list[str] | None = None) -> int:
    args = common.argument_parser(__doc__, fmi_versions=(2, 3), default_version=2).parse_args(argv)
    fmus = common.chosen_fmus(args)
    record = run(args, *fmus)
    return common.report(args, record, "ecospy (Ecos fixed-step master)", "ecos-fixed-step", fmus)


if __name__ == "__main__":
    sys.exit(main())
