//! Exact zero-order-hold discretisation of $\dot x = A x + b u$ over a step h.
//!
//! $x(t+h) = \Phi x(t) + \Gamma u$ with $\Phi = e^{Ah}$ and $\Gamma = \int_0^h e^{As}\,ds\; b$,
//! both read from one matrix exponential of the augmented 7 × 7 matrix
//! $\begin{pmatrix} A & b \\ 0 & 0 \end{pmatrix} h$ (Padé approximant with scaling and squaring,
//! nalgebra `Matrix::exp`). For an input held over the step this is exact up to rounding, so
//! results do not depend on the communication step.

use nalgebra::SMatrix;

use crate::system::{StateMatrix, StateVector};

/// $\Phi$ and $\Gamma$ for one step size.
#[derive(Debug, Clone, PartialEq)]
pub struct Propagator {
    /// The step size h in s these matrices are for.
    pub step: f64,
    /// $\Phi = e^{Ah}$.
    pub transition: StateMatrix,
    /// $\Gamma$ (response to a unit held input).
    pub input: StateVector,
}

impl Propagator {
    /// Discretise `(a, b)` for the step `step` (> 0, finite).
    pub fn new(a: &StateMatrix, b: &StateVector, step: f64) -> Self {
        let mut augmented = SMatrix::<f64, 7, 7>::zeros();
        augmented
            .fixed_view_mut::<6, 6>(0, 0)
            .copy_from(&(a * step));
        augmented
            .fixed_view_mut::<6, 1>(0, 6)
            .copy_from(&(b * step));
        let exponential = augmented.exp();
        Propagator {
            step,
            transition: exponential.fixed_view::<6, 6>(0, 0).into_owned(),
            input: exponential.fixed_view::<6, 1>(0, 6).into_owned(),
        }
    }

    /// Advance `state` by one step with the held input `u`.
    pub fn apply(&self, state: &StateVector, u: f64) -> StateVector {
        self.transition * state + self.input * u
    }
}
