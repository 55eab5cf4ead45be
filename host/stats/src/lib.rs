//! Post-processing of contact-force time series: zero-phase filters, band statistics,
//! EN 50318 statistics per pantograph and EN 50367 verdicts.
//!
//! A crate of its own so that the physics crates' tests (which may not depend on the host) use
//! the same numbers as the host's reports; the host re-exports it as `contactline::stats`. No
//! FMI here. Feature `clap` derives `clap::ValueEnum` for [`band::FilterKind`] (host CLI).
//!
//! The entry point is [`contact::ContactStatistics::compute`]; it filters the whole record with
//! the chosen [`band::FilterKind`] first and only then cuts the analysis window, so filter edge
//! transients stay outside the statistics. [`en50367::assess`] turns the statistics into verdicts.
//!
//! Conventions (stated in every report):
//! - σ is the **population** standard deviation (divide by N) over the analysis window;
//! - band 0–f is a low-pass at f, band f₁–f₂ is a high-pass at f₁ followed by a low-pass at f₂;
//! - loss of contact is counted on the **unfiltered** force (F ≤ 0), filtering would smear zeros.
//!
//! Modules form a ladder, each using only those above it (host/tests/module_ladder.rs checks
//! it): [`butterworth`] (zero-phase Butterworth) · [`brickwall`] (FFT band filter) ·
//! [`spectrum`] (amplitude spectrum) → [`band`] (the frequency bands and the filter kind) →
//! [`contact`] (EN 50318 statistics) → [`en50367`] (the EN 50367 rule set).
#![warn(missing_docs)]

pub mod band;
pub mod brickwall;
pub mod butterworth;
pub mod contact;
pub mod en50367;
pub mod spectrum;

#[cfg(test)]
mod tests;
