//! Report files from a synthetic run with known statistics.

use std::f64::consts::PI;

use crate::assessment::analyse;
use crate::record::{PantographColumns, RunOutcome, TimeSeries};
use crate::scenario::Scenario;

use super::{RunInfo, write_results};

/// A run of the default scenario whose force is 169 N + 40 N sin(2π·1.6 t) + 20 N sin(2π·8 t)
/// and whose single support uplift rises to 60 mm.
fn synthetic(steps: usize) -> (Scenario, RunOutcome) {
    let scenario = Scenario::builtin_default().unwrap();
    let h = scenario.simulation.step_s;
    let v = scenario.speed_m_s();
    let names = [
        "time_s",
        "leading.contact_force_N",
        "leading.head_position_m",
        "leading.head_velocity_m_s",
        "leading.x_m",
        "support[1].uplift_m",
    ];
    let mut series = TimeSeries::with_columns(names.iter().map(|s| s.to_string()).collect());
    for n in 0..=steps {
        let t = n as f64 * h;
        let force = 169.0 + 40.0 * (2.0 * PI * 1.6 * t).sin() + 20.0 * (2.0 * PI * 8.0 * t).sin();
        series.push(&[t, force, 0.0, 0.0, v * t, 0.06 * (t / 4.0).min(1.0)]);
    }
    let outcome = RunOutcome {
        series,
        pantographs: vec![PantographColumns {
            name: "leading".into(),
            contact_force: 1,
            head_position: 2,
            head_velocity: 3,
            position: 4,
            wire_height: None,
        }],
        supports: vec![(5, Some(275.0))],
        completed_steps: steps,
        total_steps: scenario.step_count(),
        wall_time_s: 2.0,
        failure: None,
        catenary_model: "linearised".into(),
        catenary_step_times: None,
    };
    (scenario, outcome)
}

#[test]
fn complete_run_writes_every_file_with_the_issue_json_shape() {
    let (scenario, outcome) = synthetic(8000);
    let results = analyse(&scenario, &outcome).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let info = RunInfo {
        scenario: &scenario,
        master: "gauss-seidel",
        failure: None,
        reference: "\n## The caller's reference section\n".into(),
    };
    let files = write_results(dir.path(), &info, &outcome, &results).unwrap();
    for name in [
        "timeseries.csv",
        "stats.json",
        "report.md",
        "force_vs_position.svg",
        "spectrum.svg",
        "support_uplift.svg",
    ] {
        assert!(dir.path().join(name).is_file(), "{name} missing");
    }
    assert!(!dir.path().join("INCOMPLETE").exists());
    assert_eq!(files.len(), 6);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("stats.json")).unwrap())
            .unwrap();
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(
        keys,
        [
            "catenary_model",
            "master",
            "pantographs",
            "simulated_time_s",
            "speed_kmh",
            "step_s",
            "wall_time_s"
        ]
    );
    assert_eq!(json["speed_kmh"], 320.0);
    assert_eq!(json["simulated_time_s"], 4.0);
    let p = &json["pantographs"][0];
    let mut keys: Vec<&str> = p.as_object().unwrap().keys().map(String::as_str).collect();
    keys.sort();
    let mut expected = vec![
        "name",
        "mean_N",
        "std_N",
        "std_0_2_N",
        "std_0_5_N",
        "std_5_20_N",
        "stat_max_N",
        "stat_min_N",
        "max_N",
        "min_N",
        "loss_of_contact_pct",
        "max_support_uplift_mm",
        "panhead_range_mm",
        "en50367",
    ];
    expected.sort();
    assert_eq!(keys, expected);
    // σ of the two sines ≈ sqrt(40²/2 + 20²/2) = 31.62 N (filters barely touch 1.6 and 8 Hz)
    let std = p["std_N"].as_f64().unwrap();
    assert!((std - 31.62).abs() < 0.2, "σ {std}");
    // The support at 275 m counts while the pantograph is within half a span (27.5 m) of it:
    // the ramp 60 mm * t / 4 s is read when the pantograph leaves 302.5 m.
    let leaves = 302.5 / scenario.speed_m_s();
    let uplift = p["max_support_uplift_mm"].as_f64().unwrap();
    assert!(
        (uplift - 60.0 * leaves / 4.0).abs() < 0.05,
        "uplift {uplift} mm"
    );
    assert_eq!(p["panhead_range_mm"].as_f64().unwrap(), 0.0);
    assert_eq!(p["en50367"]["pass"], true);
    assert_eq!(p["en50367"]["checks"].as_array().unwrap().len(), 5);
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    let reference = report.find("## The caller's reference section").unwrap();
    assert!(report.find("| Fm (N) |").unwrap() < reference, "{report}");
    assert!(
        reference < report.find("## EN 50367 verdicts").unwrap(),
        "{report}"
    );
    assert!(report.contains("population standard deviation"));
    assert!(report.contains("![spectrum.svg](spectrum.svg)"));
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    assert_eq!(csv.lines().count(), 8002);
    assert!(csv.starts_with("time_s,leading.contact_force_N,"));
}

#[test]
fn failed_run_keeps_its_data_and_is_marked_incomplete() {
    let (scenario, outcome) = synthetic(1000);
    let err = analyse(&scenario, &outcome).unwrap_err().to_string();
    assert!(err.contains("did not cover the analysis section"), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let info = RunInfo {
        scenario: &scenario,
        master: "jacobi",
        failure: Some(format!(
            "at t = 0.5 s: FMU catenary: fmi3DoStep returned Error; {err}"
        )),
        reference: String::new(),
    };
    write_results(dir.path(), &info, &outcome, &[]).unwrap();
    assert!(dir.path().join("INCOMPLETE").is_file());
    assert!(!dir.path().join("stats.json").exists());
    let report = std::fs::read_to_string(dir.path().join("report.md")).unwrap();
    assert!(
        report.contains("**INCOMPLETE RUN** — 1000 of 8000 steps completed"),
        "{report}"
    );
    assert!(report.contains("fmi3DoStep returned Error"));
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1002);
}

#[test]
fn a_title_with_markdown_and_html_renders_as_written() {
    let (mut scenario, outcome) = synthetic(8000);
    scenario.title = "<b>x</b> & *y* | #z [l](u)".into();
    let results = analyse(&scenario, &outcome).unwrap();
    let info = RunInfo {
        scenario: &scenario,
        master: "gauss-seidel",
        failure: None,
        reference: String::new(),
    };
    let report = super::markdown::report(&info, &outcome, &results, &[]);
    assert_eq!(
        report.lines().next().unwrap(),
        "# &lt;b&gt;x&lt;/b&gt; &amp; \\*y\\* \\| \\#z \\[l\\](u)"
    );
}

#[test]
fn the_filtered_and_the_unfiltered_minimum_are_both_reported_and_named() {
    // A loss of contact: the force is clamped at 0 N (unilateral contact) for a while; the
    // 0–20 Hz filter rings below 0 N there, the unfiltered minimum is exactly 0 N.
    let (scenario, mut outcome) = synthetic(8000);
    let h = scenario.simulation.step_s;
    for (n, f) in outcome.series.columns[1].iter_mut().enumerate() {
        let t = n as f64 * h;
        *f = (169.0 + 250.0 * (2.0 * PI * 3.0 * t).sin()).max(0.0);
    }
    let results = analyse(&scenario, &outcome).unwrap();
    let r = &results[0];
    assert_eq!(r.unfiltered_extremes.0, 0.0);
    assert!(
        (r.unfiltered_extremes.1 - 419.0).abs() < 0.1,
        "{:?}",
        r.unfiltered_extremes
    );
    assert!(r.stats.min < -1.0, "filtered min {}", r.stats.min);
    let info = RunInfo {
        scenario: &scenario,
        master: "gauss-seidel",
        failure: None,
        reference: String::new(),
    };
    let report = super::markdown::report(&info, &outcome, &results, &[]);
    assert!(
        report.contains(&format!(
            "| min, 0–20 Hz filtered (N) | {:.2} |",
            r.stats.min
        )),
        "{report}"
    );
    assert!(
        report.contains("| min, unfiltered (N) | 0.00 |"),
        "{report}"
    );
    assert!(report.contains("| max, unfiltered (N) | 419.0"), "{report}");
}

#[test]
fn the_catenary_step_times_are_written_to_stats_json_and_the_report() {
    let (scenario, mut outcome) = synthetic(8000);
    let mut times = contactline_engine::step_times::StepTimes::default();
    for micros in [300, 400, 2500] {
        times.record(std::time::Duration::from_micros(micros));
    }
    outcome.catenary_step_times = times.summary();
    let results = analyse(&scenario, &outcome).unwrap();
    let info = RunInfo {
        scenario: &scenario,
        master: "gauss-seidel",
        failure: None,
        reference: String::new(),
    };
    let json = super::json::StatsJson::of_run(&info, &outcome, &results);
    let written: serde_json::Value = serde_json::from_str(&json.to_text()).unwrap();
    assert_eq!(written["catenary_step_times"]["max_s"], 2.5e-3);
    assert_eq!(written["catenary_step_times"]["p50_s"], 4e-4);
    assert_eq!(written["catenary_step_times"]["steps"], 3);
    let report = super::markdown::report(&info, &outcome, &results, &[]);
    assert!(
        report.contains("| catenary doStep wall time | p50 0.400 ms, p99 2.500 ms, p99.9 2.500 ms, max 2.500 ms (mean 1.067 ms over 3 calls) |"),
        "{report}"
    );
}
