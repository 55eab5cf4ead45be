//! `cases.csv`: one row per case, read back from the cases' `stats.json` (their record):
//! the parameters, every pantograph's statistics and EN 50367 verdict, and the verdicts of the
//! reference comparison the study asks for ([`crate::reference::for_sweep`]; none without
//! `compare`).

use std::fmt::Write;
use std::path::Path;

use crate::number::short;
use crate::reference::{self, sweep378::Sweep378};
use crate::report::json::{PantographStats, StatsJson};

use super::case::{CaseState, case_dir, state};
use super::study::{Case, Study};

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
    /// The verdicts of the reference comparison the study asks for, in the order of its
    /// columns ([`crate::reference::sweep378::COLUMNS`]); empty without one.
    pub reference: Vec<bool>,
}

impl PantographRow {
    /// A statistic by its CSV suffix.
    pub fn get(&self, suffix: &str) -> Option<f64> {
        STAT_COLUMNS
            .iter()
            .position(|(s, _)| *s == suffix)
            .and_then(|k| self.stats[k])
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

fn pantograph_row(p: &PantographStats, comparison: Option<&Sweep378>) -> PantographRow {
    PantographRow {
        name: p.name.clone(),
        stats: STAT_COLUMNS.iter().map(|(_, value)| value(p)).collect(),
        en50367_pass: p.en50367.pass,
        reference: comparison.map_or_else(Vec::new, |c| c.verdicts(p)),
    }
}

/// Reads every case's state and, when done, its stats.json.
pub fn collect(study: &Study, out: &Path) -> Vec<CaseRow> {
    let comparison = reference::for_sweep(study.compare, study.pantographs.len());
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
                                .map(|p| pantograph_row(p, comparison.as_ref()))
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
    let columns = reference::for_sweep(study.compare, study.pantographs.len())
        .map_or(&[][..], |c| c.columns());
    let mut header = vec!["case".to_string(), "status".to_string()];
    header.extend(study.axes.iter().map(|a| a.column()));
    for p in &study.pantographs {
        header.extend(STAT_COLUMNS.iter().map(|(s, _)| format!("{p}.{s}")));
        header.push(format!("{p}.en50367_pass"));
        header.extend(columns.iter().map(|c| format!("{p}.{}", c.csv)));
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
                    fields.extend(p.reference.iter().map(bool::to_string));
                }
                None => fields.extend(std::iter::repeat_n(
                    String::new(),
                    STAT_COLUMNS.len() + 1 + columns.len(),
                )),
            }
        }
        fields.push(csv_field(row.error.as_deref().unwrap_or("")));
        let _ = writeln!(csv, "{}", fields.join(","));
    }
    csv
}
