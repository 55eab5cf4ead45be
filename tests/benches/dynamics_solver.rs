//! Speed of the dynamics solver on one core: wall time ÷ simulated time, Newton iterations,
//! factorisations, per-stage times and peak memory for
//! 1. the oracle wire (60 m, 240 elements) under a 120 N load moving at 300 km/h,
//! 2. the 10-span EN 50318 line (after form-finding) under a 170 N uplift moving at 320 km/h
//!    from support 2 (a constant force, no pantograph).
//!
//! Run: `taskset -c 0 cargo bench -p integration-tests --bench dynamics_solver [-- SIMULATED_SECONDS]`
//! (default 0.25 s on EN 50318; the oracle runs its whole 0.72 s pass).
//! Environment overrides for comparing levers: `PERF_ABS_TOL` (N), `PERF_REL_TOL`,
//! `PERF_SLOW_RATIO`, `PERF_NEWTON` (`full`, `per-step`, `modified`), `PERF_TRACE` (a file: uplift under the load
//! per step, for comparing the accuracy of two runs).

use std::io::Write;
use std::time::Instant;

use catenary::analysis::StaticAnalysis;
use catenary::assembly::{Assembly, LoadCase};
use catenary::dynamics::{
    DynamicState, DynamicSystem, DynamicsParams, LinearSolver, MovingLoad, NewtonMode, Stepper,
    StructureSystem,
};
use catenary::linalg::EnvelopeCholesky;
use catenary::line::builtin_line;
use catenary::mesh::mesh_line;
use nalgebra::Vector3;

mod support;
use support::{cpu_seconds, peak_memory_mib};

fn params() -> DynamicsParams {
    let mut p = DynamicsParams::default();
    let env = |name: &str| std::env::var(name).ok();
    if let Some(v) = env("PERF_ABS_TOL").and_then(|s| s.parse().ok()) {
        p.residual_tolerance = v;
    }
    if let Some(v) = env("PERF_REL_TOL").and_then(|s| s.parse().ok()) {
        p.relative_tolerance = v;
    }
    if let Some(v) = env("PERF_SLOW_RATIO").and_then(|s| s.parse().ok()) {
        p.slow_convergence_ratio = v;
    }
    match env("PERF_SOLVER").as_deref() {
        Some("faer") => p.linear_solver = LinearSolver::FaerSparse,
        Some("envelope") | None => {}
        Some(other) => panic!("PERF_SOLVER={other}: expected envelope or faer"),
    }
    match env("PERF_NEWTON").as_deref() {
        Some("full") => p.newton = NewtonMode::Full,
        Some("per-step") => p.newton = NewtonMode::ModifiedPerStep,
        Some("modified") | None => {}
        Some(other) => panic!("PERF_NEWTON={other}: expected full, per-step or modified"),
    }
    p
}

fn height(system: &mut StructureSystem<'_>, q: &[f64], x: f64) -> f64 {
    system.configuration_of(q);
    let point = system
        .contact_wire_point(x)
        .expect("point on the contact wire");
    system.position(point).z
}

/// Runs `steps` steps; returns (wall s, iterations, factorisations, largest uplift under the
/// load in m).
fn run(
    label: &str,
    system: &mut StructureSystem<'_>,
    load: MovingLoad,
    state: &mut DynamicState,
    steps: usize,
) {
    let p = params();
    let mut trace = std::env::var("PERF_TRACE")
        .ok()
        .map(|f| std::fs::File::create(format!("{f}.{label}")).expect("trace file"));
    let z0: Vec<f64> = (0..=steps)
        .map(|k| height(system, &state.q, load.position(k as f64 * p.dt)))
        .collect();
    let t = Instant::now();
    let mut stepper = Stepper::try_new(system, p, state).expect("stepper");
    let setup = t.elapsed().as_secs_f64();
    let (mut iterations, mut factorizations) = (0, 0);
    let mut wall = 0.0;
    let cpu_start = cpu_seconds();
    let mut peak: f64 = 0.0;
    for z_static in &z0[1..] {
        let t = Instant::now();
        let report = stepper.step(system, state).expect("step");
        wall += t.elapsed().as_secs_f64();
        iterations += report.iterations;
        factorizations += report.factorizations;
        let uplift = height(system, &state.q, load.position(state.t)) - z_static;
        peak = peak.max(uplift);
        if let Some(f) = trace.as_mut() {
            writeln!(f, "{:.6} {:.9e}", state.t, uplift).expect("trace");
        }
    }
    let cpu = cpu_seconds() - cpu_start;
    let simulated = steps as f64 * p.dt;
    let timers = stepper.timers();
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3 / steps as f64;
    println!(
        "{label}: {} unknowns, {steps} steps ({simulated:.3} s simulated) in {wall:.2} s: wall/simulated = {:.2} (CPU/simulated {:.2}, includes the uplift read-out); stepper set-up {setup:.2} s",
        system.assembly().dof_count(),
        wall / simulated,
        cpu / simulated
    );
    println!(
        "  {:.2} Newton iterations and {:.4} factorisations per step; peak uplift under the load {:.3} mm",
        iterations as f64 / steps as f64,
        factorizations as f64 / steps as f64,
        peak * 1e3
    );
    println!(
        "  per step (ms): force {:.3}, residual+assembly {:.3}, factorise {:.3}, solve {:.3}, predict {:.3}, active set+commit {:.3}, total {:.3}",
        ms(timers.force),
        ms(timers.assemble),
        ms(timers.factorize),
        ms(timers.solve),
        ms(timers.predict),
        ms(timers.commit),
        ms(timers.total())
    );
}

/// Fastest of `repeats` calls of `f` (ms): robust against other processes on the core.
fn fastest_ms(repeats: usize, mut f: impl FnMut()) -> f64 {
    (0..repeats)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .fold(f64::INFINITY, f64::min)
}

/// Cost of one force evaluation without and with the tangent, fastest of several calls.
fn kernel_costs(label: &str, system: &mut StructureSystem<'_>, state: &DynamicState) {
    let n = system.dof_count();
    let nnz = system.pattern().row_idx().len();
    let (mut force, mut tangent) = (vec![0.0; n], vec![0.0; nnz]);
    let force_only = fastest_ms(30, || {
        system.force(state.t, &state.q, &state.v, &mut force, None);
    });
    let with_tangent = fastest_ms(10, || {
        system.force(state.t, &state.q, &state.v, &mut force, Some(&mut tangent));
    });
    println!(
        "  {label} kernels (fastest call): force only {force_only:.3} ms, force + tangent {with_tangent:.3} ms"
    );
}

/// Envelope Cholesky against faer's sparse Cholesky on the iteration matrix
/// $M/(\beta\Delta t^2) + K$ of `system` at `state`: factorisation and solve, fastest calls.
fn solver_comparison(label: &str, system: &mut StructureSystem<'_>, state: &DynamicState) {
    use faer::linalg::solvers::Solve;
    let n = system.dof_count();
    let pattern = system.pattern().to_owned().expect("pattern");
    let nnz = pattern.row_idx().len();
    let (mut force, mut tangent, mut mass) = (vec![0.0; n], vec![0.0; nnz], vec![0.0; nnz]);
    system.force(state.t, &state.q, &state.v, &mut force, Some(&mut tangent));
    system.mass_values(&mut mass);
    let dt = params().dt;
    let jacobian: Vec<f64> = mass
        .iter()
        .zip(&tangent)
        .map(|(m, k)| m + 0.25 * dt * dt * k)
        .collect();
    let rhs: Vec<f64> = (0..n).map(|i| ((i * 7) % 11) as f64 - 5.0).collect();
    let mut envelope = EnvelopeCholesky::new(pattern.as_ref());
    let env_factor = fastest_ms(5, || envelope.factorize(&jacobian).expect("SPD"));
    let mut x = rhs.clone();
    let env_solve = fastest_ms(20, || {
        x.copy_from_slice(&rhs);
        envelope.solve_in_place(&mut x);
    });
    // The linearised stepper's columns of the inverse: a local solve against a full solve
    // of the unit vector.
    let k = n / 2;
    let mut unit = vec![0.0; n];
    let full_column = fastest_ms(20, || {
        unit.fill(0.0);
        unit[envelope.layout().order()[k]] = 1.0;
        envelope.solve_in_place(&mut unit);
    });
    let mut kept = 0;
    let local_column = fastest_ms(20, || {
        kept = envelope.inverse_column(k, 1e-18).1.len();
    });
    println!(
        "  {label} column of the inverse (fastest call, ms): full solve {full_column:.3}, local {local_column:.3} ({kept} entries computed)"
    );
    let matrix = faer::sparse::SparseColMat::new(pattern.clone(), jacobian.clone());
    let symbolic =
        faer::sparse::linalg::solvers::SymbolicLlt::try_new(pattern.as_ref(), faer::Side::Lower)
            .expect("symbolic");
    let mut llt = None;
    let faer_factor = fastest_ms(5, || {
        llt = Some(
            faer::sparse::linalg::solvers::Llt::try_new_with_symbolic(
                symbolic.clone(),
                matrix.as_ref(),
                faer::Side::Lower,
            )
            .expect("SPD"),
        );
    });
    let llt = llt.expect("factorised");
    let mut y = faer::Mat::from_fn(n, 1, |i, _| rhs[i]);
    let faer_solve = fastest_ms(20, || {
        for i in 0..n {
            y[(i, 0)] = rhs[i];
        }
        llt.solve_in_place(y.as_mut());
    });
    // The residual's products M a and C v (Rayleigh C = 0.0125 M + 1e-4 K): compressed
    // columns (both triangles, mass without its structural zeros) against one pass over the
    // lower envelope.
    let damping: Vec<f64> = mass
        .iter()
        .zip(&tangent)
        .map(|(m, k)| 0.0125 * m + 1e-4 * k)
        .collect();
    let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
    let mass_entries: Vec<(usize, usize, f64)> = (0..n)
        .flat_map(|j| (col_ptr[j]..col_ptr[j + 1]).map(move |k| (j, k)))
        .filter(|&(_, k)| mass[k] != 0.0)
        .map(|(j, k)| (row_idx[k], j, mass[k]))
        .collect();
    let (mut ma, mut cv) = (vec![0.0; n], vec![0.0; n]);
    let csc_products = fastest_ms(20, || {
        ma.fill(0.0);
        cv.fill(0.0);
        for &(i, j, m) in &mass_entries {
            ma[i] += m * rhs[j];
        }
        for j in 0..n {
            for k in col_ptr[j]..col_ptr[j + 1] {
                cv[row_idx[k]] += damping[k] * rhs[j];
            }
        }
    });
    let layout = envelope.layout();
    let (mut m_env, mut c_env) = (vec![0.0; layout.len()], vec![0.0; layout.len()]);
    layout.gather(&mass, &mut m_env);
    layout.gather(&damping, &mut c_env);
    let mut w = vec![0.0; n];
    let (mut z1, mut z2) = (vec![0.0; n], vec![0.0; n]);
    let envelope_products = fastest_ms(20, || {
        layout.permute(&rhs, &mut w);
        layout.multiply_pair((&m_env, &w, &mut z1), (&c_env, &w, &mut z2));
        layout.unpermute(&z1, &mut ma);
        layout.unpermute(&z2, &mut cv);
    });
    println!(
        "  {label} residual products M a, C v (fastest call, ms): compressed columns {csc_products:.3}, envelope pair {envelope_products:.3}"
    );
    let difference = (0..n).map(|i| (x[i] - y[(i, 0)]).abs()).fold(0.0, f64::max);
    let size = (0..n).map(|i| x[i].abs()).fold(0.0, f64::max);
    println!(
        "  {label} linear solver (fastest call, ms): envelope (RCM, half-bandwidth {}, {} stored) factorise {env_factor:.3}, solve {env_solve:.3}; faer sparse LLT (AMD) factorise {faer_factor:.3}, solve {faer_solve:.3}; max |x_env - x_faer| / max |x| = {:.1e}",
        envelope.layout().half_bandwidth(),
        envelope.layout().len(),
        difference / size
    );
}

fn main() {
    faer::set_global_parallelism(faer::Par::Seq);
    let simulated: f64 = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(0.25);
    println!("parameters: {:?}", params());

    // 1. Oracle wire: 120 N moving at 300 km/h over the whole 60 m.
    let line = builtin_line("single-wire").expect("line");
    let assembly = Assembly::try_new(mesh_line(&line).expect("mesh")).expect("assembly");
    let configuration = assembly.mesh.reference.clone();
    let no_gravity = LoadCase {
        gravity_factor: 0.0,
    };
    let mut system = StructureSystem::try_new(&assembly, no_gravity, &configuration).expect("sys");
    let load = MovingLoad {
        x0: 0.0,
        speed: 300.0 / 3.6,
        force: Vector3::new(0.0, 0.0, 120.0),
    };
    system.set_moving_loads(&[load]);
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&configuration));
    let steps = (54.0 / load.speed / params().dt).round() as usize;
    run("oracle wire", &mut system, load, &mut state, steps);
    kernel_costs("oracle wire", &mut system, &state);

    // 2. EN 50318, 10 spans, 170 N uplift at 320 km/h from support 2.
    let line = builtin_line("en50318").expect("line");
    let t = Instant::now();
    let analysis = StaticAnalysis::run(&line).expect("statics");
    println!(
        "EN 50318 statics (form-finding) {:.2} s",
        t.elapsed().as_secs_f64()
    );
    let mut system = StructureSystem::try_new(&analysis.assembly, LoadCase::default(), &analysis.q)
        .expect("system");
    let load = MovingLoad {
        x0: line.supports[2].x,
        speed: 320.0 / 3.6,
        force: Vector3::new(0.0, 0.0, 170.0),
    };
    system.set_moving_loads(&[load]);
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&analysis.q));
    let steps = (simulated / params().dt).round() as usize;
    run(
        "EN 50318 moving 170 N",
        &mut system,
        load,
        &mut state,
        steps,
    );
    kernel_costs("EN 50318", &mut system, &state);
    solver_comparison("EN 50318", &mut system, &state);
    println!("peak resident memory {:.0} MiB", peak_memory_mib());
}
