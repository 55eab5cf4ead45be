#!/usr/bin/env python3
"""Couple the Catenary FMU with a pantograph FMU using fmpy alone (no Rust), and compute the
EN 50318 contact-force statistics with numpy/scipy.

This is an independent third-party host for the same system that `contactline run` simulates.
It copies the host's co-simulation conventions so that the two can be compared number for
number (docs/interop.md has the measured agreement):

* set-up: the catenary gets `speed` (m/s), `pantograph_count` = 1, `pantograph[1].offset` and
  the user's parameters (e.g. `line`); the pantograph gets `speed` (m/s) and its parameters and
  enters initialisation first, so that its calculated parameter `static_contact_force` can be
  read and given to the catenary as `pantograph[1].static_force` (both FMUs then start in
  static equilibrium, no transient);
* initialisation exchange (in initialisation mode): read every output, then catenary and
  pantograph in turn get their inputs from the current outputs; then exit initialisation;
* master: Gauss-Seidel, catenary first (the default of the host): the catenary steps with the
  head position/velocity at t_n, its new contact force at t_{n+1} is handed to the pantograph,
  which then steps; or Jacobi (both step from the values at t_n). Communication points
  t_n = t0 + n h (computed, not accumulated);
* statistics: examples/cosim_common.py (the host's definitions, in numpy/scipy).

Example (the short 3-span line used by tests/python/test_interop.py, about a minute):

    python examples/fmpy_cosim.py --line examples/lines/short-3span.toml --stop-time 1.3 \
        --analysis-start 55 --analysis-end 110 --out out/fmpy-short

The full EN 50318 case (10 spans, central spans 5 and 6; many minutes):

    python examples/fmpy_cosim.py --stop-time 4.0 --out out/fmpy-en50318

`--compare out/host/stats.json` prints the differences from a `contactline run` result.
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim_common import (  # noqa: E402  (shared with the Ecos and libcosim scripts)
    STATIC_CONTACT_FORCE,
    STATIC_FORCE_INPUT,
    Record,
    Unit,
    argument_parser,
    chosen_fmus,
    parse_assignments,
    report,
    resolve_line,
    set_speed,
    step_count,
)


@dataclass
class Settings:
    catenary: Path
    pantograph: Path
    line: str | None = None
    speed_kmh: float = 320.0
    start_time: float = 0.0
    stop_time: float = 4.0
    step: float = 5e-4
    master: str = "gauss-seidel"
    offset_m: float = 0.0
    catenary_parameters: dict = field(default_factory=dict)
    pantograph_parameters: dict = field(default_factory=dict)
    progress: bool = True


def run(settings: Settings) -> Record:
    speed = settings.speed_kmh / 3.6
    cat = Unit(settings.catenary, "catenary")
    pan = Unit(settings.pantograph, "pantograph")
    try:
        set_speed(cat, "speed", speed)
        cat.set_value("pantograph_count", 1)
        cat.set_value("pantograph[1].offset", settings.offset_m)
        parameters = dict(settings.catenary_parameters)
        if settings.line is not None:
            parameters["line"] = settings.line
        for name, value in parameters.items():
            cat.set_value(name, value)
        set_speed(pan, "speed", speed)
        for name, value in settings.pantograph_parameters.items():
            pan.set_value(name, value)
        pan.enter_initialization(settings.start_time, settings.stop_time)
        if STATIC_FORCE_INPUT not in parameters and pan.has(STATIC_CONTACT_FORCE):
            static = pan.get_reals([pan.vr(STATIC_CONTACT_FORCE)])[0]
            cat.set_value(STATIC_FORCE_INPUT, static)
        cat.enter_initialization(settings.start_time, settings.stop_time)

        cat_in = [cat.vr("pantograph[1].head_position"), cat.vr("pantograph[1].head_velocity")]
        cat_out = [cat.vr("pantograph[1].contact_force"), cat.vr("pantograph[1].x")]
        pan_in = [pan.vr("contact_force")]
        pan_out = [pan.vr("head_position"), pan.vr("head_velocity")]

        # Initialisation exchange, as the host: read all, then each unit in order gets inputs.
        force, x = cat.get_reals(cat_out)
        head = pan.get_reals(pan_out)
        cat.set_reals(cat_in, head)
        force, x = cat.get_reals(cat_out)
        pan.set_reals(pan_in, [force])
        head = pan.get_reals(pan_out)
        cat.exit_initialization()
        pan.exit_initialization()

        supports = cat.get_int("support_count") if cat.has("support_count") else 0
        support_x = np.array(cat.get_reals([cat.vr(f"support[{j + 1}].x") for j in range(supports)]))
        uplift_vrs = [cat.vr(f"support[{j + 1}].uplift") for j in range(supports)]

        steps = step_count(settings.start_time, settings.stop_time, settings.step)
        rows = np.zeros((steps + 1, 5))
        uplift = np.zeros((steps + 1, supports))

        def sample(n: int, t: float) -> None:
            rows[n] = (t, force, head[0], x, head[1])
            if supports:
                uplift[n] = cat.get_reals(uplift_vrs)

        force, x = cat.get_reals(cat_out)
        head = pan.get_reals(pan_out)
        sample(0, settings.start_time)
        began = time.perf_counter()
        report_every = max(1, steps // 20)
        for n in range(steps):
            t = settings.start_time + n * settings.step
            if settings.master == "jacobi":
                cat.set_reals(cat_in, head)
                pan.set_reals(pan_in, [force])
                cat.step(t, settings.step)
                pan.step(t, settings.step)
                force, x = cat.get_reals(cat_out)
                head = pan.get_reals(pan_out)
            else:  # gauss-seidel, catenary first
                cat.set_reals(cat_in, head)
                cat.step(t, settings.step)
                force, x = cat.get_reals(cat_out)
                pan.set_reals(pan_in, [force])
                pan.step(t, settings.step)
                head = pan.get_reals(pan_out)
            if not (math.isfinite(force) and all(map(math.isfinite, head))):
                raise RuntimeError(f"non-finite coupling value at t = {t + settings.step} s")
            sample(n + 1, settings.start_time + (n + 1) * settings.step)
            if settings.progress and ((n + 1) % report_every == 0 or n + 1 == steps):
                elapsed = time.perf_counter() - began
                simulated = (n + 1) * settings.step
                print(
                    f"\r  t = {simulated:7.3f} s  x = {x:8.2f} m  F = {force:7.1f} N  "
                    f"{elapsed / simulated:6.1f} x real time",
                    end="",
                    file=sys.stderr,
                    flush=True,
                )
        wall = time.perf_counter() - began
        if settings.progress:
            print(file=sys.stderr)
    finally:
        cat.close()
        pan.close()
    return Record.from_rows(rows, support_x, uplift, wall)


def main(argv: list[str] | None = None) -> int:
    parser = argument_parser(__doc__, fmi_versions=(2, 3), default_version=3)
    parser.add_argument("--master", choices=("gauss-seidel", "jacobi"), default="gauss-seidel")
    args = parser.parse_args(argv)
    catenary, pantograph = chosen_fmus(args)
    settings = Settings(
        catenary=catenary,
        pantograph=pantograph,
        line=resolve_line(args.line),
        speed_kmh=args.speed,
        start_time=args.start_time,
        stop_time=args.stop_time,
        step=args.step,
        master=args.master,
        offset_m=args.offset,
        catenary_parameters=parse_assignments(args.catenary_parameter),
        pantograph_parameters=parse_assignments(args.pantograph_parameter),
        progress=not args.quiet,
    )
    record = run(settings)
    host = "fmpy " + __import__("fmpy").__version__
    return report(args, record, host, settings.master, (catenary, pantograph))


if __name__ == "__main__":
    sys.exit(main())
