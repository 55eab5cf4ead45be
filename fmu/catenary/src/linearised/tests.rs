//! The linearised stepper against independent evaluations: columns of $J^{-1}$ against the
//! full solve, and every step's equation of motion of the linearised model (with the
//! contacts and the slack droppers it found) evaluated with the matrices themselves.

use super::columns::{TRUNCATION, compute};
use super::*;
use crate::dynamics::DynamicSystem;
use crate::line::resolve_line;
use crate::simulation::{
    CatenaryModel, CatenarySimulation, HeadInput, PantographPlacement, SimulationConfig,
};

fn short_line_simulation(model: CatenaryModel) -> CatenarySimulation {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/lines/short-3span.toml"
    );
    let line = resolve_line(path).unwrap();
    let x0 = 50.0;
    let mut config = SimulationConfig::new(
        line,
        300.0 / 3.6,
        vec![PantographPlacement {
            x0,
            static_force: 170.0,
        }],
    );
    config.model = model;
    CatenarySimulation::try_new(&config).unwrap()
}

fn multiply(
    pattern: faer::sparse::SymbolicSparseColMatRef<'_, usize>,
    values: &[f64],
    x: &[f64],
) -> Vec<f64> {
    let mut y = vec![0.0; x.len()];
    let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
    for (j, xj) in x.iter().enumerate() {
        for k in col_ptr[j]..col_ptr[j + 1] {
            y[row_idx[k]] += values[k] * xj;
        }
    }
    y
}

#[test]
fn truncated_columns_of_the_inverse_are_short_and_equal_the_full_solve() {
    let mut sim = short_line_simulation(CatenaryModel::Linearised);
    let (system, stepper, _) = sim.linearised_parts();
    let stepper = stepper.expect("linearised");
    let n = stepper.q0.len();
    let mesh = &system.structure().assembly().mesh;
    // The contact-wire z of a node in the middle span and a dropper's messenger end.
    let probes: Vec<usize> = [
        mesh.nodes
            [mesh.beams[mesh.wires[0].elements[mesh.wires[0].elements.len() / 2].0].nodes[0].0]
            .position[2],
        mesh.nodes[mesh.droppers[mesh.droppers.len() / 2].nodes[1].0].position[2],
    ]
    .iter()
    .filter_map(|&c| mesh.dof(c).map(|d| d.0))
    .collect();
    assert_eq!(probes.len(), 2);
    for dof in probes {
        let column = compute(dof, &mut stepper.llt, &stepper.position);
        let mut full = vec![0.0; n];
        full[dof] = 1.0;
        stepper.llt.solve_in_place(&mut full);
        let largest = full.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let worst = (0..n)
            .map(|i| (column.at(stepper.position[i]) - full[i]).abs())
            .fold(0.0f64, f64::max);
        // Dropped entries are below TRUNCATION of the largest; kept ones are the solve's.
        assert!(
            worst <= TRUNCATION * largest,
            "column {dof}: {worst:e} vs {largest:e}"
        );
        // Local: the kept segment does not grow with the line (the claim that makes the
        // corrections cheap). Measured 1 597 of the 4 268 unknowns of this 3-span line, about
        // ±30 m: J⁻¹ decays by ~e per metre through the axial coupling (√(EA/(a₀ρA)) ≈ 1 m),
        // not within a few centimetres as the transverse decay √(T/(a₀ρA)) alone would say.
        assert!(
            column.values.len() < 2000,
            "column {dof} keeps {} of {n} entries",
            column.values.len()
        );
    }
}

#[test]
fn every_step_satisfies_the_linearised_equation_of_motion_with_its_contact_and_slack_droppers() {
    let mut sim = short_line_simulation(CatenaryModel::Linearised);
    // Matrices of the linearised model, evaluated independently of the stepper.
    let (system, stepper, state) = sim.linearised_parts();
    let stepper = stepper.expect("linearised");
    let n = state.q.len();
    let pattern = crate::dynamics::checked_pattern(system.pattern(), n).unwrap();
    let nnz = pattern.row_idx().len();
    let mut mass = vec![0.0; nnz];
    system.mass_values(&mut mass);
    let (mut r0, mut k0) = (vec![0.0; n], vec![0.0; nnz]);
    let q0 = state.q.clone();
    system
        .structure_mut()
        .force(0.0, &q0, &vec![0.0; n], &mut r0, Some(&mut k0));
    let (mut f_full, mut k0c) = (vec![0.0; n], vec![0.0; nnz]);
    system.force(0.0, &q0, &vec![0.0; n], &mut f_full, Some(&mut k0c));
    let rayleigh = stepper.params.rayleigh;
    let damping: Vec<f64> = mass
        .iter()
        .zip(&k0c)
        .map(|(m, k)| rayleigh.alpha * m + rayleigh.beta * k)
        .collect();
    let stiffness = system.stiffness();
    let mut slack_seen = 0;
    // The head pushed 4 cm above its static height: contact forces of ~2 kN lift the wire
    // far enough for droppers near the contact to go slack.
    for step in 0..120 {
        sim.set_head_inputs(
            sim.time(),
            &[HeadInput {
                position: 0.04,
                velocity: 0.0,
            }],
        )
        .unwrap();
        sim.step_once().unwrap();
        let (system, stepper, state) = sim.linearised_parts();
        let stepper = stepper.expect("linearised");
        let t = state.t;
        let dq: Vec<f64> = state.q.iter().zip(&q0).map(|(q, q0)| q - q0).collect();
        let ma = multiply(pattern.as_ref(), &mass, &state.a);
        let cv = multiply(pattern.as_ref(), &damping, &state.v);
        let kdq = multiply(pattern.as_ref(), &k0, &dq);
        let mut residual: Vec<f64> = (0..n).map(|i| ma[i] + cv[i] + r0[i] + kdq[i]).collect();
        // Contact outputs at the end of the step, from the wire position itself.
        system.evaluate_contacts(t, &state.q);
        let mesh = &system.structure().assembly().mesh;
        for spring in &mesh.springs {
            if let Some(d) = mesh.dof(spring.coordinate) {
                residual[d.0] += spring.damping * state.v[d.0];
            }
        }
        let structure = system.structure();
        for (c, out) in system.collectors().iter().zip(system.outputs()) {
            let point = structure.contact_wire_point_at(c.x(t), &state.q).unwrap();
            let beam = &mesh.beams[point.element.0];
            let s = shape::point_force(point.xi, beam.l0, &Vector3::z());
            let z = structure.position_at(point, &state.q).z;
            let force = (stiffness * (c.static_height + c.law.free_position(t) - z)).max(0.0);
            assert!((force - out.force).abs() <= 1e-9 * force.max(1.0));
            for (id, sk) in mesh.ancf_coordinates(beam.nodes).iter().zip(s.iter()) {
                if let Some(d) = mesh.dof(*id) {
                    residual[d.0] -= sk * force;
                }
            }
        }
        // Droppers whose bit differs from the static state, judged at the end of the step.
        for (d, (element, kernel)) in stepper.droppers.iter().zip(
            mesh.droppers
                .iter()
                .zip(structure.assembly().dropper_kernels()),
        ) {
            let ids = mesh.ancf_coordinates(element.nodes);
            let e = SVector::<f64, 12>::from_fn(|i, _| structure.coordinate_at(ids[i], &state.q));
            if kernel.is_taut(&e) == d.taut0 {
                continue;
            }
            slack_seen += 1;
            // The other branch, exact, minus the linearised reference branch (the kernel
            // itself, not the stepper's copy).
            let (other, _) = if d.taut0 {
                kernel.slack_force_and_tangent(&e)
            } else {
                kernel.taut_force_and_tangent(&e)
            };
            let e0 = SVector::<f64, 12>::from_fn(|i, _| structure.coordinate_at(ids[i], &q0));
            let (reference, k_reference) = if d.taut0 {
                kernel.taut_force_and_tangent(&e0)
            } else {
                kernel.slack_force_and_tangent(&e0)
            };
            let change = other - reference - k_reference * (e - e0);
            for (j, dof) in d.dofs.iter().enumerate() {
                if let Some(dof) = dof {
                    residual[*dof] += change[j];
                }
            }
        }
        let scale = ma
            .iter()
            .chain(&kdq)
            .chain(&r0)
            .fold(0.0f64, |m, x| m.max(x.abs()));
        let worst = residual.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        // Round-off: the step's right-hand side cancels terms of ~|K₀ p| ≈ |J p|/j_k,
        // about 1e4 times the forces here (measured 1.6e-9 of the scale).
        assert!(
            worst <= 1e-8 * scale,
            "step {step}: residual {worst:e} N against a force scale {scale:e} N"
        );
    }
    assert!(
        slack_seen > 0,
        "no dropper went slack: the test does not test them"
    );
}

/// A state saved after 40 steps and restored continues bit for bit, in the same simulation
/// (the column cache warm) and in a fresh one (cold).
fn assert_restores_bit_for_bit(model: CatenaryModel) {
    let mut sim = short_line_simulation(model);
    let head = [HeadInput {
        position: 0.03,
        velocity: 0.0,
    }];
    for _ in 0..40 {
        sim.step_extrapolated(&head).unwrap();
    }
    let saved = sim.save_state();
    let run = |sim: &mut CatenarySimulation| {
        (0..60)
            .map(|_| {
                sim.step_extrapolated(&head).unwrap();
                sim.contacts()[0].force.to_bits()
            })
            .collect::<Vec<_>>()
    };
    let first = run(&mut sim);
    sim.restore_state(&saved).unwrap();
    assert_eq!(run(&mut sim), first, "{}: warm cache", model.name());
    let mut cold = short_line_simulation(model);
    cold.restore_state(&saved).unwrap();
    assert_eq!(run(&mut cold), first, "{}: cold cache", model.name());
}

#[test]
fn restoring_a_state_continues_bit_for_bit_with_a_warm_or_a_cold_column_cache() {
    assert_restores_bit_for_bit(CatenaryModel::Linearised);
}

#[test]
fn the_split_model_converged_is_newton_and_two_passes_stay_within_two_percent() {
    // Newton converged tightly is the reference. The split model solves the same equations
    // with the linearised matrices and the nonlinear remainder iterated: converged, it must
    // be Newton to round-off; with its default two passes (the last accepted unevaluated) it
    // is an approximation, judged here where the nonlinearity is strongest: the head pressed
    // 4 cm up, contact forces from 2 kN down to 80 N, droppers going slack and taut.
    let run = |model, tolerance, passes, threshold| {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/lines/short-3span.toml"
        );
        let mut config = SimulationConfig::new(
            resolve_line(path).unwrap(),
            300.0 / 3.6,
            vec![PantographPlacement {
                x0: 50.0,
                static_force: 170.0,
            }],
        );
        config.model = model;
        config.dynamics.relative_tolerance = tolerance;
        config.dynamics.remainder_passes = passes;
        config.dynamics.remainder_threshold = threshold;
        let mut sim = CatenarySimulation::try_new(&config).unwrap();
        let head = [HeadInput {
            position: 0.04,
            velocity: 0.0,
        }];
        (0..160)
            .map(|_| {
                sim.step_extrapolated(&head).unwrap();
                sim.contacts()[0].force
            })
            .collect::<Vec<f64>>()
    };
    let whole = 0.0;
    let by_element = crate::dynamics::DEFAULT_REMAINDER_THRESHOLD;
    let reference = run(CatenaryModel::Nonlinear, 1e-9, 2, whole);
    let largest = reference.iter().fold(0.0f64, |m, f| m.max(f.abs()));
    let distance = |forces: &[f64]| {
        forces
            .iter()
            .zip(&reference)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
    };
    assert!(largest > 1000.0, "the head did not press: {largest} N");
    let converged = distance(&run(CatenaryModel::Split, 1e-9, 25, whole));
    // Measured 7.5e-6 N of 2 151 N: the remainder and the exact members are the whole model.
    assert!(
        converged <= 1e-7 * largest,
        "converged split against Newton: {converged:e} N of {largest} N"
    );
    // Summed over the elements that moved more than the default threshold, converged: the
    // elements left out are the whole difference, measured 1.4e-4 N (each contributes about
    // EA θ² ≈ 1e-3 N at most); bound 1e-6 of the largest force (2 mN).
    let converged_by_element = distance(&run(CatenaryModel::Split, 1e-9, 25, by_element));
    assert!(
        converged_by_element <= 1e-6 * largest,
        "converged split by element against Newton: {converged_by_element:e} N of {largest} N"
    );
    let two_passes = distance(&run(CatenaryModel::Split, 1e-3, 2, by_element));
    // Measured 24.4 N (1.1 %), at 130-320 N while droppers change state; the linearised
    // model is 26.7 N off here.
    assert!(
        two_passes <= 0.02 * largest,
        "two-pass split against Newton: {two_passes} N of {largest} N"
    );
}

#[test]
fn the_split_model_restores_a_state_bit_for_bit() {
    // The remainder the next step starts from is part of the saved state.
    assert_restores_bit_for_bit(CatenaryModel::Split);
}
