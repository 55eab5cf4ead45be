//! `seed-378.toml`: the seed's 378 km/h numbers (Tables 3–5, the tolerances of Table 3, the
//! acceptance column of Tables 4–5 and the conclusions of its interval × tension study).

use serde::Deserialize;

/// One entry of the data file: the value with its unit, status and sources.
#[derive(Debug, Clone, Deserialize)]
pub struct Entry<T> {
    /// The value.
    pub value: T,
    /// Unit(s).
    pub unit: String,
    /// Status flag (shared/reference vocabulary).
    pub status: String,
    /// Keys into `[sources]`.
    pub sources: Vec<String>,
    /// Note.
    #[serde(default)]
    pub note: Option<String>,
}

/// A row of statistics as the seed's tables give them (N, mm); absent = not in that table.
#[derive(Debug, Clone, Copy, Deserialize, Default)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct Row {
    #[serde(rename = "mean_N")]
    pub mean: Option<f64>,
    #[serde(rename = "std_N")]
    pub std: Option<f64>,
    #[serde(rename = "stat_max_N")]
    pub stat_max: Option<f64>,
    #[serde(rename = "stat_min_N")]
    pub stat_min: Option<f64>,
    #[serde(rename = "panhead_range_mm")]
    pub panhead_range_mm: Option<f64>,
    #[serde(rename = "support_uplift_mm")]
    pub support_uplift_mm: Option<f64>,
    #[serde(rename = "actual_max_N")]
    pub actual_max: Option<f64>,
    #[serde(rename = "actual_min_N")]
    pub actual_min: Option<f64>,
    /// Table 4 only: every indicator passes.
    pub all_pass: Option<bool>,
}

/// Seed Table 3's "Threshold" column (EN 50318 line-test tolerances, simulation − measurement).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct Tolerance {
    #[serde(rename = "mean_N")]
    pub mean: f64,
    pub std_rel: f64,
    pub panhead_range_mm: f64,
    pub support_uplift_mm_below: f64,
    pub support_uplift_mm_above: f64,
}

/// The acceptance column of seed Tables 4 and 5.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct Acceptance {
    #[serde(rename = "mean_lower_N")]
    pub mean_lower: f64,
    #[serde(rename = "mean_upper_N")]
    pub mean_upper: f64,
    #[serde(rename = "stat_max_below_N")]
    pub stat_max_below: f64,
    #[serde(rename = "stat_min_above_N")]
    pub stat_min_above: f64,
    pub support_uplift_below_mm: f64,
    #[serde(rename = "actual_max_below_N")]
    pub actual_max_below: f64,
    #[serde(rename = "actual_min_above_N_table4")]
    pub actual_min_above_table4: f64,
    #[serde(rename = "actual_min_above_N_table5")]
    pub actual_min_above_table5: f64,
}

/// Seed Table 3.
#[derive(Debug, Clone, Deserialize)]
#[allow(missing_docs)]
pub struct Table3 {
    pub measurement: Entry<Row>,
    pub simulation: Entry<Row>,
    pub tolerance: Entry<Tolerance>,
}

/// Seed Table 5.
#[derive(Debug, Clone, Deserialize)]
#[allow(missing_docs)]
pub struct Table5 {
    pub leading: Entry<Row>,
    pub trailing: Entry<Row>,
    pub interval: Entry<f64>,
}

/// The grid of the seed's sweep.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct Grid {
    pub interval_m: Vec<f64>,
    #[serde(rename = "messenger_tension_kN")]
    pub messenger_tension_kn: Vec<f64>,
}

/// Which cases the seed finds acceptable for the trailing pantograph (seed 4.3).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(missing_docs)]
pub struct Acceptable {
    #[serde(rename = "at_27kN_interval_m")]
    pub at_27kn: Vec<f64>,
    #[serde(rename = "at_29kN_interval_m")]
    pub at_29kn: Vec<f64>,
    #[serde(rename = "at_21kN_interval_m")]
    pub at_21kn: Vec<f64>,
}

/// Seed section 4.3.
#[derive(Debug, Clone, Deserialize)]
#[allow(missing_docs)]
pub struct Study {
    pub grid: Entry<Grid>,
    pub acceptable: Entry<Acceptable>,
    pub other_tensions_acceptable_count: Entry<u32>,
}

/// The whole data file.
#[derive(Debug, Clone, Deserialize)]
#[allow(missing_docs)]
pub struct Seed378 {
    pub table3: Table3,
    pub acceptance: Entry<Acceptance>,
    pub table4: Entry<Row>,
    pub table5: Table5,
    pub study: Study,
}

impl Seed378 {
    /// Whether the seed says the case (messenger tension in kN, interval in m) is acceptable
    /// for the trailing pantograph; None where the seed does not say.
    pub fn acceptable(&self, tension_kn: f64, interval_m: f64) -> Option<bool> {
        let a = &self.study.acceptable.value;
        let listed = |list: &[f64]| list.iter().any(|&x| (x - interval_m).abs() < 1e-6);
        let grid = &self.study.grid.value;
        let on_grid = grid
            .interval_m
            .iter()
            .any(|&x| (x - interval_m).abs() < 1e-6);
        let near = |t: f64| (tension_kn - t).abs() < 1e-6;
        if near(27.0) && on_grid {
            Some(listed(&a.at_27kn))
        } else if near(29.0) && on_grid {
            Some(listed(&a.at_29kn))
        } else if listed(&a.at_21kn) && near(21.0) {
            Some(true)
        } else {
            None
        }
    }
}
