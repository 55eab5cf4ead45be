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

/// Whether every value is finite, in one pass without early exit: $0 x$ is 0 for a finite
/// $x$ and NaN otherwise, summed in eight lanes (vectorised; a fold of `is_finite` was not).
pub(crate) fn all_finite(values: &[f64]) -> bool {
    let chunks = values.chunks_exact(8);
    let tail = chunks.remainder().iter().all(|x| x.is_finite());
    let mut sums = [0.0f64; 8];
    for c in chunks {
        for l in 0..8 {
            sums[l] += c[l] * 0.0;
        }
    }
    tail && sums.iter().all(|&s| s == 0.0)
}

#[cfg(test)]
mod tests {
    use super::all_finite;

    #[test]
    fn all_finite_finds_a_nan_or_an_infinity_anywhere() {
        let values: Vec<f64> = (0..21).map(|i| i as f64 - 10.0).collect();
        assert!(all_finite(&values));
        assert!(all_finite(&[]));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for i in 0..values.len() {
                let mut v = values.clone();
                v[i] = bad;
                assert!(!all_finite(&v), "{bad} at {i}");
            }
        }
        assert!(all_finite(&[
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            -0.0,
            0.0,
            1e-320
        ]));
    }
}
