//! The sparse bordered step against the Schur-complement step it replaced: both solve the
//! same Newton system, so the form-found state must agree to round-off.

use super::*;
use crate::line::{builtin_line, parse_line};
use crate::mesh::mesh_line;
use faer::Mat;
use faer::linalg::solvers::Solve;

/// Form-finding by the Schur complement $G K^{-1} B$ (one dense solve per target): the
/// reference for the sparse step, quadratic in the line length, small lines only.
fn form_find_schur(asm: &mut Assembly, q: &mut [f64], options: FormFindOptions) -> usize {
    let n = asm.dof_count();
    let targets = asm.mesh.height_targets.clone();
    let np = targets.len();
    let rows: Vec<usize> = targets
        .iter()
        .map(|t| asm.mesh.dof(t.coordinate).unwrap().0)
        .collect();
    let mut factor = SparseFactor::try_new(asm.pattern().symbolic()).unwrap();
    let mut residual = vec![0.0; n];
    let mut values = vec![0.0; asm.value_count()];
    let mut columns = vec![0.0; n * (np + 1)];
    let mut sparse = Vec::new();
    for iteration in 0..=options.max_iterations {
        let external = asm.external_force(LoadCase::default());
        asm.residual_and_tangent_into(q, &external, &mut residual, &mut values);
        let r_max = residual.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
        let c_max = targets
            .iter()
            .map(|t| (q[t.coordinate.0] - t.z).abs())
            .fold(0.0, f64::max);
        if c_max < options.height_tolerance && r_max < options.residual_tolerance {
            return iteration;
        }
        assert!(
            iteration < options.max_iterations,
            "reference did not converge"
        );
        let k = asm.pattern().matrix(&values);
        let f = factor.factorize(&k).unwrap();
        columns.iter_mut().for_each(|c| *c = 0.0);
        columns[..n].copy_from_slice(&residual);
        for (j, t) in targets.iter().enumerate() {
            sensitivity(asm, q, t.unknown, &mut sparse);
            for &(r, v) in &sparse {
                columns[(j + 1) * n + r] += v;
            }
        }
        f.solve_in_place(&mut columns, n);
        let s = Mat::from_fn(np, np, |i, j| columns[(j + 1) * n + rows[i]]);
        let mut rhs = Mat::from_fn(np, 1, |i, _| {
            (q[targets[i].coordinate.0] - targets[i].z) - columns[rows[i]]
        });
        s.partial_piv_lu().solve_in_place(rhs.as_mut());
        let mut du: Vec<f64> = columns[..n].iter().map(|v| -v).collect();
        for j in 0..np {
            let col = &columns[(j + 1) * n..(j + 2) * n];
            du.iter_mut()
                .zip(col)
                .for_each(|(d, x)| *d -= x * rhs[(j, 0)]);
        }
        asm.add_to_unknowns(&du, q, 1.0);
        for (j, t) in targets.iter().enumerate() {
            let v = value_of(asm, q, t.unknown) + rhs[(j, 0)];
            set_value(asm, q, t.unknown, v).unwrap();
        }
    }
    unreachable!()
}

fn compare(name: &str, line: &crate::line::Line) {
    let mut sparse = Assembly::try_new(mesh_line(line).unwrap()).unwrap();
    let mut dense = sparse.clone();
    let mut q_sparse = sparse.mesh.reference.clone();
    let mut q_dense = q_sparse.clone();
    let report = form_find(&mut sparse, &mut q_sparse, FormFindOptions::default()).unwrap();
    let iterations = form_find_schur(&mut dense, &mut q_dense, FormFindOptions::default());
    assert_eq!(report.iterations, iterations, "{name}: iterations");
    let dq = q_sparse
        .iter()
        .zip(&q_dense)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    // Coordinates up to ~600 m: round-off ~1e-13 relative, amplified by the conditioning.
    assert!(dq < 1e-9, "{name}: coordinates differ by {dq} m");
    for (a, b) in sparse.mesh.droppers.iter().zip(&dense.mesh.droppers) {
        assert!((a.l0 - b.l0).abs() < 1e-10, "{name}: dropper {:?}", a.label);
    }
    for (a, b) in sparse.mesh.springs.iter().zip(&dense.mesh.springs) {
        assert!((a.rest - b.rest).abs() < 1e-10, "{name}: spring rest");
    }
    eprintln!("{name}: {iterations} iterations, largest coordinate difference {dq:.1e} m");
}

#[test]
fn sparse_step_matches_the_schur_complement_step() {
    let en = builtin_line("en50318").unwrap();
    compare("en50318", &en);
    let two = include_str!("../../../../examples/lines/two-sections.toml");
    compare("two-sections", &parse_line(two, "two-sections").unwrap());
}
