//! [`DynamicSystem`] over the global [`Assembly`]: the catenary as the integrator sees it.
//!
//! Unknowns are the assembly's free coordinates ([`crate::mesh::Dof`]); the fixed ones stay at
//! the values of the configuration given to [`StructureSystem::try_new`]. The net force is
//! $f = Q_\text{int}(q) + Q_\text{springs}(q, \dot q) - Q_\text{const} - \sum_i S^\top(\xi_i) F_i$:
//! internal force, ground springs with their dampers, gravity times the load factor plus
//! balance weights, and point loads moving along the contact wire at constant speed. The
//! active set is the taut/slack bit of every dropper ([`crate::element::AncfCable::is_taut`]).
//!
//! The assembly's tangent values come in triplet order; a map to the compressed-column
//! slots is built once (and checked against [`crate::assembly::Pattern::matrix`]), so
//! [`DynamicSystem::force`] does not allocate.

use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};
use nalgebra::{SVector, Vector3};

use super::{DynamicState, DynamicSystem, StepError};
use crate::assembly::{Assembly, LoadCase};
use crate::element::{AncfBeam, Vector12, shape};
use crate::mesh::{CoordId, ElementId, WireKind, WirePoint};

/// A point force travelling along the contact wire: at time $t$ it acts at design
/// position $x_0 + s\,t$ on the running contact wire.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingLoad {
    /// Position at $t = 0$ (m, along the track).
    pub x0: f64,
    /// Speed $s$ (m/s).
    pub speed: f64,
    /// Force on the wire (N; +z lifts the wire).
    pub force: Vector3<f64>,
}

impl MovingLoad {
    /// Design x of the load at time `t` (s).
    pub fn position(&self, t: f64) -> f64 {
        self.x0 + self.speed * t
    }
}

/// The assembly a [`StructureSystem`] works on: borrowed, or owned (a simulation that
/// outlives the set-up holds its assembly itself).
enum AssemblyHandle<'a> {
    Borrowed(&'a Assembly),
    Owned(Box<Assembly>),
}

impl std::ops::Deref for AssemblyHandle<'_> {
    type Target = Assembly;
    fn deref(&self) -> &Assembly {
        match self {
            Self::Borrowed(a) => a,
            Self::Owned(a) => a,
        }
    }
}

/// The assembled catenary as a [`DynamicSystem`].
pub struct StructureSystem<'a> {
    assembly: AssemblyHandle<'a>,
    beams: Vec<AncfBeam>,
    constant_load: Vec<f64>,
    configuration: Vec<f64>,
    pattern: SymbolicSparseColMat<usize>,
    mass: Vec<f64>,
    triplet_values: Vec<f64>,
    csc_slot_of_triplet: Vec<usize>,
    dropper_taut: Vec<bool>,
    loads: Vec<MovingLoad>,
    parallel_elements: bool,
    element_forces: Vec<Vector12>,
}

fn mismatch(what: impl Into<String>) -> StepError {
    StepError::Size(what.into())
}

impl StructureSystem<'static> {
    /// As [`Self::try_new`], owning `assembly`.
    ///
    /// # Errors
    /// As [`Self::try_new`].
    pub fn try_new_owned(
        assembly: Assembly,
        load: LoadCase,
        configuration: &[f64],
    ) -> Result<Self, StepError> {
        Self::with_handle(
            AssemblyHandle::Owned(Box::new(assembly)),
            load,
            configuration,
        )
    }
}

impl<'a> StructureSystem<'a> {
    /// The system of `assembly` under `load` (gravity factor; balance weights always act),
    /// with fixed coordinates taken from `configuration` (all coordinates).
    ///
    /// # Errors
    /// [`StepError::Size`] if `configuration` has the wrong length or the assembly's triplet
    /// layout cannot be mapped onto its compressed pattern.
    pub fn try_new(
        assembly: &'a Assembly,
        load: LoadCase,
        configuration: &[f64],
    ) -> Result<Self, StepError> {
        Self::with_handle(AssemblyHandle::Borrowed(assembly), load, configuration)
    }

    fn with_handle(
        handle: AssemblyHandle<'a>,
        load: LoadCase,
        configuration: &[f64],
    ) -> Result<Self, StepError> {
        let assembly = &*handle;
        let mesh = &assembly.mesh;
        if configuration.len() != mesh.coordinate_count() {
            return Err(mismatch(format!(
                "configuration has {} coordinates, mesh has {}",
                configuration.len(),
                mesh.coordinate_count()
            )));
        }
        let beams = mesh
            .beams
            .iter()
            .map(|b| AncfBeam::try_new(b.section, b.l0))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| mismatch(format!("wire element: {e}")))?;
        let pattern = assembly.pattern().symbolic().clone();
        let mass = assembly.mass_matrix().val().to_vec();
        let csc_slot_of_triplet = triplet_map(assembly, pattern.as_ref())?;
        let dropper_taut = vec![true; mesh.droppers.len()];
        let constant_load = assembly.external_force(load);
        let triplet_values = vec![0.0; assembly.value_count()];
        let mut system = Self {
            assembly: handle,
            beams,
            constant_load,
            configuration: configuration.to_vec(),
            pattern,
            mass,
            triplet_values,
            csc_slot_of_triplet,
            dropper_taut,
            loads: Vec::new(),
            parallel_elements: false,
            element_forces: Vec::new(),
        };
        system.refresh_dropper_status();
        Ok(system)
    }

    /// The assembly.
    pub fn assembly(&self) -> &Assembly {
        &self.assembly
    }

    /// Unknowns of a full configuration (the initial `q` of a [`DynamicState`]).
    pub fn unknowns_of(&self, configuration: &[f64]) -> Vec<f64> {
        let mut u = vec![0.0; self.assembly.dof_count()];
        for (c, d) in self.assembly.mesh.dof_of.iter().enumerate() {
            if let Some(d) = d {
                u[d.0] = configuration[c];
            }
        }
        u
    }

    /// The full configuration for unknowns `u` (fixed coordinates as given at creation).
    pub fn configuration_of(&mut self, u: &[f64]) -> &[f64] {
        self.assembly.scatter_unknowns(u, &mut self.configuration);
        &self.configuration
    }

    /// Evaluates the elements of force-only calls in parallel on the rayon pool when it has
    /// more than one thread (bit-identical results; default off).
    pub fn set_parallel_elements(&mut self, parallel: bool) {
        self.parallel_elements = parallel;
    }

    /// Replaces the moving loads.
    pub fn set_moving_loads(&mut self, loads: &[MovingLoad]) {
        self.loads.clear();
        self.loads.extend_from_slice(loads);
    }

    /// The running contact wire at design position `x` in the current configuration (the
    /// lowest one where two run side by side), without allocating.
    pub fn contact_wire_point(&self, x: f64) -> Option<WirePoint> {
        self.contact_wire_point_by(x, |p| self.position(p).z)
    }

    /// As [`Self::contact_wire_point`] for unknowns `u` (fixed coordinates as at creation),
    /// without scattering `u`.
    pub fn contact_wire_point_at(&self, x: f64, u: &[f64]) -> Option<WirePoint> {
        self.contact_wire_point_by(x, |p| self.position_at(p, u).z)
    }

    /// Every contact wire at design position `x` (two in an overlap, where a collector
    /// touches both), in the order of the mesh's wires, without allocating.
    pub fn contact_wire_points(&self, x: f64) -> WirePointsAt {
        let mesh = &self.assembly.mesh;
        let mut out = WirePointsAt::default();
        for wire in mesh.wires.iter().filter(|w| w.kind == WireKind::Contact) {
            let (Some(first), Some(last)) = (wire.elements.first(), wire.elements.last()) else {
                continue;
            };
            let x_first = mesh.nodes[mesh.beams[first.0].nodes[0].0].x;
            let x_last = mesh.nodes[mesh.beams[last.0].nodes[1].0].x;
            let margin = crate::mesh::CONTACT_WIRE_END_TOLERANCE;
            if x < x_first - margin || x > x_last + margin {
                continue;
            }
            let k = wire
                .elements
                .partition_point(|e| mesh.nodes[mesh.beams[e.0].nodes[1].0].x < x)
                .min(wire.elements.len() - 1);
            let element = wire.elements[k];
            let [a, b] = mesh.beams[element.0].nodes;
            let (xa, xb) = (mesh.nodes[a.0].x, mesh.nodes[b.0].x);
            out.push(WirePoint {
                element,
                xi: ((x - xa) / (xb - xa)).clamp(0.0, 1.0),
            });
        }
        out
    }

    fn contact_wire_point_by(
        &self,
        x: f64,
        height: impl Fn(WirePoint) -> f64,
    ) -> Option<WirePoint> {
        let mut best: Option<(f64, WirePoint)> = None;
        for point in self.contact_wire_points(x).iter() {
            let z = height(point);
            if best.is_none_or(|(z_best, _)| z < z_best) {
                best = Some((z, point));
            }
        }
        best.map(|(_, p)| p)
    }

    /// Value of coordinate `c` for unknowns `u` (fixed coordinates as at creation).
    pub fn coordinate_at(&self, c: CoordId, u: &[f64]) -> f64 {
        match self.assembly.mesh.dof(c) {
            Some(d) => u[d.0],
            // The scatter of unknowns never writes a fixed coordinate.
            None => self.configuration[c.0],
        }
    }

    /// Position of a wire point for unknowns `u` (m).
    pub fn position_at(&self, point: WirePoint, u: &[f64]) -> Vector3<f64> {
        let mesh = &self.assembly.mesh;
        let ids = mesh.ancf_coordinates(mesh.beams[point.element.0].nodes);
        let e = SVector::<f64, 12>::from_fn(|i, _| self.coordinate_at(ids[i], u));
        shape::position(&e, point.xi, mesh.beams[point.element.0].l0)
    }

    fn element_coordinates(&self, element: ElementId) -> ([CoordId; 12], SVector<f64, 12>) {
        let mesh = &self.assembly.mesh;
        let ids = mesh.ancf_coordinates(mesh.beams[element.0].nodes);
        (
            ids,
            SVector::<f64, 12>::from_fn(|i, _| self.configuration[ids[i].0]),
        )
    }

    /// Position of a wire point in the current configuration (m).
    pub fn position(&self, point: WirePoint) -> Vector3<f64> {
        let (_, e) = self.element_coordinates(point.element);
        shape::position(&e, point.xi, self.assembly.mesh.beams[point.element.0].l0)
    }

    /// Strain energy of wires, droppers, steady arms and ground springs minus the work of the
    /// constant loads (J), for unknowns `u`: with the kinetic energy, the energy that an
    /// undamped free vibration conserves.
    pub fn potential_energy(&mut self, u: &[f64]) -> f64 {
        self.assembly.scatter_unknowns(u, &mut self.configuration);
        let mesh = &self.assembly.mesh;
        let q = &self.configuration;
        let gather12 = |ids: [CoordId; 12]| SVector::<f64, 12>::from_fn(|i, _| q[ids[i].0]);
        let mut energy = 0.0;
        for (b, kernel) in mesh.beams.iter().zip(&self.beams) {
            energy += kernel.strain_energy(&gather12(mesh.ancf_coordinates(b.nodes)));
        }
        for (d, kernel) in mesh.droppers.iter().zip(self.assembly.dropper_kernels()) {
            energy += kernel.strain_energy(&gather12(mesh.ancf_coordinates(d.nodes)));
        }
        for (s, kernel) in mesh
            .steady_arms
            .iter()
            .zip(self.assembly.steady_arm_kernels())
        {
            let ids = mesh.truss_coordinates(s.nodes);
            energy += kernel.strain_energy(&SVector::<f64, 6>::from_fn(|i, _| q[ids[i].0]));
        }
        for s in &mesh.springs {
            if mesh.dof(s.coordinate).is_some() {
                energy += 0.5 * s.stiffness * (q[s.coordinate.0] - s.rest).powi(2);
            }
        }
        energy
            - self
                .constant_load
                .iter()
                .zip(u)
                .map(|(f, x)| f * x)
                .sum::<f64>()
    }

    /// Kinetic plus potential energy of `state` (J).
    pub fn total_energy(&mut self, state: &DynamicState) -> f64 {
        let mut mass_times_v = vec![0.0; state.v.len()];
        super::sparse::multiply(
            self.pattern.as_ref(),
            &self.mass,
            &state.v,
            &mut mass_times_v,
        );
        let kinetic = 0.5
            * state
                .v
                .iter()
                .zip(&mass_times_v)
                .map(|(v, m)| v * m)
                .sum::<f64>();
        kinetic + self.potential_energy(&state.q)
    }

    fn refresh_dropper_status(&mut self) -> bool {
        self.refresh_dropper_status_at(None)
    }

    /// Taut/slack bits of the droppers for unknowns `u` (or the current configuration):
    /// reads only the droppers' own coordinates, without scattering all of `u`.
    fn refresh_dropper_status_at(&mut self, u: Option<&[f64]>) -> bool {
        let mesh = &self.assembly.mesh;
        let configuration = &self.configuration;
        let value = |c: CoordId| match (u, mesh.dof(c)) {
            (Some(u), Some(d)) => u[d.0],
            _ => configuration[c.0],
        };
        let mut changed = false;
        for ((d, kernel), mask) in mesh
            .droppers
            .iter()
            .zip(self.assembly.dropper_kernels())
            .zip(self.dropper_taut.iter_mut())
        {
            let ids = mesh.ancf_coordinates(d.nodes);
            let e = SVector::<f64, 12>::from_fn(|i, _| value(ids[i]));
            let taut = kernel.is_taut(&e);
            changed |= taut != *mask;
            *mask = taut;
        }
        changed
    }

    /// Dropper status at the last active-set update (`true` = taut).
    pub fn dropper_taut(&self) -> &[bool] {
        &self.dropper_taut
    }
}

/// Compressed-column slot of every assembly triplet, rebuilt from the public layout of
/// [`crate::assembly::Pattern`] (elements, ground springs, point masses, one diagonal per
/// unknown) and checked against `Pattern::matrix`.
fn triplet_map(
    assembly: &Assembly,
    csc: SymbolicSparseColMatRef<'_, usize>,
) -> Result<Vec<usize>, StepError> {
    let mesh = &assembly.mesh;
    let layout = assembly.pattern();
    let n = assembly.dof_count();
    let count = assembly.value_count();
    let mut pairs: Vec<Option<(usize, usize)>> = vec![None; count];
    let dof = |c: CoordId| mesh.dof(c).map(|d| d.0);
    let mut element_ids: Vec<Vec<CoordId>> = Vec::new();
    element_ids.extend(
        mesh.beams
            .iter()
            .map(|b| mesh.ancf_coordinates(b.nodes).to_vec()),
    );
    element_ids.extend(
        mesh.droppers
            .iter()
            .map(|d| mesh.ancf_coordinates(d.nodes).to_vec()),
    );
    element_ids.extend(
        mesh.steady_arms
            .iter()
            .map(|s| mesh.truss_coordinates(s.nodes).to_vec()),
    );
    for (slot, ids) in element_ids.iter().enumerate() {
        for (a, b, s) in layout.element_slots(slot) {
            pairs[s] = dof(ids[a]).zip(dof(ids[b]));
        }
    }
    for (i, spring) in mesh.springs.iter().enumerate() {
        let s = layout.spring_slot(i);
        if s != usize::MAX {
            pairs[s] = dof(spring.coordinate).map(|d| (d, d));
        }
    }
    for (i, (node, _)) in mesh.point_masses.iter().enumerate() {
        for axis in 0..3 {
            if let Some(s) = layout.point_mass_slot(i, axis) {
                pairs[s] = dof(mesh.nodes[node.0].position[axis]).map(|d| (d, d));
            }
        }
    }
    for d in 0..n {
        pairs[count - n + d] = Some((d, d));
    }
    let col_ptr = csc.col_ptr();
    let row_idx = csc.row_idx();
    let map = pairs
        .iter()
        .enumerate()
        .map(|(k, pair)| {
            let (row, col) =
                pair.ok_or_else(|| mismatch(format!("assembly triplet {k} is unmapped")))?;
            let rows = &row_idx[col_ptr[col]..col_ptr[col + 1]];
            rows.binary_search(&row)
                .map(|i| col_ptr[col] + i)
                .map_err(|_| mismatch(format!("entry ({row}, {col}) missing from the pattern")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    // Check the map on distinct values against the assembly's own summation.
    let probe: Vec<f64> = (0..count)
        .map(|k| ((k * 7919) % 1009) as f64 + 0.5)
        .collect();
    let mut mine = vec![0.0; row_idx.len()];
    for (k, &s) in map.iter().enumerate() {
        mine[s] += probe[k];
    }
    let theirs = layout.matrix(&probe);
    if theirs.val().len() != mine.len()
        || theirs
            .val()
            .iter()
            .zip(&mine)
            .any(|(a, b)| (a - b).abs() > 1e-9 * a.abs().max(1.0))
    {
        return Err(mismatch(
            "assembly triplet layout changed: map check failed",
        ));
    }
    Ok(map)
}

impl DynamicSystem for StructureSystem<'_> {
    fn dof_count(&self) -> usize {
        self.assembly.dof_count()
    }

    fn pattern(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.pattern.as_ref()
    }

    fn mass_values(&self, values: &mut [f64]) {
        values.copy_from_slice(&self.mass);
    }

    fn force(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        force: &mut [f64],
        tangent: Option<&mut [f64]>,
    ) {
        self.assembly.scatter_unknowns(q, &mut self.configuration);
        match tangent {
            Some(values) => {
                self.assembly.internal_force_into(
                    &self.configuration,
                    force,
                    Some(&mut self.triplet_values),
                );
                values.fill(0.0);
                for (value, &slot) in self.triplet_values.iter().zip(&self.csc_slot_of_triplet) {
                    values[slot] += value;
                }
            }
            None if self.parallel_elements && rayon::current_num_threads() > 1 => self
                .assembly
                .internal_force_parallel_into(&self.configuration, force, &mut self.element_forces),
            None => self
                .assembly
                .internal_force_into(&self.configuration, force, None),
        }
        let mesh = &self.assembly.mesh;
        for s in &mesh.springs {
            if let Some(d) = mesh.dof(s.coordinate) {
                force[d.0] += s.damping * v[d.0];
            }
        }
        for (f, c) in force.iter_mut().zip(&self.constant_load) {
            *f -= c;
        }
        for i in 0..self.loads.len() {
            let load = self.loads[i];
            let Some(point) = self.contact_wire_point(load.position(t)) else {
                continue;
            };
            let (ids, _) = self.element_coordinates(point.element);
            let l0 = mesh.beams[point.element.0].l0;
            let nodal = shape::point_force(point.xi, l0, &load.force);
            for (id, value) in ids.iter().zip(nodal.iter()) {
                if let Some(d) = mesh.dof(*id) {
                    force[d.0] -= value;
                }
            }
        }
    }

    fn update_active_set(&mut self, q: &[f64]) -> bool {
        self.refresh_dropper_status_at(Some(q))
    }
}

/// The contact-wire points at one design x ([`StructureSystem::contact_wire_points`]): at
/// most [`WirePointsAt::CAPACITY`] (an overlap has two running wires side by side).
#[derive(Debug, Clone, Copy, Default)]
pub struct WirePointsAt {
    points: [Option<WirePoint>; WirePointsAt::CAPACITY],
}

impl WirePointsAt {
    /// Most contact wires side by side at one x.
    pub const CAPACITY: usize = 4;

    fn push(&mut self, point: WirePoint) {
        if let Some(slot) = self.points.iter_mut().find(|p| p.is_none()) {
            *slot = Some(point);
        }
    }

    /// The points.
    pub fn iter(&self) -> impl Iterator<Item = WirePoint> + '_ {
        self.points.iter().flatten().copied()
    }

    /// No contact wire at this x.
    pub fn is_empty(&self) -> bool {
        self.points[0].is_none()
    }
}
