//! EN 50318 contact-force statistics of one pantograph over an analysis window.
//!
//! Definitions (EN 50318 / EN 50317 conventions): Fm = mean of the 0–20 Hz filtered force, σ its
//! population standard deviation, statistical max/min = Fm ± 3σ, actual max/min = extremes of the
//! filtered force, loss of contact = share of samples with unfiltered F ≤ 0, band σ from the same
//! record filtered to 0–2, 0–5 and 5–20 Hz. The whole record is filtered before the window is cut.

use std::ops::Range;

use thiserror::Error;

use super::band::{Band, FilterKind, filter_band};
use super::butterworth::FilterDesignError;

/// The assessment band (EN 50367 frequency range of interest).
pub const BAND_0_20: Band = Band::up_to(20.0);
/// Low-frequency band of the EN 50318 statistics (0–2 Hz).
pub const BAND_0_2: Band = Band::up_to(2.0);
/// Band 0–5 Hz.
pub const BAND_0_5: Band = Band::up_to(5.0);
/// Band 5–20 Hz.
pub const BAND_5_20: Band = Band::between(5.0, 20.0);

/// Why statistics cannot be computed.
#[derive(Debug, Error, PartialEq)]
pub enum StatisticsError {
    /// The analysis window selects no samples or exceeds the record.
    #[error("analysis window {start}..{end} is empty or outside a record of {len} samples")]
    Window {
        /// First sample index.
        start: usize,
        /// One past the last sample index.
        end: usize,
        /// Record length.
        len: usize,
    },
    /// A sample is NaN or infinite.
    #[error("contact force sample {index} is not finite ({value})")]
    NonFinite {
        /// Sample index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// A band filter could not be designed for the sampling rate.
    #[error("band filter: {0}")]
    Filter(#[from] FilterDesignError),
}

/// Statistics of one pantograph's contact force (SI: N, m; fractions 0–1).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactStatistics {
    /// Fm, mean filtered contact force, N.
    pub mean: f64,
    /// σ (population) of the 0–20 Hz force, N.
    pub std: f64,
    /// σ (population) of the 0–2 Hz force, N.
    pub std_0_2: f64,
    /// σ (population) of the 0–5 Hz force, N.
    pub std_0_5: f64,
    /// σ (population) of the 5–20 Hz force, N.
    pub std_5_20: f64,
    /// Fm + 3σ, N.
    pub stat_max: f64,
    /// Fm − 3σ, N.
    pub stat_min: f64,
    /// Maximum of the 0–20 Hz force in the window, N.
    pub max: f64,
    /// Minimum of the 0–20 Hz force in the window, N.
    pub min: f64,
    /// Share of window samples with unfiltered force ≤ 0, 0–1.
    pub loss_of_contact: f64,
    /// Maximum support uplift in the window, m (None when the catenary does not provide it).
    pub max_support_uplift: Option<f64>,
    /// The 0–20 Hz filtered force over the whole record (for plots), N.
    pub filtered: Vec<f64>,
}

/// Population mean and standard deviation (divide by N).
pub fn mean_and_population_std(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    (mean, variance.sqrt())
}

/// Indices of the samples whose `positions` lie in `[start, end)` (positions must increase).
pub fn window_from_positions(positions: &[f64], start: f64, end: f64) -> Range<usize> {
    let first = positions.partition_point(|&x| x < start);
    let last = positions.partition_point(|&x| x < end);
    first..last.max(first)
}

impl ContactStatistics {
    /// Computes the statistics of `force` (unfiltered, N, sampled at `sample_rate_hz`) over
    /// `window` (sample indices), filtering with `kind`. `max_support_uplift` (m) is passed
    /// through from the catenary's support outputs.
    ///
    /// # Errors
    /// [`StatisticsError`] for an empty/out-of-range window, a non-finite sample, or a sampling
    /// rate too low for a 20 Hz band.
    pub fn compute(
        force: &[f64],
        sample_rate_hz: f64,
        window: Range<usize>,
        kind: FilterKind,
        max_support_uplift: Option<f64>,
    ) -> Result<Self, StatisticsError> {
        if window.start >= window.end || window.end > force.len() {
            return Err(StatisticsError::Window {
                start: window.start,
                end: window.end,
                len: force.len(),
            });
        }
        if let Some((index, &value)) = force.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(StatisticsError::NonFinite { index, value });
        }
        let filtered = filter_band(force, sample_rate_hz, BAND_0_20, kind)?;
        let band_std = |band: Band| -> Result<f64, StatisticsError> {
            let signal = filter_band(force, sample_rate_hz, band, kind)?;
            Ok(mean_and_population_std(&signal[window.clone()]).1)
        };
        let section = &filtered[window.clone()];
        let (mean, std) = mean_and_population_std(section);
        let max = section.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let min = section.iter().copied().fold(f64::INFINITY, f64::min);
        let raw = &force[window.clone()];
        let lost = raw.iter().filter(|&&f| f <= 0.0).count();
        Ok(Self {
            mean,
            std,
            std_0_2: band_std(BAND_0_2)?,
            std_0_5: band_std(BAND_0_5)?,
            std_5_20: band_std(BAND_5_20)?,
            stat_max: mean + 3.0 * std,
            stat_min: mean - 3.0 * std,
            max,
            min,
            loss_of_contact: lost as f64 / raw.len() as f64,
            max_support_uplift,
            filtered,
        })
    }
}
