//! Explicit, reproducible per-replica seeds.
//!
//! Each replica's generator is seeded from the scene's base seed and the
//! replica's coordinates (case, point, replica index) through SplitMix64
//! mixing, so a replica's stream does not depend on which thread runs it or
//! on how many replicas run beside it.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

/// SplitMix64 finaliser: a bijective 64-bit mix with good avalanche.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of the stream at `path` below `base` (e.g. `[case, point, replica]`).
pub fn derive(base: u64, path: &[u64]) -> u64 {
    path.iter().fold(mix(base), |acc, &p| mix(acc ^ mix(p)))
}

/// The project's generator for results: PCG-64 (MCG variant), seeded explicitly.
pub(crate) type ReplicaRng = Pcg64Mcg;

/// A generator for the stream at `path` below `base`.
pub fn rng(base: u64, path: &[u64]) -> ReplicaRng {
    ReplicaRng::seed_from_u64(derive(base, path))
}

/// How seeds are derived, for summaries and the report.
pub(crate) const DERIVATION: &str = "PCG64Mcg seeded with SplitMix64 of the base seed and the job's coordinates (per target: CONVENTIONS.md, \"Seeds and determinism\"); one stream per job";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_differ_by_path_and_repeat_by_value() {
        assert_eq!(derive(1, &[2, 3]), derive(1, &[2, 3]));
        assert_ne!(derive(1, &[2, 3]), derive(1, &[3, 2]));
        assert_ne!(derive(1, &[0]), derive(2, &[0]));
    }
}
