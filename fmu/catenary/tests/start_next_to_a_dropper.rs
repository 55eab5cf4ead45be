//! Pantographs that start 1 m past a dropper (x = 95 m and 150 m on the built-in EN 50318
//! line, droppers at 94 m and 149 m): the static force leaves the dropper at its slack/taut
//! switch, where the static Newton iteration stalls at ~2e-2 N (it used to refuse such a start,
//! which a spacing sweep meets at every 55 m). The simulation must build and start at rest: with
//! the heads held at their static positions the contact forces stay at the static force.

use catenary::line::builtin_line;
use catenary::simulation::{CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig};

#[test]
fn pantographs_starting_next_to_a_dropper_start_in_equilibrium() {
    let line = builtin_line("en50318").unwrap();
    let static_force = 169.0;
    let placements = [150.0, 95.0]
        .map(|x0| PantographPlacement { x0, static_force })
        .to_vec();
    // Nearly standing (1 mm/s): the contact point stays on the kink the static force makes.
    let config = SimulationConfig::new(line, 1e-3, placements);
    let mut sim = CatenarySimulation::try_new(&config).expect("a start next to a dropper");
    // 100 steps (0.05 s) with both heads held still: a start out of equilibrium shows as a
    // force transient (a 1 N imbalance at the dropper would move the wire by ~0.2 mm, 10 N).
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        sim.step_extrapolated(&[HeadInput::default(); 2]).unwrap();
        for c in sim.contacts() {
            worst = worst.max((c.force - static_force).abs());
        }
    }
    eprintln!("largest contact-force change with the heads held: {worst:.4} N");
    assert!(worst < 0.05, "{worst} N");
}

/// The tight reference (a relative Newton tolerance of 1e-8, docs/performance.md) starts where
/// the default does: the switch stalls the static iteration at the same residual whatever the
/// dynamics' tolerance. Two pantographs 100 m apart from x = 0 on the built-in line used to be
/// refused with "residual 1.067e-1 N after 40 iterations" at 1e-8.
#[test]
fn a_tight_newton_tolerance_starts_two_pantographs_where_the_default_does() {
    let line = builtin_line("en50318").unwrap();
    let placements = [100.0, 0.0]
        .map(|x0| PantographPlacement {
            x0,
            static_force: 169.0,
        })
        .to_vec();
    for tolerance in [1e-3, 1e-8] {
        let mut config = SimulationConfig::new(line.clone(), 320.0 / 3.6, placements.clone());
        config.dynamics.relative_tolerance = tolerance;
        let mut sim = CatenarySimulation::try_new(&config)
            .unwrap_or_else(|e| panic!("relative tolerance {tolerance:e}: {e}"));
        sim.step_extrapolated(&[HeadInput::default(); 2]).unwrap();
    }
}
