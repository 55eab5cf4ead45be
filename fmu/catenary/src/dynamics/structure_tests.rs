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
