//! Dense generalised symmetric eigenproblem $K\varphi = \omega^2 M\varphi$ via
//! $M = LL^\top$, $L^{-1} K L^{-\top} y = \omega^2 y$, $\varphi = L^{-\top} y$.

use super::LinalgError;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par, Side};

/// Eigenvalues (ascending, $\omega^2$ in s⁻²) and mass-normalised eigenvectors (columns).
#[derive(Debug, Clone)]
pub struct Eigen {
    /// $\omega^2$ (s⁻²), ascending.
    pub values: Vec<f64>,
    /// Eigenvectors, one column per value.
    pub vectors: Mat<f64>,
}

/// Solves $K\varphi = \omega^2 M\varphi$ for dense symmetric `k` and positive definite `m`.
///
/// # Errors
/// [`LinalgError::Eigen`] if `m` is not positive definite or the solver fails.
pub fn generalized_eigen(k: &Mat<f64>, m: &Mat<f64>) -> Result<Eigen, LinalgError> {
    let n = k.nrows();
    let llt = m
        .llt(Side::Lower)
        .map_err(|e| LinalgError::Eigen(format!("mass matrix: {e:?}")))?;
    let l = llt.L();
    // A = L^{-1} K L^{-T}: solve L X = K, then L A^T = X^T.
    let mut x = k.clone();
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut a = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
    // Symmetrise against round-off.
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let evd = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| LinalgError::Eigen(format!("{e:?}")))?;
    let values: Vec<f64> = (0..n).map(|i| evd.S()[i]).collect();
    let mut vectors = evd.U().to_owned();
    solve_upper_triangular_in_place(l.transpose(), vectors.as_mut(), Par::Seq);
    Ok(Eigen { values, vectors })
}
