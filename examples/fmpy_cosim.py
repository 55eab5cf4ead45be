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
* statistics over the analysis section chosen by the pantograph position (the catenary output
  `pantograph[1].x`, samples with start <= x < end): zero-phase 4th-order Butterworth applied
  forward and backward (scipy `sosfiltfilt`, odd extension of max(3 (2 n_sections + 1),
  ceil(3 fs / fc)) samples, as the host), whole record filtered before the window is cut;
  Fm = mean of the 0-20 Hz force, sigma = its POPULATION standard deviation, Fm +/- 3 sigma,
  actual max/min of the filtered force, band sigma 0-2, 0-5 (low-pass) and 5-20 Hz (high-pass
  at 5 Hz, then low-pass at 20 Hz), loss of contact = share of samples with unfiltered F <= 0,
  maximum support uplift over time of the supports inside [start, end]. `--filter brick-wall`
  uses an ideal FFT mask over the whole record instead.

Example (the short 3-span line used by tests/python/test_interop.py, about a minute):

    python examples/fmpy_cosim.py --line examples/lines/short-3span.toml --stop-time 1.3 \
        --analysis-start 55 --analysis-end 110 --out out/fmpy-short

The full EN 50318 case (10 spans, central spans 5 and 6; many minutes):

    python examples/fmpy_cosim.py --stop-time 4.0 --out out/fmpy-en50318

`--compare out/host/stats.json` prints the differences from a `contactline run` result.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from scipy import signal

ROOT = Path(__file__).resolve().parents[1]
FMU_DIR = ROOT / "target" / "fmu"

BUTTERWORTH_ORDER = 4
BANDS = {"0_20": (0.0, 20.0), "0_2": (0.0, 2.0), "0_5": (0.0, 5.0), "5_20": (5.0, 20.0)}
STATIC_CONTACT_FORCE = "static_contact_force"


# --------------------------------------------------------------------------------------------
# One FMU through fmpy (FMI 2.0 or 3.0 co-simulation)
# --------------------------------------------------------------------------------------------


class Unit:
    """An instantiated co-simulation FMU with access by variable name."""

    def __init__(self, path: Path, instance_name: str):
        if not Path(path).is_file():
            raise SystemExit(f"error: FMU not found: {path} (build the FMUs with `cargo xtask fmus`)")
        self.path = Path(path)
        self.name = instance_name
        self.md = read_model_description(str(path))
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.unzip_dir = extract(str(path))
        kwargs = dict(
            unzipDirectory=self.unzip_dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        if self.fmi3:
            self.fmu = FMU3Slave(guid=self.md.instantiationToken, **kwargs)
        else:
            self.fmu = FMU2Slave(guid=self.md.guid, **kwargs)
        self.fmu.instantiate()

    def has(self, name: str) -> bool:
        return name in self.variables

    def vr(self, name: str) -> int:
        try:
            return self.variables[name].valueReference
        except KeyError:
            raise SystemExit(f"error: FMU {self.path} has no variable '{name}'") from None

    def unit_of(self, name: str) -> str | None:
        return getattr(self.variables[name], "unit", None) if self.has(name) else None

    def set_value(self, name: str, value) -> None:
        """Sets a parameter or input of any basic type, converting `value` to the declared type."""
        kind = self.variables[name].type if self.has(name) else None
        vr = [self.vr(name)]
        if kind in ("Real", "Float64", "Float32"):
            (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(vr, [float(value)])
        elif kind in ("Integer", "Int32"):
            (self.fmu.setInt32 if self.fmi3 else self.fmu.setInteger)(vr, [int(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean(vr, [str(value).lower() in ("1", "true", "yes")])
        elif kind == "String":
            self.fmu.setString(vr, [str(value)])
        else:
            raise SystemExit(f"error: variable '{name}' of {self.path} has unsupported type {kind}")

    def get_reals(self, vrs: list[int]) -> list[float]:
        return (self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal)(vrs)

    def set_reals(self, vrs: list[int], values: list[float]) -> None:
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(vrs, values)

    def get_int(self, name: str) -> int:
        return (self.fmu.getInt32 if self.fmi3 else self.fmu.getInteger)([self.vr(name)])[0]

    def enter_initialization(self, start: float, stop: float) -> None:
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
        else:
            self.fmu.setupExperiment(startTime=start, stopTime=stop)
            self.fmu.enterInitializationMode()

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()

    def step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def set_speed(unit: Unit, name: str, speed_m_s: float) -> None:
    """Sets a speed parameter only when it exists and is declared in m/s (or without unit)."""
    if unit.has(name) and unit.unit_of(name) in (None, "m/s"):
        unit.set_value(name, speed_m_s)


def pantograph_static_force(pantograph_fmu: Path, speed_m_s: float, parameters: dict) -> float | None:
    """The pantograph's `static_contact_force` (calculated parameter) for these settings, read in
    initialisation mode of a throw-away instance; None if the FMU does not declare it."""
    unit = Unit(pantograph_fmu, "static-force-probe")
    try:
        set_speed(unit, "speed", speed_m_s)
        for name, value in parameters.items():
            unit.set_value(name, value)
        unit.enter_initialization(0.0, 1.0)
        if not unit.has(STATIC_CONTACT_FORCE):
            return None
        return unit.get_reals([unit.vr(STATIC_CONTACT_FORCE)])[0]
    finally:
        unit.fmu.freeInstance()


# --------------------------------------------------------------------------------------------
# Statistics (numpy/scipy, independent of the Rust code)
# --------------------------------------------------------------------------------------------


def _pad_length(n_sections: int, corner_hz: float, fs: float, n: int) -> int:
    """Odd-extension length: the host's rule, 3 filter memories but at least SciPy's default."""
    return min(max(3 * (2 * n_sections + 1), math.ceil(3.0 * fs / corner_hz)), n - 1)


def butterworth_band(x: np.ndarray, fs: float, low: float, high: float) -> np.ndarray:
    """Zero-phase band: 4th-order Butterworth low-pass at `high` (forward-backward), preceded
    by a high-pass at `low` when low > 0."""
    if low > 0.0:
        sos = signal.butter(BUTTERWORTH_ORDER, low, btype="highpass", fs=fs, output="sos")
        x = signal.sosfiltfilt(sos, x, padtype="odd", padlen=_pad_length(len(sos), low, fs, len(x)))
    sos = signal.butter(BUTTERWORTH_ORDER, high, btype="lowpass", fs=fs, output="sos")
    return signal.sosfiltfilt(sos, x, padtype="odd", padlen=_pad_length(len(sos), high, fs, len(x)))


def brickwall_band(x: np.ndarray, fs: float, low: float, high: float) -> np.ndarray:
    """Ideal FFT mask over the whole record, keeping bins with low <= f <= high."""
    spectrum = np.fft.fft(x)
    f = np.abs(np.fft.fftfreq(len(x), d=1.0 / fs))
    spectrum[(f < low) | (f > high)] = 0.0
    return np.fft.ifft(spectrum).real


def contact_statistics(
    force: np.ndarray,
    position: np.ndarray,
    fs: float,
    start_m: float,
    end_m: float,
    kind: str = "butterworth",
    support_uplift: np.ndarray | None = None,
    support_x: np.ndarray | None = None,
) -> dict:
    """EN 50318 statistics in the shape of the host's stats.json (N, %, mm)."""
    force = np.asarray(force, dtype=float)
    position = np.asarray(position, dtype=float)
    if not np.all(np.isfinite(force)):
        raise ValueError("contact force has non-finite samples")
    if position[0] > start_m or position[-1] < end_m:
        raise ValueError(
            f"the pantograph did not cover the analysis section {start_m}..{end_m} m "
            f"(it went from {position[0]:.2f} to {position[-1]:.2f} m)"
        )
    first, last = np.searchsorted(position, [start_m, end_m], side="left")
    window = slice(first, max(first, last))
    band = butterworth_band if kind == "butterworth" else brickwall_band
    filtered = band(force, fs, *BANDS["0_20"])
    section = filtered[window]
    mean, std = float(np.mean(section)), float(np.std(section))  # population sigma (ddof = 0)
    band_std = {key: float(np.std(band(force, fs, *BANDS[key])[window])) for key in ("0_2", "0_5", "5_20")}
    uplift_mm = None
    if support_uplift is not None and support_x is not None and len(support_x):
        inside = (support_x >= start_m) & (support_x <= end_m)
        if np.any(inside):
            uplift_mm = float(np.max(support_uplift[:, inside])) * 1e3
    return {
        "mean_N": mean,
        "std_N": std,
        "std_0_2_N": band_std["0_2"],
        "std_0_5_N": band_std["0_5"],
        "std_5_20_N": band_std["5_20"],
        "stat_max_N": mean + 3.0 * std,
        "stat_min_N": mean - 3.0 * std,
        "max_N": float(np.max(section)),
        "min_N": float(np.min(section)),
        "loss_of_contact_pct": 100.0 * float(np.count_nonzero(force[window] <= 0.0)) / len(section),
        "max_support_uplift_mm": uplift_mm,
        "window_samples": len(section),
    }


# --------------------------------------------------------------------------------------------
# The coupled run
# --------------------------------------------------------------------------------------------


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


@dataclass
class Record:
    time: np.ndarray
    contact_force: np.ndarray
    head_position: np.ndarray
    head_velocity: np.ndarray
    position: np.ndarray
    support_x: np.ndarray
    support_uplift: np.ndarray
    wall_time_s: float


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
        if "pantograph[1].static_force" not in parameters and pan.has(STATIC_CONTACT_FORCE):
            static = pan.get_reals([pan.vr(STATIC_CONTACT_FORCE)])[0]
            cat.set_value("pantograph[1].static_force", static)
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

        steps = round((settings.stop_time - settings.start_time) / settings.step)
        if steps < 1 or abs(steps * settings.step - (settings.stop_time - settings.start_time)) > 1e-9:
            raise SystemExit("error: (stop time - start time) must be a whole number of steps")
        rows = np.zeros((steps + 1, 5))
        uplift = np.zeros((steps + 1, supports))

        def sample(n: int, t: float) -> None:
            rows[n] = (t, force, head[0], head[1], x)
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
    return Record(
        time=rows[:, 0],
        contact_force=rows[:, 1],
        head_position=rows[:, 2],
        head_velocity=rows[:, 3],
        position=rows[:, 4],
        support_x=support_x,
        support_uplift=uplift,
        wall_time_s=wall,
    )


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def parse_assignments(items: list[str]) -> dict:
    parsed = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"error: parameter '{item}' is not NAME=VALUE")
        parsed[name.strip()] = value.strip()
    return parsed


def default_fmu(version: int, model: str) -> Path:
    return FMU_DIR / f"fmi{version}" / f"{model}.fmu"


def compare(ours: dict, reference: dict) -> list[tuple[str, float, float, float]]:
    """(key, ours, reference, difference in % of the reference) for the main statistics."""
    keys = ["mean_N", "std_N", "std_0_2_N", "std_0_5_N", "std_5_20_N", "max_N", "min_N"]
    return [(k, ours[k], reference[k], 100.0 * (ours[k] - reference[k]) / abs(reference[k])) for k in keys]


def print_statistics(stats: dict) -> None:
    labels = [
        ("mean_N", "Fm"),
        ("std_N", "sigma"),
        ("std_0_2_N", "sigma 0-2 Hz"),
        ("std_0_5_N", "sigma 0-5 Hz"),
        ("std_5_20_N", "sigma 5-20 Hz"),
        ("stat_max_N", "Fm + 3 sigma"),
        ("stat_min_N", "Fm - 3 sigma"),
        ("max_N", "actual max"),
        ("min_N", "actual min"),
        ("loss_of_contact_pct", "loss of contact %"),
        ("max_support_uplift_mm", "max support uplift mm"),
    ]
    for key, label in labels:
        value = stats[key]
        print(f"  {label:<22} {'-' if value is None else f'{value:10.3f}'}")


def write_results(out: Path, record: Record, stats: dict, settings: Settings, header: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "timeseries.csv", "w", newline="") as f:
        writer = csv.writer(f)
        names = ["time_s", "contact_force_N", "head_position_m", "head_velocity_m_s", "x_m"]
        names += [f"support[{j + 1}].uplift_m" for j in range(record.support_uplift.shape[1])]
        writer.writerow(names)
        columns = [record.time, record.contact_force, record.head_position, record.head_velocity, record.position]
        data = np.column_stack(columns + [record.support_uplift])
        writer.writerows(data.tolist())
    document = dict(header)
    document["pantographs"] = [dict(name="leading", **stats)]
    (out / "stats.json").write_text(json.dumps(document, indent=2) + "\n")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmi-version", type=int, choices=(2, 3), default=3, help="FMI version of the default FMUs")
    parser.add_argument("--catenary", type=Path, help="Catenary FMU (default target/fmu/fmi<V>/Catenary.fmu)")
    parser.add_argument("--pantograph", type=Path, help="pantograph FMU (default .../PantographLumped.fmu)")
    parser.add_argument("--line", help="catenary `line`: built-in name (en50318) or path to a line TOML")
    parser.add_argument("--speed", type=float, default=320.0, help="train speed, km/h (default 320)")
    parser.add_argument("--start-time", type=float, default=0.0, help="s")
    parser.add_argument("--stop-time", type=float, default=4.0, help="s (default 4.0: the EN 50318 case)")
    parser.add_argument("--step", type=float, default=5e-4, help="communication step, s (default 5e-4)")
    parser.add_argument("--master", choices=("gauss-seidel", "jacobi"), default="gauss-seidel")
    parser.add_argument("--offset", type=float, default=0.0, help="pantograph start x on the line, m")
    parser.add_argument("--analysis-start", type=float, default=220.0, help="m (default 220: spans 5-6)")
    parser.add_argument("--analysis-end", type=float, default=330.0, help="m (default 330)")
    parser.add_argument("--filter", choices=("butterworth", "brick-wall"), default="butterworth")
    parser.add_argument("--catenary-parameter", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--pantograph-parameter", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--out", type=Path, help="write stats.json and timeseries.csv here")
    parser.add_argument("--compare", type=Path, metavar="STATS_JSON", help="host stats.json to compare with")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)

    line = args.line
    if line is not None and (line.endswith(".toml") or "/" in line):
        line = str(Path(line).resolve())  # the FMU resolves paths against its own working directory
    settings = Settings(
        catenary=args.catenary or default_fmu(args.fmi_version, "Catenary"),
        pantograph=args.pantograph or default_fmu(args.fmi_version, "PantographLumped"),
        line=line,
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
    stats = contact_statistics(
        record.contact_force,
        record.position,
        1.0 / settings.step,
        args.analysis_start,
        args.analysis_end,
        args.filter,
        record.support_uplift,
        record.support_x,
    )
    simulated = record.time[-1] - record.time[0]
    header = {
        "host": "fmpy " + __import__("fmpy").__version__,
        "speed_kmh": settings.speed_kmh,
        "simulated_time_s": simulated,
        "wall_time_s": record.wall_time_s,
        "master": settings.master,
        "step_s": settings.step,
        "filter": args.filter,
        "analysis_m": [args.analysis_start, args.analysis_end],
    }
    if not args.quiet:
        print(
            f"fmpy: {settings.catenary.name} + {settings.pantograph.name}, {settings.master}, "
            f"h = {settings.step} s, {simulated:.3f} s simulated in {record.wall_time_s:.1f} s "
            f"({record.wall_time_s / simulated:.1f} x real time)"
        )
        print(f"statistics over {args.analysis_start}..{args.analysis_end} m ({args.filter}):")
        print_statistics(stats)
    if args.out:
        write_results(args.out, record, stats, settings, header)
    if args.compare:
        reference = json.loads(args.compare.read_text())["pantographs"][0]
        print(f"difference from {args.compare}:")
        for key, ours, theirs, percent in compare(stats, reference):
            print(f"  {key:<12} {ours:10.3f} {theirs:10.3f} {percent:+8.4f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
