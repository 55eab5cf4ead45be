//! Errors of reading and validating a line file.

/// A line file could not be read, parsed or validated.
#[derive(Debug, thiserror::Error)]
pub enum LineError {
    /// The file could not be read.
    #[error("{file}: cannot read: {source}")]
    Read {
        /// File path.
        file: String,
        /// Underlying I/O error.
        source: std::io::Error,
    },
    /// The path is not a regular file (a FIFO, a device, a directory).
    #[error("{file}: cannot read: {kind}, not a regular file")]
    NotARegularFile {
        /// File path.
        file: String,
        /// What it is instead.
        kind: String,
    },
    /// The file is larger than [`super::MAX_LINE_FILE_BYTES`].
    #[error("{file}: cannot read: larger than the limit of {limit} bytes for a line file")]
    TooLarge {
        /// File path.
        file: String,
        /// The limit (bytes).
        limit: u64,
    },
    /// The TOML is malformed, has an unknown key or a value of the wrong type.
    #[error("{file}: {message}")]
    Parse {
        /// File path.
        file: String,
        /// Parser message (names the key and line).
        message: String,
    },
    /// A value is out of range or inconsistent with others.
    #[error("{file}: {key}: {problem}")]
    Invalid {
        /// File path.
        file: String,
        /// Dotted key of the offending value, e.g. `wires.contact.tension`.
        key: String,
        /// What is wrong.
        problem: String,
    },
    /// The model of the line would exceed its size limits ([`super::SizeLimits`]).
    #[error(
        "{file}: too large: the model would have {unknowns} unknowns (limit {max_unknowns}) and need about {memory_gib:.2} GiB of memory (limit {max_memory_gib} GiB), estimated before meshing; coarsen the mesh (element_length), shorten the line, or raise the limits in the line file's [limits] table (now limits.max_unknowns = {max_unknowns}, limits.max_memory_gib = {max_memory_gib})"
    )]
    TooBig {
        /// File path.
        file: String,
        /// Estimated unknowns.
        unknowns: u64,
        /// Estimated peak memory (GiB).
        memory_gib: f64,
        /// The unknowns limit.
        max_unknowns: usize,
        /// The memory limit (GiB).
        max_memory_gib: f64,
    },
    /// No built-in line of that name and no such file.
    #[error("unknown line `{name}`: not a built-in line ({known}) and not a file")]
    Unknown {
        /// Requested name.
        name: String,
        /// Comma-separated built-in names.
        known: String,
    },
}
