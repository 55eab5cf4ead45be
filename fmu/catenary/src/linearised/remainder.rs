//! The nonlinear remainder of the structure's force beside its linearisation: what turns the
//! linearised stepper into a solver of the full nonlinear model (`model = split`).
//!
//! $g(q, \dot q) = f(q, \dot q) - r_0 - K_0 (q - q_0) - D_s \dot q - \sum_\text{changed} \Delta_k$,
//! the structure's exact force less the linear model of [`super::LinearisedStepper`] (the
//! slack droppers' exact other branch $\Delta_k$ included there already). A step solves the
//! linear model with $g$ held as a known force, then evaluates $g$ at the result: the full
//! nonlinear residual there is $R = g_\text{new} - g_\text{held}$ (the linear part is solved
//! exactly), checked against the nonlinear stepper's tolerance; if it misses, the step is
//! solved again with $g_\text{new}$ (one more envelope solve). The first guess is $g$ at the
//! step's start state, a function of the state alone: a restored state continues bit for bit.

use nalgebra::SVector;

use super::DropperCorrection;
use super::local::LocalMembers;
use super::moved::{Forced, MovedElements};
use crate::contact::ContactSystem;
use crate::dynamics::{DynamicSystem, SymmetricLower};

/// The remainder's matrices, its value at the start state and scratch.
pub(super) struct Remainder {
    /// $K_0$ of the structure (no contacts).
    stiffness: SymmetricLower,
    /// Ground-spring dampers $D_s$: (unknown, damping).
    springs: Vec<(usize, f64)>,
    /// The full $g$ at the state the next step starts from (valid while `current`).
    pub(super) at_start: Vec<f64>,
    pub(super) current: bool,
    /// $g$ held in the linear solve of the current pass.
    pub(super) held: Vec<f64>,
    /// $g$ at the current trial iterate, full and less the exact members.
    pub(super) trial_full: Vec<f64>,
    pub(super) trial: Vec<f64>,
    force: Vec<f64>,
    displacement: Vec<f64>,
    product: Vec<f64>,
    /// Trial unknowns and velocities.
    pub(super) q: Vec<f64>,
    pub(super) v: Vec<f64>,
    /// The elements summed one by one when the threshold is positive; `None`: the whole
    /// structure's force.
    moved: Option<MovedElements>,
}

impl Remainder {
    pub(super) fn new(
        stiffness: SymmetricLower,
        springs: Vec<(usize, f64)>,
        n: usize,
        moved: Option<MovedElements>,
    ) -> Self {
        Self {
            moved,
            stiffness,
            springs,
            at_start: vec![0.0; n],
            current: false,
            held: vec![0.0; n],
            trial_full: vec![0.0; n],
            trial: vec![0.0; n],
            force: vec![0.0; n],
            displacement: vec![0.0; n],
            product: vec![0.0; n],
            q: vec![0.0; n],
            v: vec![0.0; n],
        }
    }

    /// Whether the elements are summed one by one over those that moved
    /// ([`MovedElements`]).
    pub(super) fn by_element(&self) -> bool {
        self.moved.is_some()
    }

    /// The remainder $g$ at (`q`, `v`) into `out`: the whole structure's force less its
    /// linearisation, or summed over the elements that moved and the `forced` ones. Returns
    /// the largest $|f_i|$ of the structure's force (the scale of the relative tolerance);
    /// 0 when summed by element, which does not form the whole force.
    pub(super) fn evaluate(
        &mut self,
        system: &mut ContactSystem<'_>,
        t: f64,
        (q, v): (&[f64], &[f64]),
        (q0, r0): (&[f64], &[f64]),
        forced: &Forced<'_>,
        out: Which,
    ) -> f64 {
        let n = q.len();
        if let Some(moved) = &mut self.moved {
            let g = match out {
                Which::AtStart => &mut self.at_start,
                Which::Trial => &mut self.trial_full,
            };
            moved.evaluate(&q[..n], forced, &mut g[..n]);
            return 0.0;
        }
        system.structure_mut().force(t, q, v, &mut self.force, None);
        for ((d, q), q0) in self.displacement[..n].iter_mut().zip(q).zip(q0) {
            *d = q - q0;
        }
        self.stiffness
            .multiply(&self.displacement, &mut self.product);
        let g = match out {
            Which::AtStart => &mut self.at_start,
            Which::Trial => &mut self.trial_full,
        };
        let (f, k, r0) = (&self.force[..n], &self.product[..n], &r0[..n]);
        let mut scale: f64 = 0.0;
        for i in 0..n {
            g[i] = f[i] - r0[i] - k[i];
            scale = scale.max(f[i].abs());
        }
        for &(dof, c) in &self.springs {
            g[dof] -= c * v[dof];
        }
        scale
    }

    /// The remainder the iteration holds: `full` less the members solved exactly in the small
    /// system (changed droppers, local members) at unknowns `q`, into `out`.
    pub(super) fn without_exact(
        full: &[f64],
        out: &mut [f64],
        q: &[f64],
        droppers: &[DropperCorrection],
        changed: &[bool],
        local: &LocalMembers,
    ) {
        out.copy_from_slice(full);
        for (d, _) in droppers.iter().zip(changed).filter(|(_, on)| **on) {
            let e = SVector::<f64, 12>::from_fn(|i, _| d.dofs[i].map_or(d.e0[i], |dof| q[dof]));
            let (change, _) = d.change(&e);
            for (j, dof) in d.dofs.iter().enumerate() {
                if let Some(dof) = dof {
                    out[*dof] -= change[j];
                }
            }
        }
        for &id in &local.chosen {
            let m = local.get(id);
            let (change, _) = m.change(&m.coordinates(|dof| q[dof]));
            for (j, dof) in m.dofs.iter().enumerate() {
                if let Some(dof) = dof {
                    out[*dof] -= change[j];
                }
            }
        }
    }
}

/// Where [`Remainder::evaluate`] writes.
#[derive(Clone, Copy)]
pub(super) enum Which {
    AtStart,
    Trial,
}
