//! The time-stepped pantograph: state, step, outputs.
//!
//! The entry point is [`MultibodyPantograph::try_new`], then [`MultibodyPantograph::step`] once
//! per communication step with the contact force held over the step. `step` runs:
//! (1) input check, (2) RK4 sub-steps of the Lagrange equations (`equations`), (3) state check,
//! (4) commit. A failed step leaves the state untouched.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::equations::{PantographState, accelerations, total_energy};
use crate::integrator::{rk4_step, substep_count};
use crate::kinematics::{ClosureError, FrameKinematics};
use crate::linearisation::{Linearisation, LumpedEquivalent};
use crate::parameters::{PantographParameters, ParameterError};
use crate::statics::{StaticError, StaticSetup};

/// Most RK4 sub-steps one [`MultibodyPantograph::step`] runs (100 s of model time at the
/// default `max_internal_step` of 0.1 ms; its test runs one such step in about 2 s on a
/// loaded two-core machine): a step cannot be
/// interrupted, so a longer one is refused instead of running for hours.
pub const MAX_SUBSTEPS_PER_STEP: u64 = 1_000_000;

/// The model cannot be built.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter is out of range.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The static set-up failed.
    #[error(transparent)]
    Static(#[from] StaticError),
}

/// A step could not be taken; the state is unchanged.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StepError {
    /// The contact force is NaN or infinite.
    #[error("contact force {0} N is not finite")]
    NonFiniteInput(f64),
    /// The step size is not positive and finite.
    #[error("step size {0} s is not positive and finite")]
    InvalidStepSize(f64),
    /// The step needs more RK4 sub-steps than [`MAX_SUBSTEPS_PER_STEP`].
    #[error(
        "step {dt} s needs {substeps} internal steps of at most max_internal_step = {max_internal_step} s, more than the limit of {limit} per step (a step cannot be interrupted): use steps of at most {} s",
        *limit as f64 * max_internal_step
    )]
    TooManySubsteps {
        /// Requested step (s).
        dt: f64,
        /// Sub-steps it needs.
        substeps: f64,
        /// Largest sub-step (s).
        max_internal_step: f64,
        /// The limit, [`MAX_SUBSTEPS_PER_STEP`].
        limit: u64,
    },
    /// The frame left its assembly range (collapsed or over-extended).
    #[error("frame left its assembly range: {0}")]
    Closure(#[from] ClosureError),
    /// The state became non-finite.
    #[error("state became non-finite at t = {time} s")]
    NonFiniteState {
        /// Model time at the end of the failed step (s).
        time: f64,
    },
}

/// What persists between steps (the FMU state).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Generalised coordinates and velocities.
    pub state: PantographState,
    /// Model time (s).
    pub time: f64,
}

/// The multibody pantograph (four-bar frame + head), started in static equilibrium at the
/// working height under the contact force `equilibrium_contact_force()`.
///
/// ```
/// use pantograph_multibody::{MultibodyPantograph, PantographParameters};
/// let mut pantograph = MultibodyPantograph::try_new(PantographParameters::default()).unwrap();
/// let held = pantograph.parameters().equilibrium_contact_force();
/// pantograph.step(5e-4, held).unwrap();
/// assert!(pantograph.head_position().abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MultibodyPantograph {
    parameters: PantographParameters,
    setup: StaticSetup,
    snapshot: Snapshot,
}

impl MultibodyPantograph {
    /// Validates the parameters, makes the static set-up and starts at rest in it.
    ///
    /// # Errors
    /// [`ModelError`] naming the bad parameter or why the set-up failed.
    pub fn try_new(parameters: PantographParameters) -> Result<Self, ModelError> {
        parameters.validate()?;
        let setup = StaticSetup::try_new(&parameters)?;
        Ok(Self {
            snapshot: Snapshot {
                state: setup.equilibrium,
                time: 0.0,
            },
            parameters,
            setup,
        })
    }

    /// Advances by `dt` with the contact force held (N, positive pushes the head down).
    ///
    /// # Errors
    /// [`StepError`]; the state is unchanged when it fails.
    pub fn step(&mut self, dt: f64, contact_force: f64) -> Result<(), StepError> {
        if !contact_force.is_finite() {
            return Err(StepError::NonFiniteInput(contact_force));
        }
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(StepError::InvalidStepSize(dt));
        }
        let max_internal_step = self.parameters.max_internal_step;
        // As `substep_count`, in f64: a huge step must not saturate the count.
        let substeps = ((dt / max_internal_step) * (1.0 - 1e-12)).ceil();
        if substeps > MAX_SUBSTEPS_PER_STEP as f64 {
            return Err(StepError::TooManySubsteps {
                dt,
                substeps,
                max_internal_step,
                limit: MAX_SUBSTEPS_PER_STEP,
            });
        }
        let n = substep_count(dt, max_internal_step);
        let h = dt / n as f64;
        let (p, preload) = (&self.parameters, &self.setup.preload);
        let rate = |x: &[f64; 4]| {
            let (alpha_acc, head_acc) =
                accelerations(p, preload, &PantographState::from_array(*x), contact_force)?;
            Ok::<_, ClosureError>([x[2], x[3], alpha_acc, head_acc])
        };
        let mut x = self.snapshot.state.to_array();
        for _ in 0..n {
            x = rk4_step(rate, &x, h)?;
        }
        let time = self.snapshot.time + dt;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(StepError::NonFiniteState { time });
        }
        self.snapshot = Snapshot {
            state: PantographState::from_array(x),
            time,
        };
        Ok(())
    }

    /// Head displacement from the initial static position, up positive (m).
    pub fn head_position(&self) -> f64 {
        self.snapshot.state.head_height - self.setup.equilibrium.head_height
    }

    /// Head velocity (m/s).
    pub fn head_velocity(&self) -> f64 {
        self.snapshot.state.head_rate
    }

    /// Rising angle α (rad).
    pub fn frame_angle(&self) -> f64 {
        self.snapshot.state.alpha
    }

    /// Head joint E (top of the frame) displacement from its static position, up positive (m):
    /// the seed's $z_E$.
    ///
    /// # Errors
    /// [`ClosureError`] (cannot happen for a state reached by `step`).
    pub fn frame_position(&self) -> Result<f64, ClosureError> {
        let k = FrameKinematics::try_at(&self.parameters, self.snapshot.state.alpha)?;
        Ok(k.e.z.value - self.parameters.working_height)
    }

    /// Model time (s).
    pub fn time(&self) -> f64 {
        self.snapshot.time
    }

    /// The parameters in use.
    pub fn parameters(&self) -> &PantographParameters {
        &self.parameters
    }

    /// Working angle, $M_0$, $h_0$ and the equilibrium state.
    pub fn setup(&self) -> &StaticSetup {
        &self.setup
    }

    /// The persistent state (for FMU get/set state).
    pub fn snapshot(&self) -> Snapshot {
        self.snapshot
    }

    /// Restores a state taken by [`Self::snapshot`].
    pub fn restore(&mut self, snapshot: Snapshot) {
        self.snapshot = snapshot;
    }

    /// Energy including the potentials of the held loads (J); see `equations::total_energy`.
    ///
    /// # Errors
    /// [`ClosureError`] outside the assembly range.
    pub fn energy(&self, contact_force: f64) -> Result<f64, ClosureError> {
        total_energy(
            &self.parameters,
            &self.setup.preload,
            &self.snapshot.state,
            contact_force,
        )
    }

    /// Linearisation about the static equilibrium at the working height.
    ///
    /// # Errors
    /// [`ClosureError`] (cannot happen for a model built by `try_new`).
    pub fn linearisation(&self) -> Result<Linearisation, ClosureError> {
        Linearisation::try_at(
            &self.parameters,
            &self.setup.preload,
            &self.setup.equilibrium,
        )
    }

    /// Equivalent lumped parameters at the working height.
    ///
    /// # Errors
    /// [`ClosureError`] (cannot happen for a model built by `try_new`).
    pub fn lumped_equivalent(&self) -> Result<LumpedEquivalent, ClosureError> {
        Ok(self.linearisation()?.lumped_equivalent(&self.parameters))
    }
}
