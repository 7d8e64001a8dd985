//! Rapid recollisions: pair collisions of two discs that met each other
//! within each one's last two collisions, the signature of clusters in an
//! inelastic gas (the road to inelastic collapse, where three discs trade
//! collisions i-j, j-k, i-j without end). Two hard discs that have just
//! collided fly apart, so they can meet again only after one of them has
//! met a third: with a memory of one partner the count would be zero in
//! every regime.
//!
//! Invariant: a pair collision `(i, j)` is a recollision exactly when `j`
//! is one of the partners of disc `i`'s last two pair collisions and `i` is
//! one of disc `j`'s, with no wall hit of either since. A wall hit clears
//! the disc's memory, since the wall redraws its velocity; events of other
//! discs never touch it. The order of `i` and `j` in the record does not
//! matter. The memory starts empty, so the first collision of each disc
//! never counts, including at the start of a sampling window after a
//! warm-up.

use crate::models::edmd::observer::{Observer, PairCollision, View, WallHit};

/// Counts of pair collisions and of the recollisions among them.
#[derive(Clone, Debug)]
pub struct Recollisions {
    /// Every pair collision seen.
    pub collisions: u64,
    /// The pair collisions that were recollisions (module doc).
    pub recollisions: u64,
    /// Each disc's partners in its last two pair collisions since its last
    /// wall hit, the latest first (`None`: no such collision).
    last_partners: Vec<[Option<usize>; 2]>,
}

impl Recollisions {
    /// An observer of a system of `n_discs` discs (every disc index the
    /// engine reports is below it), with no history.
    pub fn new(n_discs: usize) -> Self {
        Self {
            collisions: 0,
            recollisions: 0,
            last_partners: vec![[None; 2]; n_discs],
        }
    }

    /// `recollisions / collisions`; NaN when no collision has been seen,
    /// since a fraction of nothing is undefined (0 would read as "no
    /// clustering"). To pool replicas, sum the two counters instead.
    pub fn fraction(&self) -> f64 {
        if self.collisions == 0 {
            f64::NAN
        } else {
            self.recollisions as f64 / self.collisions as f64
        }
    }
}

impl Observer for Recollisions {
    #[inline(always)]
    fn pair_collision(&mut self, c: &PairCollision) {
        let (i, j) = (c.i, c.j);
        self.collisions += 1;
        if self.last_partners[i].contains(&Some(j)) && self.last_partners[j].contains(&Some(i)) {
            self.recollisions += 1;
        }
        for (a, b) in [(i, j), (j, i)] {
            let m = &mut self.last_partners[a];
            *m = [Some(b), m[0]];
        }
    }

    #[inline(always)]
    fn wall_hit(&mut self, _sim: &View<'_>, w: &WallHit) {
        self.last_partners[w.i] = [None; 2];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::observers::CollisionCount;
    use crate::models::edmd::state::Disc;
    use crate::models::edmd::thermal_wall::WallSide;
    use crate::models::edmd::{Config, LocalTime, SimTime};

    /// One hand-built event: a pair collision or a wall hit of a disc.
    #[derive(Clone, Copy)]
    enum Event {
        Pair(usize, usize),
        Wall(usize),
    }

    /// Feeds `events` to `obs` in a 2 + 2 disc test box.
    fn feed(obs: &mut impl Observer, events: &[Event]) {
        let cfg = Config::test_box([2, 2]);
        let discs: Vec<Disc> = (0..4)
            .map(|k| Disc::new([1.0 + 2.0 * k as f64, 0.5], [0.0, 1.0], (k / 2) as u8))
            .collect();
        for &e in events {
            match e {
                Event::Pair(i, j) => obs.pair_collision(&PairCollision {
                    i,
                    j,
                    species: [discs[i].species, discs[j].species],
                    loss: 0.0,
                }),
                Event::Wall(i) => obs.wall_hit(
                    &View::new(&cfg, &discs, LocalTime::ZERO, SimTime::ZERO),
                    &WallHit {
                        i,
                        wall: WallSide::Bottom,
                        gain: 0.0,
                        q_before: 0,
                        previous_wall: -1,
                    },
                ),
            }
        }
    }

    /// `(collisions, recollisions)` after `events`.
    fn counted(events: &[Event]) -> (u64, u64) {
        let mut r = Recollisions::new(4);
        feed(&mut r, events);
        (r.collisions, r.recollisions)
    }

    use Event::{Pair, Wall};

    #[test]
    fn a_pair_meeting_again_with_nobody_in_between_is_a_recollision() {
        assert_eq!(counted(&[Pair(0, 1), Pair(0, 1)]), (2, 1));
        // The order of the discs in the record does not matter.
        assert_eq!(counted(&[Pair(0, 1), Pair(1, 0)]), (2, 1));
        // Every further meeting of the same pair counts again.
        assert_eq!(counted(&[Pair(0, 1), Pair(1, 0), Pair(0, 1)]), (3, 2));
    }

    #[test]
    fn the_first_collision_never_counts() {
        assert_eq!(counted(&[Pair(0, 1)]), (1, 0));
        assert_eq!(counted(&[Pair(0, 1), Pair(2, 3)]), (2, 0));
    }

    #[test]
    fn one_third_disc_met_in_between_keeps_it_rapid_two_do_not() {
        // i-j, j-k, i-j: the three-body pattern of a cluster.
        assert_eq!(counted(&[Pair(0, 1), Pair(1, 2), Pair(0, 1)]), (3, 1));
        assert_eq!(counted(&[Pair(0, 1), Pair(0, 2), Pair(1, 0)]), (3, 1));
        // One third disc each still counts.
        assert_eq!(
            counted(&[Pair(0, 1), Pair(0, 2), Pair(1, 3), Pair(1, 0)]),
            (4, 1)
        );
        // Two other partners of one disc in between: no longer rapid.
        assert_eq!(
            counted(&[Pair(0, 1), Pair(1, 2), Pair(1, 3), Pair(0, 1)]),
            (4, 0)
        );
    }

    #[test]
    fn a_wall_hit_of_either_disc_in_between_breaks_the_chain() {
        assert_eq!(counted(&[Pair(0, 1), Wall(0), Pair(0, 1)]), (2, 0));
        assert_eq!(counted(&[Pair(0, 1), Wall(1), Pair(0, 1)]), (2, 0));
        // A wall hit of another disc does not.
        assert_eq!(counted(&[Pair(0, 1), Wall(2), Pair(0, 1)]), (2, 1));
    }

    #[test]
    fn other_pairs_colliding_in_between_do_not_break_the_chain() {
        assert_eq!(counted(&[Pair(0, 1), Pair(2, 3), Pair(0, 1)]), (3, 1));
        // Two chains interleaved, each counted on its own.
        assert_eq!(
            counted(&[Pair(0, 1), Pair(2, 3), Pair(1, 0), Pair(3, 2)]),
            (4, 2)
        );
    }

    #[test]
    fn the_fraction_is_of_all_pair_collisions_and_undefined_before_any() {
        assert!(Recollisions::new(4).fraction().is_nan());
        let mut r = Recollisions::new(4);
        feed(&mut r, &[Pair(0, 1), Pair(0, 1), Pair(2, 3), Pair(0, 2)]);
        assert_eq!(r.fraction(), 0.25);
    }

    #[test]
    fn composes_with_other_observers_as_a_pair_of_borrowed_observers() {
        // How a target runs it beside its profile: `(&mut a, &mut b)`, nested.
        let (mut r, mut count) = (Recollisions::new(4), CollisionCount::default());
        let events = [Pair(0, 1), Pair(1, 0), Wall(1), Pair(0, 1), Pair(2, 3)];
        feed(&mut (&mut r, (&mut count, ())), &events);
        assert_eq!((r.collisions, r.recollisions), (4, 1));
        assert_eq!(count.counts.iter().flatten().sum::<u64>(), r.collisions);
    }
}
