//! Speed of the EN 50318 dynamics at 320 km/h: wall time per simulated time on one core
//! (faer sequential), monolithic (catenary + three-mass pantograph in one Newton iteration)
//! and co-simulated through the Catenary model's extrapolated-head interface (the work the
//! Catenary FMU does per step, without the FMI call overhead), plus per-stage timers and the
//! peak resident memory.
//!
//! Run: `taskset -c 0 cargo bench -p integration-tests --bench dynamics [-- SIMULATED_SECONDS]`
//! (default 0.5 s = 1000 steps from the start of the line).

use std::time::Instant;

use catenary::coupling::MonolithicPantograph;
use catenary::dynamics::LinearSolver;
use catenary::line::builtin_line;
use catenary::simulation::{CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig};
use pantograph_lumped::{PantographParameters, ThreeMassPantograph};
use pantograph_lumped_coupling::LumpedPantograph;

mod support;
use support::{cpu_seconds, peak_memory_mib};

/// The default configuration, with the levers of `PERF_REL_TOL`, `PERF_SOLVER`
/// (`envelope`, `faer`) and `PERF_PARALLEL=1` (parallel element loops) when set.
fn config(speed: f64) -> SimulationConfig {
    let mut config = SimulationConfig::new(
        builtin_line("en50318").expect("line"),
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: 169.0,
        }],
    );
    if let Some(v) = std::env::var("PERF_REL_TOL")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        config.dynamics.relative_tolerance = v;
    }
    match std::env::var("PERF_SOLVER").as_deref() {
        Ok("faer") => config.dynamics.linear_solver = LinearSolver::FaerSparse,
        Ok("envelope") | Err(_) => {}
        Ok(other) => panic!("PERF_SOLVER={other}: expected envelope or faer"),
    }
    config.parallel_elements = std::env::var("PERF_PARALLEL").is_ok_and(|v| v == "1");
    config
}

fn main() {
    faer::set_global_parallelism(faer::Par::Seq);
    let simulated: f64 = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(0.5);
    let speed = 320.0 / 3.6;
    let parameters = PantographParameters::default();

    let t = Instant::now();
    let mut sim = CatenarySimulation::try_new(&config(speed)).expect("set-up");
    let setup = t.elapsed().as_secs_f64();
    let steps = (simulated / sim.dt()).round() as usize;
    let mut pantograph = LumpedPantograph::new(parameters);
    let (mut iterations, mut factorizations) = (0, 0);
    let t = Instant::now();
    let cpu = cpu_seconds();
    for _ in 0..steps {
        let r = sim
            .step_monolithic(&mut [&mut pantograph as &mut dyn MonolithicPantograph])
            .expect("step");
        iterations += r.iterations;
        factorizations += r.factorizations;
    }
    let wall = t.elapsed().as_secs_f64();
    let cpu = cpu_seconds() - cpu;
    println!(
        "monolithic: {} unknowns, set-up {setup:.2} s, {steps} steps ({simulated} s simulated) in {wall:.2} s: wall/simulated = {:.2}, CPU/simulated = {:.2}; {:.2} Newton iterations and {:.3} factorisations per step",
        sim.dof_count(),
        wall / simulated,
        cpu / simulated,
        iterations as f64 / steps as f64,
        factorizations as f64 / steps as f64
    );
    println!("  stages: {:?}", sim.timers());

    let mut sim = CatenarySimulation::try_new(&config(speed)).expect("set-up");
    let mut lumped = ThreeMassPantograph::try_new(parameters).expect("pantograph");
    let t = Instant::now();
    let cpu = cpu_seconds();
    for _ in 0..steps {
        let head = HeadInput {
            position: lumped.head_position(),
            velocity: lumped.head_velocity(),
        };
        sim.step_extrapolated(&[head]).expect("step");
        lumped.set_contact_force(sim.contacts()[0].force);
        lumped.step(sim.dt()).expect("pantograph step");
    }
    let wall = t.elapsed().as_secs_f64();
    let cpu = cpu_seconds() - cpu;
    println!(
        "co-simulated (Gauss-Seidel, extrapolated head, no FMI layer): {steps} steps in {wall:.2} s: wall/simulated = {:.2}, CPU/simulated = {:.2}",
        wall / simulated,
        cpu / simulated
    );
    println!("peak resident memory {:.0} MiB", peak_memory_mib());
}
