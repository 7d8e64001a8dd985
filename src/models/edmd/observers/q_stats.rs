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
        if w.previous_wall >= 0 && w.previous_wall != w.wall as i8 {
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
