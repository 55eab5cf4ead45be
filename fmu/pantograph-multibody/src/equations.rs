//! Lagrange equations of motion of the frame (α) and the head ($z_h$).
//!
//! The entry point is [`accelerations`]. With the kinetic energy
//! $T = \tfrac12 h_1(\alpha)\dot\alpha^2 + \tfrac12 m_h \dot z_h^2$,
//! $h_1 = \sum_i \big(m_i |\partial r_i/\partial\alpha|^2 + J_i \theta_i'^2\big)
//!       + m_h (\partial x_E/\partial\alpha)^2$,
//! the potential $V = g\sum_i m_i z_i + m_h g z_h + \tfrac12 k_h (z_h - z_E - h_0)^2 - M_0\alpha +
//! \tfrac12 k_u(\alpha-\alpha_w)^2$ (uplift device: moment $M_0 - k_u(\alpha - \alpha_w)$),
//! the dissipation $R = \tfrac12 c_J(\alpha)\dot\alpha^2 + \tfrac12 c_h(\dot z_h - \Delta\dot\alpha)^2$
//! with $c_J = C_A + C_B q_1^2 + C_C (1+q_2)^2 + C_D (q_1+q_2)^2$, and the external forces on
//! the head (contact $f_c$ down, aerodynamic $F_a$ up), Lagrange's equations are
//!
//! $$h_1\ddot\alpha + \tfrac12 h_1'\dot\alpha^2 + c_J\dot\alpha + G(\alpha) - f_s\Delta - M_0 + k_u(\alpha-\alpha_w) = 0,$$
//! $$m_h\ddot z_h + m_h g + f_s + f_c - F_a = 0,$$
//!
//! where $G = g\sum_i m_i\,\partial z_i/\partial\alpha$, $\Delta = \partial z_E/\partial\alpha$ and
//! $f_s = k_h(z_h - z_E - h_0) + c_h(\dot z_h - \Delta\dot\alpha)$ is the suspension force
//! (tension positive). Bodies $i$: lower arm, lower link, upper arm.

use serde::{Deserialize, Serialize};

use crate::jet::Jet;
use crate::kinematics::{ClosureError, FrameKinematics, PlanePoint};
use crate::parameters::PantographParameters;

/// The generalised coordinates and velocities.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PantographState {
    /// Rising angle α (rad).
    pub alpha: f64,
    /// Head height $z_h$ above joint A (m).
    pub head_height: f64,
    /// $\dot\alpha$ (rad/s).
    pub alpha_rate: f64,
    /// $\dot z_h$ (m/s).
    pub head_rate: f64,
}

impl PantographState {
    /// As an array (α, z_h, α̇, ż_h) for the integrator.
    pub fn to_array(self) -> [f64; 4] {
        [
            self.alpha,
            self.head_height,
            self.alpha_rate,
            self.head_rate,
        ]
    }

    /// From an array (α, z_h, α̇, ż_h).
    pub fn from_array(x: [f64; 4]) -> Self {
        Self {
            alpha: x[0],
            head_height: x[1],
            alpha_rate: x[2],
            head_rate: x[3],
        }
    }
}

/// Constants fixed at initialisation by the static set-up (see `statics`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Preload {
    /// Static uplift moment $M_0$ at joint A at the working angle (N m).
    pub uplift_moment: f64,
    /// Slope of the uplift moment $k_u$ (N m/rad): $M(\alpha) = M_0 - k_u(\alpha - \alpha_w)$.
    pub uplift_moment_stiffness: f64,
    /// The working angle $\alpha_w$ (rad).
    pub working_angle: f64,
    /// Head suspension offset $h_0$ at which the spring is unstrained (m): $f_s = 0$ when
    /// $z_h - z_E = h_0$.
    pub spring_offset: f64,
}

impl Preload {
    /// Uplift moment at rising angle `alpha` (N m).
    pub fn uplift_moment_at(&self, alpha: f64) -> f64 {
        self.uplift_moment - self.uplift_moment_stiffness * (alpha - self.working_angle)
    }
}

/// The α-dependent coefficients of the equations at one rising angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameTerms {
    /// Generalised inertia $h_1$ (kg m²).
    pub inertia: f64,
    /// $h_1' = \mathrm d h_1/\mathrm d\alpha$ (kg m²/rad); the seed's $h_2 = h_1'/2$.
    pub inertia_slope: f64,
    /// Equivalent joint damping $c_J$, the seed's $h_3$ (N m s/rad).
    pub joint_damping: f64,
    /// Gravity moment of the frame bodies $G$ (N m), the gravity part of the seed's $h_4$.
    pub gravity_moment: f64,
    /// $G'$ (N m/rad).
    pub gravity_moment_slope: f64,
    /// Gravity potential of the frame bodies (J, zero at z = 0).
    pub gravity_potential: f64,
    /// Head joint height $z_E$ (m).
    pub head_joint_height: f64,
    /// $\Delta = \partial z_E/\partial\alpha$ (m/rad).
    pub head_lever: f64,
    /// $\Delta' = \partial^2 z_E/\partial\alpha^2$ (m/rad²).
    pub head_lever_slope: f64,
}

/// One body's contribution: (inertia term, its α-derivative, z of the centre of mass).
fn body_terms(mass: f64, inertia: f64, centre: PlanePoint, angle: Jet) -> (f64, f64, Jet) {
    let (x, z) = (centre.x, centre.z);
    let h = mass * (x.d1 * x.d1 + z.d1 * z.d1) + inertia * angle.d1 * angle.d1;
    let h_slope = 2.0 * (mass * (x.d1 * x.d2 + z.d1 * z.d2) + inertia * angle.d1 * angle.d2);
    (h, h_slope, z)
}

impl FrameTerms {
    /// Evaluates the coefficients from the kinematics.
    pub fn from_kinematics(p: &PantographParameters, k: &FrameKinematics) -> Self {
        let [lower_arm_angle, lower_link_angle, upper_arm_angle] = k.body_angles();
        let bodies = [
            (
                p.lower_arm_mass,
                p.lower_arm_inertia,
                k.lower_arm_centre,
                lower_arm_angle,
            ),
            (
                p.lower_link_mass,
                p.lower_link_inertia,
                k.lower_link_centre,
                lower_link_angle,
            ),
            (
                p.upper_arm_mass,
                p.upper_arm_inertia,
                k.upper_arm_centre,
                upper_arm_angle,
            ),
        ];
        let (mut inertia, mut inertia_slope) = (0.0, 0.0);
        let mut gravity = Jet::constant(0.0);
        for (mass, body_inertia, centre, angle) in bodies {
            let (h, h_slope, z) = body_terms(mass, body_inertia, centre, angle);
            inertia += h;
            inertia_slope += h_slope;
            gravity = gravity + z.scale(mass * p.gravity);
        }
        // the head rides horizontally with E (it is guided vertically relative to the frame)
        let ex = k.e.x;
        inertia += p.head_mass * ex.d1 * ex.d1;
        inertia_slope += 2.0 * p.head_mass * ex.d1 * ex.d2;
        // relative angular rates per unit α̇ of the joints A, B, C, D
        let joint_rates = [
            (p.damping_a, lower_arm_angle.d1),
            (p.damping_b, lower_link_angle.d1),
            (p.damping_c, upper_arm_angle.d1 - lower_arm_angle.d1),
            (p.damping_d, upper_arm_angle.d1 - lower_link_angle.d1),
        ];
        let joint_damping = joint_rates.iter().map(|(c, w)| c * w * w).sum();
        Self {
            inertia,
            inertia_slope,
            joint_damping,
            gravity_moment: gravity.d1,
            gravity_moment_slope: gravity.d2,
            gravity_potential: gravity.value,
            head_joint_height: k.e.z.value,
            head_lever: k.e.z.d1,
            head_lever_slope: k.e.z.d2,
        }
    }

    /// Evaluates the kinematics and the coefficients at `alpha`.
    ///
    /// # Errors
    /// [`ClosureError`] when the frame cannot be assembled at `alpha`.
    pub fn try_at(p: &PantographParameters, alpha: f64) -> Result<Self, ClosureError> {
        Ok(Self::from_kinematics(
            p,
            &FrameKinematics::try_at(p, alpha)?,
        ))
    }
}

/// Head suspension force $f_s$ (N, tension positive: pulls the head down, E up).
pub fn suspension_force(
    p: &PantographParameters,
    preload: &Preload,
    terms: &FrameTerms,
    state: &PantographState,
) -> f64 {
    let stretch = state.head_height - terms.head_joint_height - preload.spring_offset;
    let stretch_rate = state.head_rate - terms.head_lever * state.alpha_rate;
    p.head_stiffness * stretch + p.head_damping * stretch_rate
}

/// $(\ddot\alpha, \ddot z_h)$ for a given state and contact force (N, positive pushes the
/// head down).
///
/// # Errors
/// [`ClosureError`] when the state's α is outside the assembly range.
pub fn accelerations(
    p: &PantographParameters,
    preload: &Preload,
    state: &PantographState,
    contact_force: f64,
) -> Result<(f64, f64), ClosureError> {
    let terms = FrameTerms::try_at(p, state.alpha)?;
    let f_s = suspension_force(p, preload, &terms, state);
    let w = state.alpha_rate;
    let frame_moment = preload.uplift_moment_at(state.alpha)
        - terms.gravity_moment
        - 0.5 * terms.inertia_slope * w * w
        - terms.joint_damping * w
        + f_s * terms.head_lever;
    let head_force = -p.head_mass * p.gravity - f_s - contact_force + p.aerodynamic_uplift();
    Ok((frame_moment / terms.inertia, head_force / p.head_mass))
}

/// Mechanical energy including the potentials of the held loads $M_0$, $f_c$ and $F_a$ (J).
/// Conserved by the undamped equations while the contact force is held constant.
///
/// # Errors
/// [`ClosureError`] when the state's α is outside the assembly range.
pub fn total_energy(
    p: &PantographParameters,
    preload: &Preload,
    state: &PantographState,
    contact_force: f64,
) -> Result<f64, ClosureError> {
    let terms = FrameTerms::try_at(p, state.alpha)?;
    let stretch = state.head_height - terms.head_joint_height - preload.spring_offset;
    let kinetic = 0.5 * terms.inertia * state.alpha_rate * state.alpha_rate
        + 0.5 * p.head_mass * state.head_rate * state.head_rate;
    let potential = terms.gravity_potential
        + p.head_mass * p.gravity * state.head_height
        + 0.5 * p.head_stiffness * stretch * stretch
        - preload.uplift_moment * state.alpha
        + 0.5 * preload.uplift_moment_stiffness * (state.alpha - preload.working_angle).powi(2)
        + (contact_force - p.aerodynamic_uplift()) * state.head_height;
    Ok(kinetic + potential)
}
