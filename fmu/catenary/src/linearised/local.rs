//! The split model's local members: the few elements whose nonlinearity the remainder
//! iteration would converge on slowly, solved exactly in the step's small system instead.
//!
//! Measured on the EN 50318 line (docs/performance.md, "The split model"): after the corrector
//! pass the nonlinear residual is left on the contact-wire elements at a collector (the
//! contact point moves 4.4 cm a step along a kinked element) and on the steady arms within a
//! span of it (the arm rotates as the wire lifts). Each is a handful of unknowns: with their
//! exact force and tangent in the small system (Newton, as the slack droppers) the residual
//! the corrector leaves is smaller, and the statistics follow Newton's: without the arms the
//! band σ 5–20 Hz was 1.1 % off, with them and one element each side of the contact ≤ 0.3 %.

use nalgebra::{DMatrix, DVector};

use crate::contact::ContactSystem;
use crate::element::{AncfBeam, Truss};

/// Wire elements on each side of the one under a collector that join it.
const NEIGHBOURS: usize = 1;

/// Steady arms within this distance of a collector (m) join the small system: the uplift
/// wave reaches the next support before the collector does.
const ARM_REACH: f64 = 60.0;

#[derive(Clone, Copy)]
enum Kernel {
    Beam(AncfBeam),
    Arm(Truss),
}

/// An element with its exact force, linearised at the static state as the factorised model
/// has it.
#[derive(Clone)]
pub(super) struct LocalMember {
    kernel: Kernel,
    /// Unknown of each coordinate (`None`: fixed).
    pub(super) dofs: Vec<Option<usize>>,
    /// Coordinates at the static state (fixed ones stay there).
    pub(super) e0: DVector<f64>,
    f0: DVector<f64>,
    k0: DMatrix<f64>,
}

impl LocalMember {
    fn force_and_tangent(&self, e: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>) {
        match self.kernel {
            Kernel::Beam(k) => {
                let (f, t) = k.internal_force_and_tangent(&nalgebra::SVector::from_column_slice(
                    e.as_slice(),
                ));
                (
                    DVector::from_column_slice(f.as_slice()),
                    DMatrix::from_column_slice(12, 12, t.as_slice()),
                )
            }
            Kernel::Arm(k) => {
                let (f, t) = k.internal_force_and_tangent(&nalgebra::SVector::from_column_slice(
                    e.as_slice(),
                ));
                (
                    DVector::from_column_slice(f.as_slice()),
                    DMatrix::from_column_slice(6, 6, t.as_slice()),
                )
            }
        }
    }

    /// [`Self::change`] without the derivative.
    pub(super) fn change_force(&self, e: &DVector<f64>) -> DVector<f64> {
        let f = match self.kernel {
            Kernel::Beam(k) => DVector::from_column_slice(
                k.internal_force(&nalgebra::SVector::from_column_slice(e.as_slice()))
                    .as_slice(),
            ),
            Kernel::Arm(k) => DVector::from_column_slice(
                k.internal_force(&nalgebra::SVector::from_column_slice(e.as_slice()))
                    .as_slice(),
            ),
        };
        f - &self.f0 - &self.k0 * (e - &self.e0)
    }

    /// Exact force at `e` less its linearisation in the factorised model, with the derivative.
    pub(super) fn change(&self, e: &DVector<f64>) -> (DVector<f64>, DMatrix<f64>) {
        let (f, k) = self.force_and_tangent(e);
        (f - &self.f0 - &self.k0 * (e - &self.e0), k - &self.k0)
    }

    /// The coordinates at unknowns `q` (fixed ones at the static state).
    pub(super) fn coordinates(&self, q: impl Fn(usize) -> f64) -> DVector<f64> {
        DVector::from_iterator(
            self.dofs.len(),
            self.dofs
                .iter()
                .zip(self.e0.iter())
                .map(|(d, e0)| d.map_or(*e0, &q)),
        )
    }
}

/// The candidate members (wire elements built when first chosen) and the ones chosen for the
/// current step.
pub(super) struct LocalMembers {
    beams: Vec<Option<LocalMember>>,
    arms: Vec<LocalMember>,
    /// Design x of each arm's contact-wire node.
    arm_x: Vec<f64>,
    /// The neighbours of each wire element along its wire.
    beam_neighbours: Vec<[Option<usize>; 2]>,
    /// Chosen for the step: beams, then arms offset by the beam count.
    pub(super) chosen: Vec<usize>,
}

impl LocalMembers {
    /// The steady arms of `system` linearised at `q0`; wire elements follow when chosen.
    pub(super) fn new(system: &ContactSystem<'_>, q0: &[f64]) -> Self {
        let structure = system.structure();
        let assembly = structure.assembly();
        let mesh = &assembly.mesh;
        let beams = vec![None; mesh.beams.len()];
        let arms = mesh
            .steady_arms
            .iter()
            .zip(assembly.steady_arm_kernels())
            .map(|(s, k)| {
                member(
                    system,
                    q0,
                    &mesh.truss_coordinates(s.nodes),
                    Kernel::Arm(*k),
                )
            })
            .collect();
        let arm_x = mesh
            .steady_arms
            .iter()
            .map(|s| mesh.nodes[s.nodes[0].0].x)
            .collect();
        let mut beam_neighbours = vec![[None; 2]; mesh.beams.len()];
        for wire in &mesh.wires {
            for (k, e) in wire.elements.iter().enumerate() {
                beam_neighbours[e.0] = [
                    k.checked_sub(1).map(|p| wire.elements[p].0),
                    wire.elements.get(k + 1).map(|n| n.0),
                ];
            }
        }
        Self {
            beams,
            arms,
            arm_x,
            beam_neighbours,
            chosen: Vec::new(),
        }
    }

    /// Chooses the members for a step ending at `t`: the contact-wire elements under each
    /// collector with their neighbours, and the steady arms within reach.
    pub(super) fn choose(&mut self, system: &ContactSystem<'_>, q0: &[f64], t: f64) {
        self.chosen.clear();
        let structure = system.structure();
        for c in system.collectors() {
            let x = c.x(t);
            for point in structure.contact_wire_points(x).iter() {
                let mut element = point.element.0;
                for _ in 0..NEIGHBOURS {
                    match self.beam_neighbours[element][0] {
                        Some(p) => element = p,
                        None => break,
                    }
                }
                for _ in 0..=2 * NEIGHBOURS {
                    if !self.chosen.contains(&element) {
                        self.chosen.push(element);
                    }
                    if self.beams[element].is_none() {
                        let mesh = &structure.assembly().mesh;
                        let ids = mesh.ancf_coordinates(mesh.beams[element].nodes);
                        let kernel = Kernel::Beam(structure.assembly().beam_kernels()[element]);
                        self.beams[element] = Some(member(system, q0, &ids, kernel));
                    }
                    match self.beam_neighbours[element][1] {
                        Some(n) => element = n,
                        None => break,
                    }
                }
            }
            for (i, ax) in self.arm_x.iter().enumerate() {
                let id = self.beams.len() + i;
                if (ax - x).abs() <= ARM_REACH && !self.chosen.contains(&id) {
                    self.chosen.push(id);
                }
            }
        }
    }

    /// Member `id` of [`Self::chosen`].
    pub(super) fn get(&self, id: usize) -> &LocalMember {
        match id.checked_sub(self.beams.len()) {
            Some(arm) => &self.arms[arm],
            None => self.beams[id]
                .as_ref()
                .expect("a chosen wire element is built"),
        }
    }
}

/// The member over coordinates `ids`, linearised at `q0`.
fn member(
    system: &ContactSystem<'_>,
    q0: &[f64],
    ids: &[crate::mesh::CoordId],
    kernel: Kernel,
) -> LocalMember {
    let structure = system.structure();
    let mesh = &structure.assembly().mesh;
    let dofs: Vec<Option<usize>> = ids.iter().map(|c| mesh.dof(*c).map(|d| d.0)).collect();
    let e0 = DVector::from_iterator(
        ids.len(),
        ids.iter().map(|c| structure.coordinate_at(*c, q0)),
    );
    let mut m = LocalMember {
        kernel,
        dofs,
        e0,
        f0: DVector::zeros(ids.len()),
        k0: DMatrix::zeros(ids.len(), ids.len()),
    };
    (m.f0, m.k0) = m.force_and_tangent(&m.e0);
    m
}
