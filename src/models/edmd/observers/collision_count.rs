//! Disc-disc collisions counted by species pair.

use crate::models::edmd::observer::{Observer, PairCollision};

/// Collisions by species pair: `counts[s][t]` with `s <= t`.
#[derive(Clone, Copy, Debug, Default)]
pub struct CollisionCount {
    /// `counts[s][t]`, s <= t.
    pub counts: [[u64; 2]; 2],
}

impl CollisionCount {
    /// Collisions suffered by discs of species `s` (a same-species collision
    /// counts twice: both discs suffer it).
    pub fn suffered_by(&self, s: usize) -> u64 {
        2 * self.counts[s][s] + self.counts[0][1]
    }
}

impl Observer for CollisionCount {
    #[inline(always)]
    fn pair_collision(&mut self, c: &PairCollision) {
        let (a, b) = (
            c.species[0].min(c.species[1]),
            c.species[0].max(c.species[1]),
        );
        self.counts[a as usize][b as usize] += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_are_counted_unordered_and_each_collision_is_suffered_by_both_discs() {
        let mut c = CollisionCount::default();
        for (i, j, species) in [
            (0, 1, [0, 0]),
            (0, 2, [0, 1]),
            (3, 1, [1, 0]),
            (2, 3, [1, 1]),
            (3, 2, [1, 1]),
        ] {
            c.pair_collision(&PairCollision {
                i,
                j,
                species,
                loss: 0.0,
            });
        }
        assert_eq!(c.counts, [[1, 2], [0, 2]]);
        assert_eq!(c.suffered_by(0), 4);
        assert_eq!(c.suffered_by(1), 6);
    }
}
