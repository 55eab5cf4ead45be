//! `contactline statics LINE`: form-finding and static analysis of a line, the pre-sag /
//! elasticity table of a central span beside the reference values
//! ([`contactline::reference::en50318_reference`]), SVG plots, optional JSON.

use anyhow::Context;
use catenary::analysis::{StaticAnalysis, StaticTable};
use catenary::line::resolve_line;
use catenary::mesh::WireKind;
use contactline::reference::{EN50318_REFERENCE_SOURCE, en50318_reference};
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

use crate::interrupt::{self, Interrupt};

/// Arguments of `contactline statics`.
#[derive(Debug, Clone, clap::Args)]
pub struct StaticsArgs {
    /// Line file (TOML) or built-in line name (`en50318`, `single-wire`).
    pub line: String,
    /// Print `{"points":[{"name","x","presag_mm","elasticity_mm_per_N"}, ...]}` on stdout
    /// instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Directory for the SVG plots (static shape, elasticity along the span).
    #[arg(long, default_value = "statics-out")]
    pub out: PathBuf,
    /// Span to tabulate (default: the central span).
    #[arg(long)]
    pub span: Option<usize>,
}

/// How often the waiting command looks for an interrupt while the analysis runs.
const INTERRUPT_POLL: Duration = Duration::from_millis(50);

/// Runs the command. SIGINT/SIGTERM/SIGHUP during the analysis (form-finding can take minutes
/// on a long line) stop it at once with nothing written; the plots are written each to a
/// temporary name and renamed, so no half-written plot is ever left.
///
/// # Errors
/// Line file, form-finding, static solve or plot errors, with context.
pub fn run(args: &StaticsArgs) -> anyhow::Result<ExitCode> {
    contactline::output_file::check_output_dir(&args.out).map_err(anyhow::Error::msg)?;
    let interrupt =
        Interrupt::install().context("installing the SIGINT/SIGTERM/SIGHUP handlers")?;
    let line = resolve_line(&args.line).with_context(|| format!("loading line `{}`", args.line))?;
    let t = std::time::Instant::now();
    // On its own thread, so that an interrupt is answered while it runs: the analysis has no
    // stop check, and ending the process abandons it (it holds no file or temporary folder).
    let (send, receive) = std::sync::mpsc::channel();
    let worker_line = line.clone();
    std::thread::spawn(move || {
        let _ = send.send(StaticAnalysis::run(&worker_line));
    });
    let analysis = loop {
        if let Some(signal) = interrupt.received() {
            return Ok(stopped(signal, &line.name, "during the static analysis"));
        }
        match receive.recv_timeout(INTERRUPT_POLL) {
            Ok(result) => break result,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                anyhow::bail!("static analysis of `{}` ended without a result", line.name)
            }
        }
    }
    .with_context(|| format!("static analysis of `{}`", line.name))?;
    let solve_time = t.elapsed();
    let span = args.span.unwrap_or(analysis.central_span);
    anyhow::ensure!(
        span < line.spans.len(),
        "span {span} does not exist (the line has {} spans)",
        line.spans.len()
    );
    let table = analysis.table(span, en50318_reference())?;
    let x0 = line.supports[span].x;
    let x1 = line.supports[span + 1].x;
    let along = analysis.elasticity_along(x0, x1, 221)?;
    if let Some(signal) = interrupt.received() {
        return Ok(stopped(signal, &line.name, "before writing the plots"));
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let shape_path = args.out.join("static_shape.svg");
    write_whole(&shape_path, |path| plot_shape(&analysis, path))?;
    let elasticity_path = args.out.join("elasticity.svg");
    write_whole(&elasticity_path, |path| {
        plot_elasticity(&along, &table, path)
    })?;
    if args.json {
        outln!("{}", json(&table));
    } else {
        outln!("{} — span {span} ({x0:.2} .. {x1:.2} m)", line.name);
        match (&analysis.form_finding, &analysis.newton) {
            (Some(ff), _) => outln!(
                "form-finding: {} iterations, height error {:.1e} m, residual {:.1e} N, {:.2} s",
                ff.iterations,
                ff.height_error,
                ff.residual,
                solve_time.as_secs_f64()
            ),
            (None, Some(n)) => outln!(
                "static solve: {} Newton iterations, residual {:.1e} N",
                n.iterations,
                n.residual
            ),
            _ => {}
        }
        outln!(
            "elasticity: tangent stiffness at the static equilibrium (limit of a small static force)"
        );
        out!("{}", table.render());
        if let Some(w) = table.worst_elasticity_error() {
            outln!(
                "largest elasticity error {:.2} % ({EN50318_REFERENCE_SOURCE}, benchmark column)",
                w * 100.0
            );
        }
        let forces = analysis.dropper_forces();
        if !forces.is_empty() {
            let min = forces.iter().cloned().fold(f64::INFINITY, f64::min);
            let max = forces.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
            outln!(
                "dropper forces at rest {min:.1} .. {max:.1} N ({})",
                if min > 0.0 {
                    "all tensile"
                } else {
                    "SLACK DROPPERS"
                }
            );
        }
        print_span_kinds(&line, &analysis, span)?;
        outln!(
            "plots: {}, {}",
            shape_path.display(),
            elasticity_path.display()
        );
    }
    if let Some(signal) = interrupt.received() {
        // Arrived while the plots were written: they are whole; the exit code says it.
        eprintln!(
            "{}: received after the analysis; the plots are complete",
            interrupt::name(signal)
        );
        return Ok(ExitCode::from(128 + signal as u8));
    }
    Ok(ExitCode::SUCCESS)
}

/// The message and exit code (128 + the signal) of an interrupted `statics`.
fn stopped(signal: i32, line: &str, when: &str) -> ExitCode {
    eprintln!(
        "{}: statics of `{line}` stopped {when}; nothing was written",
        interrupt::name(signal)
    );
    ExitCode::from(128 + signal as u8)
}

/// Writes `path` through `write` into a temporary file beside it, renamed over `path` when
/// complete: an interrupt or a failure never leaves a half-written file.
fn write_whole(path: &Path, write: impl FnOnce(&Path) -> anyhow::Result<()>) -> anyhow::Result<()> {
    let mut partial = path.as_os_str().to_owned();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    contactline::output_file::remove_link(&partial)
        .with_context(|| format!("replacing {}", partial.display()))?;
    let result = write(&partial).and_then(|()| {
        std::fs::rename(&partial, path).with_context(|| format!("renaming {}", partial.display()))
    });
    if result.is_err() {
        let _ = std::fs::remove_file(&partial);
    }
    result.with_context(|| format!("writing {}", path.display()))
}

/// Spans covered by more than one tension section (the overlaps), with those sections' names.
pub fn overlap_spans(line: &catenary::line::Line) -> Vec<(usize, Vec<&str>)> {
    (0..line.spans.len())
        .filter_map(|span| {
            let names: Vec<&str> = line
                .sections
                .iter()
                .filter(|s| s.first_support <= span && span < s.last_support)
                .map(|s| s.name.as_str())
                .collect();
            (names.len() > 1).then_some((span, names))
        })
        .collect()
}

/// One line per span kind besides the tabulated span: the other span geometries of the line
/// (length and dropper layout) at their central span, then every overlap span, each with its
/// pre-sag and elasticity table and the elasticity range along the running contact wire.
fn print_span_kinds(
    line: &catenary::line::Line,
    analysis: &StaticAnalysis,
    tabulated: usize,
) -> anyhow::Result<()> {
    let overlaps = overlap_spans(line);
    let in_overlap = |span: usize| overlaps.iter().any(|(s, _)| *s == span);
    let geometry = |span: usize| {
        let s = &line.spans[span];
        let droppers: Vec<(u64, u64)> = s
            .droppers
            .iter()
            .map(|d| (d.x_in_span.to_bits(), d.pre_sag.to_bits()))
            .collect();
        (s.length.to_bits(), droppers)
    };
    let mut kinds: Vec<(usize, Vec<usize>)> = Vec::new();
    for span in (0..line.spans.len()).filter(|&s| !in_overlap(s)) {
        match kinds
            .iter_mut()
            .find(|(first, _)| geometry(*first) == geometry(span))
        {
            Some((_, members)) => members.push(span),
            None => kinds.push((span, vec![span])),
        }
    }
    let along_range = |span: usize| -> anyhow::Result<(f64, f64)> {
        let x0 = line.supports[span].x;
        let x1 = line.supports[span + 1].x;
        let along = analysis.elasticity_along(x0, x1, 101)?;
        Ok(along
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.1), hi.max(p.1))
            }))
    };
    for (_, members) in &kinds {
        let central = members[members.len() / 2];
        let (lo, hi) = along_range(central)?;
        let s = &line.spans[central];
        outln!(
            "span kind: {} m, {} droppers, {} spans outside overlaps; central span {central}: \
             elasticity {:.4} .. {:.4} mm/N along the contact wire, uniformity {:.1} %",
            s.length,
            s.droppers.len(),
            members.len(),
            lo * 1e3,
            hi * 1e3,
            100.0 * (hi - lo) / (hi + lo)
        );
        if central != tabulated {
            out!("{}", analysis.table(central, &[])?.render());
        }
    }
    for (span, names) in &overlaps {
        let (lo, hi) = along_range(*span)?;
        outln!(
            "overlap span {span} ({:.1} .. {:.1} m, sections {}): running contact wire \
             elasticity {:.4} .. {:.4} mm/N, uniformity {:.1} %",
            line.supports[*span].x,
            line.supports[*span + 1].x,
            names.join(" + "),
            lo * 1e3,
            hi * 1e3,
            100.0 * (hi - lo) / (hi + lo)
        );
        out!("{}", analysis.table(*span, &[])?.render());
    }
    Ok(())
}

/// The `--json` document.
pub fn json(table: &StaticTable) -> serde_json::Value {
    let points: Vec<serde_json::Value> = table
        .rows
        .iter()
        .map(|r| {
            serde_json::json!({
                "name": r.point.name,
                "x": r.point.x,
                "presag_mm": r.point.pre_sag * 1e3,
                "elasticity_mm_per_N": r.point.elasticity * 1e3,
            })
        })
        .collect();
    serde_json::json!({ "points": points })
}

fn range(values: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let lo = values.clone().fold(f64::INFINITY, f64::min);
    let hi = values.fold(f64::NEG_INFINITY, f64::max);
    let pad = 0.05 * (hi - lo).max(1e-6);
    (lo - pad, hi + pad)
}

fn plot_shape(analysis: &StaticAnalysis, path: &Path) -> anyhow::Result<()> {
    let profiles = analysis.wire_profiles();
    let root = SVGBackend::new(path, (1200, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let xs = profiles.iter().flat_map(|(_, p)| p.iter().map(|v| v.0));
    let zs = profiles.iter().flat_map(|(_, p)| p.iter().map(|v| v.1));
    let (x0, x1) = range(xs);
    let (z0, z1) = range(zs);
    let mut chart = ChartBuilder::on(&root)
        .margin(20)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .caption("static shape (form-found, gravity)", ("sans-serif", 20))
        .build_cartesian_2d(x0..x1, z0..z1)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("z [m]")
        .draw()?;
    for (kind, p) in &profiles {
        let color = match kind {
            WireKind::Contact => RED,
            WireKind::Messenger => BLUE,
            WireKind::Stitch => GREEN,
        };
        chart.draw_series(LineSeries::new(p.iter().copied(), &color))?;
    }
    root.present()?;
    Ok(())
}

fn plot_elasticity(along: &[(f64, f64)], table: &StaticTable, path: &Path) -> anyhow::Result<()> {
    let root = SVGBackend::new(path, (900, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let mm: Vec<(f64, f64)> = along.iter().map(|&(x, e)| (x, e * 1e3)).collect();
    let refs: Vec<(f64, f64)> = table
        .rows
        .iter()
        .filter_map(|r| {
            r.reference
                .as_ref()
                .map(|rf| (r.point.x, rf.elasticity * 1e3))
        })
        .collect();
    let (x0, x1) = range(mm.iter().map(|v| v.0));
    let (_, e1) = range(mm.iter().map(|v| v.1).chain(refs.iter().map(|v| v.1)));
    let mut chart = ChartBuilder::on(&root)
        .margin(20)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .caption(
            format!("elasticity along the span (line: model, dots: {EN50318_REFERENCE_SOURCE})"),
            ("sans-serif", 20),
        )
        .build_cartesian_2d(x0..x1, 0.0..e1)?;
    chart
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("elasticity [mm/N]")
        .draw()?;
    chart.draw_series(LineSeries::new(mm.iter().copied(), &RED))?;
    chart.draw_series(refs.iter().map(|&p| Circle::new(p, 4, BLACK.filled())))?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs the command on the shipped EN 50318 line and checks its output numbers.
    #[test]
    fn statics_command_on_en50318() {
        let dir = std::env::temp_dir().join(format!("contactline-statics-{}", std::process::id()));
        let line = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../examples/lines/en50318.toml"
        );
        let args = StaticsArgs {
            line: line.into(),
            json: true,
            out: dir.clone(),
            span: None,
        };
        run(&args).unwrap();
        assert!(dir.join("static_shape.svg").is_file());
        assert!(dir.join("elasticity.svg").is_file());
        let analysis = StaticAnalysis::run(&resolve_line(line).unwrap()).unwrap();
        let table = analysis
            .table(analysis.central_span, en50318_reference())
            .unwrap();
        let doc = json(&table);
        let points = doc["points"].as_array().unwrap();
        assert_eq!(points.len(), 10);
        assert_eq!(points[0]["name"], "support");
        for (p, r) in points.iter().zip(en50318_reference()) {
            let e = p["elasticity_mm_per_N"].as_f64().unwrap();
            assert!((e / (r.elasticity * 1e3) - 1.0).abs() < 0.05, "{p}");
            assert!(
                (p["presag_mm"].as_f64().unwrap() - r.pre_sag * 1e3).abs() < 1.0,
                "{p}"
            );
        }
        let _ = std::fs::remove_dir_all(dir);
    }
}
