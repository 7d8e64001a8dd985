//! Statistics conditioned on the collision count q since the last wall hit
//! (CONVENTIONS.md, "gamma(q) and the wall-to-wall subset", "P(l | q range)").

use crate::models::edmd::observer::{Observer, View, WallHit};

/// Snapshot sums by q, for all discs and for wall-to-wall flights, and the
/// distribution of the distance l from the last wall for ranges of q.
#[derive(Clone, Debug)]
pub struct QStats {
    /// Sampling interval.
    pub interval: f64,
    /// Largest q kept; larger counts are pooled into the last bin.
    pub q_max: usize,
    /// `[count, energy]` by species and q, all discs that have touched a wall.
    pub all: [Vec<[f64; 2]>; 2],
    /// The same for samples of flights that ended at the opposite wall.
    pub wall_to_wall: [Vec<[f64; 2]>; 2],
    /// Bounds of the q ranges of the P(l) histograms: range k is
    /// `q_ranges[k] <= q < q_ranges[k + 1]`.
    pub q_ranges: Vec<u32>,
    /// Width of the l bins.
    pub l_bin: f64,
    /// `l_hist[k][bin]`: counts of l for q range k.
    pub l_hist: Vec<Vec<f64>>,
    /// Per disc, the samples of its current flight: (species, q, energy).
    pending: Vec<Vec<(u8, u32, f64)>>,
}

impl QStats {
    /// Sums for q up to `q_max`, P(l) in bins of `l_bin` up to `l_max` for the
    /// q ranges bounded by `q_ranges`, snapshots every `interval`.
    pub fn new(
        n_discs: usize,
        q_max: usize,
        q_ranges: Vec<u32>,
        l_bin: f64,
        l_max: f64,
        interval: f64,
    ) -> Self {
        let nl = (l_max / l_bin).ceil() as usize;
        Self {
            interval,
            q_max,
            all: [vec![[0.0; 2]; q_max + 1], vec![[0.0; 2]; q_max + 1]],
            wall_to_wall: [vec![[0.0; 2]; q_max + 1], vec![[0.0; 2]; q_max + 1]],
            l_hist: vec![vec![0.0; nl]; q_ranges.len().saturating_sub(1)],
            q_ranges,
            l_bin,
            pending: vec![Vec::new(); n_discs],
        }
    }

    /// The sums so far, leaving this observer with zero sums but its open
    /// flights: a window observed in parts (the two halves of Fig. 3's)
    /// then counts a flight that crosses from one part into the next, all
    /// its samples, in the part where it ends, exactly as one observer of
    /// the whole window would. The sums returned hold no open flights.
    pub fn take_sums(&mut self) -> Self {
        let zero = |sums: &mut [Vec<[f64; 2]>; 2]| {
            let z = [0, 1].map(|s| vec![[0.0; 2]; sums[s].len()]);
            std::mem::replace(sums, z)
        };
        let l_zero = self.l_hist.iter().map(|h| vec![0.0; h.len()]).collect();
        Self {
            interval: self.interval,
            q_max: self.q_max,
            all: zero(&mut self.all),
            wall_to_wall: zero(&mut self.wall_to_wall),
            q_ranges: self.q_ranges.clone(),
            l_bin: self.l_bin,
            l_hist: std::mem::replace(&mut self.l_hist, l_zero),
            pending: vec![Vec::new(); self.pending.len()],
        }
    }

    /// Pooled `[count, energy]` of species `s` over `lo <= q <= hi`.
    pub fn pooled(sums: &[Vec<[f64; 2]>; 2], s: usize, lo: usize, hi: usize) -> [f64; 2] {
        sums[s][lo..=hi.min(sums[s].len() - 1)]
            .iter()
            .fold([0.0; 2], |a, b| [a[0] + b[0], a[1] + b[1]])
    }
}

impl Observer for QStats {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }

    fn wall_hit(&mut self, _sim: &View<'_>, w: &WallHit) {
        let flight = std::mem::take(&mut self.pending[w.i]);
        // A flight counts for the subset only if it started at one wall and
        // ended at the other.
        if w.previous_wall >= 0 && w.previous_wall != w.wall.number() {
            for (s, q, e) in &flight {
                let b = &mut self.wall_to_wall[*s as usize][(*q as usize).min(self.q_max)];
                b[0] += 1.0;
                b[1] += e;
            }
        }
        let mut reuse = flight;
        reuse.clear();
        self.pending[w.i] = reuse;
    }

    fn sample(&mut self, sim: &View<'_>) {
        let lz = sim.config().lz;
        for (i, d) in sim.discs().iter().enumerate() {
            if d.last_wall < 0 {
                continue;
            }
            let s = d.species as usize;
            let e = sim.kinetic(i);
            let b = &mut self.all[s][(d.q as usize).min(self.q_max)];
            b[0] += 1.0;
            b[1] += e;
            self.pending[i].push((d.species, d.q, e));
            let z = sim.position(i)[1];
            let l = if d.last_wall == 0 { z } else { lz - z };
            if let Some(k) = self
                .q_ranges
                .windows(2)
                .position(|r| r[0] <= d.q && d.q < r[1])
            {
                let bin = ((l / self.l_bin) as usize).min(self.l_hist[k].len() - 1);
                self.l_hist[k][bin] += 1.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::state::Disc;
    use crate::models::edmd::thermal_wall::WallSide::{self, Bottom, Top};
    use crate::models::edmd::{Config, LocalTime, SimTime};

    /// An 8 x 8 box, masses [1, 4], so that the hand-set velocities below
    /// give dyadic energies.
    fn config() -> Config {
        Config::test_box([2, 2])
    }

    /// A disc at height `z` with velocity `v`, its count `q` and the wall it
    /// last touched, as the engine would leave it.
    fn disc(species: u8, z: f64, v: [f64; 2], q: u32, last_wall: i8) -> Disc {
        let mut d = Disc::new([1.0 + 2.0 * f64::from(species), z], v, species);
        d.q = q;
        d.last_wall = last_wall;
        d
    }

    fn sample(obs: &mut QStats, cfg: &Config, discs: &[Disc]) {
        obs.sample(&View::new(cfg, discs, LocalTime::ZERO, SimTime::ZERO));
    }

    fn hit(obs: &mut QStats, cfg: &Config, discs: &[Disc], i: usize, wall: WallSide, previous: i8) {
        let w = WallHit {
            i,
            wall,
            gain: 0.0,
            q_before: 0,
            previous_wall: previous,
        };
        obs.wall_hit(&View::new(cfg, discs, LocalTime::ZERO, SimTime::ZERO), &w);
    }

    /// Disc 0 (a) flies from wall 0 to wall 1, disc 1 (b) returns to wall 1,
    /// disc 2 (a) never touches a wall, disc 3 (b) flies from wall 1 to wall
    /// 0 and then back to wall 1; disc 0's second flight and disc 1's are
    /// still open when the run ends. Energies: 0.5 m |v|^2, exact.
    fn the_run(obs: &mut QStats) {
        let cfg = config();
        let mut d = vec![
            disc(0, 1.5, [0.0, 1.0], 1, 0),  // E = 0.5
            disc(1, 6.0, [0.5, 0.0], 0, 1),  // E = 0.5
            disc(0, 4.0, [1.0, 0.0], 0, -1), // no wall yet: skipped
            disc(1, 4.0, [0.0, -0.5], 2, 1), // E = 0.5
        ];
        sample(obs, &cfg, &d);
        // Discs 0 and 3 collide: both counts go up (the engine's rule).
        d[0].q += 1;
        d[0].v = [1.0, 1.0]; // E = 1
        d[3].q += 2; // and once more with another disc
        d[3].v = [0.0, -1.0]; // E = 2
        d[0].r[1] = 3.0;
        d[1].r[1] = 7.0;
        d[3].r[1] = 2.0;
        sample(obs, &cfg, &d);
        // Disc 1 is back at wall 1: its two samples are dropped.
        d[1].r[1] = 7.5;
        d[1].v = [0.0, -0.5]; // E = 0.5
        hit(obs, &cfg, &d, 1, Top, 1);
        // Disc 3 reaches the opposite wall: its two samples count.
        (d[3].q, d[3].last_wall, d[3].r[1], d[3].v) = (0, 0, 0.5, [0.0, 0.5]);
        hit(obs, &cfg, &d, 3, Bottom, 1);
        // So do disc 0's, at the other wall.
        (d[0].q, d[0].last_wall, d[0].r[1], d[0].v) = (0, 1, 7.5, [0.0, -1.0]);
        hit(obs, &cfg, &d, 0, Top, 0);
        sample(obs, &cfg, &d);
        // Disc 3 goes back to wall 1: only its one new sample counts.
        (d[3].last_wall, d[3].r[1]) = (1, 7.5);
        hit(obs, &cfg, &d, 3, Top, 0);
    }

    fn q_stats() -> QStats {
        // q pooled from 2 on; q ranges [0, 2) and [2, 4); l bins of 0.5.
        QStats::new(4, 2, vec![0, 2, 4], 0.5, 8.0, 1.0)
    }

    #[test]
    fn a_sample_counts_as_wall_to_wall_only_once_its_flight_ends_at_the_opposite_wall() {
        let mut obs = q_stats();
        the_run(&mut obs);
        // Every sample of a disc that has touched a wall, by min(q, q_max).
        assert_eq!(obs.all[0], vec![[1.0, 0.5], [1.0, 0.5], [1.0, 1.0]]);
        assert_eq!(obs.all[1], vec![[4.0, 2.0], [0.0, 0.0], [2.0, 2.5]]);
        // Disc 0's first flight (q 1 and 2), disc 3's first flight (q 2 and
        // 4, pooled into 2) and its second (q 0); nothing of disc 1's return
        // to its wall nor of the flights still open.
        assert_eq!(
            obs.wall_to_wall[0],
            vec![[0.0, 0.0], [1.0, 0.5], [1.0, 1.0]]
        );
        assert_eq!(
            obs.wall_to_wall[1],
            vec![[1.0, 0.5], [0.0, 0.0], [2.0, 2.5]]
        );
        // The open flights stay buffered, never counted: disc 0's and disc
        // 1's one sample each after their last hits.
        let open: Vec<usize> = obs.pending.iter().map(Vec::len).collect();
        assert_eq!(open, vec![1, 1, 0, 0]);
    }

    #[test]
    fn l_is_the_distance_of_the_centre_from_the_plane_of_the_last_wall() {
        let mut obs = q_stats();
        the_run(&mut obs);
        let bins = |k: usize| -> Vec<(usize, f64)> {
            (obs.l_hist[k].iter().enumerate())
                .filter(|(_, c)| **c > 0.0)
                .map(|(b, c)| (b, *c))
                .collect()
        };
        // q in [0, 2): l = 1.5 (disc 0 at z = 1.5 from wall 0: z, not
        // z - d/2), 2 (disc 1 at z = 6 from wall 1: Lz - z), 1 (disc 1 at
        // z = 7), and three discs at contact, l = 0.5.
        assert_eq!(bins(0), vec![(1, 3.0), (2, 1.0), (3, 1.0), (4, 1.0)]);
        // q in [2, 4), the true q: disc 0 at q = 2, l = 3; disc 3 at q = 2,
        // l = 8 - 4. Disc 3 at q = 4 is in no range.
        assert_eq!(bins(1), vec![(6, 1.0), (8, 1.0)]);
        assert_eq!(obs.l_hist[0].len(), 16);
    }

    #[test]
    fn a_flight_open_when_the_sums_are_taken_counts_in_the_next_part() {
        // The run split where disc 3 has its first two samples buffered.
        let cfg = config();
        let d = vec![
            disc(0, 1.5, [0.0, 1.0], 1, 0),
            disc(1, 6.0, [0.5, 0.0], 0, 1),
            disc(0, 4.0, [1.0, 0.0], 0, -1),
            disc(1, 4.0, [0.0, -0.5], 2, 1),
        ];
        let mut obs = q_stats();
        sample(&mut obs, &cfg, &d);
        let first = obs.take_sums();
        assert_eq!(first.all[1], vec![[1.0, 0.5], [0.0, 0.0], [1.0, 0.5]]);
        assert_eq!(first.wall_to_wall[1], vec![[0.0; 2]; 3]);
        assert!(obs.all[1].iter().all(|b| *b == [0.0; 2]));
        assert!(obs.l_hist.iter().flatten().all(|c| *c == 0.0));
        // Disc 3 reaches wall 0 in the second part: its sample of the first
        // part counts there, once.
        hit(&mut obs, &cfg, &d, 3, Bottom, 1);
        assert_eq!(
            obs.wall_to_wall[1],
            vec![[0.0, 0.0], [0.0, 0.0], [1.0, 0.5]]
        );
        assert_eq!(obs.all[1], vec![[0.0; 2]; 3]);
    }
}
