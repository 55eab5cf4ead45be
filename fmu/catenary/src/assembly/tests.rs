use super::*;
use crate::line::builtin_line;
use crate::mesh::mesh_line;

/// The assembled tangent is the derivative of the assembled residual.
#[test]
fn tangent_matches_finite_differences_of_the_residual() {
    let mesh = mesh_line(&builtin_line("en50318").unwrap()).unwrap();
    let asm = Assembly::try_new(mesh).unwrap();
    let q = asm.mesh.reference.clone();
    let k = asm.tangent(&q);
    let n = asm.dof_count();
    let column = |j: usize| {
        let mut c = vec![0.0; n];
        for (i, v) in k.as_ref().row_idx_of_col(j).zip(k.as_ref().val_of_col(j)) {
            c[i] += v;
        }
        c
    };
    let mut r0 = vec![0.0; n];
    let mut r1 = vec![0.0; n];
    // Columns around the middle of the line (contact wire, droppers, messenger, steady arm).
    let mut worst: f64 = 0.0;
    for col in (n / 2..n / 2 + 80).step_by(3) {
        let h = 1e-7;
        let mut qp = q.clone();
        let mut qm = q.clone();
        let c = asm
            .mesh
            .dof_of
            .iter()
            .position(|d| d.map(|d| d.0) == Some(col))
            .unwrap();
        qp[c] += h;
        qm[c] -= h;
        asm.internal_force_into(&qp, &mut r0, None);
        asm.internal_force_into(&qm, &mut r1, None);
        let kc = column(col);
        let scale = kc.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for i in 0..n {
            let fd = (r0[i] - r1[i]) / (2.0 * h);
            worst = worst.max((fd - kc[i]).abs() / scale);
        }
    }
    assert!(worst < 1e-5, "relative tangent error {worst}");
}

#[test]
fn mass_matrix_carries_the_line_mass() {
    let line = builtin_line("single-wire").unwrap();
    let asm = Assembly::try_new(mesh_line(&line).unwrap()).unwrap();
    // Weight over the unknowns: all but the two pinned end nodes' shares.
    let f = asm.external_force(LoadCase::default());
    let total: f64 = f.iter().sum();
    let expected = -1.35 * 9.81 * 60.0 * (1.0 - 1.0 / 240.0);
    assert!(
        (total - expected).abs() < 1e-6 * expected.abs(),
        "{total} vs {expected}"
    );
}
