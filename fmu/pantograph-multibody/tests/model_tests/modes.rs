//! Linearised natural frequencies: analytic matrices vs finite differences of the equations
//! of motion, and vs the equivalent two-mass chain.

use nalgebra::Matrix4;
use pantograph_multibody::MultibodyPantograph;
use pantograph_multibody::equations::{PantographState, accelerations};
use pantograph_multibody::linearisation::sorted_eigenvalues;

use super::pantograph_at;

/// State matrix by central differences of `accelerations` about the equilibrium.
fn finite_difference_state_matrix(pantograph: &MultibodyPantograph) -> Matrix4<f64> {
    let (p, preload) = (pantograph.parameters(), pantograph.setup().preload);
    let held = p.equilibrium_contact_force();
    let x0 = pantograph.setup().equilibrium.to_array();
    let rate = |x: [f64; 4]| {
        let (a, b) = accelerations(p, &preload, &PantographState::from_array(x), held).unwrap();
        [x[2], x[3], a, b]
    };
    let steps = [1e-6, 1e-7, 1e-5, 1e-5];
    let mut a = Matrix4::zeros();
    for j in 0..4 {
        let (mut plus, mut minus) = (x0, x0);
        plus[j] += steps[j];
        minus[j] -= steps[j];
        let (fp, fm) = (rate(plus), rate(minus));
        for i in 0..4 {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * steps[j]);
        }
    }
    a
}

fn check(speed_kmh: f64, undamped: bool) {
    let mut pantograph = pantograph_at(speed_kmh);
    if undamped {
        pantograph = MultibodyPantograph::try_new(pantograph.parameters().undamped()).unwrap();
    }
    let linear = pantograph.linearisation().unwrap();
    let analytic = linear.state_eigenvalues();
    let numeric = sorted_eigenvalues(&finite_difference_state_matrix(&pantograph));
    println!("speed {speed_kmh} km/h undamped {undamped}");
    for (a, n) in analytic.iter().zip(&numeric) {
        println!("  analytic {a:.9}  finite-difference {n:.9}");
        let scale = a.norm().max(1e-3);
        assert!(
            (a - n).norm() < 1e-6 * scale.max(1.0),
            "eigenvalue {a} vs {n}"
        );
    }
    if undamped {
        let frequencies = linear.natural_frequencies();
        let from_fd: Vec<f64> = numeric
            .iter()
            .filter(|z| z.im > 0.0)
            .map(|z| z.im / std::f64::consts::TAU)
            .collect();
        println!(
            "  natural frequencies {frequencies:?} Hz, from finite differences {from_fd:?} Hz"
        );
        assert_eq!(from_fd.len(), 2);
        for (f, g) in frequencies.iter().zip(&from_fd) {
            assert!((f - g).abs() < 1e-6 * f.max(1.0), "{f} vs {g} Hz");
        }
        // third path: the two-mass chain built from the printed lumped parameters
        let lumped = linear.lumped_equivalent(pantograph.parameters());
        let (m1, m2) = (lumped.frame_mass, lumped.head_mass);
        let (k1, k2) = (lumped.frame_stiffness, lumped.head_stiffness);
        let trace = (k1 + k2) / m1 + k2 / m2;
        let det = k1 * k2 / (m1 * m2);
        let disc = (0.25 * trace * trace - det).sqrt();
        let chain = [(0.5 * trace - disc).sqrt(), (0.5 * trace + disc).sqrt()]
            .map(|w| w / std::f64::consts::TAU);
        println!("  two-mass chain {chain:?} Hz");
        for (f, g) in frequencies.iter().zip(&chain) {
            assert!((f - g).abs() < 1e-9 * f.max(1.0), "{f} vs {g} Hz");
        }
    }
}

#[test]
fn undamped_frequencies_match_finite_difference_linearisation() {
    check(0.0, true);
    check(320.0, true);
}

#[test]
fn damped_eigenvalues_match_finite_difference_linearisation() {
    check(320.0, false);
}
