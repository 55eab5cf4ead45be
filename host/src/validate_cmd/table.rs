//! Markdown tables: statistics beside seed Table 2, and variants beside the baseline.

use std::fmt::Write;

use super::run::Stats;

/// Seed Table 2, "Benchmark" column (tests/reference/seed.toml): (label, value N), in the
/// order of [`Stats::table2`].
pub fn target() -> Vec<(&'static str, f64)> {
    contactline_reference::seed()
        .table_2
        .statistics
        .iter()
        .map(|s| (s.label.as_str(), s.value))
        .collect()
}

/// Tolerances against seed Table 2 (fraction; tests/reference/tolerances.toml), in the order of
/// [`target`].
pub fn tolerance() -> Vec<f64> {
    let tolerances = &contactline_reference::tolerances().table_2;
    contactline_reference::seed()
        .table_2
        .statistics
        .iter()
        .map(|s| tolerances.of(&s.key))
        .collect()
}

/// The Fm target (N).
pub fn target_mean() -> f64 {
    contactline_reference::seed().table_2.value("mean")
}

/// Relative error of `value` against `target` (fraction).
pub fn error(value: f64, target: f64) -> f64 {
    (value - target) / target
}

/// The statistics that miss their tolerance: (name, error).
pub fn misses(stats: &Stats) -> Vec<(&'static str, f64)> {
    let mut out: Vec<(&'static str, f64)> = target()
        .into_iter()
        .zip(stats.table2().iter().zip(tolerance()))
        .filter_map(|((name, target), (value, tolerance))| {
            let e = error(*value, target);
            (e.abs() > tolerance).then_some((name, e))
        })
        .collect();
    if stats.loss_of_contact > 0.0 {
        out.push(("contact loss", stats.loss_of_contact));
    }
    out
}

/// Statistics beside seed Table 2 with error, tolerance and verdict; `uplift` adds a row.
pub fn against_table2(stats: &Stats, uplift: Option<f64>) -> String {
    let mut s = String::new();
    s.push_str("| statistic | measured (N) | seed Table 2 (N) | error | tolerance | verdict |\n");
    s.push_str("|---|---|---|---|---|---|\n");
    for ((name, target), (value, tolerance)) in
        target().iter().zip(stats.table2().iter().zip(tolerance()))
    {
        let e = error(*value, *target);
        let verdict = if e.abs() <= tolerance { "pass" } else { "MISS" };
        let _ = writeln!(
            s,
            "| {name} | {value:.2} | {target:.2} | {:+.1} % | {:.0} % | {verdict} |",
            100.0 * e,
            100.0 * tolerance
        );
    }
    let _ = writeln!(
        s,
        "| contact loss | {:.2} % | 0 % | | 0 | {} |",
        100.0 * stats.loss_of_contact,
        if stats.loss_of_contact == 0.0 {
            "pass"
        } else {
            "MISS"
        }
    );
    if let Some(u) = uplift {
        let _ = writeln!(
            s,
            "| max support uplift (section) | {:.1} mm | | | | |",
            1e3 * u
        );
    }
    s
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

/// Two runs of the same case side by side, all seven statistics.
pub fn side_by_side(left_name: &str, left: &Stats, right_name: &str, right: &Stats) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| statistic | {left_name} | {right_name} | difference | seed Table 2 |"
    );
    s.push_str("|---|---|---|---|---|\n");
    for (k, (name, target)) in target().iter().enumerate() {
        let (a, b) = (left.table2()[k], right.table2()[k]);
        let _ = writeln!(
            s,
            "| {name} | {a:.2} | {b:.2} | {:+.2} % | {target:.2} |",
            100.0 * error(b, a)
        );
    }
    let _ = writeln!(
        s,
        "| contact loss | {:.2} % | {:.2} % | | 0 % |",
        100.0 * left.loss_of_contact,
        100.0 * right.loss_of_contact
    );
    s
}
