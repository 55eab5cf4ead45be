//! Meshing a validated [`Line`]: wires into ANCF elements with nodes at every support,
//! dropper and clamp, droppers as cables, steady arms as trusses, supports as springs;
//! then unknowns numbered along x, interleaving the wires, so the matrix stays banded.

use super::ids::{CoordId, Dof, ElementId, NodeId};
use super::model::*;
use crate::element::Section as ElementSection;
use crate::line::{Anchor, Line, Section, Wire as WireSpec};
use nalgebra::Vector3;

/// Bending stiffness given to dropper cables (N m²): it only keeps their slope
/// coordinates regular (see [`crate::element::AncfCable`]); 1e-2 N m² bends a 1 m dropper
/// by a negligible ~1e-2 N/m laterally.
pub const DROPPER_BENDING_STIFFNESS: f64 = 1.0e-2;

/// Meshing failed.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The line is larger than its size limits (checked before anything is allocated).
    #[error(transparent)]
    TooLarge(#[from] crate::line::LineError),
    /// A stitch wire reaches beyond the spans next to its support.
    #[error(
        "{origin}: section `{section}`: the stitch wire at support {support} ({length} m) reaches beyond the neighbouring supports"
    )]
    StitchTooLong {
        /// Line origin.
        origin: String,
        /// Section name.
        section: String,
        /// Support index.
        support: usize,
        /// Stitch length (m).
        length: f64,
    },
}

#[derive(Clone)]
struct NodeDraft {
    x: f64,
    /// Order among nodes of the same x (contact wire first, then dropper ends, messenger).
    rank: u8,
    position: Vector3<f64>,
    slope: Vector3<f64>,
    shares_position_of: Option<usize>,
    fixed_position: [bool; 3],
    fixed_slope: bool,
}

#[derive(Default)]
struct Builder {
    nodes: Vec<NodeDraft>,
    beams: Vec<BeamElement>,
    droppers: Vec<DropperElement>,
    steady_arms: Vec<SteadyArmElement>,
    /// (node, axis, stiffness, damping, rest)
    springs: Vec<(usize, usize, f64, f64, f64)>,
    point_masses: Vec<(NodeId, f64)>,
    /// (node, axis, force)
    forces: Vec<(usize, usize, f64)>,
    wires: Vec<Wire>,
    /// (node, axis z, value, unknown)
    targets: Vec<(usize, f64, FormUnknown)>,
    contact_points: Vec<ContactPoint>,
}

impl Builder {
    fn add_node(&mut self, rank: u8, position: Vector3<f64>, slope: Vector3<f64>) -> usize {
        self.nodes.push(NodeDraft {
            x: position.x,
            rank,
            position,
            slope,
            shares_position_of: None,
            fixed_position: [false; 3],
            fixed_slope: false,
        });
        self.nodes.len() - 1
    }
}

/// A wire's design polyline: hard points (x, y, z) in order.
struct HardPoint {
    x: f64,
    y: f64,
    z: f64,
}

fn interp(x: f64, x0: f64, x1: f64, v0: f64, v1: f64) -> f64 {
    if x1 == x0 {
        v0
    } else {
        v0 + (v1 - v0) * (x - x0) / (x1 - x0)
    }
}

/// Meshes a wire through its hard points; returns the node index at each hard point.
fn mesh_wire(
    b: &mut Builder,
    wire: &WireSpec,
    kind: WireKind,
    section: usize,
    points: &[HardPoint],
    design_z: &dyn Fn(f64) -> f64,
) -> Vec<usize> {
    let rank = match kind {
        WireKind::Contact => 0,
        WireKind::Stitch => 2,
        WireKind::Messenger => 3,
    };
    let stretch = 1.0 + wire.tension / wire.axial_stiffness;
    let mut positions: Vec<Vector3<f64>> = Vec::new();
    let mut hard_index = Vec::new();
    for (k, p) in points.iter().enumerate() {
        if k == 0 {
            positions.push(Vector3::new(p.x, p.y, p.z));
            hard_index.push(0);
            continue;
        }
        let q = &points[k - 1];
        let n = (((p.x - q.x) / wire.element_length) - 1e-9).ceil().max(1.0) as usize;
        for i in 1..=n {
            let t = i as f64 / n as f64;
            let x = q.x + t * (p.x - q.x);
            let y = q.y + t * (p.y - q.y);
            let z = if i == n { p.z } else { design_z(x) };
            positions.push(Vector3::new(x, y, z));
        }
        hard_index.push(positions.len() - 1);
    }
    let wire_index = b.wires.len();
    let first = b.nodes.len();
    for i in 0..positions.len() {
        let prev = positions[i.saturating_sub(1)];
        let next = positions[(i + 1).min(positions.len() - 1)];
        let tangent = (next - prev).normalize();
        b.add_node(rank, positions[i], tangent * stretch);
    }
    let section_props = ElementSection {
        ea: wire.axial_stiffness,
        ei: wire.bending_stiffness,
        // Catalogue mass per length refers to the wire as hung (stretched); the element
        // takes mass per unstrained length.
        rho_a: wire.mass_per_length * stretch,
    };
    let mut elements = Vec::new();
    for i in 0..positions.len() - 1 {
        let chord = (positions[i + 1] - positions[i]).norm();
        elements.push(ElementId(b.beams.len()));
        b.beams.push(BeamElement {
            nodes: [NodeId(first + i), NodeId(first + i + 1)],
            section: section_props,
            l0: chord / stretch,
            wire: wire_index,
        });
    }
    b.wires.push(Wire {
        kind,
        section,
        elements,
        tension: wire.tension,
    });
    hard_index.into_iter().map(|h| first + h).collect()
}

fn sort_and_dedup(points: &mut Vec<HardPoint>) {
    points.sort_by(|a, b| a.x.total_cmp(&b.x));
    points.dedup_by(|a, b| (a.x - b.x).abs() < 1e-9);
}

fn lookup_table(points: &[HardPoint], nodes: &[usize]) -> Vec<(f64, usize)> {
    points.iter().zip(nodes).map(|(p, &n)| (p.x, n)).collect()
}

fn find_node(table: &[(f64, usize)], x: f64) -> usize {
    let k = table.partition_point(|&(xk, _)| xk < x - 1e-9);
    debug_assert!((table[k].0 - x).abs() < 1e-9, "no hard point at x = {x}");
    table[k].1
}

/// A dropper cable from contact-wire node `cw_node` to `top` (messenger or stitch),
/// with clamp masses and, with form-finding, its length as the unknown that puts the
/// contact wire at its design height. `carried` (kg) guesses the load it carries.
fn add_dropper(
    b: &mut Builder,
    line: &Line,
    cw_node: usize,
    top: usize,
    kind: &crate::line::DropperType,
    carried: f64,
    label: (usize, usize, usize),
) {
    let pa = b.nodes[cw_node].position;
    let pb = b.nodes[top].position;
    let length = (pb - pa).norm();
    let tension = line.gravity * (carried + kind.clamp_mass_contact);
    let l0 = length / (1.0 + tension / kind.axial_stiffness);
    let slope = (pb - pa) / l0;
    let end_a = b.add_node(1, pa, slope);
    b.nodes[end_a].shares_position_of = Some(cw_node);
    let end_b = b.add_node(1, pb, slope);
    b.nodes[end_b].shares_position_of = Some(top);
    let index = b.droppers.len();
    b.droppers.push(DropperElement {
        nodes: [NodeId(end_a), NodeId(end_b)],
        section: ElementSection {
            ea: kind.axial_stiffness,
            ei: DROPPER_BENDING_STIFFNESS,
            rho_a: kind.mass_per_length,
        },
        l0,
        label,
    });
    b.point_masses
        .push((NodeId(cw_node), kind.clamp_mass_contact));
    b.point_masses
        .push((NodeId(top), kind.clamp_mass_messenger));
    if line.form_finding {
        b.targets
            .push((cw_node, pa.z, FormUnknown::DropperLength(index)));
    }
}

fn anchor_wire(b: &mut Builder, node: usize, anchor: Anchor, tension: f64, outward: f64) {
    match anchor {
        Anchor::Fixed => b.nodes[node].fixed_position = [true; 3],
        Anchor::BalanceWeight => {
            b.nodes[node].fixed_position = [false, true, true];
            b.forces.push((node, 0, outward * tension));
        }
    }
}

fn mesh_section(
    b: &mut Builder,
    line: &Line,
    si: usize,
    section: &Section,
) -> Result<(), MeshError> {
    let g = line.gravity;
    let sup = &line.supports;
    let first = section.first_support;
    let last = section.last_support;
    let cw = &section.contact_wire;
    let at = |j: usize| section.at_support(j).expect("support inside section");
    let cw_support_z = |j: usize| line.contact_wire_height + at(j).lift;
    let span_of = |x: f64| -> usize {
        (first..last)
            .find(|&sp| x <= sup[sp + 1].x + 1e-9)
            .unwrap_or(last - 1)
    };
    // Contact-wire design profile: linear between supports minus the pre-sag, which is
    // interpolated linearly between droppers (zero at the supports' neighbours' ends).
    let cw_design_z = |x: f64| -> f64 {
        let sp = span_of(x);
        let (x0, x1) = (sup[sp].x, sup[sp + 1].x);
        let base = interp(x, x0, x1, cw_support_z(sp), cw_support_z(sp + 1));
        let mut xs = vec![x0];
        let mut sags = vec![0.0];
        for d in &line.spans[sp].droppers {
            xs.push(x0 + d.x_in_span);
            sags.push(d.pre_sag);
        }
        xs.push(x1);
        sags.push(0.0);
        let k = (1..xs.len())
            .find(|&k| x <= xs[k] + 1e-12)
            .unwrap_or(xs.len() - 1);
        base - interp(x, xs[k - 1], xs[k], sags[k - 1], sags[k])
    };
    let stagger_at = |x: f64| -> f64 {
        let sp = span_of(x);
        interp(
            x,
            sup[sp].x,
            sup[sp + 1].x,
            at(sp).stagger,
            at(sp + 1).stagger,
        )
    };
    let mut cw_points = Vec::new();
    #[allow(clippy::needless_range_loop)] // sp indexes supports, spans and the section
    for sp in first..last {
        cw_points.push(HardPoint {
            x: sup[sp].x,
            y: at(sp).stagger,
            z: cw_support_z(sp),
        });
        for d in &line.spans[sp].droppers {
            let x = sup[sp].x + d.x_in_span;
            cw_points.push(HardPoint {
                x,
                y: stagger_at(x),
                z: cw_design_z(x),
            });
        }
    }
    cw_points.push(HardPoint {
        x: sup[last].x,
        y: at(last).stagger,
        z: cw_support_z(last),
    });
    // Stitch wires: (support, left end x, right end x, stitch dropper x's).
    let stitches: Vec<(usize, f64, f64, Vec<f64>)> = match &section.stitch_wire {
        None => Vec::new(),
        Some(st) => {
            let mut v = Vec::new();
            for j in first + 1..last {
                let x = sup[j].x;
                if x - st.length / 2.0 <= sup[j - 1].x || x + st.length / 2.0 >= sup[j + 1].x {
                    return Err(MeshError::StitchTooLong {
                        origin: line.origin.clone(),
                        section: section.name.clone(),
                        support: j,
                        length: st.length,
                    });
                }
                let drops = st.dropper_offsets.iter().map(|o| x + o).collect();
                v.push((j, x - st.length / 2.0, x + st.length / 2.0, drops));
            }
            v
        }
    };
    for (_, _, _, drops) in &stitches {
        for &x in drops {
            cw_points.push(HardPoint {
                x,
                y: stagger_at(x),
                z: cw_design_z(x),
            });
        }
    }
    sort_and_dedup(&mut cw_points);
    let cw_nodes = mesh_wire(b, cw, WireKind::Contact, si, &cw_points, &cw_design_z);
    let cw_at = lookup_table(&cw_points, &cw_nodes);
    anchor_wire(b, cw_nodes[0], section.start_anchor, cw.tension, -1.0);
    anchor_wire(
        b,
        *cw_nodes.last().unwrap(),
        section.end_anchor,
        cw.tension,
        1.0,
    );

    // Messenger: design height at supports, string-sag estimate between (initial guess).
    let mw_nodes = if let Some(mw) = &section.messenger_wire {
        let mw_z = |x: f64| -> f64 {
            let sp = span_of(x);
            let (x0, x1) = (sup[sp].x, sup[sp + 1].x);
            let span = &line.spans[sp];
            let clamps: f64 = span
                .droppers
                .iter()
                .map(|d| d.kind.clamp_mass_contact + d.kind.clamp_mass_messenger)
                .sum();
            let w = g * (mw.mass_per_length + cw.mass_per_length + clamps / span.length);
            let top0 = cw_support_z(sp) + sup[sp].encumbrance;
            let top1 = cw_support_z(sp + 1) + sup[sp + 1].encumbrance;
            let base = interp(x, x0, x1, top0, top1);
            // The contact wire carries part of its own weight through its tension and pre-sag.
            base - w * (x - x0) * (x1 - x) / (2.0 * mw.tension)
        };
        let mut points: Vec<HardPoint> = cw_points
            .iter()
            .map(|p| HardPoint {
                x: p.x,
                y: p.y,
                z: mw_z(p.x),
            })
            .collect();
        for &(_, x0, x1, _) in &stitches {
            for x in [x0, x1] {
                points.push(HardPoint {
                    x,
                    y: stagger_at(x),
                    z: mw_z(x),
                });
            }
        }
        sort_and_dedup(&mut points);
        let nodes = mesh_wire(b, mw, WireKind::Messenger, si, &points, &mw_z);
        let mw_at = lookup_table(&points, &nodes);
        anchor_wire(b, nodes[0], section.start_anchor, mw.tension, -1.0);
        anchor_wire(
            b,
            *nodes.last().unwrap(),
            section.end_anchor,
            mw.tension,
            1.0,
        );
        // Stitch wires hang from the messenger nodes at their ends (shared positions).
        let mut stitch_at = Vec::new();
        if let Some(st) = &section.stitch_wire {
            for (_, x0, x1, drops) in &stitches {
                let (z0, z1) = (mw_z(*x0), mw_z(*x1));
                let line_z = |x: f64| interp(x, *x0, *x1, z0, z1);
                let mut sp = vec![HardPoint {
                    x: *x0,
                    y: stagger_at(*x0),
                    z: z0,
                }];
                for &x in drops {
                    sp.push(HardPoint {
                        x,
                        y: stagger_at(x),
                        z: line_z(x),
                    });
                }
                // Regular droppers inside the stitch span hang from the stitch wire.
                for p in &cw_points {
                    if p.x > x0 + 1e-9
                        && p.x < x1 - 1e-9
                        && !drops.iter().any(|d| (d - p.x).abs() < 1e-9)
                    {
                        sp.push(HardPoint {
                            x: p.x,
                            y: p.y,
                            z: line_z(p.x),
                        });
                    }
                }
                sp.push(HardPoint {
                    x: *x1,
                    y: stagger_at(*x1),
                    z: z1,
                });
                sort_and_dedup(&mut sp);
                let sn = mesh_wire(b, &st.wire, WireKind::Stitch, si, &sp, &line_z);
                let (first_node, last_node) = (sn[0], *sn.last().unwrap());
                b.nodes[first_node].shares_position_of = Some(find_node(&mw_at, *x0));
                b.nodes[last_node].shares_position_of = Some(find_node(&mw_at, *x1));
                stitch_at.push((*x0, *x1, lookup_table(&sp, &sn)));
            }
        }
        Some((nodes, mw_at, stitch_at))
    } else {
        None
    };
    // Node a dropper at x hangs from: the stitch wire inside a stitch span, else the messenger.
    let top_node = |x: f64| -> usize {
        let (_, mw_at, stitch_at) = mw_nodes
            .as_ref()
            .expect("validated: droppers need a messenger");
        for (x0, x1, table) in stitch_at {
            if x > x0 + 1e-9 && x < x1 - 1e-9 {
                return find_node(table, x);
            }
        }
        find_node(mw_at, x)
    };

    // Walk the supports and droppers.
    for sp in first..=last {
        let support = &sup[sp];
        let cw_node = find_node(&cw_at, support.x);
        if sp < last {
            b.contact_points.push(ContactPoint {
                name: "support".into(),
                span: sp,
                section: si,
                node: NodeId(cw_node),
                x: support.x,
                pre_sag: 0.0,
                support_height: cw_support_z(sp),
            });
        }
        let intermediate = sp > first && sp < last;
        if intermediate {
            let arm = support
                .steady_arm
                .as_ref()
                .expect("validated: steady arm at intermediate support");
            let stagger = at(sp).stagger;
            let outward = if stagger < 0.0 { -1.0 } else { 1.0 };
            let p = b.nodes[cw_node].position;
            let hinge = b.add_node(
                1,
                p + Vector3::new(0.0, outward * arm.length, 0.0),
                Vector3::zeros(),
            );
            b.nodes[hinge].fixed_position = [true; 3];
            b.nodes[hinge].fixed_slope = true;
            // Initial guess of the arm tension: the lateral zig-zag pull of the contact wire.
            let pull = cw.tension
                * ((stagger - at(sp - 1).stagger) / (support.x - sup[sp - 1].x)
                    - (at(sp + 1).stagger - stagger) / (sup[sp + 1].x - support.x))
                    .abs();
            let index = b.steady_arms.len();
            b.steady_arms.push(SteadyArmElement {
                nodes: [NodeId(cw_node), NodeId(hinge)],
                ea: arm.axial_stiffness,
                rho_a: arm.mass / arm.length,
                l0: arm.length / (1.0 + pull / arm.axial_stiffness),
                label: (si, sp),
            });
            b.targets
                .push((cw_node, cw_support_z(sp), FormUnknown::HingeHeight(index)));
            if let Some((_, mw_at, _)) = &mw_nodes {
                let mw_node = find_node(mw_at, support.x);
                match &support.messenger_support {
                    Some(spring) => {
                        let p = b.nodes[mw_node].position;
                        b.springs.push((
                            mw_node,
                            1,
                            spring.lateral_stiffness,
                            spring.lateral_damping,
                            p.y,
                        ));
                        b.targets
                            .push((mw_node, p.z, FormUnknown::SpringRest(b.springs.len())));
                        b.springs.push((
                            mw_node,
                            2,
                            spring.vertical_stiffness,
                            spring.vertical_damping,
                            p.z,
                        ));
                    }
                    None => {
                        b.nodes[mw_node].fixed_position[1] = true;
                        b.nodes[mw_node].fixed_position[2] = true;
                    }
                }
            }
        }
        if sp == last {
            break;
        }
        for (n, d) in line.spans[sp].droppers.iter().enumerate() {
            let x = support.x + d.x_in_span;
            let cw_node = find_node(&cw_at, x);
            b.contact_points.push(ContactPoint {
                name: format!("d{}", n + 1),
                span: sp,
                section: si,
                node: NodeId(cw_node),
                x,
                pre_sag: d.pre_sag,
                support_height: interp(
                    x,
                    support.x,
                    sup[sp + 1].x,
                    cw_support_z(sp),
                    cw_support_z(sp + 1),
                ),
            });
            let spacing =
                5.0_f64.min(line.spans[sp].length / (line.spans[sp].droppers.len() as f64 + 1.0));
            add_dropper(
                b,
                line,
                cw_node,
                top_node(x),
                &d.kind,
                cw.mass_per_length * spacing,
                (si, sp, n + 1),
            );
        }
    }
    if let Some(st) = &section.stitch_wire {
        for (j, _, _, drops) in &stitches {
            for (i, &x) in drops.iter().enumerate() {
                let cw_node = find_node(&cw_at, x);
                // Stitch droppers carry the contact wire near the support: about 2 m of it.
                let sp = if x < sup[*j].x { j - 1 } else { *j };
                add_dropper(
                    b,
                    line,
                    cw_node,
                    top_node(x),
                    &st.dropper,
                    cw.mass_per_length * 2.0,
                    (si, sp, 100 + i + 1),
                );
            }
        }
    }
    if !line.form_finding {
        b.targets.clear();
    }
    Ok(())
}

/// Meshes a line.
///
/// # Errors
/// [`MeshError::TooLarge`] for a line above its size limits ([`crate::line::check_size`],
/// before anything is allocated); [`MeshError`] for a feature the mesher does not handle.
pub fn mesh_line(line: &Line) -> Result<Mesh, MeshError> {
    crate::line::check_size(line)?;
    let mut b = Builder::default();
    for (si, section) in line.sections.iter().enumerate() {
        mesh_section(&mut b, line, si, section)?;
    }
    if !line.form_finding {
        b.targets.clear();
    }
    // Coordinates in node order along x, wires interleaved: a narrow band.
    let mut order: Vec<usize> = (0..b.nodes.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, c) = (&b.nodes[i], &b.nodes[j]);
        a.x.total_cmp(&c.x)
            .then(a.rank.cmp(&c.rank))
            .then(i.cmp(&j))
    });
    let mut nodes = vec![
        Node {
            position: [CoordId(0); 3],
            slope: [CoordId(0); 3],
            x: 0.0
        };
        b.nodes.len()
    ];
    let mut reference = Vec::new();
    let mut fixed = Vec::new();
    let mut assigned = vec![false; b.nodes.len()];
    let alloc = |value: f64, is_fixed: bool, reference: &mut Vec<f64>, fixed: &mut Vec<bool>| {
        reference.push(value);
        fixed.push(is_fixed);
        CoordId(reference.len() - 1)
    };
    // Owners of positions first within the sorted order; sharers reuse them.
    for &i in &order {
        let d = &b.nodes[i];
        let owner = d.shares_position_of;
        if owner.is_none() {
            for a in 0..3 {
                nodes[i].position[a] = alloc(
                    d.position[a],
                    d.fixed_position[a],
                    &mut reference,
                    &mut fixed,
                );
            }
            assigned[i] = true;
        }
        for a in 0..3 {
            nodes[i].slope[a] = alloc(d.slope[a], d.fixed_slope, &mut reference, &mut fixed);
        }
        nodes[i].x = d.x;
    }
    for i in 0..b.nodes.len() {
        if let Some(owner) = b.nodes[i].shares_position_of {
            debug_assert!(assigned[owner]);
            nodes[i].position = nodes[owner].position;
        }
    }
    let mut dof_of = Vec::with_capacity(fixed.len());
    let mut count = 0;
    for &f in &fixed {
        if f {
            dof_of.push(None);
        } else {
            dof_of.push(Some(Dof(count)));
            count += 1;
        }
    }
    let z_of = |n: usize| nodes[n].position[2];
    let springs = b
        .springs
        .iter()
        .map(|&(n, axis, stiffness, damping, rest)| GroundSpring {
            coordinate: nodes[n].position[axis],
            stiffness,
            damping,
            rest,
        })
        .collect();
    let constant_forces = b
        .forces
        .iter()
        .map(|&(n, axis, f)| (nodes[n].position[axis], f))
        .collect();
    let height_targets = b
        .targets
        .iter()
        .map(|&(n, z, unknown)| HeightTarget {
            coordinate: z_of(n),
            z,
            unknown,
        })
        .collect();
    Ok(Mesh {
        nodes,
        reference,
        dof_of,
        dof_count: count,
        beams: b.beams,
        droppers: b.droppers,
        steady_arms: b.steady_arms,
        springs,
        point_masses: b.point_masses,
        constant_forces,
        wires: b.wires,
        height_targets,
        contact_points: b.contact_points,
        gravity: line.gravity,
    })
}
