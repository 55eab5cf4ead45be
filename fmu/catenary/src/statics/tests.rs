use super::*;
use crate::assembly::{Assembly, LoadCase};
use crate::line::builtin_line;
use crate::mesh::mesh_line;

/// Oracle wire: static sag at midspan under gravity with fixed anchors against Exudyn ANCF
/// (tests/reference/oracles.toml).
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
    let oracle = &contactline_reference::oracles().oracle_wire.static_sag;
    eprintln!("oracle sag {sag:.5} m (Exudyn {} m)", oracle.value);
    assert!(
        (sag - oracle.value).abs() / oracle.value < oracle.tolerance,
        "sag {sag} m"
    );
}
