//! Study plots (SVG): heat maps of one pantograph statistic over a two-axis grid and the
//! statistics of every pantograph against one axis with the other axes at their base values
//! (the figures of the reference study, examples/studies/chengdu-chongqing-378.toml).

use std::path::Path;

use plotters::prelude::*;

use super::study::Study;
use super::table::CaseRow;
use crate::number::short;

const COLOURS: [RGBColor; 5] = [BLUE, RED, GREEN, MAGENTA, BLACK];

fn err(path: &Path, e: impl std::fmt::Display) -> String {
    format!("cannot draw {}: {e}", path.display())
}

/// Blue for positive, red for negative values, paler towards zero.
fn diverging(value: f64, scale: f64) -> RGBColor {
    let t = (value / scale.max(1e-9)).clamp(-1.0, 1.0);
    let pale = |t: f64| (255.0 * (1.0 - t.abs())) as u8;
    if t >= 0.0 {
        RGBColor(pale(t), pale(t), 255)
    } else {
        RGBColor(255, pale(t), pale(t))
    }
}

/// Heat map of `suffix` (a `cases.csv` statistic) of pantograph `pantograph` over axes 0 (x)
/// and 1 (y); empty cells for cases without a result.
pub fn heat_map(
    path: &Path,
    study: &Study,
    rows: &[CaseRow],
    pantograph: usize,
    suffix: &str,
    title: &str,
) -> Result<(), String> {
    let (ax, ay) = (&study.axes[0], &study.axes[1]);
    let root = SVGBackend::new(path, (900, 620)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let (nx, ny) = (ax.values.len(), ay.values.len());
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..nx as f64, 0.0..ny as f64)
        .map_err(|e| err(path, e))?;
    let x_labels: Vec<String> = ax.values.iter().map(|v| short(ax.display(*v))).collect();
    let y_labels: Vec<String> = ay.values.iter().map(|v| short(ay.display(*v))).collect();
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&|x| {
            x_labels
                .get(x.floor() as usize)
                .filter(|_| x.fract() > 0.25)
                .cloned()
                .unwrap_or_default()
        })
        .y_label_formatter(&|y| {
            y_labels
                .get(y.floor() as usize)
                .filter(|_| y.fract() > 0.25)
                .cloned()
                .unwrap_or_default()
        })
        .x_desc(format!("{} ({})", ax.label(), ax.display_unit()))
        .y_desc(format!("{} ({})", ay.label(), ay.display_unit()))
        .draw()
        .map_err(|e| err(path, e))?;
    let value_at = |row: &CaseRow| row.pantographs.get(pantograph).and_then(|p| p.get(suffix));
    let scale = rows
        .iter()
        .filter_map(value_at)
        .map(f64::abs)
        .fold(0.0, f64::max);
    for row in rows {
        let i = ax.values.iter().position(|v| *v == row.case.values[0]);
        let j = ay.values.iter().position(|v| *v == row.case.values[1]);
        let (Some(i), Some(j)) = (i, j) else { continue };
        let (x0, y0) = (i as f64, j as f64);
        let (fill, text) = match value_at(row) {
            Some(v) => (diverging(v, scale), format!("{v:.1}")),
            None => (RGBColor(220, 220, 220), row.status.to_string()),
        };
        chart
            .draw_series([Rectangle::new(
                [(x0, y0), (x0 + 1.0, y0 + 1.0)],
                fill.filled(),
            )])
            .map_err(|e| err(path, e))?;
        chart
            .draw_series([Text::new(
                text,
                (x0 + 0.2, y0 + 0.6),
                ("sans-serif", 14).into_font().color(&BLACK),
            )])
            .map_err(|e| err(path, e))?;
    }
    root.present().map_err(|e| err(path, e))
}

/// The statistics (mean, statistical and actual max/min) of pantograph `pantograph` against
/// axis `axis`, the other axes at their base values (the nearest grid value).
pub fn against_axis(
    path: &Path,
    study: &Study,
    rows: &[CaseRow],
    pantograph: usize,
    axis: usize,
) -> Result<(), String> {
    let a = &study.axes[axis];
    let fixed: Vec<f64> = study
        .axes
        .iter()
        .map(|other| {
            *other
                .values
                .iter()
                .min_by(|x, y| {
                    (*x - other.base_value)
                        .abs()
                        .total_cmp(&(*y - other.base_value).abs())
                })
                .expect("axes are not empty")
        })
        .collect();
    let on_line: Vec<&CaseRow> = rows
        .iter()
        .filter(|r| {
            r.case
                .values
                .iter()
                .enumerate()
                .all(|(k, v)| k == axis || *v == fixed[k])
        })
        .collect();
    let series = [
        ("statistical max", "stat_max_N"),
        ("actual max", "max_N"),
        ("mean", "mean_N"),
        ("actual min", "min_N"),
        ("statistical min", "stat_min_N"),
    ];
    let points = |suffix: &str| -> Vec<(f64, f64)> {
        on_line
            .iter()
            .filter_map(|r| {
                let v = r.pantographs.get(pantograph)?.get(suffix)?;
                Some((a.display(r.case.values[axis]), v))
            })
            .collect()
    };
    let all: Vec<(f64, f64)> = series.iter().flat_map(|(_, s)| points(s)).collect();
    let xs = a.values.iter().map(|v| a.display(*v));
    let (x_lo, x_hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
        (lo.min(x), hi.max(x))
    });
    let pad_x = ((x_hi - x_lo) * 0.05).max(0.5);
    let (y_lo, y_hi) = all
        .iter()
        .fold((0.0_f64, 1.0_f64), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
    let pad_y = (y_hi - y_lo) * 0.08;
    let name = study
        .pantographs
        .get(pantograph)
        .map_or("?", String::as_str);
    let others: Vec<String> = study
        .axes
        .iter()
        .enumerate()
        .filter(|(k, _)| *k != axis)
        .map(|(k, o)| {
            format!(
                "{} = {} {}",
                o.label(),
                short(o.display(fixed[k])),
                o.display_unit()
            )
        })
        .collect();
    let root = SVGBackend::new(path, (900, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "{name} pantograph against {} ({})",
                a.label(),
                others.join(", ")
            ),
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (x_lo - pad_x)..(x_hi + pad_x),
            (y_lo - pad_y)..(y_hi + pad_y),
        )
        .map_err(|e| err(path, e))?;
    chart
        .configure_mesh()
        .x_desc(format!("{} ({})", a.label(), a.display_unit()))
        .y_desc("contact force (N)")
        .draw()
        .map_err(|e| err(path, e))?;
    for (k, (label, suffix)) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        let pts = points(suffix);
        chart
            .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
            .map_err(|e| err(path, e))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
        chart
            .draw_series(pts.iter().map(|p| Circle::new(*p, 3, colour.filled())))
            .map_err(|e| err(path, e))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| err(path, e))?;
    root.present().map_err(|e| err(path, e))
}
