//! Gauss-Seidel step: slaves in a fixed order, each with the newest outputs available, held
//! as [`Hold`] says.

use super::settings::Hold;
use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, SystemError};

pub(super) fn step<S: Slave>(
    system: &mut CoupledSystem<S>,
    order: &[usize],
    hold: Hold,
    time: f64,
    step: f64,
) -> Result<super::StepReport, SystemError> {
    let start = system.connection_values();
    let previous = system.take_previous_values();
    let mut stepped = vec![false; system.slaves.len()];
    for &slave in order {
        let held =
            super::hold::held_values(system, hold, &start, previous.as_deref(), &stepped, step);
        system.apply_inputs(slave, |c| held[c])?;
        system.slaves[slave].step(time, step)?;
        system.refresh(slave, time + step)?;
        stepped[slave] = true;
    }
    system.set_previous_values(start);
    Ok(super::StepReport { passes: 1 })
}
