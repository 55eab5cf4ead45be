//! EN 50367 acceptance checks on contact-force statistics, as a versioned rule set.
//!
//! Rule set [`RULE_SET`] (AC lines, v > 200 km/h; EN 50367 as quoted by the paper behind tests/reference/seed.toml):
//! 1. `mean_force`: 0.00047 v² + 60 < Fm < 0.00097 v² + 70 N (v in km/h; only defined above
//!    200 km/h, otherwise not evaluated);
//! 2. `statistical_min`: Fm − 3σ > 0;
//! 3. `statistical_max` and 4. `actual_max`: Fm + 3σ < 350 N and max < 350 N, defined up to
//!    350 km/h (not evaluated above);
//! 5. `support_uplift`: maximum support uplift < 150 mm (not evaluated without uplift data).
//!
//! The overall verdict passes only when every check is evaluated and passes.
//!
//! The checks are one rule code over a [`LimitSet`] ([`evaluate`]); [`assess`] applies the
//! limits above, a report that applies another document's limits to the same indicators (the
//! host's reference comparisons) gives its own set.

use serde::{Deserialize, Serialize};

use super::contact::ContactStatistics;

/// Identifier of the rules implemented here; bump when a limit or formula changes.
pub const RULE_SET: &str =
    "contactline-en50367-ac-v1 (EN 50367 AC > 200 km/h as quoted by Yang et al. 2021)";

/// Upper speed for the 350 N maximum-force limit, km/h.
pub const MAX_FORCE_SPEED_LIMIT_KMH: f64 = 350.0;
/// Maximum contact force, N.
pub const MAX_FORCE_N: f64 = 350.0;
/// Support uplift limit, m.
pub const SUPPORT_UPLIFT_LIMIT_M: f64 = 0.150;

/// Outcome of one check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Criterion met.
    Pass,
    /// Criterion violated.
    Fail,
    /// Criterion not defined for this case or data missing.
    NotEvaluated,
}

/// One check with the value, the limit and the outcome (values in report units: N, mm).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// Short identifier, e.g. `mean_force`.
    pub id: &'static str,
    /// The criterion in words with its limits.
    pub criterion: String,
    /// The assessed value (N or mm), None when not available.
    pub value: Option<f64>,
    /// Outcome.
    pub outcome: Outcome,
    /// `outcome == Pass`.
    pub pass: bool,
}

/// The verdict: all checks and whether all passed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// True when every check was evaluated and passed.
    pub pass: bool,
    /// Rule-set identifier.
    pub rule_set: &'static str,
    /// The individual checks in the order of the module doc.
    pub checks: Vec<Check>,
}

fn check(id: &'static str, criterion: String, value: Option<f64>, outcome: Outcome) -> Check {
    Check {
        id,
        criterion,
        value,
        outcome,
        pass: outcome == Outcome::Pass,
    }
}

fn outcome_of(condition: bool) -> Outcome {
    if condition {
        Outcome::Pass
    } else {
        Outcome::Fail
    }
}

/// Limits on the contact-force indicators, each strict and None where the set has none. The
/// values they are compared with ([`Indicators`]) are in the same units, whichever those are.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LimitSet {
    /// lower < mean < upper.
    pub mean_force: Option<(f64, f64)>,
    /// Statistical minimum (Fm − 3σ) above this.
    pub statistical_min_above: Option<f64>,
    /// Statistical maximum (Fm + 3σ) below this.
    pub statistical_max_below: Option<f64>,
    /// Actual maximum below this.
    pub actual_max_below: Option<f64>,
    /// Actual minimum above this.
    pub actual_min_above: Option<f64>,
    /// Largest support uplift below this.
    pub support_uplift_below: Option<f64>,
}

/// The indicators a [`LimitSet`] limits; None = not available.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Indicators {
    /// Mean contact force.
    pub mean: Option<f64>,
    /// Statistical minimum (Fm − 3σ).
    pub statistical_min: Option<f64>,
    /// Statistical maximum (Fm + 3σ).
    pub statistical_max: Option<f64>,
    /// Actual maximum.
    pub actual_max: Option<f64>,
    /// Actual minimum.
    pub actual_min: Option<f64>,
    /// Largest support uplift.
    pub support_uplift: Option<f64>,
}

/// The outcome of each limit of a [`LimitSet`] (in the order of its fields): not evaluated
/// where the set has no limit or the indicator is not available.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Outcomes {
    /// `mean_force`.
    pub mean_force: Outcome,
    /// `statistical_min_above`.
    pub statistical_min: Outcome,
    /// `statistical_max_below`.
    pub statistical_max: Outcome,
    /// `actual_max_below`.
    pub actual_max: Outcome,
    /// `actual_min_above`.
    pub actual_min: Outcome,
    /// `support_uplift_below`.
    pub support_uplift: Outcome,
}

/// The rule code: every limit of `limits` applied to `values`.
pub fn evaluate(limits: &LimitSet, values: &Indicators) -> Outcomes {
    fn test<L>(limit: Option<L>, value: Option<f64>, holds: impl Fn(L, f64) -> bool) -> Outcome {
        match (limit, value) {
            (Some(limit), Some(value)) => outcome_of(holds(limit, value)),
            _ => Outcome::NotEvaluated,
        }
    }
    Outcomes {
        mean_force: test(limits.mean_force, values.mean, |(lower, upper), m| {
            m > lower && m < upper
        }),
        statistical_min: test(
            limits.statistical_min_above,
            values.statistical_min,
            |l, v| v > l,
        ),
        statistical_max: test(
            limits.statistical_max_below,
            values.statistical_max,
            |l, v| v < l,
        ),
        actual_max: test(limits.actual_max_below, values.actual_max, |l, v| v < l),
        actual_min: test(limits.actual_min_above, values.actual_min, |l, v| v > l),
        support_uplift: test(
            limits.support_uplift_below,
            values.support_uplift,
            |l, v| v < l,
        ),
    }
}

/// The limits of [`RULE_SET`] at `speed_kmh` (support uplift in m).
pub fn limits(speed_kmh: f64) -> LimitSet {
    let max_defined = speed_kmh <= MAX_FORCE_SPEED_LIMIT_KMH;
    LimitSet {
        mean_force: mean_force_band(speed_kmh),
        statistical_min_above: Some(0.0),
        statistical_max_below: max_defined.then_some(MAX_FORCE_N),
        actual_max_below: max_defined.then_some(MAX_FORCE_N),
        actual_min_above: None,
        support_uplift_below: Some(SUPPORT_UPLIFT_LIMIT_M),
    }
}

/// Mean-force band (lower, upper) in N at `speed_kmh`, None at or below 200 km/h.
pub fn mean_force_band(speed_kmh: f64) -> Option<(f64, f64)> {
    (speed_kmh > 200.0).then(|| {
        let v2 = speed_kmh * speed_kmh;
        (0.00047 * v2 + 60.0, 0.00097 * v2 + 70.0)
    })
}

/// Applies the rule set to `stats` at `speed_kmh`.
pub fn assess(stats: &ContactStatistics, speed_kmh: f64) -> Verdict {
    let outcomes = evaluate(
        &limits(speed_kmh),
        &Indicators {
            mean: Some(stats.mean),
            statistical_min: Some(stats.stat_min),
            statistical_max: Some(stats.stat_max),
            actual_max: Some(stats.max),
            actual_min: Some(stats.min),
            support_uplift: stats.max_support_uplift,
        },
    );
    let mut checks = Vec::with_capacity(5);
    checks.push(match mean_force_band(speed_kmh) {
        Some((lower, upper)) => check(
            "mean_force",
            format!("{lower:.1} N < Fm < {upper:.1} N (0.00047 v^2 + 60 < Fm < 0.00097 v^2 + 70)"),
            Some(stats.mean),
            outcomes.mean_force,
        ),
        None => check(
            "mean_force",
            "mean-force band defined only above 200 km/h".to_string(),
            Some(stats.mean),
            outcomes.mean_force,
        ),
    });
    checks.push(check(
        "statistical_min",
        "Fm - 3 sigma > 0 N".to_string(),
        Some(stats.stat_min),
        outcomes.statistical_min,
    ));
    let max_defined = speed_kmh <= MAX_FORCE_SPEED_LIMIT_KMH;
    for (id, name, value, outcome) in [
        (
            "statistical_max",
            "Fm + 3 sigma",
            stats.stat_max,
            outcomes.statistical_max,
        ),
        ("actual_max", "max", stats.max, outcomes.actual_max),
    ] {
        checks.push(if max_defined {
            check(
                id,
                format!("{name} < {MAX_FORCE_N} N (up to {MAX_FORCE_SPEED_LIMIT_KMH} km/h)"),
                Some(value),
                outcome,
            )
        } else {
            check(
                id,
                format!("no maximum-force limit above {MAX_FORCE_SPEED_LIMIT_KMH} km/h"),
                Some(value),
                outcome,
            )
        });
    }
    let uplift_limit_mm = SUPPORT_UPLIFT_LIMIT_M * 1e3;
    checks.push(match stats.max_support_uplift {
        Some(uplift) => check(
            "support_uplift",
            format!("max support uplift < {uplift_limit_mm} mm"),
            Some(uplift * 1e3),
            outcomes.support_uplift,
        ),
        None => check(
            "support_uplift",
            format!("max support uplift < {uplift_limit_mm} mm (no support uplift output)"),
            None,
            outcomes.support_uplift,
        ),
    });
    Verdict {
        pass: checks.iter().all(|c| c.pass),
        rule_set: RULE_SET,
        checks,
    }
}
