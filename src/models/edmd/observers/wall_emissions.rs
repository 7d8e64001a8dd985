//! What the thermal walls emit, per species: the number of emissions, the
//! kinetic energy the discs leave with, and the net energy the walls put in
//! (CONVENTIONS.md, "Thermal walls").

use crate::models::edmd::observer::{Observer, View, WallHit};

/// Sums over the wall hits of a run, `[a, b]`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WallEmissions {
    /// Emissions (wall hits).
    pub emissions: [f64; 2],
    /// Kinetic energy of the discs as they leave a wall.
    pub emitted_energy: [f64; 2],
    /// Net energy the walls put in (emitted minus brought in).
    pub gain: [f64; 2],
}

impl Observer for WallEmissions {
    fn wall_hit(&mut self, sim: &View<'_>, w: &WallHit) {
        let s = sim.discs()[w.i].species as usize;
        self.emissions[s] += 1.0;
        self.emitted_energy[s] += sim.kinetic(w.i);
        self.gain[s] += w.gain;
    }
}
