//! What a master needs from one co-simulation unit. [`FmuInstance`] implements it; the master
//! tests implement it with small analytic models.

use crate::fmi::{FmuError, FmuInstance};

/// One co-simulation unit as the masters see it.
pub trait Slave {
    /// Name used in errors.
    fn name(&self) -> &str;
    /// Reads Float64 outputs by value reference.
    ///
    /// # Errors
    /// Whatever the unit reports.
    fn get(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), FmuError>;
    /// Writes Float64 inputs by value reference.
    ///
    /// # Errors
    /// Whatever the unit reports.
    fn set(&mut self, references: &[u32], values: &[f64]) -> Result<(), FmuError>;
    /// Advances from `time` by `step`.
    ///
    /// # Errors
    /// Whatever the unit reports.
    fn step(&mut self, time: f64, step: f64) -> Result<(), FmuError>;
    /// Saves the state into the unit's rollback slot.
    ///
    /// # Errors
    /// Whatever the unit reports (e.g. no state support).
    fn save(&mut self) -> Result<(), FmuError>;
    /// Restores the saved state.
    ///
    /// # Errors
    /// Whatever the unit reports.
    fn restore(&mut self) -> Result<(), FmuError>;
}

impl Slave for FmuInstance {
    fn name(&self) -> &str {
        FmuInstance::name(self)
    }
    fn get(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        self.get_f64(references, values)
    }
    fn set(&mut self, references: &[u32], values: &[f64]) -> Result<(), FmuError> {
        self.set_f64(references, values)
    }
    fn step(&mut self, time: f64, step: f64) -> Result<(), FmuError> {
        self.do_step(time, step)
    }
    fn save(&mut self) -> Result<(), FmuError> {
        self.save_state()
    }
    fn restore(&mut self) -> Result<(), FmuError> {
        self.restore_state()
    }
}
