//! The wall time of every doStep call of one instance. A real-time rig needs every step on
//! time, not the mean, so the summary gives the median, the 99th and 99.9th percentiles and
//! the longest step (nearest-rank percentiles of the recorded calls).

use std::time::Duration;

use serde::{Deserialize, Serialize};

/// Every doStep call's wall time, in nanoseconds, in call order.
#[derive(Debug, Clone, Default)]
pub struct StepTimes {
    nanos: Vec<u64>,
}

/// Percentiles of the recorded step times, in seconds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepTimeSummary {
    /// doStep calls recorded (a rollback's repeated steps included).
    pub steps: usize,
    /// Median.
    pub p50_s: f64,
    /// 99th percentile.
    pub p99_s: f64,
    /// 99.9th percentile.
    pub p99_9_s: f64,
    /// Longest call.
    pub max_s: f64,
    /// Mean.
    pub mean_s: f64,
}

impl StepTimes {
    /// Records one call.
    pub fn record(&mut self, elapsed: Duration) {
        self.nanos
            .push(u64::try_from(elapsed.as_nanos()).unwrap_or(u64::MAX));
    }

    /// The summary, or None before the first call.
    pub fn summary(&self) -> Option<StepTimeSummary> {
        if self.nanos.is_empty() {
            return None;
        }
        let mut sorted = self.nanos.clone();
        sorted.sort_unstable();
        let seconds = |nanos: u64| nanos as f64 * 1e-9;
        let rank = |p: f64| {
            // Nearest rank: the smallest value with at least p of the calls at or below it.
            let k = (p * sorted.len() as f64).ceil() as usize;
            seconds(sorted[k.clamp(1, sorted.len()) - 1])
        };
        let total: f64 = sorted.iter().map(|&n| n as f64).sum();
        Some(StepTimeSummary {
            steps: sorted.len(),
            p50_s: rank(0.50),
            p99_s: rank(0.99),
            p99_9_s: rank(0.999),
            max_s: seconds(*sorted.last().expect("not empty")),
            mean_s: total * 1e-9 / sorted.len() as f64,
        })
    }
}

impl std::fmt::Display for StepTimeSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ms = |s: f64| s * 1e3;
        write!(
            f,
            "p50 {:.3} ms, p99 {:.3} ms, p99.9 {:.3} ms, max {:.3} ms (mean {:.3} ms over {} calls)",
            ms(self.p50_s),
            ms(self.p99_s),
            ms(self.p99_9_s),
            ms(self.max_s),
            ms(self.mean_s),
            self.steps
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_are_the_nearest_ranks_of_the_recorded_calls() {
        let mut times = StepTimes::default();
        assert_eq!(times.summary(), None);
        // 1000 calls of 1..=1000 µs in scrambled order.
        for k in 0..1000u64 {
            times.record(Duration::from_micros((k * 617) % 1000 + 1));
        }
        let s = times.summary().unwrap();
        assert_eq!(s.steps, 1000);
        assert!((s.p50_s - 500e-6).abs() < 1e-12, "{s:?}");
        assert!((s.p99_s - 990e-6).abs() < 1e-12, "{s:?}");
        assert!((s.p99_9_s - 999e-6).abs() < 1e-12, "{s:?}");
        assert!((s.max_s - 1000e-6).abs() < 1e-12, "{s:?}");
        assert!((s.mean_s - 500.5e-6).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn one_call_is_every_percentile() {
        let mut times = StepTimes::default();
        times.record(Duration::from_millis(3));
        let s = times.summary().unwrap();
        assert_eq!((s.p50_s, s.p99_9_s, s.max_s), (3e-3, 3e-3, 3e-3));
    }
}
