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
