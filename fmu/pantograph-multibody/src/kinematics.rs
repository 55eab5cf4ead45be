//! Loop-closure kinematics of the four-bar frame A–C–D–B, in closed form.
//!
//! The entry point is [`FrameKinematics::try_at`]. Coordinates: A at the origin, x along the
//! track, z up; B at $(-l_f, l_e)$. The lower arm rotates by α about A,
//! $C = l_1(\cos\alpha, \sin\alpha)$. The lower link B–D has angle β from the x axis. The upper
//! arm points from C to E along $u(\gamma) = (-\cos\gamma, \sin\gamma)$ (γ measured from the
//! −x axis, as in the seed's Figure 2) and the rod CD, rigid with it, along $u(\gamma+\delta)$.
//! With $l_t = |C - B|$ and $\varphi = \operatorname{atan2}(C_z - B_z, C_x - B_x)$ the
//! triangle B–C–D gives (the seed's eqs. 6a, 6b, 6e)
//!
//! $$\beta = \varphi + \arccos\frac{l_2^2 + l_t^2 - l_4^2}{2 l_2 l_t},\qquad
//!   \gamma = \arccos\frac{l_4^2 + l_t^2 - l_2^2}{2 l_4 l_t} - \varphi - \delta .$$
//!
//! Everything is evaluated as a [`Jet`] in α, so $q_1 = \beta'$, $q_2 = \gamma'$ (the seed's
//! eqs. 6c, 6d) and all second derivatives are exact.

use thiserror::Error;

use crate::jet::Jet;
use crate::parameters::PantographParameters;

/// The frame cannot be assembled at this rising angle.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ClosureError {
    /// Triangle B–C–D does not close (|C − B| outside $[|l_2 - l_4|, l_2 + l_4]$ or at a
    /// dead point).
    #[error("four-bar loop does not close at rising angle {alpha} rad (|BC| = {bc} m)")]
    NoAssembly {
        /// Rising angle (rad).
        alpha: f64,
        /// Distance B–C (m).
        bc: f64,
    },
}

/// A point of the plane whose coordinates are jets in α.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanePoint {
    /// Horizontal coordinate (m).
    pub x: Jet,
    /// Vertical coordinate (m).
    pub z: Jet,
}

impl PlanePoint {
    fn along(origin: PlanePoint, length: f64, direction_x: Jet, direction_z: Jet) -> Self {
        Self {
            x: origin.x + direction_x.scale(length),
            z: origin.z + direction_z.scale(length),
        }
    }
}

/// Positions and angles of every body at one rising angle, with α-derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameKinematics {
    /// Rising angle α (rad); also the lower arm's angle from the x axis.
    pub alpha: Jet,
    /// Lower link angle β from the x axis (rad).
    pub beta: Jet,
    /// Upper arm angle γ from the −x axis (rad).
    pub gamma: Jet,
    /// Elbow joint C.
    pub c: PlanePoint,
    /// Joint D (lower link – rod CD), reached through the lower link.
    pub d: PlanePoint,
    /// Head joint E at the end of the upper arm.
    pub e: PlanePoint,
    /// Lower arm centre of mass F.
    pub lower_arm_centre: PlanePoint,
    /// Lower link centre of mass G.
    pub lower_link_centre: PlanePoint,
    /// Upper arm centre of mass P.
    pub upper_arm_centre: PlanePoint,
    /// Joint D reached through the upper arm (C + l4 u(γ + δ)); equals `d` when closed.
    pub d_through_upper_arm: PlanePoint,
}

impl FrameKinematics {
    /// Solves the loop closure at rising angle `alpha`.
    ///
    /// # Errors
    /// [`ClosureError::NoAssembly`] when triangle B–C–D cannot be formed.
    pub fn try_at(p: &PantographParameters, alpha: f64) -> Result<Self, ClosureError> {
        let (l1, l2, l3, l4) = (
            p.lower_arm_length,
            p.lower_link_length,
            p.upper_arm_length,
            p.rod_cd_length,
        );
        let a = Jet::variable(alpha);
        let origin = PlanePoint {
            x: Jet::constant(0.0),
            z: Jet::constant(0.0),
        };
        let b = PlanePoint {
            x: Jet::constant(-p.base_horizontal_offset),
            z: Jet::constant(p.base_vertical_offset),
        };
        let (cos_a, sin_a) = (a.cos(), a.sin());
        let c = PlanePoint::along(origin, l1, cos_a, sin_a);
        let bc_x = c.x - b.x;
        let bc_z = c.z - b.z;
        let lt2 = bc_x * bc_x + bc_z * bc_z;
        let lt = lt2.sqrt();
        let cos_at_b = (lt2 + Jet::constant(l2 * l2 - l4 * l4)) * (lt.scale(2.0 * l2)).recip();
        let cos_at_c = (lt2 + Jet::constant(l4 * l4 - l2 * l2)) * (lt.scale(2.0 * l4)).recip();
        // stay away from the dead points, where the arccos derivative is infinite
        let limit = 1.0 - 1e-9;
        if !(cos_at_b.value.abs() < limit && cos_at_c.value.abs() < limit) {
            return Err(ClosureError::NoAssembly {
                alpha,
                bc: lt.value,
            });
        }
        let phi = bc_z.atan2(bc_x);
        let beta = phi + cos_at_b.acos();
        let gamma = cos_at_c.acos() - phi - Jet::constant(p.rod_cd_angle);
        let d = PlanePoint::along(b, l2, beta.cos(), beta.sin());
        let upper_x = -gamma.cos();
        let upper_z = gamma.sin();
        let e = PlanePoint::along(c, l3, upper_x, upper_z);
        let gamma_cd = gamma + Jet::constant(p.rod_cd_angle);
        let d_through_upper_arm = PlanePoint::along(c, l4, -gamma_cd.cos(), gamma_cd.sin());
        Ok(Self {
            alpha: a,
            beta,
            gamma,
            c,
            d,
            e,
            lower_arm_centre: PlanePoint::along(origin, p.lower_arm_centre_of_mass, cos_a, sin_a),
            lower_link_centre: PlanePoint::along(
                b,
                p.lower_link_centre_of_mass,
                beta.cos(),
                beta.sin(),
            ),
            upper_arm_centre: PlanePoint::along(c, p.upper_arm_centre_of_mass, upper_x, upper_z),
            d_through_upper_arm,
        })
    }

    /// Distance between D reached through the lower link and through the upper arm (m).
    pub fn closure_residual(&self) -> f64 {
        let dx = self.d.x.value - self.d_through_upper_arm.x.value;
        let dz = self.d.z.value - self.d_through_upper_arm.z.value;
        dx.hypot(dz)
    }

    /// Velocity closure residual: |dD/dα| mismatch of the two paths (m/rad).
    pub fn closure_rate_residual(&self) -> f64 {
        let dx = self.d.x.d1 - self.d_through_upper_arm.x.d1;
        let dz = self.d.z.d1 - self.d_through_upper_arm.z.d1;
        dx.hypot(dz)
    }

    /// Vertical velocity ratio of the head joint, the seed's $\Delta = \partial z_E/\partial\alpha$ (m/rad).
    pub fn head_lever(&self) -> f64 {
        self.e.z.d1
    }

    /// Absolute angles of (lower arm, lower link, upper arm) from the x axis, as jets
    /// (the upper arm's is $\pi - \gamma$).
    pub fn body_angles(&self) -> [Jet; 3] {
        [
            self.alpha,
            self.beta,
            Jet::constant(std::f64::consts::PI) - self.gamma,
        ]
    }
}

#[cfg(test)]
mod tests;
