//! Jacobi step: inputs from the outputs at t_n (held as [`Hold`] says), all slaves step, all
//! outputs are read.

use super::settings::Hold;
use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, SystemError};

pub(super) fn step<S: Slave>(
    system: &mut CoupledSystem<S>,
    hold: Hold,
    time: f64,
    step: f64,
) -> Result<super::StepReport, SystemError> {
    let start = system.connection_values();
    let previous = system.take_previous_values();
    let stepped = vec![false; system.slaves.len()];
    let held = super::hold::held_values(system, hold, &start, previous.as_deref(), &stepped, step);
    for slave in 0..system.slaves.len() {
        system.apply_inputs(slave, |c| held[c])?;
    }
    for slave in &mut system.slaves {
        slave.step(time, step)?;
    }
    system.refresh_all(time + step)?;
    system.set_previous_values(start);
    Ok(super::StepReport { passes: 1 })
}
