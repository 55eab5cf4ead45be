//! The whole host (importer, masters, recording, statistics, reports, CLI) on real FMUs:
//! PantographLumped (ours) and TestCatenary, a C test fixture compiled here (tests/fixtures/:
//! spring-mass wire points with a penalty contact, not a catenary model) until the Catenary
//! FMU exists. Linux x86-64 only (it compiles the fixture with `cc`).
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use contactline::assessment::analyse;
use contactline::cosim::{self, RunOptions};
use contactline::scenario::{MasterKind, Scenario};
use contactline_engine::fmi::Value;

mod support;
use support::{contactline, packaged_fmu};

const XML: &str = include_str!("fixtures/test_catenary.xml");
const SUPPORTS: usize = 12;

/// Compiles the fixture and packages it as `dir/TestCatenary.fmu`.
fn test_catenary(dir: &Path) -> PathBuf {
    let library = dir.join("TestCatenary.so");
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/test_catenary.c");
    let status = Command::new("cc")
        .args([
            "-shared",
            "-fPIC",
            "-O2",
            "-std=gnu11",
            "-Wall",
            "-Werror",
            "-o",
        ])
        .arg(&library)
        .arg(&source)
        .arg("-lm")
        .status()
        .expect("a C compiler `cc` is needed for the TestCatenary fixture");
    assert!(status.success(), "compiling {} failed", source.display());
    let mut supports = String::new();
    for j in 1..=SUPPORTS {
        supports.push_str(&format!(
            "    <Float64 name=\"support[{j}].uplift\" valueReference=\"{}\" causality=\"output\" unit=\"m\"/>\n    \
             <Float64 name=\"support[{j}].x\" valueReference=\"{}\" causality=\"parameter\" variability=\"fixed\" unit=\"m\" start=\"{}\"/>\n",
            60 + j,
            80 + j,
            (j - 1) as f64 * 55.0
        ));
    }
    let fmu = dir.join("TestCatenary.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(XML.replace("SUPPORTS", &supports).as_bytes())
        .unwrap();
    zip.start_file("binaries/x86_64-linux/TestCatenary.so", options)
        .unwrap();
    zip.write_all(&std::fs::read(&library).unwrap()).unwrap();
    zip.finish().unwrap();
    fmu
}

fn scenario(catenary: &Path, master: MasterKind, step: f64) -> Scenario {
    let mut s = Scenario::builtin_default().unwrap();
    s.catenary.fmu = catenary.to_path_buf();
    s.pantographs[0].fmu = packaged_fmu("fmi3", "PantographLumped");
    s.simulation.master = master;
    s.simulation.step_s = step;
    s
}

fn no_progress(_: usize, _: usize, _: f64) {}

#[test]
fn uniform_wire_stays_in_static_equilibrium_with_every_master() {
    let dir = tempfile::tempdir().unwrap();
    let catenary = test_catenary(dir.path());
    for master in [
        MasterKind::Jacobi,
        MasterKind::GaussSeidel,
        MasterKind::Iterative,
    ] {
        let mut s = scenario(&catenary, master, 5e-4);
        s.catenary
            .parameters
            .insert("stiffness_variation".into(), Value::Real(0.0));
        let outcome = cosim::run(&s, &RunOptions::default(), &mut no_progress).unwrap();
        assert_eq!(outcome.failure, None);
        assert_eq!(outcome.completed_steps, 8000);
        let force = &outcome.series.columns[outcome.pantographs[0].contact_force];
        let worst = force.iter().map(|f| (f - 169.0).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-6, "{master:?}: force leaves 169 N by {worst} N");
        // the recorded position is the catenary's x output: v t
        let x = &outcome.series.columns[outcome.pantographs[0].position];
        assert!((x[8000] - 320.0 / 3.6 * 4.0).abs() < 1e-9);
    }
}

#[test]
fn masters_agree_on_the_statistics_and_iterative_converges() {
    let dir = tempfile::tempdir().unwrap();
    let catenary = test_catenary(dir.path());
    let mut sigma = Vec::new();
    for (master, step) in [
        (MasterKind::Iterative, 2.5e-4),
        (MasterKind::Iterative, 5e-4),
        (MasterKind::GaussSeidel, 5e-4),
        (MasterKind::Jacobi, 5e-4),
    ] {
        let s = scenario(&catenary, master, step);
        let outcome = cosim::run(&s, &RunOptions::default(), &mut no_progress).unwrap();
        assert_eq!(outcome.failure, None, "{master:?}");
        let results = analyse(&s, &outcome).unwrap();
        let stats = &results[0].stats;
        assert!(
            stats.std > 5.0,
            "the stiffness variation must excite the system: σ {}",
            stats.std
        );
        assert!(stats.max_support_uplift.unwrap() > 0.0);
        sigma.push((master, step, stats.mean, stats.std));
    }
    let reference = sigma[0].3;
    for &(master, step, mean, std) in &sigma {
        eprintln!(
            "{master:?} h = {step}: Fm {mean:.3} N, σ {std:.3} N ({:+.3} % vs iterative 0.25 ms)",
            (std - reference) / reference * 100.0
        );
        assert!(
            (std - reference).abs() < 0.02 * reference,
            "{master:?} at {step} s: σ {std} vs {reference}"
        );
        assert!((mean - sigma[0].2).abs() < 0.5, "{master:?}: Fm {mean}");
    }
}

fn write_scenario(dir: &Path, catenary: &Path, extra_catenary_parameters: &str) -> PathBuf {
    let text = format!(
        r#"title = "fixture run"
[simulation]
speed_kmh = 320.0
stop_time_s = 4.0
step_s = 0.0005
master = "gauss-seidel"
[catenary]
fmu = "{}"
[catenary.parameters]
{extra_catenary_parameters}
[[pantograph]]
name = "leading"
fmu = "{}"
[analysis]
start_m = 220.0
end_m = 330.0
span_length_m = 55.0
[output]
dir = "results"
"#,
        catenary.display(),
        packaged_fmu("fmi2", "PantographLumped").display()
    );
    let path = dir.join("scenario.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn cli_run_writes_the_report_for_mixed_fmi_versions() {
    let dir = tempfile::tempdir().unwrap();
    let catenary = test_catenary(dir.path());
    let scenario = write_scenario(dir.path(), &catenary, "");
    let (ok, stdout, stderr) = contactline(dir.path(), &["run", scenario.to_str().unwrap()]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("leading"), "{stdout}");
    assert!(
        stdout.contains("than real time (wall ÷ simulated = "),
        "{stdout}"
    );
    // The C test catenary declares no `model` parameter.
    assert!(
        stdout.contains("catenary model not declared by the catenary FMU"),
        "{stdout}"
    );
    let results = dir.path().join("results");
    for file in [
        "timeseries.csv",
        "stats.json",
        "report.md",
        "force_vs_position.svg",
        "spectrum.svg",
        "support_uplift.svg",
    ] {
        assert!(results.join(file).is_file(), "{file} missing");
    }
    assert!(!results.join("INCOMPLETE").exists());
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(results.join("stats.json")).unwrap())
            .unwrap();
    assert_eq!(json["master"], "gauss-seidel");
    assert_eq!(json["step_s"], 0.0005);
    assert_eq!(json["simulated_time_s"], 4.0);
    assert!(
        json["pantographs"][0]["max_support_uplift_mm"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    let csv = std::fs::read_to_string(results.join("timeseries.csv")).unwrap();
    assert_eq!(csv.lines().count(), 8002);
}

#[test]
fn two_pantographs_from_the_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let catenary = test_catenary(dir.path());
    let scenario = write_scenario(dir.path(), &catenary, "");
    let (p2, p3) = (
        packaged_fmu("fmi2", "PantographLumped"),
        packaged_fmu("fmi3", "PantographLumped"),
    );
    let (ok, _, stderr) = contactline(
        dir.path(),
        &[
            "run",
            scenario.to_str().unwrap(),
            "--pantograph",
            p3.to_str().unwrap(),
            "--pantograph",
            p2.to_str().unwrap(),
            "--pantograph-spacing",
            "20",
            "--master",
            "iterative",
            "--quiet",
            "--out",
            "two",
        ],
    );
    assert!(ok, "{stderr}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("two/stats.json")).unwrap())
            .unwrap();
    let pantographs = json["pantographs"].as_array().unwrap();
    assert_eq!(pantographs.len(), 2);
    assert_eq!(pantographs[1]["name"], "pantograph2");
    // the trailing pantograph starts at the line start (x = 0) and travels as far as the single
    // one did (355.6 m, 4 s); the leading one starts 20 m ahead
    assert_eq!(json["simulated_time_s"], 4.0);
    let csv = std::fs::read_to_string(dir.path().join("two/timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let first: Vec<f64> = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    assert_eq!(first[column("leading.x_m")], 20.0);
    assert_eq!(first[column("pantograph2.x_m")], 0.0);
    // same wire model under both (the fixture has one wire point per pantograph, no wave);
    // they differ only by the decay of the lightly damped start-up transient (the trailing
    // one has run 2.5 s before the section, the leading one 2.25 s)
    let (a, b) = (
        pantographs[0]["std_N"].as_f64().unwrap(),
        pantographs[1]["std_N"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 0.05 * a, "σ {a} vs {b}");
}

#[test]
fn fmu_error_mid_run_keeps_partial_results_marked_incomplete() {
    let dir = tempfile::tempdir().unwrap();
    let catenary = test_catenary(dir.path());
    let scenario = write_scenario(dir.path(), &catenary, "fail_time = 1.0");
    let (ok, _, stderr) = contactline(dir.path(), &["run", scenario.to_str().unwrap(), "--quiet"]);
    assert!(!ok);
    assert!(
        stderr.contains("FMU catenary: fmi3DoStep returned Error"),
        "{stderr}"
    );
    assert!(
        stderr.contains("injected failure"),
        "the FMU's log is quoted: {stderr}"
    );
    assert!(
        stderr.contains("incomplete (2000 of 8000 steps)"),
        "{stderr}"
    );
    let results = dir.path().join("results");
    assert!(results.join("INCOMPLETE").is_file());
    assert!(!results.join("stats.json").exists());
    let report = std::fs::read_to_string(results.join("report.md")).unwrap();
    assert!(report.contains("INCOMPLETE RUN"));
    let csv = std::fs::read_to_string(results.join("timeseries.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2002, "t0 and 2000 steps");
    let mut written: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(
        written,
        [
            "TestCatenary.fmu",
            "TestCatenary.so",
            "results",
            "scenario.toml"
        ]
    );
}

#[test]
fn nan_from_an_fmu_stops_the_run_naming_the_output() {
    let dir = tempfile::tempdir().unwrap();
    let catenary = test_catenary(dir.path());
    let scenario = write_scenario(dir.path(), &catenary, "nan_time = 0.5");
    let (ok, _, stderr) = contactline(dir.path(), &["run", scenario.to_str().unwrap(), "--quiet"]);
    assert!(!ok);
    assert!(
        stderr.contains("FMU catenary: output 'pantograph[1].contact_force' is NaN at t = 0.5 s"),
        "{stderr}"
    );
    assert!(dir.path().join("results/INCOMPLETE").is_file());
}
