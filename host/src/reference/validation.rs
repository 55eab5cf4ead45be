//! The target of the EN 50318 validation (`contactline validate`): seed Table 2's "Benchmark"
//! column (tests/reference/seed.toml) with the tolerances of tests/reference/tolerances.toml,
//! and the tables that set a validation run's statistics beside it. A run's statistics come in
//! the order of [`target`] (`values`), with the share of section samples without contact.

use std::fmt::Write;

/// A setting of the seed's own model that the validation runs as a variant of its baseline
/// (docs/validation.md, the table of assumed parameters).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SourceSetting {
    /// The job's key.
    pub key: &'static str,
    /// Its row label.
    pub label: &'static str,
    /// The `contactline validate` options that set it.
    pub args: &'static [&'static str],
}

/// The seed's contact-wire mesh: 0.25 m elements.
pub const SOURCE_CONTACT_MESH: SourceSetting = SourceSetting {
    key: "mesh-contact-0.25",
    label: "contact-wire elements 0.25 m (the seed's; default 0.5 m)",
    args: &["--contact-element", "0.25"],
};

/// The seed's contact stiffness: 200 kN/m.
pub const SOURCE_CONTACT_STIFFNESS: SourceSetting = SourceSetting {
    key: "kc-200k",
    label: "contact stiffness k_c = 200 kN/m (the seed's value)",
    args: &["--contact-stiffness", "200000"],
};

/// Seed Table 2, "Benchmark" column: (label, value N), in the order of seed.toml.
pub fn target() -> Vec<(&'static str, f64)> {
    contactline_reference::seed()
        .table_2
        .statistics
        .iter()
        .map(|s| (s.label.as_str(), s.value))
        .collect()
}

/// Tolerances against seed Table 2 (fraction), in the order of [`target`].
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
fn error(value: f64, target: f64) -> f64 {
    (value - target) / target
}

/// The statistics that miss their tolerance: (name, error); contact loss counts as a miss.
pub fn misses(values: &[f64], loss_of_contact: f64) -> Vec<(&'static str, f64)> {
    let mut out: Vec<(&'static str, f64)> = target()
        .into_iter()
        .zip(values.iter().zip(tolerance()))
        .filter_map(|((name, target), (value, tolerance))| {
            let e = error(*value, target);
            (e.abs() > tolerance).then_some((name, e))
        })
        .collect();
    if loss_of_contact > 0.0 {
        out.push(("contact loss", loss_of_contact));
    }
    out
}

/// Statistics beside seed Table 2 with error, tolerance and verdict; `uplift` (m) adds a row.
pub fn against_target(values: &[f64], loss_of_contact: f64, uplift: Option<f64>) -> String {
    let mut s = String::new();
    s.push_str("| statistic | measured (N) | seed Table 2 (N) | error | tolerance | verdict |\n");
    s.push_str("|---|---|---|---|---|---|\n");
    for ((name, target), (value, tolerance)) in target().iter().zip(values.iter().zip(tolerance()))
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
        100.0 * loss_of_contact,
        if loss_of_contact == 0.0 {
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

/// One run's statistics for [`side_by_side`]: its name, `values` and contact loss.
pub type Named<'a> = (&'a str, &'a [f64], f64);

/// Two runs of the same case side by side, every statistic of [`target`] and contact loss.
pub fn side_by_side(left: Named, right: Named) -> String {
    let ((left_name, a_values, a_loss), (right_name, b_values, b_loss)) = (left, right);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| statistic | {left_name} | {right_name} | difference | seed Table 2 |"
    );
    s.push_str("|---|---|---|---|---|\n");
    for (k, (name, target)) in target().iter().enumerate() {
        let (a, b) = (a_values[k], b_values[k]);
        let _ = writeln!(
            s,
            "| {name} | {a:.2} | {b:.2} | {:+.2} % | {target:.2} |",
            100.0 * error(b, a)
        );
    }
    let _ = writeln!(
        s,
        "| contact loss | {:.2} % | {:.2} % | | 0 % |",
        100.0 * a_loss,
        100.0 * b_loss
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_table_2_itself_misses_nothing_and_a_miss_or_contact_loss_is_named() {
        let values: Vec<f64> = target().iter().map(|t| t.1).collect();
        assert!(misses(&values, 0.0).is_empty());
        let table = against_target(&values, 0.0, None);
        assert!(!table.contains("MISS"), "{table}");
        let mut off = values.clone();
        off[0] *= 1.5;
        let missed = misses(&off, 0.01);
        assert_eq!(missed.len(), 2, "{missed:?}");
        assert!((missed[0].1 - 0.5).abs() < 1e-12 && missed[1] == ("contact loss", 0.01));
        assert!(against_target(&off, 0.01, Some(0.05)).contains("| 50.0 mm |"));
    }
}
