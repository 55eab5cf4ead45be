//! The importer on the real PantographLumped FMU (FMI 2.0 and 3.0 builds of one binary).
//! Needs `cargo xtask fmus` first; fails with that instruction otherwise.

use std::path::PathBuf;

use contactline::scenario::PantographNames;
use contactline_engine::coupling::interface::{InterfaceError, resolve_pantograph};
use contactline_engine::fmi::{Fmu, FmuError, FmuInstance, LoadOptions, Value};

fn fmu_path(version: u8) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../target/fmu/fmi{version}/PantographLumped.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo xtask fmus` first",
        path.display()
    );
    path
}

fn load(version: u8) -> Fmu {
    Fmu::load(&fmu_path(version), &LoadOptions::default()).unwrap()
}

const STEP: f64 = 5e-4;

/// Initialised instance with contact force held at `force`.
fn started(fmu: &Fmu, force: f64) -> FmuInstance {
    let mut instance = fmu.instantiate("pantograph", false).unwrap();
    instance.enter_initialization(0.0, None).unwrap();
    instance.set_f64_by_name("contact_force", force).unwrap();
    instance.exit_initialization().unwrap();
    instance
}

/// Head positions after each of `steps` steps from step number `first`.
fn head_positions(instance: &mut FmuInstance, first: usize, steps: usize) -> Vec<f64> {
    let reference = instance.variable("head_position").unwrap().value_reference;
    (first..first + steps)
        .map(|n| {
            instance.do_step(n as f64 * STEP, STEP).unwrap();
            let mut value = [0.0];
            instance.get_f64(&[reference], &mut value).unwrap();
            value[0]
        })
        .collect()
}

#[test]
fn both_versions_load_with_the_pantograph_interface() {
    for version in [2, 3] {
        let fmu = load(version);
        let md = fmu.description();
        assert_eq!(md.model_name, "PantographLumped");
        assert!(md.co_simulation.can_get_and_set_state);
        let ports =
            resolve_pantograph(md, "PantographLumped", &PantographNames::default()).unwrap();
        assert_eq!(
            md.variable("contact_force").unwrap().unit.as_deref(),
            Some("N")
        );
        assert_eq!(
            md.variable("head_velocity").unwrap().unit.as_deref(),
            Some("m/s")
        );
        assert_ne!(ports.head_position, ports.head_velocity);
    }
}

#[test]
fn held_force_gives_the_static_answer_and_fmi2_equals_fmi3() {
    // F0 = 169 N on the frame; holding 119 N on the head lets the chain rise by
    // 50/k1 + 50/k2 + 50/k3 = 50/160 + 50/15500 + 50/7000 m once the motion has died out.
    let expected = 50.0 / 160.0 + 50.0 / 15500.0 + 50.0 / 7000.0;
    let mut runs = Vec::new();
    for version in [2, 3] {
        let fmu = load(version);
        let mut instance = started(&fmu, 119.0);
        let positions = head_positions(&mut instance, 0, 60_000); // 30 s
        let last = *positions.last().unwrap();
        assert!(
            (last - expected).abs() < 1e-5,
            "FMI {version}: head at {last} m, expected {expected} m"
        );
        runs.push(positions);
    }
    assert_eq!(runs[0], runs[1], "FMI 2 and FMI 3 results differ");
}

#[test]
fn rollback_repeats_a_step_sequence_exactly() {
    for version in [2, 3] {
        let fmu = load(version);
        let mut instance = started(&fmu, 150.0);
        head_positions(&mut instance, 0, 100);
        instance.save_state().unwrap();
        let first = head_positions(&mut instance, 100, 50);
        instance.restore_state().unwrap();
        // the communication points restart at the saved time
        let again = head_positions(&mut instance, 100, 50);
        assert_eq!(first, again, "FMI {version}");
        assert_ne!(first[0], first[49], "the head moves under 150 N");
    }
}

#[test]
fn nan_input_is_an_error_naming_the_fmu_with_its_log() {
    for version in [2, 3] {
        let fmu = load(version);
        let mut instance = started(&fmu, 169.0);
        let result = instance
            .set_f64_by_name("contact_force", f64::NAN)
            .and_then(|()| instance.do_step(0.0, STEP));
        let err = result.unwrap_err();
        let text = err.to_string();
        assert!(
            matches!(err, FmuError::Status { .. }),
            "FMI {version}: {text}"
        );
        assert!(text.starts_with("FMU pantograph: fmi"), "{text}");
        assert!(text.contains("returned Error"), "{text}");
        assert!(
            text.contains("FMU log"),
            "the FMU's own message is included: {text}"
        );
        // after Error the instance refuses further steps instead of calling the FMU
        let again = instance.do_step(0.0, STEP).unwrap_err().to_string();
        assert!(again.contains("failed"), "{again}");
    }
}

#[test]
fn wrong_phase_and_unknown_names_are_reported() {
    let fmu = load(3);
    let mut instance = fmu.instantiate("p", false).unwrap();
    let err = instance.do_step(0.0, STEP).unwrap_err().to_string();
    assert_eq!(
        err,
        "FMU p: do step called while the instance is instantiated"
    );
    let err = instance
        .set_f64_by_name("no_such", 1.0)
        .unwrap_err()
        .to_string();
    assert_eq!(err, "FMU p: no variable named 'no_such'");
    let err = instance
        .set_value("static_force", &Value::Text("x".into()))
        .unwrap_err()
        .to_string();
    assert!(err.contains("cannot set 'static_force' to \"x\""), "{err}");
    instance
        .set_value("static_force", &Value::Integer(150))
        .unwrap();
}

#[test]
fn a_pantograph_fmu_without_the_interface_under_these_names_is_rejected() {
    let fmu = load(2);
    let md = fmu.description();
    let renamed = PantographNames {
        contact_force: "Fc".into(),
        ..PantographNames::default()
    };
    let err = resolve_pantograph(md, "PantographLumped.fmu", &renamed).unwrap_err();
    assert!(matches!(err, InterfaceError::Missing { .. }));
    assert!(
        err.to_string()
            .contains("does not have the pantograph interface: no variable 'Fc'"),
        "{err}"
    );
    let wrong = PantographNames {
        head_position: "static_force".into(),
        ..PantographNames::default()
    };
    let err = resolve_pantograph(md, "PantographLumped.fmu", &wrong).unwrap_err();
    assert!(matches!(err, InterfaceError::Causality { .. }), "{err}");
}

#[test]
fn unpacked_files_are_removed_when_the_fmu_is_dropped() {
    let fmu = load(3);
    let directory = fmu.unpacked_directory().to_path_buf();
    assert!(directory.join("binaries").is_dir());
    let instance = fmu.instantiate("p", false).unwrap();
    drop(fmu);
    assert!(directory.is_dir(), "instances keep the library alive");
    drop(instance);
    assert!(!directory.exists());
}
