//! Global assembly: residual, tangent stiffness, mass matrix and loads over the unknowns.
//!
//! Entry point: [`Assembly::try_new`] builds the sparsity pattern once (every element's
//! unknown pairs); [`Assembly::residual_and_tangent_into`] refills the values. Equation of
//! motion in the unknowns $u$ (the free coordinates, [`crate::mesh::Dof`]):
//! $M\ddot u + R(q) = 0$ with the static residual
//! $R(q) = Q_\text{int}(q) + Q_\text{springs}(q) - \lambda\,Q_\text{gravity} - Q_\text{const} - f$,
//! $q$ the configuration (all coordinates, fixed ones at their prescribed values),
//! $\lambda$ the gravity load factor and $f$ an extra load, and the tangent $K = \partial R/\partial u$.

mod pattern;

#[cfg(test)]
mod tests;

pub use pattern::Pattern;

use crate::element::{AncfBeam, AncfCable, ElementError, Matrix12, Truss, Vector12, shape};
use crate::mesh::{CoordId, Mesh, WirePoint};
use faer::sparse::SparseColMat;
use nalgebra::{SVector, Vector3};

/// Elements of the mesh could not be built.
#[derive(Debug, thiserror::Error)]
pub enum AssemblyError {
    /// Invalid element parameters.
    #[error("{what} {index}: {source}")]
    Element {
        /// Element kind.
        what: &'static str,
        /// Index in its list.
        index: usize,
        /// Element error.
        source: ElementError,
    },
    /// The sparse pattern could not be created.
    #[error("sparse pattern: {0}")]
    Pattern(String),
}

/// The assembled model: element kernels over a mesh, with the sparse pattern.
#[derive(Debug, Clone)]
pub struct Assembly {
    /// The mesh (element unstrained lengths may be changed by form-finding).
    pub mesh: Mesh,
    beams: Vec<AncfBeam>,
    droppers: Vec<AncfCable>,
    steady_arms: Vec<Truss>,
    /// Coordinate and unknown indices of every wire element, then every dropper: the
    /// force-only loop's gather and scatter without the node and `Option<Dof>` look-ups.
    ancf_indices: Vec<ElementIndices>,
    pattern: Pattern,
}

/// Where the 12 coordinates of an ANCF element live.
#[derive(Debug, Clone, Copy)]
struct ElementIndices {
    /// Index into the configuration (all coordinates).
    coordinates: [u32; 12],
    /// Index into the unknowns, [`FIXED`] for a fixed coordinate.
    unknowns: [u32; 12],
}

/// [`ElementIndices::unknowns`] of a fixed coordinate.
const FIXED: u32 = u32::MAX;

impl ElementIndices {
    fn new(mesh: &Mesh, ids: [CoordId; 12]) -> Self {
        let index = |i: usize| u32::try_from(i).expect("more than 2^32 - 1 coordinates");
        Self {
            coordinates: ids.map(|c| index(c.0)),
            unknowns: ids.map(|c| mesh.dof(c).map_or(FIXED, |d| index(d.0))),
        }
    }

    fn gather(&self, q: &[f64]) -> Vector12 {
        Vector12::from_fn(|i, _| q[self.coordinates[i] as usize])
    }

    fn scatter(&self, f: &Vector12, out: &mut [f64]) {
        for (d, value) in self.unknowns.iter().zip(f.iter()) {
            if *d != FIXED {
                out[*d as usize] += value;
            }
        }
    }
}

/// Loads beside gravity and balance weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadCase {
    /// Gravity load factor λ (1 = full gravity).
    pub gravity_factor: f64,
}

impl Default for LoadCase {
    fn default() -> Self {
        Self {
            gravity_factor: 1.0,
        }
    }
}

fn gather<const N: usize>(q: &[f64], ids: &[CoordId; N]) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| q[ids[i].0])
}

impl Assembly {
    /// Builds the element kernels and the sparse pattern of a mesh.
    ///
    /// # Errors
    /// [`AssemblyError`] for invalid element parameters.
    pub fn try_new(mesh: Mesh) -> Result<Self, AssemblyError> {
        let beams = mesh
            .beams
            .iter()
            .enumerate()
            .map(|(index, b)| {
                AncfBeam::try_new(b.section, b.l0).map_err(|source| AssemblyError::Element {
                    what: "wire element",
                    index,
                    source,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let droppers = mesh
            .droppers
            .iter()
            .enumerate()
            .map(|(index, d)| {
                AncfCable::try_new(d.section, d.l0).map_err(|source| AssemblyError::Element {
                    what: "dropper",
                    index,
                    source,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let steady_arms = mesh
            .steady_arms
            .iter()
            .enumerate()
            .map(|(index, s)| {
                Truss::try_new(s.ea, s.rho_a, s.l0).map_err(|source| AssemblyError::Element {
                    what: "steady arm",
                    index,
                    source,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let pattern = Pattern::try_new(&mesh)?;
        let ancf_indices = mesh
            .beams
            .iter()
            .map(|b| b.nodes)
            .chain(mesh.droppers.iter().map(|d| d.nodes))
            .map(|nodes| ElementIndices::new(&mesh, mesh.ancf_coordinates(nodes)))
            .collect();
        Ok(Self {
            mesh,
            beams,
            droppers,
            steady_arms,
            ancf_indices,
            pattern,
        })
    }

    /// Number of unknowns.
    pub fn dof_count(&self) -> usize {
        self.mesh.dof_count
    }

    /// The sparse pattern (symbolic structure shared by $K$ and $M$).
    pub fn pattern(&self) -> &Pattern {
        &self.pattern
    }

    /// Sets the unstrained length of dropper `i` (m).
    ///
    /// # Errors
    /// [`AssemblyError::Element`] if the length is not positive.
    pub fn set_dropper_length(&mut self, i: usize, l0: f64) -> Result<(), AssemblyError> {
        self.droppers[i] =
            AncfCable::try_new(self.mesh.droppers[i].section, l0).map_err(|source| {
                AssemblyError::Element {
                    what: "dropper",
                    index: i,
                    source,
                }
            })?;
        self.mesh.droppers[i].l0 = l0;
        Ok(())
    }

    /// The same model with every dropper given a residual compression stiffness
    /// `ratio`·EA (see [`AncfCable::with_compression_ratio`]): a regularisation for static
    /// solves in which droppers go slack (their slopes are otherwise nearly free).
    ///
    /// # Errors
    /// [`AssemblyError::Element`] unless `ratio` is in [0, 1].
    pub fn with_dropper_compression_ratio(&self, ratio: f64) -> Result<Self, AssemblyError> {
        let mut out = self.clone();
        for (index, d) in out.droppers.iter_mut().enumerate() {
            *d = d
                .with_compression_ratio(ratio)
                .map_err(|source| AssemblyError::Element {
                    what: "dropper",
                    index,
                    source,
                })?;
        }
        Ok(out)
    }

    /// Wire-element kernels (index as [`Mesh::beams`]).
    pub fn beam_kernels(&self) -> &[AncfBeam] {
        &self.beams
    }

    /// Dropper kernels (index as [`Mesh::droppers`]).
    pub fn dropper_kernels(&self) -> &[AncfCable] {
        &self.droppers
    }

    /// Steady-arm kernels (index as [`Mesh::steady_arms`]).
    pub fn steady_arm_kernels(&self) -> &[Truss] {
        &self.steady_arms
    }

    /// Scatters a vector over coordinates `ids` into the unknowns.
    fn scatter_vector<const N: usize>(
        &self,
        ids: &[CoordId; N],
        v: &SVector<f64, N>,
        out: &mut [f64],
        sign: f64,
    ) {
        for i in 0..N {
            if let Some(d) = self.mesh.dof(ids[i]) {
                out[d.0] += sign * v[i];
            }
        }
    }

    /// Constant external load over the unknowns: gravity (times `gravity_factor`) and
    /// balance weights.
    pub fn external_force(&self, load: LoadCase) -> Vec<f64> {
        let mut f = vec![0.0; self.dof_count()];
        let g = self.mesh.gravity * load.gravity_factor;
        for (b, k) in self.mesh.beams.iter().zip(&self.beams) {
            self.scatter_vector(
                &self.mesh.ancf_coordinates(b.nodes),
                &k.gravity_force(g),
                &mut f,
                1.0,
            );
        }
        for (d, k) in self.mesh.droppers.iter().zip(&self.droppers) {
            self.scatter_vector(
                &self.mesh.ancf_coordinates(d.nodes),
                &k.gravity_force(g),
                &mut f,
                1.0,
            );
        }
        for (s, k) in self.mesh.steady_arms.iter().zip(&self.steady_arms) {
            self.scatter_vector(
                &self.mesh.truss_coordinates(s.nodes),
                &k.gravity_force(g),
                &mut f,
                1.0,
            );
        }
        for &(n, m) in &self.mesh.point_masses {
            if let Some(d) = self.mesh.dof(self.mesh.nodes[n.0].position[2]) {
                f[d.0] -= m * g;
            }
        }
        for &(c, force) in &self.mesh.constant_forces {
            if let Some(d) = self.mesh.dof(c) {
                f[d.0] += force;
            }
        }
        f
    }

    /// Internal force (elements and springs) over the unknowns and, if `values` is
    /// given, the tangent values in pattern order (see [`Pattern::matrix`]).
    ///
    /// `q` holds every coordinate (fixed ones at their prescribed values).
    pub fn internal_force_into(
        &self,
        q: &[f64],
        force: &mut [f64],
        mut values: Option<&mut [f64]>,
    ) {
        force.iter_mut().for_each(|f| *f = 0.0);
        if let Some(v) = values.as_deref_mut() {
            v.iter_mut().for_each(|x| *x = 0.0);
        }
        let mut slot = 0;
        let mut add12 = |ids: &[CoordId; 12],
                         f: &Vector12,
                         k: Option<&Matrix12>,
                         force: &mut [f64],
                         values: &mut Option<&mut [f64]>| {
            self.scatter_vector(ids, f, force, 1.0);
            if let (Some(v), Some(k)) = (values.as_deref_mut(), k) {
                for (a, b, s) in self.pattern.element_slots(slot) {
                    v[s] += k[(a, b)];
                }
            }
            slot += 1;
        };
        if values.is_some() {
            for (b, kernel) in self.mesh.beams.iter().zip(&self.beams) {
                let ids = self.mesh.ancf_coordinates(b.nodes);
                let (f, k) = kernel.internal_force_and_tangent(&gather(q, &ids));
                add12(&ids, &f, Some(&k), force, &mut values);
            }
            for (d, kernel) in self.mesh.droppers.iter().zip(&self.droppers) {
                let ids = self.mesh.ancf_coordinates(d.nodes);
                let (f, k) = kernel.internal_force_and_tangent(&gather(q, &ids));
                add12(&ids, &f, Some(&k), force, &mut values);
            }
        } else {
            let (beam_indices, dropper_indices) = self.ancf_indices.split_at(self.beams.len());
            for (kernel, indices) in self.beams.iter().zip(beam_indices) {
                indices.scatter(&kernel.internal_force(&indices.gather(q)), force);
            }
            for (kernel, indices) in self.droppers.iter().zip(dropper_indices) {
                indices.scatter(&kernel.internal_force(&indices.gather(q)), force);
            }
        }
        let first_truss = self.pattern.truss_slot_start();
        for (i, (s, kernel)) in self
            .mesh
            .steady_arms
            .iter()
            .zip(&self.steady_arms)
            .enumerate()
        {
            let slot = first_truss + i;
            let ids = self.mesh.truss_coordinates(s.nodes);
            let e = gather(q, &ids);
            let (f, k) = kernel.internal_force_and_tangent(&e);
            self.scatter_vector(&ids, &f, force, 1.0);
            if let Some(v) = values.as_deref_mut() {
                for (a, b, sl) in self.pattern.element_slots(slot) {
                    v[sl] += k[(a, b)];
                }
            }
        }
        for (i, s) in self.mesh.springs.iter().enumerate() {
            if let Some(d) = self.mesh.dof(s.coordinate) {
                force[d.0] += s.stiffness * (q[s.coordinate.0] - s.rest);
                if let Some(v) = values.as_deref_mut() {
                    v[self.pattern.spring_slot(i)] += s.stiffness;
                }
            }
        }
    }

    /// Internal force over the unknowns like [`Self::internal_force_into`] without a tangent,
    /// with the wire and dropper elements evaluated in parallel on the rayon pool into
    /// `element_forces` (resized to one entry per element) and then scattered in the
    /// sequential order: the result is bit-identical to the sequential call.
    pub fn internal_force_parallel_into(
        &self,
        q: &[f64],
        force: &mut [f64],
        element_forces: &mut Vec<Vector12>,
    ) {
        use rayon::prelude::*;
        let mesh = &self.mesh;
        let beams = mesh.beams.len();
        element_forces.resize(self.ancf_indices.len(), Vector12::zeros());
        element_forces
            .par_iter_mut()
            .with_min_len(128)
            .zip(&self.ancf_indices)
            .enumerate()
            .for_each(|(i, (out, indices))| {
                let e = indices.gather(q);
                *out = if i < beams {
                    self.beams[i].internal_force(&e)
                } else {
                    self.droppers[i - beams].internal_force(&e)
                };
            });
        force.iter_mut().for_each(|f| *f = 0.0);
        for (indices, f) in self.ancf_indices.iter().zip(element_forces.iter()) {
            indices.scatter(f, force);
        }
        for (s, kernel) in mesh.steady_arms.iter().zip(&self.steady_arms) {
            let ids = mesh.truss_coordinates(s.nodes);
            let (f, _) = kernel.internal_force_and_tangent(&gather(q, &ids));
            self.scatter_vector(&ids, &f, force, 1.0);
        }
        for s in &mesh.springs {
            if let Some(d) = mesh.dof(s.coordinate) {
                force[d.0] += s.stiffness * (q[s.coordinate.0] - s.rest);
            }
        }
    }

    /// Static residual $R = Q_\text{int} - Q_\text{ext}$ and tangent values.
    pub fn residual_and_tangent_into(
        &self,
        q: &[f64],
        external: &[f64],
        residual: &mut [f64],
        values: &mut [f64],
    ) {
        self.internal_force_into(q, residual, Some(values));
        for (r, f) in residual.iter_mut().zip(external) {
            *r -= f;
        }
    }

    /// Tangent stiffness at `q` as a sparse matrix (both triangles).
    pub fn tangent(&self, q: &[f64]) -> SparseColMat<usize, f64> {
        let mut r = vec![0.0; self.dof_count()];
        let mut v = vec![0.0; self.pattern.value_count()];
        self.internal_force_into(q, &mut r, Some(&mut v));
        self.pattern.matrix(&v)
    }

    /// Consistent mass matrix (wires, droppers, steady arms) plus lumped clamp masses.
    pub fn mass_matrix(&self) -> SparseColMat<usize, f64> {
        let mut v = vec![0.0; self.pattern.value_count()];
        let mut slot = 0;
        for kernel in &self.beams {
            let m = kernel.mass_matrix();
            for (a, b, s) in self.pattern.element_slots(slot) {
                v[s] += m[(a, b)];
            }
            slot += 1;
        }
        for kernel in &self.droppers {
            let m = kernel.mass_matrix();
            for (a, b, s) in self.pattern.element_slots(slot) {
                v[s] += m[(a, b)];
            }
            slot += 1;
        }
        for kernel in &self.steady_arms {
            let m = kernel.mass_matrix();
            for (a, b, s) in self.pattern.element_slots(slot) {
                v[s] += m[(a, b)];
            }
            slot += 1;
        }
        for (i, &(n, m)) in self.mesh.point_masses.iter().enumerate() {
            for a in 0..3 {
                if let Some(s) = self.pattern.point_mass_slot(i, a) {
                    let _ = n;
                    v[s] += m;
                }
            }
        }
        self.pattern.matrix(&v)
    }

    /// Consistent nodal load of a force `force` (N) at a wire point, over the unknowns.
    pub fn point_load(&self, at: WirePoint, force: Vector3<f64>) -> Vec<f64> {
        let mut f = vec![0.0; self.dof_count()];
        let b = &self.mesh.beams[at.element.0];
        let ids = self.mesh.ancf_coordinates(b.nodes);
        self.scatter_vector(&ids, &shape::point_force(at.xi, b.l0, &force), &mut f, 1.0);
        f
    }

    /// Vertical displacement at a wire point for a change `du` of the unknowns.
    pub fn vertical_displacement(&self, at: WirePoint, du: &[f64]) -> f64 {
        let b = &self.mesh.beams[at.element.0];
        let ids = self.mesh.ancf_coordinates(b.nodes);
        let e = SVector::<f64, 12>::from_fn(|i, _| self.mesh.dof(ids[i]).map_or(0.0, |d| du[d.0]));
        shape::position(&e, at.xi, b.l0).z
    }

    /// Writes unknowns `u` into the configuration `q` (fixed coordinates untouched).
    pub fn scatter_unknowns(&self, u: &[f64], q: &mut [f64]) {
        for (c, d) in self.mesh.dof_of.iter().enumerate() {
            if let Some(d) = d {
                q[c] = u[d.0];
            }
        }
    }

    /// Adds `du` to the unknowns of configuration `q`.
    pub fn add_to_unknowns(&self, du: &[f64], q: &mut [f64], scale: f64) {
        for (c, d) in self.mesh.dof_of.iter().enumerate() {
            if let Some(d) = d {
                q[c] += scale * du[d.0];
            }
        }
    }

    /// Number of tangent values in pattern order.
    pub fn value_count(&self) -> usize {
        self.pattern.value_count()
    }
}
