//! Single-sided amplitude spectrum of a record (mean removed, no window), for the report plot.

use rustfft::{FftPlanner, num_complex::Complex64};

/// Frequencies (Hz) and amplitudes (same unit as the signal) of the single-sided spectrum.
/// A pure sine of amplitude A on an exact bin shows amplitude A.
pub fn amplitude_spectrum(signal: &[f64], sample_rate_hz: f64) -> (Vec<f64>, Vec<f64>) {
    let n = signal.len();
    if n < 2 {
        return (Vec::new(), Vec::new());
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex64> = signal
        .iter()
        .map(|&v| Complex64::new(v - mean, 0.0))
        .collect();
    FftPlanner::<f64>::new()
        .plan_fft_forward(n)
        .process(&mut buffer);
    let bins = n / 2 + 1;
    let bin_hz = sample_rate_hz / n as f64;
    let frequencies = (0..bins).map(|k| k as f64 * bin_hz).collect();
    let amplitudes = (0..bins)
        .map(|k| {
            let scale = if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
                1.0
            } else {
                2.0
            };
            scale * buffer[k].norm() / n as f64
        })
        .collect();
    (frequencies, amplitudes)
}
