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
        let text = std::fs::read_to_string(&claim_path).map_err(|e| io(e.to_string()))?;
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
    std::fs::write(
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
}

/// Runs every case of `study` that is not done, `jobs` at a time, each as
/// `exe sweep STUDY --out OUT --case K`.
pub fn run_pending(study: &Study, out: &Path, jobs: usize, exe: &Path, quiet: bool) -> Summary {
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
    let next = AtomicUsize::new(0);
    let failed = Mutex::new(Vec::new());
    let ran = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1).min(pending.len().max(1)) {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(case) = pending.get(k) else { break };
                    match run_child(study, case, out, exe) {
                        Ok(()) => {
                            ran.fetch_add(1, Ordering::SeqCst);
                            bar.inc(1);
                        }
                        Err(error) => {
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
                }
            });
        }
    });
    bar.finish_and_clear();
    let mut failed = failed.into_inner().expect("threads joined");
    failed.sort();
    Summary {
        reused,
        ran: ran.into_inner(),
        failed,
    }
}

/// One case in a child process; its stderr goes to the case folder's `run.log`.
fn run_child(study: &Study, case: &Case, out: &Path, exe: &Path) -> Result<(), String> {
    let dir = case_dir(out, case);
    std::fs::create_dir_all(out.join("cases")).map_err(|e| e.to_string())?;
    let log_path = out.join("cases").join(format!("{}.log", case.id));
    let log = std::fs::File::create(&log_path).map_err(|e| e.to_string())?;
    let status = Command::new(exe)
        .arg("sweep")
        .arg(&study.path)
        .arg("--out")
        .arg(out)
        .arg("--case")
        .arg(case.index.to_string())
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(log)
        .status()
        .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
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
