//! Moments of the velocity components, per species, from snapshots: what
//! a Maxwellian check needs beside a histogram (CONVENTIONS.md,
//! "Independent checks").

use crate::models::edmd::observer::{Observer, View};

/// Sums over snapshots of `v_c^2` and `v_c^4` of both components `c` of
/// every disc, per species: `sums[s] = [count, sum v^2, sum v^4]`, the
/// count being one per component. For a Maxwellian at temperature `T`,
/// `<v_c^2> = T/m_s` and `<v_c^4> = 3 <v_c^2>^2`.
#[derive(Clone, Debug)]
pub struct VelocityMoments {
    /// Sampling interval.
    pub interval: f64,
    /// `[count, sum v_c^2, sum v_c^4]` per species.
    pub sums: [[f64; 3]; 2],
}

impl VelocityMoments {
    /// Samples every `interval`.
    pub fn new(interval: f64) -> Self {
        Self {
            interval,
            sums: [[0.0; 3]; 2],
        }
    }
}

impl Observer for VelocityMoments {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }
    fn sample(&mut self, sim: &View<'_>) {
        for d in sim.discs() {
            let s = &mut self.sums[d.species as usize];
            for c in d.v {
                let c2 = c * c;
                s[0] += 1.0;
                s[1] += c2;
                s[2] += c2 * c2;
            }
        }
    }
}
