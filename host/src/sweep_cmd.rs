//! `contactline sweep STUDY --out DIR`: run a parameter study (see `contactline::sweep`).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};

use contactline::sweep::case::{CaseState, run_case, state};
use contactline::sweep::lock::{lock_case, lock_folder};
use contactline::sweep::run::{claim, run_pending};
use contactline::sweep::{Study, write_outputs};

/// Arguments of `contactline sweep`.
#[derive(Debug, Clone, clap::Args)]
pub struct SweepArgs {
    /// Study file (TOML): a base scenario and the parameters to vary.
    pub study: PathBuf,
    /// Output folder (cases/, cases.csv, plots, report.md).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Cases at a time, 1 to 64, each in its own process (each uses one core).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..=crate::MAX_JOBS))]
    pub jobs: u16,
    /// Continue a sweep in DIR: finished cases are kept, the others are run.
    #[arg(long)]
    pub resume: bool,
    /// Run only case K (0-based) into DIR/cases/ (what each parallel job and each Dask task
    /// runs); no collection.
    #[arg(long, value_name = "K", conflicts_with_all = ["list", "collect"])]
    pub case: Option<usize>,
    /// Check the study, claim DIR and print the cases as JSON (one object per line: index,
    /// id, values, state); runs nothing.
    #[arg(long, conflicts_with = "collect")]
    pub list: bool,
    /// Only write cases.csv, the plots and report.md from the cases finished in DIR.
    #[arg(long)]
    pub collect: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs the command. On SIGINT/SIGTERM/SIGHUP no further case starts, the running cases stop
/// and keep what they have (marked `INCOMPLETE`, pending), the collected results of the
/// finished cases are written, and the exit code is 128 + the signal.
///
/// # Errors
/// Bad study or output folder (before any case runs), failed cases (after all ran and the
/// results are written).
pub fn run(args: &SweepArgs) -> Result<ExitCode> {
    let study = Study::from_file(&args.study)?;
    // The case scenarios are read from their own folders: the output folder must be absolute.
    let out = std::path::absolute(&args.out)
        .with_context(|| format!("output folder {}", args.out.display()))?;
    // Links are not followed out of the folder (as `contactline run` refuses one).
    for dir in [out.clone(), out.join("cases")] {
        contactline::output_file::check_output_dir(&dir).map_err(anyhow::Error::msg)?;
    }
    let args = &SweepArgs {
        out,
        ..args.clone()
    };
    if let Some(k) = args.case {
        let Some(case) = study.cases.get(k) else {
            bail!(
                "study {} has {} cases (0 to {}), not case {k}",
                args.study.display(),
                study.cases.len(),
                study.cases.len() - 1
            );
        };
        claim(&study, &args.out, false, true)?;
        let _case_lock = lock_case(&args.out, case).map_err(anyhow::Error::msg)?;
        let interrupt = crate::interrupt::Interrupt::install()
            .context("installing the SIGINT/SIGTERM/SIGHUP handlers")?;
        let stop = || {
            interrupt
                .received()
                .map(|signal| format!("interrupted by {}", crate::interrupt::name(signal)))
        };
        let result = run_case(&study, case, &args.out, &stop);
        if let Some(signal) = interrupt.received() {
            eprintln!(
                "{}: case {} stopped; what it produced is in {} (marked INCOMPLETE)",
                crate::interrupt::name(signal),
                case.id,
                contactline::sweep::case::case_dir(&args.out, case).display()
            );
            return Ok(ExitCode::from(128 + signal as u8));
        }
        result.map_err(|e| anyhow::anyhow!("case {} ({}): {e}", case.id, study.describe(case)))?;
        return Ok(ExitCode::SUCCESS);
    }
    if args.collect {
        claim(&study, &args.out, false, true)?;
        let _lock = lock_folder(&study, &args.out).map_err(anyhow::Error::msg)?;
        let files = write_outputs(&study, &args.out).map_err(anyhow::Error::msg)?;
        outln!("{} files in {}", files.len(), args.out.display());
        return Ok(ExitCode::SUCCESS);
    }
    // Every case is checked before the folder is touched or any case runs.
    study.check_all()?;
    claim(&study, &args.out, args.resume, false)?;
    let _lock = lock_folder(&study, &args.out).map_err(anyhow::Error::msg)?;
    if args.list {
        for case in &study.cases {
            let state = match state(&args.out, case) {
                CaseState::Done => "done",
                CaseState::Failed(_) => "failed",
                CaseState::Pending => "pending",
            };
            outln!(
                "{}",
                serde_json::json!({"index": case.index, "id": case.id, "values": case.values, "state": state})
            );
        }
        return Ok(ExitCode::SUCCESS);
    }
    let exe = std::env::current_exe().context("locating the contactline executable")?;
    let interrupt = crate::interrupt::Interrupt::install()
        .context("installing the SIGINT/SIGTERM/SIGHUP handlers")?;
    let started = std::time::Instant::now();
    let summary = run_pending(
        &study,
        &args.out,
        usize::from(args.jobs),
        &exe,
        args.quiet,
        &|| interrupt.received(),
    );
    let files = write_outputs(&study, &args.out).map_err(anyhow::Error::msg)?;
    if !args.quiet {
        outln!(
            "{} cases: {} run now, {} kept from before, {} failed, in {:.1} s wall; {} files in {}",
            study.cases.len(),
            summary.ran,
            summary.reused,
            summary.failed.len(),
            started.elapsed().as_secs_f64(),
            files.len(),
            args.out.display()
        );
    }
    if let Some(signal) = interrupt.received() {
        eprintln!(
            "{}: the sweep stopped; {} of {} cases are done, {} were stopped mid-run (their \
             partial results are marked INCOMPLETE){}; cases.csv and report.md in {} hold the \
             finished cases; continue with --resume",
            crate::interrupt::name(signal),
            study
                .cases
                .iter()
                .filter(|c| state(&args.out, c) == CaseState::Done)
                .count(),
            study.cases.len(),
            summary.interrupted.len(),
            if summary.failed.is_empty() {
                String::new()
            } else {
                format!(", {} failed", summary.failed.len())
            },
            args.out.display()
        );
        return Ok(ExitCode::from(128 + signal as u8));
    }
    if !summary.failed.is_empty() {
        let list: Vec<String> = summary
            .failed
            .iter()
            .map(|(id, e)| format!("{id}: {e}"))
            .collect();
        bail!(
            "{} of {} cases failed (the others are in {}; rerun them with --resume):\n{}",
            summary.failed.len(),
            study.cases.len(),
            args.out.display(),
            list.join("\n")
        );
    }
    Ok(ExitCode::SUCCESS)
}
