//! [`ContactSystem`]: the catenary plus the penalty contacts of its collectors.

use faer::sparse::SymbolicSparseColMatRef;
use nalgebra::Vector3;

use super::collector::{Collector, ContactOutput, penalty_force};
use crate::dynamics::{DynamicSystem, StructureSystem, WirePointsAt};
use crate::element::shape;
use crate::mesh::WirePoint;

/// The [`StructureSystem`] with moving penalty contacts (see the [module docs](super)).
pub struct ContactSystem<'a> {
    structure: StructureSystem<'a>,
    collectors: Vec<Collector>,
    stiffness: f64,
    outputs: Vec<ContactOutput>,
    reported_contact: Vec<bool>,
}

impl<'a> ContactSystem<'a> {
    /// Wraps `structure` with `collectors` and the penalty stiffness `stiffness` (N/m, > 0).
    pub fn new(structure: StructureSystem<'a>, collectors: Vec<Collector>, stiffness: f64) -> Self {
        let n = collectors.len();
        Self {
            structure,
            collectors,
            stiffness,
            outputs: vec![ContactOutput::default(); n],
            reported_contact: vec![true; n],
        }
    }

    /// The wrapped structure.
    pub fn structure(&self) -> &StructureSystem<'a> {
        &self.structure
    }

    /// The wrapped structure, mutable (e.g. for wire positions of a configuration).
    pub fn structure_mut(&mut self) -> &mut StructureSystem<'a> {
        &mut self.structure
    }

    /// The collectors.
    pub fn collectors(&self) -> &[Collector] {
        &self.collectors
    }

    /// The collectors, mutable: the coupling sets each one's [`super::CollectorLaw`] before a step.
    pub fn collectors_mut(&mut self) -> &mut [Collector] {
        &mut self.collectors
    }

    /// Penalty stiffness (N/m).
    pub fn stiffness(&self) -> f64 {
        self.stiffness
    }

    /// Contact quantities at the last force evaluation (after a step: at its end).
    pub fn outputs(&self) -> &[ContactOutput] {
        &self.outputs
    }

    /// Evaluates the contacts at time `t` for unknowns `q` (sets [`Self::outputs`]).
    pub fn evaluate_contacts(&mut self, t: f64, q: &[f64]) {
        self.structure.configuration_of(q);
        for i in 0..self.collectors.len() {
            let _ = self.contact_of(i, t);
        }
    }

    /// Contact of collector `i` at `t` on the current configuration: sets its output and
    /// returns each touched wire point with its force and ∂F/∂z_w (≤ 0).
    ///
    /// Where two contact wires run side by side (an overlap) the collector touches both:
    /// with the head's compliance $c$ and the free penetrations $g_w = z_c - z_w$, the
    /// wires in contact $A$ share $F = k \sum_A g_w / (1 + c k |A|)$, each carrying
    /// $F_w = k (g_w - c F)$. Choosing only the lowest wire would switch wires inside a Newton
    /// iteration where both are at nearly the same height, and Newton would not converge.
    fn contact_of(
        &mut self,
        i: usize,
        t: f64,
    ) -> [Option<(WirePoint, f64, f64)>; WirePointsAt::CAPACITY] {
        let collector = self.collectors[i];
        let x = collector.x(t);
        let head_free = collector.law.free_position(t);
        let mut touched = [None; WirePointsAt::CAPACITY];
        let points = self.structure.contact_wire_points(x);
        if points.is_empty() {
            self.outputs[i] = ContactOutput {
                x,
                force: 0.0,
                wire_height: 0.0,
                head_position: head_free,
                in_contact: false,
                on_line: false,
                wires_touched: 0,
            };
            return touched;
        }
        // Free penetration of each wire, deepest first.
        let mut wires: [Option<(WirePoint, f64, f64)>; WirePointsAt::CAPACITY] =
            [None; WirePointsAt::CAPACITY];
        let mut lowest = f64::INFINITY;
        for (slot, point) in wires.iter_mut().zip(points.iter()) {
            let z = self.structure.position(point).z;
            lowest = lowest.min(z);
            *slot = Some((point, z, collector.static_height + head_free - z));
        }
        wires.sort_by(|a, b| match (a, b) {
            (Some(a), Some(b)) => b.2.total_cmp(&a.2),
            (Some(_), None) => std::cmp::Ordering::Less,
            (None, Some(_)) => std::cmp::Ordering::Greater,
            (None, None) => std::cmp::Ordering::Equal,
        });
        // The active set: the m deepest wires with g_w > c F.
        let (k, c) = (self.stiffness, collector.law.compliance);
        let mut total = 0.0;
        let mut active = 0;
        let mut sum = 0.0;
        for (m, wire) in wires.iter().flatten().enumerate() {
            if wire.2 <= 0.0 {
                break;
            }
            let trial_sum = sum + wire.2;
            let trial = k * trial_sum / (1.0 + c * k * (m + 1) as f64);
            if wire.2 - c * trial <= 0.0 {
                break;
            }
            (sum, total, active) = (trial_sum, trial, m + 1);
        }
        // ∂F_w/∂z_w of each touched wire (its own term; the cross terms through c are
        // left out of the tangent): −k (1 + c k (m − 1)) / (1 + c k m), −k/(1 + c k) alone.
        if active == 1 {
            // One wire (everywhere but an overlap): the single-wire law as written before the
            // overlap existed, the same arithmetic to the last bit.
            let wire = wires[0].expect("one wire is touched");
            let (force, slope) = penalty_force(k, wire.2, c);
            total = force;
            touched[0] = Some((wire.0, force, -slope));
        } else {
            let m = active as f64;
            let derivative = -k * (1.0 + c * k * (m - 1.0)) / (1.0 + c * k * m);
            for (slot, wire) in touched.iter_mut().zip(wires.iter().flatten().take(active)) {
                *slot = Some((wire.0, k * (wire.2 - c * total), derivative));
            }
        }
        self.outputs[i] = ContactOutput {
            x,
            force: total,
            wire_height: lowest,
            head_position: head_free - c * total,
            in_contact: total > 0.0,
            on_line: true,
            wires_touched: active,
        };
        touched
    }
}

impl DynamicSystem for ContactSystem<'_> {
    fn dof_count(&self) -> usize {
        self.structure.dof_count()
    }

    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.structure.pattern()
    }

    fn mass_values(&self, values: &mut [f64]) {
        self.structure.mass_values(values);
    }

    fn force(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        force: &mut [f64],
        mut tangent: Option<&mut [f64]>,
    ) {
        // The structure scatters q into its configuration first; the contact reads it.
        self.structure.force(t, q, v, force, tangent.as_deref_mut());
        for i in 0..self.collectors.len() {
            for (point, contact_force, derivative) in self.contact_of(i, t).into_iter().flatten() {
                let mesh = &self.structure.assembly().mesh;
                let beam = &mesh.beams[point.element.0];
                let ids = mesh.ancf_coordinates(beam.nodes);
                // s = ∂z_w/∂e: the vertical row of the shape matrix.
                let s = shape::point_force(point.xi, beam.l0, &Vector3::z());
                let dofs = ids.map(|id| mesh.dof(id).map(|d| d.0));
                for (dof, sk) in dofs.iter().zip(s.iter()) {
                    if let Some(d) = dof {
                        // The wire is pushed up by F: f = Q_int − Q_ext gets −sᵀF.
                        force[*d] -= sk * contact_force;
                    }
                }
                if let Some(values) = tangent.as_deref_mut() {
                    // ∂(−sF)/∂e = −s ∂F/∂z_w sᵀ; the coupling between two touched wires
                    // through the compliance is not in the pattern and is left out of the
                    // iteration matrix (the residual is exact).
                    let pattern = self.structure.pattern();
                    let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
                    for (b, sb) in dofs.iter().zip(s.iter()) {
                        let Some(col) = b else { continue };
                        let rows = &row_idx[col_ptr[*col]..col_ptr[*col + 1]];
                        for (a, sa) in dofs.iter().zip(s.iter()) {
                            let Some(row) = a else { continue };
                            // The element block is in the pattern: the beam couples its coordinates.
                            if let Ok(k) = rows.binary_search(row) {
                                values[col_ptr[*col] + k] -= derivative * sa * sb;
                            }
                        }
                    }
                }
            }
        }
    }

    fn update_active_set(&mut self, q: &[f64]) -> bool {
        let mut changed = self.structure.update_active_set(q);
        for (reported, out) in self.reported_contact.iter_mut().zip(&self.outputs) {
            if *reported != out.in_contact {
                *reported = out.in_contact;
                changed = true;
            }
        }
        changed
    }
}
