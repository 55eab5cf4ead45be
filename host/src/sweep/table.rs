//! `cases.csv`: one row per case, read back from the cases' `stats.json` (their record):
//! the parameters, every pantograph's statistics and verdicts, and the seed's criteria.

use std::fmt::Write;
use std::path::Path;

use crate::reference::seed378::{self, Row, Seed378, Table};
use crate::report::json::{PantographStats, StatsJson};

use super::case::{CaseState, case_dir, state};
use super::study::{Case, Study, short};

/// A statistic of a case's `stats.json` record.
type Statistic = fn(&PantographStats) -> Option<f64>;

/// Statistics columns per pantograph: (CSV suffix, the statistic).
pub const STAT_COLUMNS: [(&str, Statistic); 9] = [
    ("mean_N", |p| Some(p.mean_n)),
    ("std_N", |p| Some(p.std_n)),
    ("stat_max_N", |p| Some(p.stat_max_n)),
    ("stat_min_N", |p| Some(p.stat_min_n)),
    ("max_N", |p| Some(p.max_n)),
    ("min_N", |p| Some(p.min_n)),
    ("loss_of_contact_pct", |p| Some(p.loss_of_contact_pct)),
    ("support_uplift_mm", |p| p.max_support_uplift_mm),
    ("panhead_range_mm", |p| Some(p.panhead_range_mm)),
];

/// One pantograph of one finished case.
#[derive(Debug, Clone)]
pub struct PantographRow {
    /// Name.
    pub name: String,
    /// The statistics in [`STAT_COLUMNS`] order (None = not in stats.json).
    pub stats: Vec<Option<f64>>,
    /// Our EN 50367 rule set's overall verdict.
    pub en50367_pass: bool,
    /// Every criterion of seed Table 4 (one pantograph) / Table 5 (more) passes.
    pub seed_criteria_pass: bool,
    /// Statistical and actual minimum positive (the seed's sweep criterion, 4.3).
    pub minima_positive: bool,
}

impl PantographRow {
    /// A statistic by its CSV suffix.
    pub fn get(&self, suffix: &str) -> Option<f64> {
        STAT_COLUMNS
            .iter()
            .position(|(s, _)| *s == suffix)
            .and_then(|k| self.stats[k])
    }

    /// As a seed-table row.
    pub fn seed_row(&self) -> Row {
        Row {
            mean: self.get("mean_N"),
            std: self.get("std_N"),
            stat_max: self.get("stat_max_N"),
            stat_min: self.get("stat_min_N"),
            panhead_range_mm: self.get("panhead_range_mm"),
            support_uplift_mm: self.get("support_uplift_mm"),
            actual_max: self.get("max_N"),
            actual_min: self.get("min_N"),
            all_pass: None,
        }
    }
}

/// One case's outcome.
#[derive(Debug, Clone)]
pub struct CaseRow {
    /// The case.
    pub case: Case,
    /// "done", "failed" or "pending".
    pub status: &'static str,
    /// The error of a failed case.
    pub error: Option<String>,
    /// Pantographs of a finished case, leading first.
    pub pantographs: Vec<PantographRow>,
}

fn pantograph_row(p: &PantographStats, seed: &Seed378, table: Table) -> PantographRow {
    let stats = STAT_COLUMNS.iter().map(|(_, value)| value(p)).collect();
    let mut row = PantographRow {
        name: p.name.clone(),
        stats,
        en50367_pass: p.en50367.pass,
        seed_criteria_pass: false,
        minima_positive: false,
    };
    let seed_row = row.seed_row();
    row.seed_criteria_pass = seed378::all_pass(&seed378::acceptance_checks(
        &seed.acceptance.value,
        &seed_row,
        table,
    ));
    row.minima_positive = seed378::minima_positive(&seed_row);
    row
}

/// Reads every case's state and, when done, its stats.json.
pub fn collect(study: &Study, out: &Path) -> Vec<CaseRow> {
    let seed = contactline_reference::seed_378();
    let table = if study.pantographs.len() > 1 {
        Table::Five
    } else {
        Table::Four
    };
    study
        .cases
        .iter()
        .map(|case| {
            let (status, error, pantographs) = match state(out, case) {
                CaseState::Done => {
                    let path = case_dir(out, case).join("stats.json");
                    match StatsJson::read(&path) {
                        Ok(json) => (
                            "done",
                            None,
                            json.pantographs
                                .iter()
                                .map(|p| pantograph_row(p, seed, table))
                                .collect(),
                        ),
                        Err(e) => ("failed", Some(e.to_string()), Vec::new()),
                    }
                }
                CaseState::Failed(error) => ("failed", Some(error), Vec::new()),
                CaseState::Pending => ("pending", None, Vec::new()),
            };
            CaseRow {
                case: case.clone(),
                status,
                error,
                pantographs,
            }
        })
        .collect()
}

fn csv_field(text: &str) -> String {
    crate::escape::csv_field(&text.replace(['\n', '\r'], " "))
}

/// The CSV text (no wall times: the same cases give the same file on any machine).
pub fn cases_csv(study: &Study, rows: &[CaseRow]) -> String {
    let mut csv = String::new();
    let mut header = vec!["case".to_string(), "status".to_string()];
    header.extend(study.axes.iter().map(|a| a.column()));
    for p in &study.pantographs {
        header.extend(STAT_COLUMNS.iter().map(|(s, _)| format!("{p}.{s}")));
        header.push(format!("{p}.en50367_pass"));
        header.push(format!("{p}.seed_criteria_pass"));
        header.push(format!("{p}.minima_positive"));
    }
    header.push("error".into());
    let header: Vec<String> = header.iter().map(|h| csv_field(h)).collect();
    let _ = writeln!(csv, "{}", header.join(","));
    for row in rows {
        let mut fields = vec![row.case.id.clone(), row.status.to_string()];
        fields.extend(row.case.values.iter().map(|v| short(*v)));
        for (k, _) in study.pantographs.iter().enumerate() {
            match row.pantographs.get(k) {
                Some(p) => {
                    fields.extend(
                        p.stats
                            .iter()
                            .map(|v| v.map_or(String::new(), |v| format!("{v:.4}"))),
                    );
                    fields.push(p.en50367_pass.to_string());
                    fields.push(p.seed_criteria_pass.to_string());
                    fields.push(p.minima_positive.to_string());
                }
                None => fields.extend(std::iter::repeat_n(String::new(), STAT_COLUMNS.len() + 3)),
            }
        }
        fields.push(csv_field(row.error.as_deref().unwrap_or("")));
        let _ = writeln!(csv, "{}", fields.join(","));
    }
    csv
}
