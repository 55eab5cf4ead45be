//! [`ThreeMassPantograph`]: the model's state and its step.

use serde::{Deserialize, Serialize};

use crate::parameters::{PantographParameters, ParameterError};
use crate::propagator::Propagator;
use crate::system::{StateMatrix, StateVector, state_space};

/// What reproduces a trajectory: parameters, displacements/velocities and the held input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PantographState {
    /// Parameters in force.
    pub parameters: PantographParameters,
    /// (z1, z2, z3) in m from the static position, up positive, then (ż1, ż2, ż3) in m/s.
    pub state: [f64; 6],
    /// Contact force input in N (positive pushing the head down).
    pub contact_force: f64,
}

/// A numerical error during a step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    /// The step size is not finite and positive.
    #[error("step size must be finite and > 0 s, got {0}")]
    StepSize(f64),
    /// The contact force is not finite.
    #[error("contact force must be finite, got {0} N")]
    ContactForce(f64),
    /// The state became non-finite (cannot happen for valid parameters; kept as a chokepoint).
    #[error("state became non-finite after a step of {0} s")]
    NonFinite(f64),
}

/// The EN 50318 three-mass pantograph, integrated exactly for a contact force held over each step.
///
/// ```
/// use pantograph_lumped::{PantographParameters, ThreeMassPantograph};
/// let parameters = PantographParameters::default();
/// let mut pantograph = ThreeMassPantograph::try_new(parameters).unwrap();
/// // At the static force the pantograph stays where it is.
/// pantograph.set_contact_force(parameters.static_contact_force());
/// pantograph.step(0.01).unwrap();
/// assert_eq!(pantograph.head_position(), 0.0);
/// // 10 N more pushes the head down.
/// pantograph.set_contact_force(parameters.static_contact_force() + 10.0);
/// pantograph.step(0.01).unwrap();
/// assert!(pantograph.head_position() < 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct ThreeMassPantograph {
    parameters: PantographParameters,
    state: StateVector,
    contact_force: f64,
    a: StateMatrix,
    b: StateVector,
    /// The propagator of the last step size (fmpy's jittering steps recompute it; cheap).
    cache: Option<Propagator>,
}

impl ThreeMassPantograph {
    /// A pantograph at rest in its static position, loaded by the static contact force.
    ///
    /// # Errors
    /// [`ParameterError`] for invalid parameters.
    pub fn try_new(parameters: PantographParameters) -> Result<Self, ParameterError> {
        parameters.validate()?;
        let (a, b) = state_space(&parameters);
        Ok(ThreeMassPantograph {
            parameters,
            state: StateVector::zeros(),
            contact_force: parameters.static_contact_force(),
            a,
            b,
            cache: None,
        })
    }

    /// Rebuild from a saved state.
    ///
    /// # Errors
    /// [`ParameterError`] for invalid parameters in the snapshot.
    pub fn from_state(saved: &PantographState) -> Result<Self, ParameterError> {
        let mut pantograph = Self::try_new(saved.parameters)?;
        pantograph.state = StateVector::from(saved.state);
        pantograph.contact_force = saved.contact_force;
        Ok(pantograph)
    }

    /// Snapshot.
    pub fn save(&self) -> PantographState {
        PantographState {
            parameters: self.parameters,
            state: self.state.into(),
            contact_force: self.contact_force,
        }
    }

    /// Parameters in force.
    pub fn parameters(&self) -> &PantographParameters {
        &self.parameters
    }

    /// Set the contact force in N held over the next steps.
    pub fn set_contact_force(&mut self, force: f64) {
        self.contact_force = force;
    }

    /// The held contact force in N.
    pub fn contact_force(&self) -> f64 {
        self.contact_force
    }

    /// Advance by `step` seconds with the contact force held.
    ///
    /// # Errors
    /// [`StepError`] for a bad step size or contact force, or a non-finite result; the state is
    /// unchanged then.
    pub fn step(&mut self, step: f64) -> Result<(), StepError> {
        if !(step.is_finite() && step > 0.0) {
            return Err(StepError::StepSize(step));
        }
        if !self.contact_force.is_finite() {
            return Err(StepError::ContactForce(self.contact_force));
        }
        if self.cache.as_ref().is_none_or(|p| p.step != step) {
            self.cache = Some(Propagator::new(&self.a, &self.b, step));
        }
        let Some(propagator) = self.cache.as_ref() else {
            return Err(StepError::StepSize(step));
        };
        let input = self.contact_force - self.parameters.static_contact_force();
        let next = propagator.apply(&self.state, input);
        if next.iter().any(|v| !v.is_finite()) {
            return Err(StepError::NonFinite(step));
        }
        self.state = next;
        Ok(())
    }

    /// Displacement of mass `index` (0 = m1 … 2 = m3 = head) from its static position, m, up
    /// positive.
    pub fn position(&self, index: usize) -> f64 {
        self.state[index]
    }

    /// Velocity of mass `index`, m/s.
    pub fn velocity(&self, index: usize) -> f64 {
        self.state[index + 3]
    }

    /// Head (m3) displacement from its static position, m, up positive.
    pub fn head_position(&self) -> f64 {
        self.state[2]
    }

    /// Head velocity, m/s.
    pub fn head_velocity(&self) -> f64 {
        self.state[5]
    }
}
