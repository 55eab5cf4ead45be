//! Issue 4: moving penalty contact, the simulation driver and the monolithic coupling on the
//! single oracle wire (60 m, 20 kN, 240 elements; cheap enough for every test run).
//!
//! - static start: the run starts in equilibrium under the static contact forces;
//! - the contact stiffness is in the catenary's own Jacobian (full Newton stays quadratic
//!   with a contact spring stiffer than the inertia term);
//! - rollback: restore + step reproduces a run bit for bit;
//! - four pantographs at once;
//! - monolithic coupling against a fine-step co-simulation of the same models;
//! - bad input: unknown line, supercritical speed, pantograph off the line, NaN input.

use catenary::coupling::MonolithicPantograph;
use catenary::dynamics::NewtonMode;
use catenary::line::{builtin_line, resolve_line};
use catenary::simulation::{
    CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig, SimulationError,
};
use pantograph_lumped::{PantographParameters, ThreeMassPantograph};
use pantograph_lumped_coupling::LumpedPantograph;

fn wire_config(speed: f64, placements: &[(f64, f64)]) -> SimulationConfig {
    SimulationConfig::new(
        builtin_line("single-wire").unwrap(),
        speed,
        placements
            .iter()
            .map(|&(x0, static_force)| PantographPlacement { x0, static_force })
            .collect(),
    )
}

const HELD: HeadInput = HeadInput {
    position: 0.0,
    velocity: 0.0,
};

#[test]
fn the_run_starts_in_equilibrium_under_the_static_contact_force() {
    let config = wire_config(50.0, &[(20.0, 120.0)]);
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    let c = sim.contacts()[0];
    assert!((c.force - 120.0).abs() < 1e-9, "F(0) = {}", c.force);
    assert!(c.in_contact && c.on_line && c.x == 20.0);
    // A static equilibrium with a held collector at speed ~0 stays put: one step moves the
    // contact point by 2.5 mm only, and the force barely changes.
    let mut slow = wire_config(1e-3, &[(20.0, 120.0)]);
    slow.dynamics.rayleigh.alpha = 0.0;
    slow.dynamics.rayleigh.beta = 0.0;
    let mut sim_slow = CatenarySimulation::try_new(&slow).unwrap();
    for _ in 0..20 {
        sim_slow.step_extrapolated(&[HELD]).unwrap();
    }
    let f = sim_slow.contacts()[0].force;
    assert!((f - 120.0).abs() < 0.05, "force drifted to {f} N in 10 ms");
    sim.step_extrapolated(&[HELD]).unwrap();
}

#[test]
fn full_newton_converges_quadratically_with_a_stiff_contact_in_the_jacobian() {
    // k_c = 20 MN/m is above M/(β Δt²) ≈ 5 MN/m of a wire node: without the contact term in
    // the tangent, Newton would converge slowly or diverge.
    let mut config = wire_config(300.0 / 3.6, &[(10.0, 120.0)]);
    config.contact_stiffness = 2e7;
    config.dynamics.newton = NewtonMode::Full;
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    let mut worst = 0;
    for _ in 0..400 {
        let report = sim.step_extrapolated(&[HELD]).unwrap();
        worst = worst.max(report.iterations);
    }
    assert!(worst <= 4, "full Newton took {worst} iterations in a step");
    assert!(sim.contacts()[0].force > 0.0);
}

#[test]
fn restoring_a_saved_state_reproduces_the_run_bit_for_bit() {
    let config = wire_config(250.0 / 3.6, &[(5.0, 100.0)]);
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    let input = |k: usize| HeadInput {
        position: 1e-3 * (k as f64 * 0.01).sin(),
        velocity: 1e-3 * 0.01 / sim_dt() * (k as f64 * 0.01).cos(),
    };
    for k in 0..50 {
        sim.step_extrapolated(&[input(k)]).unwrap();
    }
    let saved = sim.save_state();
    let run = |sim: &mut CatenarySimulation| -> Vec<u64> {
        (50..150)
            .map(|k| {
                sim.step_extrapolated(&[input(k)]).unwrap();
                sim.contacts()[0].force.to_bits()
            })
            .collect()
    };
    // The uninterrupted run reuses an older modified-Newton factorisation; a restore starts
    // from a fresh one, so the two stop at different iterates inside the Newton tolerance
    // and any two continuations from the same snapshot agree bit for bit.
    let uninterrupted = run(&mut sim);
    sim.restore_state(&saved).unwrap();
    let first = run(&mut sim);
    sim.restore_state(&saved).unwrap();
    let second = run(&mut sim);
    assert_eq!(first, second);
    // Bound from the tolerance: a step is accepted at |R|∞ <= τ = τ_abs + τ_rel·scale, where
    // the scale is the largest entry of Ma, f, Cv, at least the contact's share of the
    // nodal force. The contact force F = k_c·g is balanced by the wire's nodal forces, so
    // an unbalance of up to τ on the contact element's coordinates moves F by at most ~τ;
    // 2τ (both runs within τ of the exact solution) with τ at the largest contact force.
    let p = config.dynamics;
    let largest = uninterrupted
        .iter()
        .map(|f| f64::from_bits(*f).abs())
        .fold(0.0, f64::max);
    let bound = 2.0 * (p.residual_tolerance + p.relative_tolerance * largest);
    let mut worst: f64 = 0.0;
    for (a, b) in uninterrupted.iter().zip(&first) {
        let (a, b) = (f64::from_bits(*a), f64::from_bits(*b));
        worst = worst.max((a - b).abs());
        assert!((a - b).abs() <= bound, "{a} vs {b}: bound {bound} N");
    }
    eprintln!("restored vs uninterrupted contact force: worst {worst:.3e} N, bound {bound:.3e} N");
    // A snapshot of another simulation does not fit.
    let other = CatenarySimulation::try_new(&wire_config(50.0, &[(5.0, 100.0), (9.0, 100.0)]))
        .unwrap()
        .save_state();
    assert!(matches!(
        sim.restore_state(&other),
        Err(SimulationError::State(_))
    ));
}

fn sim_dt() -> f64 {
    5e-4
}

#[test]
fn four_pantographs_each_carry_their_own_contact() {
    let placements = [(8.0, 100.0), (20.0, 120.0), (32.0, 140.0), (44.0, 160.0)];
    let config = wire_config(200.0 / 3.6, &placements);
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    for (c, &(x0, f0)) in sim.contacts().iter().zip(&placements) {
        assert!((c.force - f0).abs() < 1e-9 && c.x == x0);
    }
    for _ in 0..100 {
        sim.step_extrapolated(&[HELD; 4]).unwrap();
    }
    let speed = 200.0 / 3.6;
    for (c, &(x0, _)) in sim.contacts().iter().zip(&placements) {
        assert!((c.x - (x0 + speed * 0.05)).abs() < 1e-9);
        assert!(c.force.is_finite() && c.in_contact, "{c:?}");
    }
}

/// Gauss–Seidel co-simulation of the same models at a fine step: catenary first with the
/// head extrapolated from its position and velocity, then the pantograph with that force.
fn cosimulated_forces(speed: f64, steps: usize, dt: f64) -> Vec<f64> {
    let parameters = PantographParameters {
        static_force: 120.0,
        ..PantographParameters::default()
    };
    let mut config = wire_config(speed, &[(5.0, 120.0)]);
    config.dynamics.dt = dt;
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    let mut pantograph = ThreeMassPantograph::try_new(parameters).unwrap();
    (0..steps)
        .map(|_| {
            let head = HeadInput {
                position: pantograph.head_position(),
                velocity: pantograph.head_velocity(),
            };
            sim.step_extrapolated(&[head]).unwrap();
            let force = sim.contacts()[0].force;
            pantograph.set_contact_force(force);
            pantograph.step(dt).unwrap();
            force
        })
        .collect()
}

#[test]
fn monolithic_coupling_agrees_with_a_fine_step_cosimulation() {
    let speed = 200.0 / 3.6;
    let dt = 5e-4;
    let steps = 600; // 0.3 s, 16.7 m
    let parameters = PantographParameters {
        static_force: 120.0,
        ..PantographParameters::default()
    };
    let mut pantograph = LumpedPantograph::new(parameters);
    assert_eq!(pantograph.static_contact_force(), 120.0);
    let mut sim = CatenarySimulation::try_new(&wire_config(speed, &[(5.0, 120.0)])).unwrap();
    let monolithic: Vec<f64> = (0..steps)
        .map(|_| {
            sim.step_monolithic(&mut [&mut pantograph]).unwrap();
            sim.contacts()[0].force
        })
        .collect();
    // Co-simulation converges to the monolithic answer as the step shrinks (first order).
    let fine = 8;
    let cosim = cosimulated_forces(speed, steps * fine, dt / fine as f64);
    let mut worst: f64 = 0.0;
    let mut swing: f64 = 0.0;
    for (k, f) in monolithic.iter().enumerate() {
        let g = cosim[(k + 1) * fine - 1];
        worst = worst.max((f - g).abs());
        swing = swing.max((f - 120.0).abs());
    }
    eprintln!("largest |F_mono - F_cosim| = {worst:.3} N, largest |F - F_s| = {swing:.2} N");
    assert!(swing > 5.0, "the case must actually excite the contact");
    assert!(
        worst < 0.01 * swing,
        "monolithic and co-simulation differ by {worst} N"
    );
}

#[test]
fn bad_input_is_an_error_naming_the_problem() {
    let unknown = resolve_line("no-such-line").unwrap_err().to_string();
    assert!(unknown.contains("no-such-line"), "{unknown}");

    // Contact-wire wave speed sqrt(20000 / 1.35) = 121.7 m/s.
    let err = CatenarySimulation::try_new(&wire_config(130.0, &[(10.0, 100.0)]))
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("wave speed") && err.contains("121.7"), "{err}");

    let err = CatenarySimulation::try_new(&wire_config(50.0, &[(10.0, 100.0), (-200.0, 100.0)]))
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("pantograph[2]") && err.contains("outside"),
        "{err}"
    );

    let err = CatenarySimulation::try_new(&wire_config(f64::NAN, &[(10.0, 100.0)]))
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("speed"), "{err}");

    let mut sim = CatenarySimulation::try_new(&wire_config(50.0, &[(10.0, 100.0)])).unwrap();
    let before = sim.save_state();
    let nan = HeadInput {
        position: f64::NAN,
        velocity: 0.0,
    };
    let err = sim.step_extrapolated(&[nan]).unwrap_err().to_string();
    assert!(err.contains("pantograph[1].head_position"), "{err}");
    assert_eq!(
        sim.save_state(),
        before,
        "a refused step must leave the state alone"
    );
    let err = sim
        .step_extrapolated(&[HELD, HELD])
        .unwrap_err()
        .to_string();
    assert!(err.contains("2 pantograph inputs for 1"), "{err}");
}
