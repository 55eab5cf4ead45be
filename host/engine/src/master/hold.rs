//! The values an explicit master holds each input at over a step (see [`Hold`]).
//!
//! With [`Hold::Extrapolated`] the rules are the iterative master's (force at the step mean
//! (F_n + F_{n+1})/2, position at x_n, velocity at the secant (x_{n+1} − x_n)/h), using the
//! end values of slaves that have already stepped (Gauss-Seidel) and, for the others, second
//! order predictions from the last two communication points: the step-mean force
//! F_n + (F_n − F_{n−1})/2 and the secant velocity v_n + (v_n − v_{n−1})/2 (= v(t_n + h/2) to
//! O(h²)). Without a previous point (first step) the start value is used.

use super::settings::Hold;
use crate::coupling::slave::Slave;
use crate::coupling::system::{CoupledSystem, Quantity};

/// Held value of every connection for the next slave to step.
///
/// `start`: connection values at t_n; `previous`: at t_{n−1} if known; `stepped[s]`: slave s
/// has already stepped to t_{n+1}, so the system's current values of its outputs are end values.
pub(super) fn held_values<S: Slave>(
    system: &CoupledSystem<S>,
    hold: Hold,
    start: &[f64],
    previous: Option<&[f64]>,
    stepped: &[bool],
    step: f64,
) -> Vec<f64> {
    let current = system.connection_values();
    let extrapolated_mean = |c: usize| previous.map_or(start[c], |p| 1.5 * start[c] - 0.5 * p[c]);
    system
        .connections()
        .iter()
        .enumerate()
        .map(|(c, connection)| {
            let done = stepped[connection.from.slave];
            match (hold, connection.quantity) {
                (Hold::Sample, _) => {
                    if done {
                        current[c]
                    } else {
                        start[c]
                    }
                }
                (Hold::Extrapolated, Quantity::Force) => {
                    if done {
                        0.5 * (start[c] + current[c])
                    } else {
                        extrapolated_mean(c)
                    }
                }
                (Hold::Extrapolated, Quantity::Position) => start[c],
                (Hold::Extrapolated, Quantity::Velocity { position }) => {
                    if done {
                        (current[position] - start[position]) / step
                    } else {
                        extrapolated_mean(c)
                    }
                }
            }
        })
        .collect()
}
