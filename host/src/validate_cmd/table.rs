//! Markdown tables: statistics beside the validation's target (the reference comparison,
//! [`contactline::reference::validation`]), and variants beside the baseline.

use contactline::reference::validation;

use super::run::Stats;

/// Relative error of `value` against `target` (fraction).
pub fn error(value: f64, target: f64) -> f64 {
    (value - target) / target
}

/// The statistics that miss their tolerance against the validation's target: (name, error).
pub fn misses(stats: &Stats) -> Vec<(&'static str, f64)> {
    validation::misses(&stats.table2(), stats.loss_of_contact)
}

/// Statistics beside the validation's target with error, tolerance and verdict; `uplift`
/// adds a row.
pub fn against_target(stats: &Stats, uplift: Option<f64>) -> String {
    validation::against_target(&stats.table2(), stats.loss_of_contact, uplift)
}

/// `value` and its change from `base` ("162.4 (+0.2 %)").
pub fn with_change(value: f64, base: f64) -> String {
    format!("{value:.1} ({:+.1} %)", 100.0 * error(value, base))
}

/// Header of a sensitivity-style table.
pub const VARIANT_HEADER: &str = "| variant | option | Fm | σ(0–20) | σ(0–2) | Fmax | Fmin | contact loss |\n|---|---|---|---|---|---|---|---|\n";

/// One row of a sensitivity-style table; `base` None prints plain values.
pub fn variant_row(label: &str, option: &str, stats: &Stats, base: Option<&Stats>) -> String {
    let cell = |value: f64, base_value: Option<f64>| match base_value {
        Some(b) => with_change(value, b),
        None => format!("{value:.1}"),
    };
    format!(
        "| {label} | {option} | {} | {} | {} | {} | {} | {:.2} % |\n",
        cell(stats.mean, base.map(|b| b.mean)),
        cell(stats.std, base.map(|b| b.std)),
        cell(stats.std_0_2, base.map(|b| b.std_0_2)),
        cell(stats.max, base.map(|b| b.max)),
        cell(stats.min, base.map(|b| b.min)),
        100.0 * stats.loss_of_contact
    )
}

/// Two runs of the same case side by side, all seven statistics and the target.
pub fn side_by_side(left_name: &str, left: &Stats, right_name: &str, right: &Stats) -> String {
    validation::side_by_side(
        (left_name, &left.table2(), left.loss_of_contact),
        (right_name, &right.table2(), right.loss_of_contact),
    )
}
