//! The linearised catenary model (an option; the nonlinear one is the default) against the full
//! nonlinear model with a tight Newton tolerance, monolithic, on a 6-span EN 50318 line at
//! 320 km/h: the EN 50318 statistics agree within the CI bounds of
//! tests/reference/tolerances.toml `[linearised_model]` (the bound of Fmin is wider than its
//! target, a stated miss). The full 10-span comparison is in docs/performance.md.

use contactline::analysis::analyse;
use contactline::fmi::Value;
use contactline::monolithic;
use contactline::scenario::Scenario;
use contactline::stats::contact::ContactStatistics;

mod support;
use support::write_short_line;

fn statistics(scenario: &Scenario) -> ContactStatistics {
    let outcome = monolithic::run(scenario, &mut |_: usize, _: usize, _: f64| {}).unwrap();
    assert_eq!(outcome.failure, None);
    analyse(scenario, &outcome).unwrap().remove(0).stats
}

#[test]
fn linearised_model_reproduces_the_nonlinear_statistics_on_a_six_span_line() {
    let tolerances = contactline_reference::tolerances()
        .linearised_model
        .ci_bound
        .entries();
    let dir = tempfile::tempdir().unwrap();
    let line = write_short_line(dir.path(), 6);
    let mut base = Scenario::builtin_default().unwrap();
    base.catenary
        .parameters
        .insert("line".into(), Value::Text(line.display().to_string()));
    // Spans 3-4 (110-220 m) of the 330 m line; the pantograph starts at 0 m.
    base.analysis.start_m = 110.0;
    base.analysis.end_m = 220.0;
    base.simulation.stop_time_s = 230.0 / base.speed_m_s();
    let with_model = |model: &str, tolerance: Option<f64>| {
        let mut s = base.clone();
        s.catenary
            .parameters
            .insert("model".into(), Value::Text(model.into()));
        if let Some(t) = tolerance {
            s.catenary
                .parameters
                .insert("newton_relative_tolerance".into(), Value::Real(t));
        }
        s
    };
    let linear_scenario = with_model("linearised", None);
    let reference_scenario = with_model("nonlinear", Some(1e-8));
    let (linear, reference) = std::thread::scope(|threads| {
        let linear = threads.spawn(|| statistics(&linear_scenario));
        let reference = threads.spawn(|| statistics(&reference_scenario));
        (linear.join().unwrap(), reference.join().unwrap())
    });
    let pairs = [
        (linear.mean, reference.mean),
        (linear.std, reference.std),
        (linear.std_0_2, reference.std_0_2),
        (linear.std_0_5, reference.std_0_5),
        (linear.std_5_20, reference.std_5_20),
        (linear.max, reference.max),
        (linear.min, reference.min),
    ];
    let mut failures = Vec::new();
    for ((name, tolerance), (l, r)) in tolerances.into_iter().zip(pairs) {
        let error = (l - r) / r;
        eprintln!(
            "{name}: linearised {l:.3} N, nonlinear {r:.3} N ({:+.3} %)",
            100.0 * error
        );
        if error.abs() > tolerance {
            failures.push(format!(
                "{name}: {:+.3} % > {} %",
                100.0 * error,
                100.0 * tolerance
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}
