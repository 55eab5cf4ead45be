//! SVG plots: contact force against position with the supports marked, its amplitude
//! spectrum, and the support uplift against time.

use std::ops::Range;
use std::path::Path;

use plotters::prelude::*;

use crate::assessment::{PantographResult, support_positions};
use crate::record::RunOutcome;
use crate::stats::spectrum::amplitude_spectrum;

use super::decimate::{BUCKETS, decimate};
use super::{ReportError, RunInfo};

const SIZE: (u32, u32) = (1000, 480);
const COLOURS: [RGBColor; 4] = [BLUE, RED, GREEN, MAGENTA];

fn plot_error(path: &Path, error: impl std::fmt::Display) -> ReportError {
    ReportError::Plot {
        path: path.to_path_buf(),
        message: error.to_string(),
    }
}

fn range_of(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() || !hi.is_finite() {
        return 0.0..1.0;
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad)..(hi + pad)
}

/// Draws every plot that has data; returns the file names (relative to `dir`).
pub fn draw_all(
    dir: &Path,
    info: &RunInfo<'_>,
    outcome: &RunOutcome,
    results: &[PantographResult],
) -> Result<Vec<String>, ReportError> {
    // No plot of an earlier run stays beside this run's; links are removed, not followed.
    for name in [
        "force_vs_position.svg",
        "spectrum.svg",
        "support_uplift.svg",
    ] {
        let path = dir.join(name);
        crate::output::remove_if_present(&path).map_err(|error| ReportError::Plot {
            path,
            message: error.to_string(),
        })?;
    }
    let mut files = Vec::new();
    if outcome.series.len() >= 2 {
        force_vs_position(&dir.join("force_vs_position.svg"), info, outcome, results)?;
        files.push("force_vs_position.svg".to_string());
    }
    if !results.is_empty() {
        spectrum(&dir.join("spectrum.svg"), info, outcome, results)?;
        files.push("spectrum.svg".to_string());
    }
    if !outcome.supports.is_empty() && outcome.series.len() >= 2 {
        support_uplift(&dir.join("support_uplift.svg"), outcome)?;
        files.push("support_uplift.svg".to_string());
    }
    Ok(files)
}

fn force_vs_position(
    path: &Path,
    info: &RunInfo<'_>,
    outcome: &RunOutcome,
    results: &[PantographResult],
) -> Result<(), ReportError> {
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    // Per pantograph: (name, x, raw force, filtered force) over the section or the whole record.
    let mut curves = Vec::new();
    for (i, p) in outcome.pantographs.iter().enumerate() {
        let x = &outcome.series.columns[p.position];
        let raw = &outcome.series.columns[p.contact_force];
        let (window, filtered) = match results.get(i) {
            Some(r) => (r.window.clone(), Some(&r.stats.filtered)),
            None => (0..x.len(), None),
        };
        curves.push((p.name.clone(), x, raw, filtered, window));
    }
    let x_range = range_of(curves.iter().flat_map(|c| c.4.clone().map(|n| c.1[n])));
    let y_range = range_of(curves.iter().flat_map(|c| c.4.clone().map(|n| c.2[n])));
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "Contact force, {} km/h ({})",
                info.scenario.simulation.speed_kmh, info.master
            ),
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x_range.clone(), y_range.clone())
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .x_desc("pantograph position (m)")
        .y_desc("contact force (N)")
        .draw()
        .map_err(|e| plot_error(path, e))?;
    for support in support_positions(info.scenario, outcome) {
        if x_range.contains(&support) {
            chart
                .draw_series(LineSeries::new(
                    [(support, y_range.start), (support, y_range.end)],
                    BLACK.mix(0.35).stroke_width(1),
                ))
                .map_err(|e| plot_error(path, e))?;
        }
    }
    for (i, (name, x, raw, filtered, window)) in curves.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                decimate(
                    &window.clone().map(|n| (x[n], raw[n])).collect::<Vec<_>>(),
                    BUCKETS,
                ),
                colour.mix(0.25),
            ))
            .map_err(|e| plot_error(path, e))?
            .label(format!("{name} unfiltered"))
            .legend(move |(a, b)| PathElement::new([(a, b), (a + 20, b)], colour.mix(0.25)));
        if let Some(filtered) = filtered {
            chart
                .draw_series(LineSeries::new(
                    decimate(
                        &window
                            .clone()
                            .map(|n| (x[n], filtered[n]))
                            .collect::<Vec<_>>(),
                        BUCKETS,
                    ),
                    colour.stroke_width(2),
                ))
                .map_err(|e| plot_error(path, e))?
                .label(format!("{name} 0–20 Hz"))
                .legend(move |(a, b)| {
                    PathElement::new([(a, b), (a + 20, b)], colour.stroke_width(2))
                });
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| plot_error(path, e))?;
    root.present().map_err(|e| plot_error(path, e))
}

fn spectrum(
    path: &Path,
    info: &RunInfo<'_>,
    outcome: &RunOutcome,
    results: &[PantographResult],
) -> Result<(), ReportError> {
    let sample_rate = 1.0 / info.scenario.simulation.step_s;
    let max_frequency = 30.0;
    let spectra: Vec<(String, Vec<(f64, f64)>)> = results
        .iter()
        .zip(&outcome.pantographs)
        .map(|(r, p)| {
            let raw = &outcome.series.columns[p.contact_force][r.window.clone()];
            let (f, a) = amplitude_spectrum(raw, sample_rate);
            let points = f
                .into_iter()
                .zip(a)
                .take_while(|(f, _)| *f <= max_frequency)
                .collect();
            (r.name.clone(), points)
        })
        .collect();
    let top = spectra
        .iter()
        .flat_map(|s| s.1.iter().map(|p| p.1))
        .fold(1e-9, f64::max);
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Amplitude spectrum of the unfiltered contact force (analysis section)",
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..max_frequency, 0.0..top * 1.05)
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc("amplitude (N)")
        .draw()
        .map_err(|e| plot_error(path, e))?;
    if let Some(span) = info.scenario.analysis.span_length_m {
        let passing = info.scenario.speed_m_s() / span;
        let mut harmonic = passing;
        while harmonic <= max_frequency {
            chart
                .draw_series(LineSeries::new(
                    [(harmonic, 0.0), (harmonic, top * 1.05)],
                    BLACK.mix(0.2),
                ))
                .map_err(|e| plot_error(path, e))?;
            harmonic += passing;
        }
    }
    for (i, (name, points)) in spectra.into_iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(2)))
            .map_err(|e| plot_error(path, e))?
            .label(name)
            .legend(move |(a, b)| PathElement::new([(a, b), (a + 20, b)], colour));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| plot_error(path, e))?;
    root.present().map_err(|e| plot_error(path, e))
}

fn support_uplift(path: &Path, outcome: &RunOutcome) -> Result<(), ReportError> {
    let time = &outcome.series.columns[0];
    let x_range = range_of(time.iter().copied());
    let y_range = range_of(
        outcome
            .supports
            .iter()
            .flat_map(|(c, _)| outcome.series.columns[*c].iter().map(|u| u * 1e3)),
    );
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption("Support uplift", ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x_range, y_range)
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("uplift (mm)")
        .draw()
        .map_err(|e| plot_error(path, e))?;
    for (j, (column, _)) in outcome.supports.iter().enumerate() {
        let colour = Palette99::pick(j);
        chart
            .draw_series(LineSeries::new(
                decimate(
                    &time
                        .iter()
                        .zip(&outcome.series.columns[*column])
                        .map(|(t, u)| (*t, u * 1e3))
                        .collect::<Vec<_>>(),
                    BUCKETS,
                ),
                colour.stroke_width(1),
            ))
            .map_err(|e| plot_error(path, e))?;
    }
    root.present().map_err(|e| plot_error(path, e))
}
