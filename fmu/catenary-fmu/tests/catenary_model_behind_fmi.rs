//! The Catenary FMU model behind the FMI glue (the glue itself is tested in `tests/`):
//! set-up from parameters, outputs at the static start, steps, rollback, and bad input as
//! errors naming the variable.

use catenary_fmu::{CatenaryFmu, vr};
use fmi_export::{Model, ModelError};

const P1: u32 = vr::PANTOGRAPH;

fn wire_fmu(speed: f64, offset: f64) -> CatenaryFmu {
    let mut fmu = CatenaryFmu::instantiate(None).unwrap();
    fmu.set_string(vr::LINE, "single-wire").unwrap();
    fmu.set_f64(vr::SPEED, speed).unwrap();
    fmu.set_f64(P1 + vr::OFFSET, offset).unwrap();
    fmu.set_f64(P1 + vr::STATIC_FORCE, 120.0).unwrap();
    fmu
}

fn invalid_name(e: ModelError) -> String {
    match e {
        ModelError::InvalidValue { name, reason } => format!("{name}: {reason}"),
        other => panic!("expected InvalidValue, got {other:?}"),
    }
}

#[test]
fn starts_at_the_static_force_steps_and_rolls_back() {
    let mut fmu = wire_fmu(200.0 / 3.6, 10.0);
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    assert!((fmu.get_f64(P1 + vr::CONTACT_FORCE).unwrap() - 120.0).abs() < 1e-9);
    assert_eq!(fmu.get_f64(P1 + vr::X).unwrap(), 10.0);
    assert_eq!(fmu.get_i32(vr::SUPPORT_COUNT).unwrap(), 2);
    assert_eq!(fmu.get_f64(vr::SUPPORT + 2).unwrap(), 60.0); // support[2].x
    // A communication step of 4 internal steps, the head rising at 1 cm/s.
    fmu.set_f64(P1 + vr::HEAD_VELOCITY, 0.01).unwrap();
    let mut t = 0.0;
    for _ in 0..25 {
        fmu.do_step(t, 2e-3).unwrap();
        t += 2e-3;
    }
    let x = fmu.get_f64(P1 + vr::X).unwrap();
    assert!((x - (10.0 + 200.0 / 3.6 * 0.05)).abs() < 1e-9);
    let saved = fmu.save_state();
    let step = |fmu: &mut CatenaryFmu| {
        fmu.do_step(0.05, 2e-3).unwrap();
        [
            fmu.get_f64(P1 + vr::CONTACT_FORCE).unwrap(),
            fmu.get_f64(P1 + vr::WIRE_HEIGHT).unwrap(),
            fmu.get_f64(vr::SUPPORT + 1).unwrap(),
        ]
    };
    let first = step(&mut fmu);
    fmu.restore_state(&saved).unwrap();
    let again = step(&mut fmu);
    fmu.restore_state(&saved).unwrap();
    let third = step(&mut fmu);
    assert_eq!(again, third);
    for (a, b) in first.iter().zip(&again) {
        assert!((a - b).abs() <= 1e-4 * a.abs().max(1e-3), "{a} vs {b}");
    }
    // Restoring into a fresh instance rebuilds the model from the snapshot's parameters.
    let mut fresh = CatenaryFmu::instantiate(None).unwrap();
    fresh.restore_state(&saved).unwrap();
    assert_eq!(step(&mut fresh), again);
}

#[test]
fn bad_parameters_and_inputs_are_errors_naming_the_variable() {
    let setup = |f: &mut CatenaryFmu| {
        f.enter_initialization(0.0).unwrap();
        invalid_name(f.exit_initialization().unwrap_err())
    };
    let mut fmu = wire_fmu(50.0, 10.0);
    fmu.set_string(vr::LINE, "atlantis").unwrap();
    let e = setup(&mut fmu);
    assert!(e.starts_with("line:") && e.contains("atlantis"), "{e}");

    let e = setup(&mut wire_fmu(125.0, 10.0));
    assert!(e.starts_with("speed:") && e.contains("wave speed"), "{e}");

    let e = setup(&mut wire_fmu(50.0, 75.0));
    assert!(
        e.starts_with("pantograph[1].offset:") && e.contains("outside"),
        "{e}"
    );

    let mut fmu = wire_fmu(50.0, 10.0);
    fmu.set_i32(vr::PANTOGRAPH_COUNT, 7).unwrap();
    let e = setup(&mut fmu);
    assert!(e.starts_with("pantograph_count:"), "{e}");

    let mut fmu = wire_fmu(50.0, 10.0);
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    fmu.set_f64(P1 + vr::HEAD_POSITION, f64::NAN).unwrap();
    let e = invalid_name(fmu.do_step(0.0, 5e-4).unwrap_err());
    assert!(e.starts_with("pantograph[1].head_position:"), "{e}");
    fmu.set_f64(P1 + vr::HEAD_POSITION, 0.0).unwrap();
    let e = invalid_name(fmu.do_step(0.0, 7e-4).unwrap_err());
    assert!(e.contains("multiple of time_step"), "{e}");
    fmu.do_step(0.0, 5e-4).unwrap();
}

/// Offsets are absolute track x at the start time with pantograph[1] leading: two pantographs
/// start where they are put, and an order that is not decreasing is an error naming both.
#[test]
fn two_pantographs_use_absolute_decreasing_offsets() {
    const P2: u32 = vr::PANTOGRAPH + 10;
    let mut fmu = wire_fmu(50.0, 40.0);
    fmu.set_i32(vr::PANTOGRAPH_COUNT, 2).unwrap();
    fmu.set_f64(P2 + vr::OFFSET, 15.0).unwrap();
    fmu.set_f64(P2 + vr::STATIC_FORCE, 100.0).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    assert_eq!(fmu.get_f64(P1 + vr::X).unwrap(), 40.0);
    assert_eq!(fmu.get_f64(P2 + vr::X).unwrap(), 15.0);
    assert!((fmu.get_f64(P2 + vr::CONTACT_FORCE).unwrap() - 100.0).abs() < 1e-9);
    fmu.do_step(0.0, 1e-3).unwrap();
    assert!((fmu.get_f64(P2 + vr::X).unwrap() - (15.0 + 50.0 * 1e-3)).abs() < 1e-12);

    let mut fmu = wire_fmu(50.0, 15.0);
    fmu.set_i32(vr::PANTOGRAPH_COUNT, 2).unwrap();
    fmu.set_f64(P2 + vr::OFFSET, 40.0).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    let e = invalid_name(fmu.exit_initialization().unwrap_err());
    assert!(
        e.starts_with("pantograph[2].offset:") && e.contains("40 m") && e.contains("15 m"),
        "{e}"
    );
}

/// The Catenary FMU on the 3-span line with droppers, in `model`.
fn short_line_fmu(model: &str) -> CatenaryFmu {
    let mut fmu = CatenaryFmu::instantiate(None).unwrap();
    let line = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/lines/short-3span.toml"
    );
    fmu.set_string(vr::LINE, line).unwrap();
    fmu.set_string(vr::MODEL, model).unwrap();
    fmu.set_f64(vr::SPEED, 300.0 / 3.6).unwrap();
    fmu.set_f64(P1 + vr::OFFSET, 50.0).unwrap();
    fmu.set_f64(P1 + vr::STATIC_FORCE, 170.0).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    fmu
}

/// Communication step `k` (2 ms) with a moving head; returns the contact force's bits.
fn head_step(fmu: &mut CatenaryFmu, k: usize) -> u64 {
    let t = k as f64 * 2e-3;
    let w = 2.0 * std::f64::consts::PI * 3.0;
    fmu.set_f64(P1 + vr::HEAD_POSITION, 0.02 * (w * t).sin())
        .unwrap();
    fmu.set_f64(P1 + vr::HEAD_VELOCITY, 0.02 * w * (w * t).cos())
        .unwrap();
    fmu.do_step(t, 2e-3).unwrap();
    fmu.get_f64(P1 + vr::CONTACT_FORCE).unwrap().to_bits()
}

#[test]
fn a_state_restored_right_after_it_was_saved_continues_bit_for_bit_in_every_model() {
    for model in ["linearised", "split", "nonlinear"] {
        let mut uninterrupted = short_line_fmu(model);
        let mut restored = short_line_fmu(model);
        for k in 0..40 {
            assert_eq!(
                head_step(&mut uninterrupted, k),
                head_step(&mut restored, k)
            );
        }
        let saved = restored.save_state();
        restored.restore_state(&saved).unwrap();
        let mut fresh = CatenaryFmu::instantiate(None).unwrap();
        fresh.restore_state(&saved).unwrap();
        for k in 40..140 {
            let expected = head_step(&mut uninterrupted, k);
            let got = head_step(&mut restored, k);
            assert_eq!(
                f64::from_bits(got),
                f64::from_bits(expected),
                "{model}: contact force after the restore, step {k}"
            );
            assert_eq!(
                f64::from_bits(head_step(&mut fresh, k)),
                f64::from_bits(expected),
                "{model}: restored into a fresh instance, step {k}"
            );
        }
    }
}
