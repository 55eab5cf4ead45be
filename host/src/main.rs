//! `contactline`: co-simulate a catenary FMU with pantograph FMUs and report EN 50318 / EN 50367
//! results (`contactline run`), or analyse a line statically (`contactline statics`), or
//! validate the catenary against EN 50318 (`contactline validate`).
//!
//! Modules form a ladder, each using only those above it (host/tests/module_ladder.rs checks
//! it), all of them above the library `contactline`: [`interrupt`] (signals) → [`run_cmd`] ·
//! [`cosim_study_cmd`] · [`export_ssp_cmd`] · [`statics_cmd`] · [`sweep_cmd`] ·
//! [`validate_cmd`] (one command each) → this file (the arguments and the dispatch).

/// `print!` that does not panic when stdout is gone (`contactline sweep --list | head`): a
/// closed pipe or full disk on stdout stops the printing, never the run, whose results are files.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($arg)*);
    }};
}

/// `println!` with the same tolerance as [`out!`].
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

mod cosim_study_cmd;
mod export_ssp_cmd;
mod interrupt;
mod run_cmd;
mod statics_cmd;
mod sweep_cmd;
mod validate_cmd;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Most `cosim-study --jobs` and `sweep --jobs`: each run or case takes one core and its own
/// catenary model in memory, so a value like 100 000 is a typo to refuse, not a request.
const MAX_JOBS: i64 = 64;

#[derive(Parser)]
#[command(
    name = "contactline",
    version,
    about = "Pantograph–catenary co-simulation over FMI 2.0 / 3.0"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Co-simulate a scenario (default: EN 50318 reference case at 320 km/h) and write results.
    Run(run_cmd::RunArgs),
    /// Co-simulation error study: every master at 0.25, 0.5 and 1 ms against a reference.
    CosimStudy(cosim_study_cmd::StudyArgs),
    /// Form-finding and static analysis of a line.
    Statics(statics_cmd::StaticsArgs),
    /// Parameter study: every case of a study file, in parallel and resumable.
    Sweep(sweep_cmd::SweepArgs),
    /// EN 50318 validation, monolithic, beside the reference statistics: one variant, a saved
    /// record, or the whole suite of docs/validation.md.
    Validate(Box<validate_cmd::ValidateArgs>),
    /// Write a scenario's coupled system as an SSP 1.0 package (FMUs, connections, parameter
    /// values, default experiment) for system simulators.
    ExportSsp(export_ssp_cmd::ExportArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run_cmd::run(args),
        Command::CosimStudy(args) => cosim_study_cmd::run(args),
        Command::Statics(args) => statics_cmd::run(args),
        Command::Sweep(args) => sweep_cmd::run(args),
        Command::Validate(args) => validate_cmd::run(args).map(|()| ExitCode::SUCCESS),
        Command::ExportSsp(args) => export_ssp_cmd::run(args).map(|()| ExitCode::SUCCESS),
    };
    match result {
        Ok(code) => code,
        Err(error) => {
            eprintln!("error: {}", error_chain(&error));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes, "a: b: c", without repeating a cause that an error's own message
/// already contains (our error types print their source in their message).
fn error_chain(error: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in error.chain() {
        let message = cause.to_string();
        if text.contains(&message) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&message);
    }
    text
}
