use fmi_export::{Causality, Model, ModelError, Start};

use super::{PantographMultibodyFmu, vr};

fn initialised() -> PantographMultibodyFmu {
    let mut fmu = PantographMultibodyFmu::instantiate(None).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    fmu
}

#[test]
fn every_table_start_value_is_what_the_model_holds() {
    let fmu = PantographMultibodyFmu::instantiate(None).unwrap();
    let mut parameters = 0;
    for variable in PantographMultibodyFmu::VARIABLES {
        let value = fmu.get_f64(variable.value_reference).unwrap();
        if let Some(Start::Float64(start)) = variable.start {
            assert_eq!(
                value, start,
                "{} start {start} vs model {value}",
                variable.name
            );
        }
        if variable.causality == Causality::Parameter {
            parameters += 1;
        }
    }
    assert_eq!(
        parameters, 32,
        "every PantographParameters field is in the table"
    );
}

#[test]
fn calculated_parameters_before_and_after_initialisation() {
    let mut fmu = PantographMultibodyFmu::instantiate(None).unwrap();
    let before = fmu.get_f64(vr::EQUIVALENT_FRAME_MASS).unwrap();
    assert!((before - 11.5508).abs() < 1e-3, "{before}");
    assert!((fmu.get_f64(vr::STATIC_CONTACT_FORCE).unwrap() - 167.624).abs() < 1e-9);
    // a parameter change is seen at once
    fmu.set_f64(vr::FIRST_PARAMETER + 24, 80.0).unwrap(); // static_force
    assert!((fmu.get_f64(vr::STATIC_CONTACT_FORCE).unwrap() - 177.624).abs() < 1e-9);
    fmu.exit_initialization().unwrap();
    let after = fmu.get_f64(vr::EQUIVALENT_FRAME_MASS).unwrap();
    assert!((after - before).abs() < 1e-12);
    let f2 = fmu.get_f64(vr::SECOND_NATURAL_FREQUENCY).unwrap();
    assert!((f2 - 7.364).abs() < 1e-3, "{f2}");
}

#[test]
fn held_static_contact_force_keeps_outputs_at_zero() {
    let mut fmu = initialised();
    let held = fmu.get_f64(vr::STATIC_CONTACT_FORCE).unwrap();
    fmu.set_f64(vr::CONTACT_FORCE, held).unwrap();
    for i in 0..2000 {
        fmu.do_step(i as f64 * 5e-4, 5e-4).unwrap();
    }
    assert!(fmu.get_f64(vr::HEAD_POSITION).unwrap().abs() < 1e-12);
    assert!(fmu.get_f64(vr::HEAD_VELOCITY).unwrap().abs() < 1e-12);
    assert!(fmu.get_f64(vr::FRAME_POSITION).unwrap().abs() < 1e-12);
    let angle = fmu.get_f64(vr::FRAME_ANGLE).unwrap();
    assert!((angle - fmu.get_f64(vr::WORKING_ANGLE).unwrap()).abs() < 1e-12);
    // 20 N more pushes head and frame down
    fmu.set_f64(vr::CONTACT_FORCE, held + 20.0).unwrap();
    for i in 0..200 {
        fmu.do_step(1.0 + i as f64 * 5e-4, 5e-4).unwrap();
    }
    assert!(fmu.get_f64(vr::HEAD_POSITION).unwrap() < -1e-4);
    assert!(fmu.get_f64(vr::FRAME_POSITION).unwrap() < -1e-5);
}

#[test]
fn serialised_state_replays_bit_for_bit() {
    let mut fmu = initialised();
    let held = fmu.get_f64(vr::STATIC_CONTACT_FORCE).unwrap();
    let drive = |fmu: &mut PantographMultibodyFmu, phase: f64| {
        for i in 0..200 {
            fmu.set_f64(
                vr::CONTACT_FORCE,
                held + 30.0 * (i as f64 * 0.1 + phase).sin(),
            )
            .unwrap();
            fmu.do_step(i as f64 * 5e-4, 5e-4).unwrap();
        }
    };
    drive(&mut fmu, 0.0);
    let bytes = serde_json::to_vec(&fmu.save_state()).unwrap();
    drive(&mut fmu, 1.0);
    let first = serde_json::to_vec(&fmu.save_state()).unwrap();
    // a fresh instance restored from the bytes continues identically
    let mut other = PantographMultibodyFmu::instantiate(None).unwrap();
    other
        .restore_state(&serde_json::from_slice(&bytes).unwrap())
        .unwrap();
    drive(&mut other, 1.0);
    assert_eq!(first, serde_json::to_vec(&other.save_state()).unwrap());
}

#[test]
fn bad_parameters_and_failed_steps_are_reported() {
    let mut fmu = PantographMultibodyFmu::instantiate(None).unwrap();
    fmu.set_f64(vr::FIRST_PARAMETER + 25, 9.0).unwrap(); // working_height beyond the frame's reach
    match fmu.exit_initialization() {
        Err(ModelError::InvalidValue { reason, .. }) => {
            assert!(reason.contains("working height 9"), "{reason}")
        }
        other => panic!("expected InvalidValue, got {other:?}"),
    }
    let mut fmu = initialised();
    fmu.set_f64(vr::CONTACT_FORCE, 5_000.0).unwrap();
    let mut discarded = false;
    for i in 0..20_000 {
        let before = serde_json::to_vec(&fmu.save_state()).unwrap();
        if let Err(error) = fmu.do_step(i as f64 * 1e-3, 1e-3) {
            assert!(matches!(error, ModelError::StepDiscarded(_)), "{error:?}");
            assert_eq!(before, serde_json::to_vec(&fmu.save_state()).unwrap());
            discarded = true;
            break;
        }
    }
    assert!(discarded, "collapsing the frame must discard the step");
    assert!(matches!(
        fmu.get_f64(999),
        Err(ModelError::UnknownValueReference(999))
    ));
}

/// `do_step(t, 1e6)` once ran 1e10 RK4 sub-steps (hours, not interruptible); it is refused at
/// once with fmiError naming the limit, and the state is unchanged.
#[test]
fn a_step_beyond_the_sub_step_limit_is_refused_at_once() {
    let mut fmu = initialised();
    let before = serde_json::to_vec(&fmu.save_state()).unwrap();
    let started = std::time::Instant::now();
    let error = fmu.do_step(0.0, 1e6).unwrap_err();
    assert!(started.elapsed() < std::time::Duration::from_secs(1));
    match error {
        ModelError::InvalidValue { name, reason } => {
            assert_eq!(name, "communication step");
            let limit = pantograph_multibody::MAX_SUBSTEPS_PER_STEP.to_string();
            for needle in ["1000000 s", "10000000000 internal steps", limit.as_str()] {
                assert!(reason.contains(needle), "`{reason}` lacks `{needle}`");
            }
        }
        other => panic!("expected InvalidValue (fmiError), got {other:?}"),
    }
    assert_eq!(before, serde_json::to_vec(&fmu.save_state()).unwrap());
    // A step at the limit still runs: 1e6 sub-steps of 0.1 ms.
    let at_limit = pantograph_multibody::MAX_SUBSTEPS_PER_STEP as f64 * 1e-4;
    fmu.do_step(0.0, at_limit).unwrap();
}
