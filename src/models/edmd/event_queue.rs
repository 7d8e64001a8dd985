//! The event queue: a binary min-heap of predicted events. Events are never
//! removed when they become stale; each carries the velocity epochs of its
//! discs at prediction time and is discarded on pop if they changed
//! (counter-based invalidation).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// What happens at an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Disc `i` meets disc `j`.
    Pair {
        /// The other disc.
        j: u32,
        /// Its epoch at prediction.
        epoch_j: u32,
    },
    /// Disc `i` touches wall 0 (z = 0) or 1 (z = Lz).
    Wall(u8),
    /// Disc `i` leaves its cell through face 0 (-x), 1 (+x), 2 (-z), 3 (+z).
    Cell(u8),
}

/// A predicted event.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// Time (since the last rebase).
    pub t: f64,
    /// The disc whose prediction this is.
    pub i: u32,
    /// Its epoch at prediction.
    pub epoch_i: u32,
    /// What happens.
    pub kind: Kind,
}

impl Eq for Event {}

impl Ord for Event {
    fn cmp(&self, other: &Self) -> Ordering {
        // Earliest first; ties broken by disc index for determinism.
        other
            .t
            .total_cmp(&self.t)
            .then_with(|| other.i.cmp(&self.i))
    }
}

impl PartialOrd for Event {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Min-heap of events.
#[derive(Default)]
pub struct EventQueue {
    heap: BinaryHeap<Event>,
}

impl EventQueue {
    /// An empty queue.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds an event.
    #[inline]
    pub fn push(&mut self, e: Event) {
        self.heap.push(e);
    }

    /// Removes and returns the earliest event.
    #[inline]
    pub fn pop(&mut self) -> Option<Event> {
        self.heap.pop()
    }

    /// The earliest event's time.
    #[inline]
    pub fn peek_time(&self) -> Option<f64> {
        self.heap.peek().map(|e| e.t)
    }

    /// Events held, stale ones included.
    pub fn len(&self) -> usize {
        self.heap.len()
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }

    /// Drops every event.
    pub fn clear(&mut self) {
        self.heap.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ev(t: f64, i: u32) -> Event {
        Event {
            t,
            i,
            epoch_i: 0,
            kind: Kind::Wall(0),
        }
    }

    #[test]
    fn pops_in_time_order_with_deterministic_ties() {
        let mut q = EventQueue::new();
        for (t, i) in [(3.0, 0), (1.0, 5), (2.0, 1), (1.0, 2)] {
            q.push(ev(t, i));
        }
        let order: Vec<_> = std::iter::from_fn(|| q.pop()).map(|e| (e.t, e.i)).collect();
        assert_eq!(order, vec![(1.0, 2), (1.0, 5), (2.0, 1), (3.0, 0)]);
    }
}
