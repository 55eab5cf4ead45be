//! Writing only what is ours to write: an output given by name is refused when it is a
//! symbolic link, not a regular file (or directory), or one of the command's inputs; a file
//! written into an output folder replaces a link planted there instead of writing through it.
//! (`contactline run`'s output directory has its own checks, in `crate::output`.)

use std::fs::File;
use std::io::{self, Write};
use std::path::Path;

/// Checks an output file given on the command line before anything is computed: it may be
/// missing, or a regular file that is none of `inputs` (compared by device and inode, so a
/// hard link or another spelling of an input is found).
///
/// # Errors
/// A message naming the file and the problem.
pub fn check_output_file(out: &Path, inputs: &[&Path]) -> Result<(), String> {
    let meta = match std::fs::symlink_metadata(out) {
        Ok(meta) => meta,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(format!("output {}: cannot inspect it: {e}", out.display())),
    };
    if meta.file_type().is_symlink() {
        return Err(format!(
            "output {} is a symbolic link; give the file itself (links are not followed)",
            out.display()
        ));
    }
    if !meta.is_file() {
        return Err(format!(
            "output {} exists and is not a regular file; give a new file or one to replace",
            out.display()
        ));
    }
    for input in inputs {
        if let Ok(input_meta) = std::fs::metadata(input)
            && same_file(&meta, &input_meta)
        {
            return Err(format!(
                "output {} is the input {}: writing it would destroy what is being read",
                out.display(),
                input.display()
            ));
        }
    }
    Ok(())
}

/// Checks an output folder given on the command line: missing, or a directory that is not a
/// symbolic link (as `contactline run` refuses one).
///
/// # Errors
/// A message naming the folder and the problem.
pub fn check_output_dir(dir: &Path) -> Result<(), String> {
    match std::fs::symlink_metadata(dir) {
        Ok(meta) if meta.file_type().is_symlink() => Err(format!(
            "output directory {} is a symbolic link; give the real directory (links are not \
             followed)",
            dir.display()
        )),
        Ok(meta) if !meta.is_dir() => Err(format!(
            "output directory {} exists and is not a directory",
            dir.display()
        )),
        Ok(_) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(format!(
            "output directory {}: cannot inspect it: {e}",
            dir.display()
        )),
    }
}

#[cfg(unix)]
fn same_file(a: &std::fs::Metadata, b: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    a.dev() == b.dev() && a.ino() == b.ino()
}

#[cfg(not(unix))]
fn same_file(_: &std::fs::Metadata, _: &std::fs::Metadata) -> bool {
    false
}

/// Removes a symbolic link at `path` (so what is written next lands in the folder, not where
/// the link points); anything else there is left for the writer to replace.
///
/// # Errors
/// The link cannot be removed.
pub fn remove_link(path: &Path) -> io::Result<()> {
    match std::fs::symlink_metadata(path) {
        Ok(meta) if meta.file_type().is_symlink() => std::fs::remove_file(path),
        _ => Ok(()),
    }
}

/// Creates (or truncates) the file `path` without following a link there: a planted link is
/// removed first, and the open refuses a link that appears in between.
///
/// # Errors
/// The I/O error.
pub fn create(path: &Path) -> io::Result<File> {
    remove_link(path)?;
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create(true).truncate(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NOFOLLOW);
    }
    options.open(path)
}

/// Writes `contents` to `path` as [`std::fs::write`] does, but never through a link.
///
/// # Errors
/// The I/O error.
pub fn write(path: &Path, contents: impl AsRef<[u8]>) -> io::Result<()> {
    create(path)?.write_all(contents.as_ref())
}

/// Reads a small file the program wrote into its own output folder (at most `limit` bytes),
/// refusing a link or anything but a regular file there: a planted link to `/dev/zero` or a
/// FIFO neither fills the memory nor blocks.
///
/// # Errors
/// The I/O error, or what the file is instead.
pub fn read_own(path: &Path, limit: u64) -> io::Result<String> {
    if std::fs::symlink_metadata(path)?.file_type().is_symlink() {
        return Err(io::Error::other("a symbolic link (not followed)"));
    }
    contactline_engine::input_file::read_text(path, limit)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_output_file_that_is_an_input_a_link_or_a_device_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("scenario.toml");
        std::fs::write(&input, "x").unwrap();
        let hard = dir.path().join("hard.ssp");
        std::fs::hard_link(&input, &hard).unwrap();
        let link = dir.path().join("link.ssp");
        std::os::unix::fs::symlink(&input, &link).unwrap();
        let fresh = dir.path().join("new.ssp");
        assert!(check_output_file(&fresh, &[&input]).is_ok());
        let error = |out: &Path| check_output_file(out, &[&input]).unwrap_err();
        assert!(error(&input).contains("is the input"), "{}", error(&input));
        assert!(error(&hard).contains("is the input"), "{}", error(&hard));
        assert!(error(&link).contains("is a symbolic link"));
        assert!(error(Path::new("/dev/null")).contains("is not a regular file"));
        assert!(error(dir.path()).contains("is not a regular file"));
    }

    #[test]
    fn a_planted_link_is_replaced_not_written_through() {
        let dir = tempfile::tempdir().unwrap();
        let outside = dir.path().join("outside.txt");
        std::fs::write(&outside, "keep").unwrap();
        let planted = dir.path().join("cases.csv");
        std::os::unix::fs::symlink(&outside, &planted).unwrap();
        write(&planted, "ours").unwrap();
        assert_eq!(std::fs::read_to_string(&outside).unwrap(), "keep");
        assert_eq!(std::fs::read_to_string(&planted).unwrap(), "ours");
        assert!(!std::fs::symlink_metadata(&planted).unwrap().is_symlink());
    }

    #[test]
    fn an_own_file_that_is_a_link_is_not_read() {
        let dir = tempfile::tempdir().unwrap();
        let planted = dir.path().join("stats.json");
        std::os::unix::fs::symlink("/dev/zero", &planted).unwrap();
        let error = read_own(&planted, 1024).unwrap_err().to_string();
        assert_eq!(error, "a symbolic link (not followed)");
    }
}
