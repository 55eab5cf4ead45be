//! The linearised catenary model (an option; the nonlinear one is the default) against the full nonlinear model with a tight
//! Newton tolerance, monolithic, on the default scenario (EN 50318, 10 spans, section
//! 220–330 m): at 320 km/h, at 250 km/h and with two pantographs 100 m apart at 320 km/h
//! (200 m would take the leading one past the 550 m line).
//! Prints a Markdown table (the one in docs/performance.md) and each run's wall and CPU time.
//!
//! `cargo run --release -p contactline --example catenary_models -- [--tolerance 1e-8] [--jobs 2]`

use std::time::Instant;

use contactline::analysis::analyse;
use contactline::fmi::Value;
use contactline::monolithic;
use contactline::scenario::Scenario;
use contactline::scenario::overrides::Overrides;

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

/// Statistics of the last pantograph (the trailing one of two) and (wall s, simulated s).
fn run(case: &Case, model: &str, tolerance: f64) -> (Vec<f64>, f64, f64) {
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
    scenario
        .catenary
        .parameters
        .insert("newton_relative_tolerance".into(), Value::Real(tolerance));
    let started = Instant::now();
    let outcome =
        monolithic::run(&scenario, &mut |_: usize, _: usize, _: f64| {}).expect("monolithic run");
    let wall = started.elapsed().as_secs_f64();
    assert_eq!(outcome.failure, None, "{} {model}", case.name);
    let simulated = outcome.completed_steps as f64 * scenario.simulation.step_s;
    let results = analyse(&scenario, &outcome).expect("analysis");
    let s = &results.last().expect("a pantograph").stats;
    (
        vec![
            s.mean, s.std, s.std_0_2, s.std_0_5, s.std_5_20, s.max, s.min,
        ],
        wall,
        simulated,
    )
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
    let runs: Vec<(usize, &str)> = (0..CASES.len())
        .flat_map(|c| [(c, "linearised"), (c, "nonlinear")])
        .collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(vec![None; runs.len()]);
    std::thread::scope(|threads| {
        for _ in 0..jobs {
            threads.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    let Some(&(case, model)) = runs.get(k) else {
                        break;
                    };
                    let out = run(&CASES[case], model, tolerance);
                    eprintln!(
                        "{} {model}: {:.1} s wall for {:.2} s simulated; Fm σ σ0-2 σ0-5 σ5-20 max min {:.2?}",
                        CASES[case].name, out.1, out.2, out.0
                    );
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
        "Linearised model against the nonlinear model (Newton relative tolerance {tolerance:e}), \
         monolithic, EN 50318 line (10 spans), section 220–330 m, 0.5 ms:\n"
    );
    println!(
        "| case | model | Fm N | σ N | σ0–2 N | σ0–5 N | σ5–20 N | max N | min N |\n\
         |---|---|---|---|---|---|---|---|---|"
    );
    for (c, case) in CASES.iter().enumerate() {
        let (linear, reference) = (&results[2 * c].0, &results[2 * c + 1].0);
        let row = |values: &[f64]| {
            values
                .iter()
                .map(|v| format!("{v:.2}"))
                .collect::<Vec<_>>()
                .join(" | ")
        };
        println!("| {} | linearised | {} |", case.name, row(linear));
        println!("| | nonlinear | {} |", row(reference));
        let differences = linear
            .iter()
            .zip(reference)
            .map(|(l, r)| format!("{:+.3} %", 100.0 * (l - r) / r))
            .collect::<Vec<_>>()
            .join(" | ");
        println!("| | difference | {differences} |");
    }
}
