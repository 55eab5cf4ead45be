//! Linearisation about the static equilibrium and the equivalent lumped parameters.
//!
//! The entry point is [`Linearisation::try_at`]. At rest, with the contact force held, the
//! equations of `equations` linearise to $M\ddot q + C\dot q + K q = 0$ in $q = (\alpha, z_h)$:
//!
//! $$M = \begin{pmatrix} h_1 & 0\\ 0 & m_h\end{pmatrix},\quad
//!   K = \begin{pmatrix} G' + k_u + k_h\Delta^2 - f_s\Delta' & -k_h\Delta\\ -k_h\Delta & k_h\end{pmatrix},\quad
//!   C = \begin{pmatrix} c_J + c_h\Delta^2 & -c_h\Delta\\ -c_h\Delta & c_h\end{pmatrix}.$$
//!
//! With $z_E = \Delta\,\alpha$ this is exactly a two-mass chain: the head $m_h$ on $k_h, c_h$
//! over a frame mass $h_1/\Delta^2$ on a ground spring $(G' + k_u - f_s\Delta')/\Delta^2$ and damper
//! $c_J/\Delta^2$; [`LumpedEquivalent`] reports those numbers.

use nalgebra::{Complex, Matrix2, Matrix4};

use crate::equations::{FrameTerms, PantographState, Preload, suspension_force};
use crate::kinematics::ClosureError;
use crate::parameters::PantographParameters;

/// Mass, damping and stiffness matrices of the linearised equations in (α, z_h).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearisation {
    /// Mass matrix (kg m², kg).
    pub mass: Matrix2<f64>,
    /// Damping matrix.
    pub damping: Matrix2<f64>,
    /// Stiffness matrix.
    pub stiffness: Matrix2<f64>,
    /// The coefficients at the linearisation point.
    pub terms: FrameTerms,
}

/// The linearised pantograph as a two-mass chain (head over frame over roof), SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LumpedEquivalent {
    /// Head mass (kg).
    pub head_mass: f64,
    /// Head suspension stiffness (N/m).
    pub head_stiffness: f64,
    /// Head suspension damping (N s/m).
    pub head_damping: f64,
    /// Frame mass at the head joint, $h_1/\Delta^2$ (kg).
    pub frame_mass: f64,
    /// Frame stiffness to the roof, $(G' + k_u - f_s\Delta')/\Delta^2$ (N/m); minus the slope of the
    /// static force over height.
    pub frame_stiffness: f64,
    /// Frame damping to the roof, $c_J/\Delta^2$ (N s/m).
    pub frame_damping: f64,
    /// $\Delta = \partial z_E/\partial\alpha$ at the working height (m/rad).
    pub head_lever: f64,
}

impl Linearisation {
    /// Linearises about a state at rest.
    ///
    /// # Errors
    /// [`ClosureError`] when the frame cannot be assembled at the state's α.
    pub fn try_at(
        p: &PantographParameters,
        preload: &Preload,
        state: &PantographState,
    ) -> Result<Self, ClosureError> {
        let t = FrameTerms::try_at(p, state.alpha)?;
        let f_s = suspension_force(p, preload, &t, state);
        let (kh, ch, lever) = (p.head_stiffness, p.head_damping, t.head_lever);
        let stiffness = Matrix2::new(
            t.gravity_moment_slope + kh * lever * lever - f_s * t.head_lever_slope
                + preload.uplift_moment_stiffness,
            -kh * lever,
            -kh * lever,
            kh,
        );
        let damping = Matrix2::new(
            t.joint_damping + ch * lever * lever,
            -ch * lever,
            -ch * lever,
            ch,
        );
        let mass = Matrix2::new(t.inertia, 0.0, 0.0, p.head_mass);
        Ok(Self {
            mass,
            damping,
            stiffness,
            terms: t,
        })
    }

    /// Undamped natural frequencies (Hz), ascending: roots of $\det(K - \omega^2 M) = 0$.
    pub fn natural_frequencies(&self) -> [f64; 2] {
        // M is diagonal: the eigenvalues of M^{-1/2} K M^{-1/2} (symmetric 2x2), closed form
        let (m1, m2) = (self.mass[(0, 0)], self.mass[(1, 1)]);
        let a = self.stiffness[(0, 0)] / m1;
        let b = self.stiffness[(0, 1)] / (m1 * m2).sqrt();
        let d = self.stiffness[(1, 1)] / m2;
        let mean = 0.5 * (a + d);
        let radius = (0.25 * (a - d) * (a - d) + b * b).sqrt();
        let to_hz = |omega2: f64| omega2.max(0.0).sqrt() / std::f64::consts::TAU;
        [to_hz(mean - radius), to_hz(mean + radius)]
    }

    /// First-order state matrix $A$ of $\dot x = A x$, $x = (\alpha, z_h, \dot\alpha, \dot z_h)$.
    pub fn state_matrix(&self) -> Matrix4<f64> {
        let m_inv = Matrix2::new(1.0 / self.mass[(0, 0)], 0.0, 0.0, 1.0 / self.mass[(1, 1)]);
        let k = -(m_inv * self.stiffness);
        let c = -(m_inv * self.damping);
        let mut a = Matrix4::zeros();
        a[(0, 2)] = 1.0;
        a[(1, 3)] = 1.0;
        a.fixed_view_mut::<2, 2>(2, 0).copy_from(&k);
        a.fixed_view_mut::<2, 2>(2, 2).copy_from(&c);
        a
    }

    /// Eigenvalues of [`Self::state_matrix`] (rad/s), sorted by imaginary part, then real part.
    pub fn state_eigenvalues(&self) -> Vec<Complex<f64>> {
        sorted_eigenvalues(&self.state_matrix())
    }

    /// The equivalent two-mass chain at this point.
    pub fn lumped_equivalent(&self, p: &PantographParameters) -> LumpedEquivalent {
        let lever = self.terms.head_lever;
        let lever2 = lever * lever;
        LumpedEquivalent {
            head_mass: p.head_mass,
            head_stiffness: p.head_stiffness,
            head_damping: p.head_damping,
            frame_mass: self.terms.inertia / lever2,
            frame_stiffness: (self.stiffness[(0, 0)] - p.head_stiffness * lever2) / lever2,
            frame_damping: self.terms.joint_damping / lever2,
            head_lever: lever,
        }
    }
}

/// Eigenvalues of a real 4×4 matrix sorted by imaginary part, then real part.
pub fn sorted_eigenvalues(a: &Matrix4<f64>) -> Vec<Complex<f64>> {
    let mut values: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    values.sort_by(|x, y| x.im.total_cmp(&y.im).then(x.re.total_cmp(&y.re)));
    values
}
