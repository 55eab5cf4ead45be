//! EN 50318 validation, monolithic: the 10-span reference catenary (catenary crate, ANCF,
//! moving penalty contact) strongly coupled with the three-mass reference pantograph
//! (pantograph-lumped), at 320 km/h; statistics over the central analysis section
//! (220–330 m, spans 5–6 of 10) with the host's filters, beside seed Table 2.
//!
//! ```text
//! cargo run --release -p contactline --example validate_en50318 -- [options]
//!   --speed KMH                 train speed (default 320)
//!   --contact-stiffness N/m     (default 50000)
//!   --c1 --c2 --c3 N s/m        pantograph dampings (default 100, 0, 0)
//!   --alpha 1/s --beta s        Rayleigh damping (default 0.0125, 1e-4)
//!   --static-force N            pantograph static uplift F0 (default 169)
//!   --steady-arm-length M       steady-arm length at every support (line default 1.5)
//!   --contact-element M         contact-wire element length (line default 0.5)
//!   --messenger-element M       messenger element length (line default 0.5)
//!   --step S                    time step (default 0.0005)
//!   --filter butterworth|brick-wall  filter of the printed table (default butterworth)
//!   --line NAME|PATH            line (default the built-in en50318)
//!   --csv FILE                  write t, x, F, wire height, head position
//!   --result-json FILE          write both filters' statistics and run data as JSON
//!   --from-csv FILE             statistics of a record written by --csv (no simulation)
//!
//!   --suite FILE.md             every variant of docs/validation.md (baseline, brick-wall,
//!                               calibration, 250 km/h, sensitivity, numerics, through both
//!                               FMUs, statics), written between the generated markers of FILE
//!     --jobs N                  runs at a time (default 2, each a `nice -n 10` child)
//!     --host-bin PATH           `contactline` binary for the FMU run (default beside this one)
//!     --skip-fmu                leave out the run through both FMUs
//!     --work DIR                logs and results of the runs (default a new temporary dir)
//!     --reuse                   take a run's result from DIR when it is there (resume)
//!     --limit N                 only the first N queued runs (a quick check of the suite)
//!     --base-args "ARGS"        options before every run's own (e.g. a short line, to check
//!                               the suite itself; the tables are then not EN 50318's)
//! ```
//!
//! `cargo xtask validate` builds the FMUs and the host and runs `--suite docs/validation.md`.

use pantograph_lumped_coupling as lumped_adapter;
mod options;
mod report;
mod run;
mod suite;
mod table;

use anyhow::Result;

use options::{Mode, RunOptions};

fn print_single(o: &RunOptions) -> Result<()> {
    let result = run::simulate(o)?;
    if let Some(path) = &o.result_json {
        std::fs::write(path, serde_json::to_string_pretty(&result)?)?;
    }
    println!(
        "EN 50318 reference case, monolithic, {} km/h; section {}–{} m ({} samples at {} Hz); filter: {}; σ population",
        o.speed_kmh,
        o.section.0,
        o.section.1,
        result.section_samples,
        1.0 / result.dt,
        o.filter.describe()
    );
    println!(
        "line {}; k_c = {} N/m, pantograph c = {:?} N s/m, F0 = {} N, Rayleigh α = {} 1/s, β = {} s\n",
        o.line, o.contact_stiffness, o.dampings, o.static_force, o.alpha, o.beta
    );
    print!(
        "{}",
        table::against_table2(result.stats(o.filter), Some(result.max_support_uplift))
    );
    println!(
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

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match options::parse(&args)? {
        Mode::Run(o) => print_single(&o),
        Mode::FromCsv(o, path) => {
            let (butterworth, brick_wall, samples) = run::from_csv(&o, &path)?;
            let stats = match o.filter {
                contactline::stats::band::FilterKind::BrickWall => brick_wall,
                _ => butterworth,
            };
            println!(
                "record {path}; section {}–{} m ({samples} samples); filter: {}",
                o.section.0,
                o.section.1,
                o.filter.describe()
            );
            print!("{}", table::against_table2(&stats, None));
            Ok(())
        }
        Mode::Suite(s) => suite::run(&s),
    }
}
