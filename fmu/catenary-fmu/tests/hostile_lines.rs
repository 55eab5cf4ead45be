//! Hostile `line` parameters through the Catenary FMU: a line too large for its size limits
//! and a line "file" that is a device are errors naming the `line` variable at
//! `exit_initialization`, before any large allocation (such a line used to kill the host
//! process with an allocation abort, and `/dev/zero` used to fill the memory).

use catenary::line::BUILTIN_LINES;
use catenary_fmu::{CatenaryFmu, vr};
use fmi_export::{Model, ModelError};
use std::time::{Duration, Instant};

fn set_up_with_line(line: &str) -> ModelError {
    let mut fmu = CatenaryFmu::instantiate(None).unwrap();
    fmu.set_string(vr::LINE, line).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap_err()
}

fn line_message(e: ModelError) -> String {
    match e {
        ModelError::InvalidValue { name, reason } => {
            assert_eq!(name, "line", "{reason}");
            reason
        }
        other => panic!("expected InvalidValue for `line`, got {other:?}"),
    }
}

#[test]
fn a_line_above_its_size_limits_is_refused_naming_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("thousand-spans.toml");
    let text = BUILTIN_LINES[0]
        .1
        .replace("count = 10", "count = 1000")
        .replace("last_support = 10", "last_support = 1000");
    std::fs::write(&path, text).unwrap();
    let started = Instant::now();
    let reason = line_message(set_up_with_line(path.to_str().unwrap()));
    assert!(
        started.elapsed() < Duration::from_secs(5),
        "{:?}",
        started.elapsed()
    );
    for needle in [
        "thousand-spans.toml: too large",
        "unknowns",
        "GiB",
        "[limits]",
    ] {
        assert!(reason.contains(needle), "`{reason}` lacks `{needle}`");
    }
}

#[test]
fn a_device_as_the_line_file_is_refused_naming_the_line() {
    let reason = line_message(set_up_with_line("/dev/zero"));
    assert!(
        reason.contains("/dev/zero: cannot read: a device"),
        "{reason}"
    );
}
