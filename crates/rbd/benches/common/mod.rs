//! Shared by the benchmarks: deterministic pseudo-random joint vectors.

use nalgebra::DVector;

/// `count` vectors of `n` entries in [−2, 2) from a linear-congruential sequence seeded by
/// `seed`: deterministic, no extra dependency.
pub fn states(n: usize, count: usize, mut s: u64) -> Vec<DVector<f64>> {
    (0..count)
        .map(|_| {
            DVector::from_fn(n, |_, _| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((s >> 11) as f64 / (1u64 << 53) as f64) * 4.0 - 2.0
            })
        })
        .collect()
}
