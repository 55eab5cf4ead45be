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

/// $Ma$ and $Cv$ of the residual in one pass over the envelope of an RCM ordering (dense
/// row slices instead of indexed entries; [`EnvelopeLayout::multiply_pair`]).
pub(crate) struct ResidualProducts {
    layout: EnvelopeLayout,
    mass: Vec<f64>,
    damping: Vec<f64>,
    scratch: [Vec<f64>; 4],
}

impl ResidualProducts {
    /// The envelope copies of `mass` and `damping` (values on `pattern`).
    pub(crate) fn new(
        pattern: SymbolicSparseColMatRef<'_, usize>,
        mass: &[f64],
        damping: &[f64],
    ) -> Self {
        let layout = EnvelopeLayout::new(pattern);
        let (mut m, mut c) = (vec![0.0; layout.len()], vec![0.0; layout.len()]);
        layout.gather(mass, &mut m);
        layout.gather(damping, &mut c);
        let n = layout.dim();
        Self {
            layout,
            mass: m,
            damping: c,
            scratch: std::array::from_fn(|_| vec![0.0; n]),
        }
    }

    /// `mass_times_a` = $M a$, `damping_times_v` = $C v$.
    pub(crate) fn multiply(
        &mut self,
        a: &[f64],
        v: &[f64],
        mass_times_a: &mut [f64],
        damping_times_v: &mut [f64],
    ) {
        let [wa, wv, za, zv] = &mut self.scratch;
        self.layout.permute(a, wa);
        self.layout.permute(v, wv);
        self.layout
            .multiply_pair((&self.mass, wa, za), (&self.damping, wv, zv));
        self.layout.unpermute(za, mass_times_a);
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
