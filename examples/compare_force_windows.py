#!/usr/bin/env python3
"""Compare one pantograph's contact force in two runs of the same scenario (two
`timeseries.csv` files written by `contactline run`) window by window along the track: the
rms difference of the 0-20 Hz force (4th-order Butterworth, forward and backward, as the
host's statistics filter) and each run's largest filtered force, per window of --window m.

    python3 examples/compare_force_windows.py RUN/timeseries.csv REFERENCE/timeseries.csv \
        --pantograph trailing [--window 100] [--labels A B]

Used in docs/performance.md for the split catenary model against the nonlinear one on the
378 km/h line. Needs numpy and scipy.
"""

import argparse
import sys

import numpy as np
from scipy.signal import butter, sosfiltfilt


def load(path, pantograph):
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    try:
        t = header.index("time_s")
        force = header.index(f"{pantograph}.contact_force_N")
        x = header.index(f"{pantograph}.x_m")
    except ValueError:
        names = sorted({h.split(".")[0] for h in header if h.endswith(".contact_force_N")})
        sys.exit(f"{path}: no pantograph {pantograph!r} (it has {', '.join(names)})")
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=(t, force, x), ndmin=2)
    return data[:, 0], data[:, 1], data[:, 2]


def filtered(t, force, cutoff_hz=20.0):
    step = float(np.median(np.diff(t)))
    sos = butter(4, cutoff_hz, fs=1.0 / step, output="sos")
    return sosfiltfilt(sos, force)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run")
    parser.add_argument("reference")
    parser.add_argument("--pantograph", required=True)
    parser.add_argument("--window", type=float, default=100.0, help="window length, m")
    parser.add_argument("--labels", nargs=2, default=["run", "reference"])
    args = parser.parse_args()
    if not np.isfinite(args.window) or args.window <= 0:
        sys.exit("--window must be a positive length in m")
    t_a, f_a, x_a = load(args.run, args.pantograph)
    t_b, f_b, x_b = load(args.reference, args.pantograph)
    n = min(len(t_a), len(t_b))
    if n < 10 or not np.allclose(t_a[:n], t_b[:n]) or not np.allclose(x_a[:n], x_b[:n]):
        sys.exit("the two runs do not share their time and position samples")
    a, b, x = filtered(t_a[:n], f_a[:n]), filtered(t_b[:n], f_b[:n]), x_a[:n]
    la, lb = args.labels
    print(f"| x (m) | rms difference (N) | max {la} (N) | max {lb} (N) |")
    print("|---|---:|---:|---:|")
    start = np.floor(x.min() / args.window) * args.window
    while start < x.max():
        inside = (x >= start) & (x < start + args.window)
        if inside.sum() > 1:
            rms = float(np.sqrt(np.mean((a[inside] - b[inside]) ** 2)))
            print(
                f"| {start:.0f}–{start + args.window:.0f} | {rms:.1f} | "
                f"{a[inside].max():.1f} | {b[inside].max():.1f} |"
            )
        start += args.window


if __name__ == "__main__":
    main()
