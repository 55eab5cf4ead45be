//! Two-node bar (truss) for steady arms: 6 coordinates $[r_A, r_B]$.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use super::{ElementError, validate_length};

/// 6-vector of truss coordinates or forces $[r_A, r_B]$.
pub type Vector6 = SVector<f64, 6>;
/// 6×6 truss matrix.
pub type Matrix6 = SMatrix<f64, 6, 6>;

/// Straight bar with $N = EA(L/l_0 - 1)$, $L = \|r_B - r_A\|$ (engineering strain, as the ANCF
/// elements), consistent mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truss {
    /// Axial stiffness $EA$ (N, > 0); a steady arm of stiffness $k$ has $EA = k\,l_0$.
    pub ea: f64,
    /// Mass per unit unstrained length (kg/m, ≥ 0).
    pub rho_a: f64,
    /// Unstrained length (m, > 0).
    pub l0: f64,
}

impl Truss {
    /// A bar of axial stiffness `ea`, mass per length `rho_a`, unstrained length `l0`.
    ///
    /// # Errors
    /// [`ElementError`] for a non-positive `ea` or `l0`, or a negative `rho_a`.
    pub fn try_new(ea: f64, rho_a: f64, l0: f64) -> Result<Self, ElementError> {
        super::Section { ea, ei: 0.0, rho_a }.validate()?;
        validate_length(l0)?;
        Ok(Self { ea, rho_a, l0 })
    }

    fn geometry(&self, e: &Vector6) -> (f64, Vector3<f64>) {
        let d: Vector3<f64> = e.fixed_rows::<3>(3) - e.fixed_rows::<3>(0);
        let length = d.norm();
        (length, d / length)
    }

    /// Consistent mass matrix $\rho A l_0/6\,[[2I, I],[I, 2I]]$.
    pub fn mass_matrix(&self) -> Matrix6 {
        let c = self.rho_a * self.l0 / 6.0;
        let mut m = Matrix6::zeros();
        for d in 0..3 {
            m[(d, d)] = 2.0 * c;
            m[(d + 3, d + 3)] = 2.0 * c;
            m[(d, d + 3)] = c;
            m[(d + 3, d)] = c;
        }
        m
    }

    /// Gravity load (N), half the weight on each node, along −z for `g` > 0.
    pub fn gravity_force(&self, g: f64) -> Vector6 {
        let half = -0.5 * self.rho_a * self.l0 * g;
        Vector6::new(0.0, 0.0, half, 0.0, 0.0, half)
    }

    /// Axial force $N = EA(L/l_0 - 1)$ (N, tension positive).
    pub fn axial_force(&self, e: &Vector6) -> f64 {
        let (length, _) = self.geometry(e);
        self.ea * (length / self.l0 - 1.0)
    }

    /// Strain energy $\tfrac12 EA l_0 \varepsilon^2$ (J).
    pub fn strain_energy(&self, e: &Vector6) -> f64 {
        let (length, _) = self.geometry(e);
        let strain = length / self.l0 - 1.0;
        0.5 * self.ea * self.l0 * strain * strain
    }

    /// Internal force $N[-n; n]$, $n$ the unit vector from A to B.
    pub fn internal_force(&self, e: &Vector6) -> Vector6 {
        let (length, n) = self.geometry(e);
        let f = self.ea * (length / self.l0 - 1.0) * n;
        let mut q = Vector6::zeros();
        q.fixed_rows_mut::<3>(0).copy_from(&(-f));
        q.fixed_rows_mut::<3>(3).copy_from(&f);
        q
    }

    /// Internal force and tangent $[[k, -k], [-k, k]]$,
    /// $k = (EA/l_0)\,nn^\top + (N/L)(I - nn^\top)$.
    pub fn internal_force_and_tangent(&self, e: &Vector6) -> (Vector6, Matrix6) {
        let (length, n) = self.geometry(e);
        let axial = self.ea * (length / self.l0 - 1.0);
        let nn = n * n.transpose();
        let k: Matrix3<f64> =
            (self.ea / self.l0) * nn + (axial / length) * (Matrix3::identity() - nn);
        let mut t = Matrix6::zeros();
        t.fixed_view_mut::<3, 3>(0, 0).copy_from(&k);
        t.fixed_view_mut::<3, 3>(3, 3).copy_from(&k);
        t.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-k));
        t.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-k));
        (self.internal_force(e), t)
    }

    /// $\partial Q/\partial l_0 = -EA\,L/l_0^2\,[-n; n]$.
    pub fn d_internal_force_d_l0(&self, e: &Vector6) -> Vector6 {
        let (length, n) = self.geometry(e);
        let f = -self.ea * length / (self.l0 * self.l0) * n;
        let mut q = Vector6::zeros();
        q.fixed_rows_mut::<3>(0).copy_from(&(-f));
        q.fixed_rows_mut::<3>(3).copy_from(&f);
        q
    }
}
