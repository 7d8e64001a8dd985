//! The event queue: one slot per disc holding that disc's next event, under
//! a complete binary tree (tournament tree) whose nodes hold the earliest
//! event of their subtree, as in DynamO's CBT scheduler. Replacing a disc's
//! event rewrites its leaf and the log2(N) nodes above it; there are no
//! stale copies to pop, and the earliest event is read at the root.
//!
//! Why not a binary heap with counter-based invalidation: every prediction
//! then pushes a new entry and the old ones linger until popped, so about a
//! third of the pops were stale and the heap grew with the event rate. The
//! tree's cost is fixed by N alone (`repro bench edmd`).
//!
//! The one module allowed `unsafe`: the tree walk of `EventQueue::set`
//! reads nodes unchecked, since the bounds checks were a third of the
//! engine's hottest loop (measured: ENGINEERING.md, "Engine speed").
#![allow(unsafe_code)]

use super::cell_list::CellFace;
use super::clock::{Epoch, LocalTime};
use super::thermal_wall::WallSide;

/// What happens at an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The slot's disc meets disc `j`.
    Pair {
        /// The other disc.
        j: u32,
        /// Its epoch at prediction: the event is stale if `j` changed since.
        epoch_j: Epoch,
    },
    /// The disc touches a wall.
    Wall(WallSide),
    /// The disc leaves its cell through a face.
    Cell(CellFace),
    /// No event (the disc cannot meet anything as it moves now).
    None,
}

/// A predicted event of one disc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// Time.
    pub t: LocalTime,
    /// What happens.
    pub kind: Kind,
}

impl Event {
    /// The empty slot: never earliest.
    pub(crate) const NONE: Event = Event {
        t: LocalTime::INFINITY,
        kind: Kind::None,
    };
}

/// A tree node: the earliest event below it as one integer, the time's
/// bits in an order-preserving form above the disc index, so that the
/// earlier of two nodes is a single integer comparison, branch-free, and
/// ties go to the lower disc index by construction.
type Node = u128;

/// The node of disc `i` with its event at time `t`.
#[inline(always)]
fn node(t: f64, i: usize) -> Node {
    // NaN is never earliest; with -0.0 as +0.0, the key is monotone in t.
    let t = if t.is_nan() { f64::INFINITY } else { t + 0.0 };
    let bits = t.to_bits();
    // Flip the sign bit of a positive time, every bit of a negative one:
    // unsigned order of the result is numeric order of the times.
    let key = bits ^ ((((bits as i64) >> 63) as u64) | (1 << 63));
    (u128::from(key) << 32) | i as u128
}

/// One event slot per disc under a tournament tree.
pub(crate) struct EventQueue {
    /// Leaves: a power of two at least the number of discs.
    leaves: usize,
    /// `nodes[1]` is the root; `nodes[leaves + i]` is disc `i`'s leaf.
    nodes: Vec<Node>,
    events: Vec<Event>,
}

impl EventQueue {
    /// A queue of `n` empty slots.
    pub(crate) fn new(n: usize) -> Self {
        // A node keeps the disc index in 32 bits and a pair event its partner.
        assert!(
            n < u32::MAX as usize,
            "{n} discs do not fit the queue's 32-bit indices"
        );
        let leaves = n.max(1).next_power_of_two();
        let mut queue = Self {
            leaves,
            nodes: vec![0; 2 * leaves],
            events: vec![Event::NONE; n],
        };
        queue.clear();
        queue
    }

    /// Makes `e` disc `i`'s next event, replacing the one it had.
    ///
    /// # Panics
    /// If `i` is not a slot.
    #[inline]
    pub(crate) fn set(&mut self, i: usize, e: Event) {
        self.events[i] = e;
        let mut k = self.leaves + i;
        let nodes = &mut self.nodes[..2 * self.leaves];
        let mut up = node(e.t.get(), i);
        // Bounds-checked: every index below is smaller than this one.
        nodes[k] = up;
        // Walk to the root, each parent the earlier of the node just
        // written and its sibling: one load a level and no early exit,
        // whose extra load and compare cost more than they saved, since
        // the disc just popped is rescheduled to a later time and so
        // changes every node up to the root.
        while k > 1 {
            debug_assert!(k < nodes.len() && (k ^ 1) < nodes.len());
            // SAFETY: 1 < k < nodes.len() (the leaf write above was checked
            // and k only decreases), and k ^ 1 differs from k in the lowest
            // bit only, so k ^ 1 <= k | 1 < nodes.len() (nodes.len() is even).
            let sibling = unsafe { *nodes.get_unchecked(k ^ 1) };
            // Which of the two wins is a coin toss, so the winner's index
            // is arithmetic, not a select: the compiler turns any select
            // of these 128-bit values (min, mask blend, select_unpredictable)
            // into a branch, a misprediction a level.
            let winner = k ^ usize::from(sibling < up);
            debug_assert!(winner < nodes.len());
            // SAFETY: winner is k or k ^ 1, both in bounds (above).
            up = unsafe { *nodes.get_unchecked(winner) };
            k >>= 1;
            debug_assert!(k >= 1 && k < nodes.len());
            // SAFETY: k >> 1 < k < nodes.len(), and k >= 1 since k was > 1.
            unsafe { *nodes.get_unchecked_mut(k) = up };
        }
    }

    /// The earliest event and its disc, unless every slot is empty. Ties
    /// go to the lower disc index, so the order of simultaneous events is
    /// deterministic.
    #[inline]
    pub(crate) fn peek(&self) -> Option<(usize, Event)> {
        let i = (self.nodes[1] as u32) as usize;
        let e = *self.events.get(i)?;
        (e.kind != Kind::None).then_some((i, e))
    }

    /// Disc `i`'s event.
    #[cfg(test)]
    fn get(&self, i: usize) -> Event {
        self.events[i]
    }

    /// Empties every slot.
    pub(crate) fn clear(&mut self) {
        let leaves = self.leaves;
        for i in 0..leaves {
            self.nodes[leaves + i] = node(f64::INFINITY, i);
        }
        for k in (1..leaves).rev() {
            self.nodes[k] = self.nodes[2 * k].min(self.nodes[2 * k + 1]);
        }
        self.events.fill(Event::NONE);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(t: f64) -> Event {
        Event {
            t: LocalTime::new(t),
            kind: Kind::Wall(WallSide::Bottom),
        }
    }

    /// Pops by emptying the earliest slot.
    fn drain(q: &mut EventQueue) -> Vec<(f64, usize)> {
        std::iter::from_fn(|| {
            let (i, e) = q.peek()?;
            q.set(i, Event::NONE);
            Some((e.t.get(), i))
        })
        .collect()
    }

    #[test]
    fn earliest_first_with_deterministic_ties() {
        let mut q = EventQueue::new(6);
        for (t, i) in [(3.0, 0), (1.0, 5), (2.0, 1), (1.0, 2)] {
            q.set(i, ev(t));
        }
        assert_eq!(drain(&mut q), vec![(1.0, 2), (1.0, 5), (2.0, 1), (3.0, 0)]);
        assert!(q.peek().is_none());
    }

    #[test]
    fn replacing_a_slot_moves_its_disc() {
        let mut q = EventQueue::new(5);
        for i in 0..5 {
            q.set(i, ev(10.0 + i as f64));
        }
        q.set(3, ev(0.5));
        assert_eq!(q.peek().map(|(i, e)| (i, e.t.get())), Some((3, 0.5)));
        q.set(3, ev(99.0));
        assert_eq!(q.peek().map(|(i, e)| (i, e.t.get())), Some((0, 10.0)));
        assert_eq!(q.get(3).t.get(), 99.0);
    }

    #[test]
    fn matches_a_sorted_list_under_random_updates() {
        // A fixed pseudo-random sequence of updates against a brute-force
        // minimum, for trees of one to eleven levels, with many ties (times
        // are integers below 100) and some emptied slots.
        for n in [1, 2, 7, 8, 9, 37, 64, 65, 1000] {
            let mut q = EventQueue::new(n);
            let mut times = vec![f64::INFINITY; n];
            let mut x: u64 = 12345;
            for _ in 0..3000 {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let i = (x >> 33) as usize % n;
                let t = ((x >> 11) % 100) as f64;
                if t == 99.0 {
                    q.set(i, Event::NONE);
                    times[i] = f64::INFINITY;
                } else {
                    q.set(i, ev(t));
                    times[i] = t;
                }
                let best = (0..n)
                    .filter(|&a| times[a].is_finite())
                    .min_by(|&a, &b| times[a].total_cmp(&times[b]).then(a.cmp(&b)));
                assert_eq!(q.peek().map(|(i, _)| i), best, "n = {n}");
            }
        }
    }

    #[test]
    fn time_order_holds_across_signs_and_nan_is_never_earliest() {
        let mut q = EventQueue::new(6);
        for (i, t) in [
            (0, f64::NAN),
            (1, 1e-300),
            (2, 0.0),
            (3, -0.0),
            (4, -2.0),
            (5, 3.0),
        ] {
            q.set(i, ev(t));
        }
        // -0.0 counts as +0.0, so the tie between discs 2 and 3 goes to 2.
        let order: Vec<usize> = drain(&mut q).into_iter().map(|(_, i)| i).collect();
        assert_eq!(order, vec![4, 2, 3, 1, 5, 0]);
        assert!(EventQueue::new(0).peek().is_none());
    }
}
