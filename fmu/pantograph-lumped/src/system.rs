//! The linear equations of motion as matrices: mass, stiffness, damping and the first-order
//! state-space form used by the integrator.
//!
//! With z = (z1, z2, z3) the displacements from the static position (up positive),
//! $M \ddot z + C \dot z + K z = e_3\,(F_s - F_c)$, where $F_c$ is the contact force (positive
//! pushing the head down) and $F_s = F_0 + c_a v^2$ the static force. The uplift $F_s$ acts on
//! m1; at rest k2 and k3 carry it as a preload and the roof spring k1 is unstrained at z1 = 0, so
//! $F_c = F_s$ holds the chain at rest at z = 0 and the preloads cancel from the deviation form.
//! Gravity is not modelled separately: it would only change the preloads. Away from z1 = 0 the
//! roof spring adds $-k_1 z_1$, so the mean contact force of a run is $F_s - k_1 ar z_1$.
//! State $x = (z, \dot z)$, input $u = F_c - F_s$: $\dot x = A x + b u$.

use nalgebra::{Matrix3, SMatrix, SVector, SymmetricEigen, Vector3};

use crate::parameters::PantographParameters;

/// State-space matrix (6 × 6).
pub type StateMatrix = SMatrix<f64, 6, 6>;
/// State or input vector (6).
pub type StateVector = SVector<f64, 6>;

/// Diagonal mass matrix.
pub fn mass_matrix(p: &PantographParameters) -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::from(p.masses))
}

/// Chain matrix of three elements in series from the ground: used for K (with k) and C (with c).
fn chain_matrix(e: [f64; 3]) -> Matrix3<f64> {
    Matrix3::new(
        e[0] + e[1],
        -e[1],
        0.0,
        -e[1],
        e[1] + e[2],
        -e[2],
        0.0,
        -e[2],
        e[2],
    )
}

/// Stiffness matrix.
pub fn stiffness_matrix(p: &PantographParameters) -> Matrix3<f64> {
    chain_matrix(p.stiffnesses)
}

/// Damping matrix.
pub fn damping_matrix(p: &PantographParameters) -> Matrix3<f64> {
    chain_matrix(p.dampings)
}

/// $A = \begin{pmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{pmatrix}$ and
/// $b = (0, 0, 0, 0, 0, -1/m_3)$ for the input $u = F_c - F_s$.
pub fn state_space(p: &PantographParameters) -> (StateMatrix, StateVector) {
    let k = stiffness_matrix(p);
    let c = damping_matrix(p);
    let mut a = StateMatrix::zeros();
    for i in 0..3 {
        a[(i, i + 3)] = 1.0;
        for j in 0..3 {
            a[(i + 3, j)] = -k[(i, j)] / p.masses[i];
            a[(i + 3, j + 3)] = -c[(i, j)] / p.masses[i];
        }
    }
    let mut b = StateVector::zeros();
    b[5] = -1.0 / p.masses[2];
    (a, b)
}

/// Undamped natural frequencies in Hz, ascending: $\det(K - \omega^2 M) = 0$, solved as the
/// symmetric eigenproblem of $M^{-1/2} K M^{-1/2}$.
pub fn natural_frequencies(p: &PantographParameters) -> [f64; 3] {
    let scale = Vector3::from(p.masses).map(|m| 1.0 / m.sqrt());
    let k = stiffness_matrix(p);
    let symmetric = Matrix3::from_fn(|i, j| scale[i] * k[(i, j)] * scale[j]);
    let mut frequencies = SymmetricEigen::new(symmetric)
        .eigenvalues
        .map(|lambda| lambda.max(0.0).sqrt() / (2.0 * std::f64::consts::PI));
    frequencies.as_mut_slice().sort_by(|a, b| a.total_cmp(b));
    [frequencies[0], frequencies[1], frequencies[2]]
}
