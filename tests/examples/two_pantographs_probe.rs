//! Pantographs on a line, monolithic, with a probe of the contact wire under each one: writes
//! per step `t` and, per pantograph, the contact force, the wire height, the head position,
//! the longitudinal displacement of the touched material point and the contact wire's axial
//! strain there, as CSV to stdout. Used for docs/validation.md, "Two pantographs: the
//! trailing pantograph" (compare a pair with the same pantograph alone).
//!
//! `cargo run --release -p integration-tests --example two_pantographs_probe -- LINE STOP_S X0[,X0...]`
//! (LINE: built-in name or file; X0: start x of each pantograph, leading first). Optional
//! environment: `SPEED_KMH` (default 320), `RELATIVE_TOLERANCE` and `RESIDUAL_TOLERANCE`
//! (Newton), `RAYLEIGH_BETA`, `RAYLEIGH_ALPHA`, `NEWTON=full`.

use catenary::coupling::MonolithicPantograph;
use catenary::dynamics::NewtonMode;
use catenary::line::resolve_line;
use catenary::simulation::{CatenarySimulation, PantographPlacement, SimulationConfig};
use pantograph_lumped::PantographParameters;
use pantograph_lumped_coupling::LumpedPantograph;

fn env(name: &str) -> Option<f64> {
    std::env::var(name).ok().map(|v| v.parse().expect(name))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [line, stop, starts] = &args[..] else {
        panic!("usage: two_pantographs_probe LINE STOP_S X0[,X0...]");
    };
    let stop: f64 = stop.parse().unwrap();
    let starts: Vec<f64> = starts.split(',').map(|x| x.parse().unwrap()).collect();
    let speed = env("SPEED_KMH").unwrap_or(320.0) / 3.6;
    let parameters = PantographParameters {
        speed,
        ..PantographParameters::default()
    };
    let mut pantographs: Vec<LumpedPantograph> = starts
        .iter()
        .map(|_| LumpedPantograph::new(parameters))
        .collect();
    let placements = starts
        .iter()
        .zip(&pantographs)
        .map(|(&x0, p)| PantographPlacement {
            x0,
            static_force: p.static_contact_force(),
        })
        .collect();
    let mut config = SimulationConfig::new(resolve_line(line).unwrap(), speed, placements);
    if let Some(v) = env("RELATIVE_TOLERANCE") {
        config.dynamics.relative_tolerance = v;
    }
    if let Some(v) = env("RESIDUAL_TOLERANCE") {
        config.dynamics.residual_tolerance = v;
    }
    if let Some(v) = env("RAYLEIGH_BETA") {
        config.dynamics.rayleigh.beta = v;
    }
    if let Some(v) = env("RAYLEIGH_ALPHA") {
        config.dynamics.rayleigh.alpha = v;
    }
    if std::env::var("NEWTON").is_ok_and(|v| v == "full") {
        config.dynamics.newton = NewtonMode::Full;
    }
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    let mut header = vec!["t".to_string()];
    for i in 1..=starts.len() {
        for name in ["force", "wire_height", "head", "u", "strain"] {
            header.push(format!("{name}{i}"));
        }
    }
    println!("{}", header.join(","));
    let steps = (stop / sim.dt()).round() as usize;
    let print = |sim: &mut CatenarySimulation, pantographs: &[LumpedPantograph]| {
        let mut row = vec![format!("{:.6}", sim.time())];
        for (i, p) in pantographs.iter().enumerate() {
            let c = sim.contacts()[i];
            let (position, strain) = sim.contact_wire_probe(c.x).unwrap();
            row.push(format!("{:.6}", c.force));
            row.push(format!("{:.9}", c.wire_height));
            row.push(format!("{:.9}", p.head_position()));
            row.push(format!("{:.9e}", position.x - c.x));
            row.push(format!("{:.9e}", strain));
        }
        println!("{}", row.join(","));
    };
    print(&mut sim, &pantographs);
    for _ in 0..steps {
        let mut refs: Vec<&mut dyn MonolithicPantograph> = pantographs
            .iter_mut()
            .map(|p| p as &mut dyn MonolithicPantograph)
            .collect();
        sim.step_monolithic(&mut refs).unwrap();
        print(&mut sim, &pantographs);
    }
}
