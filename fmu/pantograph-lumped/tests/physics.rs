//! The three-mass model against closed-form solutions of the chain
//! roof–k1,c1–m1–k2,c2–m2–k3,c3–m3.

use std::f64::consts::PI;

use nalgebra::Vector3;
use pantograph_lumped::propagator::Propagator;
use pantograph_lumped::system::{natural_frequencies, state_space};
use pantograph_lumped::{PantographParameters, ThreeMassPantograph};

fn undamped() -> PantographParameters {
    PantographParameters {
        dampings: [0.0; 3],
        ..PantographParameters::default()
    }
}

/// Coefficients (c0, c1, c2, c3) of det(K − λM) as a polynomial in λ, expanded by hand:
/// det = (a1 − λm1)[(a2 − λm2)(k3 − λm3) − k3²] − k2²(k3 − λm3), a1 = k1 + k2, a2 = k2 + k3.
fn characteristic_polynomial(p: &PantographParameters) -> [f64; 4] {
    let [m1, m2, m3] = p.masses;
    let [k1, k2, k3] = p.stiffnesses;
    let (a1, a2) = (k1 + k2, k2 + k3);
    // inner(λ) = (a2 − λm2)(k3 − λm3) − k3² = q0 + q1 λ + q2 λ²
    let (q0, q1, q2) = (a2 * k3 - k3 * k3, -(a2 * m3 + m2 * k3), m2 * m3);
    [
        a1 * q0 - k2 * k2 * k3,
        a1 * q1 - m1 * q0 + k2 * k2 * m3,
        a1 * q2 - m1 * q1,
        -m1 * q2,
    ]
}

/// The three real roots of c0 + c1 λ + c2 λ² + c3 λ³ (trigonometric method), ascending.
fn cubic_roots(c: [f64; 4]) -> [f64; 3] {
    let (a, b, d) = (c[2] / c[3], c[1] / c[3], c[0] / c[3]);
    let p = b - a * a / 3.0;
    let q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + d;
    let r = 2.0 * (-p / 3.0).sqrt();
    let phi = ((3.0 * q / (p * r)).clamp(-1.0, 1.0)).acos() / 3.0;
    let mut roots = [0, 1, 2].map(|k| r * (phi - 2.0 * PI * f64::from(k) / 3.0).cos() - a / 3.0);
    roots.sort_by(f64::total_cmp);
    roots
}

fn analytic_frequencies_hz(p: &PantographParameters) -> [f64; 3] {
    cubic_roots(characteristic_polynomial(p)).map(|lambda| lambda.sqrt() / (2.0 * PI))
}

#[test]
fn natural_frequencies_match_the_characteristic_cubic() {
    let p = undamped();
    let analytic = analytic_frequencies_hz(&p);
    let model = natural_frequencies(&p);
    println!("natural frequencies: analytic {analytic:?} Hz, model {model:?} Hz");
    for (a, m) in analytic.iter().zip(model) {
        assert!(
            (a - m).abs() <= 1e-10 * a,
            "analytic {a} Hz vs model {m} Hz"
        );
    }
    // Hand check of the lowest: roughly the whole pantograph on k1, sqrt(160/22.5)/2π = 0.424 Hz.
    assert!((analytic[0] - 0.4244).abs() < 0.01, "{}", analytic[0]);
}

#[test]
fn exact_step_rotates_each_mode_by_omega_h() {
    let p = undamped();
    let (a, b) = state_space(&p);
    let h = 1e-3;
    let propagator = Propagator::new(&a, &b, h);
    let eigenvalues = propagator.transition.complex_eigenvalues();
    let mut angles: Vec<f64> = eigenvalues
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| {
            assert!(
                (z.norm() - 1.0).abs() < 1e-12,
                "undamped step must not dissipate: |λ| = {}",
                z.norm()
            );
            z.arg()
        })
        .collect();
    angles.sort_by(f64::total_cmp);
    let expected = analytic_frequencies_hz(&p).map(|f| 2.0 * PI * f * h);
    assert_eq!(angles.len(), 3);
    for (got, want) in angles.iter().zip(expected) {
        assert!(
            (got - want).abs() < 1e-10 * want,
            "arg λ = {got}, ω h = {want}"
        );
    }
}

/// Undamped response to a force step ΔF on the head from rest: modal superposition
/// z(t) = Σ φᵢ (φᵢᵀ f) / λᵢ (1 − cos ωᵢ t) with mass-normalised modes φᵢ.
fn modal_step_response(p: &PantographParameters, f: Vector3<f64>, t: f64) -> Vector3<f64> {
    let [m1, m2, m3] = p.masses;
    let [k1, k2, k3] = p.stiffnesses;
    let mass = Vector3::new(m1, m2, m3);
    cubic_roots(characteristic_polynomial(p))
        .iter()
        .map(|&lambda| {
            let phi2 = (k1 + k2 - lambda * m1) / k2;
            let shape = Vector3::new(1.0, phi2, k3 * phi2 / (k3 - lambda * m3));
            let norm = shape.component_mul(&shape).dot(&mass).sqrt();
            let mode = shape / norm;
            mode * (mode.dot(&f) / lambda) * (1.0 - (lambda.sqrt() * t).cos())
        })
        .sum()
}

#[test]
fn undamped_step_response_matches_modal_superposition() {
    let p = undamped();
    let step_force = 20.0;
    let mut pantograph = ThreeMassPantograph::try_new(p).unwrap();
    pantograph.set_contact_force(p.static_contact_force() + step_force);
    let f = Vector3::new(0.0, 0.0, -step_force);
    let h = 1e-3;
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for n in 1..=3000 {
        pantograph.step(h).unwrap();
        let t = f64::from(n) * h;
        let exact = modal_step_response(&p, f, t);
        for i in 0..3 {
            worst = worst.max((pantograph.position(i) - exact[i]).abs());
            peak = peak.max(exact[i].abs());
        }
    }
    println!("undamped step response over 3 s: max error {worst:e} m, peak {peak:e} m");
    assert!(
        peak > 0.2,
        "a 20 N step on k1 = 160 N/m moves the frame ~0.25 m: {peak}"
    );
    assert!(worst <= 1e-9 * peak, "max error {worst} m vs peak {peak} m");
}

#[test]
fn damped_chain_settles_to_the_static_deflection_of_the_springs_in_series() {
    let p = PantographParameters {
        dampings: [100.0, 30.0, 30.0],
        ..PantographParameters::default()
    };
    let step_force = 10.0;
    let mut pantograph = ThreeMassPantograph::try_new(p).unwrap();
    pantograph.set_contact_force(p.static_contact_force() + step_force);
    for _ in 0..600 {
        pantograph.step(0.1).unwrap();
    }
    let [k1, k2, k3] = p.stiffnesses;
    let z1 = -step_force / k1;
    let expected = [
        z1,
        z1 - step_force / k2,
        z1 - step_force / k2 - step_force / k3,
    ];
    for (i, want) in expected.iter().enumerate() {
        let got = pantograph.position(i);
        assert!(
            (got - want).abs() < 1e-9 * want.abs(),
            "z{} = {got}, static {want}",
            i + 1
        );
    }
}

#[test]
fn static_force_holds_the_pantograph_at_rest_exactly() {
    let p = PantographParameters {
        aero_coefficient: 0.01,
        ..PantographParameters::default()
    };
    let mut pantograph = ThreeMassPantograph::try_new(p).unwrap();
    pantograph.set_contact_force(p.static_contact_force());
    for _ in 0..2000 {
        pantograph.step(5e-4).unwrap();
    }
    for i in 0..3 {
        assert_eq!(pantograph.position(i), 0.0);
        assert_eq!(pantograph.velocity(i), 0.0);
    }
    assert!((p.static_contact_force() - (169.0 + 0.01 * (320.0f64 / 3.6).powi(2))).abs() < 1e-12);
}

/// A contact force that changes every 1 ms (a 5 Hz sine plus a step), held in between.
fn held_force(p: &PantographParameters, millisecond: u32) -> f64 {
    let t = f64::from(millisecond) * 1e-3;
    p.static_contact_force() + 30.0 * (2.0 * PI * 5.0 * t).sin() + if t >= 0.2 { 25.0 } else { 0.0 }
}

#[test]
fn results_do_not_depend_on_the_communication_step() {
    let p = PantographParameters::default();
    let mut coarse = ThreeMassPantograph::try_new(p).unwrap();
    let mut fine = ThreeMassPantograph::try_new(p).unwrap();
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for ms in 0..1000 {
        let force = held_force(&p, ms);
        coarse.set_contact_force(force);
        coarse.step(1e-3).unwrap();
        fine.set_contact_force(force);
        for _ in 0..10 {
            fine.step(1e-4).unwrap();
        }
        for i in 0..3 {
            worst = worst.max((coarse.position(i) - fine.position(i)).abs());
            peak = peak.max(coarse.position(i).abs());
        }
        worst = worst.max((coarse.head_velocity() - fine.head_velocity()).abs() * 1e-2);
    }
    println!(
        "0.1 ms vs 1 ms steps: max difference {worst:e} m, peak {peak:e} m, ratio {:e}",
        worst / peak
    );
    assert!(
        worst <= 1e-6 * peak,
        "relative difference {} exceeds 1e-6",
        worst / peak
    );
}

#[test]
fn invalid_parameters_are_rejected_with_their_name() {
    let bad = PantographParameters {
        masses: [6.0, -1.0, 7.5],
        ..PantographParameters::default()
    };
    let error = ThreeMassPantograph::try_new(bad).unwrap_err();
    assert_eq!(
        error.to_string(),
        "mass m2 must be finite and >= 0.001 kg, got -1"
    );
    let mut pantograph = ThreeMassPantograph::try_new(PantographParameters::default()).unwrap();
    pantograph.set_contact_force(f64::NAN);
    assert!(pantograph.step(1e-3).is_err());
    assert_eq!(
        pantograph.head_position(),
        0.0,
        "a rejected step leaves the state unchanged"
    );
}
