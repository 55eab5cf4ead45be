//! The linearised catenary model and the split model (options) and the nonlinear model at its
//! default Newton tolerance (the default mode) against the full nonlinear model with a tight Newton tolerance
//! (issue 11 target 2), monolithic, on the default scenario (EN 50318, 10 spans, section
//! 220–330 m): at 320 km/h, at 250 km/h and with two pantographs 100 m apart at 320 km/h
//! (200 m would take the leading one past the 550 m line).
//! Prints a Markdown table (the one in docs/performance.md) and each run's wall and CPU time.
//!
//! `cargo run --release -p contactline --example catenary_models -- [--tolerance 1e-8] [--jobs 2] [--case K] [--models LIST]`
//! (`--case K`: only case K, 0-based, of the three; `--models split,nonlinear`: only those
//! catenary models' runs).

use std::time::Instant;

use catenary::parameters::NEWTON_RELATIVE_TOLERANCE;
use contactline::assessment::analyse;
use contactline::monolithic;
use contactline::scenario::Scenario;
use contactline::scenario::overrides::Overrides;
use contactline_engine::fmi::Value;

struct Case {
    name: &'static str,
    speed_kmh: f64,
    pantographs: usize,
    spacing_m: Option<f64>,
}

const CASES: [Case; 3] = [
    Case {
        name: "320 km/h",
        speed_kmh: 320.0,
        pantographs: 1,
        spacing_m: None,
    },
    Case {
        name: "250 km/h",
        speed_kmh: 250.0,
        pantographs: 1,
        spacing_m: None,
    },
    Case {
        name: "320 km/h, two pantographs 100 m apart (trailing)",
        speed_kmh: 320.0,
        pantographs: 2,
        spacing_m: Some(100.0),
    },
];

/// The runs of every case: (label, catenary model, Newton relative tolerance or the default).
const MODES: [(&str, &str, Option<f64>); 4] = [
    ("linearised", "linearised", None),
    ("split", "split", None),
    ("nonlinear, default tolerance", "nonlinear", None),
    (
        "nonlinear, tight tolerance (reference)",
        "nonlinear",
        Some(f64::NAN),
    ),
];

/// Statistics of the last pantograph (the trailing one of two) and (wall s, simulated s), or
/// why the run failed.
fn run(case: &Case, model: &str, tolerance: Option<f64>) -> Result<(Vec<f64>, f64, f64), String> {
    let mut scenario = Scenario::builtin_default().expect("built-in scenario");
    let fmu = scenario.pantographs[0].fmu.clone();
    scenario
        .apply(&Overrides {
            speed_kmh: Some(case.speed_kmh),
            pantographs: vec![fmu; case.pantographs],
            pantograph_spacing_m: case.spacing_m,
            catenary_model: Some(model.into()),
            ..Overrides::default()
        })
        .expect("overrides");
    if let Some(tolerance) = tolerance {
        scenario.catenary.parameters.insert(
            NEWTON_RELATIVE_TOLERANCE.name.into(),
            Value::Real(tolerance),
        );
    }
    let started = Instant::now();
    let outcome = monolithic::run(&scenario, &mut |_: usize, _: usize, _: f64| {})
        .map_err(|e| e.to_string())?;
    let wall = started.elapsed().as_secs_f64();
    if let Some(failure) = &outcome.failure {
        return Err(format!("{failure:?}"));
    }
    let simulated = outcome.completed_steps as f64 * scenario.simulation.step_s;
    let results = analyse(&scenario, &outcome).map_err(|e| e.to_string())?;
    let s = &results.last().expect("a pantograph").stats;
    Ok((
        vec![
            s.mean, s.std, s.std_0_2, s.std_0_5, s.std_5_20, s.max, s.min,
        ],
        wall,
        simulated,
    ))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map(|v| v.parse::<f64>().expect("a number"))
    };
    let tolerance = value("--tolerance").unwrap_or(1e-8);
    let jobs = value("--jobs").unwrap_or(2.0).max(1.0) as usize;
    let modes = MODES.map(|(label, model, t)| (label, model, t.map(|_| tolerance)));
    // `--models split,nonlinear`: only those models' runs (no reference rows without the
    // nonlinear one).
    let models = args
        .iter()
        .position(|a| a == "--models")
        .and_then(|i| args.get(i + 1));
    let modes: Vec<_> = modes
        .into_iter()
        .filter(|m| models.is_none_or(|list| list.split(',').any(|k| k == m.1)))
        .collect();
    let only = value("--case").map(|k| k as usize);
    let runs: Vec<(usize, usize)> = (0..CASES.len())
        .filter(|c| only.is_none_or(|k| k == *c))
        .flat_map(|c| (0..modes.len()).map(move |m| (c, m)))
        .collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(vec![None; runs.len()]);
    std::thread::scope(|threads| {
        for _ in 0..jobs {
            threads.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    let Some(&(case, mode)) = runs.get(k) else {
                        break;
                    };
                    let (label, model, tolerance) = modes[mode];
                    let out = run(&CASES[case], model, tolerance);
                    match &out {
                        Ok(out) => eprintln!(
                            "{} {label}: {:.1} s wall for {:.2} s simulated; Fm σ σ0-2 σ0-5 σ5-20 max min {:.2?}",
                            CASES[case].name, out.1, out.2, out.0
                        ),
                        Err(e) => eprintln!("{} {label}: failed: {e}", CASES[case].name),
                    }
                    results.lock().expect("lock")[k] = Some(out);
                }
            });
        }
    });
    let results: Vec<_> = results
        .into_inner()
        .expect("lock")
        .into_iter()
        .map(|r| r.expect("every run done"))
        .collect();
    println!(
        "The linearised and split models and the nonlinear model at its default Newton relative \
         tolerance ({:e}) against the nonlinear model at {tolerance:e}, monolithic, EN 50318 line \
         (10 spans), section 220–330 m, 0.5 ms:\n",
        NEWTON_RELATIVE_TOLERANCE.default
    );
    println!(
        "| case | model | Fm N | σ N | σ0–2 N | σ0–5 N | σ5–20 N | max N | min N |\n\
         |---|---|---|---|---|---|---|---|---|"
    );
    let row = |values: &[f64]| {
        values
            .iter()
            .map(|v| format!("{v:.2}"))
            .collect::<Vec<_>>()
            .join(" | ")
    };
    for (k, of_case) in results.chunks(modes.len()).enumerate() {
        let case = &CASES[runs[k * modes.len()].0];
        for (m, result) in of_case.iter().enumerate() {
            let name = if m == 0 { case.name } else { "" };
            match result {
                Ok(out) => println!("| {name} | {} | {} |", modes[m].0, row(&out.0)),
                Err(e) => println!("| {name} | {} | failed: {e} |||||||", modes[m].0),
            }
        }
        // The reference (the tight tolerance) is the last mode when it is run.
        let (true, Ok(reference)) = (
            modes.last().is_some_and(|m| m.2.is_some()),
            &of_case[modes.len() - 1],
        ) else {
            continue;
        };
        for (m, result) in of_case[..modes.len() - 1].iter().enumerate() {
            let Ok(out) = result else { continue };
            let differences = out
                .0
                .iter()
                .zip(&reference.0)
                .map(|(l, r)| format!("{:+.3} %", 100.0 * (l - r) / r))
                .collect::<Vec<_>>()
                .join(" | ");
            println!("| | {} − reference | {differences} |", modes[m].0);
        }
    }
}
