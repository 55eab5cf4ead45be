use super::*;
use crate::line::builtin_line;

#[test]
fn en50318_mesh_has_nodes_at_droppers_and_supports() {
    let line = builtin_line("en50318").unwrap();
    let mesh = mesh_line(&line).unwrap();
    // 550 m of contact wire in elements of at most 0.5 m: per span 9 + 8 x 12 + 9
    // (4.5 m ends, 5.75 m dropper intervals).
    let cw = &mesh.wires[0];
    assert_eq!(cw.kind, WireKind::Contact);
    assert_eq!(cw.elements.len(), 1140);
    assert_eq!(mesh.droppers.len(), 90);
    assert_eq!(mesh.steady_arms.len(), 9);
    for p in &mesh.contact_points {
        assert!((mesh.nodes[p.node.0].x - p.x).abs() < 1e-9, "{}", p.name);
    }
    // Every form-finding unknown has one equation.
    assert_eq!(mesh.height_targets.len(), 90 + 9 + 9);
    // Narrow band: an element's unknowns are close together.
    let mut band = 0;
    for b in &mesh.beams {
        let dofs: Vec<usize> = mesh
            .ancf_coordinates(b.nodes)
            .iter()
            .filter_map(|c| mesh.dof(*c))
            .map(|d| d.0)
            .collect();
        band = band.max(dofs.iter().max().unwrap() - dofs.iter().min().unwrap());
    }
    // A messenger element spans a few contact-wire nodes (~36 unknowns).
    assert!(band < 64, "half-bandwidth {band}");
}

#[test]
fn single_wire_mesh_is_the_oracle() {
    let line = builtin_line("single-wire").unwrap();
    let mesh = mesh_line(&line).unwrap();
    assert_eq!(mesh.beams.len(), 240);
    assert_eq!(mesh.coordinate_count(), 241 * 6);
    assert_eq!(mesh.dof_count, 241 * 6 - 6);
    let p = mesh.contact_wire_points_at(30.1);
    assert_eq!(p.len(), 1);
    assert!((p[0].xi - 0.4).abs() < 1e-9);
}
