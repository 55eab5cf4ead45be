//! Masters on a split harmonic oscillator with a known exact solution:
//! a mass slave (input force, outputs position and velocity; like a pantograph) and a spring
//! slave (inputs position and velocity, output force F0 + k·x; like the catenary's contact).
//! Monolithic: m x'' = −k x, x(0) = x0, v(0) = 0 → x(t) = x0 cos(ωt).

use super::settings::{Hold, Iteration};
use crate::coupling::slave::Slave;
use crate::coupling::system::{Connection, CoupledSystem, Port, Quantity};
use crate::fmi::FmuError;

use super::{Master, MasterError, initialize, run_steps};

const F0: f64 = 150.0;
const X0: f64 = 0.01;

#[derive(Clone, Default)]
struct MassState {
    x: f64,
    v: f64,
    force: f64,
}

/// vr 0: force input; vr 1: x, vr 2: v outputs. Exact motion under a force held over the step.
struct Mass {
    mass: f64,
    state: MassState,
    saved: MassState,
    fail_at_step: Option<usize>,
    nan_at_step: Option<usize>,
    steps: usize,
}

impl Mass {
    fn new(mass: f64) -> Self {
        Self {
            mass,
            state: MassState {
                x: X0,
                v: 0.0,
                force: F0,
            },
            saved: MassState::default(),
            fail_at_step: None,
            nan_at_step: None,
            steps: 0,
        }
    }
}

impl Slave for Mass {
    fn name(&self) -> &str {
        "mass"
    }
    fn get(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        for (r, v) in references.iter().zip(values.iter_mut()) {
            *v = match r {
                1 => self.state.x,
                2 => self.state.v,
                _ => panic!("mass has no output {r}"),
            };
            if self.nan_at_step == Some(self.steps) && *r == 2 {
                *v = f64::NAN;
            }
        }
        Ok(())
    }
    fn set(&mut self, references: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(references, [0]);
        self.state.force = values[0];
        Ok(())
    }
    fn step(&mut self, _time: f64, h: f64) -> Result<(), FmuError> {
        self.steps += 1;
        if self.fail_at_step == Some(self.steps) {
            return Err(FmuError::Status {
                fmu: "mass".into(),
                function: "fmi3DoStep",
                status: "Error",
                log: String::new(),
            });
        }
        let a = (F0 - self.state.force) / self.mass;
        self.state.x += self.state.v * h + 0.5 * a * h * h;
        self.state.v += a * h;
        Ok(())
    }
    fn save(&mut self) -> Result<(), FmuError> {
        self.saved = self.state.clone();
        Ok(())
    }
    fn restore(&mut self) -> Result<(), FmuError> {
        self.state = self.saved.clone();
        Ok(())
    }
}

/// vr 0: x, vr 1: v inputs; vr 2: force output F0 + k·(x + v·h) at the end of the step.
struct Spring {
    stiffness: f64,
    x: f64,
    v: f64,
    force: f64,
    saved: f64,
}

impl Slave for Spring {
    fn name(&self) -> &str {
        "spring"
    }
    fn get(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(references, [2]);
        values[0] = self.force;
        Ok(())
    }
    fn set(&mut self, references: &[u32], values: &[f64]) -> Result<(), FmuError> {
        for (r, v) in references.iter().zip(values) {
            match r {
                0 => self.x = *v,
                1 => self.v = *v,
                _ => panic!("spring has no input {r}"),
            }
        }
        // in initialisation the force follows the position at once
        self.force = F0 + self.stiffness * self.x;
        Ok(())
    }
    fn step(&mut self, _time: f64, h: f64) -> Result<(), FmuError> {
        self.force = F0 + self.stiffness * (self.x + self.v * h);
        Ok(())
    }
    fn save(&mut self) -> Result<(), FmuError> {
        self.saved = self.force;
        Ok(())
    }
    fn restore(&mut self) -> Result<(), FmuError> {
        self.force = self.saved;
        Ok(())
    }
}

enum TestSlave {
    Mass(Mass),
    Spring(Spring),
}

impl Slave for TestSlave {
    fn name(&self) -> &str {
        match self {
            TestSlave::Mass(m) => m.name(),
            TestSlave::Spring(s) => s.name(),
        }
    }
    fn get(&mut self, r: &[u32], v: &mut [f64]) -> Result<(), FmuError> {
        match self {
            TestSlave::Mass(m) => m.get(r, v),
            TestSlave::Spring(s) => s.get(r, v),
        }
    }
    fn set(&mut self, r: &[u32], v: &[f64]) -> Result<(), FmuError> {
        match self {
            TestSlave::Mass(m) => m.set(r, v),
            TestSlave::Spring(s) => s.set(r, v),
        }
    }
    fn step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        match self {
            TestSlave::Mass(m) => m.step(t, h),
            TestSlave::Spring(s) => s.step(t, h),
        }
    }
    fn save(&mut self) -> Result<(), FmuError> {
        match self {
            TestSlave::Mass(m) => m.save(),
            TestSlave::Spring(s) => s.save(),
        }
    }
    fn restore(&mut self) -> Result<(), FmuError> {
        match self {
            TestSlave::Mass(m) => m.restore(),
            TestSlave::Spring(s) => s.restore(),
        }
    }
}

fn port(slave: usize, reference: u32, name: &str) -> Port {
    Port {
        slave,
        reference,
        name: name.to_string(),
    }
}

/// Slave 0 = spring (the "catenary"), slave 1 = mass (the "pantograph").
fn system(mass: Mass, stiffness: f64) -> CoupledSystem<TestSlave> {
    let spring = Spring {
        stiffness,
        x: 0.0,
        v: 0.0,
        force: F0,
        saved: 0.0,
    };
    let connections = vec![
        Connection {
            from: port(0, 2, "spring.force"),
            to: port(1, 0, "mass.force"),
            quantity: Quantity::Force,
        },
        Connection {
            from: port(1, 1, "mass.x"),
            to: port(0, 0, "spring.x"),
            quantity: Quantity::Position,
        },
        Connection {
            from: port(1, 2, "mass.v"),
            to: port(0, 1, "spring.v"),
            quantity: Quantity::Velocity { position: 1 },
        },
    ];
    CoupledSystem::new(
        vec![TestSlave::Spring(spring), TestSlave::Mass(mass)],
        connections,
        vec![port(1, 1, "mass.x")],
    )
}

const MASS: f64 = 10.0;
const STIFFNESS: f64 = 1000.0; // ω = 10 rad/s

fn gauss_seidel(hold: Hold) -> Master {
    Master::GaussSeidel {
        order: vec![0, 1],
        hold,
    }
}

fn masters() -> [(&'static str, Master); 5] {
    [
        ("jacobi sample", Master::Jacobi { hold: Hold::Sample }),
        ("gauss-seidel sample", gauss_seidel(Hold::Sample)),
        (
            "jacobi extrapolated",
            Master::Jacobi {
                hold: Hold::Extrapolated,
            },
        ),
        (
            "gauss-seidel extrapolated",
            gauss_seidel(Hold::Extrapolated),
        ),
        ("iterative", Master::Iterative(tight_iteration())),
    ]
}

/// Tolerances far below the coupling error of this small oscillator (10 N force amplitude),
/// so that the convergence order, not the stopping rule, shows.
fn tight_iteration() -> Iteration {
    Iteration {
        relative_tolerance: 1e-12,
        force_tolerance_n: 1e-9,
        position_tolerance_m: 1e-12,
        velocity_tolerance_m_s: 1e-10,
        max_iterations: 30,
    }
}

/// Largest |x − x0 cos ωt| over 1 s at step h, and the times seen.
fn run(master: &Master, h: f64) -> (f64, Vec<f64>, usize) {
    let mut sys = system(Mass::new(MASS), STIFFNESS);
    initialize(&mut sys, &[0, 1], 0.0).unwrap();
    let omega = (STIFFNESS / MASS).sqrt();
    let steps = (1.0 / h).round() as usize;
    let mut worst: f64 = 0.0;
    let mut times = Vec::new();
    let mut passes = 0;
    run_steps(master, &mut sys, 0.0, h, steps, |s, _, t, report| {
        worst = worst.max((s.probe_value(0) - X0 * (omega * t).cos()).abs());
        times.push(t);
        passes = passes.max(report.passes);
        true
    })
    .unwrap();
    (worst, times, passes)
}

#[test]
fn every_master_converges_to_the_exact_solution_with_its_order() {
    for (name, master) in masters() {
        let (coarse, _, _) = run(&master, 2e-3);
        let (fine, _, passes) = run(&master, 1e-3);
        let ratio = coarse / fine;
        eprintln!("{name}: error {fine:e} at 1 ms, ratio {ratio}, passes {passes}");
        // Explicit coupling with sample holds is first order; the iterative hold rules, and
        // the extrapolating holds that predict them, are second order.
        let (expected_ratio, accuracy) = if name.ends_with("sample") {
            (2.0, 6e-2)
        } else {
            (4.0, 2e-3)
        };
        assert!(
            (ratio - expected_ratio).abs() < 0.4,
            "{name}: error ratio {ratio} (errors {coarse:e}, {fine:e})"
        );
        assert!(fine < accuracy * X0, "{name}: error {fine:e} at h = 1 ms");
        if name == "iterative" {
            assert!((2..=8).contains(&passes), "iterative passes {passes}");
        }
    }
}

#[test]
fn gauss_seidel_is_more_accurate_than_jacobi_here() {
    let (jacobi, _, _) = run(&Master::Jacobi { hold: Hold::Sample }, 1e-3);
    let (gauss_seidel, _, _) = run(&gauss_seidel(Hold::Sample), 1e-3);
    let (iterative, _, _) = run(&Master::Iterative(Iteration::default()), 1e-3);
    assert!(gauss_seidel < jacobi, "{gauss_seidel:e} vs {jacobi:e}");
    assert!(
        iterative < 0.1 * gauss_seidel,
        "{iterative:e} vs {gauss_seidel:e}"
    );
}

#[test]
fn communication_points_are_t0_plus_n_h_without_drift() {
    let h = 1e-4;
    let mut sys = system(Mass::new(MASS), STIFFNESS);
    initialize(&mut sys, &[0, 1], 0.3).unwrap();
    let mut times = Vec::new();
    let jacobi = Master::Jacobi {
        hold: Hold::Extrapolated,
    };
    run_steps(&jacobi, &mut sys, 0.3, h, 10_000, |_, n, t, _| {
        times.push((n, t));
        true
    })
    .unwrap();
    for &(n, t) in &times {
        assert_eq!(t, 0.3 + n as f64 * h);
    }
    let accumulated = (0..10_000).fold(0.3, |t, _| t + h);
    assert_eq!(times.last().unwrap().1, 1.3);
    assert_ne!(accumulated, 1.3, "summing h would have drifted");
}

#[test]
fn iterative_master_reports_divergence_with_the_connection() {
    // ω h = 10: the fixed point iteration cannot converge.
    let mut sys = system(Mass::new(1.0), 1e6);
    initialize(&mut sys, &[0, 1], 0.0).unwrap();
    let master = Master::Iterative(Iteration::default());
    let err = master.step(&mut sys, 0.0, 1e-2).unwrap_err();
    assert!(
        matches!(err, MasterError::NotConverged { iterations: 30, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("did not converge"), "{err}");
}

#[test]
fn a_failing_slave_stops_the_run_with_time_and_name() {
    for (name, master) in masters() {
        let mut mass = Mass::new(MASS);
        mass.fail_at_step = Some(5);
        let mut sys = system(mass, STIFFNESS);
        initialize(&mut sys, &[0, 1], 0.0).unwrap();
        let mut completed = 0;
        let err = run_steps(&master, &mut sys, 0.0, 1e-3, 100, |_, n, _, _| {
            completed = n;
            true
        })
        .unwrap_err();
        let text = err.to_string();
        assert!(
            text.contains("FMU mass: fmi3DoStep returned Error"),
            "{name}: {text}"
        );
        assert!(completed < 5, "{name}: {completed} steps reported");
    }
}

#[test]
fn nan_output_is_caught_with_variable_and_time() {
    let mut mass = Mass::new(MASS);
    mass.nan_at_step = Some(3);
    let mut sys = system(mass, STIFFNESS);
    initialize(&mut sys, &[0, 1], 0.0).unwrap();
    let err = run_steps(
        &gauss_seidel(Hold::Extrapolated),
        &mut sys,
        0.0,
        1e-3,
        10,
        |_, _, _, _| true,
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "at t = 0.002 s: FMU mass: output 'mass.v' is NaN at t = 0.003 s"
    );
}
