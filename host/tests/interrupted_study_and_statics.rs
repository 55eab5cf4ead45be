//! `contactline cosim-study` and `contactline statics` interrupted as `contactline run` is in
//! tests/interrupted_run.rs: a clean stop with exit code 128 + the signal, what was finished
//! kept and marked INCOMPLETE, no unpacked FMU left in the temp directory, no half-written
//! file.
#![cfg(unix)]

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod support;
use support::{entries, packaged_fmu, send_signal, wait_for_unpacked_fmu, write_short_line};

/// The 3-span test line, 0.3 s at 320 km/h (section 1–25 m): the study's three monolithic
/// references take a few seconds, then the co-simulations (FMUs unpacked into `dir/tmp`) start.
fn write_study_scenario(dir: &Path) -> PathBuf {
    let line = write_short_line(dir, 3);
    let text = format!(
        r#"title = "interrupted study on the 3-span line"
[simulation]
speed_kmh = 320.0
stop_time_s = 0.3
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
end_m = 25.0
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

fn spawn(dir: &Path, args: &[&str]) -> std::process::Child {
    std::fs::create_dir_all(dir.join("tmp")).unwrap();
    Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(dir)
        .env("TMPDIR", dir.join("tmp"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

#[test]
fn sigint_stops_the_study_keeps_the_finished_runs_and_marks_the_table_incomplete() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path();
    let scenario = write_study_scenario(dir);
    let mut child = spawn(
        dir,
        &[
            "cosim-study",
            scenario.to_str().unwrap(),
            "--jobs",
            "1",
            "--out",
            "table.md",
        ],
    );
    // With one job the three monolithic references run first; the first co-simulation
    // unpacks its FMUs after them.
    wait_for_unpacked_fmu(&dir.join("tmp"), &mut child);
    std::thread::sleep(Duration::from_millis(200));
    send_signal(child.id(), "INT");
    let output = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("SIGINT: the study stopped (INCOMPLETE: interrupted by SIGINT;"),
        "{stderr}"
    );
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    assert_eq!(stdout, table, "the table on stdout and in --out");
    assert!(
        table
            .lines()
            .next()
            .unwrap()
            .contains("— INCOMPLETE: interrupted by SIGINT; "),
        "{table}"
    );
    let references = table
        .lines()
        .filter(|l| l.starts_with("| monolithic |"))
        .count();
    assert_eq!(references, 3, "{table}");
    let finished: usize = table
        .split("interrupted by SIGINT; ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no run count in {table}"));
    assert!((3..13).contains(&finished), "{finished} of 13 runs");
    assert!(
        table.contains(&format!("{finished} of 13 runs finished")),
        "{table}"
    );
    assert!(
        entries(&dir.join("tmp")).is_empty(),
        "{:?}",
        entries(&dir.join("tmp"))
    );
}

#[test]
fn sigterm_stops_the_statics_of_a_long_line_at_once_with_nothing_written() {
    let scratch = tempfile::tempdir().unwrap();
    let dir = scratch.path();
    // 60 spans: the form-finding takes seconds, the signal arrives during it.
    let line = write_short_line(dir, 60);
    let mut child = spawn(dir, &["statics", line.to_str().unwrap(), "--out", "plots"]);
    std::thread::sleep(Duration::from_millis(500));
    assert!(child.try_wait().unwrap().is_none(), "statics ended already");
    let sent = Instant::now();
    send_signal(child.id(), "TERM");
    let output = child.wait_with_output().unwrap();
    let answered = sent.elapsed();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(143), "{stderr}");
    assert!(
        stderr.contains("SIGTERM: statics of ")
            && stderr.contains("stopped during the static analysis; nothing was written"),
        "{stderr}"
    );
    // Polled every 50 ms; generous for a loaded machine.
    assert!(answered < Duration::from_secs(2), "{answered:?}");
    assert!(
        !dir.join("plots").exists(),
        "{:?}",
        entries(&dir.join("plots"))
    );
    assert!(output.stdout.is_empty());
}
