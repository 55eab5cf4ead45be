//! Co-simulation masters over a [`CoupledSystem`]: Jacobi, Gauss-Seidel and iterative with
//! rollback. Communication points are t_n = t0 + n·h, computed, never accumulated.
//!
//! The entry point is [`Master::step`], called by [`run_steps`] once per communication step
//! after [`initialize`] has exchanged the initial values in initialisation mode.
//!
//! - **Jacobi**: every slave gets the outputs at t_n, all step, all outputs are read.
//! - **Gauss-Seidel**: slaves step in a fixed order (catenary first); each gets the newest
//!   outputs, including those just produced at t_{n+1} by slaves earlier in the order.
//! - Both hold their inputs as [`Hold`] says: the newest sample (`sample`), or the iterative
//!   master's hold rules with values not yet computed extrapolated (`extrapolated`, default).
//! - **Iterative**: the step is repeated from the saved FMU states until the coupling values
//!   are consistent: forces held at the step mean (F_n + F_{n+1})/2, positions at their start
//!   value and velocities at the position secant (x_{n+1} − x_n)/h, so a slave that extrapolates
//!   x_n + v·τ follows the partner's path from x_n to x_{n+1}. Converged when every held value
//!   changes between two passes by at most atol(quantity) + rtol·|value|.

mod gauss_seidel;
mod hold;
mod iterative;
mod jacobi;
pub mod settings;

use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, SystemError};
use settings::{Hold, Iteration};

/// A master could not advance the system.
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// A slave failed or produced a non-finite value.
    #[error("at t = {time} s: {source}")]
    System {
        /// Communication point of the failing step, s.
        time: f64,
        /// The failure.
        source: SystemError,
    },
    /// The iterative master did not converge.
    #[error(
        "iterative master did not converge in the step from t = {time} s after {iterations} \
         passes: '{connection}' still changes by {change:.3e} (tolerance {tolerance:.3e}); \
         reduce the step or use gauss-seidel"
    )]
    NotConverged {
        /// Start of the step, s.
        time: f64,
        /// Passes made.
        iterations: usize,
        /// Target variable with the largest relative change.
        connection: String,
        /// Its change.
        change: f64,
        /// Its tolerance.
        tolerance: f64,
    },
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// Passes through the slaves (1 for the non-iterative masters).
    pub passes: usize,
}

/// The master algorithm.
#[derive(Debug, Clone, PartialEq)]
pub enum Master {
    /// Parallel (Jacobi) exchange.
    Jacobi {
        /// Input hold.
        hold: Hold,
    },
    /// Sequential exchange in the given slave order.
    GaussSeidel {
        /// Slave indices in stepping order.
        order: Vec<usize>,
        /// Input hold.
        hold: Hold,
    },
    /// Repeated steps with rollback.
    Iterative(Iteration),
}

impl Master {
    /// Advances `system` from t to t + h.
    ///
    /// # Errors
    /// [`MasterError`] naming the step and the failing slave or connection.
    pub fn step<S: Slave>(
        &self,
        system: &mut CoupledSystem<S>,
        time: f64,
        step: f64,
    ) -> Result<StepReport, MasterError> {
        let at = |source| MasterError::System { time, source };
        match self {
            Master::Jacobi { hold } => jacobi::step(system, *hold, time, step).map_err(at),
            Master::GaussSeidel { order, hold } => {
                gauss_seidel::step(system, order, *hold, time, step).map_err(at)
            }
            Master::Iterative(settings) => iterative::step(system, settings, time, step),
        }
    }
}

/// Initial exchange in initialisation mode (interleaved get/set is allowed there): read all
/// outputs, then in `order` give each slave its inputs and read its outputs again.
///
/// # Errors
/// [`MasterError::System`] at `start`.
pub fn initialize<S: Slave>(
    system: &mut CoupledSystem<S>,
    order: &[usize],
    start: f64,
) -> Result<(), MasterError> {
    let at = |source| MasterError::System {
        time: start,
        source,
    };
    system.refresh_all(start).map_err(at)?;
    for &slave in order {
        system.apply_current_inputs(slave).map_err(at)?;
        system.refresh(slave, start).map_err(at)?;
    }
    Ok(())
}

/// Runs `steps` steps from `start` with step `step`, calling `after_step(n, t_n)` after each
/// (n = 1..=steps, t_n = start + n·step); `after_step` may stop the run by returning false.
///
/// # Errors
/// The first [`MasterError`].
pub fn run_steps<S: Slave>(
    master: &Master,
    system: &mut CoupledSystem<S>,
    start: f64,
    step: f64,
    steps: usize,
    mut after_step: impl FnMut(&CoupledSystem<S>, usize, f64, StepReport) -> bool,
) -> Result<(), MasterError> {
    for n in 0..steps {
        let time = start + n as f64 * step;
        let report = master.step(system, time, step)?;
        let next = start + (n + 1) as f64 * step;
        if !after_step(system, n + 1, next, report) {
            break;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
