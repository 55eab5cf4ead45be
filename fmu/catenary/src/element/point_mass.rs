//! Lumped mass on the position coordinates of one node (clamps, registration arms).

use nalgebra::{Matrix3, Vector3};

use super::ElementError;

/// A point mass $m$ acting on the three position coordinates of a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    /// Mass (kg, ≥ 0).
    pub mass: f64,
}

impl PointMass {
    /// A lumped mass of `mass` kg.
    ///
    /// # Errors
    /// [`ElementError::Negative`] for a negative or non-finite mass.
    pub fn try_new(mass: f64) -> Result<Self, ElementError> {
        if !(mass.is_finite() && mass >= 0.0) {
            return Err(ElementError::Negative {
                name: "mass",
                value: mass,
            });
        }
        Ok(Self { mass })
    }

    /// Mass matrix $m I_3$.
    pub fn mass_matrix(&self) -> Matrix3<f64> {
        self.mass * Matrix3::identity()
    }

    /// Weight (N) along −z for gravity `g` > 0.
    pub fn gravity_force(&self, g: f64) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, -self.mass * g)
    }
}
