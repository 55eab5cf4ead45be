//! `contactline cosim-study [SCENARIO]`: the co-simulation error study (see
//! `contactline::study`), its Markdown table on stdout and in `--out`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Args;

use contactline::scenario::Scenario;
use contactline::scenario::overrides::Overrides;
use contactline::study::{Reference, StudyError, run_study, study_table};

use crate::interrupt;

/// Arguments of `contactline cosim-study`.
#[derive(Args)]
pub struct StudyArgs {
    /// Scenario file (TOML); without it the built-in EN 50318 320 km/h scenario.
    scenario: Option<PathBuf>,
    /// Catenary FMU replacing the scenario's.
    #[arg(long, value_name = "FMU")]
    catenary: Option<PathBuf>,
    /// Pantograph FMU replacing the scenario's (repeat for more pantographs).
    #[arg(long = "pantograph", value_name = "FMU")]
    pantographs: Vec<PathBuf>,
    /// What the runs are compared with.
    #[arg(long, value_enum, default_value = "monolithic")]
    reference: Reference,
    /// Runs at a time, 1 to 64 (each uses one core; the machine may be shared).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u16).range(1..=crate::MAX_JOBS))]
    jobs: u16,
    /// Write the Markdown table to this file as well as to stdout.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

/// Runs the command.
///
/// # Errors
/// Bad input, a failed run, or `--out` that cannot be written.
pub fn run(args: &StudyArgs) -> Result<ExitCode> {
    if let Some(out) = &args.out {
        let inputs: Vec<&std::path::Path> = args.scenario.iter().map(PathBuf::as_path).collect();
        contactline::output_file::check_output_file(out, &inputs).map_err(anyhow::Error::msg)?;
    }
    let mut scenario = Scenario::from_file_or_builtin(args.scenario.as_deref())?;
    scenario.apply(&Overrides {
        catenary: args.catenary.clone(),
        pantographs: args.pantographs.clone(),
        ..Overrides::default()
    })?;
    contactline::scenario::track::check_section(&scenario)?;
    let reference_name = match args.reference {
        Reference::Monolithic => {
            "the monolithic run at the same step (catenary internal step = communication step)"
                .to_string()
        }
        Reference::FineIterative => "iterative master at 0.125 ms".to_string(),
    };
    // Captured once: the tree may move on (other commits) while the study runs.
    let commit = git_commit();
    let total_runs = contactline::study::study_runs().len()
        + match args.reference {
            Reference::Monolithic => contactline::study::STUDY_STEPS.len(),
            Reference::FineIterative => 1,
        };
    // `note`: None for the finished study, else what the table is (partial, interrupted).
    let render = |study: &contactline::study::ErrorStudy, note: Option<&str>| {
        format!(
            "Scenario: {} ({} km/h, section {} m to {} m, filter {:?}; leading pantograph), \
             contactline {} started at `{}`{}.\n\n{}",
            scenario.title,
            scenario.simulation.speed_kmh,
            scenario.analysis.start_m,
            scenario.analysis.end_m,
            scenario.analysis.filter,
            env!("CARGO_PKG_VERSION"),
            commit,
            note.map_or(String::new(), |note| format!(" — {note}")),
            study_table(&reference_name, study)
        )
    };
    let interrupt =
        interrupt::Interrupt::install().context("installing the SIGINT/SIGTERM/SIGHUP handlers")?;
    let stop = || {
        interrupt
            .received()
            .map(|signal| format!("interrupted by {}", interrupt::name(signal)))
    };
    let outcome = run_study(
        &scenario,
        args.reference,
        usize::from(args.jobs),
        &|row, partial| {
            let s = &row.stats;
            eprintln!(
                "{} at {} ms: Fm {:.3} N, σ {:.3} N, max {:.2} N, min {:.2} N ({:.1} s wall)",
                row.master,
                row.step_s * 1e3,
                s.mean,
                s.std,
                s.max,
                s.min,
                row.wall_time_s
            );
            let note = format!(
                "PARTIAL: {} of {total_runs} runs so far",
                partial.references.len() + partial.rows.len()
            );
            if let Some(path) = &args.out
                && let Err(error) =
                    contactline::output_file::write(path, render(partial, Some(&note)))
            {
                eprintln!("cannot write {}: {error}", path.display());
            }
        },
        &stop,
    );
    let (table, stopped) = match outcome {
        Ok(study) => (render(&study, None), None),
        Err(StudyError::Interrupted {
            reason,
            partial,
            finished,
            total,
        }) => {
            let note = format!("INCOMPLETE: {reason}; {finished} of {total} runs finished");
            (render(&partial, Some(&note)), Some(note))
        }
        Err(error) => return Err(error.into()),
    };
    out!("{table}");
    if let Some(path) = &args.out {
        contactline::output_file::write(path, &table)
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if let (Some(note), Some(signal)) = (stopped, interrupt.received()) {
        eprintln!(
            "{}: the study stopped ({note}); the table of the finished runs is above{}",
            interrupt::name(signal),
            args.out
                .as_ref()
                .map_or(String::new(), |path| format!(" and in {}", path.display()))
        );
        return Ok(ExitCode::from(128 + signal as u8));
    }
    Ok(ExitCode::SUCCESS)
}

/// The commit the working tree is at (for the study's provenance), or "unknown".
fn git_commit() -> String {
    std::process::Command::new("git")
        .args(["describe", "--always", "--dirty"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into())
}
