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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::state::Disc;
    use crate::models::edmd::thermal_wall::WallSide::{Bottom, Top};
    use crate::models::edmd::{Config, LocalTime, SimTime};

    #[test]
    fn every_hit_of_either_wall_counts_with_the_energy_the_disc_leaves_with() {
        let cfg = Config::test_box([1, 1]);
        let mut w = WallEmissions::default();
        // Each hit with the velocity the disc leaves with.
        for (species, z, v, wall, gain) in [
            (1, 0.5, [0.5, 1.0], Bottom, 1.5), // E = 2.5
            (0, 7.5, [1.0, 0.0], Top, 0.5),    // E = 0.5
            (1, 7.5, [0.0, -0.5], Top, -0.25), // E = 0.5
        ] {
            let discs = [Disc::new([1.0, z], v, species)];
            let hit = WallHit {
                i: 0,
                wall,
                gain,
                q_before: 0,
                previous_wall: -1,
            };
            w.wall_hit(
                &View::new(&cfg, &discs, LocalTime::ZERO, SimTime::ZERO),
                &hit,
            );
        }
        assert_eq!(w.emissions, [1.0, 2.0]);
        assert_eq!(w.emitted_energy, [0.5, 3.0]);
        assert_eq!(w.gain, [0.5, 1.25]);
    }
}
