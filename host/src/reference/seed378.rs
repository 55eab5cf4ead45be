//! The seed's 378 km/h comparisons that `contactline run` and `contactline sweep` print with
//! the numbers of `tests/reference/seed-378.toml` (crate `contactline-reference`): our
//! statistics beside the measurement and the seed's simulation, each difference against the
//! EN 50318 line-test tolerances of seed Table 3, and the acceptance criteria of seed Tables 4
//! and 5 (EN 50367 as the seed applies it at 378 km/h: the rule code of
//! `contactline-stats` over the seed's limit set, [`acceptance_limits`]).

use std::fmt::Write;

pub use contactline_reference::seed_378::{Acceptance, Row, Seed378};

use crate::assessment::PantographResult;
use crate::scenario::Scenario;
use crate::stats::en50367::{Indicators, LimitSet, Outcome, evaluate};

/// Our statistics as a seed-table row (N, mm).
pub fn our_row(r: &PantographResult) -> Row {
    let s = &r.stats;
    Row {
        mean: Some(s.mean),
        std: Some(s.std),
        stat_max: Some(s.stat_max),
        stat_min: Some(s.stat_min),
        panhead_range_mm: Some(r.panhead_range * 1e3),
        support_uplift_mm: s.max_support_uplift.map(|u| u * 1e3),
        actual_max: Some(s.max),
        actual_min: Some(s.min),
        all_pass: None,
    }
}

/// Which acceptance table (they differ in the actual-minimum limit).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Table {
    /// Single pantograph, actual minimum > 10 N.
    Four,
    /// Double pantograph, actual minimum > 0 N.
    Five,
}

/// One acceptance check of seed Tables 4/5: (indicator, criterion, value, pass); value None =
/// not available.
pub type Check = (&'static str, String, Option<f64>, Option<bool>);

/// The seed's acceptance criteria (seed Tables 4/5) as a limit set of the EN 50367 rule code
/// (forces in N, support uplift in mm).
pub fn acceptance_limits(a: &Acceptance, table: Table) -> LimitSet {
    LimitSet {
        mean_force: Some((a.mean_lower, a.mean_upper)),
        statistical_min_above: Some(a.stat_min_above),
        statistical_max_below: Some(a.stat_max_below),
        actual_max_below: Some(a.actual_max_below),
        actual_min_above: Some(match table {
            Table::Four => a.actual_min_above_table4,
            Table::Five => a.actual_min_above_table5,
        }),
        support_uplift_below: Some(a.support_uplift_below_mm),
    }
}

/// The seed's acceptance checks applied to `row`: the EN 50367 rule code
/// ([`crate::stats::en50367::evaluate`]) over [`acceptance_limits`], in the seed's words.
pub fn acceptance_checks(a: &Acceptance, row: &Row, table: Table) -> Vec<Check> {
    let limits = acceptance_limits(a, table);
    let outcomes = evaluate(
        &limits,
        &Indicators {
            mean: row.mean,
            statistical_min: row.stat_min,
            statistical_max: row.stat_max,
            actual_max: row.actual_max,
            actual_min: row.actual_min,
            support_uplift: row.support_uplift_mm,
        },
    );
    let pass = |outcome: Outcome| match outcome {
        Outcome::Pass => Some(true),
        Outcome::Fail => Some(false),
        Outcome::NotEvaluated => None,
    };
    let min_limit = limits.actual_min_above.unwrap_or_default();
    vec![
        (
            "Mean (N)",
            format!("> {:.2} N and < {:.2} N", a.mean_lower, a.mean_upper),
            row.mean,
            pass(outcomes.mean_force),
        ),
        (
            "Statistical maximum (N)",
            format!("< {} N", a.stat_max_below),
            row.stat_max,
            pass(outcomes.statistical_max),
        ),
        (
            "Statistical minimum (N)",
            format!("> {} N", a.stat_min_above),
            row.stat_min,
            pass(outcomes.statistical_min),
        ),
        (
            "Support uplift (mm)",
            format!("< {} mm", a.support_uplift_below_mm),
            row.support_uplift_mm,
            pass(outcomes.support_uplift),
        ),
        (
            "Actual maximum (N)",
            format!("< {} N", a.actual_max_below),
            row.actual_max,
            pass(outcomes.actual_max),
        ),
        (
            "Actual minimum (N)",
            format!("> {min_limit} N"),
            row.actual_min,
            pass(outcomes.actual_min),
        ),
    ]
}

/// Every check evaluated and passed.
pub fn all_pass(checks: &[Check]) -> bool {
    checks.iter().all(|c| c.3 == Some(true))
}

/// The seed's sweep criterion (4.3): statistical and actual minimum both positive.
pub fn minima_positive(row: &Row) -> bool {
    row.stat_min.is_some_and(|m| m > 0.0) && row.actual_min.is_some_and(|m| m > 0.0)
}

fn cell(v: Option<f64>, digits: usize) -> String {
    v.map_or("—".into(), |v| format!("{v:.digits$}"))
}

fn verdict(pass: Option<bool>) -> &'static str {
    match pass {
        Some(true) => "pass",
        Some(false) => "**FAIL**",
        None => "n/a",
    }
}

/// One row of the Table 3 comparison.
struct Table3Row {
    label: &'static str,
    measurement: Option<f64>,
    seed: Option<f64>,
    ours: Option<f64>,
    /// Difference relative to the measurement (else absolute).
    relative: bool,
    /// Tolerance band of the difference (a fraction when relative) and its text.
    tolerance: Option<((f64, f64), String)>,
}

/// Seed Table 3 beside ours: value, difference to the measurement and the tolerance.
pub fn table3_markdown(seed: &Seed378, ours: &Row) -> String {
    let m = &seed.table3.measurement.value;
    let s = &seed.table3.simulation.value;
    let tol = &seed.table3.tolerance.value;
    let row = |label, pick: fn(&Row) -> Option<f64>, relative, tolerance| Table3Row {
        label,
        measurement: pick(m),
        seed: pick(s),
        ours: pick(ours),
        relative,
        tolerance,
    };
    let rows = [
        row(
            "Mean (N)",
            |r| r.mean,
            false,
            Some(((-tol.mean, tol.mean), format!("±{} N", tol.mean))),
        ),
        row(
            "Standard deviation (N)",
            |r| r.std,
            true,
            Some((
                (-tol.std_rel, tol.std_rel),
                format!("±{} %", tol.std_rel * 100.0),
            )),
        ),
        row("Statistical maximum (N)", |r| r.stat_max, true, None),
        row("Statistical minimum (N)", |r| r.stat_min, true, None),
        row(
            "Range of panhead vibration (mm)",
            |r| r.panhead_range_mm,
            false,
            Some((
                (-tol.panhead_range_mm, tol.panhead_range_mm),
                format!("±{} mm", tol.panhead_range_mm),
            )),
        ),
        row(
            "Support uplift (mm)",
            |r| r.support_uplift_mm,
            false,
            Some((
                (tol.support_uplift_mm_below, tol.support_uplift_mm_above),
                format!(
                    "{} mm; +{} mm",
                    tol.support_uplift_mm_below, tol.support_uplift_mm_above
                ),
            )),
        ),
        row("Actual maximum (N)", |r| r.actual_max, true, None),
        row("Actual minimum (N)", |r| r.actual_min, true, None),
    ];
    let mut md = String::new();
    let _ = writeln!(
        md,
        "| indicator | measurement | seed simulation | contactline | contactline − measurement | EN 50318 tolerance (seed Table 3) | within |"
    );
    let _ = writeln!(md, "|---|---:|---:|---:|---:|---|---|");
    for r in rows {
        let (diff_text, within) = match (r.ours, r.measurement) {
            (Some(o), Some(mv)) => {
                let d = if r.relative { (o - mv) / mv } else { o - mv };
                let text = if r.relative {
                    format!("{:+.2} %", 100.0 * d)
                } else {
                    format!("{d:+.2}")
                };
                let within = r.tolerance.as_ref().map_or("—", |((lo, hi), _)| {
                    if d >= *lo && d <= *hi {
                        "yes"
                    } else {
                        "**no**"
                    }
                });
                (text, within)
            }
            _ => ("—".into(), "—"),
        };
        let tol_text = r.tolerance.as_ref().map_or("—", |(_, t)| t.as_str());
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {diff_text} | {tol_text} | {within} |",
            r.label,
            cell(r.measurement, 2),
            cell(r.seed, 2),
            cell(r.ours, 2)
        );
    }
    md
}

/// Seed Table 4 (single) or 5 (`pantographs` > 1) beside ours, with the verdicts.
pub fn acceptance_markdown(seed: &Seed378, results: &[PantographResult]) -> String {
    let a = &seed.acceptance.value;
    let (table, seed_rows): (Table, Vec<(&str, Row)>) = if results.len() > 1 {
        (
            Table::Five,
            vec![
                ("leading", seed.table5.leading.value),
                ("trailing", seed.table5.trailing.value),
            ],
        )
    } else {
        (Table::Four, vec![("single", seed.table4.value)])
    };
    let mut md = String::new();
    let mut header = "| indicator | acceptance |".to_string();
    let mut rule = "|---|---|".to_string();
    for (k, r) in results.iter().enumerate() {
        let seed_name = seed_rows.get(k).map_or("—", |s| s.0);
        let _ = write!(header, " seed ({seed_name}) | contactline ({}) |", r.name);
        rule.push_str("---:|---:|");
    }
    let _ = writeln!(md, "{header}\n{rule}");
    let ours: Vec<Vec<Check>> = results
        .iter()
        .map(|r| acceptance_checks(a, &our_row(r), table))
        .collect();
    let theirs: Vec<Vec<Check>> = seed_rows
        .iter()
        .map(|(_, row)| acceptance_checks(a, row, table))
        .collect();
    for i in 0..ours.first().map_or(0, Vec::len) {
        let mut line = format!("| {} | {} |", ours[0][i].0, ours[0][i].1);
        for (k, checks) in ours.iter().enumerate() {
            let seed_cell = theirs.get(k).map_or("—".to_string(), |t| {
                format!("{} {}", cell(t[i].2, 2), verdict(t[i].3))
            });
            let _ = write!(
                line,
                " {seed_cell} | {} {} |",
                cell(checks[i].2, 2),
                verdict(checks[i].3)
            );
        }
        let _ = writeln!(md, "{line}");
    }
    let mut line = "| **all criteria** | |".to_string();
    for (k, checks) in ours.iter().enumerate() {
        let seed_cell = theirs
            .get(k)
            .map_or("—", |t| if all_pass(t) { "pass" } else { "**FAIL**" });
        let _ = write!(
            line,
            " {seed_cell} | {} |",
            if all_pass(checks) { "pass" } else { "**FAIL**" }
        );
    }
    let _ = writeln!(md, "{line}");
    md
}

/// Which comparison a scenario asks for (`compare` in the scenario file).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Comparison {
    /// Seed Tables 3 and 4 (one pantograph).
    Seed378Single,
    /// Seed Table 5 (two pantographs).
    Seed378Double,
}

/// A scenario's `compare` names no comparison this module has.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "scenario '{title}': compare = \"{name}\" is not a known comparison (known: {known})",
    known = Comparison::ALL.map(Comparison::name).join(", ")
)]
pub struct UnknownComparison {
    /// The scenario's title.
    pub title: String,
    /// The name it gives.
    pub name: String,
}

impl Comparison {
    /// Every comparison, in the order the error message lists them.
    pub const ALL: [Self; 2] = [Self::Seed378Single, Self::Seed378Double];

    /// The name a scenario file gives it (`compare = "..."`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Seed378Single => "seed-378-single",
            Self::Seed378Double => "seed-378-double",
        }
    }

    /// The comparison `scenario` asks for, if any.
    ///
    /// # Errors
    /// [`UnknownComparison`] when its `compare` names none of [`Comparison::ALL`].
    pub fn of(scenario: &Scenario) -> Result<Option<Self>, UnknownComparison> {
        let Some(name) = scenario.compare.as_deref() else {
            return Ok(None);
        };
        Self::ALL
            .into_iter()
            .find(|c| c.name() == name)
            .map(Some)
            .ok_or_else(|| UnknownComparison {
                title: scenario.title.clone(),
                name: name.to_string(),
            })
    }
}

/// The comparison section for `report.md` and the terminal.
pub fn comparison_markdown(kind: Comparison, results: &[PantographResult]) -> String {
    let seed = contactline_reference::seed_378();
    let mut md = String::new();
    match kind {
        Comparison::Seed378Single => {
            let _ = writeln!(
                md,
                "## Seed Table 3: measurement, seed simulation and contactline (378 km/h)\n"
            );
            if let Some(r) = results.first() {
                md.push_str(&table3_markdown(seed, &our_row(r)));
            }
            let _ = writeln!(
                md,
                "\n## Seed Table 4: EN 50367 as the seed applies it (single pantograph)\n"
            );
        }
        Comparison::Seed378Double => {
            let _ = writeln!(
                md,
                "## Seed Table 5: EN 50367 as the seed applies it (double pantograph, {} m)\n",
                seed.table5.interval.value
            );
        }
    }
    md.push_str(&acceptance_markdown(seed, results));
    let _ = writeln!(
        md,
        "\nValues from tests/reference/seed-378.toml (seed Tables 3–5). The seed applies the \
         350 N maximum above 350 km/h, where EN 50367 does not define it (our rule set reports \
         it as not evaluated); support uplift is per pantograph (while it passes the supports)."
    );
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_file_parses_and_reproduces_the_seed_verdicts() {
        let seed = contactline_reference::seed_378();
        let a = &seed.acceptance.value;
        assert_eq!(seed.table3.measurement.status, "seed");
        // Seed Table 4: every single-pantograph indicator passes; Table 5: the leading
        // pantograph passes, the trailing one fails exactly on both maxima and both minima.
        assert!(all_pass(&acceptance_checks(
            a,
            &seed.table4.value,
            Table::Four
        )));
        assert!(all_pass(&acceptance_checks(
            a,
            &seed.table5.leading.value,
            Table::Five
        )));
        let trailing = acceptance_checks(a, &seed.table5.trailing.value, Table::Five);
        let failed: Vec<&str> = trailing
            .iter()
            .filter(|c| c.3 == Some(false))
            .map(|c| c.0)
            .collect();
        assert_eq!(
            failed,
            [
                "Statistical maximum (N)",
                "Statistical minimum (N)",
                "Actual maximum (N)",
                "Actual minimum (N)"
            ]
        );
        // Mean band = 0.00047 v^2 + 60 and 0.00097 v^2 + 70 at 378 km/h.
        let (lower, upper) = crate::stats::en50367::mean_force_band(378.0).unwrap();
        assert!((lower - a.mean_lower).abs() < 0.01 && (upper - a.mean_upper).abs() < 0.01);
    }

    #[test]
    fn seed_table3_simulation_is_within_its_own_tolerances() {
        let seed = contactline_reference::seed_378();
        let md = table3_markdown(seed, &seed.table3.simulation.value);
        // The seed's Table 3: σ error 4.17 %, panhead 0.3 mm, uplift 0.82 mm, mean 0.72 N.
        assert!(md.contains("| +4.17 % | ±20 % | yes |"), "{md}");
        assert!(md.contains("| +0.30 | ±20 mm | yes |"), "{md}");
        assert!(md.contains("| +0.82 | -10 mm; +20 mm | yes |"), "{md}");
        assert!(md.contains("| +0.72 | ±2.5 N | yes |"), "{md}");
        assert!(!md.contains("**no**"));
    }

    #[test]
    fn comparisons_are_found_by_name_and_an_unknown_name_is_refused() {
        let mut scenario = Scenario::builtin_default().unwrap();
        assert_eq!(Comparison::of(&scenario), Ok(None));
        scenario.compare = Some("seed-378-double".into());
        assert_eq!(
            Comparison::of(&scenario),
            Ok(Some(Comparison::Seed378Double))
        );
        scenario.compare = Some("seed-378".into());
        let error = Comparison::of(&scenario).unwrap_err().to_string();
        assert!(
            error.contains("\"seed-378\" is not a known comparison")
                && error.contains("seed-378-single, seed-378-double"),
            "{error}"
        );
    }

    #[test]
    fn seed_acceptable_cases_follow_section_4_3() {
        let seed = contactline_reference::seed_378();
        assert_eq!(seed.acceptable(27.0, 215.0), Some(true));
        assert_eq!(seed.acceptable(27.0, 220.0), Some(false));
        assert_eq!(seed.acceptable(29.0, 205.0), Some(false));
        assert_eq!(seed.acceptable(29.0, 225.0), Some(true));
        assert_eq!(seed.acceptable(21.0, 205.0), Some(true));
        assert_eq!(seed.acceptable(21.0, 210.0), None);
        assert_eq!(seed.study.grid.value.interval_m.len() * 6, 54);
    }
}
