//! [`catenary::coupling::MonolithicPantograph`] for the EN 50318 three-mass pantograph of the
//! `pantograph-lumped` crate: the one adapter behind the host's monolithic reference run and the
//! cross-model tests and benches in `tests/` (physics crates do not depend on each other, so it
//! lives in a crate of its own).
//!
//! The lumped model integrates exactly for a force held over a step. Holding the step's mean
//! force $(F_n + F_{n+1})/2$ makes it second-order accurate, like the catenary's trapezoidal
//! Newmark rule, and keeps the head position affine in $F_{n+1}$.
#![warn(missing_docs)]

use catenary::coupling::{HeadResponse, MonolithicPantograph};
use pantograph_lumped::{PantographParameters, ParameterError, ThreeMassPantograph};

/// The lumped pantograph with the last end-of-step contact force.
pub struct LumpedPantograph {
    model: ThreeMassPantograph,
    last_force: f64,
}

impl LumpedPantograph {
    /// At rest in its static position under its static force.
    ///
    /// # Errors
    /// [`ParameterError`] for invalid pantograph parameters.
    pub fn try_new(parameters: PantographParameters) -> Result<Self, ParameterError> {
        Ok(Self {
            model: ThreeMassPantograph::try_new(parameters)?,
            last_force: parameters.static_contact_force(),
        })
    }

    /// [`LumpedPantograph::try_new`] for parameters known to be valid (tests, benches).
    ///
    /// # Panics
    /// When the parameters are invalid.
    pub fn new(parameters: PantographParameters) -> Self {
        Self::try_new(parameters).expect("valid pantograph parameters")
    }

    fn head_after(&self, dt: f64, end_force: f64) -> Result<f64, String> {
        let mut trial = self.model.clone();
        trial.set_contact_force(0.5 * (self.last_force + end_force));
        trial.step(dt).map_err(|e| e.to_string())?;
        Ok(trial.head_position())
    }
}

impl MonolithicPantograph for LumpedPantograph {
    fn static_contact_force(&self) -> f64 {
        self.model.parameters().static_contact_force()
    }

    fn step_response(&mut self, dt: f64) -> Result<HeadResponse, String> {
        let free = self.head_after(dt, 0.0)?;
        let unit = self.head_after(dt, 1.0)?;
        Ok(HeadResponse {
            free_position: free,
            compliance: free - unit,
        })
    }

    fn advance(&mut self, dt: f64, force: f64) -> Result<(), String> {
        self.model
            .set_contact_force(0.5 * (self.last_force + force));
        self.model.step(dt).map_err(|e| e.to_string())?;
        self.last_force = force;
        Ok(())
    }

    fn head_position(&self) -> f64 {
        self.model.head_position()
    }

    fn head_velocity(&self) -> f64 {
        self.model.head_velocity()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The head position at the end of a step is affine in the end force: advancing with F
    /// lands where the step response predicts, free − compliance·F.
    #[test]
    fn advance_lands_on_the_predicted_head_position() {
        let mut pantograph = LumpedPantograph::new(PantographParameters::default());
        let dt = 1e-3;
        for force in [120.0, 250.0, 80.0] {
            let response = pantograph.step_response(dt).unwrap();
            assert!(
                response.compliance > 0.0,
                "compliance {}",
                response.compliance
            );
            pantograph.advance(dt, force).unwrap();
            let predicted = response.free_position - response.compliance * force;
            assert!(
                (pantograph.head_position() - predicted).abs() <= 1e-12,
                "head {} vs predicted {predicted}",
                pantograph.head_position()
            );
        }
    }

    /// Held at its static force, the pantograph stays in its static position.
    #[test]
    fn static_force_keeps_the_head_at_rest() {
        let mut pantograph = LumpedPantograph::new(PantographParameters::default());
        let start = pantograph.head_position();
        let force = pantograph.static_contact_force();
        for _ in 0..100 {
            pantograph.advance(1e-3, force).unwrap();
        }
        assert!((pantograph.head_position() - start).abs() <= 1e-12);
        assert!(pantograph.head_velocity().abs() <= 1e-12);
    }

    #[test]
    fn invalid_parameters_are_an_error() {
        let mut parameters = PantographParameters::default();
        parameters.masses[0] = -1.0;
        assert!(LumpedPantograph::try_new(parameters).is_err());
    }
}
