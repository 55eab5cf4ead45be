//! Reference numbers for validation, read from the TOML files beside this crate's manifest:
//! `seed.toml` (seed Tables 1 and 2), `seed-378.toml` (seed Tables 3–5), `oracles.toml` (outside oracles for the wire element)
//! and `tolerances.toml` (acceptance tolerances). Each file states its sources; this crate only
//! parses them, so every reference number has exactly one home.

use std::sync::OnceLock;

use serde::Deserialize;

pub mod seed_378;

/// One point of seed Table 1.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct StaticPoint {
    /// `support`, `d1`..`d9`.
    pub name: String,
    /// Pre-sag (m).
    pub pre_sag: f64,
    /// Elasticity (m/N).
    pub elasticity: f64,
}

/// One statistic of seed Table 2.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub struct Statistic {
    /// Machine key: `mean`, `std`, `std_0_2`, `std_0_5`, `std_5_20`, `max`, `min`.
    pub key: String,
    /// Label as printed in reports.
    pub label: String,
    /// Value (N).
    pub value: f64,
}

/// Seed Table 1.
#[derive(Debug, Clone, Deserialize)]
pub struct Table1 {
    pub title: String,
    pub source: String,
    pub status: String,
    pub points: Vec<StaticPoint>,
}

/// Seed Table 2.
#[derive(Debug, Clone, Deserialize)]
pub struct Table2 {
    pub title: String,
    pub source: String,
    pub status: String,
    pub statistics: Vec<Statistic>,
}

impl Table2 {
    /// The statistic with `key`; panics on an unknown key (a programming error: the keys are
    /// fixed by `seed.toml`, checked by this crate's tests).
    pub fn value(&self, key: &str) -> f64 {
        self.statistics
            .iter()
            .find(|s| s.key == key)
            .unwrap_or_else(|| panic!("seed Table 2 has no statistic {key:?}"))
            .value
    }
}

/// `seed.toml`.
#[derive(Debug, Clone, Deserialize)]
pub struct Seed {
    pub table_1: Table1,
    pub table_2: Table2,
}

/// A scalar oracle with its relative tolerance.
#[derive(Debug, Clone, Deserialize)]
pub struct ScalarOracle {
    pub source: String,
    pub value: f64,
    pub tolerance: f64,
}

/// A list oracle with its relative tolerance.
#[derive(Debug, Clone, Deserialize)]
pub struct ListOracle {
    pub source: String,
    pub values: Vec<f64>,
    pub tolerance: f64,
}

/// The moving-load oracle on the oracle wire.
#[derive(Debug, Clone, Deserialize)]
pub struct MovingLoadOracle {
    pub source: String,
    /// Load speed (km/h).
    pub speed_kmh: f64,
    /// Vertical load (N, upward).
    pub force: f64,
    /// (x of the load m, displacement under the load mm, at midspan mm).
    pub records: Vec<[f64; 3]>,
    /// Relative tolerance, of the reference or of `floor_mm` where the reference is smaller.
    pub tolerance: f64,
    /// (mm).
    pub floor_mm: f64,
}

/// The built-in `single-wire` line's oracles.
#[derive(Debug, Clone, Deserialize)]
pub struct OracleWire {
    pub static_sag: ScalarOracle,
    pub vertical_eigenfrequencies: ListOracle,
    pub moving_load: MovingLoadOracle,
}

/// The pinned 600 m wire's oracles (`examples/lines/pinned-wire-600m.toml`).
#[derive(Debug, Clone, Deserialize)]
pub struct PinnedWire {
    pub static_sag: ScalarOracle,
    pub vertical_eigenfrequencies: ListOracle,
}

/// Tolerances of the two-moving-load oracle (fractions of the pair's peak deflection, the
/// energy one of the largest energy).
#[derive(Debug, Clone, Deserialize)]
pub struct TwoMovingLoads {
    pub source: String,
    pub modal_solution: f64,
    pub superposition: f64,
    pub causality: f64,
    pub after_arrival: f64,
    pub energy: f64,
}

/// `oracles.toml`.
#[derive(Debug, Clone, Deserialize)]
pub struct Oracles {
    pub oracle_wire: OracleWire,
    pub pinned_wire_600m: PinnedWire,
    pub two_moving_loads: TwoMovingLoads,
}

/// Statics tolerances against seed Table 1.
#[derive(Debug, Clone, Deserialize)]
pub struct Table1Tolerances {
    pub source: String,
    /// Relative, every point.
    pub elasticity: f64,
    /// Relative, reported beside the tolerance.
    pub elasticity_aim: f64,
    /// (m).
    pub pre_sag: f64,
}

/// Dynamics tolerances against seed Table 2 (relative, by statistic key).
#[derive(Debug, Clone, Deserialize)]
pub struct Table2Tolerances {
    pub source: String,
    pub mean: f64,
    pub std: f64,
    pub std_0_2: f64,
    pub std_0_5: f64,
    pub std_5_20: f64,
    pub max: f64,
    pub min: f64,
}

impl Table2Tolerances {
    /// The tolerance of the statistic with `key` (a key of seed Table 2).
    pub fn of(&self, key: &str) -> f64 {
        match key {
            "mean" => self.mean,
            "std" => self.std,
            "std_0_2" => self.std_0_2,
            "std_0_5" => self.std_0_5,
            "std_5_20" => self.std_5_20,
            "max" => self.max,
            "min" => self.min,
            other => panic!("no Table 2 tolerance for {other:?}"),
        }
    }
}

/// Relative tolerances by statistic key of seed Table 2.
#[derive(Debug, Clone, Deserialize)]
pub struct StatisticTolerances {
    pub mean: f64,
    pub std: f64,
    pub std_0_2: f64,
    pub std_0_5: f64,
    pub std_5_20: f64,
    pub max: f64,
    pub min: f64,
}

impl StatisticTolerances {
    /// Every (key, tolerance), in the order of seed Table 2.
    pub fn entries(&self) -> [(&'static str, f64); 7] {
        [
            ("mean", self.mean),
            ("std", self.std),
            ("std_0_2", self.std_0_2),
            ("std_0_5", self.std_0_5),
            ("std_5_20", self.std_5_20),
            ("max", self.max),
            ("min", self.min),
        ]
    }
}

/// The linearised catenary model against the nonlinear one (relative).
#[derive(Debug, Clone, Deserialize)]
pub struct ModelAccuracy {
    pub source: String,
    /// The target.
    pub target: StatisticTolerances,
    /// What CI holds it to (wider than the target where the target is missed).
    pub ci_bound: StatisticTolerances,
}

/// Third-party masters running the exported SSP package against the host (read by
/// tests/python/test_ssp.py; here so the file's every section is parsed and typed once).
#[derive(Debug, Clone, Deserialize)]
pub struct SspTolerances {
    pub source: String,
    /// Relative, on Fm, sigma, the band sigmas, max and min.
    pub third_party_relative: f64,
    /// Loss of contact, percentage points.
    pub loss_of_contact_points: f64,
}

/// `tolerances.toml`.
#[derive(Debug, Clone, Deserialize)]
pub struct Tolerances {
    pub table_1: Table1Tolerances,
    pub table_2: Table2Tolerances,
    pub linearised_model: ModelAccuracy,
    pub split_model: ModelAccuracy,
    pub ssp: SspTolerances,
}

fn parse<T: serde::de::DeserializeOwned>(name: &str, text: &str) -> T {
    toml::from_str(text).unwrap_or_else(|e| panic!("tests/reference/{name} does not parse: {e}"))
}

/// Seed Tables 1 and 2 (`seed.toml`).
pub fn seed() -> &'static Seed {
    static CELL: OnceLock<Seed> = OnceLock::new();
    CELL.get_or_init(|| parse("seed.toml", include_str!("../seed.toml")))
}

/// Seed Tables 3–5 and the 378 km/h study's conclusions (`seed-378.toml`).
pub fn seed_378() -> &'static seed_378::Seed378 {
    static CELL: OnceLock<seed_378::Seed378> = OnceLock::new();
    CELL.get_or_init(|| parse("seed-378.toml", include_str!("../seed-378.toml")))
}

/// Outside oracles (`oracles.toml`).
pub fn oracles() -> &'static Oracles {
    static CELL: OnceLock<Oracles> = OnceLock::new();
    CELL.get_or_init(|| parse("oracles.toml", include_str!("../oracles.toml")))
}

/// Acceptance tolerances (`tolerances.toml`).
pub fn tolerances() -> &'static Tolerances {
    static CELL: OnceLock<Tolerances> = OnceLock::new();
    CELL.get_or_init(|| parse("tolerances.toml", include_str!("../tolerances.toml")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_table_1_is_symmetric_about_midspan_and_in_mm_per_newton_range() {
        let points = &seed().table_1.points;
        assert_eq!(points.len(), 10);
        assert_eq!(points[0].name, "support");
        for i in 1..=4 {
            let (a, b) = (&points[i], &points[10 - i]);
            assert_eq!(a.pre_sag, b.pre_sag, "{} vs {}", a.name, b.name);
            assert_eq!(a.elasticity, b.elasticity, "{} vs {}", a.name, b.name);
        }
        // Elasticities of a 55 m reference span lie between 0.1 and 0.5 mm/N.
        assert!(points.iter().all(|p| (1e-4..5e-4).contains(&p.elasticity)));
    }

    #[test]
    fn ssp_tolerances_are_fractions_with_a_source() {
        let ssp = &tolerances().ssp;
        assert!(ssp.third_party_relative > 0.0 && ssp.third_party_relative < 0.05);
        assert!(ssp.loss_of_contact_points > 0.0 && ssp.loss_of_contact_points <= 1.0);
        assert!(ssp.source.contains("export-ssp"));
    }

    #[test]
    fn seed_table_2_has_every_statistic_with_a_tolerance() {
        let table = &seed().table_2;
        let keys: Vec<&str> = table.statistics.iter().map(|s| s.key.as_str()).collect();
        assert_eq!(
            keys,
            [
                "mean", "std", "std_0_2", "std_0_5", "std_5_20", "max", "min"
            ]
        );
        for s in &table.statistics {
            let t = tolerances().table_2.of(&s.key);
            assert!(t > 0.0 && t < 0.5, "{}: {t}", s.key);
        }
        // The seed's actual extremes are not Fm +- 3 sigma (330.7 / 7.3 N).
        assert!(table.value("max") < table.value("mean") + 3.0 * table.value("std"));
    }

    #[test]
    fn oracles_parse_with_consistent_shapes() {
        let wire = &oracles().oracle_wire;
        assert_eq!(wire.vertical_eigenfrequencies.values.len(), 5);
        // Nearly harmonic: a prestressed wire with small bending stiffness.
        let f = &wire.vertical_eigenfrequencies.values;
        for (n, fi) in f.iter().enumerate() {
            assert!((fi / (f[0] * (n + 1) as f64) - 1.0).abs() < 0.01);
        }
        assert_eq!(wire.moving_load.records.len(), 9);
    }
}
