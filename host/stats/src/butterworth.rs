//! Digital Butterworth low-/high-pass filters as cascaded biquads (second-order sections),
//! designed by the bilinear transform with frequency pre-warping, and applied forward and
//! backward (zero phase, squared magnitude response).
//!
//! Entry points: [`Butterworth::design`] (low- or high-pass, [`Pass`]), then
//! [`Butterworth::filtfilt`]. Edges are handled as in SciPy's `sosfiltfilt`: odd extension of
//! the signal at both ends and section states started at their steady state for the first sample.

use thiserror::Error;

/// Why a filter cannot be designed.
#[derive(Debug, Error, PartialEq)]
pub enum FilterDesignError {
    /// Order must be even and between 2 and 16.
    #[error("butterworth order {0} is not supported (use an even order between 2 and 16)")]
    Order(usize),
    /// The corner frequency must lie strictly between 0 and the Nyquist frequency.
    #[error("corner frequency {corner_hz} Hz is not inside (0, {nyquist_hz}) Hz")]
    Corner {
        /// Requested corner frequency, Hz.
        corner_hz: f64,
        /// Nyquist frequency of the sampling rate, Hz.
        nyquist_hz: f64,
    },
}

/// Pass direction of a Butterworth filter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pass {
    /// Passes below the corner frequency.
    Low,
    /// Passes above the corner frequency.
    High,
}

/// One biquad in transposed direct form II, normalised so that a0 = 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    /// Numerator coefficients b0, b1, b2.
    pub b: [f64; 3],
    /// Denominator coefficients a1, a2 (a0 = 1).
    pub a: [f64; 2],
}

impl Biquad {
    /// Gain at zero frequency (z = 1).
    fn dc_gain(&self) -> f64 {
        (self.b[0] + self.b[1] + self.b[2]) / (1.0 + self.a[0] + self.a[1])
    }

    /// States (z1, z2) such that a constant input `u` produces a constant output from the start.
    fn steady_state(&self, u: f64) -> [f64; 2] {
        let y = self.dc_gain() * u;
        let z2 = self.b[2] * u - self.a[1] * y;
        let z1 = self.b[1] * u - self.a[0] * y + z2;
        [z1, z2]
    }

    fn filter_in_place(&self, x: &mut [f64], state: [f64; 2]) {
        let [mut z1, mut z2] = state;
        for v in x.iter_mut() {
            let input = *v;
            let y = self.b[0] * input + z1;
            z1 = self.b[1] * input - self.a[0] * y + z2;
            z2 = self.b[2] * input - self.a[1] * y;
            *v = y;
        }
    }
}

/// A Butterworth filter of even order as a cascade of biquads.
#[derive(Debug, Clone, PartialEq)]
pub struct Butterworth {
    sections: Vec<Biquad>,
    pass: Pass,
    order: usize,
    /// tan(π f_c / f_s), the pre-warped corner.
    warped_corner: f64,
    sample_rate_hz: f64,
    corner_hz: f64,
}

impl Butterworth {
    /// Designs a `pass` filter of `order` (even) with −3 dB at `corner_hz` (single pass).
    ///
    /// # Errors
    /// [`FilterDesignError`] for an odd/unsupported order or a corner outside (0, f_s/2).
    pub fn design(
        pass: Pass,
        order: usize,
        corner_hz: f64,
        sample_rate_hz: f64,
    ) -> Result<Self, FilterDesignError> {
        if order == 0 || !order.is_multiple_of(2) || order > 16 {
            return Err(FilterDesignError::Order(order));
        }
        let nyquist_hz = 0.5 * sample_rate_hz;
        if !(corner_hz > 0.0 && corner_hz < nyquist_hz) {
            return Err(FilterDesignError::Corner {
                corner_hz,
                nyquist_hz,
            });
        }
        let k = (std::f64::consts::PI * corner_hz / sample_rate_hz).tan();
        let sections = (0..order / 2)
            .map(|i| {
                // Analog pole pair damping ζ = sin(π(2i+1)/(2N)); 1/Q = 2ζ.
                let inv_q =
                    2.0 * (std::f64::consts::PI * (2 * i + 1) as f64 / (2 * order) as f64).sin();
                let norm = 1.0 / (1.0 + k * inv_q + k * k);
                let a = [2.0 * (k * k - 1.0) * norm, (1.0 - k * inv_q + k * k) * norm];
                let b = match pass {
                    Pass::Low => [k * k * norm, 2.0 * k * k * norm, k * k * norm],
                    Pass::High => [norm, -2.0 * norm, norm],
                };
                Biquad { b, a }
            })
            .collect();
        Ok(Self {
            sections,
            pass,
            order,
            warped_corner: k,
            sample_rate_hz,
            corner_hz,
        })
    }

    /// The second-order sections.
    pub fn sections(&self) -> &[Biquad] {
        &self.sections
    }

    /// Corner frequency, Hz.
    pub fn corner_hz(&self) -> f64 {
        self.corner_hz
    }

    /// Exact magnitude of one pass at `frequency_hz`:
    /// $|H|^2 = 1/(1 + (\tan(\pi f/f_s)/\tan(\pi f_c/f_s))^{\pm 2N})$.
    /// The forward-backward filter has the square of this.
    pub fn magnitude(&self, frequency_hz: f64) -> f64 {
        let w = (std::f64::consts::PI * frequency_hz / self.sample_rate_hz).tan();
        let ratio = match self.pass {
            Pass::Low => w / self.warped_corner,
            Pass::High => self.warped_corner / w,
        };
        (1.0 / (1.0 + ratio.powi(2 * self.order as i32))).sqrt()
    }

    /// Samples of odd extension at each end: three times the longest section memory, at least
    /// SciPy's 3·(2·sections+1), never more than the signal allows.
    fn pad_length(&self, len: usize) -> usize {
        let scipy = 3 * (2 * self.sections.len() + 1);
        let memory = (3.0 * self.sample_rate_hz / self.corner_hz).ceil() as usize;
        scipy.max(memory).min(len.saturating_sub(1))
    }

    /// Filters `signal` forward and backward (zero phase). Returns a signal of the same length.
    /// A signal shorter than 2 samples is returned unchanged.
    pub fn filtfilt(&self, signal: &[f64]) -> Vec<f64> {
        let n = signal.len();
        if n < 2 {
            return signal.to_vec();
        }
        let pad = self.pad_length(n);
        let mut ext = Vec::with_capacity(n + 2 * pad);
        let first = signal[0];
        let last = signal[n - 1];
        ext.extend((1..=pad).rev().map(|i| 2.0 * first - signal[i]));
        ext.extend_from_slice(signal);
        ext.extend((1..=pad).map(|i| 2.0 * last - signal[n - 1 - i]));
        self.run_cascade(&mut ext);
        ext.reverse();
        self.run_cascade(&mut ext);
        ext.reverse();
        ext[pad..pad + n].to_vec()
    }

    fn run_cascade(&self, x: &mut [f64]) {
        for section in &self.sections {
            let state = section.steady_state(x[0]);
            section.filter_in_place(x, state);
        }
    }
}
