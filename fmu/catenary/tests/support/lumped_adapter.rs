//! [`catenary::coupling::MonolithicPantograph`] for the EN 50318 three-mass pantograph of
//! the `pantograph-lumped` crate (a dev-dependency: physics crates do not depend on each
//! other, so the adapter lives with the tests, benches and examples).
//!
//! The lumped model integrates exactly for a force held over a step. Holding the step's
//! mean force $(F_n + F_{n+1})/2$ makes it second-order accurate, like the catenary's
//! trapezoidal Newmark rule, and keeps the head position affine in $F_{n+1}$.

use catenary::coupling::{HeadResponse, MonolithicPantograph};
use pantograph_lumped::{PantographParameters, ThreeMassPantograph};

/// The lumped pantograph with the last end-of-step contact force.
pub struct LumpedPantograph {
    model: ThreeMassPantograph,
    last_force: f64,
}

impl LumpedPantograph {
    /// At rest in its static position under its static force.
    pub fn new(parameters: PantographParameters) -> Self {
        Self {
            model: ThreeMassPantograph::try_new(parameters).expect("valid pantograph parameters"),
            last_force: parameters.static_contact_force(),
        }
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
