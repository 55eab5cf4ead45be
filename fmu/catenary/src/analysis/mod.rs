//! Static analysis of a line: mesh, form-finding (or plain equilibrium), then pre-sag,
//! elasticity and dropper forces. The `contactline statics` command and the tests use it.
//!
//! Entry point: [`StaticAnalysis::run`].
//!
//! ```
//! let line = catenary::line::builtin_line("single-wire").unwrap();
//! let analysis = catenary::analysis::StaticAnalysis::run(&line).unwrap();
//! let mid = analysis.contact_wire_height(30.0).unwrap();
//! assert!((mid + 0.2856).abs() < 1e-3); // the oracle sag
//! ```

mod reference;
mod table;

pub use reference::ReferencePoint;
pub use table::{StaticTable, TableRow};

use crate::assembly::{Assembly, AssemblyError, LoadCase};
use crate::formfind::{FormFindError, FormFindOptions, FormFindReport, form_find};
use crate::line::Line;
use crate::mesh::{MeshError, WireKind, mesh_line};
use crate::statics::{
    NewtonOptions, NewtonReport, StaticsError, elasticity_tangent, solve_equilibrium,
};

/// The static analysis failed.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    /// Meshing failed.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// Element construction failed.
    #[error(transparent)]
    Assembly(#[from] AssemblyError),
    /// Form-finding failed.
    #[error("{origin}: {source}")]
    FormFind {
        /// Line origin.
        origin: String,
        /// Cause.
        source: FormFindError,
    },
    /// Equilibrium failed.
    #[error("{origin}: {source}")]
    Statics {
        /// Line origin.
        origin: String,
        /// Cause.
        source: StaticsError,
    },
}

/// Pre-sag and elasticity at one point of the contact wire.
#[derive(Debug, Clone, PartialEq)]
pub struct PointResult {
    /// `support` or `d1`..`d9`.
    pub name: String,
    /// Design x (m).
    pub x: f64,
    /// Design pre-sag (m).
    pub design_pre_sag: f64,
    /// Computed pre-sag in equilibrium (m, downward positive).
    pub pre_sag: f64,
    /// Elasticity (m/N), tangent at equilibrium.
    pub elasticity: f64,
}

/// A solved static state of a line.
#[derive(Debug, Clone)]
pub struct StaticAnalysis {
    /// Assembled model (form-found lengths).
    pub assembly: Assembly,
    /// Equilibrium configuration (all coordinates).
    pub q: Vec<f64>,
    /// Form-finding report, if run.
    pub form_finding: Option<FormFindReport>,
    /// Plain Newton report, if form-finding was off.
    pub newton: Option<NewtonReport>,
    /// Index of the central span.
    pub central_span: usize,
    /// x of every support (m).
    pub support_x: Vec<f64>,
}

impl StaticAnalysis {
    /// Meshes `line`, then runs form-finding (if the line asks for it) or a plain static
    /// solve with gravity in 5 load steps.
    ///
    /// # Errors
    /// [`AnalysisError`] saying which stage failed and why.
    pub fn run(line: &Line) -> Result<Self, AnalysisError> {
        let mut assembly = Assembly::try_new(mesh_line(line)?)?;
        let mut q = assembly.mesh.reference.clone();
        let (mut form_finding, mut newton) = (None, None);
        if line.form_finding && !assembly.mesh.height_targets.is_empty() {
            form_finding = Some(
                form_find(&mut assembly, &mut q, FormFindOptions::default()).map_err(|source| {
                    AnalysisError::FormFind {
                        origin: line.origin.clone(),
                        source,
                    }
                })?,
            );
        } else {
            let options = NewtonOptions {
                load_steps: 5,
                ..Default::default()
            };
            newton = Some(
                solve_equilibrium(&assembly, &mut q, LoadCase::default(), None, options).map_err(
                    |source| AnalysisError::Statics {
                        origin: line.origin.clone(),
                        source,
                    },
                )?,
            );
        }
        Ok(Self {
            assembly,
            q,
            form_finding,
            newton,
            central_span: line.central_span(),
            support_x: line.supports.iter().map(|s| s.x).collect(),
        })
    }

    /// Height of the (running) contact wire at design x (m).
    pub fn contact_wire_height(&self, x: f64) -> Option<f64> {
        let mesh = &self.assembly.mesh;
        mesh.contact_wire_at(x, &self.q)
            .map(|p| mesh.position_of(p, &self.q).z)
    }

    /// Support and dropper points of span `span` with pre-sag and elasticity.
    ///
    /// # Errors
    /// [`AnalysisError::Statics`] if the tangent is singular.
    pub fn span_points(&self, span: usize) -> Result<Vec<PointResult>, AnalysisError> {
        let mesh = &self.assembly.mesh;
        // The running contact wire of the span (an overlap span has two): lowest at midspan.
        let midspan = 0.5 * (self.support_x[span] + self.support_x[span + 1]);
        let running = mesh
            .contact_wire_at(midspan, &self.q)
            .map(|w| mesh.wires[mesh.beams[w.element.0].wire].section);
        let points: Vec<_> = mesh
            .contact_points
            .iter()
            .filter(|p| p.span == span && Some(p.section) == running)
            .collect();
        let at: Vec<_> = points
            .iter()
            .map(|p| {
                mesh.contact_wire_points_at(p.x)
                    .into_iter()
                    .find(|w| mesh.wires[mesh.beams[w.element.0].wire].section == p.section)
                    .expect("point on its wire")
            })
            .collect();
        let e = elasticity_tangent(&self.assembly, &self.q, &at).map_err(|source| {
            AnalysisError::Statics {
                origin: "elasticity".into(),
                source,
            }
        })?;
        Ok(points
            .iter()
            .zip(e)
            .map(|(p, e)| PointResult {
                name: p.name.clone(),
                x: p.x,
                design_pre_sag: p.pre_sag,
                pre_sag: p.support_height - self.q[mesh.nodes[p.node.0].position[2].0],
                elasticity: e,
            })
            .collect())
    }

    /// Elasticity (m/N) at `n` evenly spaced x in [x0, x1] on the running contact wire.
    ///
    /// # Errors
    /// [`AnalysisError::Statics`] if the tangent is singular.
    pub fn elasticity_along(
        &self,
        x0: f64,
        x1: f64,
        n: usize,
    ) -> Result<Vec<(f64, f64)>, AnalysisError> {
        let mesh = &self.assembly.mesh;
        let xs: Vec<f64> = (0..n)
            .map(|i| x0 + (x1 - x0) * i as f64 / (n - 1).max(1) as f64)
            .collect();
        let at: Vec<_> = xs
            .iter()
            .filter_map(|&x| mesh.contact_wire_at(x, &self.q))
            .collect();
        let e = elasticity_tangent(&self.assembly, &self.q, &at).map_err(|source| {
            AnalysisError::Statics {
                origin: "elasticity".into(),
                source,
            }
        })?;
        Ok(xs.into_iter().zip(e).collect())
    }

    /// Node heights (x, z) of every wire, per wire kind, in the equilibrium.
    pub fn wire_profiles(&self) -> Vec<(WireKind, Vec<(f64, f64)>)> {
        let mesh = &self.assembly.mesh;
        mesh.wires
            .iter()
            .map(|w| {
                let mut pts = Vec::with_capacity(w.elements.len() + 1);
                for (k, e) in w.elements.iter().enumerate() {
                    let [a, b] = mesh.beams[e.0].nodes;
                    if k == 0 {
                        let n = &mesh.nodes[a.0];
                        pts.push((self.q[n.position[0].0], self.q[n.position[2].0]));
                    }
                    let n = &mesh.nodes[b.0];
                    pts.push((self.q[n.position[0].0], self.q[n.position[2].0]));
                }
                (w.kind, pts)
            })
            .collect()
    }

    /// Axial force (N, tension positive) at the middle of every dropper.
    pub fn dropper_forces(&self) -> Vec<f64> {
        let mesh = &self.assembly.mesh;
        mesh.droppers
            .iter()
            .zip(self.assembly.dropper_kernels())
            .map(|(d, k)| {
                let ids = mesh.ancf_coordinates(d.nodes);
                let e = nalgebra::SVector::<f64, 12>::from_fn(|i, _| self.q[ids[i].0]);
                k.axial_force(&e, 0.5)
            })
            .collect()
    }
}
