//! Elasticity: contact-wire uplift per unit upward force.
//!
//! [`elasticity_tangent`] solves $K\,\delta u = f$ with the tangent at the static
//! equilibrium: the limit $F \to 0$ of a static solve with an upward force $F$ (the
//! droppers stay taut). [`elasticity_nonlinear`] applies a finite force $F$ and solves
//! the full nonlinear equilibrium; with slack droppers it depends on $F$.

use super::{NewtonOptions, StaticsError, solve_equilibrium};
use crate::assembly::{Assembly, LoadCase};
use crate::linalg::SparseFactor;
use crate::mesh::WirePoint;
use nalgebra::Vector3;

/// Load cases solved together by [`elasticity_tangent`] (memory 8 n bytes each).
const POINTS_PER_SOLVE: usize = 16;

/// Elasticity (m/N) at each point, from the tangent at equilibrium `q`.
///
/// # Errors
/// [`StaticsError::Linalg`] if the tangent is singular.
pub fn elasticity_tangent(
    asm: &Assembly,
    q: &[f64],
    points: &[WirePoint],
) -> Result<Vec<f64>, StaticsError> {
    let n = asm.dof_count();
    let k = asm.tangent(q);
    let mut factor = SparseFactor::try_new(asm.pattern().symbolic())?;
    let f = factor.factorize(&k)?;
    // A few load cases per solve: the right-hand sides stay a bounded multiple of n.
    let mut out = Vec::with_capacity(points.len());
    let mut rhs = Vec::with_capacity(n * POINTS_PER_SOLVE.min(points.len()));
    for chunk in points.chunks(POINTS_PER_SOLVE) {
        rhs.clear();
        for p in chunk {
            rhs.extend(asm.point_load(*p, Vector3::new(0.0, 0.0, 1.0)));
        }
        f.solve_in_place(&mut rhs, n);
        out.extend(
            chunk
                .iter()
                .enumerate()
                .map(|(i, p)| asm.vertical_displacement(*p, &rhs[i * n..(i + 1) * n])),
        );
    }
    Ok(out)
}

/// Elasticity (m/N) at `point` from a nonlinear static solve with an upward force `force`
/// (N) added to equilibrium `q`: (uplift under the force) / `force`. Droppers near the
/// force go slack when the uplift exceeds their stretch, so the value grows with `force`.
///
/// # Errors
/// As [`solve_equilibrium`].
pub fn elasticity_nonlinear(
    asm: &Assembly,
    q: &[f64],
    point: WirePoint,
    force: f64,
) -> Result<f64, StaticsError> {
    let extra = asm.point_load(point, Vector3::new(0.0, 0.0, force));
    let mut loaded = q.to_vec();
    // A dropper that ends exactly at its slack/taut switch makes Newton alternate between
    // the two tangents with a small residual left: accept 1e-4 of the applied force.
    let options = NewtonOptions {
        max_iterations: 60,
        residual_tolerance: 1e-4 * (1.0 + force.abs()),
        step_gravity: false,
        ..Default::default()
    };
    solve_equilibrium(asm, &mut loaded, LoadCase::default(), Some(&extra), options)?;
    let du: Vec<f64> = {
        let mut d = vec![0.0; asm.dof_count()];
        for (c, dof) in asm.mesh.dof_of.iter().enumerate() {
            if let Some(dof) = dof {
                d[dof.0] = loaded[c] - q[c];
            }
        }
        d
    };
    Ok(asm.vertical_displacement(point, &du) / force)
}
