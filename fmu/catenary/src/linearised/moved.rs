//! The split model's remainder summed element by element over the elements that have moved
//! from the static state, instead of the whole structure's force less its linearisation.
//!
//! The remainder is a sum over elements, $g = \sum_e g_e$ with
//! $g_e = f_e(e) - f_e(e_0) - K_{0,e}(e - e_0)$ (springs, balance weights and the ground
//! dampers are linear, so their share is zero). $g_e$ is of second order in the element's
//! rotation and stretch: a wire element whose nodal slopes and chord slope (the change of
//! $r_B - r_A$ over its length) have changed by less than the threshold $\theta$ (every
//! component) contributes at most about $EA\,\theta^2$, and is left out.
//! Away from the pantographs the waves are small, so the elements summed, and the rows of the
//! corrector's solve, are the pantographs' neighbourhood rather than the whole line. The
//! members solved exactly in the step's small system (the slack droppers, the elements at
//! the collectors, the nearby steady arms) are always summed: their exact share is taken out
//! of $g$ again by [`super::remainder::Remainder::without_exact`].

use nalgebra::{SMatrix, SVector};

use crate::contact::ContactSystem;
use crate::element::{AncfBeam, AncfCable, Truss};

/// An unknown index of a fixed coordinate.
const FIXED: u32 = u32::MAX;

/// Slope coordinates of an ANCF element ([`crate::mesh::Mesh::ancf_coordinates`]: position
/// and slope of node A, then of node B).
const SLOPES: [usize; 6] = [3, 4, 5, 9, 10, 11];

#[derive(Clone, Copy)]
enum Wire {
    Beam(AncfBeam),
    Dropper(AncfCable),
}

/// A wire element or dropper linearised at the static state.
struct Member {
    kernel: Wire,
    /// 1 / its unstrained length (1/m): the chord's change over it is a mean slope change.
    inverse_length: f64,
    unknowns: [u32; 12],
    e0: SVector<f64, 12>,
    f0: SVector<f64, 12>,
    k0: SMatrix<f64, 12, 12>,
}

/// A steady arm linearised at the static state.
struct Arm {
    kernel: Truss,
    unknowns: [u32; 6],
    e0: SVector<f64, 6>,
    f0: SVector<f64, 6>,
    k0: SMatrix<f64, 6, 6>,
    /// Its static length (m): a change of the node offset over it is the arm's rotation.
    length: f64,
}

/// The elements of the structure, linearised at the static state, and the threshold.
pub(super) struct MovedElements {
    /// Wire elements (in mesh order), then droppers.
    members: Vec<Member>,
    beams: usize,
    arms: Vec<Arm>,
    threshold: f64,
    /// Whether each member is forced into the sum at the next evaluation (scratch).
    forced: Vec<bool>,
}

/// Members summed whatever they moved: the droppers whose bit changed and the local members
/// (wire elements by index, steady arms offset by the wire-element count).
pub(super) struct Forced<'a> {
    pub(super) changed_droppers: &'a [bool],
    pub(super) local: &'a [usize],
}

impl MovedElements {
    /// Every element of `system` linearised at the unknowns `q0`; `threshold` is
    /// [`crate::dynamics::DynamicsParams::remainder_threshold`].
    pub(super) fn new(system: &ContactSystem<'_>, q0: &[f64], threshold: f64) -> Self {
        let structure = system.structure();
        let assembly = structure.assembly();
        let mesh = &assembly.mesh;
        let index = |c: crate::mesh::CoordId| {
            mesh.dof(c).map_or(FIXED, |d| {
                u32::try_from(d.0).expect("fewer than 2^32 unknowns")
            })
        };
        let mut members = Vec::with_capacity(mesh.beams.len() + mesh.droppers.len());
        let wires = mesh
            .beams
            .iter()
            .zip(assembly.beam_kernels())
            .map(|(b, k)| (b.nodes, Wire::Beam(*k)))
            .chain(
                mesh.droppers
                    .iter()
                    .zip(assembly.dropper_kernels())
                    .map(|(d, k)| (d.nodes, Wire::Dropper(*k))),
            );
        for (nodes, kernel) in wires {
            let ids = mesh.ancf_coordinates(nodes);
            let e0 = SVector::<f64, 12>::from_fn(|i, _| structure.coordinate_at(ids[i], q0));
            let (f0, k0) = match kernel {
                Wire::Beam(k) => k.internal_force_and_tangent(&e0),
                Wire::Dropper(k) => k.internal_force_and_tangent(&e0),
            };
            let l0 = match kernel {
                Wire::Beam(k) => k.l0,
                Wire::Dropper(k) => k.l0,
            };
            members.push(Member {
                kernel,
                inverse_length: 1.0 / l0,
                unknowns: ids.map(index),
                e0,
                f0,
                k0,
            });
        }
        let arms = mesh
            .steady_arms
            .iter()
            .zip(assembly.steady_arm_kernels())
            .map(|(s, kernel)| {
                let ids = mesh.truss_coordinates(s.nodes);
                let e0 = SVector::<f64, 6>::from_fn(|i, _| structure.coordinate_at(ids[i], q0));
                let (f0, k0) = kernel.internal_force_and_tangent(&e0);
                let length = (e0.fixed_rows::<3>(3) - e0.fixed_rows::<3>(0)).norm();
                Arm {
                    kernel: *kernel,
                    unknowns: ids.map(index),
                    e0,
                    f0,
                    k0,
                    length,
                }
            })
            .collect();
        let forced = vec![false; members.len() + mesh.steady_arms.len()];
        Self {
            members,
            beams: mesh.beams.len(),
            arms,
            threshold,
            forced,
        }
    }

    /// $g$ at the unknowns `q` into `out` (every entry written): the sum of $g_e$ over the
    /// elements that have moved more than the threshold and the `forced` ones.
    pub(super) fn evaluate(&mut self, q: &[f64], forced: &Forced<'_>, out: &mut [f64]) {
        out.fill(0.0);
        self.forced.fill(false);
        for &id in forced.local {
            // Local wire elements by index, local arms after every member.
            let slot = if id < self.beams {
                id
            } else {
                self.members.len() + id - self.beams
            };
            self.forced[slot] = true;
        }
        for (k, changed) in forced.changed_droppers.iter().enumerate() {
            self.forced[self.beams + k] |= *changed;
        }
        let theta = self.threshold;
        for (m, forced) in self.members.iter().zip(&self.forced) {
            let change = |i: usize| {
                let u = m.unknowns[i];
                if u == FIXED {
                    0.0
                } else {
                    q[u as usize] - m.e0[i]
                }
            };
            // The nodal slopes and the chord (the mean slope): a mode within the element
            // moves the nodes' positions apart while their slopes stay.
            let moved = SLOPES.iter().any(|&i| change(i).abs() > theta)
                || (0..3).any(|k| (change(6 + k) - change(k)).abs() * m.inverse_length > theta);
            if !(moved || *forced) {
                continue;
            }
            let e = SVector::<f64, 12>::from_fn(|i, _| {
                let u = m.unknowns[i];
                if u == FIXED { m.e0[i] } else { q[u as usize] }
            });
            let f = match m.kernel {
                Wire::Beam(k) => k.internal_force(&e),
                Wire::Dropper(k) => k.internal_force(&e),
            };
            let g = f - m.f0 - m.k0 * (e - m.e0);
            for (u, value) in m.unknowns.iter().zip(g.iter()) {
                if *u != FIXED {
                    out[*u as usize] += value;
                }
            }
        }
        let first_arm = self.members.len();
        for (k, a) in self.arms.iter().enumerate() {
            let e = SVector::<f64, 6>::from_fn(|i, _| {
                let u = a.unknowns[i];
                if u == FIXED { a.e0[i] } else { q[u as usize] }
            });
            let d = e - a.e0;
            let offset = (d.fixed_rows::<3>(3) - d.fixed_rows::<3>(0)).amax();
            if !(offset > theta * a.length || self.forced[first_arm + k]) {
                continue;
            }
            let g = a.kernel.internal_force(&e) - a.f0 - a.k0 * d;
            for (u, value) in a.unknowns.iter().zip(g.iter()) {
                if *u != FIXED {
                    out[*u as usize] += value;
                }
            }
        }
    }
}
