//! Model parameters: geometry, bodies, head suspension, joint dampings, loading.
//!
//! The entry point is [`PantographParameters::default`] (a documented TSG19 / DSA380-class
//! set, see `docs/pantograph-multibody.md` for the reason behind every value) followed by
//! [`PantographParameters::validate`]. Names follow the roles of the bodies; the symbol of the
//! seed paper (Yang et al. 2021, Figure 2) is given on each field.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A parameter that cannot describe a physical pantograph.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParameterError {
    /// A value outside its valid range.
    #[error("parameter {name} = {value} is out of range: {reason}")]
    OutOfRange {
        /// Field name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What the range is.
        reason: &'static str,
    },
    /// A value outside its [`Range`].
    #[error("parameter {name} = {value} is out of range: must be in [{min}, {max}]")]
    OutsideRange {
        /// Field name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Smallest valid value.
        min: f64,
        /// Largest valid value.
        max: f64,
    },
}

/// Valid range `[min, max]` of a bounded parameter. [`PantographParameters::validate`] checks
/// it and the PantographMultibody FMU declares it as the variable's `min` and `max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest valid value.
    pub min: f64,
    /// Largest valid value.
    pub max: f64,
}

/// Arm and link lengths (m): 1 mm to 5 m.
pub const ARM_LENGTH: Range = Range {
    min: 1e-3,
    max: 5.0,
};
/// Rod C–D length (m): 1 mm to 2 m.
pub const ROD_CD_LENGTH: Range = Range {
    min: 1e-3,
    max: 2.0,
};
/// Arm and link masses (kg): 1 g to 200 kg.
pub const BODY_MASS: Range = Range {
    min: 1e-3,
    max: 200.0,
};
/// Head mass (kg): 1 g to 100 kg.
pub const HEAD_MASS: Range = Range {
    min: 1e-3,
    max: 100.0,
};
/// Head suspension stiffness (N/m): 1e-3 to 1e7.
pub const HEAD_STIFFNESS: Range = Range {
    min: 1e-3,
    max: 1e7,
};
/// Working height (m): 1 mm to 10 m.
pub const WORKING_HEIGHT: Range = Range {
    min: 1e-3,
    max: 10.0,
};
/// Largest internal RK4 step (s): 0.1 µs to 10 ms.
pub const MAX_INTERNAL_STEP: Range = Range {
    min: 1e-7,
    max: 1e-2,
};

/// All parameters of the multibody pantograph, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PantographParameters {
    /// Lower arm A–C, seed $l_1$ (m). Default 1.60, range [`ARM_LENGTH`].
    pub lower_arm_length: f64,
    /// Lower link (push rod) B–D, seed $l_2$ (m). Default 1.64, range [`ARM_LENGTH`].
    pub lower_link_length: f64,
    /// Upper arm C–E (elbow to head), seed $l_3$ (m). Default 1.85, range [`ARM_LENGTH`].
    pub upper_arm_length: f64,
    /// Rod C–D, rigid with the upper arm, seed $l_4$ (m). Default 0.30, range [`ROD_CD_LENGTH`].
    pub rod_cd_length: f64,
    /// Fixed angle from the upper arm to rod CD, seed $\delta$ (rad). Default 36° = 0.6283.
    pub rod_cd_angle: f64,
    /// Horizontal distance from A to B, B behind A, seed $l_f$ (m). Default 0.25.
    pub base_horizontal_offset: f64,
    /// Vertical distance from A to B, B above A, seed $l_e$ (m). Default 0.40.
    pub base_vertical_offset: f64,
    /// Lower arm mass, seed $m_1$ (kg). Default 21.0, range [`BODY_MASS`].
    pub lower_arm_mass: f64,
    /// Lower arm moment of inertia about its centre of mass F, seed $J_1$ (kg m²). Default 4.48.
    pub lower_arm_inertia: f64,
    /// Distance A–F to the lower arm centre of mass, seed $l_5$ (m). Default 0.75.
    pub lower_arm_centre_of_mass: f64,
    /// Lower link mass, seed $m_2$ (kg). Default 4.5, range [`BODY_MASS`].
    pub lower_link_mass: f64,
    /// Lower link moment of inertia about its centre of mass G, seed $J_2$ (kg m²). Default 1.01.
    pub lower_link_inertia: f64,
    /// Distance B–G to the lower link centre of mass, seed $l_6$ (m). Default 0.82.
    pub lower_link_centre_of_mass: f64,
    /// Upper arm mass (with rod CD), seed $m_3$ (kg). Default 12.0, range [`BODY_MASS`].
    pub upper_arm_mass: f64,
    /// Upper arm moment of inertia about its centre of mass P, seed $J_3$ (kg m²). Default 3.42.
    pub upper_arm_inertia: f64,
    /// Distance C–P to the upper arm centre of mass, seed $l_7$ (m). Default 0.75.
    pub upper_arm_centre_of_mass: f64,
    /// Collector head mass, seed $m_h$ (kg). Default 7.12 (DSA380 $m_1$).
    pub head_mass: f64,
    /// Head suspension stiffness, seed $k_h$ (N/m). Default 9430 (DSA380 $k_1$).
    pub head_stiffness: f64,
    /// Head suspension damping, seed $c_h$ (N s/m). Default 0 (DSA380 $c_1$).
    pub head_damping: f64,
    /// Rotational damping of joint A (base–lower arm), seed $C_A$ (N m s/rad). Default 380.
    pub damping_a: f64,
    /// Rotational damping of joint B (base–lower link), seed $C_B$ (N m s/rad). Default 2.
    pub damping_b: f64,
    /// Rotational damping of joint C (lower arm–upper arm), seed $C_C$ (N m s/rad). Default 2.
    pub damping_c: f64,
    /// Rotational damping of joint D (lower link–rod CD), seed $C_D$ (N m s/rad). Default 2.
    pub damping_d: f64,
    /// Equivalent roof stiffness of the frame at the working height (N/m), i.e. minus the slope
    /// of the static force over height. Default 0.1 (DSA380 $k_3$). It sets the slope $k_u$ of
    /// the uplift moment $M(\alpha) = M_0 - k_u(\alpha - \alpha_w)$; any finite value (the
    /// value that gives $k_u = 0$, the seed's constant $M_0$, is negative for the default frame).
    pub frame_stiffness: f64,
    /// Static contact force at the working height without wind (N). Default 70 (China, DSA380).
    /// The static uplift moment $M_0$ follows from it.
    pub static_force: f64,
    /// Height of the head joint E above joint A in the static position (m). Default 1.5.
    pub working_height: f64,
    /// Train speed for the aerodynamic uplift (m/s). Default 0.
    pub speed: f64,
    /// Aerodynamic uplift on the head, $F_a = a_2 v^2 + a_1 v + a_0$: $a_2$ (N s²/m²).
    /// Default 0.012312 = 0.00095 N/(km/h)² (Chinese pantograph formula).
    pub aero_quadratic: f64,
    /// $a_1$ (N s/m). Default 0.00612 = 0.0017 N/(km/h).
    pub aero_linear: f64,
    /// $a_0$ (N). Default −0.2.
    pub aero_constant: f64,
    /// Gravitational acceleration (m/s²). Default 9.81.
    pub gravity: f64,
    /// Largest internal integration step (s). Default 1e-4, range [`MAX_INTERNAL_STEP`].
    pub max_internal_step: f64,
}

impl Default for PantographParameters {
    fn default() -> Self {
        Self {
            lower_arm_length: 1.60,
            lower_link_length: 1.64,
            upper_arm_length: 1.85,
            rod_cd_length: 0.30,
            rod_cd_angle: 36f64.to_radians(),
            base_horizontal_offset: 0.25,
            base_vertical_offset: 0.40,
            lower_arm_mass: 21.0,
            lower_arm_inertia: 4.48,
            lower_arm_centre_of_mass: 0.75,
            lower_link_mass: 4.5,
            lower_link_inertia: 1.01,
            lower_link_centre_of_mass: 0.82,
            upper_arm_mass: 12.0,
            upper_arm_inertia: 3.42,
            upper_arm_centre_of_mass: 0.75,
            head_mass: 7.12,
            head_stiffness: 9430.0,
            head_damping: 0.0,
            damping_a: 380.0,
            damping_b: 2.0,
            damping_c: 2.0,
            damping_d: 2.0,
            frame_stiffness: 0.1,
            static_force: 70.0,
            working_height: 1.5,
            speed: 0.0,
            // the formula's v is in km/h: 0.00095 (3.6 v)² + 0.0017 (3.6 v) − 0.2 with v in m/s
            aero_quadratic: 0.00095 * 3.6 * 3.6,
            aero_linear: 0.0017 * 3.6,
            aero_constant: -0.2,
            gravity: 9.81,
            max_internal_step: 1e-4,
        }
    }
}

impl PantographParameters {
    /// Aerodynamic uplift on the head at [`Self::speed`] (N, up positive).
    pub fn aerodynamic_uplift(&self) -> f64 {
        let v = self.speed;
        self.aero_quadratic * v * v + self.aero_linear * v + self.aero_constant
    }

    /// The mean contact force of the undisturbed pantograph at the working height (N):
    /// static force plus aerodynamic uplift.
    pub fn equilibrium_contact_force(&self) -> f64 {
        self.static_force + self.aerodynamic_uplift()
    }

    /// The same parameters with every damping set to zero (energy tests, modal analysis).
    pub fn undamped(&self) -> Self {
        Self {
            head_damping: 0.0,
            damping_a: 0.0,
            damping_b: 0.0,
            damping_c: 0.0,
            damping_d: 0.0,
            ..self.clone()
        }
    }

    /// Checks ranges that do not need the kinematics (closure is checked by the model).
    ///
    /// # Errors
    /// [`ParameterError::OutOfRange`] naming the first offending field.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let bounded = [
            ("lower_arm_length", self.lower_arm_length, ARM_LENGTH),
            ("lower_link_length", self.lower_link_length, ARM_LENGTH),
            ("upper_arm_length", self.upper_arm_length, ARM_LENGTH),
            ("rod_cd_length", self.rod_cd_length, ROD_CD_LENGTH),
            ("lower_arm_mass", self.lower_arm_mass, BODY_MASS),
            ("lower_link_mass", self.lower_link_mass, BODY_MASS),
            ("upper_arm_mass", self.upper_arm_mass, BODY_MASS),
            ("head_mass", self.head_mass, HEAD_MASS),
            ("head_stiffness", self.head_stiffness, HEAD_STIFFNESS),
            ("working_height", self.working_height, WORKING_HEIGHT),
            (
                "max_internal_step",
                self.max_internal_step,
                MAX_INTERNAL_STEP,
            ),
        ];
        for (name, value, range) in bounded {
            if !(range.min..=range.max).contains(&value) {
                return Err(ParameterError::OutsideRange {
                    name,
                    value,
                    min: range.min,
                    max: range.max,
                });
            }
        }
        let non_negative = [
            ("lower_arm_inertia", self.lower_arm_inertia),
            ("lower_link_inertia", self.lower_link_inertia),
            ("upper_arm_inertia", self.upper_arm_inertia),
            ("lower_arm_centre_of_mass", self.lower_arm_centre_of_mass),
            ("lower_link_centre_of_mass", self.lower_link_centre_of_mass),
            ("upper_arm_centre_of_mass", self.upper_arm_centre_of_mass),
            ("head_damping", self.head_damping),
            ("damping_a", self.damping_a),
            ("damping_b", self.damping_b),
            ("damping_c", self.damping_c),
            ("damping_d", self.damping_d),
            ("static_force", self.static_force),
            ("speed", self.speed),
            ("gravity", self.gravity),
        ];
        for (name, value) in non_negative {
            if !(value >= 0.0 && value.is_finite()) {
                return Err(ParameterError::OutOfRange {
                    name,
                    value,
                    reason: "must be finite and not negative",
                });
            }
        }
        let finite = [
            ("rod_cd_angle", self.rod_cd_angle),
            ("base_horizontal_offset", self.base_horizontal_offset),
            ("base_vertical_offset", self.base_vertical_offset),
            ("aero_quadratic", self.aero_quadratic),
            ("aero_linear", self.aero_linear),
            ("aero_constant", self.aero_constant),
            ("frame_stiffness", self.frame_stiffness),
        ];
        for (name, value) in finite {
            if !value.is_finite() {
                return Err(ParameterError::OutOfRange {
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        Ok(())
    }
}
