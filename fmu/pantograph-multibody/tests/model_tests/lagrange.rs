//! The equations of motion against a Lagrangian built numerically from positions only.
//!
//! Kinetic energy, potential and dissipation are assembled from the *values* of the loop
//! closure (body centres, angles, E) with velocities by central differences in α, so no jet
//! derivative and no hand-derived coefficient enters. Lagrange's equations are then evaluated
//! by finite differences and compared with `equations::accelerations`.

use pantograph_multibody::PantographParameters;
use pantograph_multibody::equations::{FrameTerms, PantographState, Preload, accelerations};

use super::{configuration, pantograph_at};

/// Step in α for velocity ratios (rad).
const ALPHA_STEP: f64 = 1e-5;

struct Energies {
    kinetic: f64,
    potential: f64,
    dissipation: f64,
}

fn energies(
    p: &PantographParameters,
    preload: &Preload,
    s: &PantographState,
    contact_force: f64,
) -> Energies {
    let here = configuration(p, s.alpha);
    let plus = configuration(p, s.alpha + ALPHA_STEP);
    let minus = configuration(p, s.alpha - ALPHA_STEP);
    let rate = |a: f64, b: f64| (a - b) / (2.0 * ALPHA_STEP) * s.alpha_rate;
    let masses = [p.lower_arm_mass, p.lower_link_mass, p.upper_arm_mass];
    let inertias = [
        p.lower_arm_inertia,
        p.lower_link_inertia,
        p.upper_arm_inertia,
    ];
    let mut kinetic = 0.5 * p.head_mass * s.head_rate * s.head_rate;
    let mut potential = 0.0;
    let mut angular = [0.0; 3];
    for i in 0..3 {
        let vx = rate(plus.centres[i].0, minus.centres[i].0);
        let vz = rate(plus.centres[i].1, minus.centres[i].1);
        angular[i] = rate(plus.angles[i], minus.angles[i]);
        kinetic +=
            0.5 * masses[i] * (vx * vx + vz * vz) + 0.5 * inertias[i] * angular[i] * angular[i];
        potential += masses[i] * p.gravity * here.centres[i].1;
    }
    let head_joint_vx = rate(plus.head_joint.0, minus.head_joint.0);
    let head_joint_vz = rate(plus.head_joint.1, minus.head_joint.1);
    kinetic += 0.5 * p.head_mass * head_joint_vx * head_joint_vx;
    let stretch = s.head_height - here.head_joint.1 - preload.spring_offset;
    let offset = s.alpha - preload.working_angle;
    potential += p.head_mass * p.gravity * s.head_height
        + 0.5 * p.head_stiffness * stretch * stretch
        - preload.uplift_moment * s.alpha
        + 0.5 * preload.uplift_moment_stiffness * offset * offset
        + (contact_force - p.aerodynamic_uplift()) * s.head_height;
    let joint_rates = [
        (p.damping_a, angular[0]),
        (p.damping_b, angular[1]),
        (p.damping_c, angular[2] - angular[0]),
        (p.damping_d, angular[2] - angular[1]),
    ];
    let suspension_rate = s.head_rate - head_joint_vz;
    let dissipation = 0.5 * joint_rates.iter().map(|(c, w)| c * w * w).sum::<f64>()
        + 0.5 * p.head_damping * suspension_rate * suspension_rate;
    Energies {
        kinetic,
        potential,
        dissipation,
    }
}

/// Partial derivative by central differences of `f` in component `i` of (α, z_h, α̇, ż_h).
fn partial(f: &impl Fn(&PantographState) -> f64, s: &PantographState, i: usize, h: f64) -> f64 {
    let shifted = |d: f64| {
        let mut x = s.to_array();
        x[i] += d;
        f(&PantographState::from_array(x))
    };
    (shifted(h) - shifted(-h)) / (2.0 * h)
}

#[test]
fn generalised_inertia_equals_the_kinetic_energy_hessian() {
    let pantograph = pantograph_at(0.0);
    let (p, preload) = (pantograph.parameters(), pantograph.setup().preload);
    for &alpha in &[0.25, 0.47, 0.7, 0.9] {
        let state = PantographState {
            alpha,
            head_height: 1.5,
            alpha_rate: 0.3,
            head_rate: 0.0,
        };
        let kinetic = |s: &PantographState| energies(p, &preload, s, 0.0).kinetic;
        let h = 0.1;
        let centre = kinetic(&state);
        let up = kinetic(&PantographState {
            alpha_rate: state.alpha_rate + h,
            ..state
        });
        let down = kinetic(&PantographState {
            alpha_rate: state.alpha_rate - h,
            ..state
        });
        let hessian = (up - 2.0 * centre + down) / (h * h);
        let terms = FrameTerms::try_at(p, alpha).unwrap();
        println!(
            "alpha {alpha}: h1 = {:.9} kg m², numerical Hessian {hessian:.9}",
            terms.inertia
        );
        assert!(
            (hessian - terms.inertia).abs() < 1e-7 * terms.inertia,
            "h1 at {alpha}"
        );
        // and dh1/dα against ∂T/∂α = ½ h1' α̇²
        let slope =
            partial(&kinetic, &state, 0, 1e-4) / (0.5 * state.alpha_rate * state.alpha_rate);
        assert!(
            (slope - terms.inertia_slope).abs() < 1e-5 * terms.inertia,
            "h1' at {alpha}: {slope} vs {}",
            terms.inertia_slope
        );
    }
}

#[test]
fn accelerations_satisfy_lagranges_equations() {
    // default damped set, a moving state away from equilibrium, at speed
    let pantograph = pantograph_at(300.0);
    let (p, preload) = (pantograph.parameters(), pantograph.setup().preload);
    let contact_force = 150.0;
    let lagrangian = |s: &PantographState| {
        let e = energies(p, &preload, s, contact_force);
        e.kinetic - e.potential
    };
    let dissipation = |s: &PantographState| energies(p, &preload, s, contact_force).dissipation;
    let mut worst = 0.0f64;
    for &(alpha, dz, alpha_rate, head_rate) in &[
        (0.47, 0.01, 0.4, -0.3),
        (0.35, -0.02, -0.8, 0.5),
        (0.8, 0.0, 0.2, 1.0),
    ] {
        let head_height = configuration(p, alpha).head_joint.1 + dz;
        let state = PantographState {
            alpha,
            head_height,
            alpha_rate,
            head_rate,
        };
        let (alpha_acc, head_acc) = accelerations(p, &preload, &state, contact_force).unwrap();
        let x = state.to_array();
        let acc = [alpha_acc, head_acc];
        let tau = 1e-4;
        let along = |t: f64| {
            PantographState::from_array([
                x[0] + x[2] * t + 0.5 * acc[0] * t * t,
                x[1] + x[3] * t + 0.5 * acc[1] * t * t,
                x[2] + acc[0] * t,
                x[3] + acc[1] * t,
            ])
        };
        for coordinate in 0..2 {
            let momentum = |s: &PantographState| partial(&lagrangian, s, coordinate + 2, 1e-3);
            let momentum_rate = (momentum(&along(tau)) - momentum(&along(-tau))) / (2.0 * tau);
            let residual = momentum_rate - partial(&lagrangian, &state, coordinate, 1e-5)
                + partial(&dissipation, &state, coordinate + 2, 1e-3);
            worst = worst.max(residual.abs());
            println!("state {x:?} coordinate {coordinate}: Lagrange residual {residual:.3e}");
        }
    }
    // generalised forces are O(100–1000) N m / N: 1e-4 is a relative 1e-7
    assert!(worst < 1e-4, "worst residual {worst}");
}
