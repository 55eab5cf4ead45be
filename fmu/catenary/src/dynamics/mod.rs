//! Implicit time integration of the discretised catenary.
//!
//! Entry point: [`Stepper`]. Build it with [`Stepper::try_new`] from anything that
//! implements [`DynamicSystem`] (mass matrix, net force and tangent on one fixed sparse
//! pattern, an active-set hook) and a [`DynamicState`]; call [`Stepper::step`] once per
//! time step. The integrator knows nothing of elements.
//!
//! Schemes ([`Scheme`]): Newmark average acceleration (default) and generalised-α with
//! $\rho_\infty$; default step 0.5 ms. Constant mass matrix; Rayleigh damping
//! $C = \alpha M + \beta K_0$ with $K_0$ the tangent at the starting state (the static
//! equilibrium), constant. Newton or modified Newton ([`NewtonMode`]) with the exact residual
//! evaluated every iteration; the Cholesky factorisation ([`LinearSolver`]: envelope kernel on
//! a reverse Cuthill–McKee ordering by default, faer's sparse LLT as the alternative; ordering
//! and layout once) is reused across steps and refactorised only when convergence slows (or,
//! with `refactor_on_active_set_change`, whenever a dropper/contact status changes).
//!
//! [`StructureSystem`] is the [`DynamicSystem`] of the global [`crate::assembly::Assembly`]
//! (gravity, balance weights, ground-spring dampers, point loads moving along the contact wire,
//! the droppers' taut/slack bits as the active set).
//!
//! Rollback: [`DynamicState`] plus the [`FactorizationOrigin`] of the factorisation in use
//! ([`Stepper::factorization_origin`]) is the whole integrator state (serde): modified
//! Newton's iterates depend on which factorisation is in use, so a restore rebuilds it there
//! ([`Stepper::restore_factorization`], bit-identical under the same system configuration)
//! and the run continues bit for bit. [`Stepper::invalidate_factorization`] instead makes the
//! next step refactorise: the continuation then agrees to the Newton tolerance only.
//!
//! ```
//! use catenary::dynamics::{DynamicState, DynamicsParams, Stepper};
//! # use catenary::dynamics::DynamicSystem;
//! # use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};
//! # struct Oscillator { pattern: SymbolicSparseColMat<usize>, k: f64 }
//! # impl DynamicSystem for Oscillator {
//! #     fn dof_count(&self) -> usize { 1 }
//! #     fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> { self.pattern.as_ref() }
//! #     fn mass_values(&self, m: &mut [f64]) { m[0] = 1.0 }
//! #     fn force(&mut self, _t: f64, q: &[f64], _v: &[f64], f: &mut [f64], k: Option<&mut [f64]>) {
//! #         f[0] = self.k * q[0];
//! #         if let Some(k) = k { k[0] = self.k }
//! #     }
//! # }
//! # let pattern = SymbolicSparseColMat::new_checked(1, 1, vec![0, 1], None, vec![0]);
//! let mut system = Oscillator { pattern, k: 4.0 * std::f64::consts::PI.powi(2) }; // 1 Hz
//! let mut state = DynamicState::at_rest(0.0, vec![1.0]);
//! // Tight relative tolerance for a 1e-5 check (the default 1e-3 accepts ~1e-3 of the forces).
//! let params = DynamicsParams { relative_tolerance: 1e-10, ..DynamicsParams::default() };
//! let mut stepper = Stepper::try_new(&mut system, params, &mut state)?;
//! for _ in 0..2000 {
//!     stepper.step(&mut system, &mut state)?; // one period of 1 s
//! }
//! assert!((state.q[0] - 1.0).abs() < 1e-5);
//! # Ok::<(), catenary::dynamics::StepError>(())
//! ```

mod params;
mod report;
mod sparse;
mod state;
mod stepper;
mod structure_system;
mod system;

#[cfg(test)]
mod structure_tests;
#[cfg(test)]
mod tests;

pub use params::{
    DEFAULT_REMAINDER_THRESHOLD, DynamicsParams, LinearSolver, NewtonMode, Rayleigh, Scheme,
};
pub use report::{StageTimers, StepError, StepReport};
pub(crate) use sparse::{SymmetricLower, checked_pattern};
pub use state::DynamicState;
pub(crate) use state::all_finite;
pub use stepper::{FactorizationOrigin, Stepper};
pub use structure_system::{MovingLoad, StructureSystem, WirePointsAt};
pub use system::DynamicSystem;
