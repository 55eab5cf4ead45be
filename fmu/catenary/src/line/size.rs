//! Size of a line's model before it is meshed: the number of unknowns (exact, by the
//! mesher's rules in `mesh/build.rs`) and the peak memory of a run (from the measured
//! bytes per unknown, docs/performance.md "Scaling and memory"). A host refuses a line
//! above its limit with these numbers before any allocation proportional to the mesh.
//!
//! The count walks the hard points of every wire (supports, droppers, stitch ends), so it
//! costs O(supports + droppers) time and memory whatever the element length.

use super::model::{Anchor, Line, Section};

/// Peak resident memory per unknown of a run (bytes): static analysis (mesh, form-finding,
/// equilibrium, elasticity; its own peak is ~2.4 kB per unknown) followed by the dynamics with
/// one pantograph (the run's peak). Slope of the peak resident memory over the unknowns,
/// measured by `cargo bench -p integration-tests --bench scaling` on the EN 50318 line data
/// with 5, 10, 20 and 50 spans (7 112 to 71 102 unknowns: 25.4 to 202.1 MiB, within 3 % of
/// this line; docs/performance.md, "Scaling and memory"). The test
/// `size_estimate_matches_measured_memory` holds a 20-span run to 25 %.
pub const BYTES_PER_UNKNOWN: u64 = 2_900;

/// Memory of a run that does not grow with the line (bytes): code, the allocator, buffers
/// of fixed size; the intercept of the same fit.
pub const BASE_BYTES: u64 = 6 * 1024 * 1024;

/// Estimated size of a line's model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SizeEstimate {
    /// Unknowns of the mesh (exact: equal to `mesh_line(line)?.dof_count`), saturating at
    /// `u64::MAX`.
    pub unknowns: u64,
    /// Form-finding unknowns (dropper lengths, hinge heights, spring rests; 0 without
    /// form-finding).
    pub form_unknowns: u64,
    /// Estimated peak resident memory of a run (bytes): [`BASE_BYTES`] +
    /// [`BYTES_PER_UNKNOWN`] × unknowns, saturating.
    pub bytes: u64,
}

/// Estimates the unknowns and the peak memory of `line` without meshing it.
pub fn estimate_size(line: &Line) -> SizeEstimate {
    let mut unknowns = 0_u64;
    let mut form_unknowns = 0_u64;
    for section in &line.sections {
        let (u, p) = section_size(line, section);
        unknowns = unknowns.saturating_add(u);
        form_unknowns = form_unknowns.saturating_add(p);
    }
    if !line.form_finding {
        form_unknowns = 0;
    }
    SizeEstimate {
        unknowns,
        form_unknowns,
        bytes: BASE_BYTES.saturating_add(unknowns.saturating_mul(BYTES_PER_UNKNOWN)),
    }
}

/// Sorted, near-duplicates removed, as the mesher's hard points.
fn sorted(mut xs: Vec<f64>) -> Vec<f64> {
    xs.sort_by(f64::total_cmp);
    xs.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    xs
}

/// Nodes of a wire meshed through hard points `xs` with target element length `h`
/// (the mesher's rule: ⌈Δx/h⌉ elements, at least one, between hard points).
fn wire_nodes(xs: &[f64], h: f64) -> u64 {
    xs.windows(2).fold(1_u64, |n, w| {
        let elements = (((w[1] - w[0]) / h) - 1e-9).ceil().max(1.0);
        // `as` saturates: an absurd element length gives u64::MAX, not a wrap.
        n.saturating_add(elements as u64)
    })
}

/// Fixed position coordinates of a wire end.
fn anchor_fixed(anchor: Anchor) -> u64 {
    match anchor {
        Anchor::Fixed => 3,
        Anchor::BalanceWeight => 2,
    }
}

/// (unknowns, form-finding unknowns) of one section.
fn section_size(line: &Line, section: &Section) -> (u64, u64) {
    let sup = &line.supports;
    let (first, last) = (section.first_support, section.last_support);
    let anchors = anchor_fixed(section.start_anchor) + anchor_fixed(section.end_anchor);
    // Contact wire through supports, droppers and stitch droppers.
    let mut cw = Vec::new();
    let mut droppers = 0_u64;
    for (support, span) in sup[first..last].iter().zip(&line.spans[first..last]) {
        cw.push(support.x);
        cw.extend(span.droppers.iter().map(|d| support.x + d.x_in_span));
        droppers += span.droppers.len() as u64;
    }
    cw.push(sup[last].x);
    let intermediate = first + 1..last;
    let mut stitch_ends = Vec::new();
    if let Some(st) = &section.stitch_wire {
        for j in intermediate.clone() {
            let x = sup[j].x;
            cw.extend(st.dropper_offsets.iter().map(|o| x + o));
            stitch_ends.push((x - st.length / 2.0, x + st.length / 2.0));
            droppers += st.dropper_offsets.len() as u64;
        }
    }
    let cw = sorted(cw);
    let cw_nodes = wire_nodes(&cw, section.contact_wire.element_length);
    let mut unknowns = cw_nodes.saturating_mul(6).saturating_sub(anchors);
    let arms = intermediate.clone().count() as u64;
    let mut form = arms;
    if let Some(mw) = &section.messenger_wire {
        let mut points = cw.clone();
        points.extend(stitch_ends.iter().flat_map(|&(a, b)| [a, b]));
        let points = sorted(points);
        let mw_nodes = wire_nodes(&points, mw.element_length);
        let mut fixed = anchors;
        for j in intermediate.clone() {
            if sup[j].messenger_support.is_some() {
                form += 1;
            } else {
                fixed += 2;
            }
        }
        unknowns = unknowns.saturating_add(mw_nodes.saturating_mul(6).saturating_sub(fixed));
        if let Some(st) = &section.stitch_wire {
            for (j, &(x0, x1)) in intermediate.clone().zip(&stitch_ends) {
                let drops: Vec<f64> = st.dropper_offsets.iter().map(|o| sup[j].x + o).collect();
                let mut sp = vec![x0, x1];
                sp.extend(&drops);
                sp.extend(cw.iter().copied().filter(|&x| {
                    x > x0 + 1e-9 && x < x1 - 1e-9 && !drops.iter().any(|d| (d - x).abs() < 1e-9)
                }));
                let nodes = wire_nodes(&sorted(sp), st.wire.element_length);
                // Both end nodes share the messenger's positions.
                unknowns = unknowns.saturating_add(nodes.saturating_mul(6).saturating_sub(6));
            }
        }
        // Every dropper: two end nodes with their own slopes (3 each), positions shared.
        unknowns = unknowns.saturating_add(droppers.saturating_mul(6));
        form += droppers;
    }
    (unknowns, form)
}
