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
    /// No built-in line of that name and no such file.
    #[error("unknown line `{name}`: not a built-in line ({known}) and not a file")]
    Unknown {
        /// Requested name.
        name: String,
        /// Comma-separated built-in names.
        known: String,
    },
}
