//! `contactline run` as a process that is interrupted, killed, pointed at a bad or busy output
//! directory, or run into an old run's folder: nothing produced is lost, nothing stale is left
//! beside new results, no unpacked FMU stays in the temp directory.
//!
//! The real Catenary and PantographLumped FMUs on the EN 50318 line shortened to ten spans
//! (550 m), 320 km/h for 6 s (12 000 steps at 0.5 ms): long enough that a signal sent after
//! the first rows are on disk always arrives mid-run.
#![cfg(unix)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod support;
use support::{contactline, entries, packaged_fmu, send_signal, write_short_line};

/// Scenario file in `dir`: one pantograph from x = 0, section from 1 m (entered after 23
/// steps) to 500 m, results in `dir/res`.
fn write_scenario(dir: &Path) -> PathBuf {
    let line = write_short_line(dir, 10);
    let text = format!(
        r#"title = "interrupt test on a 10-span EN 50318 line"
[simulation]
speed_kmh = 320.0
stop_time_s = 6.0
step_s = 0.0005
[catenary]
fmu = "{catenary}"
[catenary.parameters]
line = "{line}"
[[pantograph]]
name = "leading"
fmu = "{pantograph}"
[analysis]
start_m = 1.0
end_m = 500.0
span_length_m = 55.0
[output]
dir = "res"
"#,
        catenary = packaged_fmu("fmi3", "Catenary").display(),
        pantograph = packaged_fmu("fmi3", "PantographLumped").display(),
        line = line.display(),
    );
    let path = dir.join("scenario.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// Starts `contactline run SCENARIO --quiet` in `dir` with its own temp directory `dir/tmp`.
fn spawn_run(dir: &Path, scenario: &Path) -> Child {
    std::fs::create_dir_all(dir.join("tmp")).unwrap();
    Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(dir)
        .env("TMPDIR", dir.join("tmp"))
        .args(["run", "--quiet"])
        .arg(scenario)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits until `res/timeseries.csv` holds at least `rows` data rows on disk, at most 5 min.
fn wait_for_rows(dir: &Path, child: &mut Child, rows: usize) {
    let csv = dir.join("res/timeseries.csv");
    let started = Instant::now();
    loop {
        let lines = std::fs::read_to_string(&csv).map_or(0, |t| t.lines().count());
        if lines > rows {
            return;
        }
        if let Some(status) = child.try_wait().unwrap() {
            let mut stderr = String::new();
            if let Some(pipe) = child.stderr.as_mut() {
                let _ = std::io::Read::read_to_string(pipe, &mut stderr);
            }
            panic!("the run ended ({status}) before writing rows: {stderr}");
        }
        assert!(
            started.elapsed() < Duration::from_secs(300),
            "no rows after 5 min"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn send(child: &Child, signal: &str) {
    send_signal(child.id(), signal);
}

fn read(path: PathBuf) -> String {
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn sigint_stops_the_run_keeps_the_record_and_marks_it_incomplete() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path();
    let scenario = write_scenario(dir);
    // An old run's results in the folder: none of them may stay beside the new ones.
    std::fs::create_dir(dir.join("res")).unwrap();
    for old in [
        "stats.json",
        "spectrum.svg",
        "support_uplift.svg",
        "report.md",
    ] {
        std::fs::write(dir.join("res").join(old), "old run").unwrap();
    }
    let mut child = spawn_run(dir, &scenario);
    // 300 steps: 13 m, well inside the section (from 1 m).
    wait_for_rows(dir, &mut child, 300);
    send(&child, "INT");
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("SIGINT: the run stopped after"), "{stderr}");

    let res = dir.join("res");
    let incomplete = read(res.join("INCOMPLETE"));
    assert!(
        incomplete.contains("interrupted by SIGINT after step"),
        "{incomplete}"
    );
    let csv = read(res.join("timeseries.csv"));
    let rows = csv.lines().count() - 1;
    assert!(rows > 300 && rows < 12_001, "{rows} rows");
    assert!(
        csv.lines()
            .all(|l| l.split(',').count() == csv.lines().next().unwrap().split(',').count())
    );
    let report = read(res.join("report.md"));
    assert!(report.contains("**INCOMPLETE RUN**"), "{report}");
    assert!(report.contains("interrupted by SIGINT"), "{report}");
    // The section was entered: its statistics so far are there, said to be partial.
    assert!(
        report.contains("the run is incomplete: analysed only up to"),
        "{report}"
    );
    let stats = read(res.join("stats.json"));
    assert!(!stats.contains("old run"), "{stats}");
    for name in entries(&res) {
        let text = std::fs::read_to_string(res.join(&name)).unwrap_or_default();
        assert!(text != "old run", "{name} is the old run's");
    }
    assert!(
        entries(&dir.join("tmp")).is_empty(),
        "{:?}",
        entries(&dir.join("tmp"))
    );
}

#[test]
fn sigterm_and_sighup_stop_the_run_too() {
    for (signal, code) in [("TERM", 143), ("HUP", 129)] {
        let scratch = tempfile::tempdir().unwrap();
        let dir = scratch.path();
        let scenario = write_scenario(dir);
        let mut child = spawn_run(dir, &scenario);
        wait_for_rows(dir, &mut child, 1);
        send(&child, signal);
        let output = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(code), "{signal}: {stderr}");
        let incomplete = read(dir.join("res/INCOMPLETE"));
        assert!(
            incomplete.contains(&format!("interrupted by SIG{signal}")),
            "{incomplete}"
        );
        assert!(entries(&dir.join("tmp")).is_empty());
    }
}

#[test]
fn a_killed_run_leaves_its_rows_and_the_next_start_removes_its_unpacked_fmus() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path();
    let scenario = write_scenario(dir);
    let mut child = spawn_run(dir, &scenario);
    wait_for_rows(dir, &mut child, 1);
    // A second run on the same folder is refused while the first one holds it.
    let (ok, _, stderr) = contactline(dir, &["run", "--quiet", scenario.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        stderr.contains("is in use by another contactline run (pid"),
        "{stderr}"
    );
    child.kill().unwrap(); // SIGKILL: no handler runs
    child.wait().unwrap();
    let res = dir.join("res");
    assert!(read(res.join("INCOMPLETE")).contains("run in progress"));
    assert!(read(res.join("timeseries.csv")).lines().count() > 1);
    let stale = entries(&dir.join("tmp"));
    assert!(
        stale.iter().any(|n| n.starts_with("contactline-fmu-")),
        "{stale:?}"
    );
    // The next start (here one that fails at the interface check after loading) cleans up.
    let mut next = Command::new(env!("CARGO_BIN_EXE_contactline"));
    let pantograph = packaged_fmu("fmi3", "PantographLumped");
    let output = next
        .current_dir(dir)
        .env("TMPDIR", dir.join("tmp"))
        .args(["run", "--quiet", "--out", "other", "--catenary"])
        .arg(&pantograph)
        .arg("--pantograph")
        .arg(&pantograph)
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(
        entries(&dir.join("tmp")).is_empty(),
        "{:?}",
        entries(&dir.join("tmp"))
    );
    assert!(
        !dir.join("other").exists(),
        "a set-up failure leaves no folder"
    );
}

#[test]
fn an_impossible_or_linked_output_directory_is_refused_before_anything_is_loaded() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path();
    std::fs::write(dir.join("notes.txt"), "x").unwrap();
    // The FMUs named do not exist: the output directory is checked first.
    let (ok, _, stderr) = contactline(
        dir,
        &[
            "run",
            "--catenary",
            "none.fmu",
            "--pantograph",
            "none.fmu",
            "--out",
            "notes.txt/res",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("output directory notes.txt/res: cannot")
            && stderr.contains("Not a directory"),
        "{stderr}"
    );
    std::fs::create_dir(dir.join("real")).unwrap();
    std::os::unix::fs::symlink(dir.join("real"), dir.join("link")).unwrap();
    let (ok, _, stderr) = contactline(
        dir,
        &[
            "run",
            "--catenary",
            "none.fmu",
            "--pantograph",
            "none.fmu",
            "--out",
            "link",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("output directory link is a symbolic link"),
        "{stderr}"
    );
    std::fs::write(dir.join("real/thesis.tex"), "x").unwrap();
    let (ok, _, stderr) = contactline(
        dir,
        &[
            "run",
            "--catenary",
            "none.fmu",
            "--pantograph",
            "none.fmu",
            "--out",
            "real",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("that are not a contactline run's results (e.g. 'thesis.tex')"),
        "{stderr}"
    );
    assert_eq!(entries(&dir.join("real")), ["thesis.tex"]);
}
