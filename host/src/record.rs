//! Recorded time series: one row per communication point, named columns with units.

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
