//! Element kernels: small pure functions on fixed-size nalgebra types.
//!
//! # API (what assembly, form-finding and statics call)
//!
//! Conventions for every element: the equation of motion is
//! $M\ddot e + Q(e) = Q_\text{ext}$, i.e. `internal_force` is the gradient of the strain
//! energy (it *resists*: a stretched element pulls its end nodes together), and the tangent
//! is $K = \partial Q/\partial e$ (symmetric). Gravity is `g` > 0 along −z.
//!
//! | type | coords | use |
//! |---|---|---|
//! | [`AncfBeam`] | 12: $[r_A, r'_A, r_B, r'_B]$ | contact, messenger, stitch wires |
//! | [`AncfCable`] | 12 | droppers, mean force $EA\max(\bar\varepsilon, 0)$ |
//! | [`Truss`] | 6: $[r_A, r_B]$ | steady arms |
//! | [`PointMass`] | 3: $r$ | clamps |
//! | [`LinearSpringDamper`] | 6: $[r_A, r_B]$ | supports (fix one end for a grounded spring) |
//!
//! `AncfBeam::try_new(Section { ea, ei, rho_a }, l0)` and `AncfCable::try_new(..)` give
//! - `mass_matrix() -> SMatrix<f64,12,12>`: constant consistent mass, exact;
//! - `gravity_force(g)`, `d_gravity_force_d_l0(g) -> SVector<f64,12>`;
//! - `internal_force(&e)`, `internal_force_and_tangent(&e) -> (SVector12, SMatrix12)`;
//! - `axial_force(&e, xi) -> f64` (tension positive, see below), `strain_energy(&e)`;
//! - `d_internal_force_d_l0(&e) -> SVector12`: $\partial Q/\partial l_0$ at fixed $e$ (TCUD);
//! - cable only: `is_taut(&e) -> bool` (mean strain tensile: the active-set bit),
//!   `status(&e) -> CableStatus {Taut, Slack}`, `mean_axial_force(&e)` (the dropper force),
//!   `with_compression_ratio(r)` (optional residual compression stiffness $r\,EA$).
//!
//! `Truss::try_new(ea, rho_a, l0)`: `mass_matrix`, `gravity_force`, `internal_force`,
//! `internal_force_and_tangent`, `axial_force(&e)`, `d_internal_force_d_l0`, on 6-vectors.
//! [`shape`]: `hermite`, `shape_matrix(xi, l0)` (3×12), `point_force(xi, l0, &F)` ($S^\top F$,
//! for a contact or point load on an element), `position`, `slope`, and
//! `straight_coordinates(&ra, &rb, l0)` to initialise a straight element.
//!
//! # Material coordinate, strain measure, prestress
//! The element is parametrised by the *unstrained* arc length $x \in [0, l_0]$, so
//! $\|r'\| = $ stretched / unstrained length and the tension comes out of the geometry.
//! Axial strain is the **engineering** strain $\varepsilon = \|r'\| - 1$ and
//! $N = EA\,\varepsilon$ is the true wire tension: a design tension $T$ in the sagged state
//! means $\|r'\| = 1 + T/EA$ (with Green strain the tension would be $EA\varepsilon_G\|r'\|$;
//! form-finding and dynamics must use the same measure, and both use this one). `rho_a` is mass per unit **unstrained** length: give
//! $\rho A_\text{design}\,L/l_0$ if the catalogue value refers to the tensioned wire.
//! The axial law acts on the element mean strain $\bar\varepsilon$ (linear deviation about it):
//! identical to $\tfrac12 EA\int\varepsilon^2$ for the beam, tension-only as a whole for the cable.
//! Bending energy uses $\kappa^2 = \|r'\times r''\|^2/\|r'\|^6$, a rational function, so the
//! tangent is exact and regular at zero curvature (no regularisation parameter).
//! Quadrature: Gauss 5 points axial, 3 points bending ([`quadrature`]).

mod ancf;
pub mod beam;
pub mod cable;
pub mod point_mass;
pub mod quadrature;
pub mod shape;
pub mod spring_damper;
pub mod truss;

#[cfg(test)]
mod tests;

pub use ancf::{Matrix12, Vector12};
pub use beam::AncfBeam;
pub use cable::{AncfCable, CableStatus};
pub use point_mass::PointMass;
pub use spring_damper::LinearSpringDamper;
pub use truss::{Matrix6, Truss, Vector6};

/// Cross-section properties of a wire or dropper.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Section {
    /// Axial stiffness $EA$ (N, > 0); e.g. 1.44e7 N for a 120 mm² CuAg contact wire.
    pub ea: f64,
    /// Bending stiffness $EI$ (N·m², ≥ 0); e.g. 195 N·m² for the contact wire.
    pub ei: f64,
    /// Mass per unit unstrained length $\rho A$ (kg/m, ≥ 0); e.g. 1.35 kg/m.
    pub rho_a: f64,
}

impl Section {
    /// Checks that $EA > 0$, $EI \ge 0$, $\rho A \ge 0$, all finite.
    ///
    /// # Errors
    /// [`ElementError::NotPositive`] or [`ElementError::Negative`] naming the property.
    pub fn validate(&self) -> Result<(), ElementError> {
        if !(self.ea.is_finite() && self.ea > 0.0) {
            return Err(ElementError::NotPositive {
                name: "ea",
                value: self.ea,
            });
        }
        for (name, value) in [("ei", self.ei), ("rho_a", self.rho_a)] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ElementError::Negative { name, value });
            }
        }
        Ok(())
    }
}

/// Invalid element parameters.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ElementError {
    /// A property that must be positive is not.
    #[error("element property {name} must be positive and finite, got {value}")]
    NotPositive {
        /// Property name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A property that must be non-negative is not.
    #[error("element property {name} must be non-negative and finite, got {value}")]
    Negative {
        /// Property name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A value that must be finite is not.
    #[error("element property {name} must be finite, got {value}")]
    NotFinite {
        /// Property name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A cable compression ratio outside [0, 1].
    #[error("cable compression ratio must be in [0, 1], got {0}")]
    CompressionRatio(f64),
    /// A spring-damper with a zero direction vector.
    #[error("spring-damper direction must be a non-zero vector")]
    ZeroDirection,
}

/// Unstrained length check shared by the constructors.
pub(crate) fn validate_length(l0: f64) -> Result<(), ElementError> {
    if l0.is_finite() && l0 > 0.0 {
        Ok(())
    } else {
        Err(ElementError::NotPositive {
            name: "l0",
            value: l0,
        })
    }
}
