//! Parameter studies (`contactline sweep`): a study file names a base scenario and the values
//! to vary (`study`); every case runs as an ordinary scenario in its own folder, resumably
//! (`case`, `run`); the finished cases are collected into `cases.csv`, SVG plots and a study
//! report (`table`, `plots`, `report`). `examples/dask_sweep.py` runs the same cases as Dask
//! tasks and uses the same collection step.

pub mod case;
pub mod lock;
pub mod plots;
pub mod report;
pub mod run;
pub mod study;
pub mod table;

use std::path::{Path, PathBuf};

pub use study::{Study, StudyError};

/// Writes `cases.csv`, the plots and `report.md` from the cases finished in `out`; returns
/// the files written.
///
/// # Errors
/// A file or plot that cannot be written.
pub fn write_outputs(study: &Study, out: &Path) -> Result<Vec<PathBuf>, String> {
    let rows = table::collect(study, out);
    let mut written = Vec::new();
    let write = |path: PathBuf, text: &str, written: &mut Vec<PathBuf>| {
        crate::output_file::write(&path, text)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        written.push(path);
        Ok::<(), String>(())
    };
    write(
        out.join("cases.csv"),
        &table::cases_csv(study, &rows),
        &mut written,
    )?;
    let mut plot_files = Vec::new();
    let any_done = rows.iter().any(|r| r.status == "done");
    // The plots are drawn into the folder, never through a link planted there.
    let unlink = |file: &str| {
        crate::output_file::remove_link(&out.join(file))
            .map_err(|e| format!("cannot replace {}: {e}", out.join(file).display()))
    };
    if any_done {
        let last = study.pantographs.len().saturating_sub(1);
        let trailing = &study.pantographs[last];
        if study.axes.len() == 2 {
            for (suffix, what, file) in [
                ("min_N", "actual minimum", "heatmap_actual_min.svg"),
                ("stat_min_N", "statistical minimum", "heatmap_stat_min.svg"),
            ] {
                unlink(file)?;
                plots::heat_map(
                    &out.join(file),
                    study,
                    &rows,
                    last,
                    suffix,
                    &format!("{what} contact force of the {trailing} pantograph (N)"),
                )?;
                plot_files.push(file.to_string());
            }
        }
        for (k, name) in study.pantographs.iter().enumerate() {
            for (a, axis) in study.axes.iter().enumerate() {
                let slug: String = axis
                    .spec
                    .parameter
                    .rsplit('.')
                    .next()
                    .unwrap_or("axis")
                    .chars()
                    .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
                    .collect();
                let file = format!("{}_vs_{slug}.svg", crate::escape::file_name_part(name));
                unlink(&file)?;
                plots::against_axis(&out.join(&file), study, &rows, k, a)?;
                plot_files.push(file);
            }
        }
    }
    written.extend(plot_files.iter().map(|f| out.join(f)));
    write(
        out.join("report.md"),
        &report::report(study, &rows, &plot_files),
        &mut written,
    )?;
    Ok(written)
}
