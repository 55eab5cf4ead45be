//! Known-answer tests of the filters, band statistics and verdicts.

use std::f64::consts::PI;

use super::band::{Band, FilterKind, filter_band};
use super::butterworth::{Butterworth, FilterDesignError, Pass};
use super::contact::{ContactStatistics, mean_and_population_std, window_from_positions};
use super::en50367::{
    Indicators, LimitSet, Outcome, Verdict, assess, evaluate, limits, mean_force_band,
};
use super::spectrum::amplitude_spectrum;

const FS: f64 = 2000.0;

/// `seconds` of samples at FS of a sum of (amplitude, frequency) sines plus `offset`.
fn sines(offset: f64, components: &[(f64, f64)], seconds: f64) -> Vec<f64> {
    let n = (seconds * FS).round() as usize;
    (0..n)
        .map(|i| {
            let t = i as f64 / FS;
            offset
                + components
                    .iter()
                    .map(|&(a, f)| a * (2.0 * PI * f * t).sin())
                    .sum::<f64>()
        })
        .collect()
}

/// Amplitude of the component at `frequency` in `x[window]` by least squares on sin/cos
/// (exact for a whole number of periods in the window).
fn amplitude_at(x: &[f64], start: usize, end: usize, frequency: f64) -> f64 {
    let (mut s, mut c) = (0.0, 0.0);
    for (i, value) in x.iter().enumerate().take(end).skip(start) {
        let phase = 2.0 * PI * frequency * i as f64 / FS;
        s += value * phase.sin();
        c += value * phase.cos();
    }
    let n = (end - start) as f64;
    2.0 * (s * s + c * c).sqrt() / n
}

fn lp(fc: f64) -> Butterworth {
    Butterworth::design(Pass::Low, 4, fc, FS).unwrap()
}

fn hp(fc: f64) -> Butterworth {
    Butterworth::design(Pass::High, 4, fc, FS).unwrap()
}

/// Analytic 4th-order Butterworth design quantities, independent of the code under test.
#[test]
fn butterworth_single_pass_gain_is_minus_3_db_at_corner_and_unity_at_dc() {
    let filter = lp(20.0);
    assert!((filter.magnitude(20.0) - 0.5f64.sqrt()).abs() < 1e-12);
    // DC gain from the coefficients themselves: product of section gains.
    let dc: f64 = filter
        .sections()
        .iter()
        .map(|s| (s.b[0] + s.b[1] + s.b[2]) / (1.0 + s.a[0] + s.a[1]))
        .product();
    assert!((dc - 1.0).abs() < 1e-12, "dc gain {dc}");
    // Frequency response of the coefficients at 20 Hz equals the design formula.
    let w = 2.0 * PI * 20.0 / FS;
    let z = num_complex_exp(-w);
    let mut h = (1.0, 0.0);
    for s in filter.sections() {
        let num = poly(s.b[0], s.b[1], s.b[2], z);
        let den = poly(1.0, s.a[0], s.a[1], z);
        h = cmul(h, cdiv(num, den));
    }
    let mag = (h.0 * h.0 + h.1 * h.1).sqrt();
    assert!((mag - 0.5f64.sqrt()).abs() < 1e-10, "|H(20 Hz)| = {mag}");
}

fn num_complex_exp(w: f64) -> (f64, f64) {
    (w.cos(), w.sin())
}
fn cmul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn cdiv(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}
/// c0 + c1 z + c2 z², z = e^{-jω}.
fn poly(c0: f64, c1: f64, c2: f64, z: (f64, f64)) -> (f64, f64) {
    let z2 = cmul(z, z);
    (c0 + c1 * z.0 + c2 * z2.0, c1 * z.1 + c2 * z2.1)
}

#[test]
fn filtfilt_gain_at_chosen_frequencies_is_squared_design_magnitude() {
    // 20 s record, measured over 5..15 s (whole periods of every test frequency).
    for (frequency, expected) in [
        (1.0, 1.0),
        (10.0, lp(20.0).magnitude(10.0).powi(2)),
        (20.0, 0.5),
        (40.0, lp(20.0).magnitude(40.0).powi(2)),
    ] {
        let x = sines(0.0, &[(1.0, frequency)], 20.0);
        let y = lp(20.0).filtfilt(&x);
        let gain = amplitude_at(&y, 10_000, 30_000, frequency);
        assert!(
            (gain - expected).abs() < 1e-6,
            "gain at {frequency} Hz: {gain}, expected {expected}"
        );
    }
    // and the two ends of the 40 Hz expectation are really different from pass-through
    assert!(lp(20.0).magnitude(40.0).powi(2) < 0.004);
}

#[test]
fn filtfilt_keeps_a_constant_exactly_including_the_edges() {
    let x = vec![169.0; 5000];
    for filter in [lp(2.0), lp(20.0)] {
        let y = filter.filtfilt(&x);
        let worst = y.iter().map(|v| (v - 169.0).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-6, "constant distorted by {worst} N");
    }
    let y = hp(5.0).filtfilt(&x);
    assert!(y.iter().all(|v| v.abs() < 1e-9));
}

#[test]
fn filter_design_rejects_odd_order_and_corner_above_nyquist() {
    assert_eq!(
        Butterworth::design(Pass::Low, 3, 20.0, FS),
        Err(FilterDesignError::Order(3))
    );
    assert!(matches!(
        Butterworth::design(Pass::Low, 4, 1500.0, FS),
        Err(FilterDesignError::Corner { .. })
    ));
    assert!(matches!(
        filter_band(&[1.0; 10], 30.0, Band::up_to(20.0), FilterKind::BrickWall),
        Err(FilterDesignError::Corner { .. })
    ));
}

/// Window used by the statistics tests: 4..16 s of a 20 s record.
const WINDOW: std::ops::Range<usize> = 8_000..32_000;

/// (amplitude N, frequency Hz) of the sines over a 169 N mean in the statistics tests: one line
/// in every band and one above 20 Hz.
type Parts = [(f64, f64); 3];

/// Statistics with `kind` of 169 N + 30 N at 1.5 Hz + 20 N at 10 Hz + 15 N at 60 Hz (20 s).
fn three_sines_statistics(kind: FilterKind) -> (Parts, ContactStatistics) {
    let parts = [(30.0, 1.5), (20.0, 10.0), (15.0, 60.0)];
    let force = sines(169.0, &parts, 20.0);
    let stats = ContactStatistics::compute(&force, FS, WINDOW, kind, None).unwrap();
    (parts, stats)
}

#[test]
fn sines_in_and_out_of_band_give_exact_butterworth_sigmas() {
    let (parts, stats) = three_sines_statistics(FilterKind::Butterworth);
    let sigma = |gain: &dyn Fn(f64) -> f64| {
        (parts
            .iter()
            .map(|&(a, f)| (a * gain(f)).powi(2) / 2.0)
            .sum::<f64>())
        .sqrt()
    };
    let g20 = |f: f64| lp(20.0).magnitude(f).powi(2);
    let g2 = |f: f64| lp(2.0).magnitude(f).powi(2);
    let g5 = |f: f64| lp(5.0).magnitude(f).powi(2);
    let g5_20 = |f: f64| hp(5.0).magnitude(f).powi(2) * g20(f);
    let expected = [
        ("std", stats.std, sigma(&g20)),
        ("std_0_2", stats.std_0_2, sigma(&g2)),
        ("std_0_5", stats.std_0_5, sigma(&g5)),
        ("std_5_20", stats.std_5_20, sigma(&g5_20)),
    ];
    for (name, got, want) in expected {
        assert!((got - want).abs() < 1e-3 * want, "{name}: {got} vs {want}");
    }
    // The 1.5 Hz line sits close to the 2 Hz edge: σ(0–2) is clearly below 30/√2.
    assert!(stats.std_0_2 < 0.97 * 30.0 / 2f64.sqrt());
    assert!((stats.mean - 169.0).abs() < 1e-6);
    assert!((stats.stat_max - (stats.mean + 3.0 * stats.std)).abs() < 1e-12);
    assert!((stats.stat_min - (stats.mean - 3.0 * stats.std)).abs() < 1e-12);
    assert_eq!(stats.loss_of_contact, 0.0);
}

#[test]
fn brick_wall_sigmas_are_exact_for_whole_period_sines() {
    let (_, stats) = three_sines_statistics(FilterKind::BrickWall);
    let r2 = 2f64.sqrt();
    let both = (30.0f64.powi(2) / 2.0 + 20.0f64.powi(2) / 2.0).sqrt();
    for (name, got, want) in [
        ("std", stats.std, both),
        ("std_0_2", stats.std_0_2, 30.0 / r2),
        ("std_0_5", stats.std_0_5, 30.0 / r2),
        ("std_5_20", stats.std_5_20, 20.0 / r2),
    ] {
        assert!((got - want).abs() < 1e-9, "{name}: {got} vs {want}");
    }
    // actual extremes of 169 + 30 sin(1.5·2πt) + 20 sin(10·2πt) lie inside ±50 N and near it
    assert!(
        stats.max < 219.0 + 1e-9 && stats.max > 215.0,
        "max {}",
        stats.max
    );
    assert!(
        stats.min > 119.0 - 1e-9 && stats.min < 123.0,
        "min {}",
        stats.min
    );
}

#[test]
fn constant_force_has_zero_sigma_and_no_loss_of_contact() {
    let force = vec![120.0; 40_000];
    for kind in [FilterKind::Butterworth, FilterKind::BrickWall] {
        let stats = ContactStatistics::compute(&force, FS, WINDOW, kind, Some(0.05)).unwrap();
        assert!((stats.mean - 120.0).abs() < 1e-9);
        for s in [stats.std, stats.std_0_2, stats.std_0_5, stats.std_5_20] {
            assert!(s < 1e-9, "{kind:?}: sigma {s}");
        }
        assert!((stats.max - 120.0).abs() < 1e-9 && (stats.min - 120.0).abs() < 1e-9);
        assert_eq!(stats.loss_of_contact, 0.0);
        assert_eq!(stats.max_support_uplift, Some(0.05));
    }
}

#[test]
fn loss_of_contact_is_counted_on_the_unfiltered_force() {
    // Every 4th sample is a zero-force sample: exactly 25 %, although the 20 Hz filter hides it
    // (its mean is 7.5 N and its filtered minimum stays positive).
    let force: Vec<f64> = (0..40_000)
        .map(|i| if i % 4 == 0 { 0.0 } else { 10.0 })
        .collect();
    let stats =
        ContactStatistics::compute(&force, FS, WINDOW, FilterKind::Butterworth, None).unwrap();
    assert_eq!(stats.loss_of_contact, 0.25);
    assert!(stats.min > 0.0, "filtered min {}", stats.min);
    // A sine with offset: F <= 0 where sin <= -1/2, a third of each period.
    let force = sines(50.0, &[(100.0, 1.0)], 20.0);
    let stats =
        ContactStatistics::compute(&force, FS, WINDOW, FilterKind::Butterworth, None).unwrap();
    assert!(
        (stats.loss_of_contact - 1.0 / 3.0).abs() < 1.0 / 2000.0,
        "{}",
        stats.loss_of_contact
    );
}

#[test]
fn statistics_reject_empty_window_and_nan() {
    let mut force = vec![100.0; 1000];
    assert!(ContactStatistics::compute(&force, FS, 10..10, FilterKind::Butterworth, None).is_err());
    assert!(
        ContactStatistics::compute(&force, FS, 0..2000, FilterKind::Butterworth, None).is_err()
    );
    force[500] = f64::NAN;
    let err =
        ContactStatistics::compute(&force, FS, 0..1000, FilterKind::Butterworth, None).unwrap_err();
    assert_eq!(
        err.to_string(),
        "contact force sample 500 is not finite (NaN)"
    );
}

#[test]
fn population_std_divides_by_n() {
    let (mean, std) = mean_and_population_std(&[1.0, 3.0]);
    assert_eq!((mean, std), (2.0, 1.0));
}

#[test]
fn window_from_positions_selects_half_open_interval() {
    let x: Vec<f64> = (0..100).map(|i| i as f64).collect();
    assert_eq!(window_from_positions(&x, 10.0, 20.0), 10..20);
    assert_eq!(window_from_positions(&x, 10.5, 20.5), 11..21);
    assert_eq!(window_from_positions(&x, 200.0, 300.0), 100..100);
}

#[test]
fn spectrum_shows_sine_amplitude_on_its_bin() {
    let x = sines(5.0, &[(3.0, 10.0), (1.0, 25.0)], 2.0);
    let (f, a) = amplitude_spectrum(&x, FS);
    let at = |hz: f64| a[(hz / (f[1] - f[0])).round() as usize];
    assert!((at(10.0) - 3.0).abs() < 1e-9);
    assert!((at(25.0) - 1.0).abs() < 1e-9);
    assert!(at(0.0).abs() < 1e-9, "mean removed");
}

fn seed_table_2_stats(uplift: Option<f64>) -> ContactStatistics {
    let table = &contactline_reference::seed().table_2;
    let (mean, std) = (table.value("mean"), table.value("std"));
    ContactStatistics {
        mean,
        std,
        std_0_2: table.value("std_0_2"),
        std_0_5: table.value("std_0_5"),
        std_5_20: table.value("std_5_20"),
        stat_max: mean + 3.0 * std,
        stat_min: mean - 3.0 * std,
        max: table.value("max"),
        min: table.value("min"),
        loss_of_contact: 0.0,
        max_support_uplift: uplift,
        filtered: Vec::new(),
    }
}

#[test]
fn en50367_band_at_320_kmh_matches_reference_values() {
    let (lower, upper) = mean_force_band(320.0).unwrap();
    assert!((lower - 108.128).abs() < 1e-9 && (upper - 169.328).abs() < 1e-9);
    assert!(mean_force_band(200.0).is_none());
}

#[test]
fn en50367_verdict_on_seed_table_2_passes_and_fails_where_it_should() {
    let verdict = assess(&seed_table_2_stats(Some(0.060)), 320.0);
    assert!(verdict.pass, "{verdict:#?}");
    assert_eq!(verdict.checks.len(), 5);
    // Fm above the upper curve at 320 km/h fails the mean-force check only.
    let mut high = seed_table_2_stats(Some(0.060));
    high.mean = 170.0;
    let verdict = assess(&high, 320.0);
    assert!(!verdict.pass);
    assert_eq!(verdict.checks[0].outcome, Outcome::Fail);
    assert!(verdict.checks[1..].iter().all(|c| c.pass));
    // Negative statistical minimum, 351 N maximum, 150 mm uplift each fail.
    let mut bad = seed_table_2_stats(Some(0.150));
    bad.stat_min = -1.0;
    bad.max = 351.0;
    let verdict = assess(&bad, 320.0);
    assert_eq!(
        ids_with(&verdict, Outcome::Fail),
        ["statistical_min", "actual_max", "support_uplift"]
    );
    // Missing uplift and speeds above 350 km/h are not evaluated, and then the verdict is no pass.
    let verdict = assess(&seed_table_2_stats(None), 380.0);
    assert!(!verdict.pass);
    assert_eq!(
        ids_with(&verdict, Outcome::NotEvaluated),
        ["statistical_max", "actual_max", "support_uplift"]
    );
}

/// Ids of the checks of `verdict` with `outcome`, in order.
fn ids_with(verdict: &Verdict, outcome: Outcome) -> Vec<&'static str> {
    verdict
        .checks
        .iter()
        .filter(|c| c.outcome == outcome)
        .map(|c| c.id)
        .collect()
}

#[test]
fn a_limit_set_checks_strictly_and_leaves_missing_limits_and_values_unevaluated() {
    let set = LimitSet {
        mean_force: Some((100.0, 200.0)),
        statistical_min_above: Some(0.0),
        actual_min_above: Some(10.0),
        support_uplift_below: Some(0.15),
        ..LimitSet::default()
    };
    let outcomes = evaluate(
        &set,
        &Indicators {
            mean: Some(200.0),
            statistical_min: Some(1e-9),
            statistical_max: Some(1e6),
            actual_min: None,
            support_uplift: Some(0.1),
            ..Indicators::default()
        },
    );
    // The mean on the upper limit fails (strict); no limit, or no value: not evaluated.
    assert_eq!(outcomes.mean_force, Outcome::Fail);
    assert_eq!(outcomes.statistical_min, Outcome::Pass);
    assert_eq!(outcomes.statistical_max, Outcome::NotEvaluated);
    assert_eq!(outcomes.actual_min, Outcome::NotEvaluated);
    assert_eq!(outcomes.support_uplift, Outcome::Pass);
    // EN 50367's own set: the maxima only up to 350 km/h, the mean band only above 200 km/h.
    assert_eq!(limits(320.0).statistical_max_below, Some(350.0));
    assert_eq!(limits(378.0).actual_max_below, None);
    assert_eq!(limits(200.0).mean_force, None);
    assert_eq!(limits(320.0).actual_min_above, None);
}
