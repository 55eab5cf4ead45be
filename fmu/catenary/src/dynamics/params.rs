//! Integrator parameters with their defaults.

use serde::{Deserialize, Serialize};

use super::StepError;

/// Time-integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Scheme {
    /// Newmark average acceleration ($\beta = 1/4$, $\gamma = 1/2$): no numerical damping,
    /// energy-conserving for linear undamped systems.
    NewmarkAverageAcceleration,
    /// Generalised-α (Chung–Hulbert) with high-frequency spectral radius `rho_infinity` in
    /// [0, 1]; 1 reproduces Newmark average acceleration.
    GeneralizedAlpha {
        /// Spectral radius at infinite frequency (typ. 0.8–0.9).
        rho_infinity: f64,
    },
}

/// How often the iteration matrix is refactorised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum NewtonMode {
    /// Fresh tangent and factorisation at every iteration.
    Full,
    /// One fresh factorisation at the start of every step, reused in its iterations
    /// (the seed's "stiffness updated every time step").
    ModifiedPerStep,
    /// Factorisation reused across steps while the active set is unchanged and the
    /// iterations converge fast; refactorised otherwise.
    Modified,
}

/// Factorisation of the iteration matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum LinearSolver {
    /// Envelope (skyline) Cholesky on a reverse Cuthill–McKee ordering
    /// ([`crate::linalg::EnvelopeCholesky`]): dense row kernels, fastest on the long, thin
    /// catenary (default).
    #[default]
    Envelope,
    /// faer's sparse Cholesky (simplicial/supernodal, AMD ordering).
    FaerSparse,
}

/// Rayleigh damping $C = \alpha M + \beta K_0$.
///
/// $K_0$ is the tangent $\partial f/\partial q$ at the state the [`super::Stepper`] was
/// created from (the static equilibrium at an FMU start), kept constant: $C$ is linear,
/// slack droppers keep their stiffness-proportional damping, and the factorisation does not
/// change because of the damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rayleigh {
    /// Mass-proportional coefficient $\alpha$ (1/s, ≥ 0).
    pub alpha: f64,
    /// Stiffness-proportional coefficient $\beta$ (s, ≥ 0).
    pub beta: f64,
}

impl Rayleigh {
    /// No damping.
    pub const NONE: Self = Self {
        alpha: 0.0,
        beta: 0.0,
    };
}

/// Parameters of the [`super::Stepper`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DynamicsParams {
    /// Time step (s, > 0, default [`crate::parameters::TIME_STEP`]).
    pub dt: f64,
    /// Integration scheme (default Newmark average acceleration).
    pub scheme: Scheme,
    /// Rayleigh damping (default [`Rayleigh::NONE`]: the integrator on its own is undamped, as
    /// the energy and oracle tests need; a catenary simulation takes
    /// [`crate::parameters::RAYLEIGH_ALPHA`] and [`crate::parameters::RAYLEIGH_BETA`]).
    pub rayleigh: Rayleigh,
    /// Refactorisation policy (default [`NewtonMode::Modified`]).
    pub newton: NewtonMode,
    /// Maximum Newton iterations per step (default 25).
    pub max_iterations: usize,
    /// Absolute residual tolerance on $\|R\|_\infty$ (N, default 1e-4, as the statics).
    /// Not much lower: absolute coordinates carry a round-off of $\epsilon|x|$, which an
    /// element stiffness $EA/l_0$ turns into a force floor of ~1e-6 N at x = 60 m and
    /// ~1e-5 N at x = 1 km (0.25 m elements, EA = 1.44e7 N).
    pub residual_tolerance: f64,
    /// Relative residual tolerance, times the largest of $\|Ma\|_\infty$, $\|f\|_\infty$,
    /// $\|C v\|_\infty$ (default 1e-3); the two tolerances add. On the EN 50318 line under a
    /// 170 N moving uplift the scale is ~100 N, so ~0.1 N is accepted: the contact-wire
    /// height under the load moves by ~0.2 µm against 1e-5, with ~30 % fewer iterations, and
    /// the EN 50318 contact-force statistics by < 0.05 % (docs/performance.md).
    pub relative_tolerance: f64,
    /// Modified Newton refactorises when the residual falls by less than this factor per
    /// iteration (default 0.5: on EN 50318 a factorisation costs about three force-only
    /// iterations, so 0.25 refactorised too eagerly; 0.5 halves the factorisations per step).
    pub slow_convergence_ratio: f64,
    /// Refactorise as soon as the system reports an active-set change (default false: a
    /// dropper going slack or taut is a small change beside $M/(\beta\Delta t^2)$, so the
    /// stale factorisation is kept and modified Newton iterates on the exact residual,
    /// refactorising only if convergence becomes slow).
    pub refactor_on_active_set_change: bool,
    /// Compute the initial acceleration from the equation of motion at creation
    /// (default true); otherwise the given one is kept.
    pub consistent_initial_acceleration: bool,
    /// Factorisation of the iteration matrix (default [`LinearSolver::Envelope`]); both
    /// solve the same system, to round-off.
    #[serde(default)]
    pub linear_solver: LinearSolver,
    /// Linear solves a step of the split model may take
    /// ([`crate::linearised::LinearisedStepper::try_new_with`]; default
    /// [`DEFAULT_REMAINDER_PASSES`], ≥ 2): after each but the last the nonlinear residual is
    /// evaluated and the step accepted once it meets the tolerances above; the last is
    /// accepted without that evaluation.
    #[serde(default = "default_remainder_passes")]
    pub remainder_passes: usize,
    /// Slope change below which a wire element is left out of the split model's remainder
    /// (dimensionless, ≥ 0; default [`DEFAULT_REMAINDER_THRESHOLD`]): an element whose nodal
    /// slopes all moved less from the static state contributes about $EA\,\theta^2$ or less
    /// (`crate::linearised`'s `moved` module). 0 sums the whole structure's force every
    /// evaluation.
    #[serde(default = "default_remainder_threshold")]
    pub remainder_threshold: f64,
}

/// Default [`DynamicsParams::remainder_passes`]: a predictor and one corrector, one force
/// evaluation a step (Newton takes three on the EN 50318 line); every contact-force statistic
/// of the EN 50318 run within 0.4 % of Newton's (docs/performance.md, "The split model").
pub const DEFAULT_REMAINDER_PASSES: usize = 2;

fn default_remainder_passes() -> usize {
    DEFAULT_REMAINDER_PASSES
}

/// Default [`DynamicsParams::remainder_threshold`]: 1e-5, where an element left out
/// contributes about $EA\,\theta^2 \approx 10^{-3}$ N (contact wire, $EA \approx 1.2 \cdot 10^7$ N);
/// the 378 km/h double run's statistics are those of the whole force to 0.01 N
/// (docs/performance.md, "The remainder over the elements that moved").
pub const DEFAULT_REMAINDER_THRESHOLD: f64 = 1e-5;

fn default_remainder_threshold() -> f64 {
    DEFAULT_REMAINDER_THRESHOLD
}

impl Default for DynamicsParams {
    fn default() -> Self {
        Self {
            dt: crate::parameters::TIME_STEP.default,
            scheme: Scheme::NewmarkAverageAcceleration,
            rayleigh: Rayleigh::NONE,
            newton: NewtonMode::Modified,
            max_iterations: 25,
            residual_tolerance: 1e-4,
            relative_tolerance: crate::parameters::NEWTON_RELATIVE_TOLERANCE.default,
            slow_convergence_ratio: 0.5,
            refactor_on_active_set_change: false,
            consistent_initial_acceleration: true,
            linear_solver: LinearSolver::Envelope,
            remainder_passes: DEFAULT_REMAINDER_PASSES,
            remainder_threshold: DEFAULT_REMAINDER_THRESHOLD,
        }
    }
}

/// Newmark/generalised-α coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Coefficients {
    pub alpha_m: f64,
    pub alpha_f: f64,
    pub beta: f64,
    pub gamma: f64,
}

impl DynamicsParams {
    /// Checks ranges.
    ///
    /// # Errors
    /// [`StepError::InvalidParameter`] naming the parameter.
    pub fn validate(&self) -> Result<(), StepError> {
        let bad = |name: &'static str, value: f64| StepError::InvalidParameter { name, value };
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(bad("dt", self.dt));
        }
        if let Scheme::GeneralizedAlpha { rho_infinity } = self.scheme
            && !(0.0..=1.0).contains(&rho_infinity)
        {
            return Err(bad("rho_infinity", rho_infinity));
        }
        for (name, value) in [
            ("rayleigh.alpha", self.rayleigh.alpha),
            ("rayleigh.beta", self.rayleigh.beta),
            ("residual_tolerance", self.residual_tolerance),
            ("relative_tolerance", self.relative_tolerance),
            ("remainder_threshold", self.remainder_threshold),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(bad(name, value));
            }
        }
        if self.residual_tolerance == 0.0 && self.relative_tolerance == 0.0 {
            return Err(bad("residual_tolerance", 0.0));
        }
        if !(self.slow_convergence_ratio > 0.0 && self.slow_convergence_ratio < 1.0) {
            return Err(bad("slow_convergence_ratio", self.slow_convergence_ratio));
        }
        if self.max_iterations == 0 {
            return Err(bad("max_iterations", 0.0));
        }
        if self.remainder_passes < 2 {
            return Err(bad("remainder_passes", self.remainder_passes as f64));
        }
        Ok(())
    }

    pub(crate) fn coefficients(&self) -> Coefficients {
        match self.scheme {
            Scheme::NewmarkAverageAcceleration => Coefficients {
                alpha_m: 0.0,
                alpha_f: 0.0,
                beta: 0.25,
                gamma: 0.5,
            },
            Scheme::GeneralizedAlpha { rho_infinity: rho } => {
                let alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
                let alpha_f = rho / (rho + 1.0);
                let gamma = 0.5 - alpha_m + alpha_f;
                let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);
                Coefficients {
                    alpha_m,
                    alpha_f,
                    beta,
                    gamma,
                }
            }
        }
    }
}
