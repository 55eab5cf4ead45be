//! The one way the host reads a file it is given: only a regular file (links resolved), and at
//! most a stated number of bytes. A FIFO would block the read until a writer appears, and
//! `/dev/zero` or an endless file would fill the memory; both are refused at once, with the
//! file's kind or the limit in the message (docs/host.md lists the limits).

use std::fs::File;
use std::io::{self, Read};
use std::path::Path;

/// Most bytes of a text input written by hand (scenario, parameter file, study file, base
/// scenario, line file): 1 MiB, a thousand times the largest example.
pub const MAX_TEXT_BYTES: u64 = 1 << 20;

/// Most bytes of a time-series record read back (`validate --from-csv`): 512 MiB, above the
/// largest record a run may write (`MAX_STEPS` rows of a few pantographs' columns).
pub const MAX_RECORD_BYTES: u64 = 512 << 20;

/// Opens `path` for reading if it is a regular file (after following links).
///
/// # Errors
/// The I/O error, or one saying what kind of file it is instead.
pub fn open_regular(path: &Path) -> io::Result<File> {
    // Checked before opening: a device may act on open (a tape rewinds), and opening a FIFO
    // without O_NONBLOCK waits for a writer.
    check_kind(std::fs::metadata(path)?.file_type())?;
    let file = open_nonblocking(path)?;
    // Checked again on the opened file: the path may have been replaced in between.
    check_kind(file.metadata()?.file_type())?;
    Ok(file)
}

/// Reads at most `limit` bytes of the regular file `path`.
///
/// # Errors
/// As [`open_regular`], or "larger than the limit of N bytes".
pub fn read_bytes(path: &Path, limit: u64) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    open_regular(path)?
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(io::Error::other(format!(
            "larger than the limit of {limit} bytes ({})",
            human_size(limit)
        )));
    }
    Ok(bytes)
}

/// Reads the regular file `path` of at most `limit` bytes as UTF-8 text.
///
/// # Errors
/// As [`read_bytes`], or "not UTF-8 text (byte N)".
pub fn read_text(path: &Path, limit: u64) -> io::Result<String> {
    String::from_utf8(read_bytes(path, limit)?).map_err(|e| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
        )
    })
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> io::Result<File> {
    File::open(path)
}

fn check_kind(kind: std::fs::FileType) -> io::Result<()> {
    if kind.is_file() {
        return Ok(());
    }
    Err(io::Error::other(format!(
        "not a regular file but {}",
        kind_name(kind)
    )))
}

fn kind_name(kind: std::fs::FileType) -> &'static str {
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
        "something else"
    }
}

/// `limit` in the largest binary unit it is a whole number of (1 MiB, 512 MiB, 4 GiB).
fn human_size(bytes: u64) -> String {
    for (unit, shift) in [("GiB", 30), ("MiB", 20), ("KiB", 10)] {
        if bytes >= 1 << shift && bytes.is_multiple_of(1 << shift) {
            return format!("{} {unit}", bytes >> shift);
        }
    }
    format!("{bytes} B")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_regular_file_within_the_limit_is_read() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        std::fs::write(&path, "x = 1\n").unwrap();
        assert_eq!(read_text(&path, 6).unwrap(), "x = 1\n");
    }

    #[test]
    fn one_byte_over_the_limit_is_refused_with_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        std::fs::write(&path, vec![b'#'; 1025]).unwrap();
        let error = read_text(&path, 1024).unwrap_err().to_string();
        assert_eq!(error, "larger than the limit of 1024 bytes (1 KiB)");
    }

    #[test]
    fn dev_zero_a_directory_and_a_fifo_are_refused_by_kind() {
        let dir = tempfile::tempdir().unwrap();
        let error = |p: &Path| read_text(p, MAX_TEXT_BYTES).unwrap_err().to_string();
        assert_eq!(
            error(Path::new("/dev/zero")),
            "not a regular file but a device"
        );
        assert_eq!(error(dir.path()), "not a regular file but a directory");
        let fifo = dir.path().join("fifo");
        let status = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(status.success());
        assert_eq!(error(&fifo), "not a regular file but a FIFO");
        #[cfg(unix)]
        {
            let link = dir.path().join("zero.toml");
            std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
            assert_eq!(error(&link), "not a regular file but a device");
        }
    }

    #[test]
    fn sizes_are_named_in_their_unit() {
        assert_eq!(human_size(MAX_TEXT_BYTES), "1 MiB");
        assert_eq!(human_size(MAX_RECORD_BYTES), "512 MiB");
        assert_eq!(human_size(4 << 30), "4 GiB");
        assert_eq!(human_size(1000), "1000 B");
    }

    #[test]
    fn invalid_utf8_names_its_byte() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.toml");
        std::fs::write(&path, b"ab\xff").unwrap();
        assert_eq!(
            read_text(&path, 10).unwrap_err().to_string(),
            "not UTF-8 text (byte 2)"
        );
    }
}
