//! The machine that advances a [`DynamicSystem`]: factorisations, scratch and timers.

use faer::sparse::SymbolicSparseColMat;
use serde::{Deserialize, Serialize};

use super::params::{Coefficients, NewtonMode};
use super::report::timed;
use super::sparse::{CompactMatrix, ResidualProducts, SparseLlt, checked_pattern, multiply};
use super::{DynamicState, DynamicSystem, DynamicsParams, StageTimers, StepError, StepReport};

/// The iterate whose tangent the factorisation in use holds: with it a restored state
/// refactorises exactly as the original run had, so modified Newton continues bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FactorizationOrigin {
    /// Time of the force evaluation (s).
    pub t: f64,
    /// Unknowns of the iterate.
    pub q: Vec<f64>,
    /// Velocities of the iterate.
    pub v: Vec<f64>,
}

/// Implicit Newmark / generalised-α stepper.
///
/// One call of [`Stepper::step`] runs, in order:
/// 1. `check_input`: the state must be finite (chokepoint 1);
/// 2. `predict`: $\tilde q = q_n + \Delta t v_n + \Delta t^2(\tfrac12-\beta)a_n$,
///    $\tilde v = v_n + \Delta t(1-\gamma)a_n$, initial guess $a_{n+1} = a_n$;
/// 3. `newton_iterations`: with $q = \tilde q + \beta\Delta t^2 a$, $v = \tilde v + \gamma\Delta t a$
///    the exact residual
///    $R = (1-\alpha_m)Ma + \alpha_m Ma_n + (1-\alpha_f)(Cv + f(t_{n+1}, q, v)) + \alpha_f(Cv_n + f_n)$
///    is evaluated every iteration; the iteration matrix
///    $J = (1-\alpha_m)M + (1-\alpha_f)(\gamma\Delta t\,C + \beta\Delta t^2 K)$ is refactorised
///    per [`NewtonMode`], when the system's active set changes, or when convergence is slow;
/// 4. `update_active_sets` after every correction ([`DynamicSystem::update_active_set`]);
/// 5. `commit`: the new state is checked finite (chokepoint 2) and written.
///
/// Generalised-α averages the *forces* of the two time levels (Chung–Hulbert with
/// $f_{n+1-\alpha_f} = (1-\alpha_f)f_{n+1} + \alpha_f f_n$), so with $\rho_\infty = 1$ it is
/// exactly Newmark average acceleration, also for nonlinear systems.
///
/// `step` does not allocate: every buffer is sized in [`Stepper::try_new`].
pub struct Stepper {
    params: DynamicsParams,
    coefficients: Coefficients,
    pattern: SymbolicSparseColMat<usize>,
    mass: Vec<f64>,
    /// The mass entries that are not zero, for the residual's product.
    mass_compact: CompactMatrix,
    damping: Vec<f64>,
    /// Mass and damping on the envelope of an RCM ordering: the residual's products.
    products: ResidualProducts,
    tangent: Vec<f64>,
    jacobian: Vec<f64>,
    llt: SparseLlt,
    /// The factorisation matches the current active set (modified Newton may reuse it).
    factor_is_current: bool,
    /// Where the factorisation in use was taken (`None` while `factor_is_current` is false).
    factor_origin: Option<FactorizationOrigin>,
    q_predicted: Vec<f64>,
    v_predicted: Vec<f64>,
    a: Vec<f64>,
    q: Vec<f64>,
    v: Vec<f64>,
    force: Vec<f64>,
    /// $M a$ of the current iterate `a` (without the $\alpha_m$ weights).
    mass_times_a: Vec<f64>,
    /// `mass_times_a` is $M a$ of the current `a`: the next step's predictor ($a = a_n$)
    /// reuses the last converged product, unless the caller changed `state.a`.
    mass_times_a_is_current: bool,
    /// The next residual is the first of the step (at the predictor, $a = a_n$).
    at_predictor: bool,
    /// $M a_n$ of the old acceleration.
    mass_times_old_a: Vec<f64>,
    /// $M((1-\alpha_m) a + \alpha_m a_n)$ of the residual.
    inertia: Vec<f64>,
    /// Old acceleration $a_n$.
    old_a: Vec<f64>,
    /// $C \ne 0$.
    has_damping: bool,
    damping_times_v: Vec<f64>,
    residual: Vec<f64>,
    timers: StageTimers,
}

impl Stepper {
    /// Prepares a stepper for `system` starting from `state`.
    ///
    /// Builds the Rayleigh matrix from the tangent at `state` (constant afterwards), does the
    /// symbolic factorisation, and (if `params.consistent_initial_acceleration`) solves
    /// $M a_0 = -(C v_0 + f(t_0, q_0, v_0))$. Fills `state.force`.
    ///
    /// # Errors
    /// [`StepError::InvalidParameter`], [`StepError::Size`] for a bad pattern or state size,
    /// non-finite input, or a mass matrix that is not positive definite.
    pub fn try_new(
        system: &mut impl DynamicSystem,
        params: DynamicsParams,
        state: &mut DynamicState,
    ) -> Result<Self, StepError> {
        params.validate()?;
        let n = system.dof_count();
        for (name, len) in [
            ("q", state.q.len()),
            ("v", state.v.len()),
            ("a", state.a.len()),
            ("force", state.force.len()),
        ] {
            if len != n {
                return Err(StepError::Size(format!(
                    "state.{name} has {len} entries, system has {n} unknowns"
                )));
            }
        }
        if let Some((field, index)) = state.first_non_finite() {
            return Err(StepError::NonFiniteInput {
                field,
                index,
                t: state.t,
            });
        }
        let pattern = checked_pattern(system.pattern(), n)?;
        let nnz = pattern.row_idx().len();
        let mut mass = vec![0.0; nnz];
        system.mass_values(&mut mass);
        let mut tangent = vec![0.0; nnz];
        let mut force = vec![0.0; n];
        system.force(state.t, &state.q, &state.v, &mut force, Some(&mut tangent));
        if let Some(index) = force.iter().position(|x| !x.is_finite()) {
            return Err(StepError::NonFiniteForce { index, t: state.t });
        }
        let rayleigh = params.rayleigh;
        let damping: Vec<f64> = mass
            .iter()
            .zip(&tangent)
            .map(|(m, k)| rayleigh.alpha * m + rayleigh.beta * k)
            .collect();
        system.update_active_set(&state.q);
        let llt = SparseLlt::try_new(pattern.as_ref(), params.linear_solver)?;
        let mut stepper = Self {
            params,
            coefficients: params.coefficients(),
            mass_compact: CompactMatrix::from_pattern(pattern.as_ref(), &mass),
            products: ResidualProducts::new(pattern.as_ref(), &mass, &damping),
            mass,
            damping,
            jacobian: vec![0.0; nnz],
            tangent,
            llt,
            factor_is_current: false,
            // Allocated here so that a step that factorises does not allocate.
            factor_origin: Some(FactorizationOrigin {
                t: f64::NAN,
                q: vec![0.0; n],
                v: vec![0.0; n],
            }),
            q_predicted: vec![0.0; n],
            v_predicted: vec![0.0; n],
            a: vec![0.0; n],
            q: vec![0.0; n],
            v: vec![0.0; n],
            force,
            mass_times_a: vec![0.0; n],
            mass_times_a_is_current: false,
            at_predictor: false,
            mass_times_old_a: vec![0.0; n],
            inertia: vec![0.0; n],
            old_a: vec![0.0; n],
            has_damping: rayleigh.alpha != 0.0 || rayleigh.beta != 0.0,
            damping_times_v: vec![0.0; n],
            residual: vec![0.0; n],
            pattern,
            timers: StageTimers::default(),
        };
        multiply(
            stepper.pattern.as_ref(),
            &stepper.damping,
            &state.v,
            &mut stepper.damping_times_v,
        );
        for i in 0..n {
            state.force[i] = stepper.damping_times_v[i] + stepper.force[i];
        }
        if params.consistent_initial_acceleration {
            stepper
                .llt
                .factorize(stepper.pattern.as_ref(), &stepper.mass, "mass", state.t)?;
            for i in 0..n {
                state.a[i] = -state.force[i];
            }
            stepper.llt.solve_in_place(&mut state.a);
        }
        Ok(stepper)
    }

    /// The parameters in use.
    pub fn params(&self) -> &DynamicsParams {
        &self.params
    }

    /// Cumulative per-stage wall time since creation.
    pub fn timers(&self) -> &StageTimers {
        &self.timers
    }

    /// Kinetic energy $\tfrac12 v^\top M v$ (J) of `state`.
    pub fn kinetic_energy(&mut self, state: &DynamicState) -> f64 {
        multiply(
            self.pattern.as_ref(),
            &self.mass,
            &state.v,
            &mut self.residual,
        );
        0.5 * state
            .v
            .iter()
            .zip(&self.residual)
            .map(|(v, mv)| v * mv)
            .sum::<f64>()
    }

    /// Forces a refactorisation at the next step (e.g. after the caller changed the system).
    pub fn invalidate_factorization(&mut self) {
        // The origin's buffers stay for the next factorisation.
        self.factor_is_current = false;
    }

    /// Where the factorisation the next step would reuse was taken (`None`: the next step
    /// factorises afresh). Save it with the state for an exact restore.
    pub fn factorization_origin(&self) -> Option<&FactorizationOrigin> {
        if self.factor_is_current {
            self.factor_origin.as_ref()
        } else {
            None
        }
    }

    /// Rebuilds the factorisation of [`Self::factorization_origin`] (`None`: invalidates it):
    /// the tangent of `system` at the origin, then the same assembly and factorisation as in
    /// the step, so the factor is bit-identical if `system` is in the same configuration
    /// (collector laws, loads) as when it was taken.
    ///
    /// # Errors
    /// [`StepError::Size`] for an origin of the wrong size, non-finite forces, or a matrix
    /// that is not positive definite.
    pub fn restore_factorization(
        &mut self,
        system: &mut impl DynamicSystem,
        origin: Option<&FactorizationOrigin>,
    ) -> Result<(), StepError> {
        let Some(origin) = origin else {
            self.invalidate_factorization();
            return Ok(());
        };
        let n = self.q.len();
        if origin.q.len() != n || origin.v.len() != n {
            return Err(StepError::Size(format!(
                "factorisation origin has {} unknowns, the stepper {n}",
                origin.q.len()
            )));
        }
        system.force(
            origin.t,
            &origin.q,
            &origin.v,
            &mut self.force,
            Some(&mut self.tangent),
        );
        if let Some(index) = self.force.iter().position(|x| !x.is_finite()) {
            return Err(StepError::NonFiniteForce { index, t: origin.t });
        }
        self.assemble_jacobian();
        self.llt
            .factorize(self.pattern.as_ref(), &self.jacobian, "iteration", origin.t)?;
        self.factor_is_current = true;
        match &mut self.factor_origin {
            Some(kept) => {
                kept.t = origin.t;
                kept.q.clone_from(&origin.q);
                kept.v.clone_from(&origin.v);
            }
            None => self.factor_origin = Some(origin.clone()),
        }
        Ok(())
    }

    /// Advances `state` by one step `params.dt`.
    ///
    /// # Errors
    /// [`StepError`] for non-finite input or output, no convergence, or an iteration matrix
    /// that is not positive definite. On error `state` is left unchanged.
    pub fn step(
        &mut self,
        system: &mut impl DynamicSystem,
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
        system: &mut impl DynamicSystem,
        state: &mut DynamicState,
        timers: &mut StageTimers,
    ) -> Result<StepReport, StepError> {
        self.check_input(state)?;
        timed(&mut timers.predict, || self.predict(state));
        let report = self.newton_iterations(system, state, timers)?;
        timed(&mut timers.commit, || self.commit(state))?;
        Ok(report)
    }

    fn check_input(&self, state: &DynamicState) -> Result<(), StepError> {
        state.check_step_input(self.q.len(), true)
    }

    fn predict(&mut self, state: &DynamicState) {
        let dt = self.params.dt;
        let Coefficients { beta, gamma, .. } = self.coefficients;
        // M a of the last committed step is M a_n if the caller left state.a alone.
        self.mass_times_a_is_current &= self.a == state.a;
        for i in 0..self.q.len() {
            self.q_predicted[i] =
                state.q[i] + dt * state.v[i] + dt * dt * (0.5 - beta) * state.a[i];
            self.v_predicted[i] = state.v[i] + dt * (1.0 - gamma) * state.a[i];
            self.a[i] = state.a[i];
        }
        self.at_predictor = true;
        self.old_a.copy_from_slice(&state.a);
    }

    fn update_iterate(&mut self) {
        let dt = self.params.dt;
        let Coefficients { beta, gamma, .. } = self.coefficients;
        for i in 0..self.q.len() {
            self.q[i] = self.q_predicted[i] + beta * dt * dt * self.a[i];
            self.v[i] = self.v_predicted[i] + gamma * dt * self.a[i];
        }
    }

    /// Residual into `self.residual`; returns ($\|R\|_\infty$, tolerance).
    fn residual(&mut self, state: &DynamicState) -> (f64, f64) {
        let Coefficients {
            alpha_m, alpha_f, ..
        } = self.coefficients;
        // M a_n is M a at the predictor (a = a_n): the first residual of a step reuses the
        // last step's product, and every residual weighs M a and M a_n (one product each).
        if !self.mass_times_a_is_current {
            if self.has_damping {
                self.products.multiply_mass(&self.a, &mut self.mass_times_a);
            } else {
                self.mass_compact.multiply(&self.a, &mut self.mass_times_a);
            }
            self.mass_times_a_is_current = true;
        }
        if self.at_predictor {
            self.mass_times_old_a.copy_from_slice(&self.mass_times_a);
            self.at_predictor = false;
        }
        if alpha_m == 0.0 {
            self.inertia.copy_from_slice(&self.mass_times_a);
        } else {
            for i in 0..self.q.len() {
                self.inertia[i] =
                    (1.0 - alpha_m) * self.mass_times_a[i] + alpha_m * self.mass_times_old_a[i];
            }
        }
        if self.has_damping {
            self.products
                .multiply_damping(&self.v, &mut self.damping_times_v);
        }
        let mut norm: f64 = 0.0;
        let mut scale: f64 = 0.0;
        for i in 0..self.q.len() {
            let (ma, f, cv) = (self.inertia[i], self.force[i], self.damping_times_v[i]);
            let r = ma + (1.0 - alpha_f) * (cv + f) + alpha_f * state.force[i];
            self.residual[i] = r;
            norm = norm.max(r.abs());
            // One dependent max per entry (the three magnitudes first): not latency-bound.
            scale = scale.max(ma.abs().max(f.abs()).max(cv.abs()));
        }
        let tolerance = self.params.residual_tolerance + self.params.relative_tolerance * scale;
        (norm, tolerance)
    }

    fn assemble_jacobian(&mut self) {
        let dt = self.params.dt;
        let Coefficients {
            alpha_m,
            alpha_f,
            beta,
            gamma,
        } = self.coefficients;
        let c_m = 1.0 - alpha_m;
        let c_c = (1.0 - alpha_f) * gamma * dt;
        let c_k = (1.0 - alpha_f) * beta * dt * dt;
        for (k, j) in self.jacobian.iter_mut().enumerate() {
            *j = c_m * self.mass[k] + c_c * self.damping[k] + c_k * self.tangent[k];
        }
    }

    fn newton_iterations(
        &mut self,
        system: &mut impl DynamicSystem,
        state: &DynamicState,
        timers: &mut StageTimers,
    ) -> Result<StepReport, StepError> {
        let t_new = state.t + self.params.dt;
        let mode = self.params.newton;
        let mut report = StepReport {
            iterations: 0,
            factorizations: 0,
            active_set_changes: 0,
            residual: f64::INFINITY,
            timers: StageTimers::default(),
        };
        self.update_iterate();
        let refactor_on_change = self.params.refactor_on_active_set_change;
        if timed(&mut timers.commit, || system.update_active_set(&self.q)) {
            report.active_set_changes += 1;
            self.factor_is_current &= !refactor_on_change;
        }
        let mut need_factor = !self.factor_is_current || mode != NewtonMode::Modified;
        let mut previous_norm = f64::INFINITY;
        let mut last_tolerance;
        loop {
            let want_tangent = need_factor;
            timed(&mut timers.force, || {
                let tangent = want_tangent.then_some(&mut self.tangent[..]);
                system.force(t_new, &self.q, &self.v, &mut self.force, tangent);
            });
            if let Some(index) = self.force.iter().position(|x| !x.is_finite()) {
                return Err(StepError::NonFiniteForce { index, t: t_new });
            }
            let (norm, tolerance) = timed(&mut timers.assemble, || self.residual(state));
            report.residual = norm;
            last_tolerance = tolerance;
            if norm <= tolerance {
                return Ok(report);
            }
            if report.iterations >= self.params.max_iterations || !norm.is_finite() {
                break;
            }
            if mode == NewtonMode::Modified
                && !need_factor
                && norm > self.params.slow_convergence_ratio * previous_norm
            {
                // Stale matrix and slow progress: take a fresh tangent at this iterate.
                need_factor = true;
                continue;
            }
            if need_factor {
                timed(&mut timers.assemble, || self.assemble_jacobian());
                let pattern = self.pattern.as_ref();
                let jacobian = &self.jacobian;
                let llt = &mut self.llt;
                timed(&mut timers.factorize, || {
                    llt.factorize(pattern, jacobian, "iteration", t_new)
                })?;
                report.factorizations += 1;
                self.factor_is_current = true;
                let origin = self
                    .factor_origin
                    .get_or_insert_with(|| FactorizationOrigin {
                        t: 0.0,
                        q: Vec::new(),
                        v: Vec::new(),
                    });
                origin.t = t_new;
                origin.q.clone_from(&self.q);
                origin.v.clone_from(&self.v);
                need_factor = mode == NewtonMode::Full;
            }
            for r in self.residual.iter_mut() {
                *r = -*r;
            }
            let llt = &mut self.llt;
            let delta = &mut self.residual;
            timed(&mut timers.solve, || llt.solve_in_place(delta));
            for (a, d) in self.a.iter_mut().zip(&self.residual) {
                *a += d;
            }
            self.mass_times_a_is_current = false;
            report.iterations += 1;
            previous_norm = norm;
            self.update_iterate();
            if timed(&mut timers.commit, || system.update_active_set(&self.q)) {
                report.active_set_changes += 1;
                if refactor_on_change {
                    self.factor_is_current = false;
                    need_factor = true;
                }
            }
        }
        Err(StepError::NoConvergence {
            iterations: report.iterations,
            residual: report.residual,
            tolerance: last_tolerance,
            t: t_new,
        })
    }

    fn commit(&mut self, state: &mut DynamicState) -> Result<(), StepError> {
        let t_new = state.t + self.params.dt;
        for (field, values) in [("q", &self.q), ("v", &self.v), ("a", &self.a)] {
            if let Some(index) = values.iter().position(|x| !x.is_finite()) {
                return Err(StepError::NonFiniteState {
                    field,
                    index,
                    t: t_new,
                });
            }
        }
        state.t = t_new;
        state.q.copy_from_slice(&self.q);
        state.v.copy_from_slice(&self.v);
        state.a.copy_from_slice(&self.a);
        for i in 0..self.q.len() {
            state.force[i] = self.damping_times_v[i] + self.force[i];
        }
        Ok(())
    }
}
