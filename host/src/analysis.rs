//! From a recorded run to statistics and verdicts per pantograph.
//!
//! The entry point is [`analyse`]: per pantograph it selects the analysis section by the
//! pantograph's position, computes [`ContactStatistics`] and applies the EN 50367 rules.

use std::ops::Range;

use crate::cosim::RunOutcome;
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

/// Largest uplift over time of the supports inside the section (all supports when their
/// positions are unknown), m; None without uplift outputs.
fn max_support_uplift(scenario: &Scenario, outcome: &RunOutcome) -> Option<f64> {
    let (start, end) = (scenario.analysis.start_m, scenario.analysis.end_m);
    let in_section: Vec<usize> = outcome
        .supports
        .iter()
        .filter(|(_, x)| x.is_none_or(|x| x >= start && x <= end))
        .map(|(column, _)| *column)
        .collect();
    in_section
        .iter()
        .flat_map(|&c| outcome.series.columns[c].iter().copied())
        .reduce(f64::max)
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
    let uplift = max_support_uplift(scenario, outcome);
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
                stats,
                verdict,
                window,
                analysed_to_m: reached.min(end),
            })
        })
        .collect()
}
