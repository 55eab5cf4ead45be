//! Seed Table 2 (the EN 50318 benchmark at 320 km/h, tests/reference/seed.toml) beside a
//! run's leading pantograph: the section `report.md` shows when the scenario asks for no
//! other comparison.

use std::fmt::Write;

use crate::assessment::PantographResult;

/// Our value of the seed Table 2 statistic `key` (tests/reference/seed.toml).
fn ours(r: &PantographResult, key: &str) -> f64 {
    let s = &r.stats;
    match key {
        "mean" => s.mean,
        "std" => s.std,
        "std_0_2" => s.std_0_2,
        "std_0_5" => s.std_0_5,
        "std_5_20" => s.std_5_20,
        "max" => s.max,
        "min" => s.min,
        other => unreachable!("seed Table 2 statistic {other:?} has no counterpart"),
    }
}

/// Seed Table 2 (EN 50318 benchmark, 320 km/h) beside the leading pantograph.
pub fn seed_table_2(md: &mut String, speed_kmh: f64, leading: &PantographResult) {
    let _ = writeln!(
        md,
        "\n## Seed Table 2 (EN 50318 benchmark, 320 km/h) beside ours\n"
    );
    if (speed_kmh - 320.0).abs() > 1e-9 {
        let _ = writeln!(
            md,
            "*This run is at {} km/h: the benchmark values are for 320 km/h and are shown for orientation only.*\n",
            speed_kmh
        );
    }
    let _ = writeln!(
        md,
        "| quantity | seed Table 2 benchmark (N) | ours, `{}` (N) | deviation |\n|---|---:|---:|---:|",
        leading.name
    );
    let table = &contactline_reference::seed().table_2;
    for statistic in &table.statistics {
        let (label, seed) = (&statistic.label, statistic.value);
        let value = ours(leading, &statistic.key);
        let _ = writeln!(
            md,
            "| {label} | {seed:.2} | {value:.2} | {:+.1} % |",
            (value - seed) / seed * 100.0
        );
    }
    let _ = writeln!(
        md,
        "\nSource: {} (`tests/reference/seed.toml`, status \"{}\"; filter and σ convention of the benchmark not stated).",
        table.source, table.status
    );
}
