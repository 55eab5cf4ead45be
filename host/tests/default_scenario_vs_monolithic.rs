//! Issue 5: the default scenario through the host (Catenary FMU ⇄ PantographLumped FMU, FMI 3,
//! default master and step) reproduces the monolithic statistics within the co-simulation
//! error stated in docs/cosimulation.md.
//!
//! The tolerances are read from the table under "## CI tolerance" in docs/cosimulation.md,
//! so the test and the document cannot disagree. Both runs are the real default scenario
//! (EN 50318 line, 10 spans, 320 km/h, 4 s, section 220–330 m); they run side by side on two
//! threads.

use contactline::assessment::analyse;
use contactline::cosim::{self, RunOptions};
use contactline::monolithic;
use contactline::record::RunOutcome;
use contactline::scenario::Scenario;
use contactline::stats::contact::ContactStatistics;

mod support;
use support::workspace;

/// (statistic, tolerance in %) rows of the "## CI tolerance" table of docs/cosimulation.md.
fn documented_tolerances() -> Vec<(String, f64)> {
    let doc = std::fs::read_to_string(workspace().join("docs/cosimulation.md")).unwrap();
    let section = doc
        .split("## CI tolerance")
        .nth(1)
        .expect("docs/cosimulation.md has a '## CI tolerance' section");
    section
        .lines()
        .take_while(|l| !l.starts_with("## "))
        .filter_map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            let tolerance = cells.get(2)?.strip_suffix('%')?.trim().parse().ok()?;
            Some((cells[1].trim_matches('`').to_string(), tolerance))
        })
        .collect()
}

fn leading_statistics(scenario: &Scenario, outcome: &RunOutcome) -> ContactStatistics {
    assert_eq!(outcome.failure, None);
    analyse(scenario, outcome).unwrap().remove(0).stats
}

#[test]
fn default_scenario_reproduces_the_monolithic_statistics() {
    let tolerances = documented_tolerances();
    let names: Vec<&str> = tolerances.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["Fm", "σ", "max", "min"], "{tolerances:?}");

    let mut scenario = Scenario::builtin_default().unwrap();
    let fmu = |model: &str| workspace().join(format!("target/fmu/fmi3/{model}.fmu"));
    scenario.catenary.fmu = fmu("Catenary");
    scenario.pantographs[0].fmu = fmu("PantographLumped");
    for path in [&scenario.catenary.fmu, &scenario.pantographs[0].fmu] {
        assert!(
            path.is_file(),
            "{} missing: run `cargo xtask fmus`",
            path.display()
        );
    }
    let (cosimulated, reference) = std::thread::scope(|threads| {
        let cosim = threads.spawn(|| {
            cosim::run(
                &scenario,
                &RunOptions::default(),
                &mut |_: usize, _: usize, _: f64| {},
            )
            .unwrap()
        });
        let mono = threads
            .spawn(|| monolithic::run(&scenario, &mut |_: usize, _: usize, _: f64| {}).unwrap());
        (cosim.join().unwrap(), mono.join().unwrap())
    });
    let co = leading_statistics(&scenario, &cosimulated);
    let mono = leading_statistics(&scenario, &reference);
    let pairs = [
        (co.mean, mono.mean),
        (co.std, mono.std),
        (co.max, mono.max),
        (co.min, mono.min),
    ];
    let mut failures = Vec::new();
    for ((name, tolerance), (value, reference)) in tolerances.iter().zip(pairs) {
        let deviation = (value - reference) / reference * 100.0;
        eprintln!(
            "{name}: {} {value:.3} N, monolithic {reference:.3} N, {deviation:+.3} % (tolerance {tolerance} %)",
            scenario.simulation.master.as_str()
        );
        if deviation.abs() > *tolerance {
            failures.push(format!("{name} {deviation:+.3} % > {tolerance} %"));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}
