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
pub(super) const NEGLIGIBLE: f64 = 1e-18;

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
    /// The tick at which the current set began ([`Self::begin_set`]): a column used since
    /// is never evicted, so a set larger than [`CAPACITY`] grows the cache instead.
    set_start: u64,
    solves: usize,
}

impl ColumnCache {
    pub(crate) fn new() -> Self {
        Self {
            columns: HashMap::new(),
            tick: 0,
            set_start: 0,
            solves: 0,
        }
    }

    /// Envelope solves done so far (one per column computed).
    pub(crate) fn solves(&self) -> usize {
        self.solves
    }

    /// Starts a new set of columns: those [`Self::ensure`]d from now on stay cached together.
    pub(crate) fn begin_set(&mut self) {
        self.set_start = self.tick + 1;
    }

    /// Makes sure column `dof` (original numbering) is cached, evicting the least recently
    /// used column outside the current set when the cache is full.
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
                .filter(|(_, (_, used))| *used < self.set_start)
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

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    #[test]
    fn a_set_larger_than_the_cache_keeps_every_column_of_the_set() {
        // A tridiagonal positive definite matrix with more unknowns than the cache holds.
        let n = CAPACITY + 100;
        let mut triplets = Vec::new();
        for i in 0..n {
            triplets.push(Triplet::new(i, i, 4.0));
            if i > 0 {
                triplets.push(Triplet::new(i, i - 1, -1.0));
                triplets.push(Triplet::new(i - 1, i, -1.0));
            }
        }
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets).unwrap();
        let mut llt = EnvelopeCholesky::new(a.symbolic());
        llt.factorize(a.val()).unwrap();
        let mut position = vec![0; n];
        for (new, &old) in llt.layout().order().iter().enumerate() {
            position[old] = new;
        }
        let mut cache = ColumnCache::new();
        // An earlier set fills the cache; the next, larger than the cache, must keep all its
        // columns (the old ones go first) and each column must be the solve of its unit
        // vector.
        cache.begin_set();
        for dof in 0..CAPACITY {
            cache.ensure(dof, &mut llt, &position);
        }
        cache.begin_set();
        let set: Vec<usize> = (50..n).collect();
        for &dof in &set {
            cache.ensure(dof, &mut llt, &position);
        }
        for &dof in &set {
            let mut unit = vec![0.0; n];
            unit[dof] = 1.0;
            llt.solve_in_place(&mut unit);
            let column = cache.get(dof);
            for (old, x) in unit.iter().enumerate() {
                assert!(
                    (column.at(position[old]) - x).abs() <= 1e-14,
                    "column {dof}"
                );
            }
        }
        // The first set's columns outside the second were the ones evicted.
        assert!(cache.columns.len() >= set.len());
    }
}
