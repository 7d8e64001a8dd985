//! Transverse structure of the central half (CONVENTIONS.md, "The box-height
//! study"): from snapshots of the discs with Lz/4 <= z <= 3Lz/4, the power
//! of the first transverse density mode and the x-resolved density aligned
//! on that mode's phase. A gas spread evenly along x has a mode power near
//! one per disc; a band that has broken into a cluster has a power of the
//! order of its disc count.
//!
//! Invariant: every snapshot adds exactly one to `snapshots`, the number of
//! central-half discs to `discs`, and that many to the histogram.

use crate::models::edmd::observer::{Observer, View};
use std::f64::consts::TAU;

/// Sums over snapshots.
#[derive(Clone, Debug, PartialEq)]
pub struct TransverseStructure {
    /// Time between snapshots.
    pub interval: f64,
    /// Snapshots taken.
    pub snapshots: f64,
    /// Central-half discs, summed over snapshots.
    pub discs: f64,
    /// `|sum_j exp(2 pi i x_j / Lx)|^2` over the central-half discs, summed
    /// over snapshots.
    pub mode_power: f64,
    /// Central-half discs per x-bin, each snapshot shifted so that its
    /// first-mode density maximum sits in the middle of the box, summed over
    /// snapshots.
    pub aligned: Vec<f64>,
}

impl TransverseStructure {
    /// Snapshots every `interval`, the aligned density in `bins` x-bins.
    pub fn new(interval: f64, bins: usize) -> Self {
        Self {
            interval,
            snapshots: 0.0,
            discs: 0.0,
            mode_power: 0.0,
            aligned: vec![0.0; bins],
        }
    }
}

impl Observer for TransverseStructure {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }

    fn sample(&mut self, sim: &View<'_>) {
        let cfg = sim.config();
        let (lx, lz) = (cfg.lx, cfg.lz);
        let xs: Vec<f64> = (0..sim.discs().len())
            .map(|i| sim.position(i))
            .filter(|r| (0.25 * lz..=0.75 * lz).contains(&r[1]))
            .map(|r| r[0])
            .collect();
        let k = TAU / lx;
        let (c, s) = xs.iter().fold((0.0, 0.0), |(c, s), &x| {
            (c + (k * x).cos(), s + (k * x).sin())
        });
        self.snapshots += 1.0;
        self.discs += xs.len() as f64;
        self.mode_power += c * c + s * s;
        // The mode's density maximum is at x0 = phase / k; shifting it to
        // Lx/2 lines the snapshots' clusters up instead of averaging a
        // drifting cluster away.
        let x0 = s.atan2(c) / k;
        let bins = self.aligned.len();
        for x in xs {
            let shifted = (x - x0 + 0.5 * lx).rem_euclid(lx);
            let b = ((shifted / lx * bins as f64) as usize).min(bins - 1);
            self.aligned[b] += 1.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::state::Disc;
    use crate::models::edmd::{Config, LocalTime, SimTime};

    #[test]
    fn counts_only_the_central_half_and_aligns_a_cluster_on_the_middle() {
        // Box 8 x 8: the central half is 2 <= z <= 6. Two discs at x = 1 in
        // it, one at x = 4 in it, one at z = 7 outside.
        let cfg = Config::test_box([2, 2]);
        let discs = [
            Disc::new([1.0, 3.0], [0.0, 0.0], 0),
            Disc::new([1.0, 5.0], [0.0, 0.0], 1),
            Disc::new([4.0, 4.0], [0.0, 0.0], 0),
            Disc::new([1.0, 7.0], [0.0, 0.0], 1),
        ];
        let mut t = TransverseStructure::new(1.0, 4);
        t.sample(&View::new(&cfg, &discs, LocalTime::ZERO, SimTime::ZERO));
        assert_eq!(t.snapshots, 1.0);
        assert_eq!(t.discs, 3.0);
        // 2 exp(i pi/4) + exp(i pi) = (sqrt 2 - 1, sqrt 2): power 5 - 2 sqrt 2.
        let power = 5.0 - 2.0 * 2f64.sqrt();
        assert!((t.mode_power - power).abs() < 1e-12, "{}", t.mode_power);
        // Its maximum, x0 = atan2(sqrt 2, sqrt 2 - 1) / (pi/4) = 1.64, moves
        // to 4: the pair to 3.36 (bin 1 of 2 d), the single disc to 6.36 (bin 3).
        assert_eq!(t.aligned, [0.0, 2.0, 0.0, 1.0]);
    }

    #[test]
    fn a_uniform_row_has_no_first_mode() {
        let cfg = Config::test_box([4, 4]);
        let discs: Vec<Disc> = (0..8)
            .map(|k| Disc::new([k as f64 + 0.5, 4.0], [0.0, 0.0], (k % 2) as u8))
            .collect();
        let mut t = TransverseStructure::new(1.0, 8);
        t.sample(&View::new(&cfg, &discs, LocalTime::ZERO, SimTime::ZERO));
        assert!(t.mode_power < 1e-20, "{}", t.mode_power);
        assert_eq!(t.aligned.iter().sum::<f64>(), 8.0);
    }
}
