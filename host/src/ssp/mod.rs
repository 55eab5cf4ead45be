//! The coupled system as an SSP 1.0 package (System Structure and Parameterization, Modelica
//! Association), so that system simulators (OSP libcosim, Ecos, OMSimulator) open it whole.
//!
//! A package (`.ssp`, a zip) holds `SystemStructure.ssd` (components, connectors,
//! connections, default experiment), the FMUs under `resources/`, one `.ssv` parameter set per
//! component under `resources/` and the scenario's line file, if it was given by path.
//!
//! - [`export`]: a scenario → a package: the components, connections and parameter values are
//!   the ones `cosim::run` uses (read from [`crate::plan`], the one table of both);
//! - [`import`]: a package → a [`crate::scenario::Scenario`] that `cosim::run` runs with the
//!   host's masters; a package is refused, with the reason, before anything runs when it breaks
//!   a rule the host relies on ([`model`]), names an FMU it does not contain, connects an
//!   unknown connector, gives a parameter of the wrong type, holds an unsafe zip entry, or is not
//!   coupled the way the host couples a catenary with pantographs.
//!
//! SSP 1.0 has no communication step: it goes into the OSP annotation libcosim reads
//! (`osp:FixedStepAlgorithm/@baseStepSize` in the default experiment) and into our own
//! annotation [`RUN_ANNOTATION`] with what else `contactline run` needs (title, speed, master,
//! hold, analysis section, filter).

pub mod export;
pub mod import;
pub mod model;
mod roles;
mod write;
pub mod xml;

#[cfg(test)]
mod tests;

use std::path::PathBuf;

pub use export::export;
pub use import::{ImportOptions, Imported, import};

/// SSP 1.0 namespace of system structure descriptions.
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// SSP 1.0 common namespace (types, annotations).
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// SSP 1.0 namespace of parameter values.
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// Namespace of the OSP annotations (libcosim).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// Annotation type libcosim reads its algorithm and step from.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// Our annotation type: the run settings SSP 1.0 has no place for.
pub const RUN_ANNOTATION: &str = "org.contactline.run";
/// The system structure file at the package root.
pub const SSD_FILE: &str = "SystemStructure.ssd";
/// Component type of an FMU.
pub const FMU_TYPE: &str = "application/x-fmu-sharedlibrary";
/// Parameter binding type of an `.ssv` file.
pub const SSV_TYPE: &str = "application/x-ssp-parameter-set";
/// Name of every parameter set we write (Ecos applies sets by name).
pub const PARAMETER_SET: &str = "contactline";
/// Folder of the package's FMUs, parameter sets and line file.
pub const RESOURCES: &str = "resources";
/// Largest `.ssd` / `.ssv` read, bytes (ours are a few kB).
pub const MAX_XML_BYTES: u64 = 4 << 20;
/// Largest package unpacked, bytes (4 GiB: a handful of FMUs).
pub const MAX_PACKAGE_BYTES: u64 = 4 << 30;
/// Most bytes a package may unpack to per byte of the package: 32 (its FMUs are stored, its
/// XML compresses about tenfold), with a floor of [`MIN_UNPACKED_CAP_BYTES`]: a 9 MB package
/// may write at most 288 MB to the temporary directory, not 4 GiB.
pub const MAX_EXPANSION_RATIO: u64 = 32;
/// The unpacked-size cap of a small package: 64 MiB.
pub const MIN_UNPACKED_CAP_BYTES: u64 = 64 << 20;

/// The unpacked-size cap of a package of `package_bytes`.
pub fn unpacked_cap(package_bytes: u64) -> u64 {
    package_bytes
        .saturating_mul(MAX_EXPANSION_RATIO)
        .clamp(MIN_UNPACKED_CAP_BYTES, MAX_PACKAGE_BYTES)
}

/// Why a package cannot be written or read.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// A file cannot be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The archive is not a zip, or holds an unsafe entry (absolute path, `..`, link).
    #[error("package {path}: {source}")]
    Archive {
        /// The package.
        path: PathBuf,
        /// What is wrong.
        source: Box<contactline_engine::fmi::archive::ArchiveError>,
    },
    /// A file the package needs is not in it.
    #[error("{what} is not in the package: {name}")]
    Missing {
        /// What it is ("the FMU of component 'x'", ...).
        what: String,
        /// Its path inside the package.
        name: String,
    },
    /// Malformed XML.
    #[error("{file}: {message}")]
    Xml {
        /// The file inside the package.
        file: String,
        /// What is malformed.
        message: String,
    },
    /// A rule of SSP 1.0 the host relies on is broken.
    #[error("{file}: {place}: {problem}")]
    Invalid {
        /// The file inside the package.
        file: String,
        /// The element.
        place: String,
        /// The rule and what breaks it.
        problem: String,
    },
    /// A component's connector or parameter does not fit its FMU.
    #[error("component '{component}': {problem}")]
    Component {
        /// The component.
        component: String,
        /// What does not fit.
        problem: String,
    },
    /// The system is not the catenary-with-pantographs coupling the host runs.
    #[error(
        "the package is not coupled the way contactline couples a catenary with pantographs: {0}"
    )]
    Coupling(String),
    /// Something the run needs is not in the package and not given on the command line.
    #[error("{0}")]
    Unspecified(String),
    /// Loading the scenario's FMUs for the export failed.
    #[error(transparent)]
    Run(Box<crate::cosim::RunError>),
    /// The resulting scenario is inconsistent.
    #[error(transparent)]
    Scenario(Box<crate::scenario::ScenarioError>),
}

impl From<crate::cosim::RunError> for SspError {
    fn from(e: crate::cosim::RunError) -> Self {
        SspError::Run(Box::new(e))
    }
}

impl From<crate::scenario::ScenarioError> for SspError {
    fn from(e: crate::scenario::ScenarioError) -> Self {
        SspError::Scenario(Box::new(e))
    }
}

/// Name of a filter as in scenario files.
pub fn filter_name(filter: crate::stats::band::FilterKind) -> &'static str {
    match filter {
        crate::stats::band::FilterKind::Butterworth => "butterworth",
        crate::stats::band::FilterKind::BrickWall => "brick-wall",
    }
}
