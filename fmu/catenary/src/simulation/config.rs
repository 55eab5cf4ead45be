//! What a simulation is set up from, its defaults and its checks.

use crate::analysis::AnalysisError;
use crate::dynamics::{DynamicsParams, Rayleigh, StepError};
use crate::line::{Line, LineError};
use crate::mesh::MeshError;
pub use crate::parameters::CatenaryModel;
use crate::parameters::{self, CatenaryParameters};
use crate::statics::StaticsError;

/// One pantograph on the line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PantographPlacement {
    /// Design x of the contact point at t = 0 (m); must lie on the contact wire.
    pub x0: f64,
    /// Static contact force (N, ≥ 0): the catenary starts in equilibrium under it.
    pub static_force: f64,
}

/// Everything a [`super::CatenarySimulation`] is built from.
#[derive(Debug, Clone)]
pub struct SimulationConfig {
    /// The line (tension overrides already applied).
    pub line: Line,
    /// Train speed (m/s, > 0, below the contact-wire wave speed $\sqrt{T/\rho A}$).
    pub speed: f64,
    /// Pantographs, leading first.
    pub pantographs: Vec<PantographPlacement>,
    /// Penalty contact stiffness $k_c$ (N/m; default and range:
    /// [`parameters::CONTACT_STIFFNESS`]).
    pub contact_stiffness: f64,
    /// Integrator parameters (default: Newmark average acceleration with the time step and
    /// Rayleigh damping of [`crate::parameters`]).
    pub dynamics: DynamicsParams,
    /// Evaluate the wire and dropper elements of force-only calls in parallel on the rayon
    /// pool (default false; bit-identical results, pays on two or more free cores; the pool
    /// has one thread per core the process may run on, `RAYON_NUM_THREADS` overrides).
    pub parallel_elements: bool,
    /// Catenary model ([`crate::parameters::DEFAULT_MODEL`]).
    pub model: CatenaryModel,
}

impl SimulationConfig {
    /// A configuration with the default contact stiffness and dynamics for `line`.
    pub fn new(line: Line, speed: f64, pantographs: Vec<PantographPlacement>) -> Self {
        Self {
            line,
            speed,
            pantographs,
            contact_stiffness: parameters::CONTACT_STIFFNESS.default,
            dynamics: DynamicsParams {
                dt: parameters::TIME_STEP.default,
                rayleigh: Rayleigh {
                    alpha: parameters::RAYLEIGH_ALPHA.default,
                    beta: parameters::RAYLEIGH_BETA.default,
                },
                ..DynamicsParams::default()
            },
            parallel_elements: false,
            model: CatenaryModel::default(),
        }
    }

    /// Lowest transverse wave speed $\sqrt{T/\rho A}$ of the contact wires (m/s).
    pub fn contact_wire_wave_speed(&self) -> f64 {
        self.line
            .sections
            .iter()
            .map(|s| (s.contact_wire.tension / s.contact_wire.mass_per_length).sqrt())
            .fold(f64::INFINITY, f64::min)
    }

    /// Sets the design tension of every contact wire (N).
    pub fn set_contact_wire_tension(&mut self, tension: f64) {
        for s in &mut self.line.sections {
            s.contact_wire.tension = tension;
        }
    }

    /// Sets the design tension of every messenger wire (N).
    pub fn set_messenger_wire_tension(&mut self, tension: f64) {
        for s in &mut self.line.sections {
            if let Some(m) = s.messenger_wire.as_mut() {
                m.tension = tension;
            }
        }
    }

    /// Checks the values that do not need the mesh.
    ///
    /// # Errors
    /// [`SimulationError`] naming the value.
    pub fn validate(&self) -> Result<(), SimulationError> {
        let wave_speed = self.contact_wire_wave_speed();
        // The ranges of `crate::parameters` (what the FMU declares), also for a configuration
        // built in code.
        if parameters::SPEED.check(self.speed).is_err() {
            return Err(SimulationError::Parameter {
                name: "speed",
                value: self.speed,
                expected: "finite and > 0 m/s".into(),
            });
        }
        if self.speed >= wave_speed {
            return Err(SimulationError::Supercritical {
                speed: self.speed,
                wave_speed,
            });
        }
        if parameters::CONTACT_STIFFNESS
            .check(self.contact_stiffness)
            .is_err()
        {
            return Err(SimulationError::Parameter {
                name: "contact_stiffness",
                value: self.contact_stiffness,
                expected: format!("finite and >= {} N/m", parameters::CONTACT_STIFFNESS.min),
            });
        }
        if self.pantographs.is_empty() {
            return Err(SimulationError::Parameter {
                name: "pantograph_count",
                value: 0.0,
                expected: "at least 1".into(),
            });
        }
        for (i, p) in self.pantographs.iter().enumerate() {
            if !p.x0.is_finite() {
                return Err(SimulationError::Pantograph {
                    index: i + 1,
                    message: format!("start position {} m is not finite", p.x0),
                });
            }
            if !(p.static_force.is_finite() && p.static_force >= 0.0) {
                return Err(SimulationError::Pantograph {
                    index: i + 1,
                    message: format!("static force {} N must be finite and >= 0", p.static_force),
                });
            }
        }
        self.dynamics.validate()?;
        let (min_time_step, max_time_step) = (parameters::TIME_STEP.min, parameters::TIME_STEP.max);
        if self.dynamics.dt < min_time_step {
            return Err(SimulationError::Parameter {
                name: "time_step",
                value: self.dynamics.dt,
                expected: format!("at least {min_time_step} s"),
            });
        }
        if self.dynamics.dt > max_time_step {
            return Err(SimulationError::Parameter {
                name: "time_step",
                value: self.dynamics.dt,
                expected: format!(
                    "at most {max_time_step} s: longer internal steps make the iteration matrix \
                     lose positive definiteness mid-run (slack droppers, moving contact); use a \
                     communication step that is a whole multiple of a time_step <= {max_time_step} s"
                ),
            });
        }
        Ok(())
    }
}

impl CatenaryParameters {
    /// The simulation configuration for `line` (already resolved from [`Self::line`]) and the
    /// pantographs: tension overrides applied, contact stiffness, time step and damping set.
    pub fn config(&self, line: Line, pantographs: Vec<PantographPlacement>) -> SimulationConfig {
        let mut config = SimulationConfig::new(line, self.speed, pantographs);
        if self.contact_wire_tension > 0.0 {
            config.set_contact_wire_tension(self.contact_wire_tension);
        }
        if self.messenger_wire_tension > 0.0 {
            config.set_messenger_wire_tension(self.messenger_wire_tension);
        }
        config.contact_stiffness = self.contact_stiffness;
        config.dynamics.dt = self.time_step;
        config.dynamics.rayleigh = Rayleigh {
            alpha: self.rayleigh_alpha,
            beta: self.rayleigh_beta,
        };
        config.model = self.model;
        config.dynamics.relative_tolerance = self.newton_relative_tolerance;
        config
    }
}

/// A simulation could not be set up or stepped.
#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    /// A parameter out of range.
    #[error(
        "parameter {name} = {value} is out of range: expected {expected}",
        value = crate::number::Compact(*.value)
    )]
    Parameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// What is allowed.
        expected: String,
    },
    /// Speed at or above the contact-wire wave speed.
    #[error(
        "speed {speed} m/s ({:.1} km/h) is at or above the contact-wire wave speed {wave_speed:.2} m/s ({:.1} km/h)",
        crate::number::Compact(*.speed * 3.6),
        crate::number::Compact(*.wave_speed * 3.6),
        speed = crate::number::Compact(*.speed),
        wave_speed = crate::number::Compact(*.wave_speed)
    )]
    Supercritical {
        /// Train speed (m/s).
        speed: f64,
        /// Wave speed (m/s).
        wave_speed: f64,
    },
    /// A pantograph placement problem (1-based index).
    #[error("pantograph[{index}]: {message}")]
    Pantograph {
        /// 1-based pantograph index.
        index: usize,
        /// What is wrong.
        message: String,
    },
    /// A head input that is not finite (1-based index).
    #[error("pantograph[{index}].{name} input is not finite: {value}")]
    NonFiniteInput {
        /// 1-based pantograph index.
        index: usize,
        /// Input name.
        name: &'static str,
        /// Value.
        value: f64,
    },
    /// A pantograph would leave the contact wire (1-based index).
    #[error(
        "pantograph[{index}] would leave the line: at t = {t:.6} s its contact point is at x = {x:.3} m, outside the contact wire ({first} m to {last} m)"
    )]
    LeavesLine {
        /// 1-based pantograph index.
        index: usize,
        /// Time at which it is off the line (s).
        t: f64,
        /// Its design x then (m).
        x: f64,
        /// First x of the contact wire (m).
        first: f64,
        /// Last x of the contact wire (m).
        last: f64,
    },
    /// Wrong number of head inputs or pantographs.
    #[error("{given} pantograph inputs for {expected} pantographs")]
    Count {
        /// Given.
        given: usize,
        /// Expected.
        expected: usize,
    },
    /// The line file.
    #[error(transparent)]
    Line(#[from] LineError),
    /// Meshing.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// Form-finding / static analysis.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    /// Static equilibrium under the static contact forces.
    #[error("static equilibrium under the static contact forces: {0}")]
    Statics(#[from] StaticsError),
    /// Time integration.
    #[error(transparent)]
    Step(#[from] StepError),
    /// An internal step failed (the state is the one before it).
    #[error("{source} (internal time step {dt} s)")]
    StepFailed {
        /// Why.
        source: StepError,
        /// The internal time step (s).
        dt: f64,
    },
    /// A monolithic pantograph failed.
    #[error("pantograph[{index}] model: {message}")]
    PantographModel {
        /// 1-based index.
        index: usize,
        /// Its message.
        message: String,
    },
    /// A state snapshot that does not fit this simulation.
    #[error("state snapshot does not fit: {0}")]
    State(String),
}
