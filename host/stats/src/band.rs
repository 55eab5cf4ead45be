//! Frequency bands and the two zero-phase filter kinds offered for them.
//!
//! Band 0–f: low-pass at f. Band f₁–f₂ with f₁ > 0: high-pass at f₁ then low-pass at f₂.
//! Both kinds are offered because they differ measurably on the EN 50318 case (design.md:
//! ~13 % in σ(0–2 Hz), since the 1.62 Hz span-passing line and its 4.85 Hz harmonic sit at
//! band edges); every report names the kind used.

use serde::{Deserialize, Serialize};

use super::brickwall;
use super::butterworth::{Butterworth, FilterDesignError, Pass};

/// Butterworth order used for every band (applied forward and backward: 8th-order magnitude).
pub const BUTTERWORTH_ORDER: usize = 4;

/// Which zero-phase filter realises a band.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum FilterKind {
    /// 4th-order Butterworth sections applied forward and backward (default).
    #[default]
    Butterworth,
    /// Ideal FFT mask over the whole record.
    BrickWall,
}

impl FilterKind {
    /// Text for reports.
    pub fn describe(self) -> String {
        match self {
            FilterKind::Butterworth => format!(
                "zero-phase Butterworth: order {BUTTERWORTH_ORDER} per pass, applied forward and backward \
                 (odd-extension edges), band f1-f2 = high-pass f1 then low-pass f2"
            ),
            FilterKind::BrickWall => {
                "brick-wall FFT mask over the whole record (bins with f1 <= f <= f2 kept)"
                    .to_string()
            }
        }
    }
}

/// A frequency band in Hz; `low_hz == 0` means "from DC".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lower edge, Hz (0 = include the mean).
    pub low_hz: f64,
    /// Upper edge, Hz.
    pub high_hz: f64,
}

impl Band {
    /// The band 0–`high_hz`.
    pub const fn up_to(high_hz: f64) -> Self {
        Self {
            low_hz: 0.0,
            high_hz,
        }
    }

    /// The band `low_hz`–`high_hz`.
    pub const fn between(low_hz: f64, high_hz: f64) -> Self {
        Self { low_hz, high_hz }
    }
}

/// Filters `signal` (sampled at `sample_rate_hz`) to `band` with `kind`.
///
/// # Errors
/// [`FilterDesignError`] when a band edge is not below the Nyquist frequency.
pub fn filter_band(
    signal: &[f64],
    sample_rate_hz: f64,
    band: Band,
    kind: FilterKind,
) -> Result<Vec<f64>, FilterDesignError> {
    match kind {
        FilterKind::BrickWall => {
            let nyquist_hz = 0.5 * sample_rate_hz;
            if !(band.high_hz > 0.0 && band.high_hz < nyquist_hz) {
                return Err(FilterDesignError::Corner {
                    corner_hz: band.high_hz,
                    nyquist_hz,
                });
            }
            Ok(brickwall::band_pass(
                signal,
                sample_rate_hz,
                band.low_hz,
                band.high_hz,
            ))
        }
        FilterKind::Butterworth => {
            let design = |pass, corner_hz| {
                Butterworth::design(pass, BUTTERWORTH_ORDER, corner_hz, sample_rate_hz)
            };
            let low_pass = design(Pass::Low, band.high_hz)?;
            if band.low_hz > 0.0 {
                let high_pass = design(Pass::High, band.low_hz)?;
                Ok(low_pass.filtfilt(&high_pass.filtfilt(signal)))
            } else {
                Ok(low_pass.filtfilt(signal))
            }
        }
    }
}
