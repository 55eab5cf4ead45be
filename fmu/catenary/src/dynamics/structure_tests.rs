//! The integrator on the assembled oracle wire.

use super::*;
use crate::assembly::{Assembly, LoadCase};
use crate::line::builtin_line;
use crate::mesh::mesh_line;
use crate::statics::{NewtonOptions, solve_equilibrium};

fn oracle_wire() -> Assembly {
    Assembly::try_new(mesh_line(&builtin_line("single-wire").unwrap()).unwrap()).unwrap()
}

/// Undamped free vibration of the oracle wire released from its gravity sag with gravity
/// switched off (a 0.29 m, geometrically nonlinear swing): Newmark average acceleration
/// conserves kinetic + strain energy to 1e-4 relative over 1 s (issue 4).
#[test]
fn released_oracle_wire_conserves_energy_over_one_second() {
    let assembly = oracle_wire();
    let mut configuration = assembly.mesh.reference.clone();
    let options = NewtonOptions {
        load_steps: 5,
        ..Default::default()
    };
    solve_equilibrium(
        &assembly,
        &mut configuration,
        LoadCase::default(),
        None,
        options,
    )
    .unwrap();
    let free = LoadCase {
        gravity_factor: 0.0,
    };
    let mut system = StructureSystem::try_new(&assembly, free, &configuration).unwrap();
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&configuration));
    let params = DynamicsParams::default();
    let mut stepper = Stepper::try_new(&mut system, params, &mut state).unwrap();
    let e0 = system.total_energy(&state);
    let straight = system.potential_energy(&system.unknowns_of(&assembly.mesh.reference));
    let swing = e0 - straight; // energy of the motion (J)
    let mut worst: f64 = 0.0;
    let mut factorizations = 0;
    let mut min_mid: f64 = 0.0;
    let mut max_mid: f64 = f64::NEG_INFINITY;
    for _ in 0..2000 {
        let report = stepper.step(&mut system, &mut state).unwrap();
        factorizations += report.factorizations;
        worst = worst.max((system.total_energy(&state) - e0).abs());
        system.configuration_of(&state.q);
        let z = system.position(system.contact_wire_point(30.0).unwrap()).z;
        min_mid = min_mid.min(z);
        max_mid = max_mid.max(z);
    }
    let relative = worst / swing;
    eprintln!(
        "energy of the swing {swing:.3} J, worst drift {worst:.3e} J ({relative:.2e}), {factorizations} factorisations, midspan {min_mid:.4}..{max_mid:.4} m"
    );
    assert!(
        relative < 1e-4,
        "energy drift {relative:e} of the swing energy"
    );
    // It really swings: from -0.286 m up through the straight line (first mode ~1 Hz).
    assert!(
        min_mid < -0.28 && max_mid > 0.2,
        "midspan {min_mid}..{max_mid}"
    );
}

/// EN 50318 catenary after form-finding, a 170 N uplift moving at 320 km/h from support 2,
/// Newmark without damping for 0.32 s: droppers near the load go slack and taut again. With a
/// pointwise tension-only law the slack droppers' slope coordinates drifted, snapped taut
/// with ~12 kN and made the iteration matrix indefinite at t = 0.29 s; the mean-strain law
/// of [`crate::element::AncfCable`] keeps the run regular.
#[test]
fn en50318_moving_uplift_with_slack_droppers_stays_regular() {
    let line = builtin_line("en50318").unwrap();
    let analysis = crate::analysis::StaticAnalysis::run(&line).unwrap();
    let mut system =
        StructureSystem::try_new(&analysis.assembly, LoadCase::default(), &analysis.q).unwrap();
    let x0 = line.supports[2].x;
    let speed = 320.0 / 3.6;
    system.set_moving_loads(&[MovingLoad {
        x0,
        speed,
        force: nalgebra::Vector3::new(0.0, 0.0, 170.0),
    }]);
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&analysis.q));
    let params = DynamicsParams::default();
    let mut stepper = Stepper::try_new(&mut system, params, &mut state).unwrap();
    system.configuration_of(&state.q);
    let z_static = system
        .position(system.contact_wire_point(x0 + 27.5).unwrap())
        .z;
    let (mut iterations, mut factorizations, mut changes, mut most_slack) = (0, 0, 0, 0);
    let mut uplift_mid: f64 = 0.0;
    for _ in 0..640 {
        let report = stepper.step(&mut system, &mut state).unwrap();
        iterations += report.iterations;
        factorizations += report.factorizations;
        changes += report.active_set_changes;
        most_slack = most_slack.max(system.dropper_taut().iter().filter(|t| !**t).count());
        system.configuration_of(&state.q);
        let z = system
            .position(system.contact_wire_point(x0 + 27.5).unwrap())
            .z;
        uplift_mid = uplift_mid.max(z - z_static);
    }
    eprintln!(
        "640 steps: {iterations} iterations, {factorizations} factorisations, {changes} active-set changes, up to {most_slack} slack droppers, midspan uplift {:.1} mm",
        uplift_mid * 1e3
    );
    eprintln!("timers {:?}", stepper.timers());
    assert!(changes > 0 && most_slack > 0, "no dropper went slack");
    // Static midspan elasticity ~0.4 mm/N gives ~68 mm for 170 N; the moving load lifts the
    // span by the same order (dynamic amplification, not a reference value).
    assert!(
        uplift_mid > 0.03 && uplift_mid < 0.2,
        "midspan uplift {uplift_mid} m"
    );
}

/// Energy of an EN 50318 free vibration: the catenary held up by `force` (N) at midspan of
/// the central span (static solve), released without damping for `steps` steps. Returns
/// (largest |drift|, most negative drift, largest positive drift) relative to the released
/// energy, and the most droppers slack at once.
fn released_uplift_energy(force: f64, steps: usize) -> (f64, f64, f64, usize) {
    let line = builtin_line("en50318").unwrap();
    let analysis = crate::analysis::StaticAnalysis::run(&line).unwrap();
    let assembly = &analysis.assembly;
    let x_mid = line.supports[analysis.central_span].x + 27.5;
    let at = assembly.mesh.contact_wire_at(x_mid, &analysis.q).unwrap();
    let uplift = assembly.point_load(at, nalgebra::Vector3::new(0.0, 0.0, force));
    let mut lifted = analysis.q.clone();
    // The lifted start needs no tight balance: what is left over (< 0.05 N) is part of the
    // released motion.
    let options = NewtonOptions {
        residual_tolerance: 0.05,
        max_iterations: 80,
        ..NewtonOptions::default()
    };
    solve_equilibrium(
        assembly,
        &mut lifted,
        LoadCase::default(),
        Some(&uplift),
        options,
    )
    .unwrap();
    let mut system = StructureSystem::try_new(assembly, LoadCase::default(), &lifted).unwrap();
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&lifted));
    let mut stepper = Stepper::try_new(&mut system, DynamicsParams::default(), &mut state).unwrap();
    let e0 = system.total_energy(&state);
    let released = e0 - system.potential_energy(&system.unknowns_of(&analysis.q));
    let (mut low, mut high, mut most_slack): (f64, f64, usize) = (0.0, 0.0, 0);
    for _ in 0..steps {
        stepper.step(&mut system, &mut state).unwrap();
        most_slack = most_slack.max(system.dropper_taut().iter().filter(|t| !**t).count());
        let drift = system.total_energy(&state) - e0;
        low = low.min(drift);
        high = high.max(drift);
    }
    let (low, high) = (low / released, high / released);
    eprintln!(
        "{force} N released ({released:.3} J): drift {low:.2e} .. {high:.2e} of it over {steps} steps, up to {most_slack} slack droppers, timers {:?}",
        stepper.timers()
    );
    (low.abs().max(high), low, high, most_slack)
}

/// Issue 4: an undamped free vibration conserves energy to 1e-4 relative over 1 s. 60 N keeps
/// every dropper taut (measured drift ~1e-7).
#[test]
fn en50318_free_vibration_conserves_energy_over_one_second() {
    let (drift, _, _, most_slack) = released_uplift_energy(60.0, 2000);
    assert_eq!(most_slack, 0, "60 N should leave every dropper taut");
    assert!(drift < 1e-4, "energy drift {drift:e}");
}

/// Released from 200 N, droppers go slack and taut again. Newmark loses a little energy at
/// each transition (the tension-only kink falls inside a step; measured -1.3e-3 J and
/// -3.9e-3 J of 8.5 J in 0.2 s, flat in between) and must never gain any.
#[test]
fn en50318_slack_transitions_only_dissipate() {
    let (_, low, high, most_slack) = released_uplift_energy(200.0, 400);
    assert!(most_slack > 0, "no dropper went slack");
    assert!(
        high < 1e-6,
        "energy gained: {high:e} of the released energy"
    );
    assert!(
        low > -2e-3,
        "transition loss {low:e} of the released energy"
    );
}
