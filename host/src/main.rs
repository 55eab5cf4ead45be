//! `contactline`: co-simulate a catenary FMU with pantograph FMUs and report EN 50318 / EN 50367
//! results (`contactline run`), or analyse a line statically (`contactline statics`).

mod statics_cmd;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};

use contactline::analysis::{PantographResult, analyse};
use contactline::cosim::{self, RunOptions};
use contactline::report::{RunInfo, write_results};
use contactline::scenario::overrides::Overrides;
use contactline::scenario::{Hold, MasterKind, Scenario};
use contactline::stats::band::FilterKind;
use contactline::study::{Reference, run_study, study_table};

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
    Run(RunArgs),
    /// Co-simulation error study: every master at 0.25, 0.5 and 1 ms against a reference.
    CosimStudy(StudyArgs),
    /// Form-finding and static analysis of a line.
    Statics(statics_cmd::StaticsArgs),
}

#[derive(Args)]
struct StudyArgs {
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
    /// Runs at a time (each uses one core; the machine may be shared).
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Write the Markdown table to this file as well as to stdout.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Args)]
struct RunArgs {
    /// Scenario file (TOML); without it the built-in EN 50318 320 km/h scenario is run.
    scenario: Option<PathBuf>,
    /// Catenary FMU replacing the scenario's.
    #[arg(long, value_name = "FMU")]
    catenary: Option<PathBuf>,
    /// Pantograph FMU; give it twice for two pantographs (the second --pantograph-spacing
    /// behind the first).
    #[arg(long = "pantograph", value_name = "FMU")]
    pantographs: Vec<PathBuf>,
    /// Distance between consecutive pantographs, m (default: the scenario's, else 200).
    #[arg(long, value_name = "M")]
    pantograph_spacing: Option<f64>,
    /// Train speed, km/h (the stop time is scaled to cover the same distance).
    #[arg(long, value_name = "KMH")]
    speed: Option<f64>,
    /// Co-simulation master.
    #[arg(long, value_enum)]
    master: Option<MasterKind>,
    /// Input hold of the jacobi and gauss-seidel masters.
    #[arg(long, value_enum)]
    hold: Option<Hold>,
    /// Communication step, s.
    #[arg(long, value_name = "S")]
    step: Option<f64>,
    /// Zero-phase filter for the statistics.
    #[arg(long, value_enum)]
    filter: Option<FilterKind>,
    /// Run the monolithic reference (catenary and pantograph models in-process, no FMI).
    #[arg(long)]
    monolithic: bool,
    /// Catenary model: linearised (the Catenary FMU's default) or nonlinear (the full model,
    /// the reference); sets the catenary parameter `model`.
    #[arg(long, value_name = "MODEL", value_parser = ["linearised", "nonlinear"])]
    catenary_model: Option<String>,
    /// Relative Newton tolerance of the nonlinear catenary model (e.g. 1e-8 for a tight
    /// reference); sets the catenary parameter `newton_relative_tolerance`.
    #[arg(long, value_name = "TOL")]
    newton_relative_tolerance: Option<f64>,
    /// Output directory (default: the scenario's).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// No progress bar and no tables; errors only.
    #[arg(long)]
    quiet: bool,
    /// Print the FMUs' log messages.
    #[arg(long)]
    fmu_log: bool,
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Run(args) => run(args),
        Command::CosimStudy(args) => study(args),
        Command::Statics(args) => statics_cmd::run(args),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

fn progress_bar(total: usize, quiet: bool) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{wide_bar}] {pos}/{len} steps, ETA {eta_precise} {msg}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar
}

fn print_table(results: &[PantographResult]) {
    println!(
        "{:<14} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>9} {:>8}",
        "pantograph",
        "Fm N",
        "σ N",
        "σ0-2",
        "σ0-5",
        "σ5-20",
        "max N",
        "min N",
        "loss %",
        "uplift mm",
        "EN50367"
    );
    for r in results {
        let s = &r.stats;
        println!(
            "{:<14} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>7.3} {:>9} {:>8}",
            r.name,
            s.mean,
            s.std,
            s.std_0_2,
            s.std_0_5,
            s.std_5_20,
            s.max,
            s.min,
            s.loss_of_contact * 100.0,
            s.max_support_uplift
                .map_or("n/a".into(), |u| format!("{:.1}", u * 1e3)),
            if r.verdict.pass { "pass" } else { "no pass" }
        );
    }
}

/// The scenario file, or the built-in default when none is given.
fn load_scenario(path: Option<&std::path::Path>) -> Result<Scenario> {
    Ok(match path {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::builtin_default()?,
    })
}

fn run(args: &RunArgs) -> Result<()> {
    let mut scenario = load_scenario(args.scenario.as_deref())?;
    scenario.apply(&Overrides {
        catenary: args.catenary.clone(),
        pantographs: args.pantographs.clone(),
        pantograph_spacing_m: args.pantograph_spacing,
        speed_kmh: args.speed,
        master: args.master,
        hold: args.hold,
        step_s: args.step,
        filter: args.filter,
        out: args.out.clone(),
        catenary_model: args.catenary_model.clone(),
        newton_relative_tolerance: args.newton_relative_tolerance,
    })?;
    contactline::scenario::track::check_section(&scenario)?;
    let master_name = if args.monolithic {
        "monolithic"
    } else {
        scenario.simulation.master.as_str()
    };
    let bar = progress_bar(scenario.step_count(), args.quiet);
    let started = Instant::now();
    let step_s = scenario.simulation.step_s;
    let mut progress = |n: usize, _total: usize, time: f64| {
        if n.is_multiple_of(50) {
            let elapsed = started.elapsed().as_secs_f64().max(1e-9);
            let simulated = n as f64 * step_s;
            bar.set_position(n as u64);
            bar.set_message(format!(
                "t = {time:.3} s, wall ÷ simulated {:.3}",
                elapsed / simulated.max(1e-9)
            ));
        }
    };
    let options = RunOptions {
        echo_fmu_log: args.fmu_log,
        temp_parent: None,
    };
    let outcome = if args.monolithic {
        contactline::monolithic::run(&scenario, &mut progress)?
    } else {
        cosim::run(&scenario, &options, &mut progress)
            .with_context(|| format!("setting up the co-simulation of '{}'", scenario.title))?
    };
    bar.finish_and_clear();
    let (results, failure) = match analyse(&scenario, &outcome) {
        Ok(results) => (results, outcome.failure.clone()),
        Err(error) => {
            let failure = match &outcome.failure {
                Some(run_failure) => format!("{run_failure}\n(analysis: {error})"),
                None => format!("analysis: {error}"),
            };
            (Vec::new(), Some(failure))
        }
    };
    let info = RunInfo {
        scenario: &scenario,
        master: master_name,
        failure: failure.clone(),
    };
    let dir = &scenario.output.dir;
    let files = write_results(dir, &info, &outcome, &results)
        .with_context(|| format!("writing results to {}", dir.display()))?;
    if !args.quiet {
        if !results.is_empty() {
            print_table(&results);
        }
        let simulated = outcome.completed_steps as f64 * step_s;
        println!(
            "catenary model {}; filter {:?}; results in {} ({} files)",
            outcome.catenary_model,
            scenario.analysis.filter,
            dir.display(),
            files.len()
        );
        println!(
            "{} steps: {:.2} s wall time for {simulated:.3} s simulated, {}",
            outcome.completed_steps,
            outcome.wall_time_s,
            contactline::report::speed_against_real_time(outcome.wall_time_s, simulated)
        );
    }
    if let Some(failure) = failure {
        bail!(
            "the run is incomplete ({} of {} steps); partial results in {}: {failure}",
            outcome.completed_steps,
            outcome.total_steps,
            dir.display()
        );
    }
    Ok(())
}

fn study(args: &StudyArgs) -> Result<()> {
    let mut scenario = load_scenario(args.scenario.as_deref())?;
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
    let render = |study: &contactline::study::Study, complete: bool| {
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
            if complete {
                String::new()
            } else {
                format!(
                    " — PARTIAL: {} of {} runs so far",
                    study.references.len() + study.rows.len(),
                    contactline::study::study_runs().len()
                        + match args.reference {
                            Reference::Monolithic => contactline::study::STUDY_STEPS.len(),
                            Reference::FineIterative => 1,
                        }
                )
            },
            study_table(&reference_name, study)
        )
    };
    let study = run_study(&scenario, args.reference, args.jobs, &|row, partial| {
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
        if let Some(path) = &args.out
            && let Err(error) = std::fs::write(path, render(partial, false))
        {
            eprintln!("cannot write {}: {error}", path.display());
        }
    })?;
    let table = render(&study, true);
    print!("{table}");
    if let Some(path) = &args.out {
        std::fs::write(path, &table).with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(())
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
