//! From a recorded run to statistics and verdicts per pantograph.
//!
//! The entry point is [`analyse`]: per pantograph it selects the analysis section by the
//! pantograph's position, computes [`ContactStatistics`] and applies the EN 50367 rules.

use std::ops::Range;

use crate::record::RunOutcome;
use crate::scenario::Scenario;
use crate::stats::contact::{ContactStatistics, StatisticsError, window_from_positions};
use crate::stats::en50367::{Verdict, assess};

/// Why a run cannot be analysed.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    /// The pantograph did not cover the analysis section.
    #[error(
        "pantograph '{pantograph}' did not cover the analysis section {start_m} m to {end_m} m \
         (it reached {reached_m:.2} m)"
    )]
    SectionNotReached {
        /// Pantograph name.
        pantograph: String,
        /// Section start, m.
        start_m: f64,
        /// Section end, m.
        end_m: f64,
        /// Last position, m.
        reached_m: f64,
    },
    /// Statistics failed.
    #[error("pantograph '{pantograph}': {source}")]
    Statistics {
        /// Pantograph name.
        pantograph: String,
        /// The failure.
        source: StatisticsError,
    },
}

/// Statistics and verdict of one pantograph.
#[derive(Debug, Clone)]
pub struct PantographResult {
    /// Pantograph name.
    pub name: String,
    /// Statistics over the section.
    pub stats: ContactStatistics,
    /// EN 50367 verdict.
    pub verdict: Verdict,
    /// Peak-to-peak head displacement in the section, m.
    pub panhead_range: f64,
    /// Extremes (min, max) of the unfiltered contact force in the section, N: beside the
    /// 0–20 Hz extremes of `stats` (a filtered force dips below 0 N where the unfiltered one,
    /// a unilateral contact, stays at 0 N during a loss of contact).
    pub unfiltered_extremes: (f64, f64),
    /// Sample indices of the section.
    pub window: Range<usize>,
    /// End of the part of the section analysed, m: the section end, or for an incomplete run
    /// the position the pantograph reached.
    pub analysed_to_m: f64,
}

/// Support positions (m) for marks and for choosing the supports inside the section: the
/// catenary's own values where given, else the span grid of the scenario.
pub fn support_positions(scenario: &Scenario, outcome: &RunOutcome) -> Vec<f64> {
    let from_fmu: Vec<f64> = outcome.supports.iter().filter_map(|s| s.1).collect();
    if !from_fmu.is_empty() {
        return from_fmu;
    }
    let Some(span) = scenario.analysis.span_length_m else {
        return Vec::new();
    };
    let first = scenario.analysis.first_support_m;
    let last_x = outcome
        .pantographs
        .iter()
        .filter_map(|p| outcome.series.columns[p.position].last().copied())
        .fold(first, f64::max);
    let count = ((last_x - first) / span).floor().max(0.0) as usize + 1;
    (0..count).map(|j| first + j as f64 * span).collect()
}

/// Largest uplift of the supports inside the section while the pantograph whose track
/// positions are `positions` passes them, m; None without uplift outputs.
///
/// Support uplift is a per-pantograph quantity (the reference comparison of two pantographs in
/// [`crate::reference`] gives the leading and the trailing one their own): support j counts
/// for a pantograph over the samples in which that pantograph is nearer to support j than to
/// its neighbours, i.e. between the midpoints to the previous and the next support (half
/// `span_length_m`, else the record, when a support has no neighbour). Supports whose position
/// is unknown cannot be attributed; their largest uplift over the whole run counts for every
/// pantograph.
pub fn support_uplift_while_passing(
    scenario: &Scenario,
    outcome: &RunOutcome,
    positions: &[f64],
) -> Option<f64> {
    let (start, end) = (scenario.analysis.start_m, scenario.analysis.end_m);
    let mut known: Vec<(f64, usize)> = outcome
        .supports
        .iter()
        .filter_map(|&(column, x)| x.map(|x| (x, column)))
        .collect();
    known.sort_by(|a, b| a.0.total_cmp(&b.0));
    let half_span = scenario.analysis.span_length_m.map(|s| 0.5 * s);
    let column_max = |column: usize, window: Range<usize>| {
        outcome.series.columns[column][window]
            .iter()
            .copied()
            .reduce(f64::max)
    };
    let attributed = known.iter().enumerate().filter_map(|(k, &(x, column))| {
        if x < start || x > end {
            return None;
        }
        let before = k.checked_sub(1).map(|p| 0.5 * (x - known[p].0));
        let after = known.get(k + 1).map(|n| 0.5 * (n.0 - x));
        let (before, after) = match (
            before.or(after).or(half_span),
            after.or(before).or(half_span),
        ) {
            (Some(b), Some(a)) => (b, a),
            _ => (f64::INFINITY, f64::INFINITY),
        };
        let window = window_from_positions(positions, x - before, x + after);
        column_max(column, window)
    });
    let unknown = outcome
        .supports
        .iter()
        .filter(|(_, x)| x.is_none())
        .filter_map(|&(column, _)| column_max(column, 0..outcome.series.len()));
    attributed.chain(unknown).reduce(f64::max)
}

/// Peak-to-peak head displacement over the sample window, m (the "range of panhead
/// vibration" of the reference comparison at 378 km/h in [`crate::reference`]).
pub fn panhead_range(outcome: &RunOutcome, head_position: usize, window: Range<usize>) -> f64 {
    let head = &outcome.series.columns[head_position][window];
    let (lo, hi) = head
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &z| {
            (lo.min(z), hi.max(z))
        });
    hi - lo
}

/// (min, max) of `values` (infinite for none).
fn extremes(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// Computes the statistics and verdicts of every pantograph.
///
/// # Errors
/// [`AnalysisError`] when a pantograph did not cover the section (for an incomplete run: did
/// not enter it) or a sample is not finite.
pub fn analyse(
    scenario: &Scenario,
    outcome: &RunOutcome,
) -> Result<Vec<PantographResult>, AnalysisError> {
    let sample_rate = 1.0 / scenario.simulation.step_s;
    let (start, end) = (scenario.analysis.start_m, scenario.analysis.end_m);
    outcome
        .pantographs
        .iter()
        .map(|p| {
            let positions = &outcome.series.columns[p.position];
            let reached = positions.last().copied().unwrap_or(f64::NEG_INFINITY);
            let first = positions.first().copied().unwrap_or(f64::INFINITY);
            // An incomplete run (failed or interrupted) is analysed over the part it covered.
            let incomplete = outcome.failure.is_some();
            if first > start || reached <= start || (reached < end && !incomplete) {
                return Err(AnalysisError::SectionNotReached {
                    pantograph: p.name.clone(),
                    start_m: start,
                    end_m: end,
                    reached_m: reached,
                });
            }
            let window = window_from_positions(positions, start, end);
            let uplift = support_uplift_while_passing(scenario, outcome, positions);
            let stats = ContactStatistics::compute(
                &outcome.series.columns[p.contact_force],
                sample_rate,
                window.clone(),
                scenario.analysis.filter,
                uplift,
            )
            .map_err(|source| AnalysisError::Statistics {
                pantograph: p.name.clone(),
                source,
            })?;
            let verdict = assess(&stats, scenario.simulation.speed_kmh);
            Ok(PantographResult {
                name: p.name.clone(),
                panhead_range: panhead_range(outcome, p.head_position, window.clone()),
                unfiltered_extremes: extremes(
                    &outcome.series.columns[p.contact_force][window.clone()],
                ),
                stats,
                verdict,
                window,
                analysed_to_m: reached.min(end),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::record::PantographColumns;
    use crate::record::TimeSeries;

    /// Two pantographs 200 m apart at 100 m/s over supports at 350, 400 and 450 m (section
    /// 320–480 m) and one at 600 m outside it. Each support lifts by a short bump when a
    /// pantograph passes it: the leading one lifts support 400 by 60 mm and the others by
    /// 50 mm, the trailing one lifts support 450 by 80 mm and the others by 70 mm; the support
    /// outside the section lifts 500 mm. Head positions oscillate ±10 mm (leading) and ±4 mm
    /// (trailing) with a 30 mm step outside the section.
    fn two_pantographs_over_supports() -> (Scenario, RunOutcome) {
        let mut scenario = Scenario::builtin_default().unwrap();
        scenario.simulation.speed_kmh = 360.0;
        scenario.analysis.start_m = 320.0;
        scenario.analysis.end_m = 480.0;
        let h = scenario.simulation.step_s;
        let v = 100.0;
        let supports = [350.0, 400.0, 450.0, 600.0];
        let bump = |t: f64, at: f64, height: f64| height * (-((t - at) / 0.02).powi(2)).exp();
        let mut names: Vec<String> = ["leading", "trailing"]
            .iter()
            .flat_map(|p| {
                [
                    "contact_force_N",
                    "head_position_m",
                    "head_velocity_m_s",
                    "x_m",
                ]
                .map(|c| format!("{p}.{c}"))
            })
            .collect();
        names.insert(0, "time_s".into());
        names.extend((1..=supports.len()).map(|j| format!("support[{j}].uplift_m")));
        let mut series = TimeSeries::with_columns(names);
        let steps = (6.0 / h) as usize;
        for n in 0..=steps {
            let t = n as f64 * h;
            let (x_lead, x_trail) = (300.0 + v * t, 100.0 + v * t);
            let head = |x: f64, amplitude: f64| {
                let step = if (320.0..480.0).contains(&x) {
                    0.0
                } else {
                    0.03
                };
                amplitude * (2.0 * std::f64::consts::PI * 3.0 * t).sin() + step
            };
            let mut row = vec![t];
            row.extend([150.0, head(x_lead, 0.010), 0.0, x_lead]);
            row.extend([150.0, head(x_trail, 0.004), 0.0, x_trail]);
            for &x in &supports {
                let (lead, trail) = match x {
                    400.0 => (0.060, 0.070),
                    450.0 => (0.050, 0.080),
                    600.0 => (0.5, 0.5),
                    _ => (0.050, 0.070),
                };
                row.push(bump(t, (x - 300.0) / v, lead) + bump(t, (x - 100.0) / v, trail));
            }
            series.push(&row);
        }
        let pantograph = |name: &str, base: usize| PantographColumns {
            name: name.into(),
            contact_force: base,
            head_position: base + 1,
            head_velocity: base + 2,
            position: base + 3,
            wire_height: None,
        };
        let outcome = RunOutcome {
            series,
            pantographs: vec![pantograph("leading", 1), pantograph("trailing", 5)],
            supports: supports
                .iter()
                .enumerate()
                .map(|(j, &x)| (9 + j, Some(x)))
                .collect(),
            completed_steps: steps,
            total_steps: steps,
            wall_time_s: 1.0,
            failure: None,
            catenary_model: "nonlinear".into(),
            catenary_step_times: None,
        };
        (scenario, outcome)
    }

    #[test]
    fn support_uplift_counts_for_the_pantograph_passing_the_support() {
        let (scenario, outcome) = two_pantographs_over_supports();
        let results = analyse(&scenario, &outcome).unwrap();
        let uplift: Vec<f64> = results
            .iter()
            .map(|r| r.stats.max_support_uplift.unwrap())
            .collect();
        // Bumps 2 s apart do not overlap: each pantograph sees only its own.
        assert!((uplift[0] - 0.060).abs() < 1e-6, "leading {}", uplift[0]);
        assert!((uplift[1] - 0.080).abs() < 1e-6, "trailing {}", uplift[1]);
    }

    #[test]
    fn panhead_range_is_peak_to_peak_inside_the_section() {
        let (scenario, outcome) = two_pantographs_over_supports();
        let results = analyse(&scenario, &outcome).unwrap();
        // 1.6 s in the section at 3 Hz: the sine reaches both extremes.
        assert!((results[0].panhead_range - 0.020).abs() < 1e-6);
        assert!((results[1].panhead_range - 0.008).abs() < 1e-6);
    }
}
