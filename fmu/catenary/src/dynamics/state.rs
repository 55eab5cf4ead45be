//! What persists between steps (the FMU state): time, positions, velocities, accelerations.

use serde::{Deserialize, Serialize};

/// State of the discretised system at time `t`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicState {
    /// Time (s).
    pub t: f64,
    /// Unknowns $q$ (m for positions, dimensionless for ANCF slopes).
    pub q: Vec<f64>,
    /// Velocities $\dot q$.
    pub v: Vec<f64>,
    /// Accelerations $\ddot q$.
    pub a: Vec<f64>,
    /// $C\dot q + f(t, q, \dot q)$ at this state (N): generalised-α needs it at the old time.
    pub force: Vec<f64>,
}

impl DynamicState {
    /// Checks a state before a step of a stepper with `n` unknowns: q, v, a (and the force
    /// history when `with_force`) of length `n`, every value and t finite.
    ///
    /// # Errors
    /// [`super::StepError::Size`] or [`super::StepError::NonFiniteInput`].
    pub(crate) fn check_step_input(
        &self,
        n: usize,
        with_force: bool,
    ) -> Result<(), super::StepError> {
        if self.q.len() != n
            || self.v.len() != n
            || self.a.len() != n
            || (with_force && self.force.len() != n)
        {
            return Err(super::StepError::Size(format!(
                "state sizes differ from the {n} unknowns of the stepper"
            )));
        }
        match self.first_non_finite() {
            Some((field, index)) => Err(super::StepError::NonFiniteInput {
                field,
                index,
                t: self.t,
            }),
            None if !self.t.is_finite() => Err(super::StepError::NonFiniteInput {
                field: "t",
                index: 0,
                t: self.t,
            }),
            None => Ok(()),
        }
    }

    /// A state at rest at `q` (zero velocity and acceleration) at time `t`.
    pub fn at_rest(t: f64, q: Vec<f64>) -> Self {
        let n = q.len();
        Self {
            t,
            q,
            v: vec![0.0; n],
            a: vec![0.0; n],
            force: vec![0.0; n],
        }
    }

    pub(crate) fn first_non_finite(&self) -> Option<(&'static str, usize)> {
        // Every step checks the whole state: a pass without early exit vectorises (≈ 5 % of a
        // linearised step with the searching loop alone); the search runs only on a failure.
        if [&self.q, &self.v, &self.a, &self.force]
            .iter()
            .all(|values| all_finite(values))
        {
            return None;
        }
        for (name, values) in [
            ("q", &self.q),
            ("v", &self.v),
            ("a", &self.a),
            ("force", &self.force),
        ] {
            if let Some(i) = values.iter().position(|x| !x.is_finite()) {
                return Some((name, i));
            }
        }
        None
    }
}

/// Whether every value is finite, in one pass without early exit (vectorisable).
pub(crate) fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(true, |ok, x| ok & x.is_finite())
}
