//! Ideal ("brick-wall") band filter by FFT: transform the whole record, zero every bin whose
//! frequency lies outside the band, transform back.
//!
//! A bin at frequency f = k·f_s/N (k folded to |k| ≤ N/2) is kept when `low_hz ≤ f ≤ high_hz`,
//! so a band starting at 0 keeps the mean. The record is treated as periodic: no window, no
//! padding; the analysis window should keep clear of both ends.

use rustfft::{FftPlanner, num_complex::Complex64};

/// Keeps the frequency content of `signal` inside `[low_hz, high_hz]`.
pub fn band_pass(signal: &[f64], sample_rate_hz: f64, low_hz: f64, high_hz: f64) -> Vec<f64> {
    let n = signal.len();
    if n == 0 {
        return Vec::new();
    }
    let mut planner = FftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(n);
    let inverse = planner.plan_fft_inverse(n);
    let mut spectrum: Vec<Complex64> = signal.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    forward.process(&mut spectrum);
    let bin_hz = sample_rate_hz / n as f64;
    for (k, value) in spectrum.iter_mut().enumerate() {
        let folded = k.min(n - k) as f64;
        let frequency = folded * bin_hz;
        if frequency < low_hz || frequency > high_hz {
            *value = Complex64::new(0.0, 0.0);
        }
    }
    inverse.process(&mut spectrum);
    spectrum.iter().map(|c| c.re / n as f64).collect()
}
