#!/usr/bin/env python3
"""Run a contactline study on a Dask cluster: one task per case.

    python3 examples/dask_sweep.py STUDY --out DIR [--scheduler ADDRESS] [--workers N] [--resume]

Each task runs its case exactly as `contactline sweep` does, with the same command
(`contactline sweep STUDY --out TMP --case K`, in a temporary folder on the worker), and sends
the case folder's files back; this script writes them to DIR/cases/<id>/ and finally runs
`contactline sweep STUDY --out DIR --collect`, which writes the same cases.csv, plots and
report.md as a local sweep. Without --scheduler a LocalCluster with --workers processes (one
thread each) is started on this machine. docs/study-378.md explains a cluster of several
machines (every worker needs the contactline binary, the FMUs and the study's files at the
same paths as here; results travel back through Dask, no shared file system is needed).

DIR is claimed and the study checked by `contactline sweep STUDY --out DIR --list` before any
task is submitted: bad study files and folders of another study are refused with the reason,
and with --resume the cases already finished in DIR are not run again.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def default_contactline() -> str:
    """$CONTACTLINE, else the release binary of this checkout, else `contactline` on PATH."""
    if "CONTACTLINE" in os.environ:
        return os.environ["CONTACTLINE"]
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    binary = target / "release" / "contactline"
    if binary.is_file():
        return str(binary)
    return shutil.which("contactline") or str(binary)


def run_case(contactline: str, study: str, index: int, case_id: str) -> dict:
    """One Dask task: run case `index` in a scratch folder and return its files."""
    scratch = Path(tempfile.mkdtemp(prefix=f"contactline-{case_id}-"))
    try:
        proc = subprocess.run(
            [contactline, "sweep", study, "--out", str(scratch), "--case", str(index)],
            stdin=subprocess.DEVNULL,
            capture_output=True,
            text=True,
        )
        case_dir = scratch / "cases" / case_id
        files = {}
        if case_dir.is_dir():
            for path in sorted(case_dir.rglob("*")):
                if path.is_file():
                    files[str(path.relative_to(case_dir))] = path.read_bytes()
        return {
            "index": index,
            "id": case_id,
            "returncode": proc.returncode,
            "stderr": proc.stderr[-4000:],
            "files": files,
        }
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def store(out: Path, result: dict) -> str | None:
    """Writes a task's files to out/cases/<id>/; returns the error of a failed case."""
    case_dir = out / "cases" / result["id"]
    if case_dir.exists():
        shutil.rmtree(case_dir)
    case_dir.mkdir(parents=True)
    for name, data in result["files"].items():
        target = case_dir / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    (out / "cases" / f"{result['id']}.log").write_text(result["stderr"])
    if result["returncode"] == 0 and "stats.json" in result["files"]:
        return None
    failed = case_dir / "FAILED"
    if not failed.exists():
        tail = result["stderr"].strip().splitlines()
        failed.write_text(
            f"the case process ended with exit code {result['returncode']} without a result"
            f"{': ' + tail[-1] if tail else ''}\n"
        )
    return failed.read_text().strip()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("study", type=Path, help="study file (TOML)")
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    parser.add_argument("--scheduler", help="Dask scheduler address, e.g. tcp://10.0.0.5:8786")
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster processes (default 2)")
    parser.add_argument("--resume", action="store_true", help="continue a sweep in --out")
    parser.add_argument("--contactline", default=default_contactline(), help="contactline binary")
    args = parser.parse_args(argv)

    study = str(args.study.resolve())
    out = args.out.resolve()
    listing = [args.contactline, "sweep", study, "--out", str(out), "--list"]
    if args.resume:
        listing.append("--resume")
    proc = subprocess.run(listing, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        return 2
    cases = [json.loads(line) for line in proc.stdout.splitlines() if line.strip()]
    pending = [c for c in cases if c["state"] != "done"]
    print(f"{len(cases)} cases, {len(cases) - len(pending)} already done, {len(pending)} to run")

    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
        client = Client(cluster)
    failed = []
    try:
        futures = [
            client.submit(run_case, args.contactline, study, c["index"], c["id"], pure=False)
            for c in pending
        ]
        done = 0
        for future in as_completed(futures):
            result = future.result()
            error = store(out, result)
            done += 1
            if error:
                failed.append((result["id"], error))
                print(f"case {result['id']} failed: {error}", file=sys.stderr)
            print(f"{done}/{len(pending)} cases finished, {len(failed)} failed", flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    collect = subprocess.run([args.contactline, "sweep", study, "--out", str(out), "--collect"])
    if collect.returncode != 0:
        return collect.returncode
    if failed:
        print(f"{len(failed)} of {len(cases)} cases failed; rerun them with --resume", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
