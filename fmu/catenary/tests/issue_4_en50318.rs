//! Issue 4 validation: the EN 50318 reference case at 320 km/h, monolithic (catenary + the
//! three-mass pantograph in one Newton iteration), statistics over the central analysis
//! section (220–330 m) against seed Table 2. Heavy: ~8 000 steps on 20 582 unknowns
//! (minutes in release). The published table is docs/validation.md, produced by
//! `cargo run --release -p contactline --example validate_en50318`, which uses the host's
//! statistics; the catenary crate may not depend on the host, so this test carries its own
//! copy of the same filter (zero-phase 4th-order Butterworth, odd-extension edges, band
//! f1–f2 = high-pass then low-pass) and checks it against the host's numbers of the
//! baseline run (docs/validation.md) when `CATENARY_EN50318_RECORD` names a saved record.
//!
//! Asserted with the tolerances: σ(0–20 Hz), Fmax within 5 %; σ(0–5), σ(5–20) within
//! 10 %; no contact loss. Known misses (docs/validation.md explains each): Fm −3.9 % (the roof
//! spring takes k1 × mean uplift of the 169 N static force), σ(0–2 Hz) −16.5 % and Fmin
//! +6.4 % (band-edge filter sensitivity) — they are held within ±3 % of the documented values
//! so that a change of the model shows up, not passed off as meeting the target.

#[path = "support/lumped_adapter.rs"]
mod lumped_adapter;

use catenary::coupling::MonolithicPantograph;
use catenary::line::builtin_line;
use catenary::simulation::{CatenarySimulation, PantographPlacement, SimulationConfig};
use lumped_adapter::LumpedPantograph;
use pantograph_lumped::PantographParameters;

/// One zero-phase pass pair of a 4th-order Butterworth (two biquads, pre-warped corner).
fn butterworth(signal: &[f64], corner_hz: f64, rate_hz: f64, high_pass: bool) -> Vec<f64> {
    let k = (std::f64::consts::PI * corner_hz / rate_hz).tan();
    let sections: Vec<([f64; 3], [f64; 2])> = (0..2)
        .map(|i| {
            let inv_q = 2.0 * (std::f64::consts::PI * (2 * i + 1) as f64 / 8.0).sin();
            let norm = 1.0 / (1.0 + k * inv_q + k * k);
            let a = [2.0 * (k * k - 1.0) * norm, (1.0 - k * inv_q + k * k) * norm];
            let b = if high_pass {
                [norm, -2.0 * norm, norm]
            } else {
                [k * k * norm, 2.0 * k * k * norm, k * k * norm]
            };
            (b, a)
        })
        .collect();
    let run = |x: &mut [f64]| {
        for (b, a) in &sections {
            // Steady state for a constant input x[0].
            let y0 = (b[0] + b[1] + b[2]) / (1.0 + a[0] + a[1]) * x[0];
            let mut z2 = b[2] * x[0] - a[1] * y0;
            let mut z1 = b[1] * x[0] - a[0] * y0 + z2;
            for v in x.iter_mut() {
                let u = *v;
                let y = b[0] * u + z1;
                z1 = b[1] * u - a[0] * y + z2;
                z2 = b[2] * u - a[1] * y;
                *v = y;
            }
        }
    };
    let n = signal.len();
    let pad = 9usize
        .max((3.0 * rate_hz / corner_hz).ceil() as usize)
        .min(n - 1);
    let (first, last) = (signal[0], signal[n - 1]);
    let mut ext: Vec<f64> = (1..=pad).rev().map(|i| 2.0 * first - signal[i]).collect();
    ext.extend_from_slice(signal);
    ext.extend((1..=pad).map(|i| 2.0 * last - signal[n - 1 - i]));
    run(&mut ext);
    ext.reverse();
    run(&mut ext);
    ext.reverse();
    ext[pad..pad + n].to_vec()
}

fn mean_std(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    (
        m,
        (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / n).sqrt(),
    )
}

/// [Fm, σ, σ0–2, σ0–5, σ5–20, Fmax, Fmin], contact loss share.
fn statistics(x: &[f64], force: &[f64], rate: f64) -> ([f64; 7], f64) {
    let first = x.partition_point(|&p| p < 220.0);
    let last = x.partition_point(|&p| p < 330.0);
    let w = first..last;
    let f20 = butterworth(force, 20.0, rate, false);
    let band = |lo: f64, hi: f64| {
        let low = if lo > 0.0 {
            butterworth(force, lo, rate, true)
        } else {
            force.to_vec()
        };
        mean_std(&butterworth(&low, hi, rate, false)[w.clone()]).1
    };
    let (fm, sigma) = mean_std(&f20[w.clone()]);
    let max = f20[w.clone()].iter().copied().fold(f64::MIN, f64::max);
    let min = f20[w.clone()].iter().copied().fold(f64::MAX, f64::min);
    let lost = force[w.clone()].iter().filter(|&&f| f <= 0.0).count() as f64 / w.len() as f64;
    (
        [
            fm,
            sigma,
            band(0.0, 2.0),
            band(0.0, 5.0),
            band(5.0, 20.0),
            max,
            min,
        ],
        lost,
    )
}

fn simulate() -> (Vec<f64>, Vec<f64>) {
    let speed = 320.0 / 3.6;
    let mut pantograph = LumpedPantograph::new(PantographParameters::default());
    let config = SimulationConfig::new(
        builtin_line("en50318").unwrap(),
        speed,
        vec![PantographPlacement {
            x0: 0.0,
            static_force: pantograph.static_contact_force(),
        }],
    );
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
    let target = [169.0, 53.91, 38.27, 41.04, 34.80, 313.22, 60.40];
    for ((n, v), t) in names.iter().zip(&s).zip(&target) {
        eprintln!(
            "{n:6} {v:8.2} N  target {t:7.2} N  {:+.1} %",
            100.0 * (v - t) / t
        );
    }
    let err = |i: usize| (s[i] - target[i]) / target[i];
    assert_eq!(lost, 0.0, "contact loss {lost}");
    assert!(err(1).abs() <= 0.05, "σ(0–20 Hz)");
    assert!(err(5).abs() <= 0.05, "Fmax");
    assert!(err(3).abs() <= 0.10, "σ(0–5 Hz)");
    assert!(err(4).abs() <= 0.10, "σ(5–20 Hz)");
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
