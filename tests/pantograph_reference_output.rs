//! The Rust model's own response to a contact-force step, committed as
//! `tests/python/reference/PantographLumped_step.csv` (the fmpy test compares `simulate_fmu`
//! with it). This test recomputes it and fails if the committed file is stale; run with
//! `UPDATE_REFERENCE=1` to rewrite it.

use std::fmt::Write as _;

use integration_tests::root;
use pantograph_lumped::{PantographParameters, ThreeMassPantograph};

/// Scenario shared with tests/python/test_fmus.py: static force until `STEP_TIME`, then
/// `STEP_FORCE` more, sampled every `INTERVAL` up to `STOP_TIME`.
const STEP_TIME: f64 = 0.1005;
const STEP_FORCE: f64 = 20.0;
const INTERVAL: f64 = 1e-3;
const SAMPLES: u32 = 600;

fn reference_csv() -> String {
    let parameters = PantographParameters::default();
    let mut pantograph = ThreeMassPantograph::try_new(parameters).expect("defaults are valid");
    let low = parameters.static_contact_force();
    let mut csv = String::from("time,head_position,head_velocity,m1_position,m2_position\n");
    let mut row = |t: f64, p: &ThreeMassPantograph| {
        let _ = writeln!(
            csv,
            "{t:.6},{:.17e},{:.17e},{:.17e},{:.17e}",
            p.head_position(),
            p.head_velocity(),
            p.position(0),
            p.position(1)
        );
    };
    row(0.0, &pantograph);
    for n in 0..SAMPLES {
        let (t0, t1) = (f64::from(n) * INTERVAL, f64::from(n + 1) * INTERVAL);
        if t0 < STEP_TIME && STEP_TIME < t1 {
            // The step falls inside this interval: split it there (fmpy does the same).
            pantograph.set_contact_force(low);
            pantograph.step(STEP_TIME - t0).expect("step");
            pantograph.set_contact_force(low + STEP_FORCE);
            pantograph.step(t1 - STEP_TIME).expect("step");
        } else {
            pantograph.set_contact_force(if t0 >= STEP_TIME {
                low + STEP_FORCE
            } else {
                low
            });
            pantograph.step(INTERVAL).expect("step");
        }
        row(t1, &pantograph);
    }
    csv
}

#[test]
fn committed_step_response_is_the_models_own() {
    let path = root().join("tests/python/reference/PantographLumped_step.csv");
    let fresh = reference_csv();
    if std::env::var_os("UPDATE_REFERENCE").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &fresh).unwrap();
    }
    let committed = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run with UPDATE_REFERENCE=1)", path.display()));
    let parse = |text: &str| -> Vec<Vec<f64>> {
        text.lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect()
    };
    let (a, b) = (parse(&committed), parse(&fresh));
    assert_eq!(a.len(), b.len(), "row count");
    for (ra, rb) in a.iter().zip(&b) {
        for (x, y) in ra.iter().zip(rb) {
            assert!(
                (x - y).abs() <= 1e-12 * (1.0 + y.abs()),
                "stale reference: {x} vs {y} (rerun with UPDATE_REFERENCE=1)"
            );
        }
    }
    // The step really moves the head down by roughly ΔF/k3 + ΔF/k2 + (frame) within the window.
    let last = b.last().unwrap();
    assert!(last[1] < -1e-3, "head moved down: {}", last[1]);
}
