//! `contactline run [SCENARIO | PACKAGE.ssp]`: co-simulate a scenario (or run it monolithic),
//! stream the time series into `--out`, analyse it and write the result files.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use contactline::assessment::PantographResult;
use contactline::cosim::{self, RunOptions};
use contactline::output::{CsvStream, OutputDir};
use contactline::record::Progress;
use contactline::run_files::{Series, analyse_and_write};
use contactline::scenario::Scenario;
use contactline::scenario::overrides::Overrides;
use contactline::stats::band::FilterKind;
use contactline_engine::master::settings::{Hold, MasterKind};

use crate::interrupt;

/// Arguments of `contactline run`.
#[derive(Args)]
pub struct RunArgs {
    /// Scenario file (TOML) or SSP package (.ssp); without it the built-in EN 50318 320 km/h
    /// scenario is run.
    scenario: Option<PathBuf>,
    /// Start of the analysis section, m (for an .ssp package that does not give it).
    #[arg(long, value_name = "M", requires = "analysis_end")]
    analysis_start: Option<f64>,
    /// End of the analysis section, m (for an .ssp package that does not give it).
    #[arg(long, value_name = "M", requires = "analysis_start")]
    analysis_end: Option<f64>,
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
    /// Catenary model: nonlinear (the Catenary FMU's default: the full model, the reference),
    /// linearised (fastest) or split (the nonlinear force through the linearised matrices);
    /// accuracy and speed in docs/performance.md; sets the catenary parameter `model`.
    #[arg(long, value_name = "MODEL", value_parser = ["linearised", "nonlinear", "split"])]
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
    outln!(
        "{:<14} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>9} {:>7} {:>9} {:>8}",
        "pantograph",
        "Fm N",
        "σ N",
        "σ0-2",
        "σ0-5",
        "σ5-20",
        "max N",
        "min N",
        "raw min N",
        "loss %",
        "uplift mm",
        "EN50367"
    );
    for r in results {
        let s = &r.stats;
        outln!(
            "{:<14} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>9.2} {:>7.3} {:>9} {:>8}",
            r.name,
            s.mean,
            s.std,
            s.std_0_2,
            s.std_0_5,
            s.std_5_20,
            s.max,
            s.min,
            r.unfiltered_extremes.0,
            s.loss_of_contact * 100.0,
            s.max_support_uplift
                .map_or("n/a".into(), |u| format!("{:.1}", u * 1e3)),
            if r.verdict.pass { "pass" } else { "no pass" }
        );
    }
}

/// What `contactline run` does while the run steps: progress bar, streamed time series,
/// interrupt check.
struct Recorder<'a> {
    out: &'a mut OutputDir,
    csv: Option<CsvStream>,
    bar: &'a ProgressBar,
    started: Instant,
    step_s: f64,
    interrupt: &'a interrupt::Interrupt,
    last: (usize, f64),
}

impl Progress for Recorder<'_> {
    fn step(&mut self, n: usize, _total: usize, time: f64) {
        self.last = (n, time);
        if n.is_multiple_of(50) {
            let elapsed = self.started.elapsed().as_secs_f64().max(1e-9);
            let simulated = n as f64 * self.step_s;
            self.bar.set_position(n as u64);
            self.bar.set_message(format!(
                "t = {time:.3} s, wall ÷ simulated {:.3}",
                elapsed / simulated.max(1e-9)
            ));
        }
    }

    fn start(&mut self, names: &[String]) -> Result<(), String> {
        self.csv = Some(self.out.begin(names).map_err(|e| e.to_string())?);
        Ok(())
    }

    fn row(&mut self, row: &[f64]) -> Result<(), String> {
        match &mut self.csv {
            Some(csv) => csv.row(row),
            None => Ok(()),
        }
    }

    fn stop(&mut self) -> Option<String> {
        let (n, time) = self.last;
        self.interrupt.received().map(|signal| {
            format!(
                "interrupted by {} after step {n} (t = {time} s)",
                interrupt::name(signal)
            )
        })
    }
}

/// Whether `path` names an SSP package.
fn is_ssp(path: &std::path::Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp"))
}

/// Runs the command.
///
/// # Errors
/// Bad input, a failed setup, or an incomplete run (its partial results written).
pub fn run(args: &RunArgs) -> Result<ExitCode> {
    let analysis = args.analysis_start.zip(args.analysis_end);
    // An .ssp package is unpacked for the whole run (the FMUs are loaded from there).
    let mut _package = None;
    let mut scenario = match args.scenario.as_deref() {
        Some(path) if is_ssp(path) => {
            let imported = contactline::ssp::import(
                path,
                &contactline::ssp::ImportOptions {
                    step_s: args.step,
                    analysis,
                    temp_parent: None,
                },
            )
            .with_context(|| format!("reading the SSP package {}", path.display()))?;
            let scenario = imported.scenario.clone();
            // The import leaves the speed to the host unless the FMU's speed is not in m/s;
            // then an override would change the report but not what runs.
            let speed = &scenario.catenary.variables.speed;
            if args.speed.is_some() && scenario.catenary.parameters.contains_key(speed) {
                bail!(
                    "--speed cannot change the SSP package {}: its catenary parameter '{speed}' \
                     fixes the speed the FMU runs at; export the package again with --speed",
                    path.display()
                );
            }
            _package = Some(imported);
            scenario
        }
        path => {
            let mut scenario = Scenario::from_file_or_builtin(path)?;
            if let Some((start, end)) = analysis {
                scenario.analysis.start_m = start;
                scenario.analysis.end_m = end;
                scenario.validate("the command line")?;
            }
            scenario
        }
    };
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
    contactline::reference::check(&scenario)?;
    let master_name = if args.monolithic {
        "monolithic"
    } else {
        scenario.simulation.master.as_str()
    };
    // Checked and locked before anything is loaded; the previous run's files are replaced only
    // once stepping starts.
    let dir = scenario.output.dir.clone();
    let mut out = OutputDir::prepare(&dir)?;
    let interrupt =
        interrupt::Interrupt::install().context("installing the SIGINT/SIGTERM/SIGHUP handlers")?;
    let bar = progress_bar(scenario.step_count(), args.quiet);
    let step_s = scenario.simulation.step_s;
    let mut recorder = Recorder {
        out: &mut out,
        csv: None,
        bar: &bar,
        started: Instant::now(),
        step_s,
        interrupt: &interrupt,
        last: (0, scenario.simulation.start_time_s),
    };
    let options = RunOptions {
        echo_fmu_log: args.fmu_log,
        temp_parent: None,
    };
    let outcome = if args.monolithic {
        contactline::monolithic::run(&scenario, &mut recorder).map_err(anyhow::Error::from)
    } else {
        cosim::run(&scenario, &options, &mut recorder)
            .with_context(|| format!("setting up the co-simulation of '{}'", scenario.title))
    };
    let csv = recorder.csv.take();
    let mut outcome = match outcome {
        Ok(outcome) => outcome,
        Err(error) => {
            bar.finish_and_clear();
            if csv.is_none() {
                out.abandon();
            }
            return Err(error);
        }
    };
    bar.finish_and_clear();
    let mut files = Vec::new();
    if let Some(csv) = csv {
        match csv.finish() {
            Ok(path) => files.push(path),
            Err(error) => {
                outcome.failure = Some(match outcome.failure.take() {
                    Some(failure) => format!("{failure}\n({error})"),
                    None => error,
                })
            }
        }
    }
    let written = analyse_and_write(&scenario, master_name, &outcome, Series::Streamed)
        .with_context(|| format!("writing results to {}", dir.display()))?;
    files.extend(written.files);
    let (results, failure) = (written.results, written.failure);
    out.record_files(&files)?;
    if !args.quiet {
        if !results.is_empty() {
            print_table(&results);
            if let Some(section) = contactline::reference::terminal_section(&scenario, &results) {
                out!("\n{section}");
            }
        }
        let simulated = outcome.completed_steps as f64 * step_s;
        outln!(
            "catenary model {}; filter {:?}; results in {} ({} files)",
            outcome.catenary_model,
            scenario.analysis.filter,
            dir.display(),
            files.len()
        );
        outln!(
            "{} steps: {:.2} s wall time for {simulated:.3} s simulated, {}",
            outcome.completed_steps,
            outcome.wall_time_s,
            contactline::report::speed_against_real_time(outcome.wall_time_s, simulated)
        );
        if let Some(times) = &outcome.catenary_step_times {
            outln!(
                "catenary doStep wall time per {} ms communication step: {times}",
                step_s * 1e3
            );
        }
    }
    if let Some(signal) = interrupt.received() {
        eprintln!(
            "{}: the run stopped after {} of {} steps; what it produced is in {} (marked \
             INCOMPLETE)",
            interrupt::name(signal),
            outcome.completed_steps,
            outcome.total_steps,
            dir.display()
        );
        return Ok(ExitCode::from(128 + signal as u8));
    }
    if let Some(failure) = failure {
        bail!(
            "the run is incomplete ({} of {} steps); partial results in {}: {failure}",
            outcome.completed_steps,
            outcome.total_steps,
            dir.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}
