//! 3-D gradient-deficient ANCF beam for contact, messenger and stitch wires.

use super::ancf::{self, AxialLaw, Matrix12, Vector12, Want};
use super::{ElementError, Section, validate_length};

/// 12-coordinate ANCF beam $e = [r_A, r'_A, r_B, r'_B]$ over the material coordinate
/// $x \in [0, l_0]$, with axial energy $\tfrac12 EA\varepsilon^2$ (engineering strain
/// $\varepsilon = \|r'\| - 1$, Gauss 5) and bending energy $\tfrac12 EI\kappa^2$ (Gauss 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AncfBeam {
    /// Section properties ($EA$, $EI$, $\rho A$ per unit unstrained length).
    pub section: Section,
    /// Unstrained length $l_0$ (m, > 0). Form-finding changes it; keep it positive.
    pub l0: f64,
}

impl AncfBeam {
    /// A beam of unstrained length `l0` (m).
    ///
    /// # Errors
    /// [`ElementError`] if a section property is negative or not finite, `ea` is not
    /// positive, or `l0` is not a positive finite length.
    pub fn try_new(section: Section, l0: f64) -> Result<Self, ElementError> {
        section.validate()?;
        validate_length(l0)?;
        Ok(Self { section, l0 })
    }

    fn law(&self) -> AxialLaw {
        AxialLaw::Linear {
            ea: self.section.ea,
        }
    }

    /// Constant consistent mass matrix (kg, kg·m, kg·m² blocks), exact.
    pub fn mass_matrix(&self) -> Matrix12 {
        ancf::consistent_mass(self.section.rho_a, self.l0)
    }

    /// Consistent gravity load (N) for gravity `g` (m/s², positive, acting along −z).
    pub fn gravity_force(&self, g: f64) -> Vector12 {
        ancf::gravity(self.section.rho_a, self.l0, g)
    }

    /// $\partial/\partial l_0$ of [`Self::gravity_force`] (N/m): more unstrained length is more mass.
    pub fn d_gravity_force_d_l0(&self, g: f64) -> Vector12 {
        ancf::d_gravity_d_l0(self.section.rho_a, self.l0, g)
    }

    /// Strain energy $U(e)$ (J); [`Self::internal_force`] is its gradient.
    pub fn strain_energy(&self, e: &Vector12) -> f64 {
        ancf::evaluate(self.law(), self.section.ei, self.l0, e, Want::Force).energy
    }

    /// Generalised internal (elastic) force $Q = \partial U / \partial e$ (N, N·m).
    pub fn internal_force(&self, e: &Vector12) -> Vector12 {
        ancf::internal_force(self.law(), self.section.ei, self.l0, e)
    }

    /// Internal force and consistent tangent $K = \partial Q / \partial e$ (symmetric).
    pub fn internal_force_and_tangent(&self, e: &Vector12) -> (Vector12, Matrix12) {
        let ev = ancf::evaluate(
            self.law(),
            self.section.ei,
            self.l0,
            e,
            Want::ForceAndTangent,
        );
        (ev.force, ev.tangent)
    }

    /// Axial force $N = EA(\|r'(\xi)\| - 1)$ (N, tension positive) at $\xi \in [0, 1]$.
    ///
    /// This is the true (Cauchy) resultant force in the wire: with engineering strain the
    /// energy $\tfrac12 EA\varepsilon^2$ per unstrained length gives
    /// $dU/d(\text{stretched length}) = EA\varepsilon$, so a design tension $T$ is met
    /// exactly by $\|r'\| = 1 + T/EA$.
    pub fn axial_force(&self, e: &Vector12, xi: f64) -> f64 {
        ancf::axial_force_at(self.law(), e, xi, self.l0)
    }

    /// $\partial Q / \partial l_0$ at fixed coordinates $e$ (N/m), for form-finding (TCUD).
    pub fn d_internal_force_d_l0(&self, e: &Vector12) -> Vector12 {
        ancf::evaluate(self.law(), self.section.ei, self.l0, e, Want::DForceDL0).d_force_d_l0
    }
}
