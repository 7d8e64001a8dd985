//! Profiles in z-bins from snapshots: number and kinetic energy of each
//! species per bin, and the pooled bulk sums over the central half of the
//! box, with the collision counts q of the discs there (PHYSICS.md,
//! "Observables", "collision count q").

use super::Observer;
use crate::models::edmd::Edmd;

/// Snapshot sums per z-bin and species.
#[derive(Clone, Debug)]
pub struct Profile {
    /// Sampling interval.
    pub interval: f64,
    /// Box height.
    pub lz: f64,
    /// Discs found in each bin, `count[s][bin]`, summed over samples.
    pub count: [Vec<f64>; 2],
    /// Kinetic energy in each bin, `energy[s][bin]`, summed over samples.
    pub energy: [Vec<f64>; 2],
    /// Discs and energy with Lz/4 <= z <= 3Lz/4, `[count, energy]` per species.
    pub bulk: [[f64; 2]; 2],
    /// Discs with Lz/4 <= z <= 3Lz/4 that have touched a wall, and the sum
    /// of their collision counts q, `[count, q]` per species (discs yet to
    /// touch a wall have no q, as in [`super::QStats`]).
    pub bulk_q: [[f64; 2]; 2],
    /// Samples taken.
    pub samples: u64,
}

impl Profile {
    /// `bins` equal bins over [0, lz], sampled every `interval`.
    pub fn new(lz: f64, bins: usize, interval: f64) -> Self {
        Self {
            interval,
            lz,
            count: [vec![0.0; bins], vec![0.0; bins]],
            energy: [vec![0.0; bins], vec![0.0; bins]],
            bulk: [[0.0; 2]; 2],
            bulk_q: [[0.0; 2]; 2],
            samples: 0,
        }
    }

    /// Number of bins.
    pub fn bins(&self) -> usize {
        self.count[0].len()
    }

    /// Bin centres.
    pub fn centres(&self) -> Vec<f64> {
        let w = self.lz / self.bins() as f64;
        (0..self.bins()).map(|k| (k as f64 + 0.5) * w).collect()
    }
}

impl Observer for Profile {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }
    fn sample(&mut self, sim: &Edmd) {
        let nb = self.bins();
        for (i, d) in sim.discs().iter().enumerate() {
            let z = sim.position(i)[1];
            let s = d.species as usize;
            let k = ((z / self.lz * nb as f64) as usize).min(nb - 1);
            let e = sim.kinetic(i);
            self.count[s][k] += 1.0;
            self.energy[s][k] += e;
            if (0.25 * self.lz..=0.75 * self.lz).contains(&z) {
                self.bulk[s][0] += 1.0;
                self.bulk[s][1] += e;
                if d.last_wall >= 0 {
                    self.bulk_q[s][0] += 1.0;
                    self.bulk_q[s][1] += f64::from(d.q);
                }
            }
        }
        self.samples += 1;
    }
}
