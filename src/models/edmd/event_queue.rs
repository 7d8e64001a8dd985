//! The event queue: one slot per disc holding that disc's next event, under
//! a complete binary tree (tournament tree) whose nodes hold the earliest
//! event of their subtree, as in DynamO's CBT scheduler. Replacing a disc's
//! event rewrites its leaf and the log2(N) nodes above it; there are no
//! stale copies to pop, and the earliest event is read at the root.
//!
//! Why not a binary heap with counter-based invalidation: every prediction
//! then pushes a new entry and the old ones linger until popped, so about a
//! third of the pops were stale and the heap grew with the event rate. The
//! tree's cost is fixed by N alone (`repro bench edmd`, issue #3 note).

/// What happens at an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The slot's disc meets disc `j`.
    Pair {
        /// The other disc.
        j: u32,
        /// Its epoch at prediction: the event is stale if `j` changed since.
        epoch_j: u32,
    },
    /// The disc touches wall 0 (z = 0) or 1 (z = Lz).
    Wall(u8),
    /// The disc leaves its cell through face 0 (-x), 1 (+x), 2 (-z), 3 (+z).
    Cell(u8),
    /// No event (the disc cannot meet anything as it moves now).
    None,
}

/// A predicted event of one disc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// Time (since the last rebase).
    pub t: f64,
    /// What happens.
    pub kind: Kind,
}

impl Event {
    /// The empty slot: never earliest.
    pub const NONE: Event = Event {
        t: f64::INFINITY,
        kind: Kind::None,
    };
}

/// A tree node: the earliest event time below it and its disc.
#[derive(Clone, Copy, Debug)]
struct Node {
    t: f64,
    i: u32,
}

/// One event slot per disc under a tournament tree.
pub struct EventQueue {
    /// Leaves: a power of two at least the number of discs.
    leaves: usize,
    /// `nodes[1]` is the root; `nodes[leaves + i]` is disc `i`'s leaf.
    nodes: Vec<Node>,
    events: Vec<Event>,
}

impl EventQueue {
    /// A queue of `n` empty slots.
    pub fn new(n: usize) -> Self {
        let leaves = n.max(1).next_power_of_two();
        let mut nodes = vec![
            Node {
                t: f64::INFINITY,
                i: 0
            };
            2 * leaves
        ];
        for (i, node) in nodes[leaves..].iter_mut().enumerate() {
            node.i = i as u32;
        }
        for k in (1..leaves).rev() {
            nodes[k] = nodes[2 * k];
        }
        Self {
            leaves,
            nodes,
            events: vec![Event::NONE; n],
        }
    }

    /// Makes `e` disc `i`'s next event, replacing the one it had.
    ///
    /// # Panics
    /// If `i` is not a slot.
    #[inline]
    pub fn set(&mut self, i: usize, e: Event) {
        self.events[i] = e;
        let mut k = self.leaves + i;
        let nodes = &mut self.nodes[..2 * self.leaves];
        nodes[k].t = e.t;
        while k > 1 {
            k >>= 1;
            let left = 2 * k;
            // SAFETY: the child indices 2k and 2k + 1 are at most the
            // previous k or k | 1, below nodes.len() = 2 * leaves, which
            // is even; the first k was bounds-checked just above. Unchecked
            // because the checks were a third of this hot loop (cachegrind,
            // issue #3 note).
            let (a, b) = unsafe { (*nodes.get_unchecked(left), *nodes.get_unchecked(left + 1)) };
            // Ties go to the left subtree, i.e. the lower disc index, so the
            // order of simultaneous events is deterministic (a NaN time is
            // never earliest). Select, not branch: which child wins is a
            // coin toss the branch predictor cannot learn.
            let winner = if b.t < a.t { b } else { a };
            let node = unsafe { nodes.get_unchecked_mut(k) };
            if node.i == winner.i && node.t.to_bits() == winner.t.to_bits() {
                // Unchanged here, so unchanged above.
                break;
            }
            *node = winner;
        }
    }

    /// The earliest event and its disc, unless every slot is empty.
    #[inline]
    pub fn peek(&self) -> Option<(usize, Event)> {
        let root = self.nodes[1];
        let e = self.events[root.i as usize];
        (e.kind != Kind::None).then_some((root.i as usize, e))
    }

    /// Disc `i`'s event.
    pub fn get(&self, i: usize) -> Event {
        self.events[i]
    }

    /// Number of slots (discs).
    pub fn len(&self) -> usize {
        self.events.len()
    }

    /// True when there are no slots.
    pub fn is_empty(&self) -> bool {
        self.events.is_empty()
    }

    /// Empties every slot.
    pub fn clear(&mut self) {
        for i in 0..self.events.len() {
            self.set(i, Event::NONE);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(t: f64) -> Event {
        Event {
            t,
            kind: Kind::Wall(0),
        }
    }

    /// Pops by emptying the earliest slot.
    fn drain(q: &mut EventQueue) -> Vec<(f64, usize)> {
        std::iter::from_fn(|| {
            let (i, e) = q.peek()?;
            q.set(i, Event::NONE);
            Some((e.t, i))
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
        assert_eq!(q.peek().map(|(i, e)| (i, e.t)), Some((3, 0.5)));
        q.set(3, ev(99.0));
        assert_eq!(q.peek().map(|(i, e)| (i, e.t)), Some((0, 10.0)));
        assert_eq!(q.get(3).t, 99.0);
    }

    #[test]
    fn matches_a_sorted_list_under_random_updates() {
        // A fixed pseudo-random sequence of updates against a brute-force
        // minimum.
        let n = 37;
        let mut q = EventQueue::new(n);
        let mut times = vec![f64::INFINITY; n];
        let mut x: u64 = 12345;
        for _ in 0..2000 {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let i = (x >> 33) as usize % n;
            let t = ((x >> 11) % 1000) as f64;
            q.set(i, ev(t));
            times[i] = t;
            let best = (0..n)
                .min_by(|&a, &b| times[a].total_cmp(&times[b]).then(a.cmp(&b)))
                .unwrap();
            assert_eq!(q.peek().map(|(i, _)| i), Some(best));
        }
    }
}
