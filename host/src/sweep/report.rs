//! The study report (`report.md` of a sweep folder): which cases pass, beside the seed's
//! conclusions (section 4.3) where the study varies the pantograph interval and the messenger
//! tension.

use std::fmt::Write;

use super::study::{Role, Study, short};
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
    let _ = writeln!(
        md,
        "\nCriteria: *EN 50367* = our rule set (contactline-en50367-ac-v1; its 350 N maxima are \
         defined only up to 350 km/h, so above that speed no case passes it as a whole); *seed \
         criteria* = the acceptance column of seed Table {} as the seed applies it; *minima > 0* \
         = statistical and actual minimum positive, the seed's criterion in its section 4.3.\n",
        if study.pantographs.len() > 1 { 5 } else { 4 }
    );
    let mut header = "| case |".to_string();
    let mut rule = "|---|".to_string();
    for a in &study.axes {
        let _ = write!(header, " {} ({}) |", a.label(), a.display_unit());
        rule.push_str("---:|");
    }
    for p in &study.pantographs {
        let _ = write!(
            header,
            " {p} Fm−3σ | {p} min | {p} max | {p} seed criteria | {p} minima > 0 |"
        );
        rule.push_str("---:|---:|---:|---|---|");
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
                        " {} | {} | {} | {} | {} |",
                        f("stat_min_N"),
                        f("min_N"),
                        f("max_N"),
                        yes(p.seed_criteria_pass),
                        yes(p.minima_positive)
                    );
                }
                None => {
                    let _ = write!(line, " {} | | | | |", row.status);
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
    seed_conclusions(&mut md, study, rows, last);
    if !plots.is_empty() {
        let _ = writeln!(md, "\n## Plots\n");
        for plot in plots {
            let _ = writeln!(md, "![{plot}]({plot})\n");
        }
    }
    md
}

/// The seed's section 4.3 statements beside our cases (trailing = last pantograph).
fn seed_conclusions(md: &mut String, study: &Study, rows: &[CaseRow], last: usize) {
    let role = |r: Role| study.axes.iter().position(|a| a.spec.role == Some(r));
    let (Some(interval), Some(tension)) = (role(Role::Interval), role(Role::MessengerTension))
    else {
        return;
    };
    let seed = contactline_reference::seed_378();
    let _ = writeln!(
        md,
        "\n## Against the seed's conclusion (section 4.3)\n\nThe seed finds the trailing \
         pantograph acceptable (statistical and actual minimum positive) at 27 kN for 190–215 m, \
         at 29 kN for every interval but 205, 220 and 230 m, at the nominal 21 kN at 205 m, and in \
         only two cases over 19–25 kN together; its conclusion: 205 m and 27–29 kN \
         (tests/reference/seed-378.toml).\n"
    );
    let _ = writeln!(
        md,
        "| interval (m) | messenger tension (kN) | seed: acceptable | contactline: minima > 0 | agree |\n|---:|---:|---|---|---|"
    );
    let (mut agree, mut stated) = (0, 0);
    let mut ours_low_tension = 0;
    for row in rows {
        let Some(p) = row.pantographs.get(last) else {
            continue;
        };
        let i = row.case.values[interval];
        let t_kn = row.case.values[tension] * 1e-3;
        if t_kn < 26.0 && p.minima_positive {
            ours_low_tension += 1;
        }
        let Some(seed_says) = seed.acceptable(t_kn, i) else {
            continue;
        };
        stated += 1;
        if seed_says == p.minima_positive {
            agree += 1;
        }
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} |",
            short(i),
            short(t_kn),
            if seed_says { "yes" } else { "no" },
            if p.minima_positive { "yes" } else { "no" },
            if seed_says == p.minima_positive {
                "yes"
            } else {
                "**no**"
            }
        );
    }
    let _ = writeln!(
        md,
        "\nOf the {stated} finished cases the seed states an outcome for, {agree} agree. Acceptable \
         trailing-pantograph cases below 26 kN: {ours_low_tension} here, {} in the seed.",
        seed.study.other_tensions_acceptable_count.value
    );
}
