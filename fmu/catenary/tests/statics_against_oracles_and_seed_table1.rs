//! Catenary statics validated against the oracle wire and the EN 50318 reference
//! catenary (seed Table 1). Reference numbers, tolerances and their sources:
//! tests/reference/{seed,oracles,tolerances}.toml.

use catenary::analysis::StaticAnalysis;
use catenary::assembly::Assembly;
use catenary::linalg::generalized_eigen;
use catenary::line::builtin_line;
use catenary::mesh::mesh_line;

#[path = "support/seed_table1.rs"]
mod seed_table1;
use seed_table1::en50318_reference;

#[test]
fn oracle_wire_sag() {
    let analysis = StaticAnalysis::run(&builtin_line("single-wire").unwrap()).unwrap();
    let sag = -analysis.contact_wire_height(30.0).unwrap();
    let oracle = &contactline_reference::oracles().oracle_wire.static_sag;
    eprintln!("oracle sag {sag:.5} m (Exudyn {} m)", oracle.value);
    assert!(
        (sag / oracle.value - 1.0).abs() < oracle.tolerance,
        "sag {sag}"
    );
}

/// First five vertical eigenfrequencies of the pinned prestressed wire, no gravity:
/// Exudyn ANCF and the tensioned-beam formula (tests/reference/oracles.toml).
#[test]
fn oracle_wire_vertical_eigenfrequencies() {
    let line = builtin_line("single-wire").unwrap();
    let asm = Assembly::try_new(mesh_line(&line).unwrap()).unwrap();
    let q = asm.mesh.reference.clone(); // straight, prestressed: equilibrium without gravity
    let k = asm.tangent(&q).to_dense();
    let m = asm.mass_matrix().to_dense();
    // At the straight configuration the vertical unknowns (z and ∂z/∂x) decouple from
    // x and y: solve the vertical subproblem.
    let mut z_dofs = Vec::new();
    for node in &asm.mesh.nodes {
        for c in [node.position[2], node.slope[2]] {
            if let Some(d) = asm.mesh.dof(c) {
                z_dofs.push(d.0);
            }
        }
    }
    let n = asm.dof_count();
    for i in 0..n {
        for &j in &z_dofs {
            if !z_dofs.contains(&i) {
                assert!(k[(i, j)].abs() < 1e-9 * k[(j, j)].abs(), "z couples to {i}");
            }
        }
    }
    let sub = |a: &faer::Mat<f64>| {
        faer::Mat::from_fn(z_dofs.len(), z_dofs.len(), |i, j| a[(z_dofs[i], z_dofs[j])])
    };
    let eig = generalized_eigen(&sub(&k), &sub(&m)).unwrap();
    let vertical: Vec<f64> = eig.values[..5]
        .iter()
        .map(|w2| w2.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    let oracle = &contactline_reference::oracles()
        .oracle_wire
        .vertical_eigenfrequencies;
    let reference = &oracle.values;
    eprintln!("vertical eigenfrequencies {vertical:?} Hz (Exudyn {reference:?})");
    for (f, r) in vertical.iter().zip(reference) {
        assert!((f / r - 1.0).abs() < oracle.tolerance, "{f} Hz vs {r} Hz");
    }
}

#[test]
fn en50318_pre_sag_elasticity_and_dropper_forces() {
    let line = builtin_line("en50318").unwrap();
    let analysis = StaticAnalysis::run(&line).unwrap();
    let tolerance = &contactline_reference::tolerances().table_1;
    // Pre-sag at every dropper of every span within tolerance (1 mm) of design.
    let mesh = &analysis.assembly.mesh;
    let mut worst_sag: f64 = 0.0;
    for p in &mesh.contact_points {
        let z = analysis.q[mesh.nodes[p.node.0].position[2].0];
        worst_sag = worst_sag.max(((p.support_height - z) - p.pre_sag).abs());
    }
    assert!(worst_sag < tolerance.pre_sag, "pre-sag error {worst_sag} m");
    // All droppers tensile at rest.
    let forces = analysis.dropper_forces();
    let min = forces.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(min > 0.0, "a dropper is slack at rest: {min} N");
    // Elasticity of the central span within tolerance (5 %) of seed Table 1.
    let points = analysis.span_points(analysis.central_span).unwrap();
    assert_eq!(points.len(), 10);
    let mut worst: f64 = 0.0;
    for (p, r) in points.iter().zip(en50318_reference()) {
        assert_eq!(p.name, r.name);
        let err = p.elasticity / r.elasticity - 1.0;
        eprintln!(
            "{:8} x {:6.2} m  pre-sag {:5.1} mm (ref {:4.1})  elasticity {:.4} mm/N (ref {:.3}) {:+.2} %",
            p.name,
            p.x,
            p.pre_sag * 1e3,
            r.pre_sag * 1e3,
            p.elasticity * 1e3,
            r.elasticity * 1e3,
            err * 100.0
        );
        assert!(
            (p.pre_sag - r.pre_sag).abs() < tolerance.pre_sag,
            "{}",
            p.name
        );
        worst = worst.max(err.abs());
    }
    eprintln!(
        "worst elasticity error {:.2} %, dropper forces {min:.1}..{:.1} N",
        worst * 100.0,
        forces.iter().cloned().fold(0.0, f64::max)
    );
    assert!(
        worst < tolerance.elasticity,
        "elasticity error {:.2} %",
        worst * 100.0
    );
}

/// The tangent elasticity is the small-force limit of a nonlinear static solve.
#[test]
fn en50318_tangent_elasticity_matches_a_nonlinear_solve() {
    let line = builtin_line("en50318").unwrap();
    let analysis = StaticAnalysis::run(&line).unwrap();
    let x = line.supports[analysis.central_span].x + 27.5;
    let at = analysis
        .assembly
        .mesh
        .contact_wire_at(x, &analysis.q)
        .unwrap();
    let tangent =
        catenary::statics::elasticity_tangent(&analysis.assembly, &analysis.q, &[at]).unwrap()[0];
    let nonlinear =
        catenary::statics::elasticity_nonlinear(&analysis.assembly, &analysis.q, at, 1.0)
            .map_err(|e| e.to_string())
            .unwrap();
    let large = catenary::statics::elasticity_nonlinear(&analysis.assembly, &analysis.q, at, 200.0)
        .map_err(|e| e.to_string())
        .unwrap();
    eprintln!(
        "midspan elasticity: tangent {:.4}, nonlinear with 1 N {:.4}, with 200 N {:.4} mm/N",
        tangent * 1e3,
        nonlinear * 1e3,
        large * 1e3
    );
    // 200 N lifts the wire ~80 mm: the droppers near the force go slack and the line is softer.
    assert!(large > 1.02 * tangent && large < 1.5 * tangent);
    assert!((nonlinear / tangent - 1.0).abs() < 1e-3);
}

/// Two sections with an overlap: both form-find to their pre-sag, the running wire of
/// each span is the lowest, and its elasticity is that of the single-section line within
/// 5 % of the reference (the overlap changes the stiffness near the lifted supports).
#[test]
fn two_sections_with_overlap() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/lines/two-sections.toml"
    );
    let line = catenary::line::load_line(std::path::Path::new(path)).unwrap();
    assert_eq!(line.sections.len(), 2);
    let analysis = StaticAnalysis::run(&line).unwrap();
    let mesh = &analysis.assembly.mesh;
    for p in &mesh.contact_points {
        let z = analysis.q[mesh.nodes[p.node.0].position[2].0];
        assert!(
            ((p.support_height - z) - p.pre_sag).abs() < 1e-3,
            "{} of span {}",
            p.name,
            p.span
        );
    }
    assert!(analysis.dropper_forces().iter().all(|&f| f > 0.0));
    // Span 5 runs on section 2 (section 1 rises towards its anchor).
    let table = analysis.table(5, &en50318_reference()).unwrap();
    assert_eq!(table.rows.len(), 10);
    let running = mesh.contact_wire_at(302.5, &analysis.q).unwrap();
    assert_eq!(mesh.wires[mesh.beams[running.element.0].wire].section, 1);
    assert!(
        table.worst_elasticity_error().unwrap()
            < contactline_reference::tolerances().table_1.elasticity,
        "{}",
        table.render()
    );
}

/// The EN 50318 data with an 18 m stitch wire at every intermediate support (an assumed
/// variant, no reference numbers): form-finding meets the pre-sag at every dropper,
/// stitch droppers included, all droppers stay taut, and the stitch softens the support.
#[test]
fn stitched_variant_form_finds() {
    let text = catenary::line::BUILTIN_LINES[0].1.replace(
        "end_anchor = \"balance_weight\"\n",
        "end_anchor = \"balance_weight\"\nstitch_wire = { wire = \"stitch\", length = 18.0, dropper = \"benchmark\", dropper_offsets = [-2.0, 2.0] }\n",
    ) + r#"
[wires.stitch]
mass_per_length = 0.31
axial_stiffness = 3.5e6
bending_stiffness = 1.0
tension = 3500.0
element_length = 0.5
"#;
    let line = catenary::line::parse_line(&text, "stitched").unwrap();
    let analysis = StaticAnalysis::run(&line).unwrap();
    let mesh = &analysis.assembly.mesh;
    assert_eq!(mesh.droppers.len(), 90 + 9 * 2);
    let worst = mesh
        .height_targets
        .iter()
        .map(|t| (analysis.q[t.coordinate.0] - t.z).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "height error {worst}");
    let forces = analysis.dropper_forces();
    assert!(forces.iter().all(|&f| f > 0.0), "{forces:?}");
    let table = analysis
        .table(analysis.central_span, &en50318_reference())
        .unwrap();
    let plain = StaticAnalysis::run(&builtin_line("en50318").unwrap()).unwrap();
    let plain_table = plain
        .table(plain.central_span, &en50318_reference())
        .unwrap();
    eprintln!("stitched:\n{}", table.render());
    assert!(table.rows[0].point.elasticity > 1.1 * plain_table.rows[0].point.elasticity);
}
