//! The importer's error type: every variant names the FMU (file or instance) and the problem.

use std::path::PathBuf;

use super::archive::ArchiveError;
use super::model_description::ModelDescriptionError;

/// Anything that can go wrong loading or driving an FMU.
#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    /// The FMU file does not exist or cannot be opened.
    #[error("FMU {path}: cannot open: {source}")]
    Open {
        /// The FMU file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The archive is not a zip file, is corrupt or unsafe.
    #[error("FMU {path}: {source}")]
    Archive {
        /// The FMU file.
        path: PathBuf,
        /// What is wrong with the archive.
        source: ArchiveError,
    },
    /// `modelDescription.xml` is missing or invalid.
    #[error("FMU {path}: modelDescription.xml: {source}")]
    ModelDescription {
        /// The FMU file.
        path: PathBuf,
        /// What is wrong with it.
        source: ModelDescriptionError,
    },
    /// The FMU has no binary for this platform.
    #[error("FMU {path}: no binary for this platform: expected {expected} ({platform})")]
    MissingBinary {
        /// The FMU file.
        path: PathBuf,
        /// Path inside the archive that was looked for.
        expected: String,
        /// The platform folder name.
        platform: &'static str,
    },
    /// The binary resolves to a file outside the unpacked FMU.
    #[error("FMU {path}: {library} resolves to a file outside the unpacked FMU; not loaded")]
    OutsideArchive {
        /// The FMU file.
        path: PathBuf,
        /// The library path inside the archive that was looked for.
        library: String,
    },
    /// This host platform has no FMI platform folder.
    #[error("FMU {path}: this host platform has no FMI {version} binary folder")]
    UnsupportedPlatform {
        /// The FMU file.
        path: PathBuf,
        /// FMI version text.
        version: &'static str,
    },
    /// The shared library cannot be loaded.
    #[error("FMU {path}: cannot load {library}: {source}")]
    Library {
        /// The FMU file.
        path: PathBuf,
        /// The library inside the unpacked FMU.
        library: String,
        /// The loader error.
        source: libloading::Error,
    },
    /// The shared library lacks a function the host calls.
    #[error("FMU {path}: the binary does not export {function}")]
    MissingFunction {
        /// The FMU file.
        path: PathBuf,
        /// The C function name.
        function: &'static str,
    },
    /// Instantiation returned NULL.
    #[error("FMU {fmu}: {function} returned NULL{log}")]
    Instantiate {
        /// Instance name.
        fmu: String,
        /// The C function.
        function: &'static str,
        /// Last log lines of the FMU, formatted.
        log: String,
    },
    /// A call returned Discard, Error or Fatal (or Warning is not acceptable here).
    #[error("FMU {fmu}: {function} returned {status}{log}")]
    Status {
        /// Instance name.
        fmu: String,
        /// The C function.
        function: &'static str,
        /// Status name.
        status: &'static str,
        /// Last log lines of the FMU, formatted.
        log: String,
    },
    /// A variable name is not in the model description.
    #[error("FMU {fmu}: no variable named '{name}'")]
    UnknownVariable {
        /// Instance or file name.
        fmu: String,
        /// The requested variable.
        name: String,
    },
    /// A value does not fit the variable's type.
    #[error("FMU {fmu}: cannot set '{name}' to {value}: expected {expected}")]
    ValueType {
        /// Instance name.
        fmu: String,
        /// Variable name.
        name: String,
        /// The value given.
        value: String,
        /// What the variable takes.
        expected: String,
    },
    /// The instance is used in the wrong phase (e.g. doStep before initialisation).
    #[error("FMU {fmu}: {function} called while the instance is {phase}")]
    Phase {
        /// Instance name.
        fmu: String,
        /// The operation.
        function: &'static str,
        /// The phase it is in.
        phase: &'static str,
    },
    /// The FMU does not declare the capability to get/set its state.
    #[error("FMU {fmu}: cannot get/set its state (canGetAndSetFMUstate is false)")]
    StateNotSupported {
        /// Instance name.
        fmu: String,
    },
    /// Lengths of value-reference and value slices differ.
    #[error("FMU {fmu}: {function}: {references} value references but {values} values")]
    Length {
        /// Instance name.
        fmu: String,
        /// The operation.
        function: &'static str,
        /// Number of value references.
        references: usize,
        /// Number of values.
        values: usize,
    },
}
