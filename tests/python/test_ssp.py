"""The SSP package of `contactline export-ssp` opened whole by third-party system simulators.

The short case examples/scenarios/short-3span-ssp.toml (the EN 50318 line shortened to 3 spans,
320 km/h, 0.5 ms, 0.6 s, section 10-50 m, Jacobi with the sample hold) is exported with the
FMI 2.0 FMUs, and for Ecos also with the FMI 3.0 ones; Ecos (ecospy,
`EcosSimulation(step, ssp_path=...)`) and OSP libcosim (libcosimpy,
`CosimExecution.from_ssp_file`) run the package through examples/ssp_cosim.py, and their
statistics must agree with `contactline run PACKAGE.ssp` (the same master) within the
tolerance of tests/reference/tolerances.toml [ssp]. Run with -s to see the table of
docs/ssp.md.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

from conftest import FMU_DIR, ROOT

sys.path.insert(0, str(ROOT / "examples"))
import cosim_common  # noqa: E402

SCENARIO = ROOT / "examples" / "scenarios" / "short-3span-ssp.toml"
TOLERANCES = tomllib.loads((ROOT / "tests" / "reference" / "tolerances.toml").read_text())["ssp"]


class Packages:
    """The short case exported once per FMI version, and `contactline run` of each package."""

    def __init__(self, binary: Path, root: Path):
        self.binary, self.root, self.cache = binary, root, {}

    def get(self, version: int) -> tuple[Path, dict]:
        if version not in self.cache:
            self.cache[version] = self._export_and_run(version)
        return self.cache[version]

    def _export_and_run(self, version: int) -> tuple[Path, dict]:
        fmus = {model: FMU_DIR / f"fmi{version}" / f"{model}.fmu" for model in ("Catenary", "PantographLumped")}
        for path in fmus.values():
            if not path.is_file():
                pytest.fail(f"{path} is missing: run `cargo xtask fmus` first")
        path = self.root / f"short-3span-fmi{version}.ssp"
        # The scenario names the FMI 2.0 FMUs; the overrides swap in those of `version`.
        command = [str(self.binary), "export-ssp", str(SCENARIO), "--out", str(path)]
        command += ["--catenary", str(fmus["Catenary"]), "--pantograph", str(fmus["PantographLumped"])]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            pytest.fail(f"export-ssp failed (exit {done.returncode}):\n{done.stderr[-3000:]}")
        with zipfile.ZipFile(path) as archive:
            names = set(archive.namelist())
        assert {"SystemStructure.ssd", "resources/Catenary.fmu", "resources/short-3span.toml"} <= names, names
        out = self.root / f"host-fmi{version}"
        done = subprocess.run([str(self.binary), "run", str(path), "--out", str(out), "--quiet"], capture_output=True, text=True)
        if done.returncode != 0:
            pytest.fail(f"contactline run {path.name} failed (exit {done.returncode}):\n{done.stderr[-3000:]}")
        stats = json.loads((out / "stats.json").read_text())
        assert stats["master"] == "jacobi"
        return path, stats


@pytest.fixture(scope="session")
def packages(host_binary, tmp_path_factory) -> Packages:
    return Packages(host_binary, tmp_path_factory.mktemp("ssp"))


# libcosim (libcosimpy 0.0.6) loads no FMI 3.0 FMU; Ecos runs both versions.
@pytest.mark.parametrize("tool, version", [("ecospy", 2), ("ecospy", 3), ("libcosimpy", 2)])
def test_third_party_tool_runs_the_package_like_the_host(tool, version, packages, tmp_path):
    package, host_stats = packages.get(version)
    out = tmp_path / tool
    # A subprocess: a crash in a third-party library must not take pytest down.
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "ssp_cosim.py"), str(package), "--tool", tool, "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
    )
    if done.returncode != 0:
        pytest.fail(f"ssp_cosim.py --tool {tool} failed (exit {done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}")
    stats = json.loads((out / "stats.json").read_text())
    assert stats["simulated_time_s"] == pytest.approx(0.6, abs=1e-9)
    ours, host = stats["pantographs"][0], host_stats["pantographs"][0]
    # A real dynamic case, not a flat line that agrees trivially.
    assert host["std_N"] > 5.0 and host["max_N"] - host["min_N"] > 30.0, host
    rows = cosim_common.compare(ours, host)
    cells = " | ".join(f"{percent:+.0e}" for _, _, _, percent in rows)
    print(f"\n| {tool} vs contactline run, Jacobi, FMI {version}.0 | {cells} |  ({', '.join(r[0] for r in rows)}; %)")
    limit = 100.0 * TOLERANCES["third_party_relative"]
    worst = max(rows, key=lambda r: abs(r[3]))
    assert abs(worst[3]) <= limit, f"{tool}: {worst[0]} differs by {worst[3]:.3f} % from the host (limit {limit} %)"
    assert ours["loss_of_contact_pct"] == pytest.approx(host["loss_of_contact_pct"], abs=TOLERANCES["loss_of_contact_points"])
