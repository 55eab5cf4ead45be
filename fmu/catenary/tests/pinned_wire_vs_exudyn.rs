//! The pinned 600 m wire (examples/lines/pinned-wire-600m.toml) against Exudyn's ANCF cable
//! (tests/reference/oracles.toml `pinned_wire_600m`, made by examples/peers/exudyn_pinned_wire.py):
//! static sag under gravity and the first vertical eigenfrequencies, an outside check of the
//! wire element at a length where the sag (14 m) is far from the string formula's small-sag
//! regime.

use catenary::assembly::{Assembly, LoadCase};
use catenary::linalg::subspace_iteration;
use catenary::line::load_line;
use catenary::mesh::mesh_line;
use catenary::statics::{NewtonOptions, solve_equilibrium};
use contactline_reference::{PinnedWire, oracles};
use std::path::Path;

fn setup() -> (Assembly, &'static PinnedWire, f64) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let line = load_line(&root.join("examples/lines/pinned-wire-600m.toml")).unwrap();
    let length = line.spans[0].length;
    (
        Assembly::try_new(mesh_line(&line).unwrap()).unwrap(),
        &oracles().pinned_wire_600m,
        length,
    )
}

#[test]
fn pinned_600m_wire_sag_matches_exudyn() {
    let (asm, exudyn, length) = setup();
    let mut q = asm.mesh.reference.clone();
    let options = NewtonOptions {
        load_steps: 40,
        ..Default::default()
    };
    solve_equilibrium(&asm, &mut q, LoadCase::default(), None, options).unwrap();
    let mid = asm.mesh.contact_wire_points_at(0.5 * length)[0];
    let sag = -asm.mesh.position_of(mid, &q).z;
    let reference = &exudyn.static_sag;
    eprintln!("sag {sag:.5} m, Exudyn {:.5} m", reference.value);
    assert!(
        (sag / reference.value - 1.0).abs() < reference.tolerance,
        "sag {sag} m vs Exudyn {} m",
        reference.value
    );
}

#[test]
fn pinned_600m_wire_vertical_frequencies_match_exudyn() {
    let (asm, exudyn, length) = setup();
    let n = asm.dof_count();
    let reference = &exudyn.vertical_eigenfrequencies;
    let count = reference.values.len();
    let block = count + 4;
    // Vertical start vectors sin(kπx/L) (y and z decouple on the straight wire).
    let mut start = vec![0.0; n * block];
    for node in &asm.mesh.nodes {
        for j in 0..block {
            let k = (j + 1) as f64 * std::f64::consts::PI / length;
            if let Some(d) = asm.mesh.dof(node.position[2]) {
                start[j * n + d.0] = (k * node.x).sin();
            }
            if let Some(d) = asm.mesh.dof(node.slope[2]) {
                start[j * n + d.0] = k * (k * node.x).cos();
            }
        }
    }
    let q = &asm.mesh.reference; // straight and prestressed: equilibrium without gravity
    let eig = subspace_iteration(&asm.tangent(q), &asm.mass_matrix(), start, 12).unwrap();
    for (i, reference_hz) in reference.values.iter().enumerate() {
        let f = eig.values[i].sqrt() / (2.0 * std::f64::consts::PI);
        eprintln!(
            "vertical frequency {}: {f:.6} Hz, Exudyn {reference_hz:.6} Hz",
            i + 1
        );
        assert!(
            (f / reference_hz - 1.0).abs() < reference.tolerance,
            "mode {}: {f} Hz vs Exudyn {reference_hz} Hz",
            i + 1
        );
    }
}
