//! Columns $J^{-1}e_d$ of the inverse of the constant iteration matrix, computed on demand
//! (one local envelope solve each), truncated where they have decayed below round-off, and cached.
//!
//! $J$ is dominated by $M/(\beta\Delta t^2)$: its inverse is local along the line, so in the
//! reverse Cuthill–McKee numbering of the factor (which runs along the line) a column is a
//! short contiguous segment. A column is a function of $J$ and $d$ alone, so the cache
//! (least-recently-used eviction) never changes a result: a state restored into a fresh or
//! a warm cache continues bit for bit.

use std::collections::HashMap;

use crate::linalg::EnvelopeCholesky;

/// Relative size below which a column entry is dropped (of the column's largest entry).
pub(crate) const TRUNCATION: f64 = 1e-15;

/// Relative size (of the largest entry so far) at which the local solve of a column stops:
/// three orders below [`TRUNCATION`], so the kept entries are the full solve's to rounding.
const NEGLIGIBLE: f64 = 1e-18;

/// Columns kept at most (each a few thousand values): a pantograph passes a contact-wire
/// node every ≈ 10 steps at 320 km/h, a dropper goes slack every ≈ 60 steps.
const CAPACITY: usize = 512;

/// One column in factor (RCM) numbering: entries `start..start + values.len()`.
#[derive(Debug, Clone)]
pub(crate) struct Column {
    pub(crate) start: usize,
    pub(crate) values: Vec<f64>,
}

impl Column {
    /// Entry at factor position `k` (0 outside the kept segment).
    pub(crate) fn at(&self, k: usize) -> f64 {
        k.checked_sub(self.start)
            .and_then(|i| self.values.get(i))
            .copied()
            .unwrap_or(0.0)
    }
}

/// Cache of truncated columns of $J^{-1}$.
pub(crate) struct ColumnCache {
    columns: HashMap<usize, (Column, u64)>,
    tick: u64,
    solves: usize,
}

impl ColumnCache {
    pub(crate) fn new() -> Self {
        Self {
            columns: HashMap::new(),
            tick: 0,
            solves: 0,
        }
    }

    /// Envelope solves done so far (one per column computed).
    pub(crate) fn solves(&self) -> usize {
        self.solves
    }

    /// Makes sure column `dof` (original numbering) is cached.
    pub(crate) fn ensure(&mut self, dof: usize, llt: &mut EnvelopeCholesky, position: &[usize]) {
        self.tick += 1;
        if let Some(entry) = self.columns.get_mut(&dof) {
            entry.1 = self.tick;
            return;
        }
        if self.columns.len() >= CAPACITY
            && let Some(oldest) = self
                .columns
                .iter()
                .min_by_key(|(_, (_, used))| *used)
                .map(|(d, _)| *d)
        {
            self.columns.remove(&oldest);
        }
        let column = compute(dof, llt, position);
        self.solves += 1;
        self.columns.insert(dof, (column, self.tick));
    }

    /// A cached column ([`Self::ensure`] first).
    pub(crate) fn get(&self, dof: usize) -> &Column {
        &self.columns[&dof].0
    }
}

/// $J^{-1}e_d$ in factor numbering, truncated to the segment holding every entry above
/// [`TRUNCATION`] times the largest; computed only over the segment where the column has not
/// decayed to [`NEGLIGIBLE`] ([`EnvelopeCholesky::inverse_column`]), a few thousand of the
/// line's unknowns instead of a full solve.
pub(crate) fn compute(dof: usize, llt: &mut EnvelopeCholesky, position: &[usize]) -> Column {
    let (begin, values) = llt.inverse_column(position[dof], NEGLIGIBLE);
    let largest = values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let threshold = TRUNCATION * largest;
    let first = values.iter().position(|x| x.abs() > threshold).unwrap_or(0);
    let last = values
        .iter()
        .rposition(|x| x.abs() > threshold)
        .unwrap_or(0);
    Column {
        start: begin + first,
        values: values[first..=last].to_vec(),
    }
}
