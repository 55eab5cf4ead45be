#!/usr/bin/env python3
"""Run an SSP package written by `contactline export-ssp` in Ecos (PyPI `ecospy`) or OSP libcosim
(PyPI `libcosimpy`, FMI 2.0 FMUs only), record the catenary's contact force, and compute the
EN 50318 statistics with the numpy/scipy code of examples/cosim_common.py.

The tool opens the package whole: the FMUs, connections and parameter sets come from its
SystemStructure.ssd; nothing is re-coupled here. libcosim takes the step from the OSP annotation
of the default experiment, Ecos from its constructor (the same value, read here from that
annotation). Both fixed-step masters are Jacobi-type with the newest output sample held
(docs/ssp.md). The catenary's `line` parameter names the line file inside the package
(resources/...), relative to the package root; FMI gives an FMU no way to know where the package
is, so the tool runs in a directory where the package is unpacked (this script unpacks it into
a temporary directory and runs there).

Example:

    contactline export-ssp examples/scenarios/short-3span-ssp.toml --out out/short.ssp
    python examples/ssp_cosim.py out/short.ssp --tool libcosimpy --out out/short-libcosim
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import cosim_common as common  # noqa: E402  (shared with the other third-party scripts)

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSC = "{http://ssp-standard.org/SSP1/SystemStructureCommon}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
OSP = "{http://opensimulationplatform.com/SSP/OSPAnnotations}"
NANOSECONDS = 1_000_000_000


class Package:
    """What this script needs from the package: experiment, step, analysis section, the two
    component names and the catenary's parameter values."""

    def __init__(self, path: Path):
        with zipfile.ZipFile(path) as archive:
            root = ET.fromstring(archive.read("SystemStructure.ssd"))
            experiment = root.find(f"{SSD}DefaultExperiment")
            if experiment is None or "stopTime" not in experiment.attrib:
                raise SystemExit("error: the package has no DefaultExperiment stopTime")
            self.start = float(experiment.get("startTime", "0"))
            self.stop = float(experiment.get("stopTime"))
            fixed = experiment.find(f"{SSD}Annotations/{SSC}Annotation/{OSP}Algorithm/{OSP}FixedStepAlgorithm")
            if fixed is None:
                raise SystemExit("error: the package gives no step (osp:FixedStepAlgorithm baseStepSize)")
            self.step = float(fixed.get("baseStepSize"))
            run = root.find(f"{SSD}Annotations/{SSC}Annotation/{{urn:contactline:ssp}}Run")
            self.analysis = None if run is None else (float(run.get("analysisStart")), float(run.get("analysisEnd")))
            self.filter = "butterworth" if run is None else run.get("filter")
            self.speed_kmh = None if run is None else float(run.get("speedKmh"))
            components = root.findall(f"{SSD}System/{SSD}Elements/{SSD}Component")
            self.components = [c.get("name") for c in components]
            catenary = next((c for c in components if c.get("name") == "catenary"), None)
            if catenary is None:
                raise SystemExit("error: the package has no component 'catenary'")
            self.catenary_parameters = {}
            for binding in catenary.findall(f"{SSD}ParameterBindings/{SSD}ParameterBinding"):
                values = ET.fromstring(archive.read(binding.get("source")))
                for p in values.findall(f"{SSV}Parameters/{SSV}Parameter"):
                    (typed,) = list(p)
                    self.catenary_parameters[p.get("name")] = typed.get("value")
        others = [c for c in self.components if c != "catenary"]
        if len(others) != 1:
            raise SystemExit(f"error: this script records one pantograph, the package has {others}")
        self.pantograph = others[0]


def run_ecospy(package_path: Path, package: Package, steps: int) -> common.Record:
    try:
        from ecospy import EcosSimulation
    except OSError as error:  # the wheel's libecosc.so links against libtbb.so.12
        raise SystemExit(f"error: ecospy cannot load its library ({error}); install it with `apt-get install libtbb12`")
    force_id, x_id = "catenary::pantograph[1].contact_force", "catenary::pantograph[1].x"
    head_id = f"{package.pantograph}::head_position"
    with EcosSimulation(package.step, ssp_path=str(package_path)) as sim:
        sim.init(start_time=package.start, parameter_set="contactline")
        supports = sim.get_integer("catenary::support_count")
        support_x = np.array([sim.get_real(f"catenary::support[{j + 1}].x") for j in range(supports)])
        uplift_ids = [f"catenary::support[{j + 1}].uplift" for j in range(supports)]
        rows = np.zeros((steps + 1, 4))
        uplift = np.zeros((steps + 1, supports))

        def sample(n: int) -> None:
            # Ecos accumulates its time; the communication point is start + n * step.
            rows[n] = (package.start + n * package.step, sim.get_real(force_id), sim.get_real(head_id), sim.get_real(x_id))
            uplift[n] = [sim.get_real(u) for u in uplift_ids]

        sample(0)
        began = time.perf_counter()
        for n in range(steps):
            sim.step(1)
            sample(n + 1)
        wall = time.perf_counter() - began
        sim.terminate()
    return common.Record.from_rows(rows, support_x, uplift, wall)


def run_libcosimpy(package_path: Path, package: Package, steps: int) -> common.Record:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(str(package_path))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    catenary, pantograph = index["catenary"], index[package.pantograph]
    variables = {s: {v.name.decode(): v.reference for v in execution.slave_variables(s)} for s in (catenary, pantograph)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    reads = [variables[catenary]["pantograph[1].contact_force"], variables[catenary]["pantograph[1].x"]]
    head = variables[pantograph]["head_position"]
    # libcosim initialises the slaves in its first step and its observer has no values before
    # one, so the t0 sample is the static state both FMUs start in by construction (as in
    # examples/libcosimpy_cosim.py): head at 0, contact force = the static force, x = the offset.
    parameters = package.catenary_parameters
    t0 = (package.start, float(parameters["pantograph[1].static_force"]), 0.0, float(parameters.get("pantograph[1].offset", 0.0)))
    if not execution.step(1):
        raise SystemExit("error: libcosim step 1 failed")
    supports = observer.last_integer_values(catenary, [variables[catenary]["support_count"]])[0]
    support_x = np.array(observer.last_real_values(catenary, [variables[catenary][f"support[{j + 1}].x"] for j in range(supports)]))
    uplift_refs = [variables[catenary][f"support[{j + 1}].uplift"] for j in range(supports)]
    rows = np.zeros((steps + 1, 4))
    uplift = np.zeros((steps + 1, supports))

    def sample(n: int) -> None:
        force, x = observer.last_real_values(catenary, reads)
        rows[n] = (execution.status().current_time / NANOSECONDS, force, observer.last_real_values(pantograph, [head])[0], x)
        if supports:
            uplift[n] = observer.last_real_values(catenary, uplift_refs)

    rows[0] = t0
    sample(1)
    began = time.perf_counter()
    for n in range(1, steps):
        if not execution.step(1):
            raise SystemExit(f"error: libcosim step {n + 1} failed")
        sample(n + 1)
    wall = time.perf_counter() - began
    return common.Record.from_rows(rows, support_x, uplift, wall)


TOOLS = {
    "ecospy": (run_ecospy, "ecospy (Ecos fixed-step master, SSP import)", "ecos-fixed-step"),
    "libcosimpy": (run_libcosimpy, "libcosimpy (OSP libcosim fixed-step master, SSP import)", "libcosim-fixed-step"),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("package", type=Path, help="the .ssp package")
    parser.add_argument("--tool", choices=sorted(TOOLS), required=True)
    parser.add_argument("--analysis-start", type=float, help="m (default: the package's)")
    parser.add_argument("--analysis-end", type=float, help="m (default: the package's)")
    parser.add_argument("--out", type=Path, help="write stats.json and timeseries.csv here")
    parser.add_argument("--compare", type=Path, metavar="STATS_JSON", help="stats.json (e.g. the host's) to compare with")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    package_path = args.package.resolve()
    package = Package(package_path)
    if args.analysis_start is None or args.analysis_end is None:
        if package.analysis is None:
            raise SystemExit("error: the package gives no analysis section: give --analysis-start/--analysis-end")
        args.analysis_start, args.analysis_end = package.analysis
    steps = common.step_count(package.start, package.stop, package.step)
    run, host, master = TOOLS[args.tool]
    if args.out:
        args.out = args.out.resolve()
    if args.compare:
        args.compare = args.compare.resolve()
    with tempfile.TemporaryDirectory(prefix="ssp-cosim-") as unpacked, contextlib.chdir(unpacked):
        zipfile.ZipFile(package_path).extractall(unpacked)  # the tool itself reads the .ssp file
        record = run(package_path, package, steps)
    args.step, args.filter = package.step, package.filter
    args.speed = package.speed_kmh if package.speed_kmh is not None else float(package.catenary_parameters["speed"]) * 3.6
    return common.report(args, record, host, master, (package_path,))


if __name__ == "__main__":
    sys.exit(main())
