//! One monolithic EN 50318 run: the case of [`RunOptions`] as a scenario, run by the host's
//! monolithic runner (`contactline::monolithic::run_with`), statistics with both filters.

use std::io::Write;
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use catenary::line::{Line, resolve_line};
use catenary::simulation::{CatenarySimulation, SimulationConfig};
use contactline::monolithic::{self, Customise};
use contactline::scenario::Scenario;
use contactline::scenario::overrides::Overrides;
use contactline::stats::band::FilterKind;
use contactline::stats::contact::{ContactStatistics, window_from_positions};
use contactline_engine::fmi::Value;
use contactline_engine::input_file;
use serde::{Deserialize, Serialize};

use super::options::RunOptions;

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

    /// The seven statistics of the validation's target, in the order of
    /// [`contactline::reference::validation::target`].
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
    /// The catenary model and its Newton tolerance (empty in results written before it was
    /// recorded).
    #[serde(default)]
    pub catenary_model: String,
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

/// Replaces the line's steady-arm and element lengths where `o` asks for it.
///
/// # Errors
/// When the line has no steady arm / messenger to replace.
fn adjust_line(o: &RunOptions, line: &mut Line) -> Result<()> {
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
    Ok(())
}

/// The line of `o` with its replacements applied.
///
/// # Errors
/// When the line cannot be loaded or has no steady arm / messenger to replace.
pub fn line(o: &RunOptions) -> Result<Line> {
    let mut line = resolve_line(&o.line).with_context(|| format!("line `{}`", o.line))?;
    adjust_line(o, &mut line)?;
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
    let (start, end) = o.section();
    let window = window_from_positions(positions, start, end);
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

/// What the scenario cannot say: the line's mesh and steady arms; and what the run reports of
/// its set-up.
struct Validation<'a> {
    options: &'a RunOptions,
    unknowns: usize,
    set_up_at: Option<Instant>,
}

impl Customise for Validation<'_> {
    fn configure(&mut self, config: &mut SimulationConfig) -> Result<(), String> {
        adjust_line(self.options, &mut config.line).map_err(|e| format!("{e:#}"))
    }

    fn set_up(&mut self, simulation: &CatenarySimulation) {
        self.unknowns = simulation.dof_count();
        self.set_up_at = Some(Instant::now());
    }
}

/// The built-in EN 50318 scenario with the case of `o` (speed, step, catenary model and Newton
/// tolerance as the scenario overrides of `contactline run`): one pantograph from x = 0, until
/// it is 25 m past the section (filter edge effects stay outside it).
///
/// # Errors
/// When the built-in scenario cannot be read or an override makes it invalid.
fn scenario(o: &RunOptions) -> Result<Scenario> {
    let mut scenario = Scenario::builtin_default()?;
    scenario.title = format!("EN 50318 validation, {} km/h", o.speed_kmh);
    scenario.apply(&Overrides {
        speed_kmh: Some(o.speed_kmh),
        step_s: o.step,
        catenary_model: o.catenary_model.clone(),
        newton_relative_tolerance: o.newton_relative_tolerance,
        ..Overrides::default()
    })?;
    let (start, end) = o.section();
    scenario.analysis.start_m = start;
    scenario.analysis.end_m = end;
    scenario.pantographs.truncate(1);
    scenario.train.leading_start_m = Some(0.0);
    let dt = scenario.simulation.step_s;
    let steps = ((end + 25.0) / scenario.speed_m_s() / dt).ceil() as usize;
    scenario.simulation.stop_time_s = scenario.simulation.start_time_s + steps as f64 * dt;
    let catenary = &mut scenario.catenary.parameters;
    catenary.insert("line".into(), Value::Text(o.line.clone()));
    for (name, value) in [
        ("contact_stiffness", o.contact_stiffness),
        ("rayleigh_alpha", o.alpha),
        ("rayleigh_beta", o.beta),
    ] {
        catenary.insert(name.into(), Value::Real(value));
    }
    let pantograph = &mut scenario.pantographs[0].parameters;
    for (name, value) in [
        ("c1", o.c1),
        ("c2", o.c2),
        ("c3", o.c3),
        ("static_force", o.static_force),
    ] {
        pantograph.insert(name.into(), Value::Real(value));
    }
    Ok(scenario)
}

/// Runs the case of `o` (see [`scenario`]).
///
/// # Errors
/// Set-up, step or statistics failures.
pub fn simulate(o: &RunOptions) -> Result<RunResult> {
    let scenario = scenario(o)?;
    let mut validation = Validation {
        options: o,
        unknowns: 0,
        set_up_at: None,
    };
    let started = Instant::now();
    let outcome = monolithic::run_with(
        &scenario,
        &mut validation,
        &mut |_: usize, _: usize, _: f64| {},
    )?;
    if let Some(failure) = &outcome.failure {
        bail!("{failure}");
    }
    let setup_s = validation
        .set_up_at
        .map_or(0.0, |at| at.duration_since(started).as_secs_f64());
    let p = &outcome.pantographs[0];
    // Row 0 is the static start; the statistics are of the states after each step.
    let column = |index: usize| &outcome.series.columns[index][1..];
    let (t, force, x) = (column(0), column(p.contact_force), column(p.position));
    let head = column(p.head_position);
    let wire = column(
        p.wire_height
            .context("the monolithic run records the wire height")?,
    );
    let (start, end) = o.section();
    let mut max_uplift: f64 = 0.0;
    for &(index, support_x) in &outcome.supports {
        let Some(support_x) = support_x else { continue };
        if support_x < start || support_x > end {
            continue;
        }
        for (uplift, x) in column(index).iter().zip(x) {
            if *x >= start && *x <= end {
                max_uplift = max_uplift.max(*uplift);
            }
        }
    }
    if let Some(path) = &o.csv {
        let file = std::fs::File::create(path).with_context(|| format!("creating {path}"))?;
        let mut f = std::io::BufWriter::new(file);
        writeln!(f, "t_s,x_m,force_N,wire_height_m,head_position_m")?;
        for k in 0..t.len() {
            writeln!(f, "{},{},{},{},{}", t[k], x[k], force[k], wire[k], head[k])?;
        }
    }
    let dt = scenario.simulation.step_s;
    let (butterworth, brick_wall, section_samples) = statistics(o, x, force, dt, Some(max_uplift))?;
    Ok(RunResult {
        butterworth,
        brick_wall,
        max_support_uplift: max_uplift,
        section: o.section(),
        section_samples,
        unknowns: validation.unknowns,
        steps: outcome.completed_steps,
        dt,
        simulated_s: outcome.completed_steps as f64 * dt,
        setup_s,
        wall_s: outcome.wall_time_s,
        catenary_model: outcome.catenary_model.clone(),
    })
}

/// Statistics of a record written by `--csv` (t, x, F, …), both filters.
///
/// # Errors
/// An unreadable or malformed record.
pub fn from_csv(o: &RunOptions, path: &str) -> Result<(Stats, Stats, usize)> {
    let text = input_file::read_text(std::path::Path::new(path), input_file::MAX_RECORD_BYTES)
        .with_context(|| format!("reading {path}"))?;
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
