//! Command-line options of one validation run and of the suite.

use anyhow::{Context, Result, bail};
use contactline::stats::band::FilterKind;

/// EN 50318 analysis section, pantograph positions (m): spans 5 and 6 of 10.
pub const SECTION: (f64, f64) = (220.0, 330.0);

/// One monolithic run (every field has the baseline as default).
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Train speed (km/h).
    pub speed_kmh: f64,
    /// Penalty contact stiffness (N/m).
    pub contact_stiffness: f64,
    /// Pantograph dampings c1, c2, c3 (N s/m).
    pub dampings: [f64; 3],
    /// Rayleigh α (1/s).
    pub alpha: f64,
    /// Rayleigh β (s).
    pub beta: f64,
    /// Pantograph static uplift F0 on m1 (N).
    pub static_force: f64,
    /// Filter of the printed table (both are computed).
    pub filter: FilterKind,
    /// Line: built-in name or path.
    pub line: String,
    /// Steady-arm length replacing the line's at every support (m).
    pub steady_arm_length: Option<f64>,
    /// Contact-wire element length replacing the line's (m).
    pub contact_element: Option<f64>,
    /// Messenger-wire element length replacing the line's (m).
    pub messenger_element: Option<f64>,
    /// Time step replacing the default 0.5 ms (s).
    pub step: Option<f64>,
    /// Newton relative residual tolerance replacing the catenary's default.
    pub newton_relative_tolerance: Option<f64>,
    /// Analysis section (m).
    pub section: (f64, f64),
    /// Write the record as CSV.
    pub csv: Option<String>,
    /// Write the result as JSON (the suite's children).
    pub result_json: Option<String>,
}

impl Default for RunOptions {
    fn default() -> Self {
        let catenary = catenary::parameters::CatenaryParameters::default();
        let pantograph = pantograph_lumped::PantographParameters::default();
        Self {
            speed_kmh: 320.0, // the EN 50318 reference case, not a default
            contact_stiffness: catenary.contact_stiffness,
            dampings: pantograph.dampings,
            alpha: catenary.rayleigh_alpha,
            beta: catenary.rayleigh_beta,
            static_force: pantograph.static_force,
            filter: FilterKind::Butterworth,
            line: catenary.line,
            steady_arm_length: None,
            contact_element: None,
            messenger_element: None,
            step: None,
            newton_relative_tolerance: None,
            section: SECTION,
            csv: None,
            result_json: None,
        }
    }
}

/// The suite: every variant, written into a Markdown file.
#[derive(Debug, Clone)]
pub struct SuiteOptions {
    /// Markdown file whose generated block is replaced (created if missing).
    pub out: String,
    /// Runs at a time.
    pub jobs: usize,
    /// The `contactline` binary for the run through both FMUs (None: skip it).
    pub host_bin: Option<String>,
    /// Only the first `limit` jobs of the queue (a quick check of the suite itself).
    pub limit: Option<usize>,
    /// Directory for the runs' logs and results (default: a new temporary directory).
    pub work: Option<String>,
    /// Take a run's result from `work` when it is already there instead of running it again
    /// (resume after a failure, or re-render the tables).
    pub reuse: bool,
    /// Options put before every run's own (a quick check of the suite on a short line).
    pub base_args: Vec<String>,
}

/// What the command line asks for.
pub enum Mode {
    /// One run, table on stdout.
    Run(RunOptions),
    /// Statistics of a saved record.
    FromCsv(RunOptions, String),
    /// The whole suite.
    Suite(SuiteOptions),
}

/// Parses `args` (without the program name).
///
/// # Errors
/// An unknown option, a missing or non-numeric value.
pub fn parse(args: &[String]) -> Result<Mode> {
    let mut o = RunOptions::default();
    let mut from_csv = None;
    let mut suite: Option<SuiteOptions> = None;
    let mut jobs = 2;
    let mut host_bin = None;
    let mut skip_fmu = false;
    let mut limit = None;
    let mut work = None;
    let mut reuse = false;
    let mut base_args = Vec::new();
    let mut i = 0;
    while i < args.len() {
        let name = args[i].as_str();
        if name == "--skip-fmu" || name == "--reuse" {
            skip_fmu |= name == "--skip-fmu";
            reuse |= name == "--reuse";
            i += 1;
            continue;
        }
        let value = args
            .get(i + 1)
            .with_context(|| format!("{name} needs a value"))?
            .clone();
        let number = || -> Result<f64> {
            value
                .parse()
                .with_context(|| format!("{name} needs a number, got {value:?}"))
        };
        match name {
            "--speed" => o.speed_kmh = number()?,
            "--contact-stiffness" => o.contact_stiffness = number()?,
            "--c1" => o.dampings[0] = number()?,
            "--c2" => o.dampings[1] = number()?,
            "--c3" => o.dampings[2] = number()?,
            "--alpha" => o.alpha = number()?,
            "--beta" => o.beta = number()?,
            "--static-force" => o.static_force = number()?,
            "--steady-arm-length" => o.steady_arm_length = Some(number()?),
            "--contact-element" => o.contact_element = Some(number()?),
            "--messenger-element" => o.messenger_element = Some(number()?),
            "--step" => o.step = Some(number()?),
            "--newton-relative-tolerance" => o.newton_relative_tolerance = Some(number()?),
            "--section-start" => o.section.0 = number()?,
            "--section-end" => o.section.1 = number()?,
            "--filter" => {
                o.filter = match value.as_str() {
                    "butterworth" => FilterKind::Butterworth,
                    "brick-wall" => FilterKind::BrickWall,
                    other => bail!("unknown filter {other:?} (butterworth, brick-wall)"),
                }
            }
            "--line" => o.line = value,
            "--csv" => o.csv = Some(value),
            "--result-json" => o.result_json = Some(value),
            "--from-csv" => from_csv = Some(value),
            "--suite" => {
                suite = Some(SuiteOptions {
                    out: value,
                    jobs: 2,
                    host_bin: None,
                    limit: None,
                    work: None,
                    reuse: false,
                    base_args: Vec::new(),
                })
            }
            "--jobs" => jobs = number()? as usize,
            "--host-bin" => host_bin = Some(value),
            "--limit" => limit = Some(number()? as usize),
            "--work" => work = Some(value),
            "--base-args" => base_args = value.split_whitespace().map(String::from).collect(),
            other => bail!("unknown option {other:?}"),
        }
        i += 2;
    }
    if let Some(mut s) = suite {
        s.jobs = jobs.max(1);
        s.limit = limit;
        s.work = work;
        s.reuse = reuse;
        s.base_args = base_args;
        s.host_bin = if skip_fmu {
            None
        } else {
            Some(host_bin.unwrap_or_else(default_host_bin))
        };
        return Ok(Mode::Suite(s));
    }
    Ok(match from_csv {
        Some(path) => Mode::FromCsv(o, path),
        None => Mode::Run(o),
    })
}

/// `target/release/contactline` beside this example (`target/release/examples/…`).
fn default_host_bin() -> String {
    std::env::current_exe()
        .ok()
        .and_then(|exe| Some(exe.parent()?.parent()?.join("contactline")))
        .map_or_else(
            || "target/release/contactline".into(),
            |p| p.display().to_string(),
        )
}
