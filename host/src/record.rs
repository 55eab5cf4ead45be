//! The record of a run, whichever runner made it (`cosim`, `monolithic`): the time series
//! ([`TimeSeries`], one row per communication point, named columns with units), its column
//! layout ([`Layout`], built here once for both runners), the finished run ([`RunOutcome`]) and
//! where the rows go while it runs ([`Progress`]).

use std::io::Write;
use std::path::Path;

/// Columns of values sampled at the communication points.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TimeSeries {
    /// Column names with unit suffix, e.g. `leading.contact_force_N`; column 0 is `time_s`.
    pub names: Vec<String>,
    /// Column-major values: `columns[c][n]`.
    pub columns: Vec<Vec<f64>>,
}

impl TimeSeries {
    /// An empty series with these column names (the first must be time).
    pub fn with_columns(names: Vec<String>) -> Self {
        let columns = vec![Vec::new(); names.len()];
        Self { names, columns }
    }

    /// Appends one row; `row.len()` must equal the column count.
    pub fn push(&mut self, row: &[f64]) {
        debug_assert_eq!(row.len(), self.columns.len());
        for (column, value) in self.columns.iter_mut().zip(row) {
            column.push(*value);
        }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// True without rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// Writes the series as CSV (header line, then one row per sample, full precision).
    ///
    /// # Errors
    /// I/O errors.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let mut out = std::io::BufWriter::new(std::fs::File::create(path)?);
        let names: Vec<String> = self
            .names
            .iter()
            .map(|n| crate::escape::csv_field(n))
            .collect();
        writeln!(out, "{}", names.join(","))?;
        for n in 0..self.len() {
            let row: Vec<String> = self.columns.iter().map(|c| format!("{}", c[n])).collect();
            writeln!(out, "{}", row.join(","))?;
        }
        out.flush()
    }
}

/// Progress reports during stepping, and where recorded rows and interrupts come from.
pub trait Progress {
    /// Called after step `n` of `total` at simulated time `time` (s).
    fn step(&mut self, n: usize, total: usize, time: f64);

    /// Called once after set-up, before the first step, with the column names of the rows to
    /// come; an error stops the run before stepping (a set-up error).
    ///
    /// # Errors
    /// A message saying what failed (e.g. the output file cannot be created).
    fn start(&mut self, _names: &[String]) -> Result<(), String> {
        Ok(())
    }

    /// Called with every recorded row (t0 first); an error ends the run early as a failure.
    ///
    /// # Errors
    /// A message saying what failed (e.g. the disk is full).
    fn row(&mut self, _row: &[f64]) -> Result<(), String> {
        Ok(())
    }

    /// Asked before every step: Some(reason) stops the run there (e.g. an interrupt signal);
    /// the run then ends as a failure with that reason.
    fn stop(&mut self) -> Option<String> {
        None
    }
}

impl<F: FnMut(usize, usize, f64)> Progress for F {
    fn step(&mut self, n: usize, total: usize, time: f64) {
        self(n, total, time)
    }
}

/// Where each pantograph's columns are in the time series.
#[derive(Debug, Clone, PartialEq)]
pub struct PantographColumns {
    /// Pantograph name.
    pub name: String,
    /// Contact force column, N.
    pub contact_force: usize,
    /// Position along the track column, m.
    pub position: usize,
    /// Head position column, m.
    pub head_position: usize,
    /// Head velocity column, m/s.
    pub head_velocity: usize,
    /// Wire height column if the catenary provides it, m.
    pub wire_height: Option<usize>,
}

/// The columns of a run's record: `time_s`, then per pantograph (leading first)
/// `NAME.contact_force_N`, `NAME.head_position_m`, `NAME.head_velocity_m_s`, `NAME.x_m` and,
/// where the catenary gives it, `NAME.wire_height_m`; then `support[j].uplift_m` (1-based).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Column names, in order.
    pub names: Vec<String>,
    /// Each pantograph's columns, leading first.
    pub pantographs: Vec<PantographColumns>,
    /// Each support's uplift column, in support order.
    pub supports: Vec<usize>,
}

impl Layout {
    /// The layout for `pantographs` (name, whether a wire-height column is recorded), leading
    /// first, and `support_count` supports.
    pub fn new<'a>(
        pantographs: impl IntoIterator<Item = (&'a str, bool)>,
        support_count: usize,
    ) -> Self {
        let mut names = vec!["time_s".to_string()];
        let mut columns = Vec::new();
        for (name, has_wire_height) in pantographs {
            let mut column = |quantity: &str| {
                names.push(format!("{name}.{quantity}"));
                names.len() - 1
            };
            let contact_force = column("contact_force_N");
            let head_position = column("head_position_m");
            let head_velocity = column("head_velocity_m_s");
            let position = column("x_m");
            let wire_height = has_wire_height.then(|| column("wire_height_m"));
            columns.push(PantographColumns {
                name: name.to_string(),
                contact_force,
                position,
                head_position,
                head_velocity,
                wire_height,
            });
        }
        let supports = (1..=support_count)
            .map(|j| {
                names.push(format!("support[{j}].uplift_m"));
                names.len() - 1
            })
            .collect();
        Self {
            names,
            pantographs: columns,
            supports,
        }
    }
}

/// The recorded run.
#[derive(Debug)]
pub struct RunOutcome {
    /// Time series at every communication point reached (t0 included).
    pub series: TimeSeries,
    /// Column layout per pantograph.
    pub pantographs: Vec<PantographColumns>,
    /// Support uplift columns (m) with the support position if known (m).
    pub supports: Vec<(usize, Option<f64>)>,
    /// Steps completed.
    pub completed_steps: usize,
    /// Steps requested.
    pub total_steps: usize,
    /// Wall-clock time of the stepping, s.
    pub wall_time_s: f64,
    /// The error that ended the run early, if any.
    pub failure: Option<String>,
    /// The catenary model that ran, as the catenary FMU names it (its `model` parameter:
    /// the scenario's value, else the FMU's start value), with the Newton tolerance of the
    /// nonlinear model; "not declared by the catenary FMU" for an FMU without it.
    pub catenary_model: String,
    /// The wall time of the catenary FMU's doStep calls (what a real-time rig needs on time
    /// every step); None for the monolithic run, which has no FMU.
    pub catenary_step_times: Option<contactline_engine::step_times::StepTimeSummary>,
}

/// How reports name the catenary model of `model` (a `model` parameter value, if any) and
/// the nonlinear model's relative Newton tolerance `tolerance`.
pub fn describe_catenary_model(model: Option<&str>, tolerance: Option<&str>) -> String {
    match (model, tolerance) {
        (None, _) => "not declared by the catenary FMU".into(),
        (Some("nonlinear"), Some(t)) => {
            format!("nonlinear (Newton relative tolerance {t})")
        }
        (Some(m), _) => m.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_numbers_pantograph_then_support_columns_in_order() {
        let layout = Layout::new([("leading", true), ("trailing", false)], 2);
        assert_eq!(
            layout.names,
            [
                "time_s",
                "leading.contact_force_N",
                "leading.head_position_m",
                "leading.head_velocity_m_s",
                "leading.x_m",
                "leading.wire_height_m",
                "trailing.contact_force_N",
                "trailing.head_position_m",
                "trailing.head_velocity_m_s",
                "trailing.x_m",
                "support[1].uplift_m",
                "support[2].uplift_m",
            ]
        );
        let trailing = &layout.pantographs[1];
        assert_eq!(
            (
                trailing.contact_force,
                trailing.head_position,
                trailing.head_velocity,
                trailing.position,
                trailing.wire_height
            ),
            (6, 7, 8, 9, None)
        );
        assert_eq!(layout.pantographs[0].wire_height, Some(5));
        assert_eq!(layout.supports, [10, 11]);
    }
}
