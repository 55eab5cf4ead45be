//! Line description: the TOML line file, its validation, and built-in lines.
//!
//! Entry points: [`load_line`] (a path), [`parse_line`] (text), [`builtin_line`] /
//! [`resolve_line`] (the built-in name or a path, as the Catenary FMU parameter `line`).
//! The file format is documented in `docs/line-format.md`. [`estimate_size`] gives the
//! unknowns and memory of a line before it is meshed.

mod error;
mod file;
mod model;
mod size;
mod validate;

#[cfg(test)]
mod tests;

pub use error::LineError;
pub use model::*;
pub use size::{BASE_BYTES, BYTES_PER_UNKNOWN, SizeEstimate, estimate_size};

use std::path::Path;

/// Built-in lines: (name, TOML text). These are the files in `examples/lines/`.
pub const BUILTIN_LINES: &[(&str, &str)] = &[
    (
        "en50318",
        include_str!("../../../../examples/lines/en50318.toml"),
    ),
    (
        "single-wire",
        include_str!("../../../../examples/lines/single-wire.toml"),
    ),
];

/// Reads and validates a line file.
///
/// # Errors
/// [`LineError`] naming the file, the key and the problem.
pub fn load_line(path: &Path) -> Result<Line, LineError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| LineError::Read {
        file: file.clone(),
        source,
    })?;
    parse_line(&text, &file)
}

/// Parses and validates line-file text; `origin` names it in messages.
///
/// # Errors
/// [`LineError`] naming the origin, the key and the problem.
pub fn parse_line(text: &str, origin: &str) -> Result<Line, LineError> {
    let raw: file::LineFile = toml::from_str(text).map_err(|e| LineError::Parse {
        file: origin.to_string(),
        message: e.to_string().trim_end().to_string(),
    })?;
    validate::validate(raw, origin)
}

/// A built-in line by name (`en50318`, `single-wire`).
///
/// # Errors
/// [`LineError::Unknown`] if there is no such built-in line.
pub fn builtin_line(name: &str) -> Result<Line, LineError> {
    match BUILTIN_LINES.iter().find(|(n, _)| *n == name) {
        Some((n, text)) => parse_line(text, &format!("built-in line `{n}`")),
        None => Err(LineError::Unknown {
            name: name.to_string(),
            known: BUILTIN_LINES
                .iter()
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", "),
        }),
    }
}

/// A built-in line name or a path to a line file (the FMU's `line` parameter).
///
/// # Errors
/// As [`load_line`] / [`builtin_line`].
pub fn resolve_line(name_or_path: &str) -> Result<Line, LineError> {
    let path = Path::new(name_or_path);
    let looks_like_path = name_or_path.contains(std::path::MAIN_SEPARATOR)
        || path.extension().is_some_and(|e| e == "toml");
    if path.is_file() || looks_like_path {
        load_line(path)
    } else {
        builtin_line(name_or_path)
    }
}
