//! Running a study: claim the output folder, run the pending cases in parallel (each in its
//! own `contactline sweep STUDY --case K` process, so a crash stays in its case), show the
//! progress, and collect the results.
//!
//! The output folder holds `sweep.json` (the study and its fingerprint): a folder started by
//! another study, or a non-empty folder without it, is refused; a folder of the same study is
//! continued only with `--resume`. Nothing a finished case wrote is ever removed.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use crate::jobs::{After, run_jobs};

use super::case::{CaseState, case_dir, mark_failed, state};
use super::study::{Case, Study};

/// The claim file of a sweep folder.
pub const CLAIM: &str = "sweep.json";

/// Why a sweep cannot use its output folder.
#[derive(Debug, thiserror::Error)]
pub enum ClaimError {
    /// The folder holds another study's results or unrelated files.
    #[error("output folder {dir}: {reason}; choose another --out")]
    Foreign {
        /// The folder.
        dir: PathBuf,
        /// Why.
        reason: String,
    },
    /// The folder holds this study's results and `--resume` was not given.
    #[error(
        "output folder {dir} already holds results of this study ({done} of {total} cases \
         finished); continue with --resume, or choose another --out"
    )]
    NeedsResume {
        /// The folder.
        dir: PathBuf,
        /// Cases finished.
        done: usize,
        /// Cases in the study.
        total: usize,
    },
    /// I/O.
    #[error("output folder {dir}: {message}")]
    Io {
        /// The folder.
        dir: PathBuf,
        /// What failed.
        message: String,
    },
}

/// Claims `out` for `study`: creates it with `sweep.json`, or checks that it is this study's
/// folder (then `resume` must be set, unless `allow_existing`).
///
/// # Errors
/// [`ClaimError`].
pub fn claim(
    study: &Study,
    out: &Path,
    resume: bool,
    allow_existing: bool,
) -> Result<(), ClaimError> {
    let io = |message: String| ClaimError::Io {
        dir: out.to_path_buf(),
        message,
    };
    let fingerprint = study.fingerprint();
    let claim_path = out.join(CLAIM);
    if claim_path.is_file() {
        let text = crate::output_file::read_own(
            &claim_path,
            contactline_engine::input_file::MAX_TEXT_BYTES,
        )
        .map_err(|e| io(format!("{}: {e}", claim_path.display())))?;
        let claimed: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
        if claimed["fingerprint"].as_str() != Some(fingerprint.as_str()) {
            return Err(ClaimError::Foreign {
                dir: out.to_path_buf(),
                reason: format!(
                    "it holds the results of another study ('{}' from {}), or of this study \
                     before its scenario, line, axes or parameter files changed",
                    claimed["title"].as_str().unwrap_or("?"),
                    claimed["study"].as_str().unwrap_or("?")
                ),
            });
        }
        let done = study
            .cases
            .iter()
            .filter(|c| state(out, c) == CaseState::Done)
            .count();
        if !resume && !allow_existing {
            return Err(ClaimError::NeedsResume {
                dir: out.to_path_buf(),
                done,
                total: study.cases.len(),
            });
        }
        return Ok(());
    }
    if out.exists() {
        let mut entries = std::fs::read_dir(out).map_err(|e| io(e.to_string()))?;
        if entries.next().is_some() {
            return Err(ClaimError::Foreign {
                dir: out.to_path_buf(),
                reason: format!("it is not empty and has no {CLAIM} (not a sweep folder)"),
            });
        }
    }
    std::fs::create_dir_all(out.join("cases")).map_err(|e| io(e.to_string()))?;
    let claim = json!({
        "title": study.title,
        "study": study.path.display().to_string(),
        "fingerprint": fingerprint,
        "cases": study.cases.iter().map(|c| json!({
            "id": c.id,
            "values": c.values,
        })).collect::<Vec<_>>(),
        "parameters": study.axes.iter().map(|a| a.spec.parameter.clone()).collect::<Vec<_>>(),
    });
    crate::output_file::write(
        &claim_path,
        serde_json::to_string_pretty(&claim).expect("plain JSON"),
    )
    .map_err(|e| io(e.to_string()))?;
    Ok(())
}

/// What the sweep did.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// Cases already finished before this sweep.
    pub reused: usize,
    /// Cases run and finished now.
    pub ran: usize,
    /// Failed cases: (id, error).
    pub failed: Vec<(String, String)>,
    /// Cases stopped mid-run by an interrupt (ids): pending, their partial results marked
    /// `INCOMPLETE`.
    pub interrupted: Vec<String>,
}

/// How often a running case is looked at (for its end, and to pass on an interrupt).
const CHILD_POLL: std::time::Duration = std::time::Duration::from_millis(50);

/// How one case process ended.
enum CaseEnd {
    Done,
    Failed(String),
    Interrupted,
}

/// Runs every case of `study` that is not done, `jobs` at a time, each as
/// `exe sweep STUDY --out OUT --case K`. Once `stop` gives a signal number (an interrupt), no
/// case starts and the running case processes get that signal (they stop cleanly and write
/// what they have, marked `INCOMPLETE`).
pub fn run_pending(
    study: &Study,
    out: &Path,
    jobs: usize,
    exe: &Path,
    quiet: bool,
    stop: &(dyn Fn() -> Option<i32> + Sync),
) -> Summary {
    let pending: Vec<&Case> = study
        .cases
        .iter()
        .filter(|c| state(out, c) != CaseState::Done)
        .collect();
    let reused = study.cases.len() - pending.len();
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(study.cases.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{wide_bar}] {pos}/{len} cases done, {msg}, ETA {eta_precise}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar.set_position(reused as u64);
    bar.reset_eta();
    bar.set_message("0 failed");
    let failed = Mutex::new(Vec::new());
    let interrupted = Mutex::new(Vec::new());
    let ran = AtomicUsize::new(0);
    run_jobs(pending.len(), jobs, &|| stop().is_some(), &|k| {
        let case = pending[k];
        match run_child(study, case, out, exe, stop) {
            CaseEnd::Done => {
                ran.fetch_add(1, Ordering::SeqCst);
                bar.inc(1);
            }
            CaseEnd::Interrupted => interrupted
                .lock()
                .expect("no panics while held")
                .push(case.id.clone()),
            CaseEnd::Failed(error) => {
                let mut failed = failed.lock().expect("no panics while held");
                bar.println(format!(
                    "case {} ({}) failed: {error}",
                    case.id,
                    study.describe(case)
                ));
                failed.push((case.id.clone(), error));
                bar.set_message(format!("{} failed", failed.len()));
            }
        }
        After::Continue
    });
    bar.finish_and_clear();
    let mut failed = failed.into_inner().expect("threads joined");
    failed.sort();
    let mut interrupted = interrupted.into_inner().expect("threads joined");
    interrupted.sort();
    Summary {
        reused,
        ran: ran.into_inner(),
        failed,
        interrupted,
    }
}

/// Sends `signal` to the case process (it stops as `contactline run` does on that signal).
#[cfg(unix)]
fn pass_on(child: &mut std::process::Child, signal: i32) {
    let Ok(pid) = libc::pid_t::try_from(child.id()) else {
        return;
    };
    // SAFETY: kill(2) has no memory effects; the pid is our child's, not yet reaped (try_wait
    // returned None), so it cannot name another process.
    unsafe {
        libc::kill(pid, signal);
    }
}

/// Without POSIX signals the case process is ended.
#[cfg(not(unix))]
fn pass_on(child: &mut std::process::Child, _signal: i32) {
    let _ = child.kill();
}

/// One case in a child process; its stderr goes to the case folder's `run.log`.
fn run_child(
    study: &Study,
    case: &Case,
    out: &Path,
    exe: &Path,
    stop: &(dyn Fn() -> Option<i32> + Sync),
) -> CaseEnd {
    match run_child_process(study, case, out, exe, stop) {
        Ok(()) => CaseEnd::Done,
        Err(_) if stop().is_some() && state(out, case) == CaseState::Pending => {
            CaseEnd::Interrupted
        }
        Err(error) => CaseEnd::Failed(error),
    }
}

fn run_child_process(
    study: &Study,
    case: &Case,
    out: &Path,
    exe: &Path,
    stop: &(dyn Fn() -> Option<i32> + Sync),
) -> Result<(), String> {
    let dir = case_dir(out, case);
    std::fs::create_dir_all(out.join("cases")).map_err(|e| e.to_string())?;
    let log_path = out.join("cases").join(format!("{}.log", case.id));
    let log = crate::output_file::create(&log_path).map_err(|e| e.to_string())?;
    let mut child = Command::new(exe)
        .arg("sweep")
        .arg(&study.path)
        .arg("--out")
        .arg(out)
        .arg("--case")
        .arg(case.index.to_string())
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
    let mut passed_on = false;
    let status = loop {
        if let Some(status) = child
            .try_wait()
            .map_err(|e| format!("waiting for the case process: {e}"))?
        {
            break status;
        }
        if !passed_on && let Some(signal) = stop() {
            pass_on(&mut child, signal);
            passed_on = true;
        }
        std::thread::sleep(CHILD_POLL);
    };
    if passed_on && state(out, case) == CaseState::Pending {
        return Err(format!("interrupted ({status})"));
    }
    match state(out, case) {
        CaseState::Done if status.success() => Ok(()),
        CaseState::Failed(error) => Err(error),
        _ => {
            let tail = std::fs::read_to_string(&log_path).unwrap_or_default();
            let error = format!(
                "the case process ended with {status} without a result{}",
                tail.lines()
                    .last()
                    .map_or(String::new(), |l| format!(": {l}"))
            );
            mark_failed(&dir, &error);
            Err(error)
        }
    }
}
