//! Private directories FMUs are unpacked into: `contactline-fmu-XXXXXX/` (mode 0700 on Unix)
//! holding the archive in [`CONTENT`] and a [`LOCK`] file that the loading process holds locked
//! (an OS file lock, released when the process ends in any way, kill -9 included).
//!
//! [`TempDir`] removes a directory on every normal exit path (errors, panics unwinding, the
//! clean stop on SIGINT/SIGTERM/SIGHUP). A process killed outright leaves its directory behind;
//! [`remove_stale`] deletes those on the next load: directories whose lock nobody holds.

use std::fs::{self, File};
use std::io;
use std::path::Path;
use std::time::{Duration, SystemTime};

use tempfile::TempDir;

/// Name prefix of the private directories.
pub const PREFIX: &str = "contactline-fmu-";
/// Sub-directory holding the unpacked archive.
pub const CONTENT: &str = "fmu";
/// Lock file beside [`CONTENT`].
pub const LOCK: &str = "lock";
/// A directory without a lock file is only removed when it is older than this (it may be
/// being created right now, or left by a contactline from before the lock file existed).
const UNLOCKED_GRACE: Duration = Duration::from_secs(600);

/// Creates a private directory in `parent` and takes its lock.
///
/// # Errors
/// I/O errors creating the directory or the lock file.
pub fn create(parent: &Path) -> io::Result<(TempDir, File)> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(PREFIX);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(fs::Permissions::from_mode(0o700));
    }
    let directory = builder.tempdir_in(parent)?;
    // Locked under a temporary name, then renamed: a cleaner never sees an unlocked LOCK of a
    // live process.
    let pending = directory.path().join(".lock-pending");
    let lock = File::create(&pending)?;
    lock.try_lock().map_err(io::Error::other)?;
    fs::rename(&pending, directory.path().join(LOCK))?;
    Ok((directory, lock))
}

/// Whether `directory` (a `contactline-fmu-*` entry) belongs to no live process.
fn is_stale(directory: &Path) -> bool {
    match File::open(directory.join(LOCK)) {
        Ok(lock) => lock.try_lock().is_ok(),
        Err(e) if e.kind() == io::ErrorKind::NotFound => fs::symlink_metadata(directory)
            .and_then(|m| m.modified())
            .ok()
            .and_then(|t| SystemTime::now().duration_since(t).ok())
            .is_some_and(|age| age > UNLOCKED_GRACE),
        Err(_) => false,
    }
}

/// Removes the private directories in `parent` left by processes that were killed; returns
/// how many. Entries that are not real directories, or that cannot be inspected, stay.
pub fn remove_stale(parent: &Path) -> usize {
    let Ok(entries) = fs::read_dir(parent) else {
        return 0;
    };
    let mut removed = 0;
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !name.to_string_lossy().starts_with(PREFIX) {
            continue;
        }
        let path = entry.path();
        let is_real_dir = fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir());
        if is_real_dir && is_stale(&path) && fs::remove_dir_all(&path).is_ok() {
            removed += 1;
        }
    }
    removed
}
