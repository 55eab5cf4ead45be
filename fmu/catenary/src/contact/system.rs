//! [`ContactSystem`]: the catenary plus the penalty contacts of its collectors.

use faer::sparse::SymbolicSparseColMatRef;
use nalgebra::Vector3;

use super::collector::{Collector, ContactOutput, penalty_force};
use crate::dynamics::{DynamicSystem, StructureSystem};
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

    /// Contact of collector `i` at `t` on the current configuration: output, point, ∂F/∂g.
    fn contact_of(&mut self, i: usize, t: f64) -> Option<(WirePoint, f64)> {
        let collector = self.collectors[i];
        let x = collector.x(t);
        let out = &mut self.outputs[i];
        out.x = x;
        let Some(point) = self.structure.contact_wire_point(x) else {
            out.force = 0.0;
            out.in_contact = false;
            out.on_line = false;
            out.head_position = collector.law.free_position(t);
            return None;
        };
        let wire_height = self.structure.position(point).z;
        let head_free = collector.law.free_position(t);
        let penetration = collector.static_height + head_free - wire_height;
        let (force, derivative) =
            penalty_force(self.stiffness, penetration, collector.law.compliance);
        *out = ContactOutput {
            x,
            force,
            wire_height,
            head_position: head_free - collector.law.compliance * force,
            in_contact: force > 0.0,
            on_line: true,
        };
        Some((point, derivative))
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
            let Some((point, derivative)) = self.contact_of(i, t) else {
                continue;
            };
            let contact_force = self.outputs[i].force;
            if contact_force == 0.0 && derivative == 0.0 {
                continue;
            }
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
                let pattern = self.structure.pattern();
                let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
                for (b, sb) in dofs.iter().zip(s.iter()) {
                    let Some(col) = b else { continue };
                    let rows = &row_idx[col_ptr[*col]..col_ptr[*col + 1]];
                    for (a, sa) in dofs.iter().zip(s.iter()) {
                        let Some(row) = a else { continue };
                        // The element block is in the pattern: the beam couples its coordinates.
                        if let Ok(k) = rows.binary_search(row) {
                            values[col_ptr[*col] + k] += derivative * sa * sb;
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
