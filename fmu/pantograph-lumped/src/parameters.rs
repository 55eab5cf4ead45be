//! [`PantographParameters`]: masses, springs, dampers and the static uplift of the three-mass
//! pantograph, with the EN 50318 reference values as defaults.

use serde::{Deserialize, Serialize};

/// Smallest mass, kg (each of m1, m2, m3): the model divides by the masses, and a gram is far
/// below any pantograph part. The FMU declares it as the masses' `min`.
pub const MIN_MASS: f64 = 1e-3;

/// Parameters of the three-mass chain roof — k1,c1 — m1 — k2,c2 — m2 — k3,c3 — m3 (head).
///
/// Indices count from the roof up, as in the reference data (`en50318.toml`,
/// `[benchmark.pantograph]`): m1 is the lower frame, m3 = 7.5 kg the collector head.
/// All values SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PantographParameters {
    /// Masses m1, m2, m3 in kg (default 6, 9, 7.5 — sourced); each ≥ [`MIN_MASS`].
    pub masses: [f64; 3],
    /// Stiffnesses k1 (roof–m1), k2 (m1–m2), k3 (m2–m3) in N/m (default 160, 15 500, 7 000 —
    /// sourced); each ≥ 0.
    pub stiffnesses: [f64; 3],
    /// Dampings c1, c2, c3 in N s/m (default 100, 0, 0); each ≥ 0.
    ///
    /// Unknown in the sources. 100/0/0 is the literature recollection of the benchmark
    /// (recalled-unverified); it is kept because the validation target (seed Table 2) comes from
    /// that benchmark. Physically c1 is the frame damper (ζ ≈ 0.8 on the 0.4 Hz rigid-frame mode)
    /// and real heads have some damping in c3; with c2 = c3 = 0 the 8 Hz and 15 Hz head modes are
    /// damped only through the contact with the wire. A sensitivity parameter, not a fact.
    pub dampings: [f64; 3],
    /// Static uplift force F0 in N acting upward on m1 (default 169 N, ≥ 0).
    ///
    /// Unknown in the sources; 169 N is the project's reading of the 320 km/h target
    /// (Fm = 169 N = 0.00097·320² + 70).
    pub static_force: f64,
    /// Aerodynamic coefficient c_a in N s²/m²: uplift F0 + c_a·v² (default 0: the target mean is
    /// put into F0 alone). Acts on m1 with F0.
    pub aero_coefficient: f64,
    /// Train speed v in m/s used by the aerodynamic term (default 320 km/h, ≥ 0).
    pub speed: f64,
}

impl PantographParameters {
    /// The EN 50318 reference values with the project's choices for the unknowns (see the
    /// field docs): the defaults of the model and of the FMU's variable table.
    pub const REFERENCE: PantographParameters = PantographParameters {
        masses: [6.0, 9.0, 7.5],
        stiffnesses: [160.0, 15_500.0, 7_000.0],
        dampings: [100.0, 0.0, 0.0],
        static_force: 169.0,
        aero_coefficient: 0.0,
        speed: 320.0 / 3.6,
    };
}

impl Default for PantographParameters {
    fn default() -> Self {
        Self::REFERENCE
    }
}

/// A parameter outside its valid range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// A mass that is not finite or below [`MIN_MASS`].
    #[error("mass m{index} must be finite and >= {MIN_MASS} kg, got {value}")]
    Mass {
        /// 1-based mass index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A stiffness that is not finite and non-negative.
    #[error("stiffness k{index} must be finite and >= 0 N/m, got {value}")]
    Stiffness {
        /// 1-based spring index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A damping that is not finite and non-negative.
    #[error("damping c{index} must be finite and >= 0 N s/m, got {value}")]
    Damping {
        /// 1-based damper index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A non-finite force, coefficient or speed.
    #[error("{name} must be finite, got {value}")]
    NotFinite {
        /// Parameter name.
        name: &'static str,
        /// The value.
        value: f64,
    },
    /// A negative static force or speed.
    #[error("{name} must be >= 0, got {value}")]
    Negative {
        /// Parameter name.
        name: &'static str,
        /// The value.
        value: f64,
    },
}

impl PantographParameters {
    /// Total static contact force F_s = F0 + c_a·v² in N: the force the wire must exert for the
    /// pantograph to stay at its initial position.
    pub fn static_contact_force(&self) -> f64 {
        self.static_force + self.aero_coefficient * self.speed * self.speed
    }

    /// Check every value.
    ///
    /// # Errors
    /// The first [`ParameterError`] found.
    pub fn validate(&self) -> Result<(), ParameterError> {
        for (i, &value) in self.masses.iter().enumerate() {
            if !(value.is_finite() && value >= MIN_MASS) {
                return Err(ParameterError::Mass {
                    index: i + 1,
                    value,
                });
            }
        }
        for (i, &value) in self.stiffnesses.iter().enumerate() {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ParameterError::Stiffness {
                    index: i + 1,
                    value,
                });
            }
        }
        for (i, &value) in self.dampings.iter().enumerate() {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ParameterError::Damping {
                    index: i + 1,
                    value,
                });
            }
        }
        for (name, value) in [
            ("static_force", self.static_force),
            ("aero_coefficient", self.aero_coefficient),
            ("speed", self.speed),
        ] {
            if !value.is_finite() {
                return Err(ParameterError::NotFinite { name, value });
            }
        }
        for (name, value) in [("static_force", self.static_force), ("speed", self.speed)] {
            if value < 0.0 {
                return Err(ParameterError::Negative { name, value });
            }
        }
        Ok(())
    }
}
