//! `contactline` command-line failures: clear message, non-zero exit, nothing written.

use std::path::{Path, PathBuf};

mod support;
use support::{contactline, packaged_fmu};

fn entries(dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    found.sort();
    found
}

#[test]
fn bare_run_without_the_catenary_fmu_says_what_is_missing() {
    let cwd = tempfile::tempdir().unwrap();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--quiet"]);
    assert!(!ok);
    assert!(
        stderr.contains("catenary FMU not found: target/fmu/fmi3/Catenary.fmu"),
        "{stderr}"
    );
    assert!(stderr.contains("cargo xtask fmus"), "{stderr}");
    assert!(entries(cwd.path()).is_empty(), "{:?}", entries(cwd.path()));
}

#[test]
fn a_file_that_is_not_an_fmu_is_rejected() {
    let cwd = tempfile::tempdir().unwrap();
    std::fs::write(cwd.path().join("notes.fmu"), "plain text").unwrap();
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--catenary",
            "notes.fmu",
            "--pantograph",
            packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("notes.fmu: not a valid zip archive"),
        "{stderr}"
    );
    assert_eq!(entries(cwd.path()), [cwd.path().join("notes.fmu")]);
}

#[test]
fn a_pantograph_fmu_as_catenary_lacks_the_catenary_interface() {
    let cwd = tempfile::tempdir().unwrap();
    let fmu = packaged_fmu("fmi3", "PantographLumped");
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--catenary",
            fmu.to_str().unwrap(),
            "--pantograph",
            fmu.to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains(
            "does not have the catenary interface: no variable 'pantograph[1].head_position'"
        ),
        "{stderr}"
    );
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn bad_arguments_and_scenarios_exit_non_zero() {
    let cwd = tempfile::tempdir().unwrap();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--speed=-5"]);
    assert!(!ok);
    assert!(
        stderr.contains("speed_kmh = -5 must be positive"),
        "{stderr}"
    );
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "missing.toml"]);
    assert!(!ok);
    assert!(
        stderr.contains("scenario missing.toml: cannot read"),
        "{stderr}"
    );
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--master", "newton"]);
    assert!(!ok);
    assert!(stderr.contains("newton"), "{stderr}");
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn study_and_sweep_jobs_outside_1_to_64_are_refused() {
    let cwd = tempfile::tempdir().unwrap();
    for jobs in ["0", "65", "100000"] {
        for args in [
            vec!["cosim-study", "--jobs", jobs],
            vec!["sweep", "study.toml", "--out", "out", "--jobs", jobs],
        ] {
            let (ok, _, stderr) = contactline(cwd.path(), &args);
            assert!(!ok, "{args:?} accepted");
            assert!(stderr.contains("1..=64"), "{args:?}: {stderr}");
        }
    }
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn a_speed_that_implies_too_many_steps_is_refused_at_once() {
    let cwd = tempfile::tempdir().unwrap();
    let started = std::time::Instant::now();
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "--speed", "1e-300"]);
    assert!(!ok);
    assert!(
        stderr.contains("communication steps, more than the maximum of 2000000"),
        "{stderr}"
    );
    assert!(started.elapsed().as_secs() < 60);
    assert!(entries(cwd.path()).is_empty());
}

#[test]
fn a_load_error_names_its_cause_once() {
    let cwd = tempfile::tempdir().unwrap();
    std::fs::write(cwd.path().join("notes.fmu"), "plain text").unwrap();
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--catenary",
            "notes.fmu",
            "--pantograph",
            packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    let cause = "not a valid zip archive";
    assert_eq!(stderr.matches(cause).count(), 1, "{stderr}");
    let (ok, _, stderr) = contactline(cwd.path(), &["run", "missing.toml"]);
    assert!(!ok);
    let io = "No such file or directory";
    assert_eq!(stderr.matches(io).count(), 1, "{stderr}");
}

#[test]
fn a_communication_step_above_the_catenary_time_step_maximum_names_the_step() {
    // The catenary integrates with the communication step: 0.05 s ended mid-run in "iteration
    // matrix is not positive definite"; now it is refused when set, naming the step and the
    // limit the Catenary FMU declares, before any line is built.
    let cwd = tempfile::tempdir().unwrap();
    let fmus = [
        "--catenary",
        packaged_fmu("fmi3", "Catenary").to_str().unwrap(),
        "--pantograph",
        packaged_fmu("fmi3", "PantographLumped").to_str().unwrap(),
    ]
    .map(str::to_string);
    let mut args: Vec<&str> = vec!["run", "--quiet", "--step", "0.05", "--out", "res"];
    args.extend(fmus.iter().map(String::as_str));
    let (ok, _, stderr) = contactline(cwd.path(), &args);
    assert!(!ok);
    assert!(
        stderr.contains(
            "communication step 0.05 s: the catenary integrates with the communication step"
        ) && stderr.contains("time_step: value 0.05 is above max 0.002"),
        "{stderr}"
    );
    // The monolithic run checks the same range (catenary::parameters).
    let (ok, _, stderr) = contactline(
        cwd.path(),
        &[
            "run",
            "--quiet",
            "--monolithic",
            "--step",
            "0.05",
            "--out",
            "res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("time_step = 0.05 is out of range") && stderr.contains("at most 0.002 s"),
        "{stderr}"
    );
    assert!(entries(cwd.path()).is_empty(), "{:?}", entries(cwd.path()));
}

#[test]
fn printing_into_a_closed_pipe_neither_panics_nor_fails() {
    // The reading end is closed before the program starts, so every write to stdout gets
    // EPIPE (Rust ignores SIGPIPE): what `contactline sweep --list | head -1` meets after one line.
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let cwd = tempfile::tempdir().unwrap();
    let study = support::workspace().join("examples/studies/chengdu-chongqing-378.toml");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(cwd.path())
        .args(["sweep", study.to_str().unwrap(), "--out", "study", "--list"])
        .stdout(writer)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(output.status.success(), "{:?}: {stderr}", output.status);
}
