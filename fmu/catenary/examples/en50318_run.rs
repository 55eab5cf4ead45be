//! EN 50318 reference case, monolithic: the 10-span reference catenary and the three-mass
//! pantograph at a given speed; writes `t, x, F, wire_height` as CSV to stdout and the
//! wall-time per simulated time to stderr.
//!
//! `cargo run --release -p catenary --example en50318_run -- [speed_kmh] [stop_s]`

#[path = "../tests/support/lumped_adapter.rs"]
mod lumped_adapter;

use std::time::Instant;

use catenary::coupling::MonolithicPantograph;
use catenary::line::builtin_line;
use catenary::simulation::{CatenarySimulation, PantographPlacement, SimulationConfig};
use lumped_adapter::LumpedPantograph;
use pantograph_lumped::PantographParameters;

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let speed_kmh = args.first().copied().unwrap_or(320.0);
    let stop = args.get(1).copied().unwrap_or(6.0);
    let speed = speed_kmh / 3.6;
    let parameters = PantographParameters {
        speed,
        ..PantographParameters::default()
    };
    let mut pantograph = LumpedPantograph::new(parameters);
    let line = builtin_line("en50318").unwrap();
    let config = SimulationConfig::new(
        line,
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: pantograph.static_contact_force(),
        }],
    );
    let mut config = config;
    if let Ok(v) = std::env::var("TOL") {
        config.dynamics.residual_tolerance = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("SLOW") {
        config.dynamics.slow_convergence_ratio = v.parse().unwrap();
    }
    let setup = Instant::now();
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    eprintln!(
        "setup {:.2} s, {} unknowns",
        setup.elapsed().as_secs_f64(),
        sim.dof_count()
    );
    let start = Instant::now();
    let steps = (stop / sim.dt()).round() as usize;
    let (mut iterations, mut factorizations) = (0, 0);
    println!("t,x,force,wire_height,head");
    for _ in 0..steps {
        let report = sim.step_monolithic(&mut [&mut pantograph]).unwrap();
        iterations += report.iterations;
        factorizations += report.factorizations;
        let c = sim.contacts()[0];
        println!(
            "{:.6},{:.4},{:.4},{:.6},{:.6}",
            sim.time(),
            c.x,
            c.force,
            c.wire_height,
            c.head_position
        );
    }
    let wall = start.elapsed().as_secs_f64();
    eprintln!(
        "{steps} steps, {iterations} iterations, {factorizations} factorisations, wall {wall:.2} s, wall/simulated {:.2}",
        wall / stop
    );
    eprintln!("{:?}", sim.timers());
}
