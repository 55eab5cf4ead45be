//! The monolithic reference run: the catenary model and the pantograph models stepped in one
//! process without FMI, the yardstick for the co-simulation error (docs/cosimulation.md).
//!
//! It needs the catenary crate's dynamic coupling API (design.md: "the monolithic pantograph
//! trait lives in the consumer (`catenary::coupling`) and the host writes the adapters"),
//! which issue 4 delivers. Until the catenary crate exports it, [`run`] reports exactly that.

use crate::scenario::Scenario;

/// Why the monolithic run cannot be done.
#[derive(Debug, thiserror::Error)]
pub enum MonolithicError {
    /// The catenary crate has no dynamic coupling API yet.
    #[error(
        "the monolithic reference run needs the catenary crate's dynamic coupling API \
         (`catenary::coupling`: an in-process pantograph trait and a time stepper, issue 4), \
         which does not exist yet (co-simulation runs, and `cosim-study --reference fine-iterative`, work without it)"
    )]
    CatenaryCouplingMissing,
}

/// Runs `scenario` monolithically.
///
/// # Errors
/// [`MonolithicError::CatenaryCouplingMissing`] until the catenary crate provides the API.
pub fn run(scenario: &Scenario) -> Result<crate::cosim::RunOutcome, MonolithicError> {
    let _ = scenario;
    Err(MonolithicError::CatenaryCouplingMissing)
}
