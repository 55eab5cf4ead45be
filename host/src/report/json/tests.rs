//! The typed record against files the untyped `json!` writer it replaced wrote (a monolithic
//! run of `examples/scenarios/short-3span-ssp.toml` and a Gauss-Seidel run of it with a lumped
//! and a multibody pantograph). serde_json reads a float to within one unit in the last place
//! (its `float_roundtrip` feature is off), so each file is compared with itself read as an
//! untyped [`serde_json::Value`] and written again: the same numbers, so any difference is
//! one of keys, order, nulls or layout.

use super::StatsJson;

/// (the file read as the typed record and written, the file read untyped and written).
fn both_ways(text: &str) -> (String, String) {
    let record: StatsJson = serde_json::from_str(text).unwrap();
    let untyped: serde_json::Value = serde_json::from_str(text).unwrap();
    (
        record.to_text(),
        serde_json::to_string_pretty(&untyped).unwrap(),
    )
}

#[test]
fn a_monolithic_stats_json_is_written_as_the_untyped_writer_wrote_it() {
    let text = include_str!("monolithic-one-pantograph.json");
    let (typed, untyped) = both_ways(text);
    assert_eq!(typed, untyped);
    let record: StatsJson = serde_json::from_str(text).unwrap();
    assert_eq!(record.master, "monolithic");
    assert_eq!(record.pantographs[0].en50367.checks.len(), 5);
}

#[test]
fn a_two_pantograph_stats_json_is_written_as_the_untyped_writer_wrote_it() {
    let text = include_str!("cosim-two-pantographs.json");
    let (typed, untyped) = both_ways(text);
    assert_eq!(typed, untyped);
    let record: StatsJson = serde_json::from_str(text).unwrap();
    assert_eq!(record.pantographs.len(), 2);
    assert_eq!(record.pantographs[1].name, "trailing");
    assert_eq!(record.pantographs[0].max_support_uplift_mm, None);
}

#[test]
fn a_stats_json_without_a_statistic_is_refused_by_name() {
    let text = include_str!("cosim-two-pantographs.json").replacen("\"std_N\"", "\"sd_N\"", 1);
    let error = serde_json::from_str::<StatsJson>(&text).unwrap_err();
    assert!(error.to_string().contains("std_N"), "{error}");
}
