//! Two constant forces moving on one tensioned wire, against the closed-form modal solution
//! of the linear taut beam-string, and the three properties the trailing pantograph relies
//! on: superposition, causality (the trailing load's response is the single load's until the
//! leading load's disturbance arrives) and the work–energy balance.
//!
//! Wire: 120 m, pinned ends (positions fixed, slopes free), ρA = 1.35 kg/m, EI = 195 N m²,
//! EA = 1.44e7 N, T = 20 kN, 0.5 m elements, no gravity, no damping, Newmark average
//! acceleration at 0.5 ms — the oracle wire of `examples/lines/single-wire.toml`, twice as long.
//! Loads: 100 N upward at 320 km/h, the leading one switched on at rest at x = 60 m at t = 0
//! (a step load: a strong transient), the trailing one entering at the pinned end x = 0.
//!
//! Reference: $\rho A w_{tt} + EI w_{xxxx} - T w_{xx} = \sum_j F_j \delta(x - x_j - v t)$,
//! $w = \sum_n q_n(t) \sin k_n x$, $k_n = n\pi/L$, $\omega_n^2 = (T k_n^2 + EI k_n^4)/\rho A$,
//! and for a load from rest at $x_j$, with $A = 2F/(\rho A L)$, $\Omega = k_n v$,
//! $\varphi = k_n x_j$:
//! $q_n = \frac{A}{\omega_n^2 - \Omega^2}\left[\sin(\Omega t + \varphi) - \sin\varphi\cos\omega_n t -
//! \frac{\Omega}{\omega_n}\cos\varphi \sin\omega_n t\right]$ (zero displacement and velocity at
//! t = 0).

use catenary::assembly::{Assembly, LoadCase};
use catenary::dynamics::{DynamicState, DynamicsParams, MovingLoad, Stepper, StructureSystem};
use catenary::line::parse_line;
use catenary::mesh::mesh_line;
use nalgebra::Vector3;

const LENGTH: f64 = 120.0;
const RHO_A: f64 = 1.35;
const EI: f64 = 195.0;
const TENSION: f64 = 20_000.0;
const FORCE: f64 = 100.0;
const SPEED: f64 = 320.0 / 3.6;
const LEADING_X0: f64 = 60.0;
const TRAILING_X0: f64 = 0.0;
/// Modes of the reference sum (k up to 26 1/m; the 0.5 m mesh resolves k ≲ 6 1/m).
const MODES: usize = 1000;

const LINE: &str = r#"
name = "two-load oracle wire: 120 m, 20 kN, pinned ends"
gravity = 9.81
contact_wire_height = 0.0
form_finding = false
[wires.contact]
mass_per_length = 1.35
axial_stiffness = 1.44e7
bending_stiffness = 195.0
tension = 20000.0
element_length = 0.5
[span_types.oracle]
length = 120.0
[[spans]]
type = "oracle"
[[sections]]
name = "wire"
first_support = 0
last_support = 1
contact_wire = "contact"
start_anchor = "fixed"
end_anchor = "fixed"
"#;

/// Closed-form vertical displacement at `x` and time `t` of the linear beam-string under
/// constant forces started at rest at the given x (m) (all still on the wire at `t`).
fn reference_displacement(x: f64, t: f64, starts: &[f64]) -> f64 {
    let mut w = 0.0;
    for n in 1..=MODES {
        let k = n as f64 * std::f64::consts::PI / LENGTH;
        let omega = ((TENSION * k * k + EI * k.powi(4)) / RHO_A).sqrt();
        let big_omega = k * SPEED;
        let a = 2.0 * FORCE / (RHO_A * LENGTH);
        let q: f64 = starts
            .iter()
            .map(|&x0| {
                let phi = k * x0;
                a / (omega * omega - big_omega * big_omega)
                    * ((big_omega * t + phi).sin()
                        - phi.sin() * (omega * t).cos()
                        - big_omega / omega * phi.cos() * (omega * t).sin())
            })
            .sum();
        w += q * (k * x).sin();
    }
    w
}

/// A record every `stride` steps: time, displacement under the leading and the trailing
/// load's position, at the quarter points, and the energy balance.
struct Record {
    t: Vec<f64>,
    /// Vertical displacement (m) at [leading x, trailing x, 30 m, 90 m].
    w: Vec<[f64; 4]>,
    /// Kinetic + strain energy minus the work of the moving loads (J).
    energy_minus_work: Vec<f64>,
    /// Largest kinetic + strain energy of the run (J).
    largest_energy: f64,
}

fn simulate(loads: &[f64], steps: usize, stride: usize) -> Record {
    let line = parse_line(LINE, "two-load oracle wire").unwrap();
    let assembly = Assembly::try_new(mesh_line(&line).unwrap()).unwrap();
    let configuration = assembly.mesh.reference.clone();
    let no_gravity = LoadCase {
        gravity_factor: 0.0,
    };
    let mut system = StructureSystem::try_new(&assembly, no_gravity, &configuration).unwrap();
    let moving: Vec<MovingLoad> = loads
        .iter()
        .map(|&x0| MovingLoad {
            x0,
            speed: SPEED,
            force: Vector3::new(0.0, 0.0, FORCE),
        })
        .collect();
    system.set_moving_loads(&moving);
    let params = DynamicsParams::default(); // Newmark average acceleration, 0.5 ms, undamped
    let mut state = DynamicState::at_rest(0.0, system.unknowns_of(&configuration));
    let mut stepper = Stepper::try_new(&mut system, params, &mut state).unwrap();
    let e0 = system.total_energy(&state);
    let rest = state.q.clone();
    let probe = |system: &mut StructureSystem<'_>, state: &DynamicState, x: f64| {
        let point = system.contact_wire_point(x).unwrap();
        let du: Vec<f64> = state.q.iter().zip(&rest).map(|(q, r)| q - r).collect();
        (
            system.assembly().vertical_displacement(point, &du),
            system.assembly().vertical_displacement(point, &state.v),
        )
    };
    // Power of a load: F times the vertical velocity of the wire under it; trapezoidal in time.
    let power = |system: &mut StructureSystem<'_>, state: &DynamicState| -> f64 {
        loads
            .iter()
            .map(|&x0| FORCE * probe(system, state, x0 + SPEED * state.t).1)
            .sum()
    };
    let mut record = Record {
        t: Vec::new(),
        w: Vec::new(),
        energy_minus_work: Vec::new(),
        largest_energy: 0.0,
    };
    let mut work = 0.0;
    let mut p_old = power(&mut system, &state);
    for n in 1..=steps {
        stepper.step(&mut system, &mut state).unwrap();
        let p_new = power(&mut system, &state);
        work += 0.5 * params.dt * (p_old + p_new);
        p_old = p_new;
        let energy = system.total_energy(&state) - e0;
        record.largest_energy = record.largest_energy.max(energy.abs());
        if n % stride == 0 {
            let t = state.t;
            let xs = [LEADING_X0 + SPEED * t, TRAILING_X0 + SPEED * t, 30.0, 90.0];
            record.t.push(t);
            record.w.push(xs.map(|x| probe(&mut system, &state, x).0));
            record.energy_minus_work.push(energy - work);
        }
    }
    record
}

/// Time the leading load's start disturbance, travelling back at the transverse wave speed
/// $c = \sqrt{T/\rho A}$, meets the trailing load (s).
fn transverse_arrival() -> f64 {
    let c = (TENSION / RHO_A).sqrt();
    (LEADING_X0 - TRAILING_X0) / (c + SPEED)
}

#[test]
fn two_moving_loads_on_a_taut_wire_match_the_modal_solution_superpose_and_respect_causality() {
    // 0.6 s: the leading load reaches 113 m; 1200 steps, a record every 10 (0.005 s).
    let (steps, stride) = (1200, 10);
    let pair = simulate(&[LEADING_X0, TRAILING_X0], steps, stride);
    let leading = simulate(&[LEADING_X0], steps, stride);
    let trailing = simulate(&[TRAILING_X0], steps, stride);
    let peak = pair.w.iter().flatten().fold(0.0_f64, |m, w| m.max(w.abs()));
    let arrival = transverse_arrival();
    // Tolerances: tests/reference/oracles.toml [two_moving_loads].
    let tolerance = &contactline_reference::oracles().two_moving_loads;
    eprintln!(
        "peak displacement {:.2} mm, transverse arrival {arrival:.4} s",
        peak * 1e3
    );

    // 1. The pair against the closed form, at all four probes.
    let mut worst_reference: f64 = 0.0;
    for (t, w) in pair.t.iter().zip(&pair.w) {
        let xs = [LEADING_X0 + SPEED * t, TRAILING_X0 + SPEED * t, 30.0, 90.0];
        for (x, w) in xs.iter().zip(w) {
            let reference = reference_displacement(*x, *t, &[LEADING_X0, TRAILING_X0]);
            worst_reference = worst_reference.max((w - reference).abs());
        }
    }
    eprintln!(
        "model vs modal solution: worst {:.3} mm ({:.2} % of the peak)",
        worst_reference * 1e3,
        100.0 * worst_reference / peak
    );
    assert!(
        worst_reference < tolerance.modal_solution * peak,
        "{worst_reference} m vs the modal solution"
    );

    // 2. Superposition: the pair minus the two single runs, everywhere and always (the
    //    geometric nonlinearity: the fixed-end wire stretches under ~0.25 m of deflection).
    let mut worst_superposition: f64 = 0.0;
    for k in 0..pair.t.len() {
        for p in 0..4 {
            // The single runs' probes at the same x: the pair's probe p sits where the single
            // run's probe p sits (same start positions, same speed).
            let sum = leading.w[k][p] + trailing.w[k][p];
            worst_superposition = worst_superposition.max((pair.w[k][p] - sum).abs());
        }
    }
    eprintln!(
        "superposition: worst {:.4} mm ({:.3} % of the peak)",
        worst_superposition * 1e3,
        100.0 * worst_superposition / peak
    );
    assert!(
        worst_superposition < tolerance.superposition * peak,
        "{worst_superposition} m"
    );

    // 3. Causality: under the trailing load, the pair equals the trailing load alone until the
    //    leading load's disturbance arrives. The beam's bending stiffness makes short waves
    //    faster than c, so the closed form has a precursor; the model's difference is bounded
    //    by it, plus a margin for the mesh, the step and the nonlinearity (the leading load
    //    stretches the fixed-end wire, which reaches the trailing one at the axial speed).
    let mut worst_early: f64 = 0.0;
    let mut worst_precursor: f64 = 0.0;
    for k in (0..pair.t.len()).filter(|&k| pair.t[k] < arrival) {
        let t = pair.t[k];
        let difference = (pair.w[k][1] - trailing.w[k][1]).abs();
        let precursor = reference_displacement(TRAILING_X0 + SPEED * t, t, &[LEADING_X0]).abs();
        worst_early = worst_early.max(difference);
        worst_precursor = worst_precursor.max(precursor);
    }
    let mut after: f64 = 0.0;
    for k in (0..pair.t.len()).filter(|&k| pair.t[k] >= arrival) {
        after = after.max((pair.w[k][1] - trailing.w[k][1]).abs());
    }
    eprintln!(
        "under the trailing load, pair - alone: before the arrival {:.4} mm (closed-form precursor {:.4} mm), after {:.2} mm",
        worst_early * 1e3,
        worst_precursor * 1e3,
        after * 1e3
    );
    assert!(
        worst_early <= worst_precursor + tolerance.causality * peak,
        "{worst_early} m before the arrival"
    );
    // The oracle can fail: after the arrival the leading load's wave is there.
    assert!(
        after > tolerance.after_arrival * peak,
        "{after} m after the arrival"
    );

    // 4. Work–energy: kinetic + strain energy equals the work of the loads (undamped).
    let worst_energy = pair
        .energy_minus_work
        .iter()
        .fold(0.0_f64, |m, e| m.max(e.abs()));
    eprintln!(
        "energy - work: worst {worst_energy:.4e} J of {:.3} J",
        pair.largest_energy
    );
    assert!(
        worst_energy < tolerance.energy * pair.largest_energy,
        "{worst_energy} J"
    );
}
