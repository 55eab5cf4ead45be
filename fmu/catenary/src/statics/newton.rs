//! Newton's method with load stepping for $R(q) = 0$.

use super::StaticsError;
use crate::assembly::{Assembly, LoadCase};
use crate::linalg::SparseFactor;

/// Newton parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Converged when the largest residual is below this (N), default 1e-4 N.
    pub residual_tolerance: f64,
    /// ... or when the largest increment is below this (m), default 1e-11 m.
    pub increment_tolerance: f64,
    /// Iterations per load step, default 40.
    pub max_iterations: usize,
    /// The loads are applied in this many equal steps, default 1.
    pub load_steps: usize,
    /// Whether gravity is stepped too (true, from a stress-free start) or applied in full
    /// from the first step (false, from an equilibrium under gravity: only `extra` steps).
    pub step_gravity: bool,
    /// Largest change of any unknown per iteration (m), default 0.5 m.
    pub max_increment: f64,
    /// Residual (N) accepted when `max_iterations` are used up without reaching
    /// `residual_tolerance`, default 0 (never). A dropper whose static end point sits at its
    /// slack/taut switch makes Newton alternate between the two tangents and leaves a few
    /// 1e-2 N at its end node however many iterations follow (a strain of ~1e-7); a caller
    /// whose own tolerance is coarser (the dynamics' first step) may accept that.
    pub stalled_residual_tolerance: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self {
            residual_tolerance: 1e-4,
            increment_tolerance: 1e-11,
            max_iterations: 40,
            load_steps: 1,
            step_gravity: true,
            max_increment: 0.5,
            stalled_residual_tolerance: 0.0,
        }
    }
}

/// What the solve did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonReport {
    /// Newton iterations over all load steps.
    pub iterations: usize,
    /// Final largest residual (N).
    pub residual: f64,
}

fn max_abs(v: &[f64]) -> (f64, usize) {
    v.iter().enumerate().fold(
        (0.0, 0),
        |(m, i), (j, x)| if x.abs() > m { (x.abs(), j) } else { (m, i) },
    )
}

/// Solves static equilibrium from configuration `q` (all coordinates; updated in place)
/// under gravity (stepped up to `load.gravity_factor`), balance weights and `extra`
/// (a load over the unknowns).
///
/// # Errors
/// [`StaticsError::NotConverged`] naming the load factor and residual;
/// [`StaticsError::Linalg`] for a singular tangent.
pub fn solve_equilibrium(
    asm: &Assembly,
    q: &mut [f64],
    load: LoadCase,
    extra: Option<&[f64]>,
    options: NewtonOptions,
) -> Result<NewtonReport, StaticsError> {
    let n = asm.dof_count();
    let mut factor = SparseFactor::try_new(asm.pattern().symbolic())?;
    let mut residual = vec![0.0; n];
    let mut trial = vec![0.0; n];
    let mut values = vec![0.0; asm.value_count()];
    let mut iterations = 0;
    let steps = options.load_steps.max(1);
    let mut last = 0.0;
    for step in 1..=steps {
        let fraction = step as f64 / steps as f64;
        let factor_now = if options.step_gravity {
            load.gravity_factor * fraction
        } else {
            load.gravity_factor
        };
        let mut external = asm.external_force(LoadCase {
            gravity_factor: factor_now,
        });
        if let Some(f) = extra {
            let scale = step as f64 / steps as f64;
            external
                .iter_mut()
                .zip(f)
                .for_each(|(e, f)| *e += scale * f);
        }
        let mut converged = false;
        for _ in 0..options.max_iterations {
            asm.residual_and_tangent_into(q, &external, &mut residual, &mut values);
            let (r, worst) = max_abs(&residual);
            last = r;
            if !r.is_finite() {
                return Err(StaticsError::NonFinite {
                    iteration: iterations,
                });
            }
            if r < options.residual_tolerance {
                converged = true;
                break;
            }
            let k = asm.pattern().matrix(&values);
            let f = factor.factorize(&k)?;
            let mut du: Vec<f64> = residual.iter().map(|r| -r).collect();
            f.solve_in_place(&mut du, n);
            let (big, _) = max_abs(&du);
            let mut scale = if big > options.max_increment {
                options.max_increment / big
            } else {
                1.0
            };
            // Backtracking on the residual norm: a dropper switching between slack and taut
            // makes full Newton steps cycle.
            let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
            let r_norm = norm(&residual);
            let base = q.to_vec();
            for attempt in 0..8 {
                asm.add_to_unknowns(&du, q, scale);
                asm.internal_force_into(q, &mut trial, None);
                trial.iter_mut().zip(&external).for_each(|(t, e)| *t -= e);
                if norm(&trial) < r_norm || attempt == 7 {
                    break;
                }
                q.copy_from_slice(&base);
                scale *= 0.5;
            }
            iterations += 1;
            if big * scale < options.increment_tolerance {
                converged = true;
                break;
            }
            let _ = worst;
        }
        if !converged {
            asm.residual_and_tangent_into(q, &external, &mut residual, &mut values);
            let (r, worst) = max_abs(&residual);
            if r < options.stalled_residual_tolerance {
                last = r;
                continue;
            }
            return Err(StaticsError::NotConverged {
                load_factor: factor_now,
                residual: r,
                iterations,
                worst_dof: worst,
            });
        }
    }
    Ok(NewtonReport {
        iterations,
        residual: last,
    })
}
