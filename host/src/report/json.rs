//! `stats.json`: the shape fixed by issue 5.

use serde_json::{Value, json};

use crate::analysis::PantographResult;
use crate::record::RunOutcome;

use super::RunInfo;

/// The `stats.json` document.
pub fn stats_json(info: &RunInfo<'_>, outcome: &RunOutcome, results: &[PantographResult]) -> Value {
    let simulation = &info.scenario.simulation;
    let simulated = outcome.completed_steps as f64 * simulation.step_s;
    let pantographs: Vec<Value> = results
        .iter()
        .map(|r| {
            let s = &r.stats;
            json!({
                "name": r.name,
                "mean_N": s.mean,
                "std_N": s.std,
                "std_0_2_N": s.std_0_2,
                "std_0_5_N": s.std_0_5,
                "std_5_20_N": s.std_5_20,
                "stat_max_N": s.stat_max,
                "stat_min_N": s.stat_min,
                "max_N": s.max,
                "min_N": s.min,
                "loss_of_contact_pct": s.loss_of_contact * 100.0,
                "max_support_uplift_mm": s.max_support_uplift.map(|u| u * 1e3),
                "panhead_range_mm": r.panhead_range * 1e3,
                "en50367": {
                    "pass": r.verdict.pass,
                    "checks": r.verdict.checks,
                },
            })
        })
        .collect();
    json!({
        "speed_kmh": simulation.speed_kmh,
        "simulated_time_s": simulated,
        "wall_time_s": outcome.wall_time_s,
        "master": info.master,
        "catenary_model": outcome.catenary_model,
        "step_s": simulation.step_s,
        "pantographs": pantographs,
    })
}
