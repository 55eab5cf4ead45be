use super::*;
use crate::assembly::{Assembly, LoadCase};
use crate::line::builtin_line;
use crate::mesh::mesh_line;

/// Oracle wire (research/peers.md §1.3, Exudyn ANCF): static sag 0.28556 m at midspan
/// under gravity with fixed anchors; tolerance 0.5 %.
#[test]
fn oracle_wire_static_sag() {
    let line = builtin_line("single-wire").unwrap();
    let asm = Assembly::try_new(mesh_line(&line).unwrap()).unwrap();
    let mut q = asm.mesh.reference.clone();
    let opts = NewtonOptions {
        load_steps: 5,
        ..Default::default()
    };
    solve_equilibrium(&asm, &mut q, LoadCase::default(), None, opts).unwrap();
    let mid = asm.mesh.contact_wire_points_at(30.0)[0];
    let sag = -asm.mesh.position_of(mid, &q).z;
    eprintln!("oracle sag {sag:.5} m (Exudyn 0.28556 m)");
    assert!((sag - 0.28556).abs() / 0.28556 < 0.005, "sag {sag} m");
}
