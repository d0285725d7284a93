//! Latency percentiles of the loop.

use serde::Serialize;

/// Percentiles of the loop's latency, receive → send [µs].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Latency {
    /// Median.
    pub p50_us: f64,
    /// 99th percentile.
    pub p99_us: f64,
    /// 99.9th percentile.
    pub p999_us: f64,
    /// Largest.
    pub max_us: f64,
    /// Samples.
    pub samples: usize,
}

impl Latency {
    /// From samples [s], nearest-rank percentiles (sorts them in place).
    pub fn of(samples: &mut [f64]) -> Self {
        if samples.is_empty() {
            return Self::default();
        }
        samples.sort_by(f64::total_cmp);
        let rank = |p: f64| {
            let i = ((p * samples.len() as f64).ceil() as usize).clamp(1, samples.len());
            1e6 * samples[i - 1]
        };
        Self {
            p50_us: rank(0.5),
            p99_us: rank(0.99),
            p999_us: rank(0.999),
            max_us: 1e6 * samples[samples.len() - 1],
            samples: samples.len(),
        }
    }
}

/// The non-zero counts with their words, in the order given: "249 repeated, 1 clock jump"
/// ("" when all are zero).
pub fn counts(items: &[(u64, &str)]) -> String {
    let parts: Vec<String> = items
        .iter()
        .filter(|(n, _)| *n > 0)
        .map(|(n, w)| format!("{n} {w}"))
        .collect();
    parts.join(", ")
}
