//! The `PantographMultibody` FMU: the variable table and the [`Model`] adapter over
//! [`MultibodyPantograph`]. Pantograph interface of the design (crate `pantograph-interface`:
//! input `contact_force`, outputs `head_position` and `head_velocity`), plus the rising angle
//! and the frame displacement; every model parameter; the static set-up and the equivalent lumped
//! parameters as calculated parameters.

use std::path::Path;

use fmi_export::{
    DefaultExperiment, DisplayUnit, Model, ModelError, StepOutcome, Unit, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

use pantograph_multibody::linearisation::Linearisation;
use pantograph_multibody::model::{MultibodyPantograph, Snapshot, StepError};
use pantograph_multibody::parameters::{
    ARM_LENGTH, BODY_MASS, HEAD_MASS, HEAD_STIFFNESS, MAX_INTERNAL_STEP, PantographParameters,
    ROD_CD_LENGTH, WORKING_HEIGHT,
};
use pantograph_multibody::statics::StaticSetup;

/// Value references (stable: the token and the XML depend on them).
pub mod vr {
    pub use pantograph_interface::vr::{CONTACT_FORCE, HEAD_POSITION, HEAD_VELOCITY};

    /// Output: rising angle α, rad.
    pub const FRAME_ANGLE: u32 = 4;
    /// Output: head joint E displacement from its static position, m (the seed's z_E).
    pub const FRAME_POSITION: u32 = 5;
    /// First model parameter; the 32 parameters run from here in table order (10–41).
    pub const FIRST_PARAMETER: u32 = 10;
    /// Calculated parameter F0 + F_a(v), N.
    pub const STATIC_CONTACT_FORCE: u32 = 60;
    /// Calculated parameter M0, N m.
    pub const UPLIFT_MOMENT: u32 = 61;
    /// Calculated parameter k_u, N m/rad.
    pub const UPLIFT_MOMENT_STIFFNESS: u32 = 62;
    /// Calculated parameter α_w, rad.
    pub const WORKING_ANGLE: u32 = 63;
    /// Calculated parameter Δ = dz_E/dα at α_w, m/rad.
    pub const HEAD_LEVER: u32 = 64;
    /// Calculated parameter h1/Δ², kg.
    pub const EQUIVALENT_FRAME_MASS: u32 = 65;
    /// Calculated parameter frame stiffness, N/m.
    pub const EQUIVALENT_FRAME_STIFFNESS: u32 = 66;
    /// Calculated parameter frame damping, N s/m.
    pub const EQUIVALENT_FRAME_DAMPING: u32 = 67;
    /// Calculated parameter first undamped natural frequency, Hz.
    pub const FIRST_NATURAL_FREQUENCY: u32 = 68;
    /// Calculated parameter second undamped natural frequency, Hz.
    pub const SECOND_NATURAL_FREQUENCY: u32 = 69;
}

/// Default speed of the FMU: the EN 50318 reference case, as `PantographLumped`.
const DEFAULT_SPEED: f64 = 320.0 / 3.6;

/// Start of the input: the static contact force of the defaults at 320 km/h,
/// 70 + 0.00095·320² + 0.0017·320 − 0.2 N.
const START_CONTACT_FORCE: f64 = 167.624;

const fn parameter(offset: u32, name: &'static str, description: &'static str) -> Variable {
    Variable::float64(vr::FIRST_PARAMETER + offset, name, description).parameter()
}

const VARIABLES: &[Variable] = &[
    pantograph_interface::contact_force(START_CONTACT_FORCE),
    pantograph_interface::HEAD_POSITION,
    pantograph_interface::HEAD_VELOCITY,
    Variable::float64(vr::FRAME_ANGLE, "frame_angle", "rising angle alpha of the lower arm")
        .output().unit("rad").display_unit("deg"),
    Variable::float64(vr::FRAME_POSITION, "frame_position", "head joint E (top of the frame) displacement from its static position, up positive")
        .output().start_f64(0.0).unit("m"),
    parameter(0, "lower_arm_length", "lower arm A-C, seed l1 (design value)").start_f64(1.60).unit("m").min(ARM_LENGTH.min).max(ARM_LENGTH.max),
    parameter(1, "lower_link_length", "lower link B-D, seed l2 (design value)").start_f64(1.64).unit("m").min(ARM_LENGTH.min).max(ARM_LENGTH.max),
    parameter(2, "upper_arm_length", "upper arm C-E, seed l3 (design value)").start_f64(1.85).unit("m").min(ARM_LENGTH.min).max(ARM_LENGTH.max),
    parameter(3, "rod_cd_length", "rod C-D rigid with the upper arm, seed l4 (design value)").start_f64(0.30).unit("m").min(ROD_CD_LENGTH.min).max(ROD_CD_LENGTH.max),
    parameter(4, "rod_cd_angle", "fixed angle from the upper arm to rod CD, seed delta (design value 36 deg)").start_f64(0.6283185307179586).unit("rad").display_unit("deg"),
    parameter(5, "base_horizontal_offset", "B behind A, seed lf (design value)").start_f64(0.25).unit("m"),
    parameter(6, "base_vertical_offset", "B above A, seed le (design value)").start_f64(0.40).unit("m"),
    parameter(7, "lower_arm_mass", "lower arm mass, seed m1").start_f64(21.0).unit("kg").min(BODY_MASS.min).max(BODY_MASS.max),
    parameter(8, "lower_arm_inertia", "lower arm inertia about its centre of mass, seed J1").start_f64(4.48).unit("kg.m2").min(0.0),
    parameter(9, "lower_arm_centre_of_mass", "distance A-F to the lower arm centre of mass, seed l5").start_f64(0.75).unit("m").min(0.0),
    parameter(10, "lower_link_mass", "lower link mass, seed m2").start_f64(4.5).unit("kg").min(BODY_MASS.min).max(BODY_MASS.max),
    parameter(11, "lower_link_inertia", "lower link inertia about its centre of mass, seed J2").start_f64(1.01).unit("kg.m2").min(0.0),
    parameter(12, "lower_link_centre_of_mass", "distance B-G to the lower link centre of mass, seed l6").start_f64(0.82).unit("m").min(0.0),
    parameter(13, "upper_arm_mass", "upper arm mass with rod CD, seed m3").start_f64(12.0).unit("kg").min(BODY_MASS.min).max(BODY_MASS.max),
    parameter(14, "upper_arm_inertia", "upper arm inertia about its centre of mass, seed J3").start_f64(3.42).unit("kg.m2").min(0.0),
    parameter(15, "upper_arm_centre_of_mass", "distance C-P to the upper arm centre of mass, seed l7").start_f64(0.75).unit("m").min(0.0),
    parameter(16, "head_mass", "collector head mass, seed mh (DSA380 m1)").start_f64(7.12).unit("kg").min(HEAD_MASS.min).max(HEAD_MASS.max),
    parameter(17, "head_stiffness", "head suspension stiffness, seed kh (DSA380 k1)").start_f64(9430.0).unit("N/m").min(HEAD_STIFFNESS.min).max(HEAD_STIFFNESS.max),
    parameter(18, "head_damping", "head suspension damping, seed ch (DSA380 c1)").start_f64(0.0).unit("N.s/m").min(0.0),
    parameter(19, "damping_a", "rotational damping of joint A, seed CA (70 N s/m at the head, DSA380 c3)").start_f64(380.0).unit("N.m.s/rad").min(0.0),
    parameter(20, "damping_b", "rotational damping of joint B, seed CB").start_f64(2.0).unit("N.m.s/rad").min(0.0),
    parameter(21, "damping_c", "rotational damping of joint C, seed CC").start_f64(2.0).unit("N.m.s/rad").min(0.0),
    parameter(22, "damping_d", "rotational damping of joint D, seed CD").start_f64(2.0).unit("N.m.s/rad").min(0.0),
    parameter(23, "frame_stiffness", "equivalent roof stiffness of the frame at the working height (DSA380 k3); sets the uplift moment slope").start_f64(0.1).unit("N/m"),
    parameter(24, "static_force", "static contact force at the working height without wind (70 N, China); the uplift moment M0 follows").start_f64(70.0).unit("N").min(0.0),
    parameter(25, "working_height", "height of the head joint E above joint A in the static position").start_f64(1.5).unit("m").min(WORKING_HEIGHT.min).max(WORKING_HEIGHT.max),
    parameter(26, "speed", "train speed v for the aerodynamic uplift").start_f64(DEFAULT_SPEED).unit("m/s").display_unit("km/h").min(0.0),
    parameter(27, "aero_quadratic", "a2 in the head uplift a2 v^2 + a1 v + a0 (0.00095 N/(km/h)^2)").start_f64(0.00095 * 3.6 * 3.6).unit("N.s2/m2"),
    parameter(28, "aero_linear", "a1 in the head uplift (0.0017 N/(km/h))").start_f64(0.0017 * 3.6).unit("N.s/m"),
    parameter(29, "aero_constant", "a0 in the head uplift").start_f64(-0.2).unit("N"),
    parameter(30, "gravity", "gravitational acceleration").start_f64(9.81).unit("m/s2").min(0.0),
    parameter(31, "max_internal_step", "largest internal RK4 step").start_f64(1e-4).unit("s").min(MAX_INTERNAL_STEP.min).max(MAX_INTERNAL_STEP.max),
    Variable::float64(vr::STATIC_CONTACT_FORCE, "static_contact_force", "static_force + aerodynamic uplift: the contact force that holds the pantograph at its initial position")
        .calculated_parameter().unit("N"),
    Variable::float64(vr::UPLIFT_MOMENT, "uplift_moment", "static uplift moment M0 at joint A at the working height")
        .calculated_parameter().unit("N.m"),
    Variable::float64(vr::UPLIFT_MOMENT_STIFFNESS, "uplift_moment_stiffness", "slope k_u of the uplift moment M0 - k_u (alpha - alpha_w)")
        .calculated_parameter().unit("N.m/rad"),
    Variable::float64(vr::WORKING_ANGLE, "working_angle", "rising angle alpha_w at the working height")
        .calculated_parameter().unit("rad").display_unit("deg"),
    Variable::float64(vr::HEAD_LEVER, "head_lever", "Delta = dz_E/dalpha at the working height")
        .calculated_parameter().unit("m/rad"),
    Variable::float64(vr::EQUIVALENT_FRAME_MASS, "equivalent_frame_mass", "frame mass at the head joint h1/Delta^2 (lumped equivalent)")
        .calculated_parameter().unit("kg"),
    Variable::float64(vr::EQUIVALENT_FRAME_STIFFNESS, "equivalent_frame_stiffness", "frame roof stiffness from the linearisation (lumped equivalent)")
        .calculated_parameter().unit("N/m"),
    Variable::float64(vr::EQUIVALENT_FRAME_DAMPING, "equivalent_frame_damping", "frame roof damping c_J/Delta^2 (lumped equivalent)")
        .calculated_parameter().unit("N.s/m"),
    Variable::float64(vr::FIRST_NATURAL_FREQUENCY, "first_natural_frequency", "lower undamped natural frequency at the working height")
        .calculated_parameter().unit("Hz"),
    Variable::float64(vr::SECOND_NATURAL_FREQUENCY, "second_natural_frequency", "higher undamped natural frequency at the working height")
        .calculated_parameter().unit("Hz"),
];

const UNITS: &[Unit] = &[
    Unit::NEWTON,
    Unit::METRE,
    Unit::METRE_PER_SECOND,
    Unit::si("m/s2", 0, 1, -2),
    Unit {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
        display_units: &[DisplayUnit {
            name: "deg",
            factor: 180.0 / std::f64::consts::PI,
            offset: 0.0,
        }],
    },
    Unit::si("kg", 1, 0, 0),
    Unit::si("kg.m2", 1, 2, 0),
    Unit::si("N.m", 1, 2, -2),
    Unit {
        name: "N.m/rad",
        kg: 1,
        m: 2,
        s: -2,
        rad: -1,
        display_units: &[],
    },
    Unit {
        name: "N.m.s/rad",
        kg: 1,
        m: 2,
        s: -1,
        rad: -1,
        display_units: &[],
    },
    Unit {
        name: "m/rad",
        kg: 0,
        m: 1,
        s: 0,
        rad: -1,
        display_units: &[],
    },
    Unit::si("N/m", 1, 0, -2),
    Unit::si("N.s/m", 1, 0, -1),
    Unit::si("N.s2/m2", 1, -1, 0),
    Unit::si("s", 0, 0, 1),
    Unit::si("Hz", 0, 0, -1),
];

/// The FMU model: parameters until initialisation, then the running pantograph.
#[derive(Debug, Clone)]
pub struct PantographMultibodyFmu {
    parameters: PantographParameters,
    contact_force: f64,
    pantograph: Option<MultibodyPantograph>,
}

/// The FMU state: parameters, input and (after initialisation) the pantograph's snapshot. The
/// static set-up is rebuilt from the parameters on restore (it is deterministic).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PantographMultibodyFmuState {
    parameters: PantographParameters,
    contact_force: f64,
    pantograph: Option<Snapshot>,
}

fn fmu_defaults() -> PantographParameters {
    PantographParameters {
        speed: DEFAULT_SPEED,
        ..PantographParameters::default()
    }
}

fn invalid(name: &str, reason: impl ToString) -> ModelError {
    ModelError::InvalidValue {
        name: name.to_owned(),
        reason: reason.to_string(),
    }
}

/// The parameter field behind a value reference.
fn parameter_slot(p: &mut PantographParameters, vr: ValueReference) -> Option<&mut f64> {
    {
        let offset = vr.checked_sub(vr::FIRST_PARAMETER)?;
        Some(match offset {
            0 => &mut p.lower_arm_length,
            1 => &mut p.lower_link_length,
            2 => &mut p.upper_arm_length,
            3 => &mut p.rod_cd_length,
            4 => &mut p.rod_cd_angle,
            5 => &mut p.base_horizontal_offset,
            6 => &mut p.base_vertical_offset,
            7 => &mut p.lower_arm_mass,
            8 => &mut p.lower_arm_inertia,
            9 => &mut p.lower_arm_centre_of_mass,
            10 => &mut p.lower_link_mass,
            11 => &mut p.lower_link_inertia,
            12 => &mut p.lower_link_centre_of_mass,
            13 => &mut p.upper_arm_mass,
            14 => &mut p.upper_arm_inertia,
            15 => &mut p.upper_arm_centre_of_mass,
            16 => &mut p.head_mass,
            17 => &mut p.head_stiffness,
            18 => &mut p.head_damping,
            19 => &mut p.damping_a,
            20 => &mut p.damping_b,
            21 => &mut p.damping_c,
            22 => &mut p.damping_d,
            23 => &mut p.frame_stiffness,
            24 => &mut p.static_force,
            25 => &mut p.working_height,
            26 => &mut p.speed,
            27 => &mut p.aero_quadratic,
            28 => &mut p.aero_linear,
            29 => &mut p.aero_constant,
            30 => &mut p.gravity,
            31 => &mut p.max_internal_step,
            _ => return None,
        })
    }
}

impl PantographMultibodyFmu {
    /// The set-up and linearisation of the current parameters (built or not yet built).
    fn static_analysis(&self) -> Result<(StaticSetup, Linearisation), ModelError> {
        let setup = match &self.pantograph {
            Some(pantograph) => *pantograph.setup(),
            None => {
                self.parameters
                    .validate()
                    .map_err(|e| invalid("parameters", e))?;
                StaticSetup::try_new(&self.parameters).map_err(|e| invalid("parameters", e))?
            }
        };
        let linear = Linearisation::try_at(&self.parameters, &setup.preload, &setup.equilibrium)
            .map_err(|e| invalid("parameters", e))?;
        Ok((setup, linear))
    }

    fn calculated(&self, vr: ValueReference) -> Result<f64, ModelError> {
        if vr == vr::STATIC_CONTACT_FORCE {
            return Ok(self.parameters.equilibrium_contact_force());
        }
        let (setup, linear) = self.static_analysis()?;
        let lumped = linear.lumped_equivalent(&self.parameters);
        let [first, second] = linear.natural_frequencies();
        Ok(match vr {
            vr::UPLIFT_MOMENT => setup.preload.uplift_moment,
            vr::UPLIFT_MOMENT_STIFFNESS => setup.preload.uplift_moment_stiffness,
            vr::WORKING_ANGLE => setup.working_angle,
            vr::HEAD_LEVER => lumped.head_lever,
            vr::EQUIVALENT_FRAME_MASS => lumped.frame_mass,
            vr::EQUIVALENT_FRAME_STIFFNESS => lumped.frame_stiffness,
            vr::EQUIVALENT_FRAME_DAMPING => lumped.frame_damping,
            vr::FIRST_NATURAL_FREQUENCY => first,
            vr::SECOND_NATURAL_FREQUENCY => second,
            _ => return Err(ModelError::UnknownValueReference(vr)),
        })
    }
}

impl Model for PantographMultibodyFmu {
    const MODEL_IDENTIFIER: &'static str = "PantographMultibody";
    const DESCRIPTION: &'static str = "Multibody pantograph: four-bar frame (rising angle) and collector head on a spring-damper, Lagrange equations with exact loop closure, RK4 sub-steps for a held contact force";
    const VARIABLES: &'static [Variable] = VARIABLES;
    const UNITS: &'static [Unit] = UNITS;
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
        start_time: 0.0,
        stop_time: 2.0,
        step_size: 5e-4,
    };
    type State = PantographMultibodyFmuState;

    fn instantiate(_resources: Option<&Path>) -> Result<Self, ModelError> {
        Ok(PantographMultibodyFmu {
            contact_force: START_CONTACT_FORCE,
            parameters: fmu_defaults(),
            pantograph: None,
        })
    }

    fn get_f64(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let pantograph = self.pantograph.as_ref();
        match vr {
            vr::CONTACT_FORCE => Ok(self.contact_force),
            vr::HEAD_POSITION => Ok(pantograph.map_or(0.0, MultibodyPantograph::head_position)),
            vr::HEAD_VELOCITY => Ok(pantograph.map_or(0.0, MultibodyPantograph::head_velocity)),
            vr::FRAME_POSITION => match pantograph {
                Some(p) => p
                    .frame_position()
                    .map_err(|e| ModelError::Failed(e.to_string())),
                None => Ok(0.0),
            },
            vr::FRAME_ANGLE => match pantograph {
                Some(p) => Ok(p.frame_angle()),
                None => self.calculated(vr::WORKING_ANGLE),
            },
            vr::STATIC_CONTACT_FORCE..=vr::SECOND_NATURAL_FREQUENCY => self.calculated(vr),
            _ => parameter_slot(&mut self.parameters.clone(), vr)
                .map(|slot| *slot)
                .ok_or(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_f64(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        if vr == vr::CONTACT_FORCE {
            self.contact_force = value;
            return Ok(());
        }
        let slot = parameter_slot(&mut self.parameters, vr)
            .ok_or(ModelError::UnknownValueReference(vr))?;
        *slot = value;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        let pantograph = MultibodyPantograph::try_new(self.parameters.clone())
            .map_err(|e| invalid("parameters", e))?;
        self.pantograph = Some(pantograph);
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64) -> Result<StepOutcome, ModelError> {
        let Some(pantograph) = self.pantograph.as_mut() else {
            return Err(ModelError::Failed("not initialised".to_owned()));
        };
        pantograph
            .step(step, self.contact_force)
            .map_err(|e| match e {
                // A smaller step would pass: not a discard but a step the model refuses.
                StepError::TooManySubsteps { .. } => invalid("communication step", e),
                _ => ModelError::StepDiscarded(e.to_string()),
            })?;
        Ok(StepOutcome::Completed)
    }

    fn save_state(&self) -> PantographMultibodyFmuState {
        PantographMultibodyFmuState {
            parameters: self.parameters.clone(),
            contact_force: self.contact_force,
            pantograph: self.pantograph.as_ref().map(MultibodyPantograph::snapshot),
        }
    }

    fn restore_state(&mut self, state: &PantographMultibodyFmuState) -> Result<(), ModelError> {
        let pantograph = match &state.pantograph {
            Some(snapshot) => {
                let mut pantograph = MultibodyPantograph::try_new(state.parameters.clone())
                    .map_err(|e| invalid("FMU state", e))?;
                pantograph.restore(*snapshot);
                Some(pantograph)
            }
            None => None,
        };
        self.parameters = state.parameters.clone();
        self.contact_force = state.contact_force;
        self.pantograph = pantograph;
        Ok(())
    }
}

fmi_export::export_fmu!(PantographMultibodyFmu);

#[cfg(test)]
mod tests;
