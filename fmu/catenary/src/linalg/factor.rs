//! Sparse factorisation: Cholesky $K = LL^\top$ with a cached symbolic analysis, falling
//! back to LU when the tangent is indefinite (during load stepping, slack droppers).

use super::LinalgError;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, Lu, SymbolicLlt, SymbolicLu};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{MatMut, Side};

/// Symbolic analysis of a pattern, reused for every numeric factorisation.
#[derive(Debug, Clone)]
pub struct SparseFactor {
    llt: SymbolicLlt<usize>,
    lu: Option<SymbolicLu<usize>>,
    pattern: SymbolicSparseColMat<usize>,
}

/// A numeric factorisation.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // one per solve, never stored in bulk
pub enum Factorization {
    /// Positive definite.
    Cholesky(Llt<usize, f64>),
    /// Indefinite.
    Lu(Lu<usize, f64>),
}

impl SparseFactor {
    /// Symbolic analysis (fill-reducing ordering) of `pattern`.
    ///
    /// # Errors
    /// [`LinalgError::Symbolic`] if faer rejects the pattern.
    pub fn try_new(pattern: &SymbolicSparseColMat<usize>) -> Result<Self, LinalgError> {
        let llt = SymbolicLlt::try_new(pattern.as_ref(), Side::Lower)
            .map_err(|e| LinalgError::Symbolic(format!("{e:?}")))?;
        Ok(Self {
            llt,
            lu: None,
            pattern: pattern.clone(),
        })
    }

    /// Factorises `matrix` (same pattern): Cholesky, or LU if it is not positive definite.
    ///
    /// # Errors
    /// [`LinalgError::Singular`] if both fail.
    pub fn factorize(
        &mut self,
        matrix: &SparseColMat<usize, f64>,
    ) -> Result<Factorization, LinalgError> {
        match Llt::try_new_with_symbolic(self.llt.clone(), matrix.as_ref(), Side::Lower) {
            Ok(llt) => Ok(Factorization::Cholesky(llt)),
            Err(_) => self.factorize_general(matrix),
        }
    }

    /// Factorises `matrix` (same pattern, values not necessarily symmetric) by LU with
    /// partial pivoting.
    ///
    /// # Errors
    /// [`LinalgError::Singular`] if the factorisation fails.
    pub fn factorize_general(
        &mut self,
        matrix: &SparseColMat<usize, f64>,
    ) -> Result<Factorization, LinalgError> {
        if self.lu.is_none() {
            self.lu = Some(
                SymbolicLu::try_new(self.pattern.as_ref())
                    .map_err(|e| LinalgError::Symbolic(format!("{e:?}")))?,
            );
        }
        let lu = Lu::try_new_with_symbolic(self.lu.clone().expect("set above"), matrix.as_ref())
            .map_err(|e| LinalgError::Singular(format!("{e:?}")))?;
        Ok(Factorization::Lu(lu))
    }
}

impl Factorization {
    /// Solves $K x = b$ in place (`rhs` holds `ncols` columns of length `nrows`, column major).
    pub fn solve_in_place(&self, rhs: &mut [f64], nrows: usize) {
        let ncols = rhs.len() / nrows;
        let m = MatMut::from_column_major_slice_mut(rhs, nrows, ncols);
        match self {
            Factorization::Cholesky(f) => f.solve_in_place(m),
            Factorization::Lu(f) => f.solve_in_place(m),
        }
    }

    /// Whether the factorised matrix was positive definite.
    pub fn is_positive_definite(&self) -> bool {
        matches!(self, Factorization::Cholesky(_))
    }
}
