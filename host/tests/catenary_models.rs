//! The fast catenary models (options; the nonlinear one is the default) against the full
//! nonlinear model with a tight Newton tolerance, monolithic, on a 6-span EN 50318 line at
//! 320 km/h: the EN 50318 statistics agree within the CI bounds of
//! tests/reference/tolerances.toml `[linearised_model]` (the bound of Fmin is wider than its
//! target, a stated miss) and `[split_model]`. The full 10-span comparison is in
//! docs/performance.md.

use std::sync::OnceLock;

use contactline::assessment::analyse;
use contactline::monolithic;
use contactline::scenario::Scenario;
use contactline::stats::contact::ContactStatistics;
use contactline_engine::fmi::Value;
use contactline_reference::ModelAccuracy;

mod support;
use support::write_short_line;

fn statistics(scenario: &Scenario) -> ContactStatistics {
    let outcome = monolithic::run(scenario, &mut |_: usize, _: usize, _: f64| {}).unwrap();
    assert_eq!(outcome.failure, None);
    analyse(scenario, &outcome).unwrap().remove(0).stats
}

/// The 6-span scenario with catenary `model` and, if given, its Newton tolerance.
fn six_span_scenario(dir: &std::path::Path, model: &str, tolerance: Option<f64>) -> Scenario {
    let line = write_short_line(dir, 6);
    let mut s = Scenario::builtin_default().unwrap();
    s.catenary
        .parameters
        .insert("line".into(), Value::Text(line.display().to_string()));
    // Spans 3-4 (110-220 m) of the 330 m line; the pantograph starts at 0 m.
    s.analysis.start_m = 110.0;
    s.analysis.end_m = 220.0;
    s.simulation.stop_time_s = 230.0 / s.speed_m_s();
    s.catenary
        .parameters
        .insert("model".into(), Value::Text(model.into()));
    if let Some(t) = tolerance {
        s.catenary
            .parameters
            .insert("newton_relative_tolerance".into(), Value::Real(t));
    }
    s
}

/// The nonlinear model at 1e-8 on the 6-span line, run once for every test of this file.
fn reference() -> &'static ContactStatistics {
    static REFERENCE: OnceLock<ContactStatistics> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        statistics(&six_span_scenario(dir.path(), "nonlinear", Some(1e-8)))
    })
}

/// `model`'s statistics against the reference within `accuracy.ci_bound`.
fn assert_reproduces_the_reference(model: &str, accuracy: &ModelAccuracy) {
    let dir = tempfile::tempdir().unwrap();
    let scenario = six_span_scenario(dir.path(), model, None);
    let (fast, reference) = std::thread::scope(|threads| {
        let fast = threads.spawn(|| statistics(&scenario));
        let reference = threads.spawn(reference);
        (fast.join().unwrap(), reference.join().unwrap())
    });
    let pairs = [
        (fast.mean, reference.mean),
        (fast.std, reference.std),
        (fast.std_0_2, reference.std_0_2),
        (fast.std_0_5, reference.std_0_5),
        (fast.std_5_20, reference.std_5_20),
        (fast.max, reference.max),
        (fast.min, reference.min),
    ];
    let mut failures = Vec::new();
    for ((name, tolerance), (l, r)) in accuracy.ci_bound.entries().into_iter().zip(pairs) {
        let error = (l - r) / r;
        eprintln!(
            "{name}: {model} {l:.3} N, nonlinear {r:.3} N ({:+.3} %)",
            100.0 * error
        );
        if error.abs() > tolerance {
            failures.push(format!(
                "{model} {name}: {:+.3} % > {} %",
                100.0 * error,
                100.0 * tolerance
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn linearised_model_reproduces_the_nonlinear_statistics_on_a_six_span_line() {
    let tolerances = contactline_reference::tolerances();
    assert_reproduces_the_reference("linearised", &tolerances.linearised_model);
}

#[test]
fn split_model_reproduces_the_nonlinear_statistics_on_a_six_span_line() {
    let tolerances = contactline_reference::tolerances();
    assert_reproduces_the_reference("split", &tolerances.split_model);
}

#[test]
fn the_378_km_h_model_comparison_scenario_is_valid_before_anything_runs() {
    let path =
        support::workspace().join("examples/scenarios/chengdu-chongqing-378-double-600m.toml");
    let scenario = Scenario::from_file(&path).unwrap();
    contactline::scenario::track::check_section(&scenario).unwrap();
    assert_eq!(scenario.pantographs.len(), 2);
    // Both pantographs pass the whole section 300-600 m before the stop time.
    let trailing_end = scenario.simulation.stop_time_s * scenario.speed_m_s();
    assert!(trailing_end >= scenario.analysis.end_m, "{trailing_end} m");
}
