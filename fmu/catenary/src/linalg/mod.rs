//! Linear algebra of the global system: sparse symmetric factorisation with the symbolic
//! analysis done once ([`SparseFactor`]), and the dense generalised symmetric eigenproblem
//! ([`generalized_eigen`]) for eigenfrequencies, its sparse counterpart for the lowest modes
//! of long lines ([`subspace_iteration`]), and the envelope Cholesky of the dynamics
//! ([`EnvelopeCholesky`], reverse Cuthill–McKee ordering).

mod eigen;
mod envelope;
mod factor;
mod subspace;

pub use eigen::{Eigen, generalized_eigen};
pub use envelope::{EnvelopeCholesky, EnvelopeLayout, NotPositiveDefinite};
pub use factor::{Factorization, SparseFactor};
pub use subspace::subspace_iteration;

/// A linear-algebra step failed.
#[derive(Debug, thiserror::Error)]
pub enum LinalgError {
    /// Symbolic analysis failed.
    #[error("symbolic factorisation failed: {0}")]
    Symbolic(String),
    /// The matrix is singular (also tried as an indefinite LU).
    #[error("the tangent stiffness is singular ({0})")]
    Singular(String),
    /// The mass matrix is not positive definite or the eigensolver failed.
    #[error("eigenvalue problem failed: {0}")]
    Eigen(String),
}
