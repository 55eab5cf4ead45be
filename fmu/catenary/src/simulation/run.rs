//! [`CatenarySimulation`]: an owned, steppable catenary with its collectors.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::config::{CatenaryModel, SimulationConfig, SimulationError};
use crate::analysis::StaticAnalysis;
use crate::assembly::{Assembly, LoadCase};
use crate::contact::{Collector, CollectorLaw, ContactOutput, ContactSystem};
use crate::coupling::MonolithicPantograph;
use crate::dynamics::{
    DynamicState, DynamicSystem, FactorizationOrigin, StageTimers, StepReport, Stepper,
    StructureSystem,
};
use crate::linearised::LinearisedStepper;
use crate::mesh::WireKind;
use crate::statics::{NewtonOptions, solve_equilibrium};

/// Head position and velocity at the start of a step (co-simulation inputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeadInput {
    /// Head displacement from the static position (m, up positive).
    pub position: f64,
    /// Head velocity (m/s).
    pub velocity: f64,
}

/// What reproduces a run from a given time (the FMU state).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationState {
    /// Catenary state.
    pub dynamic: DynamicState,
    /// Collector laws of the last step.
    pub laws: Vec<CollectorLaw>,
    /// Contact outputs at `dynamic.t`.
    pub outputs: Vec<ContactOutput>,
    /// The nonlinear model's factorisation in use, with the collector laws it was taken
    /// under (`None`: none to reuse, or the linearised model, whose factorisation is fixed).
    #[serde(default)]
    pub factorization: Option<(FactorizationOrigin, Vec<CollectorLaw>)>,
    /// The split model's nonlinear remainder the next step starts from (`None`: another
    /// model, or evaluated afresh at the state).
    #[serde(default)]
    pub remainder: Option<Vec<f64>>,
}

/// The integrator of the chosen [`CatenaryModel`].
enum Integrator {
    Nonlinear(Box<Stepper>),
    Linearised(Box<LinearisedStepper>),
}

/// An owned catenary simulation (see the [module docs](super)).
pub struct CatenarySimulation {
    /// The catenary with its collectors; owns the assembly.
    system: ContactSystem<'static>,
    integrator: Integrator,
    model: CatenaryModel,
    state: DynamicState,
    /// Collector laws of the step that took the nonlinear model's factorisation in use.
    factor_laws: Vec<CollectorLaw>,
    support_x: Vec<f64>,
    support_static_height: Vec<f64>,
    /// First and last design x of the contact wires (m).
    contact_wire_extent: (f64, f64),
    dt: f64,
}

impl CatenarySimulation {
    /// Builds the line, its static equilibrium under the static contact forces and the stepper.
    ///
    /// # Errors
    /// [`SimulationError`] naming the bad parameter or the stage that failed.
    pub fn try_new(config: &SimulationConfig) -> Result<Self, SimulationError> {
        config.validate()?;
        let analysis = StaticAnalysis::run(&config.line)?;
        let StaticAnalysis {
            assembly, mut q, ..
        } = analysis;
        let mesh = &assembly.mesh;
        let extent = contact_wire_extent(&assembly);
        let mut extra = vec![0.0; assembly.dof_count()];
        for (i, p) in config.pantographs.iter().enumerate() {
            let Some(point) = mesh.contact_wire_at(p.x0, &q) else {
                let (first, last) = extent;
                return Err(SimulationError::Pantograph {
                    index: i + 1,
                    message: format!(
                        "start position {} m is outside the contact wire ({first} m to {last} m)",
                        p.x0
                    ),
                });
            };
            let load = assembly.point_load(point, Vector3::new(0.0, 0.0, p.static_force));
            extra.iter_mut().zip(&load).for_each(|(e, l)| *e += l);
        }
        // A static force next to a dropper can leave that dropper at its slack/taut switch,
        // where Newton stalls at a few 1e-2 N (NewtonOptions::stalled_residual_tolerance).
        // Accept what the first dynamic step accepts anyway: its absolute tolerance plus its
        // relative one times the static forces. The stall does not depend on the dynamics'
        // tolerance, so a tighter one (the tight reference) accepts at least what the default
        // does; its first steps then converge to the tight tolerance from there.
        let total_static_force: f64 = config.pantographs.iter().map(|p| p.static_force).sum();
        let relative = config
            .dynamics
            .relative_tolerance
            .max(crate::parameters::NEWTON_RELATIVE_TOLERANCE.default);
        let options = NewtonOptions {
            stalled_residual_tolerance: config.dynamics.residual_tolerance
                + relative * total_static_force,
            ..NewtonOptions::default()
        };
        solve_equilibrium(
            &assembly,
            &mut q,
            LoadCase::default(),
            Some(&extra),
            options,
        )?;
        let support_x: Vec<f64> = config.line.supports.iter().map(|s| s.x).collect();
        let support_static_height = support_x
            .iter()
            .map(|&x| {
                mesh.contact_wire_at(x, &q)
                    .map_or(f64::NAN, |p| mesh.position_of(p, &q).z)
            })
            .collect();
        let collectors = config
            .pantographs
            .iter()
            .map(|p| {
                let z = mesh
                    .contact_wire_at(p.x0, &q)
                    .map_or(0.0, |pt| mesh.position_of(pt, &q).z);
                Collector {
                    x0: p.x0,
                    speed: config.speed,
                    static_height: z + p.static_force / config.contact_stiffness,
                    law: CollectorLaw::STATIC,
                }
            })
            .collect();
        let mut structure = StructureSystem::try_new_owned(assembly, LoadCase::default(), &q)?;
        structure.set_parallel_elements(config.parallel_elements);
        let mut system = ContactSystem::new(structure, collectors, config.contact_stiffness);
        let mut state = DynamicState::at_rest(0.0, system.structure().unknowns_of(&q));
        let integrator = match config.model {
            CatenaryModel::Nonlinear => Integrator::Nonlinear(Box::new(Stepper::try_new(
                &mut system,
                config.dynamics,
                &mut state,
            )?)),
            CatenaryModel::Linearised | CatenaryModel::Split => {
                Integrator::Linearised(Box::new(LinearisedStepper::try_new_with(
                    &mut system,
                    config.dynamics,
                    &mut state,
                    config.model == CatenaryModel::Split,
                )?))
            }
        };
        system.evaluate_contacts(0.0, &state.q);
        Ok(Self {
            system,
            integrator,
            model: config.model,
            state,
            factor_laws: Vec::new(),
            support_x,
            support_static_height,
            contact_wire_extent: extent,
            dt: config.dynamics.dt,
        })
    }

    /// The system, the linearised stepper (if that model runs) and the state, for tests.
    #[cfg(test)]
    pub(crate) fn linearised_parts(
        &mut self,
    ) -> (
        &mut ContactSystem<'static>,
        Option<&mut LinearisedStepper>,
        &mut DynamicState,
    ) {
        let stepper = match &mut self.integrator {
            Integrator::Linearised(s) => Some(&mut **s),
            Integrator::Nonlinear(_) => None,
        };
        (&mut self.system, stepper, &mut self.state)
    }

    /// The catenary model being integrated.
    pub fn model(&self) -> CatenaryModel {
        self.model
    }

    /// Internal time step (s).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// Number of unknowns.
    pub fn dof_count(&self) -> usize {
        self.state.q.len()
    }

    /// Number of pantographs.
    pub fn pantograph_count(&self) -> usize {
        self.system.collectors().len()
    }

    /// Contact outputs per pantograph at the current time.
    pub fn contacts(&self) -> &[ContactOutput] {
        self.system.outputs()
    }

    /// Cumulative per-stage wall time of the integrator since creation.
    pub fn timers(&self) -> &StageTimers {
        match &self.integrator {
            Integrator::Nonlinear(s) => s.timers(),
            Integrator::Linearised(s) => s.timers(),
        }
    }

    /// Support positions (m).
    pub fn support_positions(&self) -> &[f64] {
        &self.support_x
    }

    /// Uplift of the contact wire at each support from the static equilibrium (m, up positive).
    pub fn support_uplifts(&mut self) -> Vec<f64> {
        let structure = self.system.structure_mut();
        structure.configuration_of(&self.state.q);
        self.support_x
            .iter()
            .zip(&self.support_static_height)
            .map(|(&x, &z0)| {
                structure
                    .contact_wire_point(x)
                    .map_or(0.0, |p| structure.position(p).z - z0)
            })
            .collect()
    }

    /// The contact wire at design position `x` in the current configuration: its position
    /// (m; the `x` component minus the design x is the longitudinal displacement of the
    /// material point a collector at `x` touches) and its axial strain $|\mathbf r'| - 1$
    /// there (the axial force is EA times it); None off the contact wire. A probe of the wave
    /// field: longitudinal waves run far ahead of the transverse ones.
    pub fn contact_wire_probe(&mut self, x: f64) -> Option<(Vector3<f64>, f64)> {
        let structure = self.system.structure_mut();
        let configuration = structure.configuration_of(&self.state.q).to_vec();
        let point = structure.contact_wire_point(x)?;
        let mesh = &structure.assembly().mesh;
        let e = mesh.beam_coordinates(point.element, &configuration);
        let l0 = mesh.beams[point.element.0].l0;
        let strain = crate::element::shape::slope(&e, point.xi, l0).norm() - 1.0;
        Some((structure.position(point), strain))
    }

    /// One step of `dt` with each head extrapolated linearly from its position and velocity
    /// at the start of the step.
    ///
    /// # Errors
    /// [`SimulationError`] for a wrong input count, a non-finite input or a failed step
    /// (the state is unchanged then).
    pub fn step_extrapolated(
        &mut self,
        heads: &[HeadInput],
    ) -> Result<StepReport, SimulationError> {
        self.set_head_inputs(self.state.t, heads)?;
        self.step_once()
    }

    /// Anchors each head's linear extrapolation at time `t0` (the start of a communication
    /// step that may span several internal steps).
    ///
    /// # Errors
    /// As [`Self::step_extrapolated`].
    pub fn set_head_inputs(&mut self, t0: f64, heads: &[HeadInput]) -> Result<(), SimulationError> {
        let count = self.pantograph_count();
        if heads.len() != count {
            return Err(SimulationError::Count {
                given: heads.len(),
                expected: count,
            });
        }
        for (i, h) in heads.iter().enumerate() {
            for (name, value) in [("head_position", h.position), ("head_velocity", h.velocity)] {
                if !value.is_finite() {
                    return Err(SimulationError::NonFiniteInput {
                        index: i + 1,
                        name,
                        value,
                    });
                }
            }
        }
        for (c, h) in self.system.collectors_mut().iter_mut().zip(heads) {
            c.law = CollectorLaw {
                t0,
                position: h.position,
                velocity: h.velocity,
                compliance: 0.0,
            };
        }
        Ok(())
    }

    /// First and last design x of the contact wires (m): where a pantograph may be.
    pub fn contact_wire_extent(&self) -> (f64, f64) {
        self.contact_wire_extent
    }

    /// Checks that every pantograph is still on the contact wire at time `t`.
    ///
    /// # Errors
    /// [`SimulationError::LeavesLine`] for the first one that is not.
    pub fn check_on_line(&self, t: f64) -> Result<(), SimulationError> {
        let (first, last) = self.contact_wire_extent;
        for (i, c) in self.system.collectors().iter().enumerate() {
            let x = c.x(t);
            if !(x >= first - EXTENT_TOLERANCE && x <= last + EXTENT_TOLERANCE) {
                return Err(SimulationError::LeavesLine {
                    index: i + 1,
                    t,
                    x,
                    first,
                    last,
                });
            }
        }
        Ok(())
    }

    /// One internal step with the collector laws as they are.
    ///
    /// # Errors
    /// [`SimulationError::LeavesLine`] if a pantograph would end the step off the contact
    /// wire (a contact force of 0 there would be a silent wrong result);
    /// [`SimulationError::StepFailed`]. The state is unchanged then.
    pub fn step_once(&mut self) -> Result<StepReport, SimulationError> {
        self.check_on_line(self.state.t + self.dt)?;
        let step = match &mut self.integrator {
            Integrator::Nonlinear(s) => s.step(&mut self.system, &mut self.state),
            Integrator::Linearised(s) => s.step(&mut self.system, &mut self.state),
        };
        let report = step.map_err(|source| SimulationError::StepFailed {
            source,
            dt: self.dt,
        })?;
        if report.factorizations > 0 {
            self.factor_laws.clear();
            self.factor_laws
                .extend(self.system.collectors().iter().map(|c| c.law));
        }
        self.system.evaluate_contacts(self.state.t, &self.state.q);
        Ok(report)
    }

    /// One step solved together with in-process pantographs (one per collector, in order).
    ///
    /// # Errors
    /// [`SimulationError`] for a wrong count or a failed step of either model.
    pub fn step_monolithic(
        &mut self,
        pantographs: &mut [&mut dyn MonolithicPantograph],
    ) -> Result<StepReport, SimulationError> {
        let count = self.pantograph_count();
        if pantographs.len() != count {
            return Err(SimulationError::Count {
                given: pantographs.len(),
                expected: count,
            });
        }
        let t_new = self.state.t + self.dt;
        for (i, (c, p)) in self
            .system
            .collectors_mut()
            .iter_mut()
            .zip(pantographs.iter_mut())
            .enumerate()
        {
            let response =
                p.step_response(self.dt)
                    .map_err(|message| SimulationError::PantographModel {
                        index: i + 1,
                        message,
                    })?;
            c.law = CollectorLaw {
                t0: t_new,
                position: response.free_position,
                velocity: 0.0,
                compliance: response.compliance,
            };
        }
        let report = self.step_once()?;
        for (i, (p, out)) in pantographs
            .iter_mut()
            .zip(self.system.outputs())
            .enumerate()
        {
            p.advance(self.dt, out.force)
                .map_err(|message| SimulationError::PantographModel {
                    index: i + 1,
                    message,
                })?;
        }
        Ok(report)
    }

    /// Snapshot of everything that determines the continuation.
    pub fn save_state(&self) -> SimulationState {
        SimulationState {
            dynamic: self.state.clone(),
            laws: self.system.collectors().iter().map(|c| c.law).collect(),
            outputs: self.system.outputs().to_vec(),
            factorization: match &self.integrator {
                Integrator::Nonlinear(s) => s
                    .factorization_origin()
                    .map(|o| (o.clone(), self.factor_laws.clone())),
                Integrator::Linearised(_) => None,
            },
            remainder: match &self.integrator {
                Integrator::Linearised(s) => s.remainder_start().map(<[f64]>::to_vec),
                Integrator::Nonlinear(_) => None,
            },
        }
    }

    /// Restores a snapshot of [`Self::save_state`] (rollback).
    ///
    /// # Errors
    /// [`SimulationError::State`] if it does not fit this simulation.
    pub fn restore_state(&mut self, saved: &SimulationState) -> Result<(), SimulationError> {
        if saved.dynamic.q.len() != self.state.q.len()
            || saved.laws.len() != self.pantograph_count()
        {
            return Err(SimulationError::State(format!(
                "{} unknowns and {} pantographs, expected {} and {}",
                saved.dynamic.q.len(),
                saved.laws.len(),
                self.state.q.len(),
                self.pantograph_count()
            )));
        }
        if let Some((_, laws)) = &saved.factorization
            && laws.len() != self.pantograph_count()
        {
            return Err(SimulationError::State(format!(
                "factorisation laws for {} pantographs, expected {}",
                laws.len(),
                self.pantograph_count()
            )));
        }
        self.state = saved.dynamic.clone();
        if let Integrator::Linearised(stepper) = &mut self.integrator {
            stepper.set_remainder_start(saved.remainder.as_deref());
        }
        if let Integrator::Nonlinear(stepper) = &mut self.integrator {
            // The factorisation the original run would reuse, rebuilt under the laws it was
            // taken with: modified Newton then continues bit for bit.
            match &saved.factorization {
                Some((origin, laws)) => {
                    for (c, law) in self.system.collectors_mut().iter_mut().zip(laws) {
                        c.law = *law;
                    }
                    stepper.restore_factorization(&mut self.system, Some(origin))?;
                    self.factor_laws.clone_from(laws);
                }
                None => stepper.invalidate_factorization(),
            }
        }
        for (c, law) in self.system.collectors_mut().iter_mut().zip(&saved.laws) {
            c.law = *law;
        }
        self.system.evaluate_contacts(self.state.t, &self.state.q);
        self.system.update_active_set(&self.state.q);
        Ok(())
    }
}

/// How far past the ends of the contact wire a pantograph may be (m): time accumulated
/// over many steps lands a pantograph driven exactly to the last support a few ulps beyond it.
/// [`crate::mesh::Mesh::contact_wire_points_at`] and the contact search of the dynamics accept
/// the same margin.
const EXTENT_TOLERANCE: f64 = crate::mesh::CONTACT_WIRE_END_TOLERANCE;

fn contact_wire_extent(assembly: &Assembly) -> (f64, f64) {
    let mesh = &assembly.mesh;
    let mut range = (f64::INFINITY, f64::NEG_INFINITY);
    for wire in mesh.wires.iter().filter(|w| w.kind == WireKind::Contact) {
        for e in &wire.elements {
            for n in mesh.beams[e.0].nodes {
                range.0 = range.0.min(mesh.nodes[n.0].x);
                range.1 = range.1.max(mesh.nodes[n.0].x);
            }
        }
    }
    range
}
