//! The comparisons with reference data (crate `contactline-reference`, tests/reference/*.toml)
//! that the physics crates and the generic reports do not hold: seed Table 1 of the EN 50318
//! line for the static table ([`en50318_reference`]), seed Table 2 beside a run
//! ([`seed_table2`]) and the seed's 378 km/h comparisons, Tables 3–5 ([`seed378`]), and the
//! seed's 378 km/h study beside a sweep ([`sweep378`]); seed Table 2 as the target of the
//! EN 50318 validation ([`validation`]).
//!
//! The generic modules call only the hooks here: [`check`] (the scenario's `compare`, before a
//! run), [`beside_ours`] (the section a run's report shows beside its statistics),
//! [`terminal_section`] (what `contactline run` prints after its table), [`for_sweep`] (the
//! verdict columns and conclusions beside a sweep).

pub mod seed378;
pub mod seed_table2;
pub mod sweep378;
pub mod validation;

use std::fmt::Write;
use std::sync::OnceLock;

use catenary::analysis::ReferencePoint;

use crate::assessment::PantographResult;
use crate::scenario::Scenario;

/// Checks the comparison `scenario` asks for (`compare`) before a run starts.
///
/// # Errors
/// [`seed378::UnknownComparison`] when `compare` names none.
pub fn check(scenario: &Scenario) -> Result<(), seed378::UnknownComparison> {
    seed378::Comparison::of(scenario).map(|_| ())
}

/// The comparison `contactline run` prints after its table of `results`: the one the
/// scenario's `compare` asks for, None without (or without results).
pub fn terminal_section(scenario: &Scenario, results: &[PantographResult]) -> Option<String> {
    let kind = seed378::Comparison::of(scenario).ok().flatten()?;
    (!results.is_empty()).then(|| seed378::comparison_markdown(kind, results))
}

/// The comparison a study file asks for (`compare = "..."`), beside the sweep's own statistics
/// and EN 50367 verdicts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyComparison {
    /// The seed's 378 km/h study, section 4.3 ([`sweep378`]).
    Seed378,
}

impl StudyComparison {
    /// Every comparison, in the order the error message lists them.
    pub const ALL: [Self; 1] = [Self::Seed378];

    /// The name a study file gives it (`compare = "..."`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Seed378 => "seed-378",
        }
    }

    /// The comparison a study file's `compare` names.
    ///
    /// # Errors
    /// A message naming the value and the known ones when it names none of
    /// [`StudyComparison::ALL`].
    pub fn named(name: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|c| c.name() == name)
            .ok_or_else(|| {
                format!(
                    "compare = {name:?} is not a known study comparison (known: {})",
                    Self::ALL.map(Self::name).join(", ")
                )
            })
    }
}

/// The comparison beside a sweep of `pantographs` pantographs that the study asks for
/// (`compare`): its verdict columns in `cases.csv` and `report.md`, their criteria and the
/// conclusions (the study file's axis `role`s turn those on). None when the study asks for none.
pub fn for_sweep(
    compare: Option<StudyComparison>,
    pantographs: usize,
) -> Option<sweep378::Sweep378> {
    compare.map(|kind| match kind {
        StudyComparison::Seed378 => sweep378::Sweep378::new(pantographs),
    })
}

/// The reference section of `report.md` for `scenario`'s `results`: the comparison the
/// scenario asks for (`compare`, [`seed378::Comparison`]), else seed Table 2 beside the
/// leading pantograph; empty without results.
pub fn beside_ours(scenario: &Scenario, results: &[PantographResult]) -> String {
    let mut md = String::new();
    let Some(leading) = results.first() else {
        return md;
    };
    match seed378::Comparison::of(scenario) {
        Ok(Some(kind)) => {
            let _ = writeln!(md);
            md.push_str(&seed378::comparison_markdown(kind, results));
        }
        Ok(None) => seed_table2::seed_table_2(&mut md, scenario.simulation.speed_kmh, leading),
        // The run checked the name before it started; say so rather than drop it.
        Err(error) => {
            let _ = writeln!(md, "\n{error}");
        }
    }
    md
}

/// The source of [`en50318_reference`] as tables and plots name it.
pub const EN50318_REFERENCE_SOURCE: &str = "seed Table 1";

/// Seed Table 1 for the EN 50318 reference catenary: support and droppers d1–d9 of a span, as
/// the reference points of [`catenary::analysis::StaticAnalysis::table`].
pub fn en50318_reference() -> &'static [ReferencePoint] {
    static POINTS: OnceLock<Vec<ReferencePoint>> = OnceLock::new();
    POINTS.get_or_init(|| {
        contactline_reference::seed()
            .table_1
            .points
            .iter()
            .map(|p| ReferencePoint {
                name: p.name.clone(),
                pre_sag: p.pre_sag,
                elasticity: p.elasticity,
            })
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::contact::ContactStatistics;
    use crate::stats::en50367::assess;

    /// A leading pantograph with seed Table 2's own statistics.
    fn at_seed_table_2() -> PantographResult {
        let table = &contactline_reference::seed().table_2;
        let stats = ContactStatistics {
            mean: table.value("mean"),
            std: table.value("std"),
            std_0_2: table.value("std_0_2"),
            std_0_5: table.value("std_0_5"),
            std_5_20: table.value("std_5_20"),
            stat_max: table.value("mean") + 3.0 * table.value("std"),
            stat_min: table.value("mean") - 3.0 * table.value("std"),
            max: table.value("max"),
            min: table.value("min"),
            loss_of_contact: 0.0,
            max_support_uplift: None,
            filtered: Vec::new(),
        };
        PantographResult {
            name: "leading".into(),
            verdict: assess(&stats, 320.0),
            stats,
            panhead_range: 0.05,
            window: 0..1,
            analysed_to_m: 0.0,
            unfiltered_extremes: (table.value("min"), table.value("max")),
        }
    }

    #[test]
    fn a_run_without_compare_shows_seed_table_2_and_one_with_it_the_seed_378_tables() {
        let mut scenario = Scenario::builtin_default().unwrap();
        let results = [at_seed_table_2()];
        let md = beside_ours(&scenario, &results);
        let seed_std = contactline_reference::seed().table_2.value("std");
        assert!(md.contains("## Seed Table 2 (EN 50318 benchmark, 320 km/h) beside ours"));
        assert!(
            md.contains(&format!(
                "| σ 0–20 Hz | {seed_std:.2} | {seed_std:.2} | +0.0 % |"
            )),
            "{md}"
        );
        assert!(!md.contains("orientation only"), "{md}");
        scenario.simulation.speed_kmh = 300.0;
        assert!(beside_ours(&scenario, &results).contains("shown for orientation only"));
        scenario.compare = Some("seed-378-single".into());
        let md = beside_ours(&scenario, &results);
        assert!(
            md.starts_with("\n## Seed Table 3") && !md.contains("Seed Table 2"),
            "{md}"
        );
        assert_eq!(beside_ours(&scenario, &[]), "");
    }

    #[test]
    fn the_terminal_shows_only_the_comparison_asked_for_and_an_unknown_one_is_refused() {
        let mut scenario = Scenario::builtin_default().unwrap();
        let results = [at_seed_table_2()];
        assert!(check(&scenario).is_ok());
        assert_eq!(terminal_section(&scenario, &results), None);
        scenario.compare = Some("seed-378-single".into());
        let shown = terminal_section(&scenario, &results).unwrap();
        assert!(shown.starts_with("## Seed Table 3"), "{shown}");
        assert_eq!(terminal_section(&scenario, &[]), None);
        scenario.compare = Some("seed-379".into());
        assert!(check(&scenario).is_err());
    }

    #[test]
    fn a_study_gets_the_seed_378_comparison_only_by_its_name() {
        assert_eq!(for_sweep(None, 2), None);
        assert_eq!(
            StudyComparison::named("seed-378").map(|c| for_sweep(Some(c), 2)),
            Ok(Some(sweep378::Sweep378::new(2)))
        );
        let error = StudyComparison::named("seed-378-double").unwrap_err();
        assert_eq!(
            error,
            "compare = \"seed-378-double\" is not a known study comparison (known: seed-378)"
        );
    }

    #[test]
    fn seed_table_1_has_the_support_and_nine_droppers_with_their_numbers() {
        let points = en50318_reference();
        let names: Vec<&str> = points.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "support", "d1", "d2", "d3", "d4", "d5", "d6", "d7", "d8", "d9"
            ]
        );
        let data = &contactline_reference::seed().table_1.points;
        for (point, row) in points.iter().zip(data) {
            assert_eq!(
                (point.pre_sag, point.elasticity),
                (row.pre_sag, row.elasticity)
            );
        }
    }
}
