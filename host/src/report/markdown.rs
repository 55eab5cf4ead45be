//! `report.md`: run summary, conventions, statistics, the reference comparison beside them
//! (made by the caller, [`crate::reference::beside_ours`]), EN 50367 verdicts and the plots.

use std::fmt::Write;

use crate::assessment::PantographResult;
use crate::record::RunOutcome;
use crate::stats::band::FilterKind;
use crate::stats::en50367::{Outcome, RULE_SET};

use super::RunInfo;

/// Formats one statistics-table cell.
type RowFormat = fn(&PantographResult) -> String;

fn outcome_text(outcome: Outcome) -> &'static str {
    match outcome {
        Outcome::Pass => "pass",
        Outcome::Fail => "**FAIL**",
        Outcome::NotEvaluated => "not evaluated",
    }
}

/// The report text; `plots` are the SVG file names written next to it.
pub fn report(
    info: &RunInfo<'_>,
    outcome: &RunOutcome,
    results: &[PantographResult],
    plots: &[String],
) -> String {
    let scenario = info.scenario;
    let sim = &scenario.simulation;
    let mut md = String::new();
    let _ = writeln!(md, "# {}\n", crate::escape::markdown(&scenario.title));
    if let Some(failure) = &info.failure {
        let _ = writeln!(
            md,
            "> **INCOMPLETE RUN** — {} of {} steps completed. The run or its analysis failed:\n>\n> ```\n> {}\n> ```\n",
            outcome.completed_steps,
            outcome.total_steps,
            failure.replace('\n', "\n> ")
        );
    }
    let simulated = outcome.completed_steps as f64 * sim.step_s;
    let _ = writeln!(md, "## Run\n");
    let _ = writeln!(md, "| | |\n|---|---|");
    let _ = writeln!(md, "| speed | {} km/h |", sim.speed_kmh);
    let _ = writeln!(md, "| master | {} |", info.master);
    let _ = writeln!(md, "| catenary model | {} |", outcome.catenary_model);
    let _ = writeln!(md, "| communication step | {} s |", sim.step_s);
    let _ = writeln!(
        md,
        "| time | {} s to {} s; {} of {} steps done |",
        sim.start_time_s, sim.stop_time_s, outcome.completed_steps, outcome.total_steps
    );
    let _ = writeln!(
        md,
        "| wall time | {:.2} s: {} |",
        outcome.wall_time_s,
        super::speed_against_real_time(outcome.wall_time_s, simulated)
    );
    if let Some(times) = &outcome.catenary_step_times {
        let _ = writeln!(md, "| catenary doStep wall time | {times} |");
    }
    let _ = writeln!(
        md,
        "| catenary FMU | `{}` |",
        scenario.catenary.fmu.display()
    );
    let starts = scenario.start_positions_m();
    for (i, p) in scenario.pantographs.iter().enumerate() {
        let _ = writeln!(
            md,
            "| pantograph `{}` | `{}`, starts at x = {} m ({} m behind the leading one) |",
            p.name,
            p.fmu.display(),
            starts[i],
            scenario.behind_m(i)
        );
    }
    let a = &scenario.analysis;
    let _ = writeln!(md, "\n## Conventions\n");
    let _ = writeln!(
        md,
        "- analysis section: pantograph position {} m to {} m{}",
        a.start_m,
        a.end_m,
        results
            .first()
            .map(|r| if r.analysed_to_m < a.end_m {
                format!(
                    " ({} samples; the run is incomplete: analysed only up to {:.2} m)",
                    r.window.len(),
                    r.analysed_to_m
                )
            } else {
                format!(" ({} samples)", r.window.len())
            })
            .unwrap_or_default()
    );
    let _ = writeln!(
        md,
        "- filter: {}; the whole record is filtered, then the section is cut",
        a.filter.describe()
    );
    let _ = writeln!(
        md,
        "- bands: 0–20 Hz (Fm, σ, max, min), 0–2, 0–5 and 5–20 Hz (band σ)"
    );
    let _ = writeln!(
        md,
        "- σ: population standard deviation (divide by N) over the section"
    );
    let _ = writeln!(
        md,
        "- statistical max/min: Fm ± 3σ; actual max/min: extremes of the 0–20 Hz force (\"filtered\"; \
         what EN 50367 judges), beside the extremes of the unfiltered force (\"unfiltered\"; 0 N \
         during a loss of contact, where the filtered force may dip below 0 N)"
    );
    let _ = writeln!(
        md,
        "- loss of contact: share of samples with unfiltered force ≤ 0"
    );
    let _ = writeln!(
        md,
        "- support uplift (per pantograph): largest uplift of the supports inside the section while this pantograph passes them (it is nearer to the support than to the midpoints to the neighbouring supports)\n- panhead range: peak-to-peak head displacement in the section"
    );
    let _ = writeln!(md, "- EN 50367 rule set: {RULE_SET}");
    if a.filter == FilterKind::BrickWall {
        let _ = writeln!(
            md,
            "- note: the brick-wall filter treats the record as periodic"
        );
    }

    if !results.is_empty() {
        let _ = writeln!(md, "\n## Statistics\n");
        let mut header = String::from("| quantity |");
        let mut rule = String::from("|---|");
        for r in results {
            let _ = write!(header, " {} |", crate::escape::markdown(&r.name));
            rule.push_str("---:|");
        }
        let _ = writeln!(md, "{header}\n{rule}");
        let rows: [(&str, RowFormat); 15] = [
            ("Fm (N)", |r| format!("{:.2}", r.stats.mean)),
            ("σ 0–20 Hz (N)", |r| format!("{:.2}", r.stats.std)),
            ("σ 0–2 Hz (N)", |r| format!("{:.2}", r.stats.std_0_2)),
            ("σ 0–5 Hz (N)", |r| format!("{:.2}", r.stats.std_0_5)),
            ("σ 5–20 Hz (N)", |r| format!("{:.2}", r.stats.std_5_20)),
            ("Fm + 3σ (N)", |r| format!("{:.2}", r.stats.stat_max)),
            ("Fm − 3σ (N)", |r| format!("{:.2}", r.stats.stat_min)),
            ("max, 0–20 Hz filtered (N)", |r| {
                format!("{:.2}", r.stats.max)
            }),
            ("min, 0–20 Hz filtered (N)", |r| {
                format!("{:.2}", r.stats.min)
            }),
            ("max, unfiltered (N)", |r| {
                format!("{:.2}", r.unfiltered_extremes.1)
            }),
            ("min, unfiltered (N)", |r| {
                format!("{:.2}", r.unfiltered_extremes.0)
            }),
            ("loss of contact (%)", |r| {
                format!("{:.3}", r.stats.loss_of_contact * 100.0)
            }),
            ("support uplift while passing (mm)", |r| {
                r.stats
                    .max_support_uplift
                    .map_or("n/a".to_string(), |u| format!("{:.1}", u * 1e3))
            }),
            ("panhead range (mm)", |r| {
                format!("{:.1}", r.panhead_range * 1e3)
            }),
            ("EN 50367", |r| {
                if r.verdict.pass {
                    "pass".into()
                } else {
                    "**not passed**".into()
                }
            }),
        ];
        for (label, value) in rows {
            let mut line = format!("| {label} |");
            for r in results {
                let _ = write!(line, " {} |", value(r));
            }
            let _ = writeln!(md, "{line}");
        }

        md.push_str(&info.reference);

        let _ = writeln!(md, "\n## EN 50367 verdicts\n");
        for r in results {
            let _ = writeln!(
                md,
                "### `{}`: {}\n",
                r.name,
                if r.verdict.pass { "pass" } else { "not passed" }
            );
            let _ = writeln!(
                md,
                "| check | criterion | value | outcome |\n|---|---|---:|---|"
            );
            for c in &r.verdict.checks {
                let value = c.value.map_or("n/a".to_string(), |v| format!("{v:.2}"));
                let _ = writeln!(
                    md,
                    "| {} | {} | {} | {} |",
                    c.id,
                    c.criterion,
                    value,
                    outcome_text(c.outcome)
                );
            }
            let _ = writeln!(md);
        }
    } else {
        let _ = writeln!(
            md,
            "\n## Statistics\n\nNo statistics: the analysis section was not covered (see above)."
        );
    }

    if !plots.is_empty() {
        let _ = writeln!(md, "\n## Plots\n");
        for plot in plots {
            let _ = writeln!(md, "![{plot}]({plot})\n");
        }
    }
    md
}
