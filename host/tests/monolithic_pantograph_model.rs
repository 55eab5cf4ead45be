//! `run --monolithic` runs the one pantograph model it has in-process (the lumped one) and
//! refuses any other pantograph FMU by name, before anything is written: it never runs the
//! lumped model in the place of the one the scenario names.

mod support;
use support::{contactline, entries, packaged_fmu};

use contactline::monolithic::{self, MonolithicError};
use contactline::scenario::Scenario;

#[test]
fn monolithic_run_refuses_the_multibody_pantograph_fmu_by_name() {
    let cwd = tempfile::tempdir().unwrap();
    let multibody = packaged_fmu("fmi3", "PantographMultibody");
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--quiet",
            "--monolithic",
            "--pantograph",
            multibody.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("pantograph 'leading' is model 'PantographMultibody'")
            && stderr.contains("only the lumped pantograph (PantographLumped) in-process"),
        "{stderr}"
    );
    assert!(entries(cwd.path()).is_empty(), "{:?}", entries(cwd.path()));
}

#[test]
fn monolithic_run_refuses_a_missing_fmu_it_cannot_name() {
    let mut scenario = Scenario::builtin_default().unwrap();
    scenario.pantographs[0].fmu = "nowhere/ThirdParty.fmu".into();
    let error = monolithic::run(&scenario, &mut |_: usize, _: usize, _: f64| {}).unwrap_err();
    assert!(
        matches!(error, MonolithicError::PantographModel { .. })
            && error
                .to_string()
                .contains("is a file that does not exist, so its model is not known"),
        "{error}"
    );
}

#[test]
fn monolithic_run_takes_the_lumped_pantograph_fmu() {
    for version in ["fmi2", "fmi3"] {
        let mut scenario = Scenario::builtin_default().unwrap();
        scenario.pantographs[0].fmu = packaged_fmu(version, "PantographLumped");
        scenario.simulation.stop_time_s = 2.0 * scenario.simulation.step_s;
        let outcome = monolithic::run(&scenario, &mut |_: usize, _: usize, _: f64| {}).unwrap();
        assert_eq!((outcome.failure, outcome.completed_steps), (None, 2));
    }
}
