//! Jacobi step: inputs from the outputs at t_n, all slaves step, all outputs are read.

use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, SystemError};

pub(super) fn step<S: Slave>(
    system: &mut CoupledSystem<S>,
    time: f64,
    step: f64,
) -> Result<super::StepReport, SystemError> {
    let start_values = system.connection_values();
    for slave in 0..system.slaves.len() {
        system.apply_inputs(slave, |c| start_values[c])?;
    }
    for slave in &mut system.slaves {
        slave.step(time, step)?;
    }
    system.refresh_all(time + step)?;
    Ok(super::StepReport { passes: 1 })
}
