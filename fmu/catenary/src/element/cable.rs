//! ANCF cable for droppers: tension-only axial force, a small bending stiffness.

use super::ancf::{self, AxialLaw, Matrix12, Vector12, Want};
use super::{ElementError, Section, validate_length};

/// Tension state of a cable, from the sign of its mean strain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CableStatus {
    /// Mean strain positive: the cable carries $EA\bar\varepsilon$.
    Taut,
    /// Mean strain non-positive: no mean axial force (only `compression_ratio` if set).
    Slack,
}

/// The [`super::AncfBeam`] element with a tension-only mean force
/// $\bar N = EA\max(\bar\varepsilon, 0)$ (plus an optional residual compression stiffness),
/// for droppers.
///
/// The law acts on the element's mean engineering strain $\bar\varepsilon$; the deviation
/// $\varepsilon(x) - \bar\varepsilon$ stays linear with $EA$ (see the `ancf` module notes): a slack
/// cable resists no shortening as a whole, but its slope coordinates cannot drift into a
/// non-uniform stretch that would snap when the cable is pulled taut again. When taut the
/// element is exactly the linear ANCF cable. The active set is one bit per cable,
/// [`Self::is_taut`].
///
/// `section.ei` should be small (it only keeps the slope coordinates regular; a value
/// of order $10^{-3}$–$10^{-1}$ N·m² is typical for a dropper). A straight slack cable
/// has one zero-stiffness mode, uniform shortening; dynamics is regular through the mass
/// matrix, a static solve through the wires it hangs from (or `compression_ratio` > 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AncfCable {
    /// Section properties ($EA$ in tension, small $EI$, $\rho A$ per unstrained length).
    pub section: Section,
    /// Unstrained length $l_0$ (m, > 0).
    pub l0: f64,
    /// Compression stiffness as a fraction of $EA$ (default 0 = purely tension-only, range [0, 1]).
    pub compression_ratio: f64,
}

impl AncfCable {
    /// A tension-only cable of unstrained length `l0` (m), `compression_ratio` = 0.
    ///
    /// # Errors
    /// As [`super::AncfBeam::try_new`].
    pub fn try_new(section: Section, l0: f64) -> Result<Self, ElementError> {
        section.validate()?;
        validate_length(l0)?;
        Ok(Self {
            section,
            l0,
            compression_ratio: 0.0,
        })
    }

    /// The same cable with a residual compression stiffness `ratio`·EA.
    ///
    /// # Errors
    /// [`ElementError::CompressionRatio`] unless `ratio` is in [0, 1].
    pub fn with_compression_ratio(mut self, ratio: f64) -> Result<Self, ElementError> {
        if !(0.0..=1.0).contains(&ratio) {
            return Err(ElementError::CompressionRatio(ratio));
        }
        self.compression_ratio = ratio;
        Ok(self)
    }

    fn law(&self) -> AxialLaw {
        AxialLaw::TensionOnly {
            ea: self.section.ea,
            compression_ratio: self.compression_ratio,
        }
    }

    /// Constant consistent mass matrix, exact.
    pub fn mass_matrix(&self) -> Matrix12 {
        ancf::consistent_mass(self.section.rho_a, self.l0)
    }

    /// Consistent gravity load (N) for gravity `g` (m/s², positive, along −z).
    pub fn gravity_force(&self, g: f64) -> Vector12 {
        ancf::gravity(self.section.rho_a, self.l0, g)
    }

    /// $\partial/\partial l_0$ of [`Self::gravity_force`].
    pub fn d_gravity_force_d_l0(&self, g: f64) -> Vector12 {
        ancf::d_gravity_d_l0(self.section.rho_a, self.l0, g)
    }

    /// Strain energy (J).
    pub fn strain_energy(&self, e: &Vector12) -> f64 {
        ancf::evaluate(self.law(), self.section.ei, self.l0, e, Want::Force).energy
    }

    /// Generalised internal force $\partial U/\partial e$.
    pub fn internal_force(&self, e: &Vector12) -> Vector12 {
        ancf::internal_force(self.law(), self.section.ei, self.l0, e)
    }

    /// Internal force and consistent tangent (the axial part vanishes where slack).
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

    /// Internal force and tangent of the slack branch of the law at `e`, whatever the sign of
    /// the mean strain (mean force $r\,EA\,\bar\varepsilon$): what the dropper would exert if it
    /// went slack at `e`. The linearised catenary model takes the difference to
    /// [`Self::internal_force_and_tangent`] at the static state as a dropper's slack correction.
    pub fn slack_force_and_tangent(&self, e: &Vector12) -> (Vector12, Matrix12) {
        let law = AxialLaw::Slack {
            ea: self.section.ea,
            compression_ratio: self.compression_ratio,
        };
        let ev = ancf::evaluate(law, self.section.ei, self.l0, e, Want::ForceAndTangent);
        (ev.force, ev.tangent)
    }

    /// Internal force and tangent of the taut branch of the law at `e` (mean force
    /// $EA\,\bar\varepsilon$ whatever its sign): the counterpart of
    /// [`Self::slack_force_and_tangent`].
    pub fn taut_force_and_tangent(&self, e: &Vector12) -> (Vector12, Matrix12) {
        let law = AxialLaw::Linear {
            ea: self.section.ea,
        };
        let ev = ancf::evaluate(law, self.section.ei, self.l0, e, Want::ForceAndTangent);
        (ev.force, ev.tangent)
    }

    /// Local axial force $N(\xi) = EA(\varepsilon(\xi) - \bar\varepsilon) + \bar N$ (N), engineering
    /// strain as in [`super::AncfBeam::axial_force`]. For a straight uniformly stretched cable
    /// it is $EA\max(\varepsilon, 0)$; the dropper force is [`Self::mean_axial_force`].
    pub fn axial_force(&self, e: &Vector12, xi: f64) -> f64 {
        ancf::axial_force_at(self.law(), e, xi, self.l0)
    }

    /// Mean axial force $\bar N = EA\max(\bar\varepsilon, 0)$ (N; $r\,EA\,\bar\varepsilon$ when
    /// slack with `compression_ratio` $r$): the force the dropper carries.
    pub fn mean_axial_force(&self, e: &Vector12) -> f64 {
        ancf::mean_axial_force(self.law(), e, self.l0)
    }

    /// $\partial Q / \partial l_0$ at fixed $e$ (zero axial part where slack).
    pub fn d_internal_force_d_l0(&self, e: &Vector12) -> Vector12 {
        ancf::evaluate(self.law(), self.section.ei, self.l0, e, Want::DForceDL0).d_force_d_l0
    }

    /// `true` when the mean strain is tensile: the cable's active-set bit (a change of it is
    /// a change of the tangent's axial part).
    pub fn is_taut(&self, e: &Vector12) -> bool {
        ancf::mean_strain(e, self.l0) > 0.0
    }

    /// Taut or slack, from [`Self::is_taut`].
    pub fn status(&self, e: &Vector12) -> CableStatus {
        if self.is_taut(e) {
            CableStatus::Taut
        } else {
            CableStatus::Slack
        }
    }
}
