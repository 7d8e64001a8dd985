//! Histogram of scaled velocity components, per species, from snapshots.

use crate::models::edmd::observer::{Observer, View};

/// Counts of `u = v_c / sqrt(T / m_s)` (both components c) in equal bins
/// over `[-range, range]`; values outside fall in the end bins' tallies `outside`.
#[derive(Clone, Debug)]
pub struct VelocityHistogram {
    /// Sampling interval.
    pub interval: f64,
    /// Reference temperature (per degree of freedom).
    pub temperature: f64,
    /// Half-width of the histogram in units of sqrt(T/m).
    pub range: f64,
    /// `counts[s][bin]`.
    pub counts: [Vec<u64>; 2],
    /// Values beyond the range, per species.
    pub outside: [u64; 2],
}

impl VelocityHistogram {
    /// `bins` bins over `[-range, range]` in units of sqrt(T/m).
    pub fn new(temperature: f64, range: f64, bins: usize, interval: f64) -> Self {
        Self {
            interval,
            temperature,
            range,
            counts: [vec![0; bins], vec![0; bins]],
            outside: [0; 2],
        }
    }

    /// Bin edges.
    pub fn edges(&self) -> Vec<f64> {
        let nb = self.counts[0].len();
        (0..=nb)
            .map(|k| -self.range + 2.0 * self.range * k as f64 / nb as f64)
            .collect()
    }
}

impl Observer for VelocityHistogram {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }
    fn sample(&mut self, sim: &View<'_>) {
        let nb = self.counts[0].len();
        for d in sim.discs() {
            let s = d.species as usize;
            let scale = (self.temperature / sim.config().mass[s]).sqrt();
            for c in d.v {
                let u = (c / scale + self.range) / (2.0 * self.range) * nb as f64;
                if u >= 0.0 && u < nb as f64 {
                    self.counts[s][u as usize] += 1;
                } else {
                    self.outside[s] += 1;
                }
            }
        }
    }
}
