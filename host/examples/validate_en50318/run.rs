//! One monolithic EN 50318 run: set-up from [`RunOptions`], time loop, statistics with both
//! filters.

use std::io::Write;
use std::time::Instant;

use anyhow::{Context, Result, anyhow};
use catenary::coupling::MonolithicPantograph;
use catenary::line::{Line, resolve_line};
use catenary::simulation::{CatenarySimulation, PantographPlacement, SimulationConfig};
use contactline::stats::band::FilterKind;
use contactline::stats::contact::{ContactStatistics, window_from_positions};
use pantograph_lumped::PantographParameters;
use serde::{Deserialize, Serialize};

use crate::lumped_adapter::LumpedPantograph;
use crate::options::RunOptions;

/// The statistics the tables show (N; loss of contact as a fraction).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Stats {
    /// Fm.
    pub mean: f64,
    /// σ(0–20 Hz).
    pub std: f64,
    /// σ(0–2 Hz).
    pub std_0_2: f64,
    /// σ(0–5 Hz).
    pub std_0_5: f64,
    /// σ(5–20 Hz).
    pub std_5_20: f64,
    /// Fmax of the 0–20 Hz force.
    pub max: f64,
    /// Fmin of the 0–20 Hz force.
    pub min: f64,
    /// Share of section samples with F ≤ 0 (unfiltered).
    pub loss_of_contact: f64,
}

impl Stats {
    /// The table's values from the host's statistics.
    pub fn from_contact(s: &ContactStatistics) -> Self {
        Self {
            mean: s.mean,
            std: s.std,
            std_0_2: s.std_0_2,
            std_0_5: s.std_0_5,
            std_5_20: s.std_5_20,
            max: s.max,
            min: s.min,
            loss_of_contact: s.loss_of_contact,
        }
    }

    /// The seven statistics of seed Table 2, in its order.
    pub fn table2(&self) -> [f64; 7] {
        [
            self.mean,
            self.std,
            self.std_0_2,
            self.std_0_5,
            self.std_5_20,
            self.max,
            self.min,
        ]
    }
}

/// What one run produced.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RunResult {
    /// Zero-phase Butterworth statistics.
    pub butterworth: Stats,
    /// Brick-wall (FFT) statistics of the same record.
    pub brick_wall: Stats,
    /// Largest support uplift while the pantograph is in the section (m).
    pub max_support_uplift: f64,
    /// Analysis section, pantograph positions (m).
    pub section: (f64, f64),
    /// Samples in the section.
    pub section_samples: usize,
    /// Catenary unknowns.
    pub unknowns: usize,
    /// Time steps.
    pub steps: usize,
    /// Time step (s).
    pub dt: f64,
    /// Simulated time (s).
    pub simulated_s: f64,
    /// Set-up wall time (s).
    pub setup_s: f64,
    /// Time-loop wall time (s).
    pub wall_s: f64,
}

impl RunResult {
    /// The statistics of `filter`.
    pub fn stats(&self, filter: FilterKind) -> &Stats {
        match filter {
            FilterKind::BrickWall => &self.brick_wall,
            _ => &self.butterworth,
        }
    }
}

/// The line of `o` with its replacements applied.
///
/// # Errors
/// When the line cannot be loaded or has no steady arm / messenger to replace.
pub fn line(o: &RunOptions) -> Result<Line> {
    let mut line = resolve_line(&o.line).with_context(|| format!("line `{}`", o.line))?;
    if let Some(length) = o.steady_arm_length {
        let mut replaced = 0;
        for arm in line
            .supports
            .iter_mut()
            .filter_map(|s| s.steady_arm.as_mut())
        {
            arm.length = length;
            replaced += 1;
        }
        anyhow::ensure!(
            replaced > 0,
            "--steady-arm-length: the line has no steady arm"
        );
    }
    for section in &mut line.sections {
        if let Some(h) = o.contact_element {
            section.contact_wire.element_length = h;
        }
        if let Some(h) = o.messenger_element {
            section
                .messenger_wire
                .as_mut()
                .context("--messenger-element: a section has no messenger wire")?
                .element_length = h;
        }
    }
    Ok(line)
}

/// Statistics of `force` sampled at `positions` over the section, with both filters.
fn statistics(
    o: &RunOptions,
    positions: &[f64],
    force: &[f64],
    dt: f64,
    uplift: Option<f64>,
) -> Result<(Stats, Stats, usize)> {
    let window = window_from_positions(positions, o.section.0, o.section.1);
    let compute = |kind| {
        ContactStatistics::compute(force, 1.0 / dt, window.clone(), kind, uplift)
            .map(|s| Stats::from_contact(&s))
            .map_err(|e| anyhow!("statistics: {e}"))
    };
    Ok((
        compute(FilterKind::Butterworth)?,
        compute(FilterKind::BrickWall)?,
        window.len(),
    ))
}

/// Runs the case of `o` until the pantograph is 25 m past the section (filter edge effects
/// stay outside it).
///
/// # Errors
/// Set-up, step or statistics failures.
pub fn simulate(o: &RunOptions) -> Result<RunResult> {
    let speed = o.speed_kmh / 3.6;
    let parameters = PantographParameters {
        dampings: o.dampings,
        static_force: o.static_force,
        speed,
        ..PantographParameters::default()
    };
    let mut pantograph = LumpedPantograph::new(parameters);
    let mut config = SimulationConfig::new(
        line(o)?,
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: pantograph.static_contact_force(),
        }],
    );
    config.contact_stiffness = o.contact_stiffness;
    config.dynamics.rayleigh.alpha = o.alpha;
    config.dynamics.rayleigh.beta = o.beta;
    if let Some(dt) = o.step {
        config.dynamics.dt = dt;
    }
    if let Some(tolerance) = o.newton_relative_tolerance {
        config.dynamics.relative_tolerance = tolerance;
    }
    let setup = Instant::now();
    let mut sim = CatenarySimulation::try_new(&config).context("set-up")?;
    let setup_s = setup.elapsed().as_secs_f64();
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
            .with_context(|| format!("step at t = {} s", sim.time()))?;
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
    let wall_s = start.elapsed().as_secs_f64();
    if let Some(path) = &o.csv {
        let file = std::fs::File::create(path).with_context(|| format!("creating {path}"))?;
        let mut f = std::io::BufWriter::new(file);
        writeln!(f, "t_s,x_m,force_N,wire_height_m,head_position_m")?;
        for k in 0..t.len() {
            writeln!(f, "{},{},{},{},{}", t[k], x[k], force[k], wire[k], head[k])?;
        }
    }
    let (butterworth, brick_wall, section_samples) =
        statistics(o, &x, &force, sim.dt(), Some(max_uplift))?;
    Ok(RunResult {
        butterworth,
        brick_wall,
        max_support_uplift: max_uplift,
        section: o.section,
        section_samples,
        unknowns: sim.dof_count(),
        steps,
        dt: sim.dt(),
        simulated_s: steps as f64 * sim.dt(),
        setup_s,
        wall_s,
    })
}

/// Statistics of a record written by `--csv` (t, x, F, …), both filters.
///
/// # Errors
/// An unreadable or malformed record.
pub fn from_csv(o: &RunOptions, path: &str) -> Result<(Stats, Stats, usize)> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {path}"))?;
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .enumerate()
        .map(|(k, l)| {
            l.split(',')
                .map(|v| v.parse::<f64>())
                .collect::<Result<Vec<_>, _>>()
                .with_context(|| format!("{path} line {}: not a number", k + 2))
        })
        .collect::<Result<_>>()?;
    anyhow::ensure!(
        rows.len() >= 2 && rows.iter().all(|r| r.len() >= 3),
        "{path}: needs at least two rows of t, x, F"
    );
    let x: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    let force: Vec<f64> = rows.iter().map(|r| r[2]).collect();
    statistics(o, &x, &force, rows[1][0] - rows[0][0], None)
}
