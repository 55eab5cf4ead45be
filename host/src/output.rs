//! The output directory of `contactline run`: checked and locked before the first step,
//! cleared of the previous run's result files when stepping starts, `timeseries.csv` streamed
//! as the run goes, and an `INCOMPLETE` marker that only a completed, analysed run removes.
//!
//! The entry point is [`OutputDir::prepare`]. A directory is accepted when it does not exist
//! yet (it is created), is empty, or holds a previous contactline run (the [`MARKER`] file, or
//! only file names a run writes). It is refused when it is a symbolic link (not followed), not a
//! directory, not writable, holds other files, or another run holds its lock (the lock is an
//! OS file lock on [`MARKER`]: it ends with the process, even on kill -9).

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Read, Seek, Write};
use std::path::{Path, PathBuf};

/// Marker and lock file of an output directory; lists the files the last run wrote.
pub const MARKER: &str = ".contactline";

/// Present while a run is going and after a run that failed, stopped or was interrupted.
pub const INCOMPLETE: &str = "INCOMPLETE";

/// The streamed time series.
pub const TIMESERIES: &str = "timeseries.csv";

/// Every file name a run may write (the report's files); removed before a new run steps.
pub const RESULT_FILES: &[&str] = &[
    TIMESERIES,
    INCOMPLETE,
    "stats.json",
    "report.md",
    "force_vs_position.svg",
    "spectrum.svg",
    "support_uplift.svg",
];

/// Rows between flushes of the streamed CSV (a killed run loses at most this many).
const FLUSH_EVERY_ROWS: usize = 200;

/// Why the output directory cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The path is a symbolic link.
    #[error(
        "output directory {0} is a symbolic link; give the real directory (links are not followed)"
    )]
    Symlink(PathBuf),
    /// The path exists and is not a directory.
    #[error("output directory {0} exists and is not a directory")]
    NotDirectory(PathBuf),
    /// The directory holds files that are not a contactline run's.
    #[error(
        "output directory {path} holds {count} entr{plural} that are not a contactline run's \
         results (e.g. '{example}'); give an empty or new directory",
        plural = if *count == 1 { "y" } else { "ies" }
    )]
    Foreign {
        /// The directory.
        path: PathBuf,
        /// One of the foreign entries.
        example: String,
        /// How many there are.
        count: usize,
    },
    /// Another run is writing into the directory.
    #[error("output directory {path} is in use by another contactline run ({holder})")]
    Locked {
        /// The directory.
        path: PathBuf,
        /// What the lock file says about its holder.
        holder: String,
    },
    /// A file-system operation failed.
    #[error("output directory {path}: cannot {action}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// What was being done.
        action: &'static str,
        /// The I/O error.
        source: io::Error,
    },
}

fn io_error(path: &Path, action: &'static str) -> impl FnOnce(io::Error) -> OutputError {
    let path = path.to_path_buf();
    move |source| OutputError::Io {
        path,
        action,
        source,
    }
}

/// A checked, locked output directory.
#[derive(Debug)]
pub struct OutputDir {
    dir: PathBuf,
    lock: File,
    /// Files of the previous run (from the marker) to remove when stepping starts.
    previous: Vec<String>,
    /// The directories [`OutputDir::prepare`] created, outermost first.
    created: Vec<PathBuf>,
}

/// Names listed on the marker's `files:` line.
fn listed_files(marker: &str) -> Vec<String> {
    marker
        .lines()
        .find_map(|line| line.strip_prefix("files:"))
        .map(|list| {
            list.split(',')
                .map(str::trim)
                // Only plain names inside the directory.
                .filter(|n| !n.is_empty() && !n.contains('/') && !n.contains('\\'))
                .filter(|n| *n != "." && *n != ".." && *n != MARKER)
                .map(String::from)
                .collect()
        })
        .unwrap_or_default()
}

impl OutputDir {
    /// Checks `dir`, creates it if missing and takes its lock.
    ///
    /// # Errors
    /// [`OutputError`] naming the directory and the problem.
    pub fn prepare(dir: &Path) -> Result<Self, OutputError> {
        let created = match fs::symlink_metadata(dir) {
            Ok(meta) if meta.file_type().is_symlink() => {
                return Err(OutputError::Symlink(dir.to_path_buf()));
            }
            Ok(meta) if !meta.is_dir() => return Err(OutputError::NotDirectory(dir.to_path_buf())),
            Ok(_) => Vec::new(),
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                // Every missing ancestor, outermost first, so a set-up failure can remove them.
                let mut missing: Vec<PathBuf> = dir
                    .ancestors()
                    .filter(|a| !a.as_os_str().is_empty())
                    .take_while(|a| fs::symlink_metadata(a).is_err())
                    .map(Path::to_path_buf)
                    .collect();
                missing.reverse();
                for path in &missing {
                    fs::create_dir(path).map_err(io_error(dir, "create it"))?;
                }
                missing
            }
            Err(e) => return Err(io_error(dir, "inspect it")(e)),
        };
        let marker_path = dir.join(MARKER);
        if fs::symlink_metadata(&marker_path).is_ok_and(|m| !m.is_file()) {
            return Err(OutputError::Foreign {
                path: dir.to_path_buf(),
                example: MARKER.to_string(),
                count: 1,
            });
        }
        // Opening the marker for writing in the directory also proves it writable.
        let mut lock = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&marker_path)
            .map_err(io_error(dir, "write into it"))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => {
                let mut text = String::new();
                let _ = lock.read_to_string(&mut text);
                let holder = text
                    .lines()
                    .find(|l| l.starts_with("pid"))
                    .unwrap_or("pid unknown")
                    .to_string();
                return Err(OutputError::Locked {
                    path: dir.to_path_buf(),
                    holder,
                });
            }
            Err(fs::TryLockError::Error(e)) => return Err(io_error(&marker_path, "lock it")(e)),
        }
        let mut text = String::new();
        lock.read_to_string(&mut text)
            .map_err(io_error(&marker_path, "read it"))?;
        let previous = listed_files(&text);
        let mut foreign = Vec::new();
        for entry in fs::read_dir(dir).map_err(io_error(dir, "list it"))? {
            let name = entry
                .map_err(io_error(dir, "list it"))?
                .file_name()
                .to_string_lossy()
                .into_owned();
            let ours =
                name == MARKER || RESULT_FILES.contains(&name.as_str()) || previous.contains(&name);
            if !ours {
                foreign.push(name);
            }
        }
        if !foreign.is_empty() {
            foreign.sort();
            let error = OutputError::Foreign {
                path: dir.to_path_buf(),
                example: foreign[0].clone(),
                count: foreign.len(),
            };
            if !created.is_empty() || text.is_empty() {
                drop(lock);
                let _ = fs::remove_file(&marker_path);
            }
            return Err(error);
        }
        let mut out = Self {
            dir: dir.to_path_buf(),
            lock,
            previous,
            created,
        };
        // Keep what the marker listed until this run replaces it.
        let listed = out.previous.clone();
        out.write_marker(&listed)?;
        Ok(out)
    }

    /// The directory.
    pub fn path(&self) -> &Path {
        &self.dir
    }

    fn write_marker(&mut self, files: &[String]) -> Result<(), OutputError> {
        let text = format!(
            "contactline output directory; locked while a run writes into it\npid {}\nfiles: {}\n",
            std::process::id(),
            files.join(", ")
        );
        let path = self.dir.join(MARKER);
        (|| {
            self.lock.set_len(0)?;
            self.lock.rewind()?;
            self.lock.write_all(text.as_bytes())?;
            self.lock.flush()
        })()
        .map_err(io_error(&path, "write it"))
    }

    /// Records the files the run wrote (for the next run to replace).
    ///
    /// # Errors
    /// [`OutputError::Io`] when the marker cannot be written.
    pub fn record_files(&mut self, files: &[PathBuf]) -> Result<(), OutputError> {
        let names: Vec<String> = files
            .iter()
            .filter_map(|f| f.file_name())
            .map(|n| n.to_string_lossy().into_owned())
            .collect();
        self.write_marker(&names)
    }

    /// Stepping starts: removes the previous run's files, writes `INCOMPLETE` (a run that ends
    /// without finishing keeps it) and opens `timeseries.csv` with the header `names`.
    ///
    /// # Errors
    /// [`OutputError::Io`] naming the file.
    pub fn begin(&mut self, names: &[String]) -> Result<CsvStream, OutputError> {
        let mut old: Vec<String> = RESULT_FILES.iter().map(|s| s.to_string()).collect();
        old.extend(self.previous.iter().cloned());
        for name in &old {
            remove_if_present(&self.dir.join(name))?;
        }
        self.record_files(&[self.dir.join(TIMESERIES), self.dir.join(INCOMPLETE)])?;
        write_new(
            &self.dir.join(INCOMPLETE),
            &format!(
                "run in progress (pid {}); a run that stops before it is analysed leaves this \
                 file\n",
                std::process::id()
            ),
        )?;
        let path = self.dir.join(TIMESERIES);
        let file = create_new(&path)?;
        let mut stream = CsvStream {
            out: BufWriter::new(file),
            path,
            rows: 0,
        };
        stream
            .line(
                &names
                    .iter()
                    .map(|n| crate::escape::csv_field(n))
                    .collect::<Vec<_>>()
                    .join(","),
            )
            .map_err(io_error(&stream.path, "write it"))?;
        Ok(stream)
    }

    /// The run failed before stepping: removes the directory (and its parents) again if this
    /// run created them (nothing but the marker is in it); a previous run's results stay
    /// untouched.
    pub fn abandon(self) {
        if !self.created.is_empty() {
            let _ = fs::remove_file(self.dir.join(MARKER));
            for dir in self.created.iter().rev() {
                let _ = fs::remove_dir(dir);
            }
        }
    }
}

/// Removes `path` if it exists (a link is removed, not followed).
///
/// # Errors
/// [`OutputError::Io`] unless the file is absent.
pub fn remove_if_present(path: &Path) -> Result<(), OutputError> {
    match fs::remove_file(path) {
        Err(e) if e.kind() != io::ErrorKind::NotFound => Err(io_error(path, "remove it")(e)),
        _ => Ok(()),
    }
}

/// Creates `path`, failing if anything (also a link) is in its place.
fn create_new(path: &Path) -> Result<File, OutputError> {
    OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
        .map_err(io_error(path, "create it"))
}

/// Replaces `path` with a new file holding `text` (an existing link is removed, not followed).
///
/// # Errors
/// [`OutputError::Io`] naming the file.
pub fn write_new(path: &Path, text: &str) -> Result<(), OutputError> {
    remove_if_present(path)?;
    let mut file = create_new(path)?;
    file.write_all(text.as_bytes())
        .and_then(|()| file.flush())
        .map_err(io_error(path, "write it"))
}

/// `timeseries.csv` being written row by row.
#[derive(Debug)]
pub struct CsvStream {
    out: BufWriter<File>,
    path: PathBuf,
    rows: usize,
}

impl CsvStream {
    fn line(&mut self, text: &str) -> io::Result<()> {
        writeln!(self.out, "{text}")
    }

    /// Appends one row (full precision); flushes every few hundred rows.
    ///
    /// # Errors
    /// A message naming the file.
    pub fn row(&mut self, values: &[f64]) -> Result<(), String> {
        let text: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
        self.rows += 1;
        let flush = self.rows.is_multiple_of(FLUSH_EVERY_ROWS);
        self.line(&text.join(","))
            .and_then(|()| if flush { self.out.flush() } else { Ok(()) })
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))
    }

    /// Flushes and closes the file.
    ///
    /// # Errors
    /// A message naming the file.
    pub fn finish(mut self) -> Result<PathBuf, String> {
        self.out
            .flush()
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
        Ok(self.path)
    }
}

#[cfg(test)]
mod tests;
