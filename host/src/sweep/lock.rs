//! Locks of a sweep folder: `OUT/sweep.lock` while a sweep (or `--collect`, `--list`) uses the
//! folder, `OUT/cases/<id>.lock` while a case process runs its case. A lock is an advisory
//! file lock (flock) on a file holding the holder's pid: the operating system releases it when
//! the holder dies, so a stale lock file of a killed process is simply taken over, while a
//! live holder is refused with its pid. The case locks matter after `kill -9` of a sweep: its
//! case processes run on, and `--resume` must not start the same cases beside them.

use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

use super::case::case_dir;
use super::study::{Case, Study};

/// The lock file of a sweep folder.
pub const SWEEP_LOCK: &str = "sweep.lock";

/// A held lock; released when dropped (or when the process ends, however it ends).
#[derive(Debug)]
pub struct Lock {
    _file: File,
}

/// The lock file of `case` under `out`.
pub fn case_lock_path(out: &Path, case: &Case) -> PathBuf {
    let dir = case_dir(out, case);
    dir.with_file_name(format!("{}.lock", case.id))
}

/// Takes the lock at `path`, writing this process's pid into it.
///
/// # Errors
/// "... is in use by pid N" when a live process holds it; I/O errors.
fn take(path: &Path, what: &str) -> Result<Lock, String> {
    crate::output_file::remove_link(path)
        .map_err(|e| format!("{what}: cannot remove the link {}: {e}", path.display()))?;
    let mut options = OpenOptions::new();
    options.read(true).write(true).create(true).truncate(false);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NOFOLLOW | libc::O_NONBLOCK);
    }
    let mut file = options
        .open(path)
        .map_err(|e| format!("{what}: cannot open {}: {e}", path.display()))?;
    if !file.metadata().is_ok_and(|m| m.is_file()) {
        return Err(format!("{what}: {} is not a regular file", path.display()));
    }
    match file.try_lock() {
        Ok(()) => {}
        Err(TryLockError::WouldBlock) => {
            return Err(format!("{what} is in use by {}", holder(&mut file)));
        }
        Err(TryLockError::Error(e)) => {
            return Err(format!("{what}: cannot lock {}: {e}", path.display()));
        }
    }
    // Ours now: whatever pid a dead holder left is replaced.
    let written = file
        .set_len(0)
        .and_then(|()| file.rewind())
        .and_then(|()| writeln!(file, "pid {}", std::process::id()))
        .and_then(|()| file.flush());
    written.map_err(|e| format!("{what}: cannot write {}: {e}", path.display()))?;
    Ok(Lock { _file: file })
}

fn holder(file: &mut File) -> String {
    let mut text = String::new();
    let _ = file.take(64).read_to_string(&mut text);
    let pid = text.trim();
    if pid.starts_with("pid ") {
        format!("another contactline process ({pid})")
    } else {
        "another contactline process (pid unknown)".into()
    }
}

/// Locks the sweep folder `out` (which exists: the claim made it) and checks that no case of
/// `study` is still being run by a process of an earlier sweep.
///
/// # Errors
/// The folder or a case is in use, naming the pid; I/O errors.
pub fn lock_folder(study: &Study, out: &Path) -> Result<Lock, String> {
    let folder = format!("sweep folder {}", out.display());
    let lock = take(&out.join(SWEEP_LOCK), &folder)?;
    for case in &study.cases {
        let path = case_lock_path(out, case);
        if std::fs::symlink_metadata(&path).is_ok() {
            // Taken and released at once: only a live holder matters.
            take(&path, &format!("case {} of {folder}", case.id)).map_err(|e| {
                format!(
                    "{e}, probably left running by an earlier sweep; wait for it to end or end it"
                )
            })?;
        }
    }
    Ok(lock)
}

/// Locks `case` in `out` for the case process running it.
///
/// # Errors
/// The case is being run by another process, naming its pid; I/O errors.
pub fn lock_case(out: &Path, case: &Case) -> Result<Lock, String> {
    std::fs::create_dir_all(out.join("cases"))
        .map_err(|e| format!("cannot create {}: {e}", out.join("cases").display()))?;
    take(
        &case_lock_path(out, case),
        &format!("case {} of sweep folder {}", case.id, out.display()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_is_refused_with_the_holders_pid_and_a_released_one_is_taken_over() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(SWEEP_LOCK);
        let first = take(&path, "sweep folder x").unwrap();
        let error = take(&path, "sweep folder x").unwrap_err();
        assert_eq!(
            error,
            format!(
                "sweep folder x is in use by another contactline process (pid {})",
                std::process::id()
            )
        );
        drop(first);
        // The file stays with the old pid; an unlocked file is stale and taken over.
        std::fs::write(&path, "pid 999999999\n").unwrap();
        let _second = take(&path, "sweep folder x").unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            format!("pid {}\n", std::process::id())
        );
    }
}
