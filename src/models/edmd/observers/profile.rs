//! Profiles in z-bins: number and kinetic energy of each species per bin,
//! and the pooled bulk sums over the central half of the box (CONVENTIONS.md,
//! "Profiles and binning"), and from snapshots the collision counts q of the discs
//! in the bulk ("collision count q"). [`ProfileSums`] holds the sums; [`SnapshotProfile`] fills them
//! from snapshots at fixed intervals, [`super::TimeAverageProfile`] with
//! exact time integrals between events (CONVENTIONS.md, "Sampling").

use crate::models::edmd::observer::{Observer, View};

/// Sums per z-bin and species. From snapshots a disc found counts 1; from
/// time averages a disc counts the time it spent there.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileSums {
    /// Box height.
    pub lz: f64,
    /// Discs in each bin, `count[s][bin]`, summed over samples (or the
    /// disc-time spent there).
    pub count: [Vec<f64>; 2],
    /// Kinetic energy in each bin, `energy[s][bin]`, summed over samples
    /// (or energy times the time spent there).
    pub energy: [Vec<f64>; 2],
    /// The same with Lz/4 <= z <= 3Lz/4, `[count, energy]` per species.
    pub bulk: [[f64; 2]; 2],
}

/// Mean kinetic energy of each species from `[count, energy]` sums per
/// species (the `bulk` of a [`ProfileSums`]).
pub(crate) fn mean_energies(sums: &[[f64; 2]; 2]) -> [f64; 2] {
    [sums[0][1] / sums[0][0], sums[1][1] / sums[1][0]]
}

/// Per-species per-bin sums of two runs added bin by bin (the two halves of
/// one sampling window, say).
pub(crate) fn add_bins(a: &[Vec<f64>; 2], b: &[Vec<f64>; 2]) -> [Vec<f64>; 2] {
    [0, 1].map(|s| a[s].iter().zip(&b[s]).map(|(x, y)| x + y).collect())
}

/// Centres of `bins` equal bins over [0, lz].
pub(crate) fn centres(lz: f64, bins: usize) -> Vec<f64> {
    let w = lz / bins as f64;
    (0..bins).map(|k| (k as f64 + 0.5) * w).collect()
}

/// The bins whose centres lie in the central half, Lz/4 <= z <= 3Lz/4: the
/// region of the bulk gamma (CONVENTIONS.md, "Bulk and centre gamma").
pub(crate) fn central_half_bins(lz: f64, bins: usize) -> Vec<usize> {
    let c = centres(lz, bins);
    (0..bins)
        .filter(|&k| (0.25 * lz..=0.75 * lz).contains(&c[k]))
        .collect()
}

/// The central-half bins split by distance from the mid-plane: `(inner,
/// outer)`, inner where the centre lies within Lz/8 of it, outer the rest
/// of the central half. Their difference of mean gamma is the dome of the
/// bulk profile that the "nearly constant" verdict judges
/// (CONVENTIONS.md, "Bulk and centre gamma").
pub(crate) fn central_half_split(lz: f64, bins: usize) -> (Vec<usize>, Vec<usize>) {
    let c = centres(lz, bins);
    central_half_bins(lz, bins)
        .into_iter()
        .partition(|&k| (c[k] - 0.5 * lz).abs() < 0.125 * lz)
}

/// Half width of the centre region, in diameters.
pub(crate) const CENTRE_HALF_WIDTH: f64 = 2.0;

/// The bins whose centres lie within `half_width` of the mid-plane: the
/// region of the centre gamma (half width 2 d).
pub(crate) fn centre_bins(lz: f64, bins: usize, half_width: f64) -> Vec<usize> {
    let c = centres(lz, bins);
    (0..bins)
        .filter(|&k| (c[k] - 0.5 * lz).abs() <= half_width)
        .collect()
}

impl ProfileSums {
    /// `bins` equal bins over [0, lz], all sums zero.
    pub fn new(lz: f64, bins: usize) -> Self {
        Self {
            lz,
            count: [vec![0.0; bins], vec![0.0; bins]],
            energy: [vec![0.0; bins], vec![0.0; bins]],
            bulk: [[0.0; 2]; 2],
        }
    }

    /// Number of bins.
    pub fn bins(&self) -> usize {
        self.count[0].len()
    }

    /// Bin centres.
    pub(crate) fn centres(&self) -> Vec<f64> {
        centres(self.lz, self.bins())
    }

    /// Adds a disc of species `s` and kinetic energy `e` that moved at
    /// constant velocity from `z0` to `z1` in time `dt`: in each bin, the
    /// time it spent there and `e` times that time. With `z0 == z1` all of
    /// `dt` goes to the bin of `z0` (a snapshot is `dt = 1`). Bins and the
    /// bulk repeat with period Lz, so a flight through a periodic z boundary
    /// (unwrapped coordinates) is binned right; between walls discs stay
    /// d/2 inside and nothing wraps.
    pub(crate) fn add_flight(&mut self, s: usize, z0: f64, z1: f64, dt: f64, e: f64) {
        let nb = self.bins();
        let w = self.lz / nb as f64;
        let (lo, hi) = if z0 <= z1 { (z0, z1) } else { (z1, z0) };
        let bin = |j: f64| (j as i64).rem_euclid(nb as i64) as usize;
        let length = hi - lo;
        if length > 0.0 {
            let per_length = dt / length;
            let (first, last) = ((lo / w).floor(), (hi / w).floor());
            let mut j = first;
            while j <= last {
                let inside = hi.min((j + 1.0) * w) - lo.max(j * w);
                if inside > 0.0 {
                    let t = inside * per_length;
                    self.count[s][bin(j)] += t;
                    self.energy[s][bin(j)] += e * t;
                }
                j += 1.0;
            }
            let t = (self.bulk_length_below(hi) - self.bulk_length_below(lo)) * per_length;
            self.bulk[s][0] += t;
            self.bulk[s][1] += e * t;
        } else {
            let k = bin((lo / w).floor());
            self.count[s][k] += dt;
            self.energy[s][k] += e * dt;
            if (0.25..=0.75).contains(&(lo / self.lz).rem_euclid(1.0)) {
                self.bulk[s][0] += dt;
                self.bulk[s][1] += e * dt;
            }
        }
    }

    /// Length of the bulk (Lz/4..3Lz/4 and its periodic images) below `z`,
    /// counted from z = 0.
    fn bulk_length_below(&self, z: f64) -> f64 {
        let periods = (z / self.lz).floor();
        let within = z - periods * self.lz;
        periods * 0.5 * self.lz + (within - 0.25 * self.lz).clamp(0.0, 0.5 * self.lz)
    }
}

/// Snapshot profile: every disc binned at each sampling time.
#[derive(Clone, Debug)]
pub struct SnapshotProfile {
    /// Sampling interval.
    pub interval: f64,
    /// The sums over snapshots.
    pub sums: ProfileSums,
    /// Discs with Lz/4 <= z <= 3Lz/4 that have touched a wall, and the sum
    /// of their collision counts q, `[count, q]` per species (discs yet to
    /// touch a wall have no q, as in [`super::QStats`]).
    pub bulk_q: [[f64; 2]; 2],
}

impl SnapshotProfile {
    /// `bins` equal bins over [0, lz], sampled every `interval`.
    pub fn new(lz: f64, bins: usize, interval: f64) -> Self {
        Self {
            interval,
            sums: ProfileSums::new(lz, bins),
            bulk_q: [[0.0; 2]; 2],
        }
    }
}

impl Observer for SnapshotProfile {
    fn sample_interval(&self) -> Option<f64> {
        Some(self.interval)
    }
    fn sample(&mut self, sim: &View<'_>) {
        for (i, d) in sim.discs().iter().enumerate() {
            let z = sim.position(i)[1];
            let s = d.species as usize;
            self.sums.add_flight(s, z, z, 1.0, sim.kinetic(i));
            if d.last_wall >= 0 && (0.25 * self.sums.lz..=0.75 * self.sums.lz).contains(&z) {
                self.bulk_q[s][0] += 1.0;
                self.bulk_q[s][1] += f64::from(d.q);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn total(v: &[f64]) -> f64 {
        v.iter().sum()
    }

    #[test]
    fn the_central_half_splits_into_inner_and_outer_bins() {
        // Lz = 32, 32 bins: centres 8.5..23.5 form the central half; the
        // inner part is |c - 16| < 4 (12.5..19.5), the outer the rest.
        let (inner, outer) = central_half_split(32.0, 32);
        assert_eq!(inner, (12..20).collect::<Vec<_>>());
        assert_eq!(outer, [8, 9, 10, 11, 20, 21, 22, 23]);
        // Lz = 16, 8 bins of 2: centres 5, 7, 9, 11 in the half; |c - 8| < 2.
        assert_eq!(central_half_split(16.0, 8), (vec![3, 4], vec![2, 5]));
    }

    #[test]
    fn a_flight_splits_its_time_by_the_length_in_each_bin() {
        // Bins of width 1 over [0, 8]; 1.5 -> 4.0 in 2.5 time units (speed 1).
        let mut p = ProfileSums::new(8.0, 8);
        p.add_flight(1, 4.0, 1.5, 2.5, 3.0);
        let expected = [0.0, 0.5, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        for (k, want) in expected.iter().enumerate() {
            assert!((p.count[1][k] - want).abs() < 1e-12, "bin {k}");
            assert!((p.energy[1][k] - 3.0 * want).abs() < 1e-12, "bin {k}");
        }
        assert_eq!(total(&p.count[0]), 0.0);
        // Bulk [2, 6]: 2 of the 2.5 length units.
        assert!((p.bulk[1][0] - 2.0).abs() < 1e-12);
        assert!((p.bulk[1][1] - 6.0).abs() < 1e-12);
    }

    #[test]
    fn a_flight_through_a_periodic_boundary_wraps() {
        // 7.5 -> 9.0 (unwrapped): half a unit in bin 7, one in bin 0.
        let mut p = ProfileSums::new(8.0, 8);
        p.add_flight(0, 7.5, 9.0, 3.0, 1.0);
        assert!((p.count[0][7] - 1.0).abs() < 1e-12);
        assert!((p.count[0][0] - 2.0).abs() < 1e-12);
        assert!((total(&p.count[0]) - 3.0).abs() < 1e-12);
        assert_eq!(p.bulk[0][0], 0.0);
        // Across three periods the bulk holds half of the time.
        let mut q = ProfileSums::new(8.0, 8);
        q.add_flight(0, -4.0, 20.0, 24.0, 1.0);
        assert!((q.bulk[0][0] - 12.0).abs() < 1e-12);
        assert!(q.count[0].iter().all(|&c| (c - 3.0).abs() < 1e-12));
    }

    #[test]
    fn a_resting_disc_and_a_snapshot_fill_one_bin() {
        let mut p = ProfileSums::new(8.0, 8);
        p.add_flight(0, 2.0, 2.0, 1.0, 5.0);
        p.add_flight(0, 6.5, 6.5, 1.0, 5.0);
        assert_eq!(p.count[0][2], 1.0);
        assert_eq!(p.count[0][6], 1.0);
        assert_eq!(total(&p.count[0]), 2.0);
        // z = 2 = Lz/4 is in the bulk (closed interval), 6.5 is not.
        assert_eq!(p.bulk[0], [1.0, 5.0]);
    }

    #[test]
    fn the_central_half_is_the_bins_whose_centres_lie_in_it_ends_included() {
        // Centres 2, 6, ..., 22 in a 24-high box: 6 = Lz/4 and 18 = 3Lz/4.
        assert_eq!(central_half_bins(24.0, 6), vec![1, 2, 3, 4]);
        // The figures' 1-d bins: centres 8.5 ... 23.5, 16 of 32.
        assert_eq!(central_half_bins(32.0, 32), (8..24).collect::<Vec<_>>());
        assert_eq!(central_half_bins(64.0, 64), (16..48).collect::<Vec<_>>());
    }

    #[test]
    fn the_centre_is_the_bins_within_two_diameters_of_the_mid_plane_ends_included() {
        // Centres 10 and 14 lie exactly 2 from Lz/2 = 12.
        assert_eq!(centre_bins(24.0, 6, CENTRE_HALF_WIDTH), vec![2, 3]);
        // The figures' 1-d bins: centres Lz/2 +- 0.5 and +- 1.5.
        assert_eq!(
            centre_bins(32.0, 32, CENTRE_HALF_WIDTH),
            vec![14, 15, 16, 17]
        );
        assert_eq!(
            centre_bins(64.0, 64, CENTRE_HALF_WIDTH),
            vec![30, 31, 32, 33]
        );
    }

    #[test]
    fn a_snapshot_bins_each_disc_and_takes_q_in_the_bulk_only_after_a_wall() {
        use crate::models::edmd::state::Disc;
        use crate::models::edmd::{Config, LocalTime, SimTime};
        let cfg = Config::test_box([2, 4]);
        let disc = |species: u8, z: f64, v: [f64; 2], q: u32, last_wall: i8| {
            let mut d = Disc::new([1.0, z], v, species);
            (d.q, d.last_wall) = (q, last_wall);
            d
        };
        let discs = [
            disc(0, 2.0, [0.0, 1.0], 3, 0),  // z = Lz/4: bulk; E = 0.5
            disc(0, 6.0, [1.0, 1.0], 5, 1),  // z = 3Lz/4: bulk; E = 1
            disc(1, 1.75, [0.5, 0.0], 1, 0), // below the bulk; E = 0.5
            disc(1, 6.25, [0.0, 1.0], 7, 1), // above it; E = 2
            disc(1, 4.0, [0.0, 0.5], 0, -1), // bulk, no wall yet; E = 0.5
            disc(1, 5.0, [0.0, 0.5], 2, 1),  // bulk; E = 0.5
        ];
        let mut p = SnapshotProfile::new(8.0, 8, 1.0);
        p.sample(&View::new(&cfg, &discs, LocalTime::ZERO, SimTime::ZERO));
        // A disc on a bin edge is in the bin above it.
        assert_eq!(p.sums.count[0], [0., 0., 1., 0., 0., 0., 1., 0.]);
        assert_eq!(p.sums.energy[0], [0., 0., 0.5, 0., 0., 0., 1., 0.]);
        assert_eq!(p.sums.count[1], [0., 1., 0., 0., 1., 1., 1., 0.]);
        assert_eq!(p.sums.energy[1], [0., 0.5, 0., 0., 0.5, 0.5, 2., 0.]);
        assert_eq!(p.sums.bulk, [[2.0, 1.5], [2.0, 1.0]]);
        // q of the bulk: discs 0, 1 and 5 (disc 4 has no q yet).
        assert_eq!(p.bulk_q, [[2.0, 8.0], [1.0, 2.0]]);
    }
}
