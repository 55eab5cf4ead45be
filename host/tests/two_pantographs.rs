//! Issues 4 and 5: two pantographs on one catenary through FMI, end to end.
//!
//! The real Catenary FMU on the EN 50318 line shortened to six spans (0–330 m, made from
//! `examples/lines/short-3span.toml` by changing only the span count), 320 km/h, Gauss-Seidel
//! at 0.5 ms. The pantographs are 55 m (one span) apart: the leading one starts at 110 m, the
//! trailing one at 55 m, and both are analysed over the same span 165–220 m, each in its own
//! time window. The trailing pantograph runs in the wave field the leading one leaves behind;
//! the same pantograph alone over the same section (same start) shows how much that changes
//! it. A line too short for the pantographs, their spacing and the section is refused before
//! anything is simulated, with the numbers.

use std::path::{Path, PathBuf};

mod support;
use support::{contactline, packaged_fmu, write_short_line};

/// Scenario with the given pantograph tables; the trailing pantograph (55 m behind) reaches
/// 230 m at the stop time 1.97 s.
fn write_scenario(dir: &Path, spans: usize, pantographs: &str, leading_start_m: f64) -> PathBuf {
    let line = write_short_line(dir, spans);
    let text = format!(
        r#"title = "two pantographs 55 m apart on a {spans}-span EN 50318 line"
[simulation]
speed_kmh = 320.0
stop_time_s = 1.97
step_s = 0.0005
master = "gauss-seidel"
[catenary]
fmu = "{catenary}"
[catenary.parameters]
line = "{line}"
{pantographs}
[train]
pantograph_spacing_m = 55.0
leading_start_m = {leading_start_m}
[analysis]
start_m = 165.0
end_m = 220.0
span_length_m = 55.0
[output]
dir = "results"
"#,
        catenary = packaged_fmu("fmi3", "Catenary").display(),
        line = line.display(),
    );
    let path = dir.join(format!("scenario-{spans}-{leading_start_m}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn pantograph_table(name: &str, version: &str) -> String {
    format!(
        "[[pantograph]]\nname = \"{name}\"\nfmu = \"{}\"\n",
        packaged_fmu(version, "PantographLumped").display()
    )
}

/// (name, Fm, σ, max) of every pantograph in `stats.json`.
fn statistics(dir: &Path) -> Vec<(String, f64, f64, f64)> {
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("stats.json")).unwrap()).unwrap();
    json["pantographs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            (
                p["name"].as_str().unwrap().to_string(),
                p["mean_N"].as_f64().unwrap(),
                p["std_N"].as_f64().unwrap(),
                p["max_N"].as_f64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn trailing_pantograph_runs_in_the_wave_of_the_leading_one() {
    let dir = tempfile::tempdir().unwrap();
    let pair = format!(
        "{}{}",
        pantograph_table("leading", "fmi3"),
        pantograph_table("trailing", "fmi2")
    );
    let scenario = write_scenario(dir.path(), 6, &pair, 110.0);
    let (ok, _, stderr) = contactline(
        dir.path(),
        &["run", scenario.to_str().unwrap(), "--quiet", "--out", "two"],
    );
    assert!(ok, "{stderr}");
    let two = statistics(&dir.path().join("two"));
    // the same pantograph alone, starting where the trailing one starts (55 m)
    let alone = write_scenario(dir.path(), 6, &pantograph_table("alone", "fmi2"), 55.0);
    let (ok, _, stderr) = contactline(
        dir.path(),
        &["run", alone.to_str().unwrap(), "--quiet", "--out", "alone"],
    );
    assert!(ok, "{stderr}");
    let alone = statistics(&dir.path().join("alone"));
    for (name, mean, std, max) in two.iter().chain(&alone) {
        eprintln!("{name}: Fm {mean:.2} N, σ {std:.2} N, max {max:.2} N");
    }
    let [(_, lead_mean, lead_std, _), (_, trail_mean, trail_std, _)] = &two[..] else {
        panic!("expected two pantographs, got {two:?}");
    };
    let (_, alone_mean, alone_std, _) = &alone[0];
    // The mean contact force is about the pantograph's own static + aerodynamic force (169 N
    // static, PantographLumped default); over a single 55 m span (0.62 s) the 0–2 Hz motion
    // does not average out, so the means of the three runs differ by a few % (measured: 171.7,
    // 166.7 and 164.6 N).
    for mean in [lead_mean, trail_mean, alone_mean] {
        assert!((150.0..190.0).contains(mean), "Fm {mean} N");
    }
    assert!(
        (lead_mean - trail_mean).abs() < 0.05 * lead_mean,
        "Fm {lead_mean} N vs {trail_mean} N"
    );
    // Dynamics are real and the trailing pantograph's differ from the same pantograph alone
    // over the same span (the leading one's wave), by far more than the co-simulation error
    // (measured: σ 78.2 N trailing, 48.2 N alone, +62 %; leading 58.1 N).
    for std in [lead_std, trail_std, alone_std] {
        assert!(*std > 5.0, "σ {std} N");
    }
    let change = (trail_std - alone_std) / alone_std;
    assert!(
        change.abs() > 0.05,
        "σ trailing {trail_std} N vs alone {alone_std} N ({:+.1} %)",
        change * 100.0
    );
}

#[test]
fn a_line_too_short_for_the_pantographs_is_refused_before_simulating() {
    let dir = tempfile::tempdir().unwrap();
    let pair = format!(
        "{}{}",
        pantograph_table("leading", "fmi3"),
        pantograph_table("trailing", "fmi3")
    );
    // three spans end at 165 m; the leading pantograph would be at 285.1 m at the stop time
    let scenario = write_scenario(dir.path(), 3, &pair, 110.0);
    let (ok, _, stderr) = contactline(
        dir.path(),
        &[
            "run",
            scenario.to_str().unwrap(),
            "--quiet",
            "--out",
            "short",
        ],
    );
    assert!(!ok);
    assert!(
        stderr.contains("the line is too short: it ends at 165 m")
            && stderr.contains("'leading' (start 110 m) would be at 285.11 m")
            && stderr.contains("the 2 pantographs (55 m behind it)")
            && stderr.contains("165 m to 220 m"),
        "{stderr}"
    );
    assert!(!dir.path().join("short/stats.json").exists());
    // a stop time that leaves the trailing pantograph short of the section end
    let text = std::fs::read_to_string(write_scenario(dir.path(), 6, &pair, 110.0)).unwrap();
    let early = dir.path().join("early.toml");
    std::fs::write(
        &early,
        text.replace("stop_time_s = 1.97", "stop_time_s = 1.5"),
    )
    .unwrap();
    let (ok, _, stderr) = contactline(dir.path(), &["run", early.to_str().unwrap(), "--quiet"]);
    assert!(!ok);
    assert!(
        stderr.contains("'trailing' starts at x = 55 m and reaches only 188.33 m")
            && stderr.contains("stop_time_s >= 1.856"),
        "{stderr}"
    );
}
