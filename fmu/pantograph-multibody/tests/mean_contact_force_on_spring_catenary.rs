//! On a catenary the mean contact force is the static force plus the aerodynamic
//! uplift, and contact is kept. The catenary here is the classic massless spring whose
//! stiffness varies along the span, $k(x) = k_0(1 + \varepsilon\cos 2\pi x/L)$, coupled like
//! the co-simulation (contact force from the head position at the start of each step, held).

use pantograph_multibody::{MultibodyPantograph, PantographParameters};

/// Mean stiffness of the wire at the contact point (N/m): ≈ 0.3 mm/N elasticity.
const STIFFNESS: f64 = 3300.0;
/// Relative stiffness variation over a span (stiff at the supports).
const VARIATION: f64 = 0.3;
/// Span length (m).
const SPAN: f64 = 50.0;

fn run(speed_kmh: f64) -> (f64, f64, f64, f64) {
    let speed = speed_kmh / 3.6;
    let mut pantograph = MultibodyPantograph::try_new(PantographParameters {
        speed,
        ..PantographParameters::default()
    })
    .unwrap();
    let static_force = pantograph.parameters().equilibrium_contact_force();
    // the wire is pushed up by the static force where the pantograph starts (x = 0)
    let stiffness_at =
        |x: f64| STIFFNESS * (1.0 + VARIATION * (std::f64::consts::TAU * x / SPAN).cos());
    let wire_rest = -static_force / stiffness_at(0.0);
    let dt = 5e-4;
    let span_time = SPAN / speed;
    let settle = 10.0 * span_time;
    let steps = ((settle + 10.0 * span_time) / dt).round() as usize;
    let (mut sum, mut count, mut min, mut max) = (0.0, 0usize, f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..steps {
        let t = i as f64 * dt;
        let penetration = pantograph.head_position() - wire_rest;
        let force = (stiffness_at(speed * t) * penetration).max(0.0);
        if t >= settle {
            sum += force;
            count += 1;
            min = min.min(force);
            max = max.max(force);
        }
        pantograph.step(dt, force).unwrap();
    }
    (sum / count as f64, min, max, static_force)
}

#[test]
fn mean_contact_force_is_static_plus_aero_within_one_percent() {
    for speed in [200.0, 320.0, 350.0] {
        let (mean, min, max, expected) = run(speed);
        let error = (mean - expected) / expected;
        println!(
            "{speed} km/h: Fm {mean:.3} N (static + aero {expected:.3} N, {:.4} %), min {min:.2} N, max {max:.2} N",
            100.0 * error
        );
        assert!(error.abs() < 0.01, "mean {mean} vs {expected}");
        assert!(min > 0.0, "contact lost at {speed} km/h");
        assert!(
            max - min > 5.0,
            "the varying stiffness must excite the pantograph"
        );
    }
}
