//! Profiles from exact time averages (CONVENTIONS.md, "Sampling"): a disc
//! flies in a straight line at constant kinetic energy between the events
//! that change its velocity, so the time it spends in each z-bin, and its
//! energy times that time, are integrated exactly flight by flight.

use super::ProfileSums;
use crate::models::edmd::observer::{Observer, View};

/// Time-integrated profile: per disc, the flight since its last velocity
/// change is added when the velocity is about to change again (pair
/// collision, wall hit) and, for every disc, when a run stops.
#[derive(Clone, Debug)]
pub struct TimeAverageProfile {
    /// The time integrals (`count` in disc-time units).
    pub sums: ProfileSums,
    /// Absolute time up to which each disc's flight has been added.
    since: Vec<f64>,
    /// Time covered so far (the same for every disc after a run).
    pub duration: f64,
    start: f64,
}

impl TimeAverageProfile {
    /// `bins` equal bins over the box height, integrating from `sim`'s
    /// present time on.
    pub fn new(sim: &View<'_>, bins: usize) -> Self {
        let t = sim.time();
        Self {
            sums: ProfileSums::new(sim.config().lz, bins),
            since: vec![t; sim.discs().len()],
            duration: 0.0,
            start: t,
        }
    }

    /// Adds disc `i`'s flight from its last update to now. The disc has been
    /// advanced to now and still has the flight's velocity, so the flight
    /// ends at its current position. Absolute times keep the flight lengths
    /// right across the engine's time rebases.
    #[inline]
    fn add(&mut self, sim: &View<'_>, i: usize) {
        let t = sim.time();
        let dt = t - self.since[i];
        let d = &sim.discs()[i];
        let z1 = sim.position(i)[1];
        self.sums
            .add_flight(d.species as usize, z1 - d.v[1] * dt, z1, dt, sim.kinetic(i));
        self.since[i] = t;
    }
}

impl Observer for TimeAverageProfile {
    #[inline(always)]
    fn before_velocity_change(&mut self, sim: &View<'_>, i: usize) {
        self.add(sim, i);
    }
    fn run_end(&mut self, sim: &View<'_>) {
        for i in 0..self.since.len() {
            self.add(sim, i);
        }
        self.duration = sim.time() - self.start;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::state::Disc;
    use crate::models::edmd::{Config, LocalTime, SimTime};

    #[test]
    fn the_integral_starts_when_the_profile_is_made_not_before() {
        let cfg = Config::test_box([1, 1]);
        // Disc 0 rises at 1/4 from z = 0.5 at t = 0 (E = 1/32); disc 1
        // rests at z = 6 = 3Lz/4.
        let discs = [
            Disc::new([1.0, 0.5], [0.0, 0.25], 0),
            Disc::new([3.0, 6.0], [0.0, 0.0], 1),
        ];
        let at = |t: f64| View::new(&cfg, &discs, LocalTime::new(t), SimTime::ZERO);
        // Made at t = 10, the end of a warm-up (disc 0 at z = 3).
        let mut p = TimeAverageProfile::new(&at(10.0), 8);
        // Disc 0's velocity changes at t = 12 (z = 3.5); the run ends at 13.
        p.before_velocity_change(&at(12.0), 0);
        p.run_end(&at(13.0));
        assert_eq!(p.duration, 3.0);
        assert_eq!(p.sums.count[0], [0., 0., 0., 3., 0., 0., 0., 0.]);
        assert_eq!(p.sums.energy[0][3], 3.0 / 32.0);
        assert_eq!(p.sums.count[1], [0., 0., 0., 0., 0., 0., 3., 0.]);
        assert_eq!(p.sums.bulk, [[3.0, 3.0 / 32.0], [3.0, 0.0]]);
    }
}
