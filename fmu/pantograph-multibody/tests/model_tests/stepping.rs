//! Stepping: independence of the communication step, errors, snapshots.

use pantograph_multibody::StepError;

use super::pantograph_at;

#[test]
fn held_input_result_does_not_depend_on_the_communication_step() {
    let run = |dt: f64, steps: usize| {
        let mut pantograph = pantograph_at(320.0);
        let force = pantograph.parameters().equilibrium_contact_force() + 40.0;
        for _ in 0..steps {
            pantograph.step(dt, force).unwrap();
        }
        (
            pantograph.head_position(),
            pantograph.head_velocity(),
            pantograph.frame_angle(),
        )
    };
    let reference = run(5e-4, 2000); // 1 s
    let coarse = run(1e-3, 1000);
    let fine = run(2e-4, 5000);
    let odd = run(1e-3 / 3.0, 3000); // not a multiple of the internal step: h = 8.33e-5 s
    println!(
        "head position after 1 s: {:.12e} / {:.12e} / {:.12e} / {:.12e} m",
        reference.0, coarse.0, fine.0, odd.0
    );
    assert!((reference.0 - coarse.0).abs() < 1e-12 && (reference.0 - fine.0).abs() < 1e-12);
    assert!((reference.1 - coarse.1).abs() < 1e-10);
    assert!(
        (reference.0 - odd.0).abs() < 1e-9,
        "RK4 error with a different internal step"
    );
    assert!(reference.0 < -1e-3, "40 N extra must push the head down");
}

#[test]
fn bad_input_is_an_error_and_keeps_the_state() {
    let mut pantograph = pantograph_at(0.0);
    let before = pantograph.snapshot();
    assert!(matches!(
        pantograph.step(5e-4, f64::NAN),
        Err(StepError::NonFiniteInput(_))
    ));
    assert!(matches!(
        pantograph.step(-1.0, 70.0),
        Err(StepError::InvalidStepSize(_))
    ));
    // a huge push collapses the frame below its assembly range: error, state intact
    let mut collapsed = None;
    for _ in 0..20_000 {
        let snapshot = pantograph.snapshot();
        if let Err(error) = pantograph.step(1e-3, 5_000.0) {
            assert_eq!(pantograph.snapshot(), snapshot);
            collapsed = Some(error);
            break;
        }
    }
    assert!(
        matches!(collapsed, Some(StepError::Closure(_))),
        "{collapsed:?}"
    );
    pantograph.restore(before);
    assert_eq!(pantograph.snapshot(), before);
}

#[test]
fn snapshot_restore_replays_identically() {
    let mut pantograph = pantograph_at(320.0);
    let force = pantograph.parameters().equilibrium_contact_force();
    for i in 0..100 {
        pantograph
            .step(5e-4, force + (i as f64 * 0.3).sin() * 30.0)
            .unwrap();
    }
    let saved = pantograph.snapshot();
    let replay = |p: &mut pantograph_multibody::MultibodyPantograph| {
        for i in 0..100 {
            p.step(5e-4, force + (i as f64 * 0.7).cos() * 30.0).unwrap();
        }
        p.snapshot()
    };
    let first = replay(&mut pantograph);
    pantograph.restore(saved);
    let second = replay(&mut pantograph);
    assert_eq!(first, second);
}
