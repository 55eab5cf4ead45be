//! The multibody pantograph FMU replaces the lumped one in a `contactline run` with
//! nothing recompiled, and the result is physically sane.
//!
//! The run uses the real Catenary FMU on the EN 50318 line shortened to six spans (made from
//! `examples/lines/short-3span.toml` by changing only the span count) so that it takes about a
//! minute, not the ten-span quarter of an hour; statistics over spans 3–4, after the start-up
//! transient. The pantograph is given only on the command line (`--pantograph`), exactly as a
//! user swaps it.

use std::path::{Path, PathBuf};
use std::process::Command;

mod support;
use support::{packaged_fmu, write_short_line};

/// Mean contact force the multibody FMU is built to hold at 320 km/h: static force 70 N plus
/// its aerodynamic uplift 0.00095 v² + 0.0017 v − 0.2 (v in km/h), both documented defaults
/// of `PantographMultibody` (docs/pantograph-multibody.md).
fn multibody_static_plus_aero_at(speed_kmh: f64) -> f64 {
    70.0 + 0.00095 * speed_kmh * speed_kmh + 0.0017 * speed_kmh - 0.2
}

fn write_short_line_scenario(dir: &Path) -> PathBuf {
    let line = write_short_line(dir, 6);
    let text = format!(
        r#"title = "issue 6 swap: EN 50318 line shortened to six spans"
[simulation]
speed_kmh = 320.0
stop_time_s = 2.55
step_s = 0.0005
master = "gauss-seidel"
[catenary]
fmu = "{catenary}"
[catenary.parameters]
line = "{line}"
[[pantograph]]
name = "leading"
fmu = "{lumped}"
[analysis]
start_m = 110.0
end_m = 220.0
span_length_m = 55.0
[output]
dir = "results"
"#,
        catenary = packaged_fmu("fmi3", "Catenary").display(),
        lumped = packaged_fmu("fmi3", "PantographLumped").display(),
        line = line.display(),
    );
    let path = dir.join("scenario.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn multibody_pantograph_swaps_in_from_the_command_line_and_keeps_contact() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = write_short_line_scenario(dir.path());
    let multibody = packaged_fmu("fmi3", "PantographMultibody");
    let output = Command::new(env!("CARGO_BIN_EXE_contactline"))
        .current_dir(dir.path())
        .args([
            "run",
            scenario.to_str().unwrap(),
            "--pantograph",
            multibody.to_str().unwrap(),
            "--quiet",
        ])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );

    let stats: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("results/stats.json")).unwrap(),
    )
    .unwrap();
    let pantograph = &stats["pantographs"][0];
    let mean = pantograph["mean_N"].as_f64().unwrap();
    let expected = multibody_static_plus_aero_at(320.0);
    println!(
        "multibody on the 6-span line, spans 3-4: Fm {mean:.2} N, static + aero {expected:.2} N, \
         error {:+.2} %, min {:.1} N, max {:.1} N",
        100.0 * (mean - expected) / expected,
        pantograph["min_N"].as_f64().unwrap(),
        pantograph["max_N"].as_f64().unwrap(),
    );
    assert!(
        (mean - expected).abs() <= 0.01 * expected,
        "Fm {mean:.2} N vs static + aero {expected:.2} N (tolerance 1 %)"
    );
    assert_eq!(pantograph["loss_of_contact_pct"].as_f64().unwrap(), 0.0);
    let minimum = pantograph["min_N"].as_f64().unwrap();
    assert!(minimum > 0.0, "actual minimum {minimum} N");
}
