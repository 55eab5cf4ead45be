//! Multibody pantograph: a planar four-bar frame with one degree of freedom (the rising angle
//! α of the lower arm) carrying a collector head on a spring and damper (second degree of
//! freedom $z_h$), after Yang et al. (2021) §2.2, Figure 2.
//!
//! The entry point is [`MultibodyPantograph`]. Modules, each using only those above it:
//! [`jet`] (exact α-derivatives) → [`parameters`] → [`kinematics`] (closed-form loop closure)
//! → [`equations`] (Lagrange equations) → [`statics`] (working angle, $M_0$) →
//! [`linearisation`] (modes, equivalent lumped parameters) → [`integrator`] (RK4) →
//! [`model`] (time stepping). The FMI adapter is the crate `pantograph-multibody-fmu`
//! (fmu/pantograph-multibody-fmu). The derivation is in `docs/pantograph-multibody.md`.

#![warn(missing_docs)]

pub mod equations;
pub mod integrator;
pub mod jet;
pub mod kinematics;
pub mod linearisation;
pub mod model;
pub mod parameters;
pub mod statics;

pub use equations::{PantographState, Preload};
pub use linearisation::{Linearisation, LumpedEquivalent};
pub use model::{MAX_SUBSTEPS_PER_STEP, ModelError, MultibodyPantograph, Snapshot, StepError};
pub use parameters::{PantographParameters, ParameterError};
pub use statics::StaticSetup;
