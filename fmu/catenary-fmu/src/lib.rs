//! The `Catenary` FMU: the variable table and the [`Model`] adapter over
//! [`CatenarySimulation`]. A crate of its own, so that the catenary rlib exports no FMI
//! symbols and links beside a pantograph crate in a monolithic run. Interface: per pantograph
//! (1-based, `pantograph[1]` leads, up to [`MAX_PANTOGRAPHS`]) inputs `head_position` and
//! `head_velocity`, outputs `contact_force`, `wire_height` and `x`; per support (up to
//! [`MAX_SUPPORTS`]) outputs `x` and `uplift`; parameters `line`, `speed`,
//! `pantograph_count`, `pantograph[i].offset` (absolute track x of the contact point at the
//! start time; pantograph[1] leads, so the offsets decrease), `pantograph[i].static_force`,
//! `contact_stiffness`, tension overrides, Rayleigh damping, the internal `time_step`, the catenary
//! `model` (`nonlinear`, the default, `linearised` or `split`) and the nonlinear model's
//! `newton_relative_tolerance`.
//!
//! `exit_initialization` builds the line and its static equilibrium under the static contact
//! forces (so a run starts without a transient); `do_step` runs whole internal steps with each
//! head extrapolated linearly from its position and velocity at the communication point.

#![warn(missing_docs)]

use std::path::Path;

use fmi_export::{
    DefaultExperiment, Model, ModelError, StepOutcome, Unit, ValueReference, Variable,
};
use serde::{Deserialize, Serialize};

use catenary::line::resolve_line;
use catenary::parameters::{self, CatenaryParameters};
use catenary::simulation::{
    CatenaryModel, CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig,
    SimulationError, SimulationState,
};

/// Largest number of pantographs.
pub const MAX_PANTOGRAPHS: usize = 4;
/// Largest number of supports with outputs.
pub const MAX_SUPPORTS: usize = 64;
/// Most internal steps one `do_step` runs (5 s of model time at the default 0.5 ms
/// `time_step`; on the EN 50318 line about 30 s of wall time on one core). FMI gives a host no
/// way to interrupt a `doStep`, so a longer communication step is refused with fmiError
/// instead of running for hours; split it.
pub const MAX_INTERNAL_STEPS_PER_DO_STEP: u64 = 10_000;

/// Value references (stable: the token and the XML depend on them).
pub mod vr {
    /// Train speed, m/s.
    pub const SPEED: u32 = 1;
    /// Number of pantographs (Int32).
    pub const PANTOGRAPH_COUNT: u32 = 2;
    /// Penalty contact stiffness, N/m.
    pub const CONTACT_STIFFNESS: u32 = 3;
    /// Line name or path (String).
    pub const LINE: u32 = 4;
    /// Contact-wire tension override, N (0 = line value).
    pub const CONTACT_WIRE_TENSION: u32 = 5;
    /// Messenger-wire tension override, N (0 = line value).
    pub const MESSENGER_WIRE_TENSION: u32 = 6;
    /// Rayleigh α, 1/s.
    pub const RAYLEIGH_ALPHA: u32 = 7;
    /// Rayleigh β, s.
    pub const RAYLEIGH_BETA: u32 = 8;
    /// Internal time step, s.
    pub const TIME_STEP: u32 = 9;
    /// Number of supports of the line (Int32 output).
    pub const SUPPORT_COUNT: u32 = 10;
    /// Catenary model (String): `nonlinear`, `linearised` or `split`.
    pub const MODEL: u32 = 11;
    /// Relative Newton tolerance of the nonlinear model (dimensionless).
    pub const NEWTON_RELATIVE_TOLERANCE: u32 = 12;
    /// First pantograph block; pantograph i (0-based) uses `PANTOGRAPH + 10 i + k`.
    pub const PANTOGRAPH: u32 = 100;
    /// Offsets inside a pantograph block.
    pub const OFFSET: u32 = 0;
    /// Static force offset in the block.
    pub const STATIC_FORCE: u32 = 1;
    /// Head position offset in the block.
    pub const HEAD_POSITION: u32 = 2;
    /// Head velocity offset in the block.
    pub const HEAD_VELOCITY: u32 = 3;
    /// Contact force offset in the block.
    pub const CONTACT_FORCE: u32 = 4;
    /// Wire height offset in the block.
    pub const WIRE_HEIGHT: u32 = 5;
    /// Contact-point x offset in the block.
    pub const X: u32 = 6;
    /// First support block; support j (0-based) uses `SUPPORT + 2 j` (x) and `+ 1` (uplift).
    pub const SUPPORT: u32 = 1000;
}

/// The variable of a catenary parameter: description, start, unit and range from
/// `catenary::parameters`, so that the model description declares, and the FMI glue enforces on
/// `set`, the range the simulation checks. An unbounded side (`f64::MIN` / `f64::MAX`) is not
/// declared, nor the unit of a dimensionless parameter (`"1"`).
const fn real_parameter(
    vr: ValueReference,
    name: &'static str,
    p: parameters::RealParameter,
) -> Variable {
    let mut variable = Variable::float64(vr, name, p.description)
        .parameter()
        .start_f64(p.default);
    if !matches!(p.unit.as_bytes(), b"1") {
        variable = variable.unit(p.unit);
    }
    if p.min > f64::MIN {
        variable = variable.min(p.min);
    }
    if p.max < f64::MAX {
        variable = variable.max(p.max);
    }
    variable
}

macro_rules! pantograph_variables {
    ($($i:literal => $b:expr),*) => {
        [$(
            real_parameter($b + vr::OFFSET, concat!("pantograph[", $i, "].offset"),
                parameters::OFFSET),
            real_parameter($b + vr::STATIC_FORCE, concat!("pantograph[", $i, "].static_force"),
                parameters::STATIC_FORCE),
            Variable::float64($b + vr::HEAD_POSITION, concat!("pantograph[", $i, "].head_position"),
                "collector head displacement from its initial static position, up positive")
                .input().start_f64(0.0).unit("m"),
            Variable::float64($b + vr::HEAD_VELOCITY, concat!("pantograph[", $i, "].head_velocity"),
                "collector head velocity (extrapolation inside the step)")
                .input().start_f64(0.0).unit("m/s"),
            Variable::float64($b + vr::CONTACT_FORCE, concat!("pantograph[", $i, "].contact_force"),
                "penalty contact force, positive when the wire pushes the collector down")
                .output().unit("N"),
            Variable::float64($b + vr::WIRE_HEIGHT, concat!("pantograph[", $i, "].wire_height"),
                "contact-wire height at the contact point")
                .output().unit("m"),
            Variable::float64($b + vr::X, concat!("pantograph[", $i, "].x"),
                "design x of the contact point")
                .output().unit("m"),
        )*]
    };
}

macro_rules! support_variables {
    ($($j:literal => $b:expr),*) => {
        [$(
            Variable::float64($b, concat!("support[", $j, "].x"),
                "x of the support (0 beyond support_count)").output().unit("m"),
            Variable::float64($b + 1, concat!("support[", $j, "].uplift"),
                "contact-wire uplift at the support from the static equilibrium, up positive (0 beyond support_count)")
                .output().unit("m"),
        )*]
    };
}

const GLOBAL_VARIABLES: [Variable; 12] = [
    real_parameter(vr::SPEED, parameters::SPEED.name, parameters::SPEED).display_unit("km/h"),
    Variable::int32(
        vr::PANTOGRAPH_COUNT,
        "pantograph_count",
        "number of pantographs in use (pantograph[1] leads)",
    )
    .parameter()
    .start_i32(1)
    .min(1.0)
    .max(MAX_PANTOGRAPHS as f64),
    real_parameter(
        vr::CONTACT_STIFFNESS,
        parameters::CONTACT_STIFFNESS.name,
        parameters::CONTACT_STIFFNESS,
    ),
    Variable::string(
        vr::LINE,
        "line",
        "line: a built-in name (en50318, single-wire) or a path to a line TOML file",
    )
    .parameter()
    .start_str(parameters::DEFAULT_LINE),
    real_parameter(
        vr::CONTACT_WIRE_TENSION,
        parameters::CONTACT_WIRE_TENSION.name,
        parameters::CONTACT_WIRE_TENSION,
    ),
    real_parameter(
        vr::MESSENGER_WIRE_TENSION,
        parameters::MESSENGER_WIRE_TENSION.name,
        parameters::MESSENGER_WIRE_TENSION,
    ),
    real_parameter(
        vr::RAYLEIGH_ALPHA,
        parameters::RAYLEIGH_ALPHA.name,
        parameters::RAYLEIGH_ALPHA,
    ),
    real_parameter(
        vr::RAYLEIGH_BETA,
        parameters::RAYLEIGH_BETA.name,
        parameters::RAYLEIGH_BETA,
    ),
    real_parameter(
        vr::TIME_STEP,
        parameters::TIME_STEP.name,
        parameters::TIME_STEP,
    ),
    Variable::int32(
        vr::SUPPORT_COUNT,
        "support_count",
        "number of supports of the line (support[j] outputs beyond it are 0)",
    )
    .output(),
    Variable::string(
        vr::MODEL,
        parameters::MODEL,
        "catenary model: nonlinear (default: the full ANCF model, Newton every step, the reference), linearised (constant matrices about the static equilibrium, contacts and slack droppers as local corrections) or split (the nonlinear model through the linearised matrices: the nonlinear remainder as a predictor and one corrector a step, the contact-wire elements at a collector and the nearby steady arms exact); their accuracy against nonlinear is in the readme",
    )
    .parameter()
    .start_str(parameters::DEFAULT_MODEL.name()),
    real_parameter(
        vr::NEWTON_RELATIVE_TOLERANCE,
        parameters::NEWTON_RELATIVE_TOLERANCE.name,
        parameters::NEWTON_RELATIVE_TOLERANCE,
    ),
];

const PANTOGRAPH_VARIABLES: [Variable; 7 * MAX_PANTOGRAPHS] = pantograph_variables!(
    1 => vr::PANTOGRAPH, 2 => vr::PANTOGRAPH + 10, 3 => vr::PANTOGRAPH + 20, 4 => vr::PANTOGRAPH + 30
);

// A const, not a static: the const fn `all_variables` reads it at compile time.
#[allow(clippy::large_const_arrays)]
const SUPPORT_VARIABLES: [Variable; 2 * MAX_SUPPORTS] = support_variables!(
    1 => vr::SUPPORT, 2 => vr::SUPPORT + 2, 3 => vr::SUPPORT + 4, 4 => vr::SUPPORT + 6,
    5 => vr::SUPPORT + 8, 6 => vr::SUPPORT + 10, 7 => vr::SUPPORT + 12, 8 => vr::SUPPORT + 14,
    9 => vr::SUPPORT + 16, 10 => vr::SUPPORT + 18, 11 => vr::SUPPORT + 20, 12 => vr::SUPPORT + 22,
    13 => vr::SUPPORT + 24, 14 => vr::SUPPORT + 26, 15 => vr::SUPPORT + 28, 16 => vr::SUPPORT + 30,
    17 => vr::SUPPORT + 32, 18 => vr::SUPPORT + 34, 19 => vr::SUPPORT + 36, 20 => vr::SUPPORT + 38,
    21 => vr::SUPPORT + 40, 22 => vr::SUPPORT + 42, 23 => vr::SUPPORT + 44, 24 => vr::SUPPORT + 46,
    25 => vr::SUPPORT + 48, 26 => vr::SUPPORT + 50, 27 => vr::SUPPORT + 52, 28 => vr::SUPPORT + 54,
    29 => vr::SUPPORT + 56, 30 => vr::SUPPORT + 58, 31 => vr::SUPPORT + 60, 32 => vr::SUPPORT + 62,
    33 => vr::SUPPORT + 64, 34 => vr::SUPPORT + 66, 35 => vr::SUPPORT + 68, 36 => vr::SUPPORT + 70,
    37 => vr::SUPPORT + 72, 38 => vr::SUPPORT + 74, 39 => vr::SUPPORT + 76, 40 => vr::SUPPORT + 78,
    41 => vr::SUPPORT + 80, 42 => vr::SUPPORT + 82, 43 => vr::SUPPORT + 84, 44 => vr::SUPPORT + 86,
    45 => vr::SUPPORT + 88, 46 => vr::SUPPORT + 90, 47 => vr::SUPPORT + 92, 48 => vr::SUPPORT + 94,
    49 => vr::SUPPORT + 96, 50 => vr::SUPPORT + 98, 51 => vr::SUPPORT + 100, 52 => vr::SUPPORT + 102,
    53 => vr::SUPPORT + 104, 54 => vr::SUPPORT + 106, 55 => vr::SUPPORT + 108, 56 => vr::SUPPORT + 110,
    57 => vr::SUPPORT + 112, 58 => vr::SUPPORT + 114, 59 => vr::SUPPORT + 116, 60 => vr::SUPPORT + 118,
    61 => vr::SUPPORT + 120, 62 => vr::SUPPORT + 122, 63 => vr::SUPPORT + 124, 64 => vr::SUPPORT + 126
);

const VARIABLE_COUNT: usize = GLOBAL_VARIABLES.len() + 7 * MAX_PANTOGRAPHS + 2 * MAX_SUPPORTS;

const fn all_variables() -> [Variable; VARIABLE_COUNT] {
    let mut out = [GLOBAL_VARIABLES[0]; VARIABLE_COUNT];
    let mut k = 0;
    while k < GLOBAL_VARIABLES.len() {
        out[k] = GLOBAL_VARIABLES[k];
        k += 1;
    }
    let mut p = 0;
    while p < PANTOGRAPH_VARIABLES.len() {
        out[k] = PANTOGRAPH_VARIABLES[p];
        k += 1;
        p += 1;
    }
    let mut s = 0;
    while s < SUPPORT_VARIABLES.len() {
        out[k] = SUPPORT_VARIABLES[s];
        k += 1;
        s += 1;
    }
    out
}

const VARIABLES: &[Variable] = &all_variables();

const UNITS: &[Unit] = &[
    Unit::NEWTON,
    Unit::METRE,
    Unit::METRE_PER_SECOND,
    Unit::si("N/m", 1, 0, -2),
    Unit::si("1/s", 0, 0, -1),
    Unit::si("s", 0, 0, 1),
];

/// Parameters and inputs: everything settable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CatenarySettings {
    /// The catenary-wide parameters (`catenary::parameters`: defaults, units, ranges).
    parameters: CatenaryParameters,
    pantograph_count: i32,
    offsets: [f64; MAX_PANTOGRAPHS],
    static_forces: [f64; MAX_PANTOGRAPHS],
    heads: [(f64, f64); MAX_PANTOGRAPHS],
}

impl Default for CatenarySettings {
    fn default() -> Self {
        Self {
            parameters: CatenaryParameters::default(),
            pantograph_count: 1,
            offsets: [parameters::OFFSET.default; MAX_PANTOGRAPHS],
            static_forces: [parameters::STATIC_FORCE.default; MAX_PANTOGRAPHS],
            heads: [(0.0, 0.0); MAX_PANTOGRAPHS],
        }
    }
}

/// The FMU state: settings plus the simulation snapshot once initialised.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CatenaryFmuState {
    settings: CatenarySettings,
    simulation: Option<SimulationState>,
}

/// The Catenary FMU model.
pub struct CatenaryFmu {
    settings: CatenarySettings,
    /// Settings the simulation was built from.
    built_from: Option<CatenarySettings>,
    simulation: Option<CatenarySimulation>,
    uplifts: Vec<f64>,
}

fn invalid(name: impl Into<String>, reason: impl Into<String>) -> ModelError {
    ModelError::InvalidValue {
        name: name.into(),
        reason: reason.into(),
    }
}

/// The variable a set-up error is about, for the FMU log.
fn setup_error(error: SimulationError) -> ModelError {
    let name = match &error {
        SimulationError::Line(_)
        | SimulationError::Analysis(catenary::analysis::AnalysisError::Mesh(_)) => {
            "line".to_string()
        }
        SimulationError::Supercritical { .. } => "speed".to_string(),
        SimulationError::Parameter { name, .. } => (*name).to_string(),
        SimulationError::Pantograph { index, .. } => format!("pantograph[{index}].offset"),
        _ => "parameters".to_string(),
    };
    invalid(name, error.to_string())
}

impl CatenarySettings {
    fn config(&self) -> Result<SimulationConfig, ModelError> {
        let line =
            resolve_line(&self.parameters.line).map_err(|e| invalid("line", e.to_string()))?;
        let count = self.pantograph_count;
        if !(1..=MAX_PANTOGRAPHS as i32).contains(&count) {
            return Err(invalid(
                "pantograph_count",
                format!("must be 1 to {MAX_PANTOGRAPHS}, got {count}"),
            ));
        }
        let count = count as usize;
        for i in 1..count {
            let (ahead, this) = (self.offsets[i - 1], self.offsets[i]);
            if this.partial_cmp(&ahead) != Some(std::cmp::Ordering::Less) {
                return Err(invalid(
                    format!("pantograph[{}].offset", i + 1),
                    format!(
                        "{this} m is not behind pantograph[{i}].offset = {ahead} m: offsets are \
                         absolute track x at the start time and pantograph[1] leads, so they \
                         must decrease"
                    ),
                ));
            }
        }
        let placements = (0..count)
            .map(|i| PantographPlacement {
                x0: self.offsets[i],
                static_force: self.static_forces[i],
            })
            .collect();
        Ok(self.parameters.config(line, placements))
    }
}

impl CatenaryFmu {
    fn build(&mut self) -> Result<(), ModelError> {
        let config = self.settings.config()?;
        let simulation = CatenarySimulation::try_new(&config).map_err(setup_error)?;
        self.uplifts = vec![0.0; simulation.support_positions().len()];
        self.simulation = Some(simulation);
        self.built_from = Some(self.settings.clone());
        Ok(())
    }

    fn pantograph_slot(vr: ValueReference) -> Option<(usize, u32)> {
        let end = vr::PANTOGRAPH + 10 * MAX_PANTOGRAPHS as u32;
        (vr::PANTOGRAPH..end)
            .contains(&vr)
            .then(|| {
                (
                    ((vr - vr::PANTOGRAPH) / 10) as usize,
                    (vr - vr::PANTOGRAPH) % 10,
                )
            })
            .filter(|&(_, k)| k <= vr::X)
    }

    fn support_output(&self, j: usize, uplift: bool) -> f64 {
        let Some(sim) = self.simulation.as_ref() else {
            return 0.0;
        };
        match (sim.support_positions().get(j), uplift) {
            (Some(_), true) => self.uplifts.get(j).copied().unwrap_or(0.0),
            (Some(&x), false) => x,
            (None, _) => 0.0,
        }
    }
}

impl Model for CatenaryFmu {
    const MODEL_IDENTIFIER: &'static str = "Catenary";
    const DESCRIPTION: &'static str = "ANCF catenary (fully nonlinear, or linearised about its static equilibrium) with moving penalty contact for up to 4 pantographs";
    const VARIABLES: &'static [Variable] = VARIABLES;
    const UNITS: &'static [Unit] = UNITS;
    const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
        start_time: 0.0,
        stop_time: 0.1,
        step_size: parameters::TIME_STEP.default,
    };
    type State = CatenaryFmuState;

    fn instantiate(_resources: Option<&Path>) -> Result<Self, ModelError> {
        Ok(Self {
            settings: CatenarySettings::default(),
            built_from: None,
            simulation: None,
            uplifts: Vec::new(),
        })
    }

    fn get_f64(&self, vr: ValueReference) -> Result<f64, ModelError> {
        let s = &self.settings;
        if let Some((i, k)) = Self::pantograph_slot(vr) {
            let contact = self
                .simulation
                .as_ref()
                .and_then(|sim| sim.contacts().get(i).copied());
            return Ok(match k {
                vr::OFFSET => s.offsets[i],
                vr::STATIC_FORCE => s.static_forces[i],
                vr::HEAD_POSITION => s.heads[i].0,
                vr::HEAD_VELOCITY => s.heads[i].1,
                vr::CONTACT_FORCE => contact.map_or(0.0, |c| c.force),
                vr::WIRE_HEIGHT => contact.map_or(0.0, |c| c.wire_height),
                _ => contact.map_or(s.offsets[i], |c| c.x),
            });
        }
        if (vr::SUPPORT..vr::SUPPORT + 2 * MAX_SUPPORTS as u32).contains(&vr) {
            let k = (vr - vr::SUPPORT) as usize;
            return Ok(self.support_output(k / 2, k % 2 == 1));
        }
        Ok(match vr {
            vr::SPEED => s.parameters.speed,
            vr::CONTACT_STIFFNESS => s.parameters.contact_stiffness,
            vr::CONTACT_WIRE_TENSION => s.parameters.contact_wire_tension,
            vr::MESSENGER_WIRE_TENSION => s.parameters.messenger_wire_tension,
            vr::RAYLEIGH_ALPHA => s.parameters.rayleigh_alpha,
            vr::RAYLEIGH_BETA => s.parameters.rayleigh_beta,
            vr::TIME_STEP => s.parameters.time_step,
            vr::NEWTON_RELATIVE_TOLERANCE => s.parameters.newton_relative_tolerance,
            _ => return Err(ModelError::UnknownValueReference(vr)),
        })
    }

    fn set_f64(&mut self, vr: ValueReference, value: f64) -> Result<(), ModelError> {
        let s = &mut self.settings;
        if let Some((i, k)) = Self::pantograph_slot(vr) {
            match k {
                vr::OFFSET => s.offsets[i] = value,
                vr::STATIC_FORCE => s.static_forces[i] = value,
                vr::HEAD_POSITION => s.heads[i].0 = value,
                vr::HEAD_VELOCITY => s.heads[i].1 = value,
                _ => return Err(ModelError::UnknownValueReference(vr)),
            }
            return Ok(());
        }
        let slot = match vr {
            vr::SPEED => &mut s.parameters.speed,
            vr::CONTACT_STIFFNESS => &mut s.parameters.contact_stiffness,
            vr::CONTACT_WIRE_TENSION => &mut s.parameters.contact_wire_tension,
            vr::MESSENGER_WIRE_TENSION => &mut s.parameters.messenger_wire_tension,
            vr::RAYLEIGH_ALPHA => &mut s.parameters.rayleigh_alpha,
            vr::RAYLEIGH_BETA => &mut s.parameters.rayleigh_beta,
            vr::TIME_STEP => &mut s.parameters.time_step,
            vr::NEWTON_RELATIVE_TOLERANCE => &mut s.parameters.newton_relative_tolerance,
            _ => return Err(ModelError::UnknownValueReference(vr)),
        };
        *slot = value;
        Ok(())
    }

    fn get_i32(&self, vr: ValueReference) -> Result<i32, ModelError> {
        match vr {
            vr::PANTOGRAPH_COUNT => Ok(self.settings.pantograph_count),
            vr::SUPPORT_COUNT => Ok(self
                .simulation
                .as_ref()
                .map_or(0, |s| s.support_positions().len().min(MAX_SUPPORTS) as i32)),
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_i32(&mut self, vr: ValueReference, value: i32) -> Result<(), ModelError> {
        match vr {
            vr::PANTOGRAPH_COUNT => {
                self.settings.pantograph_count = value;
                Ok(())
            }
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn get_string(&self, vr: ValueReference) -> Result<String, ModelError> {
        match vr {
            vr::LINE => Ok(self.settings.parameters.line.clone()),
            vr::MODEL => Ok(self.settings.parameters.model.name().to_string()),
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn set_string(&mut self, vr: ValueReference, value: &str) -> Result<(), ModelError> {
        match vr {
            vr::LINE => {
                self.settings.parameters.line = value.to_string();
                Ok(())
            }
            vr::MODEL => {
                self.settings.parameters.model =
                    CatenaryModel::from_name(value).map_err(|e| invalid(parameters::MODEL, e))?;
                Ok(())
            }
            _ => Err(ModelError::UnknownValueReference(vr)),
        }
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.build()
    }

    fn do_step(&mut self, _time: f64, step: f64) -> Result<StepOutcome, ModelError> {
        let settings = &self.settings;
        let Some(sim) = self.simulation.as_mut() else {
            return Err(ModelError::Failed("not initialised".into()));
        };
        let dt = sim.dt();
        if !(step.is_finite() && step > 0.0) {
            return Err(invalid(
                "communication step",
                format!("{step} s is not finite and positive"),
            ));
        }
        let steps = (step / dt).round();
        if steps > MAX_INTERNAL_STEPS_PER_DO_STEP as f64 {
            return Err(invalid(
                "communication step",
                format!(
                    "{step} s needs {steps} internal steps of time_step = {dt} s, more than the \
                     limit of {MAX_INTERNAL_STEPS_PER_DO_STEP} per doStep (a doStep cannot be \
                     interrupted): use communication steps of at most {} s",
                    MAX_INTERNAL_STEPS_PER_DO_STEP as f64 * dt
                ),
            ));
        }
        if steps < 1.0 || (steps * dt - step).abs() > 1e-6 * dt {
            return Err(invalid(
                "communication step",
                format!("{step} s is not a whole multiple of time_step = {dt} s"),
            ));
        }
        // Refused before any internal step, so the state stays at the start of the step.
        sim.check_on_line(sim.time() + steps * dt)
            .map_err(|e| invalid("communication step", e.to_string()))?;
        let count = sim.pantograph_count();
        let mut heads = [HeadInput::default(); MAX_PANTOGRAPHS];
        for (i, head) in heads.iter_mut().enumerate().take(count) {
            let (position, velocity) = settings.heads[i];
            for (name, value) in [("head_position", position), ("head_velocity", velocity)] {
                if !value.is_finite() {
                    return Err(invalid(
                        format!("pantograph[{}].{name}", i + 1),
                        format!("input is not finite: {value}"),
                    ));
                }
            }
            *head = HeadInput { position, velocity };
        }
        let before = sim.save_state();
        let t0 = sim.time();
        sim.set_head_inputs(t0, &heads[..count])
            .map_err(|e| invalid("inputs", e.to_string()))?;
        for _ in 0..steps as usize {
            if let Err(e) = sim.step_once() {
                sim.restore_state(&before)
                    .map_err(|r| ModelError::Failed(r.to_string()))?;
                return Err(ModelError::StepDiscarded(e.to_string()));
            }
        }
        self.uplifts = sim.support_uplifts();
        Ok(StepOutcome::Completed)
    }

    fn save_state(&self) -> CatenaryFmuState {
        CatenaryFmuState {
            settings: self.settings.clone(),
            simulation: self.simulation.as_ref().map(CatenarySimulation::save_state),
        }
    }

    fn restore_state(&mut self, state: &CatenaryFmuState) -> Result<(), ModelError> {
        self.settings = state.settings.clone();
        let Some(saved) = &state.simulation else {
            self.simulation = None;
            self.built_from = None;
            return Ok(());
        };
        if self
            .built_from
            .as_ref()
            .is_none_or(|b| !same_model(b, &self.settings))
        {
            self.build()?;
        }
        let sim = self
            .simulation
            .as_mut()
            .ok_or_else(|| ModelError::Failed("no simulation to restore into".into()))?;
        sim.restore_state(saved)
            .map_err(|e| invalid("FMU state", e.to_string()))?;
        self.uplifts = sim.support_uplifts();
        Ok(())
    }
}

/// Same built model (inputs may differ).
fn same_model(a: &CatenarySettings, b: &CatenarySettings) -> bool {
    let strip = |s: &CatenarySettings| CatenarySettings {
        heads: [(0.0, 0.0); MAX_PANTOGRAPHS],
        ..s.clone()
    };
    strip(a) == strip(b)
}

fmi_export::export_fmu!(CatenaryFmu);
