//! Scaling and memory of the catenary with the line length (docs/performance.md, "Scaling and
//! memory"): lines of 5, 10, 20 and 50 spans built from the EN 50318 line data, the two-section
//! line, and the pinned 600 m wire of the comparison with Exudyn. Prints figures; asserts
//! nothing about speed.
//!
//! Run: `taskset -c 0 cargo bench -p integration-tests --bench scaling [-- CASE ... [--steps N]
//! [--model MODEL]]` with CASE among `5 10 20 50 two-sections wire` (default: all), N the time
//! steps of each dynamics run (default 300), MODEL the catenary model `nonlinear` (default),
//! `linearised` or `split` (`catenary::parameters::CatenaryModel`). Each case runs in a child process of its own, so its peak
//! resident memory (VmHWM) is its own. One core: faer runs sequentially.
//!
//! Per line: unknowns (and the estimate of `catenary::line::estimate_size` made before
//! meshing), CPU of the static analysis (meshing + form-finding + equilibrium), peak memory
//! after it, CPU per simulated second of the dynamics (Catenary model with the three-mass
//! pantograph, co-simulated as the Catenary FMU steps: head extrapolated, no FMI layer;
//! EN 50318 speed 320 km/h from x = 0), peak memory of the whole run, bytes per unknown.
//!
//! The wire: static sag under gravity, the first vertical eigenfrequencies (no gravity, by
//! subspace iteration with the sparse factor of K), and CPU per Newmark step of the free
//! vibration that `examples/peers/exudyn_pinned_wire.py` times in Exudyn.

use std::process::Command;
use std::time::Instant;

use catenary::analysis::StaticAnalysis;
use catenary::assembly::{Assembly, LoadCase};
use catenary::contact::ContactSystem;
use catenary::dynamics::{DynamicState, DynamicsParams, Stepper, StructureSystem};
use catenary::linalg::subspace_iteration;
use catenary::line::{Line, estimate_size, load_line, parse_line};
use catenary::linearised::LinearisedStepper;
use catenary::mesh::mesh_line;
use catenary::parameters::CatenaryModel;
use catenary::simulation::{CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig};
use catenary::statics::{NewtonOptions, solve_equilibrium};
use pantograph_lumped::{PantographParameters, ThreeMassPantograph};

// The support's process CPU clock (10 ms ticks) is unused here: the thread clock below is finer.
#[allow(dead_code)]
mod support;
use support::peak_memory_mib;

const CASES: &[&str] = &[
    "5",
    "10",
    "20",
    "50",
    "two-sections",
    "chengdu-chongqing",
    "wire",
];

/// EN 50318 line data (examples/lines/en50318.toml) with `spans` spans in its one section.
fn en50318_with_spans(spans: usize) -> Line {
    let text = include_str!("../../examples/lines/en50318.toml");
    assert!(text.contains("count = 10") && text.contains("last_support = 10"));
    let text = text
        .replace("count = 10", &format!("count = {spans}"))
        .replace("last_support = 10", &format!("last_support = {spans}"));
    parse_line(&text, &format!("EN 50318 line data, {spans} spans")).expect("line")
}

fn example(name: &str) -> Line {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/lines")
        .join(name);
    load_line(&path).expect("line")
}

/// CPU time of this thread (s) from /proc/thread-self/schedstat (ns resolution; the
/// process ticks of /proc/self/stat are 10 ms).
fn thread_cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

fn line_case(name: &str, steps: usize, model: CatenaryModel) {
    let line = match name {
        "two-sections" => example("two-sections.toml"),
        "chengdu-chongqing" => example("chengdu-chongqing.toml"),
        spans => en50318_with_spans(spans.parse().expect("span count")),
    };
    let estimate = estimate_size(&line);
    let base = peak_memory_mib();
    let t = thread_cpu();
    let analysis = StaticAnalysis::run(&line).expect("static analysis");
    let statics_cpu = thread_cpu() - t;
    let unknowns = analysis.assembly.dof_count();
    let form_unknowns = analysis.assembly.mesh.height_targets.len();
    let statics_peak = peak_memory_mib();
    drop(analysis);

    let speed = 320.0 / 3.6;
    let mut config = SimulationConfig::new(
        line.clone(),
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: 169.0,
        }],
    );
    config.model = model;
    if let Some(theta) = std::env::var("PERF_REMAINDER_THRESHOLD")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        config.dynamics.remainder_threshold = theta;
    }
    let mut sim = CatenarySimulation::try_new(&config).expect("set-up");
    let mut pantograph =
        ThreeMassPantograph::try_new(PantographParameters::default()).expect("pantograph");
    let (mut iterations, mut factorizations) = (0, 0);
    let t = thread_cpu();
    let wall = Instant::now();
    for _ in 0..steps {
        let head = HeadInput {
            position: pantograph.head_position(),
            velocity: pantograph.head_velocity(),
        };
        let r = sim.step_extrapolated(&[head]).expect("step");
        iterations += r.iterations;
        factorizations += r.factorizations;
        pantograph.set_contact_force(sim.contacts()[0].force);
        pantograph.step(sim.dt()).expect("pantograph step");
    }
    let cpu = thread_cpu() - t;
    let wall = wall.elapsed().as_secs_f64();
    let simulated = steps as f64 * sim.dt();
    let stages = sim.timers();
    let per_step = |d: std::time::Duration| d.as_secs_f64() * 1e3 / steps as f64;
    println!(
        "STAGES {name} model={} ms_per_step predict={:.4} force={:.4} assemble={:.4} factorize={:.4} solve={:.4} commit={:.4}",
        model.name(),
        per_step(stages.predict),
        per_step(stages.force),
        per_step(stages.assemble),
        per_step(stages.factorize),
        per_step(stages.solve),
        per_step(stages.commit)
    );
    let peak = peak_memory_mib();
    let mib = 1024.0 * 1024.0;
    println!(
        "ROW {name} model={} spans={} unknowns={unknowns} estimated_unknowns={} form_unknowns={form_unknowns} statics_cpu_s={statics_cpu:.3} statics_peak_mib={statics_peak:.1} cpu_per_simulated_s={:.2} wall_per_simulated_s={:.2} steps={steps} iterations_per_step={:.2} factorizations_per_step={:.3} peak_mib={peak:.1} estimated_mib={:.1} base_mib={base:.1} bytes_per_unknown={:.0}",
        model.name(),
        line.spans.len(),
        estimate.unknowns,
        cpu / simulated,
        wall / simulated,
        iterations as f64 / steps as f64,
        factorizations as f64 / steps as f64,
        estimate.bytes as f64 / mib,
        (peak - base) * mib / unknowns as f64,
    );
}

/// z position and z slope unknowns of the wire's nodes with their design x.
fn vertical_unknowns(asm: &Assembly) -> Vec<(f64, Option<usize>, Option<usize>)> {
    let mesh = &asm.mesh;
    mesh.nodes
        .iter()
        .map(|n| {
            (
                n.x,
                mesh.dof(n.position[2]).map(|d| d.0),
                mesh.dof(n.slope[2]).map(|d| d.0),
            )
        })
        .collect()
}

/// Lowest `count` vertical eigenfrequencies (Hz) of the wire at configuration `q`: subspace
/// iteration from start vectors sin(kπx/L) in z only (y and z decouple on the straight wire).
fn vertical_frequencies(asm: &Assembly, q: &[f64], length: f64, count: usize) -> Vec<f64> {
    let n = asm.dof_count();
    let block = count + 4;
    let mut start = vec![0.0; n * block];
    let nodes = vertical_unknowns(asm);
    for j in 0..block {
        let kx = (j + 1) as f64 * std::f64::consts::PI / length;
        for &(xn, z, dz) in &nodes {
            if let Some(z) = z {
                start[j * n + z] = (kx * xn).sin();
            }
            if let Some(dz) = dz {
                start[j * n + dz] = kx * (kx * xn).cos();
            }
        }
    }
    let eig = subspace_iteration(&asm.tangent(q), &asm.mass_matrix(), start, 12).expect("modes");
    eig.values[..count]
        .iter()
        .map(|w2| w2.sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

/// The timed run of the wire: the static state `q` released with v_z = v0 sin(πx/L), Newmark,
/// no damping; prints the cost per step and its stages; returns the CPU ms per step.
fn free_vibration(
    asm: &Assembly,
    q: &[f64],
    length: f64,
    steps: usize,
    params: DynamicsParams,
    model: CatenaryModel,
    label: &str,
) -> f64 {
    let v0 = 0.1;
    let system = StructureSystem::try_new(asm, LoadCase::default(), q).expect("system");
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(q));
    let kx = std::f64::consts::PI / length;
    for (x, z, dz) in vertical_unknowns(asm) {
        if let Some(z) = z {
            state.v[z] = v0 * (kx * x).sin();
        }
        if let Some(dz) = dz {
            state.v[dz] = v0 * kx * (kx * x).cos();
        }
    }
    // No collector: the wire vibrates freely (the linearised stepper steps a contact system).
    let mut system = ContactSystem::new(system, Vec::new(), 0.0);
    let mut stepper = match model {
        CatenaryModel::Nonlinear => WireStepper::Nonlinear(Box::new(
            Stepper::try_new(system.structure_mut(), params, &mut state).expect("stepper"),
        )),
        CatenaryModel::Linearised => WireStepper::Linearised(Box::new(
            LinearisedStepper::try_new(&mut system, params, &mut state).expect("stepper"),
        )),
        // The split model is the linearised stepper with the nonlinear remainder.
        CatenaryModel::Split => WireStepper::Linearised(Box::new(
            LinearisedStepper::try_new_with(&mut system, params, &mut state, true)
                .expect("stepper"),
        )),
    };
    let (mut iterations, mut factorizations) = (0, 0);
    let t = thread_cpu();
    let wall = Instant::now();
    for _ in 0..steps {
        let r = match &mut stepper {
            WireStepper::Nonlinear(s) => s.step(system.structure_mut(), &mut state),
            WireStepper::Linearised(s) => s.step(&mut system, &mut state),
        }
        .expect("step");
        iterations += r.iterations;
        factorizations += r.factorizations;
    }
    let cpu = thread_cpu() - t;
    let wall = wall.elapsed().as_secs_f64();
    println!(
        "wire ({label}, {} model): free vibration, {steps} Newmark steps of {} ms: {:.3} ms CPU/step ({:.3} ms wall/step), {:.2} iterations and {:.3} factorisations per step",
        model.name(),
        params.dt * 1e3,
        cpu / steps as f64 * 1e3,
        wall / steps as f64 * 1e3,
        iterations as f64 / steps as f64,
        factorizations as f64 / steps as f64
    );
    let per_step = |d: std::time::Duration| d.as_secs_f64() / steps as f64 * 1e3;
    let timers = match &stepper {
        WireStepper::Nonlinear(s) => s.timers(),
        WireStepper::Linearised(s) => s.timers(),
    };
    println!(
        "wire ({label}): stages (wall ms/step): predict {:.3}, force {:.3}, residual/assembly {:.3}, factorisation {:.3}, solves {:.3}, commit {:.3}",
        per_step(timers.predict),
        per_step(timers.force),
        per_step(timers.assemble),
        per_step(timers.factorize),
        per_step(timers.solve),
        per_step(timers.commit)
    );
    cpu / steps as f64 * 1e3
}

/// The stepper of the chosen catenary model.
enum WireStepper {
    Nonlinear(Box<Stepper>),
    Linearised(Box<LinearisedStepper>),
}

fn wire_case(steps: usize, model: CatenaryModel) {
    let line = example("pinned-wire-600m.toml");
    let length = line.spans[0].length;
    let base = peak_memory_mib();
    let asm = Assembly::try_new(mesh_line(&line).expect("mesh")).expect("assembly");
    let n = asm.dof_count();
    println!(
        "wire: {length} m, {} elements, {n} unknowns ({} coordinates)",
        asm.mesh.beams.len(),
        asm.mesh.coordinate_count()
    );
    let t = thread_cpu();
    let frequencies = vertical_frequencies(&asm, &asm.mesh.reference, length, 3);
    println!(
        "wire: vertical frequencies without gravity {:.6?} Hz (subspace iteration, {:.2} s CPU)",
        frequencies,
        thread_cpu() - t
    );
    // Static sag: 30 m from a straight start, in small load steps.
    let mut q = asm.mesh.reference.clone();
    let options = NewtonOptions {
        load_steps: 40,
        ..Default::default()
    };
    let t = thread_cpu();
    let report = solve_equilibrium(&asm, &mut q, LoadCase::default(), None, options)
        .expect("static equilibrium");
    let mid = asm.mesh.contact_wire_points_at(0.5 * length)[0];
    let sag = -asm.mesh.position_of(mid, &q).z;
    println!(
        "wire: static sag at midspan under gravity {sag:.5} m ({} Newton iterations, {:.2} s CPU)",
        report.iterations,
        thread_cpu() - t
    );
    // Default tolerances (the Catenary FMU's), then tight ones closer to Exudyn's.
    let ms = free_vibration(
        &asm,
        &q,
        length,
        steps,
        DynamicsParams::default(),
        model,
        "default tolerances",
    );
    let tight = DynamicsParams {
        relative_tolerance: 1e-7,
        ..DynamicsParams::default()
    };
    if model == CatenaryModel::Nonlinear {
        free_vibration(
            &asm,
            &q,
            length,
            steps,
            tight,
            model,
            "relative tolerance 1e-7",
        );
    }
    println!(
        "ROW wire model={} unknowns={n} sag_m={sag:.5} f1_hz={:.6} f2_hz={:.6} f3_hz={:.6} ms_per_step={:.3} peak_mib={:.1} base_mib={base:.1}",
        model.name(),
        frequencies[0],
        frequencies[1],
        frequencies[2],
        ms,
        peak_memory_mib()
    );
}

fn main() {
    faer::set_global_parallelism(faer::Par::Seq);
    let args: Vec<String> = std::env::args().skip(1).collect();
    let steps = args
        .iter()
        .position(|a| a == "--steps")
        .and_then(|i| args.get(i + 1)?.parse::<usize>().ok())
        .unwrap_or(300);
    let model = match args.iter().position(|a| a == "--model") {
        Some(i) => {
            let name = args.get(i + 1).map_or("", String::as_str);
            CatenaryModel::ALL
                .into_iter()
                .find(|m| m.name() == name)
                .unwrap_or_else(|| {
                    panic!("--model {name:?}: expected linearised, nonlinear or split")
                })
        }
        None => CatenaryModel::Nonlinear,
    };
    if let Some(i) = args.iter().position(|a| a == "--case") {
        match args[i + 1].as_str() {
            "wire" => wire_case(steps, model),
            name => line_case(name, steps, model),
        }
        return;
    }
    let chosen: Vec<&str> = CASES
        .iter()
        .copied()
        .filter(|c| args.iter().any(|a| a == c))
        .collect();
    let chosen = if chosen.is_empty() {
        CASES.to_vec()
    } else {
        chosen
    };
    let exe = std::env::current_exe().expect("own executable");
    println!(
        "load average before: {}",
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .trim()
    );
    for case in chosen {
        let out = Command::new(&exe)
            .args(["--case", case, "--steps", &steps.to_string()])
            .args(["--model", model.name()])
            .output()
            .expect("child");
        print!("{}", String::from_utf8_lossy(&out.stdout));
        if !out.status.success() {
            println!(
                "case {case} failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
    println!(
        "load average after: {}",
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .trim()
    );
}
