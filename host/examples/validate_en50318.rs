//! EN 50318 validation, monolithic: the 10-span reference catenary (catenary crate, ANCF,
//! moving penalty contact) strongly coupled with the three-mass reference pantograph
//! (pantograph-lumped), at 320 km/h; statistics over the central analysis section
//! (220–330 m, spans 5–6 of 10) with the host's filters, beside seed Table 2.
//!
//! ```text
//! cargo run --release -p contactline --example validate_en50318 -- [options]
//!   --speed KMH           train speed (default 320)
//!   --contact-stiffness N/m (default 50000)
//!   --c1 --c2 --c3 N s/m  pantograph dampings (default 100, 0, 0)
//!   --alpha 1/s --beta s  Rayleigh damping (default 0.0125, 1e-4)
//!   --static-force N      pantograph static uplift F0 (default 169)
//!   --filter butterworth|brick-wall (default butterworth)
//!   --line NAME|PATH      line (default the built-in en50318)
//!   --csv FILE            write t, x, F, wire height, head position
//!   --from-csv FILE       statistics of a record written by --csv (no simulation)
//! ```
//!
//! Output: a Markdown table (the text of docs/validation.md's main table).

#[path = "../../fmu/catenary/tests/support/lumped_adapter.rs"]
mod lumped_adapter;

use std::io::Write;
use std::time::Instant;

use catenary::coupling::MonolithicPantograph;
use catenary::line::resolve_line;
use catenary::simulation::{CatenarySimulation, PantographPlacement, SimulationConfig};
use contactline::stats::band::FilterKind;
use contactline::stats::contact::{ContactStatistics, window_from_positions};
use lumped_adapter::LumpedPantograph;
use pantograph_lumped::PantographParameters;

/// Seed Table 2, "Benchmark" column (shared/reference/en50318.toml, status seed).
const TARGET: [(&str, f64); 7] = [
    ("Fm", 169.0),
    ("σ(0–20 Hz)", 53.91),
    ("σ(0–2 Hz)", 38.27),
    ("σ(0–5 Hz)", 41.04),
    ("σ(5–20 Hz)", 34.80),
    ("Fmax", 313.22),
    ("Fmin", 60.40),
];
/// Tolerances of issue 4 (fraction).
const TOLERANCE: [f64; 7] = [0.01, 0.05, 0.10, 0.10, 0.10, 0.05, 0.05];

struct Options {
    speed_kmh: f64,
    contact_stiffness: f64,
    dampings: [f64; 3],
    alpha: f64,
    beta: f64,
    static_force: f64,
    filter: FilterKind,
    csv: Option<String>,
    from_csv: Option<String>,
    line: String,
    section: (f64, f64),
}

fn parse() -> Options {
    let mut o = Options {
        speed_kmh: 320.0,
        contact_stiffness: 50e3,
        dampings: [100.0, 0.0, 0.0],
        alpha: 0.0125,
        beta: 1e-4,
        static_force: 169.0,
        filter: FilterKind::Butterworth,
        csv: None,
        from_csv: None,
        line: "en50318".into(),
        section: (220.0, 330.0),
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut i = 0;
    while i < args.len() {
        let value = args.get(i + 1).cloned().unwrap_or_default();
        let number = || -> f64 {
            value
                .parse()
                .unwrap_or_else(|_| panic!("{} needs a number, got {value:?}", args[i]))
        };
        match args[i].as_str() {
            "--speed" => o.speed_kmh = number(),
            "--contact-stiffness" => o.contact_stiffness = number(),
            "--c1" => o.dampings[0] = number(),
            "--c2" => o.dampings[1] = number(),
            "--c3" => o.dampings[2] = number(),
            "--alpha" => o.alpha = number(),
            "--beta" => o.beta = number(),
            "--static-force" => o.static_force = number(),
            "--section-start" => o.section.0 = number(),
            "--section-end" => o.section.1 = number(),
            "--filter" => {
                o.filter = match value.as_str() {
                    "butterworth" => FilterKind::Butterworth,
                    "brick-wall" => FilterKind::BrickWall,
                    other => panic!("unknown filter {other:?}"),
                }
            }
            "--csv" => o.csv = Some(value.clone()),
            "--from-csv" => o.from_csv = Some(value.clone()),
            "--line" => o.line = value.clone(),
            other => panic!("unknown option {other:?}"),
        }
        i += 2;
    }
    o
}

/// Statistics of a saved record (t, x, F, ...), for re-evaluating with another filter.
fn from_csv(o: &Options, path: &str) {
    let text = std::fs::read_to_string(path).expect("record file");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    let x: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    let force: Vec<f64> = rows.iter().map(|r| r[2]).collect();
    let dt = rows[1][0] - rows[0][0];
    let window = window_from_positions(&x, o.section.0, o.section.1);
    let stats = ContactStatistics::compute(&force, 1.0 / dt, window.clone(), o.filter, None)
        .unwrap_or_else(|e| panic!("statistics: {e}"));
    println!(
        "record {path}; section {}–{} m ({} samples); filter: {}",
        o.section.0,
        o.section.1,
        window.len(),
        o.filter.describe()
    );
    print_table(&stats);
}

fn print_table(stats: &ContactStatistics) {
    let measured = [
        stats.mean,
        stats.std,
        stats.std_0_2,
        stats.std_0_5,
        stats.std_5_20,
        stats.max,
        stats.min,
    ];
    println!("| statistic | measured (N) | seed Table 2 (N) | error | tolerance | verdict |");
    println!("|---|---|---|---|---|---|");
    for ((name, target), (value, tolerance)) in TARGET.iter().zip(measured.iter().zip(TOLERANCE)) {
        let error = (value - target) / target;
        println!(
            "| {name} | {value:.2} | {target:.2} | {:+.1} % | {:.0} % | {} |",
            100.0 * error,
            100.0 * tolerance,
            if error.abs() <= tolerance {
                "pass"
            } else {
                "MISS"
            }
        );
    }
    println!(
        "| contact loss | {:.2} % | 0 % | | 0 | {} |",
        100.0 * stats.loss_of_contact,
        if stats.loss_of_contact == 0.0 {
            "pass"
        } else {
            "MISS"
        }
    );
}

fn main() {
    let o = parse();
    if let Some(path) = o.from_csv.clone() {
        from_csv(&o, &path);
        return;
    }
    let speed = o.speed_kmh / 3.6;
    let parameters = PantographParameters {
        dampings: o.dampings,
        static_force: o.static_force,
        speed,
        ..PantographParameters::default()
    };
    let mut pantograph = LumpedPantograph::new(parameters);
    let mut config = SimulationConfig::new(
        resolve_line(&o.line).unwrap_or_else(|e| panic!("line: {e}")),
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: pantograph.static_contact_force(),
        }],
    );
    config.contact_stiffness = o.contact_stiffness;
    config.dynamics.rayleigh.alpha = o.alpha;
    config.dynamics.rayleigh.beta = o.beta;
    let setup = Instant::now();
    let mut sim = CatenarySimulation::try_new(&config).unwrap_or_else(|e| panic!("set-up: {e}"));
    let setup_s = setup.elapsed().as_secs_f64();
    // Run until the pantograph is 25 m past the section (filter edge effects stay outside).
    let stop = (o.section.1 + 25.0) / speed;
    let steps = (stop / sim.dt()).ceil() as usize;
    let (mut t, mut x, mut force, mut wire, mut head) = (vec![], vec![], vec![], vec![], vec![]);
    let mut max_uplift: f64 = 0.0;
    let supports_in_section: Vec<usize> = sim
        .support_positions()
        .iter()
        .enumerate()
        .filter(|(_, s)| **s >= o.section.0 && **s <= o.section.1)
        .map(|(j, _)| j)
        .collect();
    let start = Instant::now();
    for _ in 0..steps {
        sim.step_monolithic(&mut [&mut pantograph])
            .unwrap_or_else(|e| panic!("step: {e}"));
        let c = sim.contacts()[0];
        t.push(sim.time());
        x.push(c.x);
        force.push(c.force);
        wire.push(c.wire_height);
        head.push(c.head_position);
        if c.x >= o.section.0 && c.x <= o.section.1 {
            let uplifts = sim.support_uplifts();
            for &j in &supports_in_section {
                max_uplift = max_uplift.max(uplifts[j]);
            }
        }
    }
    let wall = start.elapsed().as_secs_f64();
    if let Some(path) = &o.csv {
        let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("csv file"));
        writeln!(f, "t_s,x_m,force_N,wire_height_m,head_position_m").unwrap();
        for k in 0..t.len() {
            writeln!(f, "{},{},{},{},{}", t[k], x[k], force[k], wire[k], head[k]).unwrap();
        }
    }
    let window = window_from_positions(&x, o.section.0, o.section.1);
    let stats = ContactStatistics::compute(
        &force,
        1.0 / sim.dt(),
        window.clone(),
        o.filter,
        Some(max_uplift),
    )
    .unwrap_or_else(|e| panic!("statistics: {e}"));
    println!(
        "EN 50318 reference case, monolithic, {} km/h; section {}–{} m ({} samples at {} Hz); filter: {}; σ population",
        o.speed_kmh,
        o.section.0,
        o.section.1,
        window.len(),
        1.0 / sim.dt(),
        o.filter.describe()
    );
    println!(
        "line {}; k_c = {} N/m, pantograph c = {:?} N s/m, F0 = {} N, Rayleigh α = {} 1/s, β = {} s\n",
        o.line, o.contact_stiffness, o.dampings, o.static_force, o.alpha, o.beta
    );
    print_table(&stats);
    println!(
        "| max support uplift (section) | {:.1} mm | | | | |",
        1e3 * max_uplift
    );
    println!(
        "\n{} unknowns; set-up {setup_s:.1} s; {steps} steps of {} s in {wall:.1} s wall: wall/simulated = {:.1}",
        sim.dof_count(),
        sim.dt(),
        wall / stop
    );
}
