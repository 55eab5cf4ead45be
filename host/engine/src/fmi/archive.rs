//! Safe extraction of an FMU archive into a directory.
//!
//! Every entry name is checked before anything is written: no absolute paths, no `..`
//! components, no backslashes or NUL bytes, no symbolic links, no encrypted entries. The number
//! of bytes actually inflated is capped (the sizes in the zip headers are not trusted).

use std::fs;
use std::io::{self, Read, Seek, Write};
use std::path::{Component, Path, PathBuf};

/// Default cap on the unpacked size of one FMU, bytes (1 GiB).
pub const DEFAULT_MAX_UNPACKED_BYTES: u64 = 1 << 30;

/// Why an archive is rejected.
#[derive(Debug, thiserror::Error)]
pub enum ArchiveError {
    /// The file is not a readable zip archive.
    #[error("not a valid zip archive: {0}")]
    NotZip(zip::result::ZipError),
    /// An entry cannot be read (corrupt data, bad CRC, unsupported compression).
    #[error("corrupt zip entry '{entry}': {reason}")]
    Corrupt {
        /// Entry name (or index if the name is unreadable).
        entry: String,
        /// What failed.
        reason: String,
    },
    /// An entry name would write outside the extraction directory or is not portable.
    #[error("unsafe zip entry '{entry}': {reason}")]
    UnsafeEntry {
        /// Entry name.
        entry: String,
        /// Why it is unsafe.
        reason: &'static str,
    },
    /// Unpacking would exceed the size cap.
    #[error("unpacked size exceeds the limit of {limit} bytes")]
    TooLarge {
        /// The cap, bytes.
        limit: u64,
    },
    /// Writing the extracted files failed.
    #[error("cannot write {path}: {source}")]
    Write {
        /// File being written.
        path: PathBuf,
        /// The I/O error.
        source: io::Error,
    },
}

/// Checks an entry name and returns its relative path.
fn safe_relative_path(name: &str) -> Result<PathBuf, &'static str> {
    if name.contains('\0') {
        return Err("name contains a NUL byte");
    }
    if name.contains('\\') {
        return Err("name contains a backslash (zip paths use '/')");
    }
    if name.starts_with('/') {
        return Err("absolute path");
    }
    let path = PathBuf::from(name);
    for component in path.components() {
        match component {
            Component::Normal(_) | Component::CurDir => {}
            Component::ParentDir => return Err("path contains '..'"),
            Component::RootDir | Component::Prefix(_) => return Err("absolute path"),
        }
    }
    Ok(path)
}

/// Extracts `reader` (a zip archive) into `destination`, which must exist.
///
/// # Errors
/// [`ArchiveError`] on the first invalid, unsafe or oversized entry; files already written stay
/// inside `destination` (the caller owns and removes it).
pub fn extract<R: Read + Seek>(
    reader: R,
    destination: &Path,
    max_unpacked_bytes: u64,
) -> Result<(), ArchiveError> {
    let mut archive = zip::ZipArchive::new(reader).map_err(ArchiveError::NotZip)?;
    // Validate every name before writing anything.
    let mut entries = Vec::with_capacity(archive.len());
    for index in 0..archive.len() {
        let entry = archive.by_index(index).map_err(|e| ArchiveError::Corrupt {
            entry: format!("#{index}"),
            reason: e.to_string(),
        })?;
        let name = entry
            .name()
            .map_err(|e| ArchiveError::Corrupt {
                entry: format!("#{index}"),
                reason: e.to_string(),
            })?
            .to_string();
        let unsafe_entry = |reason| ArchiveError::UnsafeEntry {
            entry: name.clone(),
            reason,
        };
        let relative = safe_relative_path(&name).map_err(unsafe_entry)?;
        if entry.is_symlink() {
            return Err(unsafe_entry("symbolic link"));
        }
        if entry.encrypted() {
            return Err(unsafe_entry("encrypted entry"));
        }
        entries.push((index, relative, entry.is_dir()));
    }
    let mut written: u64 = 0;
    for (index, relative, is_dir) in entries {
        let target = destination.join(&relative);
        let write_error = |source| ArchiveError::Write {
            path: target.clone(),
            source,
        };
        if is_dir {
            fs::create_dir_all(&target).map_err(write_error)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(write_error)?;
        }
        let mut entry = archive.by_index(index).map_err(|e| ArchiveError::Corrupt {
            entry: relative.display().to_string(),
            reason: e.to_string(),
        })?;
        let mut file = fs::File::create(&target).map_err(write_error)?;
        let budget = max_unpacked_bytes.saturating_sub(written);
        let copied = io::copy(&mut (&mut entry).take(budget + 1), &mut file).map_err(|e| {
            ArchiveError::Corrupt {
                entry: relative.display().to_string(),
                reason: e.to_string(),
            }
        })?;
        if copied > budget {
            return Err(ArchiveError::TooLarge {
                limit: max_unpacked_bytes,
            });
        }
        file.flush().map_err(write_error)?;
        written += copied;
    }
    Ok(())
}
