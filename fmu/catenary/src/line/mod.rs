//! Line description: the TOML line file, its validation, and built-in lines.
//!
//! Entry points: [`load_line`] (a path), [`parse_line`] (text), [`builtin_line`] /
//! [`resolve_line`] (the built-in name or a path, as the Catenary FMU parameter `line`).
//! The file format is documented in `docs/line-format.md`. [`estimate_size`] gives the
//! unknowns and memory of a line before it is meshed, [`check_size`] compares them with the
//! line's limits (the mesher calls it first).

mod error;
mod file;
mod limits;
mod model;
mod size;
mod validate;

#[cfg(test)]
mod tests;

pub use error::LineError;
pub use limits::check_size;
pub use model::*;
pub use size::{BASE_BYTES, BYTES_PER_UNKNOWN, SizeEstimate, estimate_size};
pub use validate::{DEFAULT_ELEMENT_LENGTH, MAX_SPANS, MIN_HARD_POINT_SPACING, MIN_SPAN_LENGTH};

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

/// Largest line file read (bytes). The shipped lines are under 10 kB; repetition belongs in
/// `[[spans]] count`, so a larger file is a mistake (or `/dev/zero`), refused before reading.
pub const MAX_LINE_FILE_BYTES: u64 = 1 << 20;

/// Reads and validates a line file.
///
/// Only a regular file (symlinks followed) of at most [`MAX_LINE_FILE_BYTES`] is read: a FIFO
/// would block and a device or an endless file would fill the memory.
///
/// # Errors
/// [`LineError`] naming the file, the key and the problem.
pub fn load_line(path: &Path) -> Result<Line, LineError> {
    let text = read_line_file(path)?;
    parse_line(&text, &path.display().to_string())
}

fn read_line_file(path: &Path) -> Result<String, LineError> {
    use std::io::Read;
    let file = path.display().to_string();
    let read_error = |source| LineError::Read {
        file: file.clone(),
        source,
    };
    // Checked before opening: opening a FIFO for reading blocks until a writer appears.
    let kind = std::fs::metadata(path).map_err(read_error)?.file_type();
    let not_regular = |kind: &str| LineError::NotARegularFile {
        file: file.clone(),
        kind: kind.to_string(),
    };
    if !kind.is_file() {
        return Err(not_regular(file_kind(kind)));
    }
    let handle = std::fs::File::open(path).map_err(read_error)?;
    // Checked again on the opened file: the path may have been replaced in between.
    let kind = handle.metadata().map_err(read_error)?.file_type();
    if !kind.is_file() {
        return Err(not_regular(file_kind(kind)));
    }
    let mut bytes = Vec::new();
    handle
        .take(MAX_LINE_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(read_error)?;
    if bytes.len() as u64 > MAX_LINE_FILE_BYTES {
        return Err(LineError::TooLarge {
            file,
            limit: MAX_LINE_FILE_BYTES,
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        read_error(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        ))
    })
}

fn file_kind(kind: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_fifo() {
            return "a FIFO";
        }
        if kind.is_char_device() || kind.is_block_device() {
            return "a device";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    if kind.is_dir() {
        "a directory"
    } else {
        "a special file"
    }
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
