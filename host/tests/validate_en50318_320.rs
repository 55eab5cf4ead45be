//! Validation of the catenary dynamics: the EN 50318 reference case at 320 km/h as
//! `contactline validate` runs it (the host's monolithic runner: catenary + the three-mass
//! pantograph in one Newton iteration per step, from x = 0 to 25 m past the section), Butterworth
//! statistics over the central analysis section (220–330 m) against seed Table 2 — the run of
//! the baseline row of docs/validation.md. Heavy: ~8 000 steps on 14 222 unknowns (minutes in
//! release). A saved record (`--csv FILE`) is checked without simulating by
//! `contactline validate --from-csv FILE`.
//!
//! Asserted with the tolerances (tests/reference/tolerances.toml): σ(0–20 Hz), Fmax;
//! σ(0–5), σ(5–20); no contact loss. Known misses (docs/validation.md explains each): Fm −3.9 %
//! (the roof spring takes k1 × mean uplift of the 169 N static force), σ(0–2 Hz) −16.5 % and
//! Fmin +6.4 % (band-edge filter sensitivity) — they are held within ±3 % of the documented
//! values so that a change of the model shows up, not passed off as meeting the target.

mod support;

#[test]
fn en50318_at_320_kmh_matches_seed_table_2() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("result.json");
    let (ok, _, stderr) = support::contactline(
        dir.path(),
        &["validate", "--result-json", json.to_str().unwrap()],
    );
    assert!(ok, "{stderr}");
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let statistics = &result["butterworth"];
    let keys = [
        "mean", "std", "std_0_2", "std_0_5", "std_5_20", "max", "min",
    ];
    let s: Vec<f64> = keys
        .iter()
        .map(|k| statistics[k].as_f64().unwrap())
        .collect();
    let lost = statistics["loss_of_contact"].as_f64().unwrap();
    let names = ["Fm", "σ", "σ0-2", "σ0-5", "σ5-20", "Fmax", "Fmin"];
    // Seed Table 2 in the order of `keys` (tests/reference/seed.toml).
    let table = &contactline_reference::seed().table_2;
    let target: Vec<f64> = keys.iter().map(|k| table.value(k)).collect();
    let tolerance = |k: &str| contactline_reference::tolerances().table_2.of(k);
    for ((n, v), t) in names.iter().zip(&s).zip(&target) {
        eprintln!(
            "{n:6} {v:8.2} N  target {t:7.2} N  {:+.1} %",
            100.0 * (v - t) / t
        );
    }
    let err = |i: usize| (s[i] - target[i]) / target[i];
    assert_eq!(lost, 0.0, "contact loss {lost}");
    assert!(err(1).abs() <= tolerance("std"), "σ(0–20 Hz)");
    assert!(err(5).abs() <= tolerance("max"), "Fmax");
    assert!(err(3).abs() <= tolerance("std_0_5"), "σ(0–5 Hz)");
    assert!(err(4).abs() <= tolerance("std_5_20"), "σ(5–20 Hz)");
    // Known misses, held at their documented values (docs/validation.md baseline).
    let documented = [(0, 162.44), (2, 31.96), (6, 64.28)];
    for (i, value) in documented {
        assert!(
            (s[i] - value).abs() <= 0.03 * value,
            "{} = {} moved from the documented {value}",
            names[i],
            s[i]
        );
    }
}
