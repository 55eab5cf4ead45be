"""Shared fixtures: the packaged FMUs under <workspace>/target/fmu (built by `cargo xtask fmus`)."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"


def packaged_fmus():
    """Every (model, fmi_version, path) packaged by `cargo xtask fmus`."""
    found = sorted(FMU_DIR.glob("fmi[23]/*.fmu"))
    return [(p.stem, int(p.parent.name[-1]), p) for p in found]


@pytest.fixture(scope="session")
def fmu_dir():
    if not packaged_fmus():
        pytest.fail(f"no FMUs under {FMU_DIR}: run `cargo xtask fmus` first")
    return FMU_DIR


@pytest.fixture(scope="session")
def host_binary() -> Path:
    """The `contactline` binary: $CONTACTLINE, else built (a no-op when current) in the cargo
    target directory ($CARGO_TARGET_DIR or <workspace>/target)."""
    if "CONTACTLINE" in os.environ:
        return Path(os.environ["CONTACTLINE"])
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    binary = target / "release" / "contactline"
    cargo = os.environ.get("CARGO", "cargo")
    try:
        build = subprocess.run(
            [cargo, "build", "--release", "-p", "contactline", "--bin", "contactline"],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
    except FileNotFoundError:
        build = None
    if build is not None and build.returncode != 0:
        pytest.fail(f"building the host failed:\n{build.stderr[-3000:]}")
    if not binary.is_file():
        pytest.fail(f"host binary {binary} not found (build it with `cargo build --release -p contactline`)")
    return binary
