//! The linearised catenary: constant matrices about the form-found static equilibrium, one
//! factorisation for the whole run, the moving contacts and the slack droppers as local
//! low-rank corrections.
//!
//! Entry point: [`LinearisedStepper`] (Newmark, $\alpha_m = \alpha_f = 0$), built from the
//! [`ContactSystem`] at its static state $q_0$ and stepped like [`crate::dynamics::Stepper`].
//!
//! Model. The net force of the structure is its tangent expansion at $q_0$,
//! $f(q, \dot q) = r_0 + K_0 (q - q_0) + D_s \dot q$ ($r_0 = f(q_0)$, $K_0$ the tangent,
//! $D_s$ the ground-spring dampers); the damping is the nonlinear model's,
//! $C = \alpha M + \beta K_0 + C_x$ with $C_x = \beta(K_0^c - K_0)$ the stiffness-proportional
//! damping of the contacts at the start (the nonlinear stepper takes $C$ from the tangent
//! with contacts, $K_0^c$). Two events leave the linear model, both local:
//! - a penalty contact $F_i = k_i \max(0, z_{c,i} - s_i^\top q)$ at the contact-wire point
//!   under the collector at $t_{n+1}$ ($s_i$ the vertical row of the Hermite shape matrix:
//!   four unknowns of one element), exact in $q$;
//! - a dropper whose taut/slack bit differs from the static state: its force is the other
//!   branch of its tension-only law, exact ([`crate::element::AncfCable::slack_force_and_tangent`]),
//!   instead of the linearised reference branch: a nonlinear term on its 12 coordinates,
//!   solved by Newton on the small system below.
//!
//! Step. With $J = j_m M + j_k K_0 + \gamma\Delta t\,(C_x + D_s)$, $j_m = 1 + \gamma\Delta t\,\alpha$,
//! $j_k = \gamma\Delta t\,\beta + \beta_N\Delta t^2$ and the predictor $\tilde q$, $\tilde v$, the
//! acceleration without events is $a^0 = -J^{-1}b - p/j_k$ with
//! $p = \beta\tilde v + \tilde q - q_0$ and
//! $b = M(\alpha\tilde v - (j_m/j_k)p) + (C_x + D_s)(\tilde v - (\gamma\Delta t/j_k)p) + r_0$:
//! because the damping is Rayleigh with the same $K_0$, $K_0 p = (Jp - j_m Mp - \gamma\Delta t(C_x + D_s)p)/j_k$,
//! so a step costs **one product with $M$ and one envelope solve**, not a product with $K_0$.
//! The events add a force $y$ on a small set $S$ of unknowns, affine in $a_S$:
//! $y = h + B a_S$; with $G = (J^{-1})_{SS}$ from cached columns ([`columns`]),
//! $y = h + B a_S + \Delta(a_S)$ (Newton, $(I - B'G)$) is a dense system of size $|S|$ (4 per contact, ≤ 12 per slack
//! dropper) and $a = a^0 + J^{-1}_{:,S}\,y$ touches only the columns' segments. The active
//! set (contacts in contact, droppers slack) is iterated to a fixed point inside the step,
//! starting from the droppers' bits at $q_n$ and the contacts' penetration under $a^0$,
//! so a step is a function of the state alone: restoring a state continues bit for bit.

mod columns;
mod local;
mod moved;
mod remainder;

#[cfg(test)]
mod tests;

use faer::sparse::SymbolicSparseColMat;
use nalgebra::{DMatrix, DVector, SVector, Vector3};

use crate::contact::{ContactSystem, penalty_force};
use crate::dynamics::{
    DynamicState, DynamicSystem, DynamicsParams, StageTimers, StepError, StepReport,
    SymmetricLower, all_finite, checked_pattern,
};
use crate::element::shape;
use crate::linalg::EnvelopeCholesky;
use columns::ColumnCache;
use local::LocalMembers;
use remainder::{Remainder, Which};

/// Active-set passes per step at most; the last one is kept if they do not settle.
const MAX_ACTIVE_SET_PASSES: usize = 16;

/// Iterations on the small system of the events (the slack droppers' and local members'
/// exact forces) at most.
const MAX_SMALL_NEWTON: usize = 16;

/// A reused factorisation of the small system is refreshed when an iteration's step is more
/// than this fraction of the one before.
const SLOW_CONTRACTION: f64 = 0.1;

/// A change of the split model's remainder in one step beyond this (N) is a diverging
/// iteration, refused with [`StepError::RemainderDiverged`]: 33× the largest wire tension of
/// the example lines (30 kN). On the 378 km/h line the change stays below 1e5 N while the
/// split model follows the nonlinear one and grows 10–200× a step once it diverges
/// (docs/performance.md, "The split model diverges on some 378 km/h cases").
const DIVERGED_REMAINDER: f64 = 1e6;

/// Relative size of a small-system step (of the largest event force) at which the members'
/// rounding sets in: a step this small that no longer contracts ends the iteration. Measured
/// on the 378 km/h line: steps stall at 1e-10 to 3e-10 of the force.
const ROUNDING_FLOOR: f64 = 1e-8;

/// A dropper of the linearised model: its reference branch (the one at the static state)
/// linearised at $e_0$, $f_0 + K_0 (e - e_0)$, is in the factorised model; when its bit
/// differs, the force changes by the other branch, exact, minus that linearisation.
struct DropperCorrection {
    kernel: crate::element::AncfCable,
    /// Unknown of each coordinate (`None`: fixed).
    dofs: [Option<usize>; 12],
    /// Coordinates at the static state (fixed ones stay there).
    e0: SVector<f64, 12>,
    f0: SVector<f64, 12>,
    k0: nalgebra::SMatrix<f64, 12, 12>,
    /// Taut at the static state.
    taut0: bool,
}

impl DropperCorrection {
    /// Force of the other branch than the static one at `e`, with its tangent.
    fn other_branch(
        &self,
        e: &SVector<f64, 12>,
    ) -> (SVector<f64, 12>, nalgebra::SMatrix<f64, 12, 12>) {
        if self.taut0 {
            self.kernel.slack_force_and_tangent(e)
        } else {
            self.kernel.taut_force_and_tangent(e)
        }
    }

    /// The change of force at `e` when the bit differs: other branch minus the linearised
    /// reference branch; and its derivative.
    pub(crate) fn change(
        &self,
        e: &SVector<f64, 12>,
    ) -> (SVector<f64, 12>, nalgebra::SMatrix<f64, 12, 12>) {
        let (f, k) = self.other_branch(e);
        (f - self.f0 - self.k0 * (e - self.e0), k - self.k0)
    }
}

/// One contact of the step: the element unknowns with their weights in $z_w = s^\top q + z_\text{fixed}$.
#[derive(Clone, Copy)]
struct ContactRow {
    dofs: [usize; 4],
    weights: [f64; 4],
    count: usize,
    /// $z_c - z_\text{fixed}$: collector height less the fixed coordinates' share of $z_w$.
    height: f64,
    stiffness: f64,
}

impl ContactRow {
    fn gap(&self, q: impl Fn(usize) -> f64) -> f64 {
        let mut z = 0.0;
        for k in 0..self.count {
            z += self.weights[k] * q(self.dofs[k]);
        }
        self.height - z
    }
}

/// Time stepper of the linearised catenary (see the [module docs](self)).
pub struct LinearisedStepper {
    params: DynamicsParams,
    beta_newmark: f64,
    gamma: f64,
    /// $j_m$, $j_k$ of $J = j_m M + j_k K_0 + \gamma\Delta t\,C_x$.
    jm: f64,
    jk: f64,
    mass: SymmetricLower,
    /// $C_x + D_s$ as (row, column, value), both triangles.
    extra_damping: Vec<(u32, u32, f64)>,
    q0: Vec<f64>,
    r0: Vec<f64>,
    llt: EnvelopeCholesky,
    /// Factor position of each unknown.
    position: Vec<usize>,
    columns: ColumnCache,
    droppers: Vec<DropperCorrection>,
    /// Droppers whose bit differs from the static state in the current pass.
    changed: Vec<bool>,
    q_predicted: Vec<f64>,
    v_predicted: Vec<f64>,
    p: Vec<f64>,
    w: Vec<f64>,
    rhs: Vec<f64>,
    free: Vec<f64>,
    a: Vec<f64>,
    /// Scratch in factor numbering for the columns' sum in `solve_events`.
    segment: Vec<f64>,
    /// The nonlinear remainder, iterated every step (`model = split`); `None`: the
    /// linearised model.
    remainder: Option<Remainder>,
    /// The split model's members solved exactly in the small system ([`local`]).
    local: LocalMembers,

    timers: StageTimers,
}

fn lap<T>(slot: &mut std::time::Duration, f: impl FnOnce() -> T) -> T {
    let start = std::time::Instant::now();
    let out = f();
    *slot += start.elapsed();
    out
}

impl LinearisedStepper {
    /// Linearises `system` at `state.q` (the static equilibrium) and factorises $J$ once.
    /// Fills `state.a` with the consistent initial acceleration (as
    /// [`crate::dynamics::Stepper::try_new`]) and zeroes `state.force` (the linearised model
    /// keeps no force history).
    ///
    /// # Errors
    /// [`StepError::InvalidParameter`] for bad parameters or a scheme other than Newmark,
    /// [`StepError::Size`], non-finite input, or a matrix that is not positive definite.
    pub fn try_new(
        system: &mut ContactSystem<'_>,
        params: DynamicsParams,
        state: &mut DynamicState,
    ) -> Result<Self, StepError> {
        Self::try_new_with(system, params, state, false)
    }

    /// As [`Self::try_new`], with the nonlinear remainder iterated every step when
    /// `nonlinear` is set ([`remainder`]; the split model): the full nonlinear force, solved
    /// with the linearised model's one factorisation, each step until the remainder meets
    /// `params`' Newton tolerances or after [`DynamicsParams::remainder_passes`] solves,
    /// whichever comes first (the default 2 stops at the second, unverified).
    ///
    /// # Errors
    /// As [`Self::try_new`].
    pub fn try_new_with(
        system: &mut ContactSystem<'_>,
        params: DynamicsParams,
        state: &mut DynamicState,
        nonlinear: bool,
    ) -> Result<Self, StepError> {
        params.validate()?;
        let coefficients = params.coefficients();
        if coefficients.alpha_m != 0.0 || coefficients.alpha_f != 0.0 {
            return Err(StepError::Setup(
                "the linearised catenary model integrates with Newmark only; use the nonlinear \
                 model for generalised-α"
                    .into(),
            ));
        }
        let n = system.dof_count();
        if state.q.len() != n || state.v.len() != n || state.a.len() != n {
            return Err(StepError::Size(format!(
                "state sizes differ from the {n} unknowns of the system"
            )));
        }
        if let Some((field, index)) = state.first_non_finite() {
            return Err(StepError::NonFiniteInput {
                field,
                index,
                t: state.t,
            });
        }
        let pattern: SymbolicSparseColMat<usize> = checked_pattern(system.pattern(), n)?;
        let nnz = pattern.row_idx().len();
        let mut mass = vec![0.0; nnz];
        system.mass_values(&mut mass);
        let zeros = vec![0.0; n];
        let mut r0 = vec![0.0; n];
        let mut k0 = vec![0.0; nnz];
        system
            .structure_mut()
            .force(state.t, &state.q, &zeros, &mut r0, Some(&mut k0));
        let mut full_force = vec![0.0; n];
        let mut k0c = vec![0.0; nnz];
        system.force(state.t, &state.q, &state.v, &mut full_force, Some(&mut k0c));
        if let Some(index) = full_force.iter().position(|x| !x.is_finite()) {
            return Err(StepError::NonFiniteForce { index, t: state.t });
        }
        let rayleigh = params.rayleigh;
        let dt = params.dt;
        let (beta_newmark, gamma) = (coefficients.beta, coefficients.gamma);
        let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
        // C_x = β(K0c − K0): the contacts at the start, as the nonlinear stepper's damping.
        let mut extra_damping = Vec::new();
        for j in 0..n {
            for k in col_ptr[j]..col_ptr[j + 1] {
                let difference = k0c[k] - k0[k];
                if difference != 0.0 && rayleigh.beta != 0.0 {
                    extra_damping.push((row_idx[k] as u32, j as u32, rayleigh.beta * difference));
                }
            }
        }
        let mesh = &system.structure().assembly().mesh;
        let mut springs = Vec::new();
        for spring in &mesh.springs {
            if let Some(d) = mesh.dof(spring.coordinate)
                && spring.damping != 0.0
            {
                extra_damping.push((d.0 as u32, d.0 as u32, spring.damping));
                springs.push((d.0, spring.damping));
            }
        }
        let by_element = (nonlinear && params.remainder_threshold > 0.0)
            .then(|| moved::MovedElements::new(system, &state.q, params.remainder_threshold));
        let remainder = nonlinear.then(|| {
            Remainder::new(
                SymmetricLower::new(pattern.as_ref(), &k0),
                springs,
                n,
                by_element,
            )
        });
        let jm = 1.0 + gamma * dt * rayleigh.alpha;
        let jk = gamma * dt * rayleigh.beta + beta_newmark * dt * dt;
        let mut jacobian: Vec<f64> = mass.iter().zip(&k0).map(|(m, k)| jm * m + jk * k).collect();
        for &(i, j, c) in &extra_damping {
            let rows = &row_idx[col_ptr[j as usize]..col_ptr[j as usize + 1]];
            let slot = rows
                .binary_search(&(i as usize))
                .map_err(|_| StepError::Size(format!("({i}, {j}) missing from the pattern")))?;
            jacobian[col_ptr[j as usize] + slot] += gamma * dt * c;
        }
        let not_pd = |matrix: &'static str, t: f64| {
            move |e: crate::linalg::NotPositiveDefinite| StepError::NotPositiveDefinite {
                matrix,
                index: e.index,
                t,
            }
        };
        if params.consistent_initial_acceleration {
            let mut mass_llt = EnvelopeCholesky::new(pattern.as_ref());
            mass_llt.factorize(&mass).map_err(not_pd("mass", state.t))?;
            // M a0 = −(C v0 + f(q0, v0)), C with the contacts at the start.
            let damping: Vec<f64> = mass
                .iter()
                .zip(&k0c)
                .map(|(m, k)| rayleigh.alpha * m + rayleigh.beta * k)
                .collect();
            let mut cv = vec![0.0; n];
            for j in 0..n {
                for k in col_ptr[j]..col_ptr[j + 1] {
                    cv[row_idx[k]] += damping[k] * state.v[j];
                }
            }
            for i in 0..n {
                state.a[i] = -(cv[i] + full_force[i]);
            }
            mass_llt.solve_in_place(&mut state.a);
        }
        state.force.clear();
        state.force.resize(n, 0.0);
        let mut llt = EnvelopeCholesky::new(pattern.as_ref());
        llt.factorize(&jacobian)
            .map_err(not_pd("iteration", state.t))?;
        let mut position = vec![0; n];
        for (new, &old) in llt.layout().order().iter().enumerate() {
            position[old] = new;
        }
        let structure = system.structure();
        let mut droppers = Vec::with_capacity(mesh.droppers.len());
        for (d, kernel) in mesh
            .droppers
            .iter()
            .zip(structure.assembly().dropper_kernels())
        {
            let ids = mesh.ancf_coordinates(d.nodes);
            let e0 = SVector::<f64, 12>::from_fn(|i, _| structure.coordinate_at(ids[i], &state.q));
            let taut0 = kernel.is_taut(&e0);
            let (f0, k0) = if taut0 {
                kernel.taut_force_and_tangent(&e0)
            } else {
                kernel.slack_force_and_tangent(&e0)
            };
            droppers.push(DropperCorrection {
                kernel: *kernel,
                dofs: ids.map(|c| mesh.dof(c).map(|d| d.0)),
                e0,
                f0,
                k0,
                taut0,
            });
        }
        let dropper_count = droppers.len();
        let local = LocalMembers::new(system, &state.q);
        Ok(Self {
            params,
            beta_newmark,
            gamma,
            jm,
            jk,
            mass: SymmetricLower::new(pattern.as_ref(), &mass),
            extra_damping,
            q0: state.q.clone(),
            r0,
            llt,
            position,
            columns: ColumnCache::new(),
            droppers,
            changed: vec![false; dropper_count],
            q_predicted: vec![0.0; n],
            v_predicted: vec![0.0; n],
            p: vec![0.0; n],
            w: vec![0.0; n],
            rhs: vec![0.0; n],
            free: vec![0.0; n],
            a: vec![0.0; n],
            segment: vec![0.0; n],
            remainder,
            local,
            timers: StageTimers::default(),
        })
    }

    /// The split model's remainder the next step starts from (part of the state it
    /// continues from); `None` for the linearised model or before the first step.
    pub fn remainder_start(&self) -> Option<&[f64]> {
        self.remainder
            .as_ref()
            .filter(|r| r.current)
            .map(|r| &r.at_start[..])
    }

    /// Sets the remainder the next step starts from ([`Self::remainder_start`] of a saved
    /// state); `None` evaluates it afresh at the state.
    pub fn set_remainder_start(&mut self, start: Option<&[f64]>) {
        if let Some(r) = &mut self.remainder {
            match start {
                Some(g) if g.len() == r.at_start.len() => {
                    r.at_start.copy_from_slice(g);
                    r.current = true;
                }
                _ => r.current = false,
            }
        }
    }

    /// The parameters in use.
    pub fn params(&self) -> &DynamicsParams {
        &self.params
    }

    /// Cumulative per-stage wall time since creation: `predict` (predictor), `assemble`
    /// (mass product and right-hand side), `solve` (the envelope solve), `force` (contacts
    /// and droppers: columns, small system, active set), `commit`.
    pub fn timers(&self) -> &StageTimers {
        &self.timers
    }

    /// Envelope solves done for columns of $J^{-1}$ so far.
    pub fn column_solves(&self) -> usize {
        self.columns.solves()
    }

    /// Advances `state` by one step.
    ///
    /// # Errors
    /// [`StepError`] for non-finite input or output; `state` is unchanged then.
    pub fn step(
        &mut self,
        system: &mut ContactSystem<'_>,
        state: &mut DynamicState,
    ) -> Result<StepReport, StepError> {
        let mut timers = StageTimers::default();
        let result = self.step_inner(system, state, &mut timers);
        self.timers.add(&timers);
        result.map(|mut report| {
            report.timers = timers;
            report
        })
    }

    fn step_inner(
        &mut self,
        system: &mut ContactSystem<'_>,
        state: &mut DynamicState,
        timers: &mut StageTimers,
    ) -> Result<StepReport, StepError> {
        let n = self.q0.len();
        state.check_step_input(n, false)?;
        let dt = self.params.dt;
        let t_new = state.t + dt;
        lap(&mut timers.commit, || self.dropper_bits(system, &state.q));
        if let Some(r) = &mut self.remainder {
            lap(&mut timers.force, || {
                self.local.choose(system, &self.q0, t_new);
                if !r.current {
                    let forced = moved::Forced {
                        changed_droppers: &self.changed,
                        local: &self.local.chosen,
                    };
                    r.evaluate(
                        system,
                        state.t,
                        (&state.q, &state.v),
                        (&self.q0, &self.r0),
                        &forced,
                        Which::AtStart,
                    );
                    r.current = true;
                }
                Remainder::without_exact(
                    &r.at_start,
                    &mut r.held,
                    &state.q,
                    &self.droppers,
                    &self.changed,
                    &self.local,
                );
            });
        }
        let (beta, gamma) = (self.beta_newmark, self.gamma);
        let rayleigh = self.params.rayleigh;
        let (jm, jk) = (self.jm, self.jk);
        lap(&mut timers.predict, || {
            // Slices of length n: the bounds checks go and the loop vectorises.
            let (q, v, a, q0) = (&state.q[..n], &state.v[..n], &state.a[..n], &self.q0[..n]);
            let (qp, vp) = (&mut self.q_predicted[..n], &mut self.v_predicted[..n]);
            let (pp, w) = (&mut self.p[..n], &mut self.w[..n]);
            for i in 0..n {
                let qt = q[i] + dt * v[i] + dt * dt * (0.5 - beta) * a[i];
                let vt = v[i] + dt * (1.0 - gamma) * a[i];
                qp[i] = qt;
                vp[i] = vt;
                let p = rayleigh.beta * vt + qt - q0[i];
                pp[i] = p;
                w[i] = rayleigh.alpha * vt - (jm / jk) * p;
            }
        });
        lap(&mut timers.assemble, || {
            self.mass.multiply(&self.w, &mut self.rhs);
            for (r, r0) in self.rhs.iter_mut().zip(&self.r0) {
                *r += r0;
            }
            if let Some(g) = &self.remainder {
                for (r, held) in self.rhs.iter_mut().zip(&g.held) {
                    *r += held;
                }
            }
            let scale = gamma * dt / jk;
            for &(i, j, c) in &self.extra_damping {
                let (i, j) = (i as usize, j as usize);
                self.rhs[i] += c * (self.v_predicted[j] - scale * self.p[j]);
            }
        });
        lap(&mut timers.solve, || self.llt.solve_in_place(&mut self.rhs));
        let (free, rhs, p) = (&mut self.free[..n], &self.rhs[..n], &self.p[..n]);
        for i in 0..n {
            free[i] = -(rhs[i] + p[i] / jk);
        }
        let (mut passes, mut changes) = lap(&mut timers.force, || self.events(system, t_new));
        let mut residual = 0.0;
        if self.remainder.is_some() {
            let (more_passes, more_changes, norm) =
                self.iterate_remainder(system, t_new, timers)?;
            passes += more_passes;
            changes += more_changes;
            residual = norm;
        }
        lap(&mut timers.commit, || {
            // The new q and v in the predictor's storage (rewritten by the next step), checked
            // in passes without early exit, then swapped into the state: no copies, and the
            // state stays unchanged on an error.
            let (bdt2, gdt) = (beta * dt * dt, gamma * dt);
            let a = &self.a[..n];
            let (qp, vp) = (&mut self.q_predicted[..n], &mut self.v_predicted[..n]);
            for i in 0..n {
                qp[i] += bdt2 * a[i];
                vp[i] += gdt * a[i];
            }
            if !(all_finite(qp) && all_finite(vp) && all_finite(a)) {
                let index = (0..n)
                    .find(|&i| !(qp[i].is_finite() && vp[i].is_finite() && a[i].is_finite()))
                    .expect("a non-finite value");
                let field = if !qp[index].is_finite() {
                    "q"
                } else if !vp[index].is_finite() {
                    "v"
                } else {
                    "a"
                };
                return Err(StepError::NonFiniteState {
                    field,
                    index,
                    t: t_new,
                });
            }
            std::mem::swap(&mut state.q, &mut self.q_predicted);
            std::mem::swap(&mut state.v, &mut self.v_predicted);
            std::mem::swap(&mut state.a, &mut self.a);
            state.t = t_new;
            Ok(())
        })?;
        if let Some(g) = &mut self.remainder {
            // g at the accepted iterate is g at the new state: the next step's first guess.
            std::mem::swap(&mut g.at_start, &mut g.trial_full);
            g.current = true;
        }
        Ok(StepReport {
            iterations: passes,
            factorizations: 0,
            active_set_changes: changes,
            residual,
            timers: StageTimers::default(),
        })
    }

    /// The remainder's passes after the first linear solve (in `self.a`): evaluate $g$ at the
    /// iterate; accept when the nonlinear residual $g - g_\text{held}$ meets the tolerance,
    /// else solve again with the new $g$; the last of
    /// [`DynamicsParams::remainder_passes`] solves is accepted without an evaluation. Returns
    /// (extra active-set passes, changes, the last evaluated residual's norm).
    fn iterate_remainder(
        &mut self,
        system: &mut ContactSystem<'_>,
        t_new: f64,
        timers: &mut StageTimers,
    ) -> Result<(usize, usize, f64), StepError> {
        let n = self.q0.len();
        let dt = self.params.dt;
        let (bdt2, gdt) = (self.beta_newmark * dt * dt, self.gamma * dt);
        let (mut passes, mut changes) = (0, 0);
        let mut solves = 1;
        loop {
            let g = self.remainder.as_mut().expect("the split model");
            let scale = lap(&mut timers.force, || {
                let (a, qp, vp) = (&self.a[..n], &self.q_predicted[..n], &self.v_predicted[..n]);
                let (q, v) = (&mut g.q[..n], &mut g.v[..n]);
                for i in 0..n {
                    q[i] = qp[i] + bdt2 * a[i];
                    v[i] = vp[i] + gdt * a[i];
                }
                let (q, v) = (std::mem::take(&mut g.q), std::mem::take(&mut g.v));
                let forced = moved::Forced {
                    changed_droppers: &self.changed,
                    local: &self.local.chosen,
                };
                let scale = g.evaluate(
                    system,
                    t_new,
                    (&q, &v),
                    (&self.q0, &self.r0),
                    &forced,
                    Which::Trial,
                );
                Remainder::without_exact(
                    &g.trial_full,
                    &mut g.trial,
                    &q,
                    &self.droppers,
                    &self.changed,
                    &self.local,
                );
                (g.q, g.v) = (q, v);
                scale
            });
            let (trial, held) = (&g.trial[..n], &mut g.held[..n]);
            let mut norm: f64 = 0.0;
            for i in 0..n {
                norm = norm.max((trial[i] - held[i]).abs());
            }
            if norm.is_finite() && norm > DIVERGED_REMAINDER {
                return Err(StepError::RemainderDiverged {
                    residual: norm,
                    limit: DIVERGED_REMAINDER,
                    t: t_new,
                });
            }
            if !norm.is_finite() {
                return Err(StepError::NoConvergence {
                    iterations: solves,
                    residual: norm,
                    tolerance: self.params.residual_tolerance,
                    t: t_new,
                });
            }
            let tolerance = self.params.residual_tolerance + self.params.relative_tolerance * scale;
            if norm <= tolerance {
                return Ok((passes, changes, norm));
            }
            // Solve again with the new g: the free acceleration moves by −J⁻¹(g − g_held).
            let rhs = &mut self.rhs[..n];
            for i in 0..n {
                rhs[i] = trial[i] - held[i];
                held[i] = trial[i];
            }
            // By element, g − g_held sits on the pantographs' neighbourhood: so does the
            // correction, to the columns' negligible size.
            let by_element = g.by_element();
            lap(&mut timers.solve, || {
                if by_element {
                    self.llt
                        .solve_local_in_place(&mut self.rhs, columns::NEGLIGIBLE);
                } else {
                    self.llt.solve_in_place(&mut self.rhs);
                }
            });
            for (f, r) in self.free.iter_mut().zip(&self.rhs) {
                *f -= r;
            }
            let (p, c) = lap(&mut timers.force, || self.events(system, t_new));
            passes += p;
            changes += c;
            solves += 1;
            if solves >= self.params.remainder_passes {
                // Accepted unevaluated: the next step starts from g at the last evaluated
                // iterate (in `trial_full`), which the saved state carries.
                return Ok((passes, changes, norm));
            }
        }
    }

    /// Whether each dropper's bit at unknowns `q` differs from the static state.
    fn dropper_bits(&mut self, system: &ContactSystem<'_>, q: &[f64]) {
        let structure = system.structure();
        let mesh = &structure.assembly().mesh;
        let kernels = structure.assembly().dropper_kernels();
        for (k, (d, kernel)) in mesh.droppers.iter().zip(kernels).enumerate() {
            let ids = mesh.ancf_coordinates(d.nodes);
            let e = SVector::<f64, 12>::from_fn(|i, _| structure.coordinate_at(ids[i], q));
            self.changed[k] = kernel.is_taut(&e) != self.droppers[k].taut0;
        }
    }

    /// The contact rows at `t` (collector laws as set): one per collector and contact wire
    /// under it (two in an overlap; each its own penalty, the head's compliance taken per
    /// wire, exact for co-simulation where it is 0).
    fn contact_rows(&self, system: &ContactSystem<'_>, t: f64) -> Vec<Option<ContactRow>> {
        let structure = system.structure();
        let mesh = &structure.assembly().mesh;
        let mut rows = Vec::new();
        for c in system.collectors() {
            for point in structure.contact_wire_points(c.x(t)).iter() {
                let beam = &mesh.beams[point.element.0];
                let ids = mesh.ancf_coordinates(beam.nodes);
                let s = shape::point_force(point.xi, beam.l0, &Vector3::z());
                let mut row = ContactRow {
                    dofs: [0; 4],
                    weights: [0.0; 4],
                    count: 0,
                    height: c.static_height + c.law.free_position(t),
                    stiffness: penalty_force(system.stiffness(), 1.0, c.law.compliance).1,
                };
                for (id, &sk) in ids.iter().zip(s.iter()) {
                    if sk == 0.0 {
                        continue;
                    }
                    match mesh.dof(*id) {
                        Some(d) => {
                            row.dofs[row.count] = d.0;
                            row.weights[row.count] = sk;
                            row.count += 1;
                        }
                        None => row.height -= sk * structure.coordinate_at(*id, &self.q0),
                    }
                }
                rows.push(Some(row));
            }
        }
        rows
    }

    /// Contacts and droppers: the active-set passes of the step; leaves the acceleration in
    /// `self.a`. Returns (passes, active-set changes).
    fn events(&mut self, system: &ContactSystem<'_>, t_new: f64) -> (usize, usize) {
        let dt = self.params.dt;
        let bdt2 = self.beta_newmark * dt * dt;
        let rows = self.contact_rows(system, t_new);
        let structure = system.structure();
        let kernels = structure.assembly().dropper_kernels();
        let mesh = &structure.assembly().mesh;
        // Start: droppers' bits at q_n (`dropper_bits`), contacts where the event-free step
        // penetrates.
        let q_of = |a: &[f64], q_predicted: &[f64], i: usize| q_predicted[i] + bdt2 * a[i];
        let mut active: Vec<bool> = rows
            .iter()
            .map(|r| r.is_some_and(|r| r.gap(|i| q_of(&self.free, &self.q_predicted, i)) > 0.0))
            .collect();
        let mut passes = 0;
        let mut changes = 0;
        loop {
            passes += 1;
            self.solve_events(&rows, &active, bdt2);
            // New bits at the result.
            let mut settled = true;
            for (k, r) in rows.iter().enumerate() {
                let now = r.is_some_and(|r| r.gap(|i| q_of(&self.a, &self.q_predicted, i)) > 0.0);
                if now != active[k] {
                    active[k] = now;
                    settled = false;
                }
            }
            for (k, (d, kernel)) in mesh.droppers.iter().zip(kernels).enumerate() {
                let ids = mesh.ancf_coordinates(d.nodes);
                let e = SVector::<f64, 12>::from_fn(|i, _| match mesh.dof(ids[i]) {
                    Some(dof) => q_of(&self.a, &self.q_predicted, dof.0),
                    None => structure.coordinate_at(ids[i], &self.q0),
                });
                let now = kernel.is_taut(&e) != self.droppers[k].taut0;
                if now != self.changed[k] {
                    self.changed[k] = now;
                    settled = false;
                }
            }
            if settled || passes >= MAX_ACTIVE_SET_PASSES {
                return (passes, changes);
            }
            changes += 1;
        }
    }

    /// $a = a^0 + J^{-1}_{:,S} y$ for the given active contacts and changed droppers.
    fn solve_events(&mut self, rows: &[Option<ContactRow>], active: &[bool], bdt2: f64) {
        self.a.copy_from_slice(&self.free);
        // The set S and each member's local index.
        let mut set: Vec<usize> = Vec::new();
        let local = |set: &mut Vec<usize>, dof: usize| match set.iter().position(|&d| d == dof) {
            Some(i) => i,
            None => {
                set.push(dof);
                set.len() - 1
            }
        };
        for (r, &on) in rows.iter().zip(active) {
            if let (Some(r), true) = (r, on) {
                for k in 0..r.count {
                    local(&mut set, r.dofs[k]);
                }
            }
        }
        for (d, &on) in self.droppers.iter().zip(&self.changed) {
            if on {
                for dof in d.dofs.iter().flatten() {
                    local(&mut set, *dof);
                }
            }
        }
        for &id in &self.local.chosen {
            for dof in self.local.get(id).dofs.iter().flatten() {
                local(&mut set, *dof);
            }
        }
        if set.is_empty() {
            return;
        }
        let m = set.len();
        let mut b = DMatrix::<f64>::zeros(m, m);
        let mut h = DVector::<f64>::zeros(m);
        let qt = &self.q_predicted;
        for (r, &on) in rows.iter().zip(active) {
            let (Some(r), true) = (r, on) else { continue };
            let idx: Vec<usize> = (0..r.count).map(|k| local(&mut set, r.dofs[k])).collect();
            let gap = r.gap(|i| qt[i]);
            for k in 0..r.count {
                h[idx[k]] += r.weights[k] * r.stiffness * gap;
                for l in 0..r.count {
                    b[(idx[k], idx[l])] -= r.stiffness * bdt2 * r.weights[k] * r.weights[l];
                }
            }
        }
        self.columns.begin_set();
        for &dof in &set {
            self.columns.ensure(dof, &mut self.llt, &self.position);
        }
        let mut g = DMatrix::<f64>::zeros(m, m);
        for (j, &dj) in set.iter().enumerate() {
            let column = self.columns.get(dj);
            for (i, &di) in set.iter().enumerate() {
                g[(i, j)] = column.at(self.position[di]);
            }
        }
        let free_s = DVector::<f64>::from_iterator(m, set.iter().map(|&d| self.free[d]));
        // y = h + B a_S (contacts, affine) + Δ(e(a_S)) (droppers, exact other branch):
        // Newton on the small system, a_S = a0_S + G y.
        let changed: Vec<(usize, [Option<usize>; 12])> = self
            .droppers
            .iter()
            .zip(&self.changed)
            .enumerate()
            .filter(|(_, (_, on))| **on)
            .map(|(k, (d, _))| (k, d.dofs.map(|o| o.map(|dof| local(&mut set, dof)))))
            .collect();
        let members: Vec<(usize, Vec<Option<usize>>)> = self
            .local
            .chosen
            .iter()
            .map(|&id| {
                let dofs = &self.local.get(id).dofs;
                (
                    id,
                    dofs.iter()
                        .map(|o| o.map(|dof| local(&mut set, dof)))
                        .collect(),
                )
            })
            .collect();
        // Newton on the small system, chord-style: the Jacobian I − S G (S the slope of the
        // event forces in a_S, block-sparse: 4 × 4 a contact, 12 × 12 a dropper or wire
        // element, 6 × 6 an arm) is formed and factorised at the first iteration and again
        // only when an iteration contracts slowly; between, the iterations reuse its LU and
        // evaluate the members' forces without their tangents.
        let mut contact_blocks: Vec<(Vec<Option<usize>>, DMatrix<f64>)> = Vec::new();
        for (r, &on) in rows.iter().zip(active) {
            let (Some(r), true) = (r, on) else { continue };
            let idx: Vec<Option<usize>> = (0..r.count)
                .map(|k| Some(local(&mut set, r.dofs[k])))
                .collect();
            let block = DMatrix::from_fn(r.count, r.count, |k, l| {
                -r.stiffness * bdt2 * r.weights[k] * r.weights[l]
            });
            contact_blocks.push((idx, block));
        }
        let mut y = DVector::<f64>::zeros(m);
        let mut lu: Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>> = None;
        let mut last_step = f64::INFINITY;
        for _ in 0..MAX_SMALL_NEWTON {
            let a_s = &free_s + &g * &y;
            let mut target = &h + &b * &a_s;
            let fresh = lu.is_none();
            let mut blocks: Vec<(&[Option<usize>], DMatrix<f64>)> = Vec::new();
            for (k, idx) in &changed {
                let d = &self.droppers[*k];
                let e = SVector::<f64, 12>::from_fn(|i, _| match (d.dofs[i], idx[i]) {
                    (Some(dof), Some(l)) => qt[dof] + bdt2 * a_s[l],
                    _ => d.e0[i],
                });
                let (change, derivative) = d.change(&e);
                for j in 0..12 {
                    if let Some(lj) = idx[j] {
                        target[lj] -= change[j];
                    }
                }
                if fresh {
                    blocks.push((
                        &idx[..],
                        DMatrix::from_fn(12, 12, |i, j| derivative[(i, j)]),
                    ));
                }
            }
            for (id, idx) in &members {
                let member = self.local.get(*id);
                let mut e = member.e0.clone();
                for (i, (dof, l)) in member.dofs.iter().zip(idx).enumerate() {
                    if let (Some(dof), Some(l)) = (dof, l) {
                        e[i] = qt[*dof] + bdt2 * a_s[*l];
                    }
                }
                let change = if fresh {
                    let (change, derivative) = member.change(&e);
                    blocks.push((&idx[..], derivative));
                    change
                } else {
                    member.change_force(&e)
                };
                for j in 0..idx.len() {
                    if let Some(lj) = idx[j] {
                        target[lj] -= change[j];
                    }
                }
            }
            let residual = &y - &target;
            if fresh {
                // J = I − S G, S = B − β Δt² Σ (block derivatives), over the blocks only.
                let mut jacobian = DMatrix::<f64>::identity(m, m);
                let weighted = contact_blocks
                    .iter()
                    .map(|(idx, block)| (&idx[..], block, 1.0))
                    .chain(blocks.iter().map(|(idx, block)| (*idx, block, -bdt2)));
                for (idx, block, scale) in weighted {
                    for col in 0..m {
                        for (c, lc) in idx.iter().enumerate() {
                            let Some(lc) = lc else { continue };
                            let gc = scale * g[(*lc, col)];
                            if gc == 0.0 {
                                continue;
                            }
                            for (r, lr) in idx.iter().enumerate() {
                                if let Some(lr) = lr {
                                    jacobian[(*lr, col)] -= block[(r, c)] * gc;
                                }
                            }
                        }
                    }
                }
                lu = Some(jacobian.lu());
            }
            let Some(step) = lu.as_ref().and_then(|lu| lu.solve(&(-residual))) else {
                break;
            };
            y += &step;
            let size = y.amax().max(f64::MIN_POSITIVE);
            let step_size = step.amax();
            if (changed.is_empty() && members.is_empty()) || step_size <= 1e-13 * size {
                break;
            }
            let slow = step_size > SLOW_CONTRACTION * last_step;
            if slow && step_size <= ROUNDING_FLOOR * size {
                // At the rounding of the members' forces (their coordinates are hundreds of
                // metres, their stiffness 10^7 N/m): further iterations only wander.
                break;
            }
            if slow && !fresh {
                lu = None;
            }
            last_step = step_size;
        }
        // a += Σ_j y_j J⁻¹e_j, summed in factor numbering over the columns' union segment
        // (contiguous, vectorised) and scattered once: the same additions in the same order
        // as adding each column into `a` through the ordering.
        let order = self.llt.layout().order();
        let (lo, hi) = set.iter().fold((usize::MAX, 0), |(lo, hi), &d| {
            let column = self.columns.get(d);
            (
                lo.min(column.start),
                hi.max(column.start + column.values.len()),
            )
        });
        let sum = &mut self.segment[lo..hi];
        for (s, &old) in sum.iter_mut().zip(&order[lo..hi]) {
            *s = self.a[old];
        }
        for (j, &dj) in set.iter().enumerate() {
            let column = self.columns.get(dj);
            let yj = y[j];
            let part = &mut sum[column.start - lo..column.start - lo + column.values.len()];
            for (s, value) in part.iter_mut().zip(&column.values) {
                *s += value * yj;
            }
        }
        for (s, &old) in sum.iter().zip(&order[lo..hi]) {
            self.a[old] = *s;
        }
    }
}
