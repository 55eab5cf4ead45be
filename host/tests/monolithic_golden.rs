//! REGRESSION GUARDS, not validations: the statistics of two short monolithic runs pinned bit
//! for bit to the values printed before the monolithic runner was shared — one through
//! `contactline::monolithic::run` (the path of `contactline run --monolithic`), one through
//! `contactline validate` (the values of the `validate_en50318` example it replaced, same
//! case). They prove a restructuring behaviour-neutral; they say nothing about whether the
//! numbers are right (docs/validation.md and host/tests/validate_en50318_320.rs check them against
//! seed Table 2). When a deliberate change of the physics or the numerics moves them, print
//! the new values with `--nocapture` and replace them, saying why in the commit.
//!
//! The cases: the built-in EN 50318 scenario (10-span line, 320 km/h, 0.5 ms), stopped after
//! 0.9 s (1 800 steps, ~80 m), analysed over 15–62 m (the support at 55 m inside); and
//! `contactline validate --section-start 40 --section-end 70` (from x = 0 to 25 m past the
//! section: 2 138 steps), both filters.

mod support;

use contactline::assessment::analyse;
use contactline::monolithic;
use contactline::scenario::Scenario;

fn short_run() -> (Vec<(&'static str, f64)>, u64) {
    let mut scenario = Scenario::builtin_default().unwrap();
    scenario.simulation.stop_time_s = 0.9;
    scenario.analysis.start_m = 15.0;
    scenario.analysis.end_m = 62.0;
    let outcome = monolithic::run(&scenario, &mut |_: usize, _: usize, _: f64| {}).unwrap();
    assert_eq!(outcome.failure, None);
    assert_eq!(outcome.completed_steps, 1800);
    let results = analyse(&scenario, &outcome).unwrap();
    let s = &results[0].stats;
    let stats = vec![
        ("mean", s.mean),
        ("std", s.std),
        ("std_0_2", s.std_0_2),
        ("std_0_5", s.std_0_5),
        ("std_5_20", s.std_5_20),
        ("max", s.max),
        ("min", s.min),
        ("loss_of_contact", s.loss_of_contact),
        ("max_support_uplift", s.max_support_uplift.unwrap()),
        ("panhead_range", results[0].panhead_range),
    ];
    // Every recorded value (all columns, all rows), folded into one FNV-1a hash of the bits.
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for column in &outcome.series.columns {
        for value in column {
            for byte in value.to_bits().to_le_bytes() {
                hash = (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    (stats, hash)
}

/// `value` has the bits of the golden value `bits`.
fn assert_same_bits(name: &str, value: f64, bits: u64) {
    assert_eq!(
        value.to_bits(),
        bits,
        "{name} = {value:?}, was {:?}",
        f64::from_bits(bits)
    );
}

#[test]
fn short_monolithic_run_statistics_are_unchanged_bit_for_bit() {
    let (stats, hash) = short_run();
    for (name, value) in &stats {
        println!("(\"{name}\", {:#018x}), // {value:?}", value.to_bits());
    }
    println!("record hash {hash:#018x}");
    for ((name, value), (expected_name, bits)) in stats.iter().zip(GOLDEN) {
        assert_eq!(*name, expected_name);
        assert_same_bits(name, *value, bits);
    }
    assert_eq!(hash, GOLDEN_RECORD_HASH, "the recorded time series changed");
}

/// The statistics as printed before the refactoring (bits; the value in the comment).
const GOLDEN: [(&str, u64); 10] = [
    ("mean", 0x40649d5d1ccb2259),               // 164.9176162688698
    ("std", 0x4050fc7e92f30cb6),                // 67.94522546515768
    ("std_0_2", 0x4042ac2765c209d9),            // 37.34495231604132
    ("std_0_5", 0x404dcbf1c5647ed6),            // 59.59331576735501
    ("std_5_20", 0x403eb1f6bb96e6b6),           // 30.695171093312375
    ("max", 0x4075e7b3aaaa434c),                // 350.48136393078744
    ("min", 0x404efc34f52c0609),                // 61.970366140838514
    ("loss_of_contact", 0x0000000000000000),    // 0.0
    ("max_support_uplift", 0x3fb2a8c8694920c0), // 0.07288792200518213
    ("panhead_range", 0x3fb2ebc5f17759d9),      // 0.07391011376544245
];

/// FNV-1a of every recorded value's bits, before the refactoring.
const GOLDEN_RECORD_HASH: u64 = 0x353574bfc901163b;

#[test]
fn short_validate_run_statistics_are_unchanged_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("result.json");
    let json_path = json.to_str().unwrap();
    let (ok, _, stderr) = support::contactline(
        dir.path(),
        &[
            "validate",
            "--section-start",
            "40",
            "--section-end",
            "70",
            "--result-json",
            json_path,
        ],
    );
    assert!(ok, "{stderr}");
    let result: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let number = |value: &serde_json::Value| value.as_f64().unwrap();
    for (filter, expected) in [
        ("butterworth", VALIDATE_BUTTERWORTH),
        ("brick_wall", VALIDATE_BRICK_WALL),
    ] {
        for (name, bits) in expected {
            assert_same_bits(
                &format!("{filter} {name}"),
                number(&result[filter][name]),
                bits,
            );
        }
    }
    assert_same_bits(
        "max_support_uplift",
        number(&result["max_support_uplift"]),
        0x3fb2a8c8694920c0, // 0.07288792200518213
    );
    assert_eq!(result["section_samples"], 676);
    assert_eq!(result["unknowns"], 14222);
    assert_eq!(result["steps"], 2138);
}

/// `validate_en50318 --section-start 40 --section-end 70 --result-json`, Butterworth (bits).
const VALIDATE_BUTTERWORTH: [(&str, u64); 8] = [
    ("mean", 0x4068a068574984a2),            // 197.0127369342709
    ("std", 0x40511638247edb4d),             // 68.3471766699633
    ("std_0_2", 0x4036fa8832444dfb),         // 22.978640691448145
    ("std_0_5", 0x404bd46492c4aeaa),         // 55.6593192539561
    ("std_5_20", 0x404121216bf93cce),        // 34.25883245153237
    ("max", 0x4075e7b3f022ab57),             // 350.48143018286413
    ("min", 0x40521a02e06d8d41),             // 72.40642557810226
    ("loss_of_contact", 0x0000000000000000), // 0.0
];

/// The same run, brick-wall (bits).
const VALIDATE_BRICK_WALL: [(&str, u64); 8] = [
    ("mean", 0x40689ff87cb915a7),            // 196.9990829100545
    ("std", 0x4051aa8bbb185f7c),             // 70.66477849369215
    ("std_0_2", 0x40405e9505c1ee0e),         // 32.73892280549272
    ("std_0_5", 0x404c9e02d71e3492),         // 57.23446167921897
    ("std_5_20", 0x40435ccea2d62a26),        // 38.72505603272684
    ("max", 0x40768e5daf44d995),             // 360.89787222761635
    ("min", 0x4051dc7472b27838),             // 71.44460742405579
    ("loss_of_contact", 0x0000000000000000), // 0.0
];
