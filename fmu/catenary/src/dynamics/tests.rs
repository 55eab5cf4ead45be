//! Integrator tests on small systems with known answers.
// Dense test matrices are indexed by (row, column) on purpose.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;

use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};
use nalgebra::Vector3;

use super::*;
use crate::element::{Truss, Vector6};

/// Full (dense) pattern of an n×n matrix, column-major entry order.
fn dense_pattern(n: usize) -> SymbolicSparseColMat<usize> {
    let col_ptr = (0..=n).map(|j| j * n).collect();
    let row_idx = (0..n * n).map(|k| k % n).collect();
    SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx)
}

/// $M\ddot q + Kq = 0$ with dense column-major $M$, $K$.
struct LinearSystem {
    pattern: SymbolicSparseColMat<usize>,
    mass: Vec<f64>,
    stiffness: Vec<f64>,
}

impl LinearSystem {
    fn new(n: usize, mass: Vec<f64>, stiffness: Vec<f64>) -> Self {
        Self {
            pattern: dense_pattern(n),
            mass,
            stiffness,
        }
    }
    fn oscillator(mass: f64, stiffness: f64) -> Self {
        Self::new(1, vec![mass], vec![stiffness])
    }
    /// Fixed-fixed chain of `n` masses `m` joined by springs `k`.
    fn chain(n: usize, m: f64, k: f64) -> Self {
        let mut mass = vec![0.0; n * n];
        let mut stiffness = vec![0.0; n * n];
        for i in 0..n {
            mass[i * n + i] = m;
            stiffness[i * n + i] = 2.0 * k;
            if i + 1 < n {
                stiffness[i * n + i + 1] = -k;
                stiffness[(i + 1) * n + i] = -k;
            }
        }
        Self::new(n, mass, stiffness)
    }
    fn energy(&self, state: &DynamicState) -> f64 {
        let n = state.q.len();
        let mut e = 0.0;
        for j in 0..n {
            for i in 0..n {
                e += 0.5 * self.mass[j * n + i] * state.v[i] * state.v[j];
                e += 0.5 * self.stiffness[j * n + i] * state.q[i] * state.q[j];
            }
        }
        e
    }
}

impl DynamicSystem for LinearSystem {
    fn dof_count(&self) -> usize {
        self.pattern.nrows()
    }
    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.pattern.as_ref()
    }
    fn mass_values(&self, values: &mut [f64]) {
        values.copy_from_slice(&self.mass);
    }
    fn force(
        &mut self,
        _t: f64,
        q: &[f64],
        _v: &[f64],
        force: &mut [f64],
        tangent: Option<&mut [f64]>,
    ) {
        let n = q.len();
        force.fill(0.0);
        for j in 0..n {
            for i in 0..n {
                force[i] += self.stiffness[j * n + i] * q[j];
            }
        }
        if let Some(k) = tangent {
            k.copy_from_slice(&self.stiffness);
        }
    }
}

/// A point mass on an elastic bar to a fixed anchor at the origin (no gravity): a
/// geometrically nonlinear spring pendulum built from the real [`Truss`] element.
struct SpringPendulum {
    pattern: SymbolicSparseColMat<usize>,
    mass: f64,
    bar: Truss,
}

impl SpringPendulum {
    fn new() -> Self {
        Self {
            pattern: dense_pattern(3),
            mass: 2.0,
            bar: Truss::try_new(4.0e3, 0.0, 1.0).unwrap(),
        }
    }
    fn coordinates(q: &[f64]) -> Vector6 {
        Vector6::new(0.0, 0.0, 0.0, q[0], q[1], q[2])
    }
    fn energy(&self, state: &DynamicState) -> f64 {
        let v = Vector3::from_column_slice(&state.v);
        0.5 * self.mass * v.norm_squared() + self.bar.strain_energy(&Self::coordinates(&state.q))
    }
}

impl DynamicSystem for SpringPendulum {
    fn dof_count(&self) -> usize {
        3
    }
    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.pattern.as_ref()
    }
    fn mass_values(&self, values: &mut [f64]) {
        values.fill(0.0);
        for i in 0..3 {
            values[i * 3 + i] = self.mass;
        }
    }
    fn force(
        &mut self,
        _t: f64,
        q: &[f64],
        _v: &[f64],
        force: &mut [f64],
        tangent: Option<&mut [f64]>,
    ) {
        let (f, k) = self.bar.internal_force_and_tangent(&Self::coordinates(q));
        force.copy_from_slice(&f.as_slice()[3..6]);
        if let Some(values) = tangent {
            for j in 0..3 {
                for i in 0..3 {
                    values[j * 3 + i] = k[(3 + i, 3 + j)];
                }
            }
        }
    }
}

/// A mass hitting a one-sided spring (k for q < 0): the simplest active set.
struct OneSidedSpring {
    pattern: SymbolicSparseColMat<usize>,
    stiffness: f64,
    in_contact: bool,
}

impl DynamicSystem for OneSidedSpring {
    fn dof_count(&self) -> usize {
        1
    }
    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.pattern.as_ref()
    }
    fn mass_values(&self, values: &mut [f64]) {
        values[0] = 1.0;
    }
    fn force(
        &mut self,
        _t: f64,
        q: &[f64],
        _v: &[f64],
        force: &mut [f64],
        tangent: Option<&mut [f64]>,
    ) {
        force[0] = if q[0] < 0.0 {
            self.stiffness * q[0]
        } else {
            0.0
        };
        if let Some(k) = tangent {
            k[0] = if self.in_contact { self.stiffness } else { 0.0 };
        }
    }
    fn update_active_set(&mut self, q: &[f64]) -> bool {
        let contact = q[0] < 0.0;
        let changed = contact != self.in_contact;
        self.in_contact = contact;
        changed
    }
}

fn params(scheme: Scheme) -> DynamicsParams {
    DynamicsParams {
        scheme,
        residual_tolerance: 1e-12,
        relative_tolerance: 1e-12,
        ..DynamicsParams::default()
    }
}

fn run(
    system: &mut impl DynamicSystem,
    params: DynamicsParams,
    state: &mut DynamicState,
    steps: usize,
    mut each: impl FnMut(&DynamicState, &StepReport),
) -> Stepper {
    let mut stepper = Stepper::try_new(system, params, state).unwrap();
    for _ in 0..steps {
        let report = stepper.step(system, state).unwrap();
        each(state, &report);
    }
    stepper
}

#[test]
fn newmark_oscillator_follows_the_discrete_solution_with_its_period_error() {
    // 50 Hz oscillator at dt = 0.5 ms: omega dt = 0.157.
    let omega = 2.0 * PI * 50.0;
    let dt = 5e-4;
    let mut system = LinearSystem::oscillator(1.0, omega * omega);
    let mut state = DynamicState::at_rest(0.0, vec![1.0]);
    // Trapezoidal rule: exact amplitude, frequency 2/dt atan(omega dt / 2).
    let omega_discrete = 2.0 / dt * (omega * dt / 2.0).atan();
    let mut worst_discrete: f64 = 0.0;
    let mut worst_exact: f64 = 0.0;
    run(
        &mut system,
        params(Scheme::NewmarkAverageAcceleration),
        &mut state,
        2000,
        |s, _| {
            worst_discrete = worst_discrete.max((s.q[0] - (omega_discrete * s.t).cos()).abs());
            worst_exact = worst_exact.max((s.q[0] - (omega * s.t).cos()).abs());
        },
    );
    assert!(
        worst_discrete < 1e-9,
        "vs discrete solution {worst_discrete:e}"
    );
    // Relative period elongation (omega dt)^2 / 12 = 2.06e-3; over 50 periods the phase
    // lag is 2 pi 50 x 2.06e-3 = 0.65 rad.
    let elongation = omega / omega_discrete - 1.0;
    assert!((elongation / ((omega * dt).powi(2) / 12.0) - 1.0).abs() < 1e-2);
    let lag = (omega - omega_discrete) * 1.0;
    assert!(worst_exact > 0.9 * (lag / 2.0).sin() * 2.0 && worst_exact < 2.0 * lag);
    // At 1 Hz the same step is accurate to 1e-5 over 1 s.
    let omega = 2.0 * PI;
    let mut system = LinearSystem::oscillator(3.0, 3.0 * omega * omega);
    let mut state = DynamicState::at_rest(0.0, vec![0.2]);
    let mut worst: f64 = 0.0;
    run(
        &mut system,
        params(Scheme::NewmarkAverageAcceleration),
        &mut state,
        2000,
        |s, _| {
            worst = worst.max((s.q[0] - 0.2 * (omega * s.t).cos()).abs());
        },
    );
    assert!(worst < 0.2 * 1e-5, "1 Hz oscillator error {worst:e}");
}

#[test]
fn undamped_newmark_conserves_energy_linear_and_nonlinear() {
    let mut chain = LinearSystem::chain(6, 0.5, 2.0e4);
    let mut state = DynamicState::at_rest(0.0, vec![0.01, -0.02, 0.0, 0.03, 0.0, -0.01]);
    let e0 = chain.energy(&state);
    let mut worst: f64 = 0.0;
    let stepper = {
        let mut stepper = Stepper::try_new(
            &mut chain,
            params(Scheme::NewmarkAverageAcceleration),
            &mut state,
        )
        .unwrap();
        for _ in 0..2000 {
            let report = stepper.step(&mut chain, &mut state).unwrap();
            assert!(report.iterations <= 1, "linear system needs one iteration");
            worst = worst.max((chain.energy(&state) / e0 - 1.0).abs());
        }
        stepper
    };
    assert!(worst < 1e-9, "linear energy drift {worst:e}");
    assert!(stepper.timers().total() > std::time::Duration::ZERO);

    // Spring pendulum: stretched 5 % and swinging, strongly nonlinear; 1 s = 2000 steps.
    let mut pendulum = SpringPendulum::new();
    let mut state = DynamicState::at_rest(0.0, vec![1.05, 0.0, 0.0]);
    state.v = vec![0.0, 3.0, 0.5];
    let e0 = pendulum.energy(&state);
    let mut worst: f64 = 0.0;
    let mut stepper = Stepper::try_new(
        &mut pendulum,
        params(Scheme::NewmarkAverageAcceleration),
        &mut state,
    )
    .unwrap();
    for _ in 0..2000 {
        stepper.step(&mut pendulum, &mut state).unwrap();
        worst = worst.max((pendulum.energy(&state) / e0 - 1.0).abs());
    }
    assert!(worst < 1e-4, "nonlinear energy drift {worst:e}");
    assert!(
        (stepper.kinetic_energy(&state)
            - 0.5 * 2.0 * Vector3::from_column_slice(&state.v).norm_squared())
        .abs()
            < 1e-12
    );
}

#[test]
fn generalized_alpha_with_rho_one_is_newmark_also_nonlinear() {
    let start = |system: &mut SpringPendulum| {
        let _ = system;
        let mut state = DynamicState::at_rest(0.0, vec![1.05, 0.0, 0.0]);
        state.v = vec![0.0, 3.0, 0.5];
        state
    };
    let mut a = SpringPendulum::new();
    let mut b = SpringPendulum::new();
    let mut sa = start(&mut a);
    let mut sb = start(&mut b);
    run(
        &mut a,
        params(Scheme::NewmarkAverageAcceleration),
        &mut sa,
        1000,
        |_, _| {},
    );
    run(
        &mut b,
        params(Scheme::GeneralizedAlpha { rho_infinity: 1.0 }),
        &mut sb,
        1000,
        |_, _| {},
    );
    for i in 0..3 {
        assert!(
            (sa.q[i] - sb.q[i]).abs() < 1e-9,
            "q[{i}]: {} vs {}",
            sa.q[i],
            sb.q[i]
        );
        assert!((sa.v[i] - sb.v[i]).abs() < 1e-7, "v[{i}]");
    }
}

#[test]
fn generalized_alpha_damps_high_frequencies_by_rho_infinity_and_keeps_low_ones() {
    for rho in [0.5, 0.8] {
        // omega dt = 1000: each step multiplies the response by about rho_infinity.
        let omega = 1000.0 / 5e-4;
        let mut system = LinearSystem::oscillator(1.0, omega * omega);
        let mut state = DynamicState::at_rest(0.0, vec![1.0]);
        let mut amplitudes = Vec::new();
        // k = 4e12 N/m: the default relative tolerance, a 1e-12 one is below round-off.
        let stiff = DynamicsParams {
            scheme: Scheme::GeneralizedAlpha { rho_infinity: rho },
            ..DynamicsParams::default()
        };
        run(&mut system, stiff, &mut state, 40, |s, _| {
            amplitudes.push(s.q[0].abs().max(s.v[0].abs() / omega));
        });
        let ratio = (amplitudes[39] / amplitudes[19]).powf(1.0 / 20.0);
        // All three roots tend to -rho_infinity (a Jordan block): the amplitude goes like
        // n^2 rho^n, which adds (40/20)^(2/20) = 1.07 at most to the measured ratio.
        assert!(
            ratio > rho && ratio < 1.05 * rho,
            "rho {rho}: per-step ratio {ratio}"
        );

        // 1 Hz: numerical damping over 1 s well below 1e-4 of the energy.
        let omega = 2.0 * PI;
        let mut system = LinearSystem::oscillator(1.0, omega * omega);
        let mut state = DynamicState::at_rest(0.0, vec![1.0]);
        let e0 = system.energy(&state);
        let mut s1 = state.clone();
        run(
            &mut system,
            params(Scheme::GeneralizedAlpha { rho_infinity: rho }),
            &mut state,
            2000,
            |s, _| s1 = s.clone(),
        );
        let loss = 1.0 - system.energy(&s1) / e0;
        assert!(
            loss > 0.0 && loss < 1e-4,
            "rho {rho}: 1 Hz energy loss {loss:e}"
        );
    }
}

#[test]
fn rayleigh_damping_decays_like_the_analytic_solution() {
    let omega = 2.0 * PI * 2.0;
    let zeta = 0.03;
    // alpha M + beta K with alpha/(2 omega) + beta omega/2 = zeta, split evenly.
    let alpha = zeta * omega;
    let beta = zeta / omega;
    let mut system = LinearSystem::oscillator(1.0, omega * omega);
    let mut state = DynamicState::at_rest(0.0, vec![1.0]);
    let p = DynamicsParams {
        rayleigh: Rayleigh { alpha, beta },
        ..params(Scheme::NewmarkAverageAcceleration)
    };
    let omega_d = omega * (1.0 - zeta * zeta).sqrt();
    let mut worst: f64 = 0.0;
    run(&mut system, p, &mut state, 2000, |s, _| {
        let exact = (-zeta * omega * s.t).exp()
            * ((omega_d * s.t).cos() + zeta * omega / omega_d * (omega_d * s.t).sin());
        worst = worst.max((s.q[0] - exact).abs());
    });
    assert!(worst < 1e-4, "damped oscillator error {worst:e}");
}

#[test]
fn one_sided_spring_bounces_back_with_the_active_set() {
    // Both policies: keep the stale factorisation (default) or refactorise on a change.
    for refactor_on_active_set_change in [false, true] {
        let stiffness = 1.0e4; // contact lasts pi / 100 s = 31.4 ms
        let mut system = OneSidedSpring {
            pattern: dense_pattern(1),
            stiffness,
            in_contact: false,
        };
        let mut state = DynamicState::at_rest(0.0, vec![0.01]);
        state.v = vec![-1.0];
        let mut refactorizations = 0;
        let mut changes = 0;
        let mut first_contact = None;
        let mut release = None;
        let p = DynamicsParams {
            refactor_on_active_set_change,
            ..params(Scheme::NewmarkAverageAcceleration)
        };
        run(&mut system, p, &mut state, 200, |s, r| {
            refactorizations += r.factorizations;
            changes += r.active_set_changes;
            if first_contact.is_none() && s.q[0] < 0.0 {
                first_contact = Some(s.t);
            }
            if first_contact.is_some() && release.is_none() && s.q[0] >= 0.0 {
                release = Some(s.t);
            }
        });
        let contact = release.unwrap() - first_contact.unwrap();
        assert!(
            (contact - PI / 100.0).abs() < 2.0 * 5e-4,
            "contact time {contact}"
        );
        assert!(
            (state.v[0] - 1.0).abs() < 2e-2,
            "exit velocity {}",
            state.v[0]
        );
        assert!(changes >= 2, "{changes} active-set changes");
        if refactor_on_active_set_change {
            assert!(refactorizations >= 2, "{refactorizations} factorisations");
        }
        assert!(
            refactorizations <= 10,
            "factorisation must be reused while the set is unchanged"
        );
    }
}

#[test]
fn modified_newton_reuses_the_factorisation_across_steps() {
    let mut pendulum = SpringPendulum::new();
    let mut state = DynamicState::at_rest(0.0, vec![1.001, 0.0, 0.0]);
    state.v = vec![0.0, 0.05, 0.0];
    let mut factorizations = 0;
    let mut iterations = 0;
    run(
        &mut pendulum,
        params(Scheme::NewmarkAverageAcceleration),
        &mut state,
        400,
        |_, r| {
            factorizations += r.factorizations;
            iterations += r.iterations;
        },
    );
    assert!(
        factorizations < 40,
        "{factorizations} factorisations in 400 steps"
    );
    let mut full = 0;
    let mut pendulum = SpringPendulum::new();
    let mut state = DynamicState::at_rest(0.0, vec![1.001, 0.0, 0.0]);
    state.v = vec![0.0, 0.05, 0.0];
    let p = DynamicsParams {
        newton: NewtonMode::Full,
        ..params(Scheme::NewmarkAverageAcceleration)
    };
    run(&mut pendulum, p, &mut state, 400, |_, r| {
        full += r.factorizations
    });
    assert!(full >= 400 && iterations > 0);
}

#[test]
fn bad_input_gives_named_errors() {
    let mut system = LinearSystem::oscillator(1.0, 1.0);
    let mut state = DynamicState::at_rest(0.0, vec![f64::NAN]);
    let err = Stepper::try_new(&mut system, DynamicsParams::default(), &mut state)
        .err()
        .unwrap();
    assert!(
        matches!(
            err,
            StepError::NonFiniteInput {
                field: "q",
                index: 0,
                ..
            }
        ),
        "{err}"
    );

    let mut state = DynamicState::at_rest(0.0, vec![1.0]);
    let mut stepper = Stepper::try_new(&mut system, DynamicsParams::default(), &mut state).unwrap();
    state.v[0] = f64::INFINITY;
    let before = state.clone();
    let err = stepper.step(&mut system, &mut state).unwrap_err();
    assert!(err.to_string().contains("non-finite v[0]"), "{err}");
    assert_eq!(
        format!("{before:?}"),
        format!("{state:?}"),
        "state unchanged after an error"
    );

    let bad = DynamicsParams {
        dt: -1.0,
        ..DynamicsParams::default()
    };
    let err = Stepper::try_new(&mut system, bad, &mut DynamicState::at_rest(0.0, vec![1.0]))
        .err()
        .unwrap();
    assert!(err.to_string().contains("dt"), "{err}");
    let bad = DynamicsParams {
        scheme: Scheme::GeneralizedAlpha { rho_infinity: 1.5 },
        ..DynamicsParams::default()
    };
    assert!(
        Stepper::try_new(&mut system, bad, &mut DynamicState::at_rest(0.0, vec![1.0])).is_err()
    );

    let mut negative = LinearSystem::oscillator(-1.0, 1.0);
    let err = Stepper::try_new(
        &mut negative,
        DynamicsParams::default(),
        &mut DynamicState::at_rest(0.0, vec![1.0]),
    )
    .err()
    .unwrap();
    assert!(
        matches!(err, StepError::NotPositiveDefinite { matrix: "mass", .. }),
        "{err}"
    );

    let err = Stepper::try_new(
        &mut system,
        DynamicsParams::default(),
        &mut DynamicState::at_rest(0.0, vec![1.0, 2.0]),
    )
    .err()
    .unwrap();
    assert!(matches!(err, StepError::Size(_)), "{err}");
}

/// A system whose force turns NaN (as a NaN input would make it).
struct NanAfter {
    inner: LinearSystem,
    t_nan: f64,
}

impl DynamicSystem for NanAfter {
    fn dof_count(&self) -> usize {
        1
    }
    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.inner.pattern()
    }
    fn mass_values(&self, values: &mut [f64]) {
        self.inner.mass_values(values);
    }
    fn force(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        force: &mut [f64],
        tangent: Option<&mut [f64]>,
    ) {
        self.inner.force(t, q, v, force, tangent);
        if t > self.t_nan {
            force[0] = f64::NAN;
        }
    }
}

#[test]
fn nan_force_is_reported_and_the_state_kept() {
    let mut system = NanAfter {
        inner: LinearSystem::oscillator(1.0, 1.0),
        t_nan: 0.0015,
    };
    let mut state = DynamicState::at_rest(0.0, vec![1.0]);
    let mut stepper = Stepper::try_new(&mut system, DynamicsParams::default(), &mut state).unwrap();
    for _ in 0..3 {
        stepper.step(&mut system, &mut state).unwrap();
    }
    let t = state.t;
    let err = stepper.step(&mut system, &mut state).unwrap_err();
    assert!(
        matches!(err, StepError::NonFiniteForce { index: 0, .. }),
        "{err}"
    );
    assert_eq!(state.t, t);
}

#[test]
fn rollback_is_bit_exact_per_step_and_within_tolerance_with_reuse() {
    for mode in [NewtonMode::ModifiedPerStep, NewtonMode::Modified] {
        let mut pendulum = SpringPendulum::new();
        let mut state = DynamicState::at_rest(0.0, vec![1.05, 0.0, 0.0]);
        state.v = vec![0.0, 3.0, 0.5];
        let p = DynamicsParams {
            newton: mode,
            ..DynamicsParams::default()
        };
        let mut stepper = Stepper::try_new(&mut pendulum, p, &mut state).unwrap();
        for _ in 0..50 {
            stepper.step(&mut pendulum, &mut state).unwrap();
        }
        let saved = state.clone();
        for _ in 0..50 {
            stepper.step(&mut pendulum, &mut state).unwrap();
        }
        let first = state.clone();
        state = saved;
        stepper.invalidate_factorization();
        for _ in 0..50 {
            stepper.step(&mut pendulum, &mut state).unwrap();
        }
        let difference = first
            .q
            .iter()
            .zip(&state.q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if mode == NewtonMode::ModifiedPerStep {
            assert_eq!(format!("{first:?}"), format!("{state:?}"), "replay differs");
        } else {
            // Newton tolerance 1e-4 N on a 4e3 N/m bar: ~1e-8 m per step at most.
            assert!(difference < 1e-6, "replay differs by {difference} m");
        }
    }
}
