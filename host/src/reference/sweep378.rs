//! The seed's 378 km/h study (section 4.3) beside a sweep whose study file asks for it
//! (`compare = "seed-378"`): the verdict columns every pantograph of a case gets in `cases.csv`
//! and the sweep's `report.md` (the acceptance of seed Table 4 or 5,
//! [`seed378::acceptance_checks`], and the seed's sweep criterion, minima positive), and the
//! seed's conclusions beside the cases when the study's axes have the roles
//! [`Role::Interval`] and [`Role::MessengerTension`] (`role = "..."` in a study file).

use std::fmt::Write;

use serde::Deserialize;

use super::seed378::{self, Row, Table};
use crate::number::short;
use crate::report::json::PantographStats;

/// What an axis of a study is in the seed's study (`role` in the study file), for the
/// comparison with its conclusions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    /// Distance between the pantographs, m.
    Interval,
    /// Messenger-wire tension, N.
    MessengerTension,
}

impl Role {
    /// The name a study file gives it (`role = "..."`).
    pub fn name(self) -> &'static str {
        match self {
            Role::Interval => "interval",
            Role::MessengerTension => "messenger-tension",
        }
    }
}

/// A verdict column of the comparison: its name in `cases.csv` (after `{pantograph}.`) and its
/// heading in `report.md` (after the pantograph's name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Column {
    /// `cases.csv` suffix.
    pub csv: &'static str,
    /// `report.md` heading.
    pub heading: &'static str,
}

/// The verdict columns, in the order of [`Sweep378::verdicts`].
pub const COLUMNS: [Column; 2] = [
    Column {
        csv: "seed_criteria_pass",
        heading: "seed criteria",
    },
    Column {
        csv: "minima_positive",
        heading: "minima > 0",
    },
];

/// Position of the seed's sweep criterion (minima positive) in [`COLUMNS`].
const MINIMA_POSITIVE: usize = 1;

/// The comparison for a study of `pantographs` pantographs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sweep378 {
    table: Table,
}

/// A pantograph's `stats.json` statistics as a seed-table row (N, mm).
fn row_of(p: &PantographStats) -> Row {
    Row {
        mean: Some(p.mean_n),
        std: Some(p.std_n),
        stat_max: Some(p.stat_max_n),
        stat_min: Some(p.stat_min_n),
        panhead_range_mm: Some(p.panhead_range_mm),
        support_uplift_mm: p.max_support_uplift_mm,
        actual_max: Some(p.max_n),
        actual_min: Some(p.min_n),
        all_pass: None,
    }
}

impl Sweep378 {
    /// Seed Table 4 for one pantograph, Table 5 for more.
    pub fn new(pantographs: usize) -> Self {
        Self {
            table: if pantographs > 1 {
                Table::Five
            } else {
                Table::Four
            },
        }
    }

    /// The verdict columns ([`COLUMNS`]).
    pub fn columns(&self) -> &'static [Column] {
        &COLUMNS
    }

    /// The verdicts of one pantograph of a finished case, in [`COLUMNS`] order: every
    /// criterion of the seed's acceptance table passes; statistical and actual minimum positive
    /// (the seed's criterion in its section 4.3).
    pub fn verdicts(&self, p: &PantographStats) -> Vec<bool> {
        let seed = contactline_reference::seed_378();
        let row = row_of(p);
        vec![
            seed378::all_pass(&seed378::acceptance_checks(
                &seed.acceptance.value,
                &row,
                self.table,
            )),
            seed378::minima_positive(&row),
        ]
    }

    /// What the columns mean, for the criteria sentence of the sweep's `report.md`.
    pub fn criteria(&self) -> String {
        format!(
            "*seed criteria* = the acceptance column of seed Table {} as the seed applies it; \
             *minima > 0* = statistical and actual minimum positive, the seed's criterion in its \
             section 4.3.",
            match self.table {
                Table::Four => 4,
                Table::Five => 5,
            }
        )
    }

    /// The seed's section 4.3 statements beside the cases, when the axes (`roles`, one per
    /// axis) have an interval and a messenger tension; else empty. `cases`: every finished
    /// case's axis values and its trailing (last) pantograph's [`Sweep378::verdicts`].
    pub fn conclusions(&self, roles: &[Option<Role>], cases: &[(&[f64], &[bool])]) -> String {
        let mut md = String::new();
        let role = |r: Role| roles.iter().position(|a| *a == Some(r));
        let (Some(interval), Some(tension)) = (role(Role::Interval), role(Role::MessengerTension))
        else {
            return md;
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
        for (values, verdicts) in cases {
            let minima_positive = verdicts[MINIMA_POSITIVE];
            let i = values[interval];
            let t_kn = values[tension] * 1e-3;
            if t_kn < 26.0 && minima_positive {
                ours_low_tension += 1;
            }
            let Some(seed_says) = seed.acceptable(t_kn, i) else {
                continue;
            };
            stated += 1;
            if seed_says == minima_positive {
                agree += 1;
            }
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} |",
                short(i),
                short(t_kn),
                if seed_says { "yes" } else { "no" },
                if minima_positive { "yes" } else { "no" },
                if seed_says == minima_positive {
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
        md
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::json::VerdictJson;

    /// A pantograph of `stats.json` with the statistics of a seed-table row (its σ bands and
    /// contact loss, which the comparison does not read, at zero).
    fn stats_of(name: &str, row: &Row) -> PantographStats {
        PantographStats {
            name: name.into(),
            mean_n: row.mean.unwrap(),
            std_n: row.std.unwrap_or(0.0),
            std_0_2_n: 0.0,
            std_0_5_n: 0.0,
            std_5_20_n: 0.0,
            stat_max_n: row.stat_max.unwrap(),
            stat_min_n: row.stat_min.unwrap(),
            max_n: row.actual_max.unwrap(),
            min_n: row.actual_min.unwrap(),
            loss_of_contact_pct: 0.0,
            max_support_uplift_mm: row.support_uplift_mm,
            panhead_range_mm: row.panhead_range_mm.unwrap_or(0.0),
            en50367: VerdictJson {
                pass: false,
                checks: Vec::new(),
            },
        }
    }

    #[test]
    fn seed_table_5_rows_get_the_seed_verdicts_and_the_criteria_name_the_table() {
        let seed = contactline_reference::seed_378();
        let double = Sweep378::new(2);
        let leading = stats_of("leading", &seed.table5.leading.value);
        let trailing = stats_of("trailing", &seed.table5.trailing.value);
        // Seed Table 5: the leading pantograph passes every criterion, the trailing one fails
        // on both minima (so its minima are not both positive either).
        assert_eq!(double.verdicts(&leading), [true, true]);
        assert_eq!(double.verdicts(&trailing), [false, false]);
        assert_eq!(double.columns().len(), double.verdicts(&leading).len());
        assert!(double.criteria().contains("seed Table 5"));
        assert!(Sweep378::new(1).criteria().contains("seed Table 4"));
    }

    #[test]
    fn a_role_s_name_is_the_one_a_study_file_gives_it() {
        #[derive(Deserialize)]
        struct Axis {
            role: Role,
        }
        for role in [Role::Interval, Role::MessengerTension] {
            let axis: Axis = toml::from_str(&format!("role = \"{}\"", role.name())).unwrap();
            assert_eq!(axis.role, role);
        }
    }

    #[test]
    fn conclusions_need_both_roles_and_count_the_cases_that_agree() {
        let comparison = Sweep378::new(2);
        let roles = [Some(Role::Interval), Some(Role::MessengerTension)];
        // Seed section 4.3: acceptable at 27 kN for 215 m, not at 27 kN for 220 m; no outcome
        // stated at 21 kN for 210 m (below 26 kN: counted as ours when minima are positive).
        let cases: [(&[f64], &[bool]); 3] = [
            (&[215.0, 27_000.0], &[false, true]),
            (&[220.0, 27_000.0], &[false, true]),
            (&[210.0, 21_000.0], &[false, true]),
        ];
        let md = comparison.conclusions(&roles, &cases);
        assert!(md.contains("| 215 | 27 | yes | yes | yes |"), "{md}");
        assert!(md.contains("| 220 | 27 | no | yes | **no** |"), "{md}");
        assert!(!md.contains("| 210 |"), "{md}");
        assert!(
            md.contains("Of the 2 finished cases the seed states an outcome for, 1 agree.")
                && md.contains("below 26 kN: 1 here"),
            "{md}"
        );
        assert_eq!(comparison.conclusions(&roles[..1], &cases), "");
    }
}
