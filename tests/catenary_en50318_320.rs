//! Validation of the catenary dynamics: the EN 50318 reference case at 320 km/h, monolithic (catenary + the
//! three-mass pantograph in one Newton iteration), statistics over the central analysis
//! section (220–330 m) against seed Table 2. Heavy: ~8 000 steps on 20 582 unknowns
//! (minutes in release). The published table is docs/validation.md, produced by
//! `contactline validate` (host/src/validate_cmd); this test uses the same
//! statistics code (crate `contactline-stats`; zero-phase 4th-order Butterworth, odd-extension edges, band f1–f2 =
//! high-pass then low-pass). With `CATENARY_EN50318_RECORD` naming a saved record it checks
//! that record instead of simulating.
//!
//! Asserted with the tolerances: σ(0–20 Hz), Fmax within 5 %; σ(0–5), σ(5–20) within
//! 10 %; no contact loss. Known misses (docs/validation.md explains each): Fm −3.9 % (the roof
//! spring takes k1 × mean uplift of the 169 N static force), σ(0–2 Hz) −16.5 % and Fmin
//! +6.4 % (band-edge filter sensitivity) — they are held within ±3 % of the documented values
//! so that a change of the model shows up, not passed off as meeting the target.

use catenary::coupling::MonolithicPantograph;
use catenary::line::builtin_line;
use catenary::simulation::{
    CatenaryModel, CatenarySimulation, PantographPlacement, SimulationConfig,
};
use contactline_stats::band::FilterKind;
use contactline_stats::contact::{ContactStatistics, window_from_positions};
use pantograph_lumped::PantographParameters;
use pantograph_lumped_coupling::LumpedPantograph;

/// [Fm, σ, σ0–2, σ0–5, σ5–20, Fmax, Fmin], contact loss share, over the analysis section
/// 220–330 m, with the host's zero-phase Butterworth statistics.
fn statistics(x: &[f64], force: &[f64], rate: f64) -> ([f64; 7], f64) {
    let window = window_from_positions(x, 220.0, 330.0);
    let s = ContactStatistics::compute(force, rate, window, FilterKind::Butterworth, None)
        .expect("statistics of the EN 50318 record");
    (
        [
            s.mean, s.std, s.std_0_2, s.std_0_5, s.std_5_20, s.max, s.min,
        ],
        s.loss_of_contact,
    )
}

fn simulate() -> (Vec<f64>, Vec<f64>) {
    let speed = 320.0 / 3.6;
    let mut pantograph = LumpedPantograph::new(PantographParameters::default());
    let mut config = SimulationConfig::new(
        builtin_line("en50318").unwrap(),
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: pantograph.static_contact_force(),
        }],
    );
    // The nonlinear model is the one validated against the seed (the linearised default is
    // compared with it in host/tests/catenary_models.rs and docs/performance.md).
    config.model = CatenaryModel::Nonlinear;
    let mut sim = CatenarySimulation::try_new(&config).unwrap();
    let steps = (355.0 / speed / sim.dt()).ceil() as usize;
    let (mut x, mut force) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        sim.step_monolithic(&mut [&mut pantograph]).unwrap();
        x.push(sim.contacts()[0].x);
        force.push(sim.contacts()[0].force);
    }
    (x, force)
}

fn record(path: &str) -> (Vec<f64>, Vec<f64>) {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
            (v[1], v[2])
        })
        .unzip()
}

#[test]
fn en50318_at_320_kmh_matches_seed_table_2() {
    let (x, force) = match std::env::var("CATENARY_EN50318_RECORD") {
        Ok(path) => record(&path),
        Err(_) => simulate(),
    };
    let (s, lost) = statistics(&x, &force, 2000.0);
    let names = ["Fm", "σ", "σ0-2", "σ0-5", "σ5-20", "Fmax", "Fmin"];
    // Seed Table 2 in the order of `statistics` (tests/reference/seed.toml).
    let table = &contactline_reference::seed().table_2;
    let target: Vec<f64> = [
        "mean", "std", "std_0_2", "std_0_5", "std_5_20", "max", "min",
    ]
    .iter()
    .map(|k| table.value(k))
    .collect();
    let tolerance = |k: &str| contactline_reference::tolerances().table_2.of(k);
    for ((n, v), t) in names.iter().zip(&s).zip(&target) {
        eprintln!(
            "{n:6} {v:8.2} N  target {t:7.2} N  {:+.1} %",
            100.0 * (v - t) / t
        );
    }
    let err = |i: usize| (s[i] - target[i]) / target[i];
    assert_eq!(lost, 0.0, "contact loss {lost}");
    assert!(err(1).abs() <= tolerance("std"), "σ(0–20 Hz)");
    assert!(err(5).abs() <= tolerance("max"), "Fmax");
    assert!(err(3).abs() <= tolerance("std_0_5"), "σ(0–5 Hz)");
    assert!(err(4).abs() <= tolerance("std_5_20"), "σ(5–20 Hz)");
    // Known misses, held at their documented values (docs/validation.md baseline).
    let documented = [(0, 162.44), (2, 31.96), (6, 64.28)];
    for (i, value) in documented {
        assert!(
            (s[i] - value).abs() <= 0.03 * value,
            "{} = {} moved from the documented {value}",
            names[i],
            s[i]
        );
    }
}
