//! Mean kinetic energy of each species at every sample (time series).

use crate::models::edmd::observer::{Observer, View};

/// `(time, [mean KE of a, mean KE of b])` at each sample.
#[derive(Clone, Debug)]
pub struct SpeciesEnergy {
    /// Sampling interval.
    pub interval: f64,
    /// The series.
    pub series: Vec<(f64, [f64; 2])>,
}

impl SpeciesEnergy {
    /// Samples every `interval`.
    pub fn new(interval: f64) -> Self {
        Self {
            interval,
            series: Vec::new(),
        }
    }
}

/// Mean kinetic energy per disc of each species now.
pub(crate) fn mean_energies(sim: &View<'_>) -> [f64; 2] {
    let mut e = [0.0; 2];
    let mut n = [0usize; 2];
    for (i, d) in sim.discs().iter().enumerate() {
        e[d.species as usize] += sim.kinetic(i);
        n[d.species as usize] += 1;
    }
    [e[0] / n[0] as f64, e[1] / n[1] as f64]
}

impl Observer for SpeciesEnergy {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }
    fn sample(&mut self, sim: &View<'_>) {
        self.series.push((sim.time(), mean_energies(sim)));
    }
}
