//! Command-line options of `contactline validate`: one validation run, a saved record, or the
//! suite.

use clap::{Args, Parser};
use contactline::stats::band::FilterKind;

/// EN 50318 analysis section, pantograph positions (m): spans 5 and 6 of 10.
pub const SECTION: (f64, f64) = (220.0, 330.0);

/// `contactline validate`.
#[derive(Args, Debug, Clone)]
pub struct ValidateArgs {
    /// The case of one run (or of the record read by --from-csv).
    #[command(flatten)]
    pub run: RunOptions,
    /// Statistics of a record written by --csv, without simulating.
    #[arg(long, value_name = "FILE", conflicts_with = "suite")]
    pub from_csv: Option<String>,
    /// Every variant of docs/validation.md (baseline, brick-wall, calibration, 250 km/h,
    /// sensitivity, numerics, through both FMUs, statics), written between the generated
    /// markers of FILE.
    #[arg(long, value_name = "FILE.md")]
    pub suite: Option<String>,
    /// Options of the suite.
    #[command(flatten)]
    pub suite_options: SuiteArgs,
}

/// One monolithic run (every option has the baseline as default).
#[derive(Args, Debug, Clone)]
pub struct RunOptions {
    /// Train speed, km/h (the EN 50318 reference case).
    #[arg(long = "speed", value_name = "KMH", default_value_t = 320.0)]
    pub speed_kmh: f64,
    /// Penalty contact stiffness, N/m.
    #[arg(long, value_name = "N/M", default_value_t = catenary::parameters::CONTACT_STIFFNESS.default)]
    pub contact_stiffness: f64,
    /// Pantograph damping c1 (frame), N s/m.
    #[arg(long = "c1", value_name = "N S/M", default_value_t = REFERENCE.dampings[0])]
    pub c1: f64,
    /// Pantograph damping c2, N s/m.
    #[arg(long = "c2", value_name = "N S/M", default_value_t = REFERENCE.dampings[1])]
    pub c2: f64,
    /// Pantograph damping c3 (head), N s/m.
    #[arg(long = "c3", value_name = "N S/M", default_value_t = REFERENCE.dampings[2])]
    pub c3: f64,
    /// Rayleigh α, 1/s.
    #[arg(long, value_name = "1/S", default_value_t = catenary::parameters::RAYLEIGH_ALPHA.default)]
    pub alpha: f64,
    /// Rayleigh β, s.
    #[arg(long, value_name = "S", default_value_t = catenary::parameters::RAYLEIGH_BETA.default)]
    pub beta: f64,
    /// Pantograph static uplift F0 on m1, N.
    #[arg(long, value_name = "N", default_value_t = REFERENCE.static_force)]
    pub static_force: f64,
    /// Filter of the printed table (both are computed).
    #[arg(long, value_enum, default_value_t = FilterKind::Butterworth)]
    pub filter: FilterKind,
    /// Line: built-in name or path.
    #[arg(long, value_name = "NAME|PATH", default_value = catenary::parameters::DEFAULT_LINE)]
    pub line: String,
    /// Steady-arm length replacing the line's at every support, m.
    #[arg(long, value_name = "M")]
    pub steady_arm_length: Option<f64>,
    /// Contact-wire element length replacing the line's, m.
    #[arg(long, value_name = "M")]
    pub contact_element: Option<f64>,
    /// Messenger-wire element length replacing the line's, m.
    #[arg(long, value_name = "M")]
    pub messenger_element: Option<f64>,
    /// Time step replacing the catenary's default, s.
    #[arg(long, value_name = "S")]
    pub step: Option<f64>,
    /// Newton relative residual tolerance replacing the catenary's default (catenary
    /// parameter `newton_relative_tolerance`).
    #[arg(long, value_name = "TOL")]
    pub newton_relative_tolerance: Option<f64>,
    /// Catenary model replacing the default nonlinear one (catenary parameter `model`).
    #[arg(long, value_name = "MODEL", value_parser = ["linearised", "nonlinear", "split"])]
    pub catenary_model: Option<String>,
    /// Start of the analysis section, pantograph position, m.
    #[arg(long, value_name = "M", default_value_t = SECTION.0)]
    pub section_start: f64,
    /// End of the analysis section, m (the run ends 25 m after it).
    #[arg(long, value_name = "M", default_value_t = SECTION.1)]
    pub section_end: f64,
    /// Write t, x, F, wire height, head position as CSV.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<String>,
    /// Write both filters' statistics and the run's data as JSON (the suite's children).
    #[arg(long, value_name = "FILE")]
    pub result_json: Option<String>,
}

/// The reference pantograph, whose values are the defaults of the pantograph options.
const REFERENCE: pantograph_lumped::PantographParameters =
    pantograph_lumped::PantographParameters::REFERENCE;

/// Only [`RunOptions`], to build the defaults from the options' own.
#[derive(Parser)]
struct RunOnly {
    #[command(flatten)]
    run: RunOptions,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOnly::parse_from(["validate"]).run
    }
}

impl RunOptions {
    /// Pantograph dampings c1, c2, c3 (N s/m).
    pub fn dampings(&self) -> [f64; 3] {
        [self.c1, self.c2, self.c3]
    }

    /// Analysis section (m).
    pub fn section(&self) -> (f64, f64) {
        (self.section_start, self.section_end)
    }
}

/// Options of `--suite`.
#[derive(Args, Debug, Clone)]
pub struct SuiteArgs {
    /// Runs at a time (each a `nice -n 10` child).
    #[arg(long, value_name = "N", default_value_t = 2, requires = "suite",
          value_parser = clap::value_parser!(u16).range(1..=64))]
    pub jobs: u16,
    /// Leave out the run through both FMUs.
    #[arg(long, requires = "suite")]
    pub skip_fmu: bool,
    /// Directory for the runs' logs and results (default: a new temporary directory).
    #[arg(long, value_name = "DIR", requires = "suite")]
    pub work: Option<String>,
    /// Take a run's result from --work DIR when it is already there instead of running it
    /// again (resume after a failure, or re-render the tables).
    #[arg(long, requires = "work")]
    pub reuse: bool,
    /// Only the first N queued runs (a quick check of the suite itself).
    #[arg(long, value_name = "N", requires = "suite")]
    pub limit: Option<usize>,
    /// Options put before every run's own (e.g. a short line, to check the suite itself; the
    /// tables are then not EN 50318's).
    #[arg(
        long,
        value_name = "ARGS",
        allow_hyphen_values = true,
        requires = "suite"
    )]
    pub base_args: Option<String>,
}

/// The suite: every variant, written into a Markdown file.
#[derive(Debug, Clone)]
pub struct SuiteOptions {
    /// Markdown file whose generated block is replaced (created if missing).
    pub out: String,
    /// Runs at a time.
    pub jobs: usize,
    /// Run the case through both FMUs too (`contactline run`).
    pub with_fmu: bool,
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

impl SuiteOptions {
    /// The suite writing into `out` with `args`.
    pub fn new(out: &str, args: &SuiteArgs) -> Self {
        Self {
            out: out.to_string(),
            jobs: usize::from(args.jobs),
            with_fmu: !args.skip_fmu,
            limit: args.limit,
            work: args.work.clone(),
            reuse: args.reuse,
            base_args: args
                .base_args
                .as_deref()
                .unwrap_or_default()
                .split_whitespace()
                .map(String::from)
                .collect(),
        }
    }
}
