//! A collector passing a tension-section overlap touches both contact wires where they run
//! side by side, and the nonlinear model steps through the change of wire. On an 8-span cut of
//! the Chengdu-Chongqing line (tests/fixtures/overlap-8span.toml: overlap over 100-300 m, both
//! wires at the design height at 200 m), one pantograph at 378 km/h and 200 kN/m with its head
//! held 5 mm above its static position, from 150 m to 250 m: every step converges and both
//! wires carry force over a stretch near the middle support. Before, the contact took only
//! the lowest wire, chosen anew at every Newton iteration; where the two wires are at nearly
//! the same height the choice flipped between iterations and the full 2.1 km line stopped at
//! x = 981 m ("newton did not converge in 25 iterations", residual 308 N).

use catenary::line::load_line;
use catenary::parameters::CatenaryModel;
use catenary::simulation::{CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig};

fn simulation(model: CatenaryModel) -> CatenarySimulation {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/overlap-8span.toml");
    let line = load_line(&path).unwrap();
    let mut config = SimulationConfig::new(
        line,
        378.0 / 3.6,
        vec![PantographPlacement {
            x0: 150.0,
            static_force: 189.0,
        }],
    );
    config.contact_stiffness = 2e5;
    config.model = model;
    CatenarySimulation::try_new(&config).unwrap()
}

/// Steps from 150 m to 250 m with the head 5 mm above its static position; returns (x, force,
/// wires touched) per step.
fn cross_the_overlap(model: CatenaryModel) -> Vec<(f64, f64, usize)> {
    let mut sim = simulation(model);
    let steps = (100.0 / (378.0 / 3.6) / sim.dt()).round() as usize;
    let mut record = Vec::with_capacity(steps);
    sim.set_head_inputs(
        0.0,
        &[HeadInput {
            position: 0.005,
            velocity: 0.0,
        }],
    )
    .unwrap();
    for k in 0..steps {
        sim.step_once()
            .unwrap_or_else(|e| panic!("{model:?}, step {k}: {e}"));
        let c = sim.contacts()[0];
        record.push((c.x, c.force, c.wires_touched));
    }
    record
}

#[test]
fn a_collector_crossing_an_overlap_touches_both_wires_and_both_models_step_through() {
    for model in [CatenaryModel::Nonlinear, CatenaryModel::Linearised] {
        let record = cross_the_overlap(model);
        let both: Vec<f64> = record
            .iter()
            .filter(|(_, _, wires)| *wires == 2)
            .map(|(x, _, _)| *x)
            .collect();
        assert!(!both.is_empty(), "{model:?}: never touched both wires");
        let (first, last) = (both[0], both[both.len() - 1]);
        eprintln!(
            "{model:?}: both wires touched over {first:.1}-{last:.1} m ({} steps)",
            both.len()
        );
        // Both wires run at the design height at the middle support (200 m) and rise over
        // the neighbouring spans: the shared stretch is near it, metres long, not the span.
        assert!(first > 150.0 && last < 250.0, "{model:?}: {first}-{last} m");
        assert!(last - first > 1.0, "{model:?}: {first}-{last} m");
        assert!((first - 200.0).abs() < 25.0, "{model:?}: {first}-{last} m");
        // The held head (no pantograph dynamics) bounces on the 200 kN/m penalty; only
        // report it.
        let lost = record.iter().filter(|r| r.1 == 0.0).count();
        eprintln!(
            "{model:?}: {lost} of {} steps without contact",
            record.len()
        );
    }
}
