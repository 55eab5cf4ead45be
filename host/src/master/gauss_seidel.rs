//! Gauss-Seidel step: slaves in a fixed order, each with the newest outputs available.

use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, SystemError};

pub(super) fn step<S: Slave>(
    system: &mut CoupledSystem<S>,
    order: &[usize],
    time: f64,
    step: f64,
) -> Result<super::StepReport, SystemError> {
    for &slave in order {
        system.apply_current_inputs(slave)?;
        system.slaves[slave].step(time, step)?;
        system.refresh(slave, time + step)?;
    }
    Ok(super::StepReport { passes: 1 })
}
