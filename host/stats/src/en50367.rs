//! EN 50367 acceptance checks on contact-force statistics, as a versioned rule set.
//!
//! Rule set [`RULE_SET`] (AC lines, v > 200 km/h; EN 50367 as quoted by the seed paper):
//! 1. `mean_force`: 0.00047 v² + 60 < Fm < 0.00097 v² + 70 N (v in km/h; only defined above
//!    200 km/h, otherwise not evaluated);
//! 2. `statistical_min`: Fm − 3σ > 0;
//! 3. `statistical_max` and 4. `actual_max`: Fm + 3σ < 350 N and max < 350 N, defined up to
//!    350 km/h (not evaluated above);
//! 5. `support_uplift`: maximum support uplift < 150 mm (not evaluated without uplift data).
//!
//! The overall verdict passes only when every check is evaluated and passes.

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

/// Mean-force band (lower, upper) in N at `speed_kmh`, None at or below 200 km/h.
pub fn mean_force_band(speed_kmh: f64) -> Option<(f64, f64)> {
    (speed_kmh > 200.0).then(|| {
        let v2 = speed_kmh * speed_kmh;
        (0.00047 * v2 + 60.0, 0.00097 * v2 + 70.0)
    })
}

/// Applies the rule set to `stats` at `speed_kmh`.
pub fn assess(stats: &ContactStatistics, speed_kmh: f64) -> Verdict {
    let mut checks = Vec::with_capacity(5);
    checks.push(match mean_force_band(speed_kmh) {
        Some((lower, upper)) => check(
            "mean_force",
            format!("{lower:.1} N < Fm < {upper:.1} N (0.00047 v^2 + 60 < Fm < 0.00097 v^2 + 70)"),
            Some(stats.mean),
            outcome_of(stats.mean > lower && stats.mean < upper),
        ),
        None => check(
            "mean_force",
            "mean-force band defined only above 200 km/h".to_string(),
            Some(stats.mean),
            Outcome::NotEvaluated,
        ),
    });
    checks.push(check(
        "statistical_min",
        "Fm - 3 sigma > 0 N".to_string(),
        Some(stats.stat_min),
        outcome_of(stats.stat_min > 0.0),
    ));
    let max_defined = speed_kmh <= MAX_FORCE_SPEED_LIMIT_KMH;
    for (id, name, value) in [
        ("statistical_max", "Fm + 3 sigma", stats.stat_max),
        ("actual_max", "max", stats.max),
    ] {
        checks.push(if max_defined {
            check(
                id,
                format!("{name} < {MAX_FORCE_N} N (up to {MAX_FORCE_SPEED_LIMIT_KMH} km/h)"),
                Some(value),
                outcome_of(value < MAX_FORCE_N),
            )
        } else {
            check(
                id,
                format!("no maximum-force limit above {MAX_FORCE_SPEED_LIMIT_KMH} km/h"),
                Some(value),
                Outcome::NotEvaluated,
            )
        });
    }
    let uplift_limit_mm = SUPPORT_UPLIFT_LIMIT_M * 1e3;
    checks.push(match stats.max_support_uplift {
        Some(uplift) => check(
            "support_uplift",
            format!("max support uplift < {uplift_limit_mm} mm"),
            Some(uplift * 1e3),
            outcome_of(uplift < SUPPORT_UPLIFT_LIMIT_M),
        ),
        None => check(
            "support_uplift",
            format!("max support uplift < {uplift_limit_mm} mm (no support uplift output)"),
            None,
            Outcome::NotEvaluated,
        ),
    });
    Verdict {
        pass: checks.iter().all(|c| c.pass),
        rule_set: RULE_SET,
        checks,
    }
}
