//! Step results: report, error, stage timers.

use std::time::{Duration, Instant};

/// Time spent per stage (wall clock); summed over a step in [`StepReport`] and over the
/// stepper's life in [`super::Stepper::timers`]. For benchmarks, not for tests.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimers {
    /// Predictor (Newmark extrapolation).
    pub predict: Duration,
    /// Force (and tangent) evaluation by the system.
    pub force: Duration,
    /// Residual and iteration-matrix assembly.
    pub assemble: Duration,
    /// Numeric factorisation.
    pub factorize: Duration,
    /// Triangular solves.
    pub solve: Duration,
    /// Active-set update and state commit.
    pub commit: Duration,
}

impl StageTimers {
    /// Sum of all stages.
    pub fn total(&self) -> Duration {
        self.predict + self.force + self.assemble + self.factorize + self.solve + self.commit
    }

    pub(crate) fn add(&mut self, other: &StageTimers) {
        self.predict += other.predict;
        self.force += other.force;
        self.assemble += other.assemble;
        self.factorize += other.factorize;
        self.solve += other.solve;
        self.commit += other.commit;
    }
}

/// Runs `f` and adds its wall time to `slot`.
pub(crate) fn timed<T>(slot: &mut Duration, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let out = f();
    *slot += start.elapsed();
    out
}

/// What a successful step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Newton iterations (residual evaluations that were followed by a solve).
    pub iterations: usize,
    /// Numeric factorisations performed in this step.
    pub factorizations: usize,
    /// Number of times the system reported an active-set change during the step.
    pub active_set_changes: usize,
    /// Final residual $\|R\|_\infty$ (N).
    pub residual: f64,
    /// Per-stage wall time of this step.
    pub timers: StageTimers,
}

/// Why a step or the stepper construction failed. After a failed step the state is unchanged.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    /// A parameter outside its range.
    #[error("dynamics parameter {name} is out of range: {value}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// Sizes of the state and the system disagree, or a bad pattern.
    #[error("dynamics size mismatch: {0}")]
    Size(String),
    /// Non-finite value in the state at the start of a step.
    #[error("non-finite {field}[{index}] in the state at the start of the step at t = {t} s")]
    NonFiniteInput {
        /// `q`, `v`, `a` or `force`.
        field: &'static str,
        /// Unknown index.
        index: usize,
        /// Time of the state.
        t: f64,
    },
    /// The system returned a non-finite force (typically a NaN input).
    #[error("non-finite force at unknown {index} at t = {t} s (NaN or infinite input?)")]
    NonFiniteForce {
        /// Unknown index.
        index: usize,
        /// Time at which the force was evaluated.
        t: f64,
    },
    /// The new state is not finite.
    #[error("non-finite {field}[{index}] at the end of the step to t = {t} s")]
    NonFiniteState {
        /// `q`, `v` or `a`.
        field: &'static str,
        /// Unknown index.
        index: usize,
        /// End time of the step.
        t: f64,
    },
    /// Newton did not reach the tolerance.
    #[error(
        "newton did not converge in {iterations} iterations at t = {t} s: residual {residual:e} N > tolerance {tolerance:e} N"
    )]
    NoConvergence {
        /// Iterations done.
        iterations: usize,
        /// Last residual $\|R\|_\infty$.
        residual: f64,
        /// Tolerance it had to meet.
        tolerance: f64,
        /// End time of the step.
        t: f64,
    },
    /// The split model's remainder iteration diverged (its change in one step beyond any
    /// force the catenary can carry).
    #[error(
        "the split catenary model's nonlinear remainder changed by {residual:e} N in the step to t = {t} s (limit {limit:e} N): its iteration diverges here; run this case with model = nonlinear"
    )]
    RemainderDiverged {
        /// The change of the remainder in the step $\|g - g_\text{held}\|_\infty$ (N).
        residual: f64,
        /// The limit (N).
        limit: f64,
        /// End time of the step.
        t: f64,
    },
    /// The iteration matrix (or the mass matrix) is not positive definite.
    #[error("{matrix} matrix is not positive definite (pivot {index}) at t = {t} s")]
    NotPositiveDefinite {
        /// Which matrix.
        matrix: &'static str,
        /// Pivot index in the permuted order.
        index: usize,
        /// Time.
        t: f64,
    },
    /// Symbolic analysis or workspace allocation failed.
    #[error("sparse factorisation setup failed: {0}")]
    Setup(String),
}
