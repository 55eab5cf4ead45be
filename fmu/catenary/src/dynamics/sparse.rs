//! Sparse kernels on the system's fixed pattern: symmetric product and a reusable
//! Cholesky factorisation (symbolic once, numeric on demand, no allocation after setup).

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltError;
use faer::sparse::linalg::cholesky::{
    LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

use super::{LinearSolver, StepError};
use crate::linalg::{EnvelopeCholesky, EnvelopeLayout};

/// $y = A x$ for $A$ stored with both triangles on `pattern`.
pub(crate) fn multiply(
    pattern: SymbolicSparseColMatRef<'_, usize>,
    values: &[f64],
    x: &[f64],
    y: &mut [f64],
) {
    y.fill(0.0);
    let col_ptr = pattern.col_ptr();
    let row_idx = pattern.row_idx();
    for (j, xj) in x.iter().enumerate() {
        for k in col_ptr[j]..col_ptr[j + 1] {
            y[row_idx[k]] += values[k] * xj;
        }
    }
}

/// The structurally non-zero entries of a matrix on the pattern, kept apart for fast
/// products (the consistent mass couples only like coordinates: about a third of the
/// stiffness pattern).
pub(crate) struct CompactMatrix {
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    values: Vec<f64>,
}

impl CompactMatrix {
    /// The entries of `values` on `pattern` that are not exactly zero.
    pub(crate) fn from_pattern(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        values: &[f64],
    ) -> Self {
        let col_ptr_in = pattern.col_ptr();
        let row_idx_in = pattern.row_idx();
        let mut col_ptr = Vec::with_capacity(col_ptr_in.len());
        let mut row_idx = Vec::new();
        let mut kept = Vec::new();
        col_ptr.push(0);
        for j in 0..pattern.ncols() {
            for k in col_ptr_in[j]..col_ptr_in[j + 1] {
                if values[k] != 0.0 {
                    row_idx.push(row_idx_in[k]);
                    kept.push(values[k]);
                }
            }
            col_ptr.push(row_idx.len());
        }
        Self {
            col_ptr,
            row_idx,
            values: kept,
        }
    }

    /// $y = A x$.
    pub(crate) fn multiply(&self, x: &[f64], y: &mut [f64]) {
        y.fill(0.0);
        for (j, xj) in x.iter().enumerate() {
            let range = self.col_ptr[j]..self.col_ptr[j + 1];
            for (i, a) in self.row_idx[range.clone()].iter().zip(&self.values[range]) {
                y[*i] += a * xj;
            }
        }
    }
}

/// $Ma$ and $Cv$ of the residual: $C$ on the envelope of an RCM ordering (dense row slices,
/// [`EnvelopeLayout::multiply`]), $M$ as its strictly lower non-zeros by column with 32-bit
/// rows plus the diagonal (the consistent mass couples only like directions: a third of the
/// pattern), so each product streams about the least memory it can.
pub(crate) struct ResidualProducts {
    layout: EnvelopeLayout,
    damping: Vec<f64>,
    mass: SymmetricLower,
    scratch: [Vec<f64>; 2],
}

/// A symmetric matrix as its diagonal and strictly lower non-zeros by column.
pub(crate) struct SymmetricLower {
    diagonal: Vec<f64>,
    col_start: Vec<u32>,
    row: Vec<u32>,
    value: Vec<f64>,
}

impl SymmetricLower {
    pub(crate) fn new(pattern: SymbolicSparseColMatRef<'_, usize>, values: &[f64]) -> Self {
        let n = pattern.ncols();
        let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
        let mut out = Self {
            diagonal: vec![0.0; n],
            col_start: Vec::with_capacity(n + 1),
            row: Vec::new(),
            value: Vec::new(),
        };
        out.col_start.push(0);
        for j in 0..n {
            for k in col_ptr[j]..col_ptr[j + 1] {
                let i = row_idx[k];
                if i == j {
                    out.diagonal[j] += values[k];
                } else if i > j && values[k] != 0.0 {
                    out.row
                        .push(u32::try_from(i).expect("fewer than 2^32 unknowns"));
                    out.value.push(values[k]);
                }
            }
            out.col_start
                .push(u32::try_from(out.row.len()).expect("fewer than 2^32 entries"));
        }
        out
    }

    /// $y = A x$.
    pub(crate) fn multiply(&self, x: &[f64], y: &mut [f64]) {
        for ((y, d), x) in y.iter_mut().zip(&self.diagonal).zip(x) {
            *y = d * x;
        }
        for j in 0..x.len() {
            let range = self.col_start[j] as usize..self.col_start[j + 1] as usize;
            let xj = x[j];
            let mut sum = 0.0;
            for (&i, &a) in self.row[range.clone()].iter().zip(&self.value[range]) {
                let i = i as usize;
                y[i] += a * xj;
                sum += a * x[i];
            }
            y[j] += sum;
        }
    }
}

impl ResidualProducts {
    /// The copies of `mass` and `damping` (values on `pattern`).
    pub(crate) fn new(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        mass: &[f64],
        damping: &[f64],
    ) -> Self {
        let layout = EnvelopeLayout::new(pattern);
        let mut c = vec![0.0; layout.len()];
        layout.gather(damping, &mut c);
        let n = layout.dim();
        Self {
            layout,
            damping: c,
            mass: SymmetricLower::new(pattern, mass),
            scratch: std::array::from_fn(|_| vec![0.0; n]),
        }
    }

    /// `mass_times_a` = $M a$.
    pub(crate) fn multiply_mass(&self, a: &[f64], mass_times_a: &mut [f64]) {
        self.mass.multiply(a, mass_times_a);
    }

    /// `damping_times_v` = $C v$.
    pub(crate) fn multiply_damping(&mut self, v: &[f64], damping_times_v: &mut [f64]) {
        let [wv, zv] = &mut self.scratch;
        self.layout.permute(v, wv);
        self.layout.multiply(&self.damping, wv, zv);
        self.layout.unpermute(zv, damping_times_v);
    }

    /// `mass_times_a` = $M a$, `damping_times_v` = $C v$.
    #[cfg(test)]
    pub(crate) fn multiply(
        &mut self,
        a: &[f64],
        v: &[f64],
        mass_times_a: &mut [f64],
        damping_times_v: &mut [f64],
    ) {
        self.mass.multiply(a, mass_times_a);
        let [wv, zv] = &mut self.scratch;
        self.layout.permute(v, wv);
        self.layout.multiply(&self.damping, wv, zv);
        self.layout.unpermute(zv, damping_times_v);
    }
}

/// Copies and checks a system pattern: square $n\times n$, sorted, diagonal present,
/// structurally symmetric.
pub(crate) fn checked_pattern(
    pattern: SymbolicSparseColMatRef<'_, usize>,
    n: usize,
) -> Result<SymbolicSparseColMat<usize>, StepError> {
    if pattern.nrows() != n || pattern.ncols() != n {
        return Err(StepError::Size(format!(
            "pattern is {}x{}, system has {n} unknowns",
            pattern.nrows(),
            pattern.ncols()
        )));
    }
    let col_ptr = pattern.col_ptr();
    if let Some(col_nnz) = pattern.col_nnz()
        && col_nnz
            .iter()
            .enumerate()
            .any(|(j, nnz)| col_ptr[j] + nnz != col_ptr[j + 1])
    {
        return Err(StepError::Size("pattern must be compact (no gaps)".into()));
    }
    let row_idx = &pattern.row_idx()[..col_ptr[n]];
    let column = |j: usize| &row_idx[col_ptr[j]..col_ptr[j + 1]];
    for j in 0..n {
        let rows = column(j);
        if rows.windows(2).any(|w| w[0] >= w[1]) {
            return Err(StepError::Size(format!(
                "rows of column {j} are not sorted"
            )));
        }
        if rows.binary_search(&j).is_err() {
            return Err(StepError::Size(format!("diagonal entry {j} is missing")));
        }
        if let Some(&i) = rows.iter().find(|&&i| column(i).binary_search(&j).is_err()) {
            return Err(StepError::Size(format!(
                "pattern is not symmetric: ({i}, {j}) present, ({j}, {i}) missing"
            )));
        }
    }
    Ok(SymbolicSparseColMat::new_checked(
        n,
        n,
        col_ptr.to_vec(),
        None,
        row_idx.to_vec(),
    ))
}

/// $LL^\top$ of a matrix on a fixed pattern: the envelope kernel on an RCM ordering
/// ([`EnvelopeCholesky`], default) or faer's sparse Cholesky with AMD ordering.
pub(crate) enum SparseLlt {
    Envelope(EnvelopeCholesky),
    Faer(FaerLlt),
}

impl SparseLlt {
    /// Ordering, symbolic analysis and workspace for `solver`.
    pub(crate) fn try_new(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        solver: LinearSolver,
    ) -> Result<Self, StepError> {
        Ok(match solver {
            LinearSolver::Envelope => Self::Envelope(EnvelopeCholesky::new(pattern)),
            LinearSolver::FaerSparse => Self::Faer(FaerLlt::try_new(pattern)?),
        })
    }

    /// Numeric factorisation of `values` on the analysed pattern.
    pub(crate) fn factorize(
        &mut self,
        pattern: SymbolicSparseColMatRef<'_, usize>,
        values: &[f64],
        matrix: &'static str,
        t: f64,
    ) -> Result<(), StepError> {
        match self {
            Self::Envelope(llt) => {
                llt.factorize(values)
                    .map_err(|e| StepError::NotPositiveDefinite {
                        matrix,
                        index: e.index,
                        t,
                    })
            }
            Self::Faer(llt) => llt.factorize(pattern, values, matrix, t),
        }
    }

    /// Solves $A x = b$ in place (`rhs` holds $b$ on entry, $x$ on exit).
    pub(crate) fn solve_in_place(&mut self, rhs: &mut [f64]) {
        match self {
            Self::Envelope(llt) => llt.solve_in_place(rhs),
            Self::Faer(llt) => llt.solve_in_place(rhs),
        }
    }
}

/// faer's sparse $LL^\top$ of a matrix on a fixed pattern.
pub(crate) struct FaerLlt {
    symbolic: SymbolicCholesky<usize>,
    factor: Vec<f64>,
    workspace: MemBuffer,
}

impl FaerLlt {
    /// Symbolic analysis (AMD ordering) and workspace for factorising and solving.
    pub(crate) fn try_new(pattern: SymbolicSparseColMatRef<'_, usize>) -> Result<Self, StepError> {
        let symbolic = factorize_symbolic_cholesky(
            pattern,
            Side::Lower,
            SymmetricOrdering::Amd,
            Default::default(),
        )
        .map_err(|e| StepError::Setup(format!("{e:?}")))?;
        let request = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let workspace =
            MemBuffer::try_new(request).map_err(|e| StepError::Setup(format!("{e:?}")))?;
        Ok(Self {
            factor: vec![0.0; symbolic.len_val()],
            symbolic,
            workspace,
        })
    }

    /// Numeric factorisation of `values` on the analysed pattern.
    pub(crate) fn factorize(
        &mut self,
        pattern: SymbolicSparseColMatRef<'_, usize>,
        values: &[f64],
        matrix: &'static str,
        t: f64,
    ) -> Result<(), StepError> {
        let a = SparseColMatRef::new(pattern, values);
        self.symbolic
            .factorize_numeric_llt::<f64>(
                &mut self.factor,
                a,
                Side::Lower,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut self.workspace),
                Default::default(),
            )
            .map(|_| ())
            .map_err(
                |LltError::NonPositivePivot { index }| StepError::NotPositiveDefinite {
                    matrix,
                    index,
                    t,
                },
            )
    }

    /// Solves $A x = b$ in place (`rhs` holds $b$ on entry, $x$ on exit).
    pub(crate) fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = rhs.len();
        LltRef::new(&self.symbolic, &self.factor).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.workspace),
        );
    }
}

#[cfg(test)]
mod products_tests {
    use super::*;

    #[test]
    fn residual_products_match_the_pattern_products() {
        // Path graph with a symmetric tridiagonal pattern, some zero entries in the mass.
        let n: usize = 50;
        let mut col_ptr = vec![0];
        let mut rows = Vec::new();
        for j in 0..n {
            for i in j.saturating_sub(1)..(j + 2).min(n) {
                rows.push(i);
            }
            col_ptr.push(rows.len());
        }
        let pattern = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, rows);
        let p = pattern.as_ref();
        let entry = |i: usize, j: usize| (i.min(j) * 13 + i.max(j) * 7) % 5;
        let (mut mass, mut damping) = (Vec::new(), Vec::new());
        for j in 0..n {
            for &i in &p.row_idx()[p.col_ptr()[j]..p.col_ptr()[j + 1]] {
                mass.push(if i == j {
                    4.0
                } else {
                    entry(i, j) as f64 * 0.5
                });
                damping.push(if i == j {
                    3.0
                } else {
                    -(entry(i, j) as f64) * 0.1
                });
            }
        }
        let a: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let v: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).cos()).collect();
        let (mut ma, mut cv) = (vec![0.0; n], vec![0.0; n]);
        ResidualProducts::new(p, &mass, &damping).multiply(&a, &v, &mut ma, &mut cv);
        let (mut ma_ref, mut cv_ref) = (vec![0.0; n], vec![0.0; n]);
        multiply(p, &mass, &a, &mut ma_ref);
        multiply(p, &damping, &v, &mut cv_ref);
        for i in 0..n {
            assert!((ma[i] - ma_ref[i]).abs() < 1e-13, "Ma[{i}]");
            assert!((cv[i] - cv_ref[i]).abs() < 1e-13, "Cv[{i}]");
        }
    }
}
