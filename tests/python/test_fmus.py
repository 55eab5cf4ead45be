"""fmpy 0.3.32 as a third-party host: every packaged FMU validates with zero problems and
simulates; the PantographLumped response to a contact-force step matches the Rust model's own
result (tests/python/reference/PantographLumped_step.csv, checked against the model by
tests/pantograph_reference_output.rs)."""

import math

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, ROOT, packaged_fmus

FMUS = packaged_fmus()
IDS = [f"{model}-fmi{version}" for model, version, _ in FMUS]


def test_every_model_is_packaged_for_both_versions(fmu_dir):
    models = {model for model, _, _ in FMUS}
    assert "PantographLumped" in models
    for model in models:
        for version in (2, 3):
            assert (fmu_dir / f"fmi{version}" / f"{model}.fmu").is_file(), (model, version)


@pytest.mark.parametrize("model,version,path", FMUS, ids=IDS)
def test_fmpy_validate_reports_no_problems(model, version, path):
    problems = validate_fmu(str(path))
    assert problems == [], "\n".join(problems)
    description = read_model_description(str(path))
    assert description.fmiVersion == f"{version}.0"
    assert description.coSimulation.modelIdentifier == model
    assert description.coSimulation.canGetAndSetFMUstate
    assert description.coSimulation.canSerializeFMUstate


@pytest.mark.parametrize("model,version,path", FMUS, ids=IDS)
def test_fmpy_simulates_the_default_experiment(model, version, path):
    result = simulate_fmu(str(path), fmi_type="CoSimulation")
    assert len(result) > 10
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name


STEP_TIME = 0.1005  # same scenario as tests/pantograph_reference_output.rs
STEP_FORCE = 20.0
STOP_TIME = 0.6


def load_reference():
    path = ROOT / "tests" / "python" / "reference" / "PantographLumped_step.csv"
    return np.genfromtxt(path, delimiter=",", names=True)


@pytest.mark.parametrize("version", [2, 3])
def test_pantograph_step_response_matches_the_rust_model(version):
    path = FMU_DIR / f"fmi{version}" / "PantographLumped.fmu"
    static = 169.0
    signal = np.array(
        [(0.0, static), (STEP_TIME, static), (STEP_TIME, static + STEP_FORCE), (STOP_TIME, static + STEP_FORCE)],
        dtype=[("time", np.float64), ("contact_force", np.float64)],
    )
    outputs = ["head_position", "head_velocity", "m1_position", "m2_position"]
    result = simulate_fmu(
        str(path), fmi_type="CoSimulation", stop_time=STOP_TIME, output_interval=1e-3, input=signal, output=outputs
    )
    reference = load_reference()
    peak = max(np.max(np.abs(reference[name])) for name in outputs)
    worst = 0.0
    matched = 0
    for row in reference:
        hits = np.nonzero(np.abs(result["time"] - row["time"]) < 1e-9)[0]
        if len(hits) == 0:
            continue
        matched += 1
        got = result[hits[-1]]
        for name in outputs:
            worst = max(worst, abs(got[name] - row[name]))
    print(f"FMI {version}: {matched} samples, max |fmpy - Rust| = {worst:.3e} (peak {peak:.3e})")
    assert matched >= 590, matched
    assert peak > 1e-3
    assert worst <= 1e-9 * peak, worst


def test_fmpy_rollback_with_fmu_state():
    """A master's rollback through fmpy's FMU3Slave: get state, step, set state, step again."""
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave

    path = FMU_DIR / "fmi3" / "PantographLumped.fmu"
    description = read_model_description(str(path))
    vrs = {v.name: v.valueReference for v in description.modelVariables}
    fmu = FMU3Slave(
        guid=description.instantiationToken,
        unzipDirectory=extract(str(path)),
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName="rollback",
    )
    fmu.instantiate()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    fmu.setFloat64([vrs["contact_force"]], [200.0])
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    state = fmu.getFMUState()
    fmu.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01)
    first = fmu.getFloat64([vrs["head_position"]])[0]
    fmu.setFMUState(state)
    fmu.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01)
    again = fmu.getFloat64([vrs["head_position"]])[0]
    serialized = fmu.serializeFMUState(state)
    restored = fmu.deserializeFMUState(serialized)
    fmu.setFMUState(restored)
    fmu.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01)
    third = fmu.getFloat64([vrs["head_position"]])[0]
    fmu.freeFMUState(state)
    fmu.freeFMUState(restored)
    fmu.terminate()
    fmu.freeInstance()
    assert first == again == third
    assert first < 0.0 and not math.isnan(first)
