//! `contactline validate`: EN 50318 validation, monolithic: the 10-span reference catenary
//! (catenary crate, ANCF, moving penalty contact) strongly coupled with the three-mass
//! reference pantograph (pantograph-lumped), at 320 km/h, run by the host's monolithic runner
//! (`contactline::monolithic`, the one behind `contactline run --monolithic`); statistics over
//! the central analysis section (220–330 m, spans 5–6 of 10) with the host's filters, beside
//! the reference benchmark ([`contactline::reference::validation`]).
//!
//! `contactline validate [options]` runs one variant and prints its table; `--from-csv FILE`
//! re-evaluates a saved record; `--suite FILE.md` runs every variant of docs/validation.md as
//! child processes of this binary and writes the generated block of FILE.md. `cargo xtask
//! validate` builds the FMUs and the host and runs `--suite docs/validation.md`.

mod options;
mod report;
mod run;
mod suite;
mod table;

use anyhow::Result;
use contactline::stats::band::FilterKind;

pub use options::ValidateArgs;
use options::{RunOptions, SuiteOptions};

fn print_single(o: &RunOptions) -> Result<()> {
    let result = run::simulate(o)?;
    if let Some(path) = &o.result_json {
        std::fs::write(path, serde_json::to_string_pretty(&result)?)?;
    }
    let (start, end) = o.section();
    outln!(
        "EN 50318 reference case, monolithic, {} km/h; section {start}–{end} m ({} samples at {} Hz); filter: {}; σ population",
        o.speed_kmh,
        result.section_samples,
        1.0 / result.dt,
        o.filter.describe()
    );
    outln!(
        "line {}; catenary {}; k_c = {} N/m, pantograph c = {:?} N s/m, F0 = {} N, Rayleigh α = {} 1/s, β = {} s\n",
        o.line,
        result.catenary_model,
        o.contact_stiffness,
        o.dampings(),
        o.static_force,
        o.alpha,
        o.beta
    );
    out!(
        "{}",
        table::against_target(result.stats(o.filter), Some(result.max_support_uplift))
    );
    outln!(
        "\n{} unknowns; set-up {:.1} s; {} steps of {} s in {:.1} s wall: wall/simulated = {:.1}",
        result.unknowns,
        result.setup_s,
        result.steps,
        result.dt,
        result.wall_s,
        result.wall_s / result.simulated_s
    );
    Ok(())
}

/// Runs `contactline validate`.
///
/// # Errors
/// A failed run, an unreadable record, or a failed suite.
pub fn run(args: &ValidateArgs) -> Result<()> {
    let o = &args.run;
    if let Some(out) = &args.suite {
        return suite::run(&SuiteOptions::new(out, &args.suite_options));
    }
    let Some(path) = &args.from_csv else {
        return print_single(o);
    };
    let (butterworth, brick_wall, samples) = run::from_csv(o, path)?;
    let stats = match o.filter {
        FilterKind::BrickWall => brick_wall,
        FilterKind::Butterworth => butterworth,
    };
    let (start, end) = o.section();
    outln!(
        "record {path}; section {start}–{end} m ({samples} samples); filter: {}",
        o.filter.describe()
    );
    out!("{}", table::against_target(&stats, None));
    Ok(())
}
