// The FMUs this workspace ships: one line per FMU. Append a line to add an FMU; everything else
// (`cargo xtask fmus`, `xml`, `test`, the integration tests in tests/ via `include!`) iterates
// over this table. Plain comments only: this file is `include!`d.

/// One FMU: its `modelIdentifier`, the crate whose cdylib is its binary, and the directories
/// (relative to the workspace root) copied into `resources/` and `documentation/`.
#[derive(Debug, Clone, Copy)]
#[allow(dead_code)] // not every includer reads every field
pub struct FmuSpec {
    /// `modelIdentifier` (library name inside the FMU, folder under `modelDescription/`).
    pub model_identifier: &'static str,
    /// Cargo package name of the cdylib.
    pub crate_name: &'static str,
    /// Directory copied to `resources/`, if the model needs files at run time.
    pub resources: Option<&'static str>,
    /// Directory copied to `documentation/` (a readme with the equations and their validation).
    pub documentation: &'static str,
}

/// Every FMU, in build order.
pub const FMUS: &[FmuSpec] = &[
    FmuSpec {
        model_identifier: "PantographLumped",
        crate_name: "pantograph-lumped-fmu",
        resources: None,
        documentation: "fmu/pantograph-lumped-fmu/documentation",
    },
    FmuSpec {
        model_identifier: "PantographMultibody",
        crate_name: "pantograph-multibody-fmu",
        resources: None,
        documentation: "fmu/pantograph-multibody-fmu/documentation",
    },
    FmuSpec {
        model_identifier: "Catenary",
        crate_name: "catenary-fmu",
        resources: None,
        documentation: "fmu/catenary-fmu/documentation",
    },
];
