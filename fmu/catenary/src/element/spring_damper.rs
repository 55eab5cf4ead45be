//! Linear spring-damper along a fixed direction between two points (6 coordinates
//! $[r_A, r_B]$): supports, registration springs. Ground one end by fixing its coordinates.

use nalgebra::{Unit, Vector3};

use super::ElementError;
use super::truss::{Matrix6, Vector6};

/// Force $f = k\,(n\cdot(r_B - r_A) - s_0) + c\,n\cdot(v_B - v_A)$ along the fixed unit
/// direction $n$: on B it is $-f n$, on A $+f n$. Linear, so the tangent is constant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSpringDamper {
    /// Stiffness (N/m, ≥ 0).
    pub stiffness: f64,
    /// Viscous damping (N·s/m, ≥ 0).
    pub damping: f64,
    /// Line of action (unit vector, fixed in space).
    pub direction: Unit<Vector3<f64>>,
    /// Unstressed value of $n\cdot(r_B - r_A)$ (m).
    pub rest_offset: f64,
}

impl LinearSpringDamper {
    /// A spring-damper along `direction` (normalised here).
    ///
    /// # Errors
    /// [`ElementError`] for negative or non-finite coefficients or a zero direction.
    pub fn try_new(
        stiffness: f64,
        damping: f64,
        direction: Vector3<f64>,
        rest_offset: f64,
    ) -> Result<Self, ElementError> {
        for (name, value) in [("stiffness", stiffness), ("damping", damping)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ElementError::Negative { name, value });
            }
        }
        let direction = Unit::try_new(direction, 1e-12).ok_or(ElementError::ZeroDirection)?;
        if !rest_offset.is_finite() {
            return Err(ElementError::NotFinite {
                name: "rest_offset",
                value: rest_offset,
            });
        }
        Ok(Self {
            stiffness,
            damping,
            direction,
            rest_offset,
        })
    }

    fn spread(&self, f: f64) -> Vector6 {
        let n = self.direction.into_inner();
        let mut q = Vector6::zeros();
        q.fixed_rows_mut::<3>(0).copy_from(&(-f * n));
        q.fixed_rows_mut::<3>(3).copy_from(&(f * n));
        q
    }

    fn projection(&self) -> Matrix6 {
        let n = self.direction.into_inner();
        let nn = n * n.transpose();
        let mut p = Matrix6::zeros();
        p.fixed_view_mut::<3, 3>(0, 0).copy_from(&nn);
        p.fixed_view_mut::<3, 3>(3, 3).copy_from(&nn);
        p.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-nn));
        p.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-nn));
        p
    }

    /// Elastic internal force (positive = resisting), consistent with the other elements.
    pub fn internal_force(&self, e: &Vector6) -> Vector6 {
        let n = self.direction.into_inner();
        let d: Vector3<f64> = e.fixed_rows::<3>(3) - e.fixed_rows::<3>(0);
        self.spread(self.stiffness * (n.dot(&d) - self.rest_offset))
    }

    /// Damping force $C v$ for coordinate velocities `v`.
    pub fn damping_force(&self, v: &Vector6) -> Vector6 {
        self.damping_matrix() * v
    }

    /// Constant stiffness matrix $k\,P$, $P$ the projection on $n$ of the relative motion.
    pub fn stiffness_matrix(&self) -> Matrix6 {
        self.stiffness * self.projection()
    }

    /// Constant damping matrix $c\,P$.
    pub fn damping_matrix(&self) -> Matrix6 {
        self.damping * self.projection()
    }
}
