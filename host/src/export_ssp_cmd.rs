//! `contactline export-ssp [SCENARIO] --out FILE.ssp`: a scenario's coupled system as an SSP 1.0
//! package (see `contactline::ssp`).

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;

use contactline::cosim::RunOptions;
use contactline::scenario::Scenario;
use contactline::scenario::overrides::Overrides;
use contactline_engine::master::settings::{Hold, MasterKind};

/// Arguments of `contactline export-ssp`.
#[derive(Args)]
pub struct ExportArgs {
    /// Scenario file (TOML); without it the built-in EN 50318 320 km/h scenario.
    scenario: Option<PathBuf>,
    /// The package to write (.ssp; replaced if it exists).
    #[arg(long, value_name = "FILE.ssp")]
    out: PathBuf,
    /// Catenary FMU replacing the scenario's.
    #[arg(long, value_name = "FMU")]
    catenary: Option<PathBuf>,
    /// Pantograph FMU replacing the scenario's (repeat for more pantographs).
    #[arg(long = "pantograph", value_name = "FMU")]
    pantographs: Vec<PathBuf>,
    /// Distance between consecutive pantographs, m (default: the scenario's, else 200).
    #[arg(long, value_name = "M")]
    pantograph_spacing: Option<f64>,
    /// Train speed, km/h.
    #[arg(long, value_name = "KMH")]
    speed: Option<f64>,
    /// Master recorded for `contactline run FILE.ssp`.
    #[arg(long, value_enum)]
    master: Option<MasterKind>,
    /// Hold recorded for `contactline run FILE.ssp`.
    #[arg(long, value_enum)]
    hold: Option<Hold>,
    /// Catenary model (as `run`): sets the catenary parameter `model` in the package.
    #[arg(long, value_name = "MODEL", value_parser = ["linearised", "nonlinear", "split"])]
    catenary_model: Option<String>,
    /// Relative Newton tolerance of the nonlinear catenary model (as `run`): sets the catenary
    /// parameter `newton_relative_tolerance` in the package.
    #[arg(long, value_name = "TOL")]
    newton_relative_tolerance: Option<f64>,
    /// Communication step, s.
    #[arg(long, value_name = "S")]
    step: Option<f64>,
}

/// Runs the command.
///
/// # Errors
/// Bad input, or a package that cannot be written.
pub fn run(args: &ExportArgs) -> Result<()> {
    // The scenario file here; the FMUs and line file it names in `ssp::export`.
    let inputs: Vec<&std::path::Path> = args.scenario.iter().map(PathBuf::as_path).collect();
    contactline::output_file::check_output_file(&args.out, &inputs).map_err(anyhow::Error::msg)?;
    let mut scenario = Scenario::from_file_or_builtin(args.scenario.as_deref())?;
    scenario.apply(&Overrides {
        catenary: args.catenary.clone(),
        pantographs: args.pantographs.clone(),
        pantograph_spacing_m: args.pantograph_spacing,
        speed_kmh: args.speed,
        master: args.master,
        hold: args.hold,
        step_s: args.step,
        catenary_model: args.catenary_model.clone(),
        newton_relative_tolerance: args.newton_relative_tolerance,
        ..Overrides::default()
    })?;
    contactline::scenario::track::check_section(&scenario)?;
    let exported = contactline::ssp::export(&scenario, &args.out, &RunOptions::default())
        .with_context(|| format!("exporting '{}' to {}", scenario.title, args.out.display()))?;
    let p = &exported.package;
    outln!(
        "wrote {}: SSP 1.0, {} components ({}), {} connections, {} s to {} s at {} s steps; \
         files: {}",
        args.out.display(),
        p.components.len(),
        p.components
            .iter()
            .map(|c| c.name.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        p.connections.len(),
        p.start_time.unwrap_or(0.0),
        p.stop_time.unwrap_or(0.0),
        p.step_size.unwrap_or(0.0),
        exported.files.join(", ")
    );
    Ok(())
}
