//! `contactline validate` refuses options that make no sense, before any simulation, with a
//! message naming the problem.

mod support;

use support::{contactline, workspace};

fn refused(args: &[&str]) -> String {
    let cwd = tempfile::tempdir().unwrap();
    let (ok, _, stderr) = contactline(cwd.path(), args);
    assert!(!ok, "{args:?} was accepted");
    stderr
}

#[test]
fn suite_options_need_the_suite() {
    let stderr = refused(&["validate", "--jobs", "3"]);
    assert!(stderr.contains("--suite <FILE.md>"), "{stderr}");
    let stderr = refused(&["validate", "--suite", "out.md", "--reuse"]);
    assert!(stderr.contains("--work <DIR>"), "{stderr}");
}

#[test]
fn a_missing_record_is_named() {
    let stderr = refused(&["validate", "--from-csv", "missing.csv"]);
    assert!(stderr.contains("reading missing.csv"), "{stderr}");
}

#[test]
fn a_line_too_short_for_the_section_or_without_steady_arms_is_refused_up_front() {
    let short = workspace().join("examples/lines/short-3span.toml");
    let stderr = refused(&["validate", "--line", short.to_str().unwrap()]);
    assert!(stderr.contains("the line is too short"), "{stderr}");
    let wire = workspace().join("examples/lines/single-wire.toml");
    let stderr = refused(&[
        "validate",
        "--line",
        wire.to_str().unwrap(),
        "--section-start",
        "10",
        "--section-end",
        "20",
        "--steady-arm-length",
        "1.0",
    ]);
    assert!(
        stderr.contains("--steady-arm-length: the line has no steady arm"),
        "{stderr}"
    );
}
