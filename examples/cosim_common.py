"""What the three third-party co-simulation scripts (fmpy_cosim.py, ecospy_cosim.py,
libcosimpy_cosim.py) share: FMU paths, the command line, the system's parameters, the
pantograph's static force, the record, the EN 50318 statistics (numpy/scipy, independent of the
Rust code) and the output files.

Statistics, as the host computes them: the analysis section is chosen by the pantograph position
(the catenary output `pantograph[1].x`, samples with start <= x < end); zero-phase 4th-order
Butterworth applied forward and backward (scipy `sosfiltfilt`, odd extension of
max(3 (2 n_sections + 1), ceil(3 fs / fc)) samples, as the host), whole record filtered before the
window is cut; Fm = mean of the 0-20 Hz force, sigma = its POPULATION standard deviation,
Fm +/- 3 sigma, actual max/min of the filtered force, band sigma 0-2, 0-5 (low-pass) and 5-20 Hz
(high-pass at 5 Hz, then low-pass at 20 Hz), loss of contact = share of samples with unfiltered
F <= 0, maximum support uplift over time of the supports inside [start, end]. `--filter
brick-wall` uses an ideal FFT mask over the whole record instead.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from dataclasses import dataclass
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
STATIC_FORCE_INPUT = "pantograph[1].static_force"
COMPARED = ["mean_N", "std_N", "std_0_2_N", "std_0_5_N", "std_5_20_N", "max_N", "min_N"]


# --------------------------------------------------------------------------------------------
# FMUs
# --------------------------------------------------------------------------------------------


def default_fmu(version: int, model: str) -> Path:
    """target/fmu/fmi<version>/<model>.fmu, where `cargo xtask fmus` packages them."""
    return FMU_DIR / f"fmi{version}" / f"{model}.fmu"


def require_fmu(path: Path) -> Path:
    """`path`, absolute; exits with a clear message when it is not a file."""
    path = Path(path)
    if not path.is_file():
        raise SystemExit(f"error: FMU not found: {path} (build the FMUs with `cargo xtask fmus`)")
    return path.resolve()


class Unit:
    """An instantiated co-simulation FMU through fmpy (FMI 2.0 or 3.0), by variable name."""

    def __init__(self, path: Path, instance_name: str):
        self.path = require_fmu(path)
        self.name = instance_name
        self.md = read_model_description(str(self.path))
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.unzip_dir = extract(str(self.path))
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
# Command line and set-up
# --------------------------------------------------------------------------------------------


def argument_parser(doc: str, fmi_versions: tuple[int, ...], default_version: int) -> argparse.ArgumentParser:
    """The options every script takes; `--fmi-version` only when more than one version is offered."""
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    if len(fmi_versions) > 1:
        parser.add_argument(
            "--fmi-version", type=int, choices=fmi_versions, default=default_version, help="FMI version of the default FMUs"
        )
    fmus = f"target/fmu/fmi{'<V>' if len(fmi_versions) > 1 else default_version}"
    parser.add_argument("--catenary", type=Path, help=f"Catenary FMU (default {fmus}/Catenary.fmu)")
    parser.add_argument("--pantograph", type=Path, help="pantograph FMU (default .../PantographLumped.fmu)")
    parser.add_argument("--line", help="catenary `line`: built-in name (en50318) or path to a line TOML")
    parser.add_argument("--speed", type=float, default=320.0, help="train speed, km/h (default 320)")
    parser.add_argument("--start-time", type=float, default=0.0, help="s")
    parser.add_argument("--stop-time", type=float, default=4.0, help="s (default 4.0: the EN 50318 case)")
    parser.add_argument("--step", type=float, default=5e-4, help="communication step, s (default 5e-4)")
    parser.add_argument("--offset", type=float, default=0.0, help="pantograph start x on the line, m")
    parser.add_argument("--analysis-start", type=float, default=220.0, help="m (default 220: spans 5-6)")
    parser.add_argument("--analysis-end", type=float, default=330.0, help="m (default 330)")
    parser.add_argument("--filter", choices=("butterworth", "brick-wall"), default="butterworth")
    parser.add_argument("--catenary-parameter", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--pantograph-parameter", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--out", type=Path, help="write stats.json and timeseries.csv here")
    parser.add_argument("--compare", type=Path, metavar="STATS_JSON", help="stats.json (e.g. the host's) to compare with")
    parser.add_argument("--quiet", action="store_true")
    return parser


def chosen_fmus(args: argparse.Namespace) -> tuple[Path, Path]:
    """(catenary, pantograph): the given FMUs or the packaged ones of `--fmi-version`, checked."""
    version = getattr(args, "fmi_version", 2)
    catenary = args.catenary or default_fmu(version, "Catenary")
    pantograph = args.pantograph or default_fmu(version, "PantographLumped")
    return require_fmu(catenary), require_fmu(pantograph)


def parse_assignments(items: list[str]) -> dict:
    """NAME=VALUE strings as a dict of strings."""
    parsed = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep:
            raise SystemExit(f"error: parameter '{item}' is not NAME=VALUE")
        parsed[name.strip()] = value.strip()
    return parsed


def resolve_line(line: str | None) -> str | None:
    """A line file made absolute (the FMU resolves paths against its own working directory);
    a built-in name unchanged."""
    if line is not None and (line.endswith(".toml") or "/" in line):
        return str(Path(line).resolve())
    return line


def step_count(start: float, stop: float, step: float) -> int:
    """Number of communication steps; exits unless (stop - start) is a whole number of steps."""
    steps = round((stop - start) / step)
    if steps < 1 or abs(steps * step - (stop - start)) > 1e-9:
        raise SystemExit("error: (stop time - start time) must be a whole number of steps")
    return steps


def system_parameters(args: argparse.Namespace, pantograph_fmu: Path) -> tuple[dict, dict]:
    """(catenary, pantograph) parameters of the one-pantograph system for a master that takes
    them as start values: speed in m/s, `pantograph_count` = 1, the offset, the line, the user's
    parameters as numbers, and the pantograph's calculated static force as the catenary's
    `pantograph[1].static_force`, so both FMUs start in static equilibrium."""
    speed = args.speed / 3.6
    pantograph = {k: float(v) for k, v in parse_assignments(args.pantograph_parameter).items()}
    pantograph.setdefault("speed", speed)
    catenary: dict = {"speed": speed, "pantograph_count": 1, "pantograph[1].offset": args.offset}
    if args.line is not None:
        catenary["line"] = resolve_line(args.line)
    for name, value in parse_assignments(args.catenary_parameter).items():
        catenary[name] = value if name == "line" else float(value)
    if STATIC_FORCE_INPUT not in catenary:
        static = pantograph_static_force(pantograph_fmu, speed, pantograph)
        if static is not None:
            catenary[STATIC_FORCE_INPUT] = static
    return catenary, pantograph


# --------------------------------------------------------------------------------------------
# The record and the statistics (numpy/scipy, independent of the Rust code)
# --------------------------------------------------------------------------------------------


@dataclass
class Record:
    """Samples at the communication points t_0 .. t_N (SI units)."""

    time: np.ndarray
    contact_force: np.ndarray
    head_position: np.ndarray
    position: np.ndarray
    support_x: np.ndarray
    support_uplift: np.ndarray  # (samples, supports)
    wall_time_s: float
    head_velocity: np.ndarray | None = None  # when the master reads it

    @classmethod
    def from_rows(cls, rows: np.ndarray, support_x: np.ndarray, support_uplift: np.ndarray, wall_time_s: float):
        """From sample rows (time, contact force, head position, x[, head velocity])."""
        return cls(
            time=rows[:, 0],
            contact_force=rows[:, 1],
            head_position=rows[:, 2],
            position=rows[:, 3],
            support_x=support_x,
            support_uplift=support_uplift,
            wall_time_s=wall_time_s,
            head_velocity=rows[:, 4] if rows.shape[1] > 4 else None,
        )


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


def compare(ours: dict, reference: dict) -> list[tuple[str, float, float, float]]:
    """(key, ours, reference, difference in % of the reference) for the main statistics."""
    return [(k, ours[k], reference[k], 100.0 * (ours[k] - reference[k]) / abs(reference[k])) for k in COMPARED]


# --------------------------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------------------------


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


def write_results(out: Path, record: Record, header: dict, stats: dict) -> None:
    """timeseries.csv (every sample, full precision) and stats.json (`header` + the statistics
    of the one pantograph, named "leading" as in the host's default scenario)."""
    out.mkdir(parents=True, exist_ok=True)
    names = ["time_s", "contact_force_N", "head_position_m"]
    columns = [record.time, record.contact_force, record.head_position]
    if record.head_velocity is not None:
        names.append("head_velocity_m_s")
        columns.append(record.head_velocity)
    names.append("x_m")
    columns.append(record.position)
    names += [f"support[{j + 1}].uplift_m" for j in range(record.support_uplift.shape[1])]
    with open(out / "timeseries.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        writer.writerows(np.column_stack(columns + [record.support_uplift]).tolist())
    document = dict(header)
    document["pantographs"] = [dict(name="leading", **stats)]
    (out / "stats.json").write_text(json.dumps(document, indent=2) + "\n")


def report(args: argparse.Namespace, record: Record, host: str, master: str, fmus: tuple[Path, Path]) -> int:
    """Statistics of `record` over the analysis section; prints them (unless --quiet), writes
    --out and prints the differences from --compare. Returns the exit code."""
    stats = contact_statistics(
        record.contact_force,
        record.position,
        1.0 / args.step,
        args.analysis_start,
        args.analysis_end,
        args.filter,
        record.support_uplift,
        record.support_x,
    )
    simulated = record.time[-1] - record.time[0]
    header = {
        "host": host,
        "speed_kmh": args.speed,
        "simulated_time_s": simulated,
        "wall_time_s": record.wall_time_s,
        "master": master,
        "step_s": args.step,
        "filter": args.filter,
        "analysis_m": [args.analysis_start, args.analysis_end],
    }
    if not args.quiet:
        print(
            f"{host}: {' + '.join(f'{p.parent.name}/{p.name}' for p in fmus)}, {master}, h = {args.step} s, "
            f"{simulated:.3f} s simulated in {record.wall_time_s:.1f} s "
            f"({record.wall_time_s / simulated:.1f} x real time)"
        )
        print(f"statistics over {args.analysis_start}..{args.analysis_end} m ({args.filter}):")
        print_statistics(stats)
    if args.out:
        write_results(args.out, record, header, stats)
    if args.compare:
        reference = json.loads(args.compare.read_text())["pantographs"][0]
        print(f"difference from {args.compare}:")
        for key, ours, theirs, percent in compare(stats, reference):
            print(f"  {key:<12} {ours:10.3f} {theirs:10.3f} {percent:+8.4f} %")
    return 0
