//! The study report (`report.md` of a sweep folder): which cases pass, with the verdicts and
//! conclusions of the reference comparison the study asks for ([`crate::reference::for_sweep`];
//! none without `compare`).

use std::fmt::Write;

use crate::number::short;

use super::study::Study;
use super::table::CaseRow;

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "**no**" }
}

/// The report text; `plots` are the SVG files next to it.
pub fn report(study: &Study, rows: &[CaseRow], plots: &[String]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# {}\n", crate::escape::markdown(&study.title));
    let done = rows.iter().filter(|r| r.status == "done").count();
    let failed: Vec<&CaseRow> = rows.iter().filter(|r| r.status == "failed").collect();
    let pending = rows.len() - done - failed.len();
    let _ = writeln!(
        md,
        "Study `{}` on base scenario `{}`: {} cases, {done} done, {} failed, {pending} not run. \
         Every number below is read from the cases' `stats.json` (also in `cases.csv`).\n",
        study.path.display(),
        study.scenario_path.display(),
        rows.len(),
        failed.len()
    );
    if !study.fixed.is_empty() {
        let fixed: Vec<String> = study
            .fixed
            .iter()
            .map(|f| format!("`{} = {}`", f.key, f.value))
            .collect();
        let _ = writeln!(md, "Every case sets {} (`[set]`).\n", fixed.join(", "));
    }
    let _ = writeln!(md, "| axis | parameter | values |\n|---|---|---|");
    for a in &study.axes {
        let values: Vec<String> = a.values.iter().map(|v| short(a.display(*v))).collect();
        let _ = writeln!(
            md,
            "| {} | `{}` | {} {} |",
            a.label(),
            a.spec.parameter,
            values.join(", "),
            a.display_unit()
        );
    }
    let last = study.pantographs.len().saturating_sub(1);
    let comparison = crate::reference::for_sweep(study.compare, study.pantographs.len());
    // The verdict columns: the comparison's when the study asks for one, else our EN 50367
    // rule set's (the one verdict every case has).
    let headings: Vec<&str> = comparison.as_ref().map_or_else(
        || vec!["EN 50367"],
        |c| c.columns().iter().map(|c| c.heading).collect(),
    );
    let _ = writeln!(
        md,
        "\nCriteria: *EN 50367* = our rule set (contactline-en50367-ac-v1; its 350 N maxima are \
         defined only up to 350 km/h, so above that speed no case passes it as a whole){}\n",
        comparison
            .as_ref()
            .map_or_else(|| ".".to_string(), |c| format!("; {}", c.criteria()))
    );
    let mut header = "| case |".to_string();
    let mut rule = "|---|".to_string();
    for a in &study.axes {
        let _ = write!(header, " {} ({}) |", a.label(), a.display_unit());
        rule.push_str("---:|");
    }
    for p in &study.pantographs {
        let _ = write!(header, " {p} Fm−3σ | {p} min | {p} max |");
        rule.push_str("---:|---:|---:|");
        for heading in &headings {
            let _ = write!(header, " {p} {heading} |");
            rule.push_str("---|");
        }
    }
    let _ = writeln!(md, "{header}\n{rule}");
    for row in rows {
        let mut line = format!("| {} |", row.case.id);
        for (a, v) in study.axes.iter().zip(&row.case.values) {
            let _ = write!(line, " {} |", short(a.display(*v)));
        }
        for k in 0..study.pantographs.len() {
            match row.pantographs.get(k) {
                Some(p) => {
                    let f = |s: &str| p.get(s).map_or("—".into(), |v| format!("{v:.1}"));
                    let _ = write!(
                        line,
                        " {} | {} | {} |",
                        f("stat_min_N"),
                        f("min_N"),
                        f("max_N")
                    );
                    let verdicts = match comparison {
                        Some(_) => p.reference.as_slice(),
                        None => std::slice::from_ref(&p.en50367_pass),
                    };
                    for &verdict in verdicts {
                        let _ = write!(line, " {} |", yes(verdict));
                    }
                }
                None => {
                    let _ = write!(line, " {} | | |", row.status);
                    line.push_str(&" |".repeat(headings.len()));
                }
            }
        }
        let _ = writeln!(md, "{line}");
    }
    if !failed.is_empty() {
        let _ = writeln!(md, "\n## Failed cases\n");
        for row in failed {
            let _ = writeln!(
                md,
                "- {} ({}): {}",
                row.case.id,
                study.describe(&row.case),
                row.error.as_deref().unwrap_or("?")
            );
        }
    }
    let roles: Vec<_> = study.axes.iter().map(|a| a.spec.role).collect();
    let finished: Vec<(&[f64], &[bool])> = rows
        .iter()
        .filter_map(|row| {
            let trailing = row.pantographs.get(last)?;
            Some((row.case.values.as_slice(), trailing.reference.as_slice()))
        })
        .collect();
    if let Some(comparison) = &comparison {
        md.push_str(&comparison.conclusions(&roles, &finished));
    }
    if !plots.is_empty() {
        let _ = writeln!(md, "\n## Plots\n");
        for plot in plots {
            let _ = writeln!(md, "![{plot}]({plot})\n");
        }
    }
    md
}
