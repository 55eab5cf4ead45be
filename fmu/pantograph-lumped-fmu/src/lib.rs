//! The `PantographLumped` FMU: the variable table and the [`Model`] adapter over
//! [`ThreeMassPantograph`]. Pantograph interface of the design (crate `pantograph-interface`:
//! input `contact_force`, outputs `head_position` and `head_velocity`), plus each mass's
//! position.

use std::path::Path;

use fmi_export::{
    DefaultExperiment, Model, ModelError, StepOutcome, Unit, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

use pantograph_lumped::pantograph::{PantographState, ThreeMassPantograph};
use pantograph_lumped::parameters::{MIN_MASS, PantographParameters};

/// Value references (stable: the token and the XML depend on them).
pub mod vr {
    pub use pantograph_interface::vr::{CONTACT_FORCE, HEAD_POSITION, HEAD_VELOCITY};

    /// Output: m1 (lower frame) displacement, m.
    pub const M1_POSITION: u32 = 4;
    /// Output: m2 (upper frame) displacement, m.
    pub const M2_POSITION: u32 = 5;
    /// Output: m3 (head) displacement, m (same value as `head_position`).
    pub const M3_POSITION: u32 = 6;
    /// Parameters m1, m2, m3, kg.
    pub const MASS: [u32; 3] = [10, 11, 12];
    /// Parameters k1, k2, k3, N/m.
    pub const STIFFNESS: [u32; 3] = [13, 14, 15];
    /// Parameters c1, c2, c3, N s/m.
    pub const DAMPING: [u32; 3] = [16, 17, 18];
    /// Parameter F0, N.
    pub const STATIC_FORCE: u32 = 20;
    /// Parameter c_a, N s²/m².
    pub const AERO_COEFFICIENT: u32 = 21;
    /// Parameter v, m/s.
    pub const SPEED: u32 = 22;
    /// Calculated parameter F0 + c_a v², N.
    pub const STATIC_CONTACT_FORCE: u32 = 23;
}

const DEFAULTS: PantographParameters = PantographParameters::REFERENCE;

const VARIABLES: &[Variable] = &[
    pantograph_interface::contact_force(169.0),
    pantograph_interface::HEAD_POSITION,
    pantograph_interface::HEAD_VELOCITY,
    Variable::float64(
        vr::M1_POSITION,
        "m1_position",
        "lower frame mass m1 displacement from its static position, up positive",
    )
    .output()
    .start_f64(0.0)
    .unit("m"),
    Variable::float64(
        vr::M2_POSITION,
        "m2_position",
        "upper frame mass m2 displacement from its static position, up positive",
    )
    .output()
    .start_f64(0.0)
    .unit("m"),
    Variable::float64(
        vr::M3_POSITION,
        "m3_position",
        "head mass m3 displacement from its static position, up positive",
    )
    .output()
    .start_f64(0.0)
    .unit("m"),
    Variable::float64(
        vr::MASS[0],
        "m1",
        "lower frame mass (EN 50318 reference: 6 kg)",
    )
    .parameter()
    .start_f64(DEFAULTS.masses[0])
    .unit("kg")
    .min(MIN_MASS),
    Variable::float64(
        vr::MASS[1],
        "m2",
        "upper frame mass (EN 50318 reference: 9 kg)",
    )
    .parameter()
    .start_f64(DEFAULTS.masses[1])
    .unit("kg")
    .min(MIN_MASS),
    Variable::float64(
        vr::MASS[2],
        "m3",
        "collector head mass (EN 50318 reference: 7.5 kg)",
    )
    .parameter()
    .start_f64(DEFAULTS.masses[2])
    .unit("kg")
    .min(MIN_MASS),
    Variable::float64(
        vr::STIFFNESS[0],
        "k1",
        "roof to m1 stiffness (EN 50318 reference: 160 N/m)",
    )
    .parameter()
    .start_f64(DEFAULTS.stiffnesses[0])
    .unit("N/m")
    .min(0.0),
    Variable::float64(
        vr::STIFFNESS[1],
        "k2",
        "m1 to m2 stiffness (EN 50318 reference: 15500 N/m)",
    )
    .parameter()
    .start_f64(DEFAULTS.stiffnesses[1])
    .unit("N/m")
    .min(0.0),
    Variable::float64(
        vr::STIFFNESS[2],
        "k3",
        "m2 to head stiffness (EN 50318 reference: 7000 N/m)",
    )
    .parameter()
    .start_f64(DEFAULTS.stiffnesses[2])
    .unit("N/m")
    .min(0.0),
    Variable::float64(
        vr::DAMPING[0],
        "c1",
        "roof to m1 damping (unknown in the sources; 100 is the recalled benchmark value)",
    )
    .parameter()
    .start_f64(DEFAULTS.dampings[0])
    .unit("N.s/m")
    .min(0.0),
    Variable::float64(
        vr::DAMPING[1],
        "c2",
        "m1 to m2 damping (unknown in the sources; 0 is the recalled benchmark value)",
    )
    .parameter()
    .start_f64(DEFAULTS.dampings[1])
    .unit("N.s/m")
    .min(0.0),
    Variable::float64(
        vr::DAMPING[2],
        "c3",
        "m2 to head damping (unknown in the sources; 0 is the recalled benchmark value)",
    )
    .parameter()
    .start_f64(DEFAULTS.dampings[2])
    .unit("N.s/m")
    .min(0.0),
    Variable::float64(
        vr::STATIC_FORCE,
        "static_force",
        "static uplift F0 on m1 (unknown in the sources; 169 N gives the 320 km/h target mean)",
    )
    .parameter()
    .start_f64(DEFAULTS.static_force)
    .unit("N")
    .min(0.0),
    Variable::float64(
        vr::AERO_COEFFICIENT,
        "aero_coefficient",
        "aerodynamic uplift coefficient c_a in F0 + c_a v^2",
    )
    .parameter()
    .start_f64(DEFAULTS.aero_coefficient)
    .unit("kg/m"),
    Variable::float64(
        vr::SPEED,
        "speed",
        "train speed v for the aerodynamic uplift",
    )
    .parameter()
    .start_f64(DEFAULTS.speed)
    .unit("m/s")
    .display_unit("km/h")
    .min(0.0),
    Variable::float64(
        vr::STATIC_CONTACT_FORCE,
        "static_contact_force",
        "F0 + c_a v^2: the contact force that holds the pantograph at its initial position",
    )
    .calculated_parameter()
    .unit("N"),
];

const UNITS: &[Unit] = &[
    Unit::NEWTON,
    Unit::METRE,
    Unit::METRE_PER_SECOND,
    Unit::si("kg", 1, 0, 0),
    Unit::si("N/m", 1, 0, -2),
    Unit::si("N.s/m", 1, 0, -1),
    Unit::si("kg/m", 1, -1, 0),
];

/// The FMU model: parameters until initialisation, then the running pantograph.
#[derive(Debug, Clone)]
pub struct PantographLumpedFmu {
    parameters: PantographParameters,
    contact_force: f64,
    pantograph: Option<ThreeMassPantograph>,
}

/// The FMU state: parameters, input and (after initialisation) the pantograph state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PantographLumpedFmuState {
    parameters: PantographParameters,
    contact_force: f64,
    pantograph: Option<PantographState>,
}

/// A parameter field of [`PantographParameters`], found by value reference.
fn parameter_field(
    parameters: &mut PantographParameters,
    reference: ValueReference,
) -> Option<&mut f64> {
    let p = parameters;
    let index_in = |refs: &[u32; 3]| refs.iter().position(|&r| r == reference);
    if let Some(i) = index_in(&vr::MASS) {
        return Some(&mut p.masses[i]);
    }
    if let Some(i) = index_in(&vr::STIFFNESS) {
        return Some(&mut p.stiffnesses[i]);
    }
    if let Some(i) = index_in(&vr::DAMPING) {
        return Some(&mut p.dampings[i]);
    }
    match reference {
        vr::STATIC_FORCE => Some(&mut p.static_force),
        vr::AERO_COEFFICIENT => Some(&mut p.aero_coefficient),
        vr::SPEED => Some(&mut p.speed),
        _ => None,
    }
}

impl Model for PantographLumpedFmu {
    const MODEL_IDENTIFIER: &'static str = "PantographLumped";
    const DESCRIPTION: &'static str = "EN 50318 reference pantograph: three lumped masses, exact integration for a held contact force";
    const VARIABLES: &'static [Variable] = VARIABLES;
    const UNITS: &'static [Unit] = UNITS;
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
        start_time: 0.0,
        stop_time: 2.0,
        step_size: 5e-4,
    };
    type State = PantographLumpedFmuState;

    fn instantiate(_resources: Option<&Path>) -> Result<Self, ModelError> {
        Ok(PantographLumpedFmu {
            parameters: DEFAULTS,
            contact_force: DEFAULTS.static_contact_force(),
            pantograph: None,
        })
    }

    fn get_f64(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let position = |i: usize| self.pantograph.as_ref().map_or(0.0, |p| p.position(i));
        let mut parameters = self.parameters;
        Ok(match vr {
            vr::CONTACT_FORCE => self.contact_force,
            vr::HEAD_POSITION | vr::M3_POSITION => position(2),
            vr::HEAD_VELOCITY => self.pantograph.as_ref().map_or(0.0, |p| p.head_velocity()),
            vr::M1_POSITION => position(0),
            vr::M2_POSITION => position(1),
            vr::STATIC_CONTACT_FORCE => self.parameters.static_contact_force(),
            _ => *parameter_field(&mut parameters, vr)
                .ok_or(ModelError::UnknownValueReference(vr))?,
        })
    }

    fn set_f64(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        if vr == vr::CONTACT_FORCE {
            self.contact_force = value;
            return Ok(());
        }
        let slot = parameter_field(&mut self.parameters, vr)
            .ok_or(ModelError::UnknownValueReference(vr))?;
        *slot = value;
        Ok(())
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        let pantograph = ThreeMassPantograph::try_new(self.parameters).map_err(|e| {
            ModelError::InvalidValue {
                name: "parameters".to_owned(),
                reason: e.to_string(),
            }
        })?;
        self.pantograph = Some(pantograph);
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64) -> Result<StepOutcome, ModelError> {
        let Some(pantograph) = self.pantograph.as_mut() else {
            return Err(ModelError::Failed("not initialised".to_owned()));
        };
        pantograph.set_contact_force(self.contact_force);
        pantograph
            .step(step)
            .map_err(|e| ModelError::StepDiscarded(e.to_string()))?;
        Ok(StepOutcome::Completed)
    }

    fn save_state(&self) -> PantographLumpedFmuState {
        PantographLumpedFmuState {
            parameters: self.parameters,
            contact_force: self.contact_force,
            pantograph: self.pantograph.as_ref().map(ThreeMassPantograph::save),
        }
    }

    fn restore_state(&mut self, state: &PantographLumpedFmuState) -> Result<(), ModelError> {
        let pantograph = match &state.pantograph {
            Some(saved) => Some(ThreeMassPantograph::from_state(saved).map_err(|e| {
                ModelError::InvalidValue {
                    name: "FMU state".to_owned(),
                    reason: e.to_string(),
                }
            })?),
            None => None,
        };
        self.parameters = state.parameters;
        self.contact_force = state.contact_force;
        self.pantograph = pantograph;
        Ok(())
    }
}

fmi_export::export_fmu!(PantographLumpedFmu);
