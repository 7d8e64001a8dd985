//! The scheduler: pops the earliest valid event, advances the discs it
//! involves, applies the rule of its kind (pair collision, wall, cell
//! crossing), re-predicts, and reports to the observers. Snapshots for the
//! observers are synchronisation points where every disc is advanced.

use super::cell_list::{CellFace, CellList};
use super::clock::{LocalTime, SimTime};
use super::config::{Boundary, Config};
use super::event_queue::{Event, EventQueue, Kind};
use super::observer::{Observer, PairCollision, View, WallHit};
use super::predict::{exit_time, minimum_image, pair_time};
use super::state::Disc;
use super::thermal_wall::{self, WallSide};
use crate::seeds::ReplicaRng;

pub(crate) use super::run_limits::{COLLAPSE_COUNT, COLLAPSE_DT};
pub use super::run_limits::{EngineError, EventCounts, Stop};

/// Simulated time between time rebases (units of d / v).
const REBASE_INTERVAL: f64 = 1000.0;

/// The event-driven simulation.
pub struct Edmd {
    cfg: Config,
    discs: Vec<Disc>,
    cells: CellList,
    queue: EventQueue,
    /// Each disc's earliest collision found by its last scan (kept across
    /// cell crossings, see [`Edmd::predict_after_crossing`]).
    best_pair: Vec<Event>,
    /// Now, counted from the last rebase.
    time: LocalTime,
    /// Absolute time of the last rebase.
    origin: SimTime,
    rng: ReplicaRng,
    counts: EventCounts,
    /// Scale of times: d / v with v the largest initial speed scale.
    time_scale: f64,
    next_sample: LocalTime,
}

impl Edmd {
    /// A simulation of `discs` (from [`super::init`]) with `cfg`.
    pub fn new(cfg: Config, discs: Vec<Disc>, rng: ReplicaRng) -> Self {
        let periodic_z = matches!(cfg.boundary, Boundary::Periodic);
        let cells = CellList::new(
            cfg.lx,
            cfg.lz,
            cfg.diameter,
            cfg.cell_size,
            periodic_z,
            discs.len(),
        );
        let v2 = discs.iter().map(Disc::speed2).fold(0.0, f64::max);
        let n = discs.len();
        let time_scale = cfg.diameter / v2.sqrt().max(1e-300);
        let mut sim = Self {
            cfg,
            discs,
            cells,
            queue: EventQueue::new(n),
            best_pair: vec![Event::NONE; n],
            time: LocalTime::ZERO,
            origin: SimTime::ZERO,
            rng,
            counts: EventCounts::default(),
            time_scale,
            next_sample: LocalTime::INFINITY,
        };
        sim.rebuild();
        sim
    }

    /// The configuration.
    pub fn config(&self) -> &Config {
        &self.cfg
    }

    /// The discs, each at its own local time (see `Edmd::position`).
    pub fn discs(&self) -> &[Disc] {
        &self.discs
    }

    /// The read-only view observers get, at the present time.
    #[inline]
    pub fn view(&self) -> View<'_> {
        View::new(&self.cfg, &self.discs, self.time, self.origin)
    }

    /// Absolute simulated time.
    pub fn time(&self) -> f64 {
        self.view().time()
    }

    /// Event counts so far.
    pub fn counts(&self) -> EventCounts {
        self.counts
    }

    /// Position of disc `i` now, wrapped into the box in x.
    pub(crate) fn position(&self, i: usize) -> [f64; 2] {
        self.view().position(i)
    }

    /// Kinetic energy of disc `i`.
    pub fn kinetic(&self, i: usize) -> f64 {
        self.view().kinetic(i)
    }

    /// Total momentum.
    pub fn momentum(&self) -> [f64; 2] {
        let mut p = [0.0; 2];
        for d in &self.discs {
            let m = self.cfg.mass[d.species as usize];
            p[0] += m * d.v[0];
            p[1] += m * d.v[1];
        }
        p
    }

    /// The first disc whose current position lies outside the cell it is
    /// filed in (by more than `tol` diameters), if any: a broken cell list
    /// would hide partners from the prediction.
    pub(crate) fn misfiled_disc(&self, tol: f64) -> Option<usize> {
        let margin = tol * self.cfg.diameter;
        (0..self.discs.len()).find(|&i| {
            let r = self.discs[i].position_at(self.time);
            let (cx, cz) = self.cells.disc_coords(i);
            let (x0, z0) = (cx as f64 * self.cells.wx, cz as f64 * self.cells.wz);
            let outside_x = r[0] < x0 - margin || r[0] > x0 + self.cells.wx + margin;
            let outside_z = r[1] < z0 - margin || r[1] > z0 + self.cells.wz + margin;
            outside_x || outside_z
        })
    }

    /// Advances every disc to the current time (a synchronisation point).
    pub fn synchronise(&mut self) {
        let t = self.time;
        for d in &mut self.discs {
            d.advance(t);
        }
    }

    /// Moves the time origin to now and rebuilds the queue, so that times
    /// stay small and keep their precision however long the run.
    fn rebase(&mut self) {
        self.synchronise();
        let t = self.time;
        for d in &mut self.discs {
            d.t = LocalTime::ZERO;
            d.t_last_collision = d.t_last_collision.rebased(t);
        }
        self.origin = self.origin.at(t);
        self.next_sample = self.next_sample.rebased(t);
        self.time = LocalTime::ZERO;
        self.rebuild();
    }

    /// Re-bins every disc and predicts every event afresh.
    fn rebuild(&mut self) {
        self.queue.clear();
        self.cells.clear();
        for i in 0..self.discs.len() {
            let (cx, cz) = self.cells.coords_of(self.discs[i].position_at(self.time));
            self.cells.insert(i, cx, cz);
        }
        for i in 0..self.discs.len() {
            self.predict(i, None);
        }
    }

    /// The earliest wall or cell-crossing event of disc `i`: the face of
    /// its cell ahead of it in x, and in z the face ahead or, in a cell
    /// at a wall it moves towards, the wall's contact line (a disc reaches
    /// the wall only from such a cell). Faces are picked by indexing with
    /// the velocity's signs, not by branching on them: the signs are coin
    /// tosses to the branch predictor (ENGINEERING.md, "Engine speed").
    /// Round-off may leave the disc a hair past the face
    /// ahead; that costs at most one immediate, harmless crossing.
    #[inline]
    fn boundary_event(&self, i: usize) -> Event {
        let d = &self.discs[i];
        let (cx, cz) = self.cells.disc_coords(i);
        let (wx, wz) = (self.cells.wx, self.cells.wz);
        let up_x = usize::from(d.v[0] > 0.0);
        let x0 = cx as f64 * wx;
        let tx = d.t.plus(exit_time(d.r[0], d.v[0], [x0, x0 + wx][up_x]));
        let up_z = usize::from(d.v[1] > 0.0);
        let at_wall = !self.cells.periodic_z && [cz == 0, cz + 1 == self.cells.nz][up_z];
        let half = 0.5 * self.cfg.diameter;
        let faces = [
            [cz as f64 * wz, (cz + 1) as f64 * wz],
            [half, self.cfg.lz - half],
        ];
        let tz =
            d.t.plus(exit_time(d.r[1], d.v[1], faces[usize::from(at_wall)][up_z]));
        let z_kind = if at_wall {
            Kind::Wall(WallSide::ahead(up_z == 1))
        } else {
            Kind::Cell(CellFace::ahead_z(up_z == 1))
        };
        let ahead = [
            Event {
                t: tx,
                kind: Kind::Cell(CellFace::ahead_x(up_x == 1)),
            },
            Event {
                t: tz,
                kind: z_kind,
            },
        ];
        ahead[usize::from(tz < tx)]
    }

    /// Lowers `best` to the earliest collision of disc `i` with a disc of
    /// the listed cells (block entries), except `skip`. Disc `i` itself
    /// needs no test: at r = v = 0 it is not approaching.
    fn scan_cells(
        &self,
        i: usize,
        cells: impl Iterator<Item = u32>,
        skip: Option<usize>,
        best: &mut Event,
    ) {
        let di = &self.discs[i];
        let dd = self.cfg.diameter;
        let (lx, lz) = (self.cfg.lx, self.cfg.lz);
        let periodic_z = self.cells.periodic_z;
        let skip = skip.unwrap_or(usize::MAX);
        for c in cells {
            self.cells.for_each_in(c as usize, |j| {
                let dj = &self.discs[j];
                // Project j to i's local time.
                let rj = dj.position_at(di.t);
                let mut r = [minimum_image(di.r[0] - rj[0], lx), di.r[1] - rj[1]];
                if periodic_z {
                    r[1] = minimum_image(r[1], lz);
                }
                let v = [di.v[0] - dj.v[0], di.v[1] - dj.v[1]];
                let t = pair_time(r, v, dd);
                let t = if j == skip { f64::INFINITY } else { t };
                if di.t.plus(t) < best.t {
                    *best = Event {
                        t: di.t.plus(t),
                        kind: Kind::Pair {
                            j: j as u32,
                            epoch_j: dj.epoch,
                        },
                    };
                }
            });
        }
    }

    /// Queues the earlier of disc `i`'s stored best collision and its
    /// boundary event.
    fn schedule(&mut self, i: usize) {
        let pair = self.best_pair[i];
        let boundary = self.boundary_event(i);
        let mut e = if pair.t <= boundary.t { pair } else { boundary };
        if e.t == LocalTime::INFINITY {
            // At rest, or nothing ahead: an empty slot, so that a system
            // with no events left stops with `EngineError::NoEvents`. (The
            // tie above already picks the empty pair slot; this keeps the
            // rule from hanging on that tie.)
            e = Event::NONE;
        }
        e.t = e.t.max(self.time);
        self.queue.set(i, e);
    }

    /// Predicts disc `i`'s next event from scratch: the earliest of its
    /// wall, cell and pair events (partners in the 3 x 3 block of cells,
    /// except `skip`). Only that one is queued, in `i`'s slot, and the best
    /// collision is kept for [`Edmd::predict_after_crossing`]. A popped
    /// collision whose partner changed since makes its disc predict again
    /// ([`Edmd::run`]), so nothing is missed: any other candidate was later,
    /// and a partner that changed predicted afresh, `i` included.
    fn predict(&mut self, i: usize, skip: Option<usize>) {
        let mut best = Event::NONE;
        let (cx, cz) = self.cells.disc_coords(i);
        let block = self.cells.block(cx, cz);
        self.scan_cells(i, block.into_iter(), skip, &mut best);
        self.best_pair[i] = best;
        self.schedule(i);
    }

    /// Predicts after disc `i` crossed `face` into a new cell: its velocity
    /// is unchanged, so its stored best collision still holds if the
    /// partner has not changed, and only the row of cells new to its block
    /// need a scan (DynamO's cell-transition rule). Else from scratch.
    fn predict_after_crossing(&mut self, i: usize, face: CellFace) {
        let mut best = self.best_pair[i];
        if let Kind::Pair { j, epoch_j } = best.kind
            && self.discs[j as usize].epoch != epoch_j
        {
            self.predict(i, None);
            return;
        }
        let (cx, cz) = self.cells.disc_coords(i);
        let row = self.cells.new_row(cx, cz, face);
        self.scan_cells(i, row.into_iter(), None, &mut best);
        self.best_pair[i] = best;
        self.schedule(i);
    }

    /// Whether a collision still holds: its partner has not changed since
    /// the prediction. (The slot's own disc has: any change re-predicts it.)
    fn partner_changed(&self, e: &Event) -> bool {
        matches!(e.kind, Kind::Pair { j, epoch_j } if self.discs[j as usize].epoch != epoch_j)
    }

    /// Runs until `stop`, reporting to `obs`. Samples at the observer's
    /// interval, counted from the start of this call.
    pub fn run<O: Observer>(&mut self, stop: Stop, obs: &mut O) -> Result<(), EngineError> {
        let interval = obs.sample_interval();
        self.next_sample = interval.map_or(LocalTime::INFINITY, |dt| self.time.plus(dt));
        let (max_collisions, end) = match stop {
            Stop::Collisions(n) => (self.counts.collisions + n, LocalTime::INFINITY),
            Stop::Time(t) => (u64::MAX, self.time.plus(t)),
        };
        let mut end = end;
        while self.counts.collisions < max_collisions {
            let Some((i, e)) = self.queue.peek() else {
                return Err(EngineError::NoEvents);
            };
            if self.next_sample <= e.t.min(end) {
                self.time = self.next_sample;
                self.synchronise();
                obs.sample(&self.view());
                self.next_sample = self.next_sample.plus(interval.unwrap_or(f64::INFINITY));
                continue;
            }
            if e.t > end {
                self.time = end;
                break;
            }
            if self.time.get() > REBASE_INTERVAL * self.time_scale {
                let shift = self.time;
                self.rebase();
                end = end.rebased(shift);
                continue;
            }
            self.time = e.t;
            if self.partner_changed(&e) {
                self.counts.stale_events += 1;
                self.discs[i].advance(e.t);
                self.predict(i, None);
                continue;
            }
            match e.kind {
                Kind::Pair { j, .. } => self.pair_event(i, j as usize, obs)?,
                Kind::Wall(w) => self.wall_event(i, w, obs),
                Kind::Cell(face) => self.cell_event(i, face),
                Kind::None => unreachable!("peek never returns an empty slot"),
            }
        }
        obs.run_end(&self.view());
        Ok(())
    }

    fn pair_event<O: Observer>(
        &mut self,
        i: usize,
        j: usize,
        obs: &mut O,
    ) -> Result<(), EngineError> {
        let t = self.time;
        self.discs[i].advance(t);
        self.discs[j].advance(t);
        let (a, b) = (self.discs[i], self.discs[j]);
        let mut r = [a.r[0] - b.r[0], a.r[1] - b.r[1]];
        r[0] = minimum_image(r[0], self.cfg.lx);
        if self.cells.periodic_z {
            r[1] = minimum_image(r[1], self.cfg.lz);
        }
        let g = [a.v[0] - b.v[0], a.v[1] - b.v[1]];
        // Approach is decided by the sign of r.g exactly as `pair_time`
        // decides it: testing the normalised n.g instead can disagree in
        // the last bit for grazing pairs and re-predict the pair forever.
        let rg = r[0] * g[0] + r[1] * g[1];
        if rg >= 0.0 {
            // Receding after round-off: not a collision. Disc i predicts
            // again without j (pair_time would also call the pair receding).
            self.predict(i, Some(j));
            return Ok(());
        }
        let dist = r[0].hypot(r[1]);
        let n = [r[0] / dist, r[1] / dist];
        let gn = rg / dist;
        let (si, sj) = (a.species as usize, b.species as usize);
        let elastic = self
            .cfg
            .tc
            .is_some_and(|tc| t.since(a.t_last_collision) < tc || t.since(b.t_last_collision) < tc);
        let eta = if elastic { 1.0 } else { self.cfg.eta[si][sj] };
        let (mi, mj) = (self.cfg.mass[si], self.cfg.mass[sj]);
        let k = (1.0 + eta) * gn / (mi + mj);
        let ke0 = 0.5 * (mi * a.speed2() + mj * b.speed2());
        // Collapse bookkeeping first, so that an error leaves both discs as
        // they were (momentum intact).
        for idx in [i, j] {
            let d = &mut self.discs[idx];
            if t.since(d.t_last_collision) < COLLAPSE_DT * self.time_scale {
                d.rapid_collisions += 1;
            } else {
                d.rapid_collisions = 0;
            }
            d.t_last_collision = t;
            if d.rapid_collisions > COLLAPSE_COUNT {
                return Err(EngineError::Collapse {
                    disc: idx,
                    time: self.origin.at(t).get(),
                    collisions: d.rapid_collisions,
                });
            }
        }
        obs.before_velocity_change(&self.view(), i);
        obs.before_velocity_change(&self.view(), j);
        for (idx, sign, m_other) in [(i, -1.0, mj), (j, 1.0, mi)] {
            let d = &mut self.discs[idx];
            d.v[0] += sign * k * m_other * n[0];
            d.v[1] += sign * k * m_other * n[1];
            d.epoch = d.epoch.next();
            d.q += 1;
        }
        let ke1 = 0.5 * (mi * self.discs[i].speed2() + mj * self.discs[j].speed2());
        self.counts.collisions += 1;
        obs.pair_collision(&PairCollision {
            i,
            j,
            species: [a.species, b.species],
            loss: ke0 - ke1,
        });
        self.predict(i, Some(j));
        self.predict(j, Some(i));
        Ok(())
    }

    fn wall_event<O: Observer>(&mut self, i: usize, wall: WallSide, obs: &mut O) {
        let Boundary::Walls { kind, energy } = self.cfg.boundary else {
            unreachable!("wall events exist only with walls")
        };
        let t = self.time;
        self.discs[i].advance(t);
        obs.before_velocity_change(&self.view(), i);
        let d = &mut self.discs[i];
        let s = d.species as usize;
        let m = self.cfg.mass[s];
        let before = 0.5 * m * d.speed2();
        d.v = thermal_wall::draw(kind, wall, 2.0 * energy[s] / m, &mut self.rng);
        // Pin the disc to the contact line so round-off never leaves it
        // outside the wall.
        let half = 0.5 * self.cfg.diameter;
        d.r[1] = match wall {
            WallSide::Bottom => half,
            WallSide::Top => self.cfg.lz - half,
        };
        let q_before = d.q;
        let previous_wall = d.last_wall;
        d.q = 0;
        d.last_wall = wall.number();
        d.epoch = d.epoch.next();
        let gain = 0.5 * m * d.speed2() - before;
        self.counts.wall_events += 1;
        obs.wall_hit(
            &self.view(),
            &WallHit {
                i,
                wall,
                gain,
                q_before,
                previous_wall,
            },
        );
        self.predict(i, None);
    }

    fn cell_event(&mut self, i: usize, face: CellFace) {
        let t = self.time;
        self.discs[i].advance(t);
        let (cx, cz) = self.cells.disc_coords(i);
        let (ncx, ncz) = self
            .cells
            .across(cx, cz, face)
            .expect("no cell crossing into a wall");
        // Keep coordinates within one period: shift by one exactly when the
        // crossing wraps the cell index. Arithmetic on the face, not
        // branches: the face is a coin toss to the branch predictor.
        use CellFace::{MinusX, MinusZ, PlusX, PlusZ};
        let period_shift =
            |down: bool, up: bool| f64::from(u8::from(down)) - f64::from(u8::from(up));
        let (nx, nz) = (self.cells.nx, self.cells.nz);
        let shift_x = period_shift(
            (face == MinusX) & (ncx + 1 == nx),
            (face == PlusX) & (ncx == 0),
        );
        let shift_z = period_shift(
            (face == MinusZ) & (ncz + 1 == nz),
            (face == PlusZ) & (ncz == 0),
        );
        let d = &mut self.discs[i];
        d.r[0] += shift_x * self.cfg.lx;
        d.r[1] += shift_z * self.cfg.lz;
        self.cells.relocate(i, ncx, ncz);
        self.counts.cell_events += 1;
        self.predict_after_crossing(i, face);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::WallKind;
    use crate::seeds;
    use WallSide::{Bottom, Top};

    /// What an observer was told, in order.
    #[derive(Debug, PartialEq)]
    enum Seen {
        /// A pair collision, the discs in increasing order.
        Pair(usize, usize),
        /// A wall hit, and every disc's `(q, last_wall)` after it.
        Wall(WallHit, Vec<(u32, i8)>),
        /// A sample: its time and every disc's `(q, last_wall)`.
        Sample(f64, Vec<(u32, i8)>),
    }

    #[derive(Default)]
    struct Recorder {
        interval: Option<f64>,
        seen: Vec<Seen>,
    }

    fn counts(sim: &View<'_>) -> Vec<(u32, i8)> {
        sim.discs().iter().map(|d| (d.q, d.last_wall)).collect()
    }

    impl Observer for Recorder {
        fn sample_interval(&self) -> Option<f64> {
            self.interval
        }
        fn pair_collision(&mut self, c: &PairCollision) {
            self.seen.push(Seen::Pair(c.i.min(c.j), c.i.max(c.j)));
        }
        fn wall_hit(&mut self, sim: &View<'_>, w: &WallHit) {
            self.seen
                .push(Seen::Wall(WallHit { gain: 0.0, ..*w }, counts(sim)));
        }
        fn sample(&mut self, sim: &View<'_>) {
            self.seen.push(Seen::Sample(sim.time(), counts(sim)));
        }
    }

    fn disc(species: u8, r: [f64; 2], v: [f64; 2], q: u32, last_wall: i8) -> Disc {
        let mut d = Disc::new(r, v, species);
        d.q = q;
        d.last_wall = last_wall;
        d
    }

    /// An 8 x 8 box between walls so cold (E = 1e-6) that a disc leaves a
    /// wall at about 1e-3: nothing the walls emit meets anything before
    /// t = 4. Disc 0 (a, q = 2, last at wall 0) falls from z = 5 onto disc
    /// 1 (b, q = 4, last at wall 1) rising from z = 2: they meet at t = 1
    /// (z = 4 and 3), and both move up, disc 0 at 2.2 to wall 1 (t = 2.58),
    /// disc 1 at 0.36. Disc 2 (b, q = 3, last at wall 1) reaches wall 0 at
    /// t = 0.75; disc 3 (a, q = 6, last at wall 1) rests.
    fn cold_box() -> Edmd {
        let cfg = Config {
            lx: 8.0,
            lz: 8.0,
            diameter: 1.0,
            n: [2, 2],
            mass: [1.0, 5.0],
            eta: [[0.93; 2]; 2],
            boundary: Boundary::Walls {
                kind: WallKind::Gaussian,
                energy: [1e-6, 1e-6],
            },
            tc: None,
            cell_size: 1.0,
        };
        let discs = vec![
            disc(0, [4.0, 5.0], [0.0, -1.0], 2, 0),
            disc(1, [4.0, 2.0], [0.0, 1.0], 4, 1),
            disc(1, [1.0, 1.25], [0.0, -1.0], 3, 1),
            disc(0, [1.0, 5.0], [0.0, 0.0], 6, 1),
        ];
        Edmd::new(cfg, discs, seeds::rng(1, &[]))
    }

    fn hit(i: usize, wall: WallSide, q_before: u32, previous_wall: i8) -> WallHit {
        WallHit {
            i,
            wall,
            gain: 0.0,
            q_before,
            previous_wall,
        }
    }

    #[test]
    fn a_collision_counts_for_both_discs_and_a_wall_hit_resets_only_its_disc() {
        let mut sim = cold_box();
        let mut obs = Recorder::default();
        sim.run(Stop::Time(4.0), &mut obs).unwrap();
        assert_eq!(
            obs.seen,
            vec![
                // Disc 2 at wall 0: q 3 -> 0, last wall 1 -> 0; no other
                // disc changes.
                Seen::Wall(hit(2, Bottom, 3, 1), vec![(2, 0), (4, 1), (0, 0), (6, 1)]),
                Seen::Pair(0, 1),
                // Disc 0 at wall 1 after its collision: q 3 -> 0; disc 1
                // keeps its 5.
                Seen::Wall(hit(0, Top, 3, 0), vec![(0, 1), (5, 1), (0, 0), (6, 1)]),
            ]
        );
        assert_eq!(sim.counts().collisions, 1);
        assert_eq!(sim.counts().wall_events, 2);
    }

    #[test]
    fn a_run_samples_one_interval_after_its_start_and_before_an_event_due_at_once() {
        let mut sim = cold_box();
        // A warm-up to the collision, t = 1, with a sample due at each event.
        let mut warm = Recorder {
            interval: Some(0.25),
            ..Recorder::default()
        };
        sim.run(Stop::Collisions(1), &mut warm).unwrap();
        let start = vec![(2, 0), (4, 1), (3, 1), (6, 1)];
        let hit_2 = vec![(2, 0), (4, 1), (0, 0), (6, 1)];
        assert_eq!(
            warm.seen,
            vec![
                Seen::Sample(0.25, start.clone()),
                Seen::Sample(0.5, start.clone()),
                // Due with disc 2's wall hit: taken before it.
                Seen::Sample(0.75, start),
                Seen::Wall(hit(2, Bottom, 3, 1), hit_2.clone()),
                // Due with the collision that ends the run: taken before it.
                Seen::Sample(1.0, hit_2),
                Seen::Pair(0, 1),
            ]
        );
        assert_eq!(sim.time(), 1.0);
        // The sampled run after it: nothing at its start, the warm-up's
        // last instant; one due at its end is taken.
        let mut obs = Recorder {
            interval: Some(1.0),
            ..Recorder::default()
        };
        sim.run(Stop::Time(2.0), &mut obs).unwrap();
        assert_eq!(
            obs.seen,
            vec![
                Seen::Sample(2.0, vec![(3, 0), (5, 1), (0, 0), (6, 1)]),
                Seen::Wall(hit(0, Top, 3, 0), vec![(0, 1), (5, 1), (0, 0), (6, 1)]),
                Seen::Sample(3.0, vec![(0, 1), (5, 1), (0, 0), (6, 1)]),
            ]
        );
    }
}
