//! Form-finding (TCUD): unstrained dropper lengths, steady-arm hinge heights and
//! messenger-support rest heights are unknowns beside the coordinates, solved so that the
//! contact wire sits at its design height (pre-sag) at every dropper and support and the
//! messenger at its design height at every support, in static equilibrium under gravity.
//! The wires carry their design tensions in the sagged state: balance weights apply them,
//! and the mesher's unstrained element lengths $l_0 = l/(1 + T/EA)$ put the nodes at their
//! design x.
//!
//! Entry point: [`form_find`]. Newton on the augmented system
//! $\begin{bmatrix}K & B\\ G & 0\end{bmatrix}\begin{bmatrix}\delta u\\ \delta p\end{bmatrix}
//! = -\begin{bmatrix}R\\ c\end{bmatrix}$, $B = \partial R/\partial p$, $G$ the selection of the
//! targeted heights, $c$ the height errors. $G\,\delta u = -c$ fixes the increment of every
//! targeted coordinate, so its column of $K$ moves to the right-hand side and the column of
//! its unknown $p$ (a dropper's, steady arm's or spring's: local, inside the pattern of $K$)
//! takes its place: one square sparse system with the pattern of $K$, factorised by LU, per
//! iteration. Cost and memory are linear in the number of unknowns (a Schur complement
//! $G K^{-1} B$ would need one dense solve per target: quadratic in the line length).

use crate::assembly::{Assembly, AssemblyError, LoadCase};
use crate::linalg::{LinalgError, SparseFactor};
use crate::mesh::FormUnknown;
use faer::sparse::SparseColMat;
use nalgebra::SVector;

/// Form-finding parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FormFindOptions {
    /// Largest height error accepted (m), default 1e-6 m.
    pub height_tolerance: f64,
    /// Largest residual accepted (N), default 1e-4 N (round-off floor ~2e-5 N at 22 kN).
    pub residual_tolerance: f64,
    /// Iteration limit, default 30.
    pub max_iterations: usize,
}

impl Default for FormFindOptions {
    fn default() -> Self {
        Self {
            height_tolerance: 1e-6,
            residual_tolerance: 1e-4,
            max_iterations: 30,
        }
    }
}

/// What the form-finding did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FormFindReport {
    /// Newton iterations.
    pub iterations: usize,
    /// Largest height error at the end (m).
    pub height_error: f64,
    /// Largest residual at the end (N).
    pub residual: f64,
}

/// Form-finding failed.
#[derive(Debug, thiserror::Error)]
pub enum FormFindError {
    /// Newton on the augmented system did not converge.
    #[error(
        "form-finding did not converge in {iterations} iterations: largest height error {height_error:.3e} m at {worst_target}, largest force residual {residual:.3e} N"
    )]
    NotConverged {
        /// Iterations used.
        iterations: usize,
        /// Largest height error (m).
        height_error: f64,
        /// Which target it is.
        worst_target: String,
        /// Largest residual (N).
        residual: f64,
    },
    /// The heights do not depend on the unknowns (e.g. a slack dropper or an unloaded arm).
    #[error(
        "form-finding: the {target} cannot be adjusted (singular sensitivity; a slack dropper or an unloaded steady arm?)"
    )]
    Singular {
        /// Which target.
        target: String,
    },
    /// A sensitivity falls outside the column of its target (a mesh defect: the unknown
    /// does not act on an element at the targeted coordinate).
    #[error(
        "form-finding: the unknown of the {target} does not act at the targeted coordinate (mesh defect)"
    )]
    Structure {
        /// Which target.
        target: String,
    },
    /// The design pre-sag needs a dropper of no length (or less): the contact wire cannot
    /// hang that high (or the messenger sags below it).
    #[error(
        "form-finding: the design {design} at dropper {dropper} of span {span} (section {section}) cannot be reached: it needs that dropper to be {length:.3} m long (unstrained); lower the contact wire there (a larger pre-sag) or raise the messenger (a larger encumbrance)"
    )]
    ImpossiblePreSag {
        /// Section index.
        section: usize,
        /// Span index.
        span: usize,
        /// Dropper number in the span (1-based; stitch droppers from 101).
        dropper: usize,
        /// The design value that cannot be met: `pre-sag 0.9 m` (regular droppers) or
        /// `contact-wire height 5.2 m` (stitch droppers).
        design: String,
        /// Unstrained length the Newton step asked for (m, ≤ 0).
        length: f64,
    },
    /// A dropper became slack or its length non-positive.
    #[error("form-finding: {0}")]
    Element(#[from] AssemblyError),
    /// A linear solve failed.
    #[error("form-finding: {0}")]
    Linalg(#[from] LinalgError),
}

fn unknown_label(asm: &Assembly, u: FormUnknown) -> String {
    match u {
        FormUnknown::DropperLength(i) => {
            let (s, sp, n) = asm.mesh.droppers[i].label;
            format!("contact wire at dropper {n} of span {sp} (section {s})")
        }
        FormUnknown::HingeHeight(i) => {
            let (s, sp) = asm.mesh.steady_arms[i].label;
            format!("contact wire at support {sp} (section {s})")
        }
        FormUnknown::SpringRest(i) => format!("messenger at the support of spring {i}"),
    }
}

fn value_of(asm: &Assembly, q: &[f64], u: FormUnknown) -> f64 {
    match u {
        FormUnknown::DropperLength(i) => asm.mesh.droppers[i].l0,
        FormUnknown::HingeHeight(i) => q[hinge_z(asm, i)],
        FormUnknown::SpringRest(i) => asm.mesh.springs[i].rest,
    }
}

fn hinge_z(asm: &Assembly, i: usize) -> usize {
    let hinge = asm.mesh.steady_arms[i].nodes[1];
    asm.mesh.nodes[hinge.0].position[2].0
}

fn set_value(
    asm: &mut Assembly,
    q: &mut [f64],
    u: FormUnknown,
    v: f64,
) -> Result<(), AssemblyError> {
    match u {
        FormUnknown::DropperLength(i) => asm.set_dropper_length(i, v)?,
        FormUnknown::HingeHeight(i) => q[hinge_z(asm, i)] = v,
        FormUnknown::SpringRest(i) => asm.mesh.springs[i].rest = v,
    }
    Ok(())
}

/// Column $\partial R/\partial p$ of one unknown: (unknown index, value) pairs, at most 12.
fn sensitivity(asm: &Assembly, q: &[f64], u: FormUnknown, out: &mut Vec<(usize, f64)>) {
    out.clear();
    let mesh = &asm.mesh;
    match u {
        FormUnknown::DropperLength(i) => {
            let ids = mesh.ancf_coordinates(mesh.droppers[i].nodes);
            let e = SVector::<f64, 12>::from_fn(|k, _| q[ids[k].0]);
            let kernel = &asm.dropper_kernels()[i];
            let d = kernel.d_internal_force_d_l0(&e) - kernel.d_gravity_force_d_l0(mesh.gravity);
            for k in 0..12 {
                if let Some(dof) = mesh.dof(ids[k]) {
                    out.push((dof.0, d[k]));
                }
            }
        }
        FormUnknown::HingeHeight(i) => {
            let ids = mesh.truss_coordinates(mesh.steady_arms[i].nodes);
            let e = SVector::<f64, 6>::from_fn(|k, _| q[ids[k].0]);
            let (_, k) = asm.steady_arm_kernels()[i].internal_force_and_tangent(&e);
            for r in 0..6 {
                if let Some(dof) = mesh.dof(ids[r]) {
                    out.push((dof.0, k[(r, 5)]));
                }
            }
        }
        FormUnknown::SpringRest(i) => {
            let s = &mesh.springs[i];
            if let Some(dof) = mesh.dof(s.coordinate) {
                out.push((dof.0, -s.stiffness));
            }
        }
    }
}

/// Turns $K$ into the matrix of the form-finding step: the column of each targeted unknown
/// `rows[j]` becomes the sensitivity of unknown `j`, and `rhs` (holding $-R$) gets the moved
/// columns times the prescribed increments `increments[j]` ($z_j - q_j$).
fn replace_target_columns(
    asm: &Assembly,
    q: &[f64],
    targets: &[crate::mesh::HeightTarget],
    rows: &[usize],
    increments: &[f64],
    k: &mut SparseColMat<usize, f64>,
    rhs: &mut [f64],
) -> Result<(), FormFindError> {
    let col_ptr = k.symbolic().col_ptr().to_vec();
    let row_idx = k.symbolic().row_idx().to_vec();
    let values = k.val_mut();
    let mut column = Vec::with_capacity(12);
    for (j, t) in targets.iter().enumerate() {
        let (a, b) = (col_ptr[rows[j]], col_ptr[rows[j] + 1]);
        for (r, v) in row_idx[a..b].iter().zip(&mut values[a..b]) {
            rhs[*r] -= *v * increments[j];
            *v = 0.0;
        }
        sensitivity(asm, q, t.unknown, &mut column);
        for &(r, v) in &column {
            let Ok(slot) = row_idx[a..b].binary_search(&r) else {
                return Err(FormFindError::Structure {
                    target: unknown_label(asm, t.unknown),
                });
            };
            values[a + slot] += v;
        }
    }
    Ok(())
}

fn impossible_pre_sag(asm: &Assembly, i: usize, length: f64) -> FormFindError {
    let mesh = &asm.mesh;
    let dropper = &mesh.droppers[i];
    let (section, span, number) = dropper.label;
    // The design pre-sag of the contact-wire node the dropper hangs from.
    let cw_z = mesh.nodes[dropper.nodes[0].0].position[2];
    let design = match mesh
        .contact_points
        .iter()
        .find(|p| mesh.nodes[p.node.0].position[2] == cw_z)
    {
        Some(point) => format!("pre-sag {} m", point.pre_sag),
        None => format!(
            "contact-wire height {} m",
            mesh.height_targets
                .iter()
                .find(|t| t.coordinate == cw_z)
                .map_or(f64::NAN, |t| t.z)
        ),
    };
    FormFindError::ImpossiblePreSag {
        section,
        span,
        dropper: number,
        design,
        length,
    }
}

/// Runs the form-finding on `asm` from configuration `q` (updated in place to the
/// equilibrium; dropper lengths, hinge heights and spring rests are changed in `asm`).
///
/// # Errors
/// [`FormFindError::NotConverged`] naming the worst height target.
pub fn form_find(
    asm: &mut Assembly,
    q: &mut [f64],
    options: FormFindOptions,
) -> Result<FormFindReport, FormFindError> {
    let n = asm.dof_count();
    let targets = asm.mesh.height_targets.clone();
    let np = targets.len();
    let rows: Vec<usize> = targets
        .iter()
        .map(|t| {
            asm.mesh
                .dof(t.coordinate)
                .expect("targeted heights are unknowns")
                .0
        })
        .collect();
    // Two targets on one coordinate would make the step singular.
    let mut seen = vec![false; n];
    for (t, &r) in targets.iter().zip(&rows) {
        if std::mem::replace(&mut seen[r], true) {
            return Err(FormFindError::Singular {
                target: unknown_label(asm, t.unknown),
            });
        }
    }
    drop(seen);
    let mut factor = SparseFactor::try_new(asm.pattern().symbolic())?;
    let mut residual = vec![0.0; n];
    let mut values = vec![0.0; asm.value_count()];
    let mut step = vec![0.0; n];
    let mut increments = vec![0.0; np];
    let mut last = (f64::INFINITY, f64::INFINITY, 0usize);
    for iteration in 0..=options.max_iterations {
        // Dropper weights follow their unstrained lengths.
        let external = asm.external_force(LoadCase::default());
        asm.residual_and_tangent_into(q, &external, &mut residual, &mut values);
        let r_max = residual.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
        let (c_max, worst) = targets
            .iter()
            .enumerate()
            .map(|(i, t)| ((q[t.coordinate.0] - t.z).abs(), i))
            .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a });
        last = (c_max, r_max, worst);
        if c_max < options.height_tolerance && r_max < options.residual_tolerance {
            return Ok(FormFindReport {
                iterations: iteration,
                height_error: c_max,
                residual: r_max,
            });
        }
        if iteration == options.max_iterations {
            break;
        }
        // K δu + B δp = −R with δu = z − q at the targets: unknowns (δu off the targets, δp).
        for (inc, t) in increments.iter_mut().zip(&targets) {
            *inc = t.z - q[t.coordinate.0];
        }
        step.iter_mut().zip(&residual).for_each(|(s, r)| *s = -r);
        let mut k = asm.pattern().matrix(&values);
        replace_target_columns(asm, q, &targets, &rows, &increments, &mut k, &mut step)?;
        let f = factor.factorize_general(&k)?;
        f.solve_in_place(&mut step, n);
        if let Some(j) = (0..np).find(|&j| !step[rows[j]].is_finite()) {
            return Err(FormFindError::Singular {
                target: unknown_label(asm, targets[j].unknown),
            });
        }
        let dp: Vec<f64> = rows.iter().map(|&r| step[r]).collect();
        for (&r, &inc) in rows.iter().zip(&increments) {
            step[r] = inc;
        }
        asm.add_to_unknowns(&step, q, 1.0);
        for (j, t) in targets.iter().enumerate() {
            let v = value_of(asm, q, t.unknown) + dp[j];
            if let FormUnknown::DropperLength(i) = t.unknown
                && (v.is_nan() || v <= 0.0)
            {
                return Err(impossible_pre_sag(asm, i, v));
            }
            set_value(asm, q, t.unknown, v)?;
        }
    }
    Err(FormFindError::NotConverged {
        iterations: options.max_iterations,
        height_error: last.0,
        worst_target: targets
            .get(last.2)
            .map_or_else(String::new, |t| unknown_label(asm, t.unknown)),
        residual: last.1,
    })
}

#[cfg(test)]
mod tests;
