//! Iterative step with rollback (see the module doc of `master` for the hold rules).

use super::settings::{Hold, Iteration};
use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, Quantity};

use super::{MasterError, StepReport};

/// The values each input is held at over the step, from the start and end outputs.
fn held_values<S: Slave>(
    system: &CoupledSystem<S>,
    start: &[f64],
    end: &[f64],
    step: f64,
) -> Vec<f64> {
    system
        .connections()
        .iter()
        .enumerate()
        .map(|(c, connection)| match connection.quantity {
            Quantity::Force => 0.5 * (start[c] + end[c]),
            Quantity::Position => start[c],
            Quantity::Velocity { position } => (end[position] - start[position]) / step,
        })
        .collect()
}

fn tolerance(settings: &Iteration, quantity: Quantity, value: f64) -> f64 {
    let absolute = match quantity {
        Quantity::Force => settings.force_tolerance_n,
        Quantity::Position => settings.position_tolerance_m,
        Quantity::Velocity { .. } => settings.velocity_tolerance_m_s,
    };
    absolute + settings.relative_tolerance * value.abs()
}

pub(super) fn step<S: Slave>(
    system: &mut CoupledSystem<S>,
    settings: &Iteration,
    time: f64,
    step: f64,
) -> Result<StepReport, MasterError> {
    let at = |source| MasterError::System { time, source };
    let start = system.connection_values();
    for slave in &mut system.slaves {
        slave.save().map_err(|e| at(e.into()))?;
    }
    // First pass: the extrapolating Jacobi predictor (fewer passes than the start values).
    let previous = system.take_previous_values();
    let mut held = super::hold::held_values(
        system,
        Hold::Extrapolated,
        &start,
        previous.as_deref(),
        &vec![false; system.slaves.len()],
        step,
    );
    system.set_previous_values(start.clone());
    let mut worst = (String::new(), f64::INFINITY, 0.0);
    for pass in 1..=settings.max_iterations {
        if pass > 1 {
            for slave in &mut system.slaves {
                slave.restore().map_err(|e| at(e.into()))?;
            }
        }
        for slave in 0..system.slaves.len() {
            system.apply_inputs(slave, |c| held[c]).map_err(at)?;
        }
        for slave in &mut system.slaves {
            slave.step(time, step).map_err(|e| at(e.into()))?;
        }
        system.refresh_all(time + step).map_err(at)?;
        let end = system.connection_values();
        let next = held_values(system, &start, &end, step);
        // Largest change relative to its tolerance.
        let mut converged = true;
        let mut largest = 0.0;
        for (c, connection) in system.connections().iter().enumerate() {
            let change = (next[c] - held[c]).abs();
            let allowed = tolerance(settings, connection.quantity, next[c]);
            if change > allowed {
                converged = false;
            }
            if change / allowed >= largest {
                largest = change / allowed;
                worst = (connection.to.name.clone(), change, allowed);
            }
        }
        if converged {
            return Ok(StepReport { passes: pass });
        }
        held = next;
    }
    Err(MasterError::NotConverged {
        time,
        iterations: settings.max_iterations,
        connection: worst.0,
        change: worst.1,
        tolerance: worst.2,
    })
}
