//! Model 1 under stress: the parameter matrix, large N, an
//! inelastic-collapse case and the long run of the paper scene.
//!
//! Design. The matrix eta x m_b/m_a x E_b/E_a x area fraction has
//! 5 x 3 x 3 x 3 = 135 points. `repro stress` runs the full product at the
//! paper's N = 200 with `MATRIX_COLLISIONS_PER_DISC` collisions a disc
//! (enough for the wall heating to cross the box many times, and a few
//! minutes in all), plus `large_n` cases up to N = 2e5 at corners of the
//! matrix. `cargo test` runs one factor at a time around the paper's point
//! (`one_factor_at_a_time`: 11 cases, each level of each factor once) with
//! half the budget. The work of every case is bounded by its
//! collision budget; at the smallest area fraction (0.01) N = 200 discs still
//! collide about once per disc per 50 diameters of flight, so every run ends.
//!
//! Checks, after every chunk of a case (about `CHECKS` a case):
//! - the invariants of [`invariants::check`] (no overlap beyond 1e-9 d,
//!   inside the box, filed in the right cell, finite positions and velocities);
//! - energy balance over the chunk: wall input minus collisional loss equals
//!   the change of kinetic energy within a first-order worst-case round-off
//!   bound (`balance_bound`; the table gives the largest residual as a
//!   fraction of it and in units of u K, u the unit round-off);
//! - simulated time never goes back, and does not stall: a chunk in which
//!   the mean time between a disc's collisions falls below the engine's
//!   collapse threshold `COLLAPSE_DT` is stalled. A stall is a collapse in
//!   progress; the engine must diagnose it ([`EngineError::Collapse`] once a
//!   disc has `COLLAPSE_COUNT` rapid collisions in a row) or time must
//!   resume. Among N discs that takes at most N (COLLAPSE_COUNT + 1) / 2
//!   stalled collisions (pigeonhole), so a stall is followed that far, past
//!   the budget if need be; a longer one is a failure.
//!
//! Inelastic collapse ([`EngineError::Collapse`]) is an acceptable end only
//! where eta is low (`Case::collapse_acceptable`); such a case is rerun
//! from the same start with the TC guard, which must then pass.

use super::{Outcome, Row, SEED};
use crate::models::edmd::config::DEFAULT_CELL_SIZE;
use crate::models::edmd::engine::{COLLAPSE_COUNT, COLLAPSE_DT, Stop};
use crate::models::edmd::observer::WallHit;
use crate::models::edmd::observers::EnergyLedger;
use crate::models::edmd::{
    Boundary, Config, Edmd, EngineError, Observer, View, WallKind, init, invariants,
};
use crate::paper;
use crate::seeds;
use indicatif::ProgressBar;
use std::time::Instant;

/// Restitution coefficients of the matrix.
pub(crate) const ETA: [f64; 5] = [0.5, 0.8, 0.93, 0.99, 1.0];
/// Mass ratios m_b/m_a of the matrix.
pub(crate) const MASS_RATIO: [f64; 3] = [1.0, 5.0, 50.0];
/// Heating ratios E_b/E_a of the matrix.
pub(crate) const ENERGY_RATIO: [f64; 3] = [1.0, 25.0, 1000.0];
/// Area fractions of the matrix.
pub(crate) const AREA_FRACTION: [f64; 3] = [0.01, 0.1, 0.4];
/// Discs in every matrix case (the paper's 2N).
pub(crate) const MATRIX_N: usize = 200;
/// Collision budget a disc in `repro stress`.
pub(crate) const MATRIX_COLLISIONS_PER_DISC: u64 = 200;
/// Collision budget a disc in `cargo test`.
pub(crate) const FAST_COLLISIONS_PER_DISC: u64 = 100;
/// Checks (invariants, balance, time) a case, at equal collision intervals.
pub(crate) const CHECKS: u64 = 20;
/// Largest chunk between two checks: the balance bound grows with the
/// square of the chunk's events, so long runs check often.
pub(crate) const MAX_CHUNK: u64 = 100_000;
/// Restitution at or below which inelastic collapse is an acceptable end.
/// Collapse needs a cluster in which the relative velocities die out faster
/// than collisions spread them; for hard discs that takes eta well below
/// 0.9 (McNamara and Young), so at eta >= 0.93 a collapse is a failure.
pub(crate) const COLLAPSE_ETA: f64 = 0.8;
/// The TC guard of the guarded reruns, in units of the engine's time scale
/// d / v (v the largest initial speed): far below the mean free time of any
/// case, far above the collapse threshold [`COLLAPSE_DT`].
pub(crate) const TC_GUARD: f64 = 1e-6;
/// The paper's point `[eta, m_b/m_a, E_b/E_a, area fraction]` at E_b/E_a = 5.
const PAPER_POINT: [f64; 4] = [
    paper::ETA,
    paper::MASS[1] / paper::MASS[0],
    5.0,
    paper::AREA_FRACTION,
];

/// One event-driven stress case.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Discs (half of each species).
    pub n: usize,
    /// Restitution coefficient, every pair.
    pub eta: f64,
    /// m_b / m_a (m_a = 1).
    pub mass_ratio: f64,
    /// E_b / E_a (E_a = 1).
    pub energy_ratio: f64,
    /// Area fraction.
    pub area_fraction: f64,
    /// Periodic in z (no walls, free cooling) instead of the paper's thermal
    /// walls in a 3:2 box.
    pub periodic: bool,
    /// TC guard, in units of the time scale d / v; `None` disables it.
    pub tc: Option<f64>,
    /// Rerun with the TC guard even when the unguarded run does not collapse.
    pub always_guard: bool,
    /// Collision budget.
    pub collisions: u64,
}

impl Case {
    /// A walled case of the matrix with `collisions_per_disc` collisions a disc.
    pub fn walls(
        n: usize,
        [eta, mass_ratio, energy_ratio, area_fraction]: [f64; 4],
        collisions_per_disc: u64,
    ) -> Self {
        Self {
            n,
            eta,
            mass_ratio,
            energy_ratio,
            area_fraction,
            periodic: false,
            tc: None,
            always_guard: false,
            collisions: collisions_per_disc * n as u64,
        }
    }

    /// The case's name in the table.
    pub fn name(&self) -> String {
        format!(
            "edmd {} N={} eta={} mb/ma={} Eb/Ea={} phi={:.4}{}",
            if self.periodic { "periodic" } else { "walls" },
            self.n,
            self.eta,
            self.mass_ratio,
            self.energy_ratio,
            self.area_fraction,
            if self.tc.is_some() { " +TC guard" } else { "" }
        )
    }

    /// Whether an inelastic collapse is an acceptable end: eta at most
    /// [`COLLAPSE_ETA`] and no TC guard (the guard must hold it off).
    pub(crate) fn collapse_acceptable(&self) -> bool {
        self.eta <= COLLAPSE_ETA && self.tc.is_none()
    }

    /// The same case with the TC guard on.
    pub fn guarded(&self) -> Self {
        Self {
            tc: Some(TC_GUARD),
            always_guard: false,
            ..self.clone()
        }
    }

    /// The engine configuration, without the TC guard (it needs the time
    /// scale of the initial state). Walls: a 3:2 box (the paper's 48 x 32
    /// at its area fraction) with gaussian walls; periodic: a square.
    pub fn config(&self) -> Config {
        let area = self.n as f64 * std::f64::consts::FRAC_PI_4 / self.area_fraction;
        let (lx, lz) = if self.periodic {
            (area.sqrt(), area.sqrt())
        } else {
            ((1.5 * area).sqrt(), (area / 1.5).sqrt())
        };
        Config {
            lx,
            lz,
            diameter: 1.0,
            n: [self.n / 2, self.n - self.n / 2],
            mass: [1.0, self.mass_ratio],
            eta: [[self.eta; 2]; 2],
            boundary: if self.periodic {
                Boundary::Periodic
            } else {
                Boundary::Walls {
                    kind: WallKind::Gaussian,
                    energy: self.energies(),
                }
            },
            tc: None,
            cell_size: DEFAULT_CELL_SIZE,
        }
    }

    /// Heating energies `[E_a, E_b]`, also the initial mean energies.
    fn energies(&self) -> [f64; 2] {
        [1.0, self.energy_ratio]
    }

    /// The seed path: the case's parameters (not its place in a design).
    fn seed_path(&self) -> Vec<u64> {
        vec![
            self.n as u64,
            self.eta.to_bits(),
            self.mass_ratio.to_bits(),
            self.energy_ratio.to_bits(),
            self.area_fraction.to_bits(),
            u64::from(self.periodic),
        ]
    }
}

/// The full product of the matrix, walls, `n` discs.
pub(crate) fn full_product(n: usize, collisions_per_disc: u64) -> Vec<Case> {
    let mut cases = Vec::new();
    for eta in ETA {
        for m in MASS_RATIO {
            for e in ENERGY_RATIO {
                for phi in AREA_FRACTION {
                    cases.push(Case::walls(n, [eta, m, e, phi], collisions_per_disc));
                }
            }
        }
    }
    cases
}

/// The paper's point (eta = 0.93, m_b/m_a = 5; E_b/E_a = 25 and area
/// fraction 0.1 are the matrix levels nearest the paper's), then every other
/// level of each factor with the others held there.
pub(crate) fn one_factor_at_a_time(n: usize, collisions_per_disc: u64) -> Vec<Case> {
    let base = [PAPER_POINT[0], PAPER_POINT[1], 25.0, 0.1];
    let levels: [&[f64]; 4] = [&ETA, &MASS_RATIO, &ENERGY_RATIO, &AREA_FRACTION];
    let mut cases = vec![Case::walls(n, base, collisions_per_disc)];
    for (factor, values) in levels.iter().enumerate() {
        for &v in values.iter().filter(|&&v| v != base[factor]) {
            let mut p = base;
            p[factor] = v;
            cases.push(Case::walls(n, p, collisions_per_disc));
        }
    }
    cases
}

/// Large systems, 10 collisions a disc: the paper scene at N = 2e5, the
/// dense extreme corner (phi = 0.4, m_b/m_a = 50, E_b/E_a = 1000, eta = 0.99)
/// at N = 2e5, and the dilute inelastic corner (phi = 0.01, eta = 0.5) at
/// N = 2e4.
pub(crate) fn large_n() -> Vec<Case> {
    vec![
        Case::walls(200_000, PAPER_POINT, 10),
        Case::walls(200_000, [0.99, 50.0, 1000.0, 0.4], 10),
        Case::walls(20_000, [0.5, 50.0, 1000.0, 0.01], 10),
    ]
}

/// Inelastic collapse: a dense (phi = 0.5), very inelastic (eta = 0.3)
/// periodic box cooling freely collapses within its budget; the engine must
/// say so, and the TC guard must hold it off from the same start.
pub fn collapse_case() -> Case {
    Case {
        n: 400,
        eta: 0.3,
        mass_ratio: 5.0,
        energy_ratio: 1.0,
        area_fraction: 0.5,
        periodic: true,
        tc: None,
        always_guard: true,
        collisions: 1_000_000,
    }
}

/// The paper scene (N = 200) for `repro stress --long`.
pub fn paper_scene(collisions: u64) -> Case {
    Case {
        collisions,
        ..Case::walls(200, PAPER_POINT, 0)
    }
}

/// Runs `case` and, if it collapsed (or always, for the collapse case), the
/// same start with the TC guard.
pub fn run_case(case: &Case) -> Vec<Row> {
    let row = run_one(case, &ProgressBar::hidden());
    let rerun =
        case.tc.is_none() && (case.always_guard || matches!(row.outcome, Outcome::Collapse(_)));
    let mut rows = vec![row];
    if rerun {
        rows.push(run_one(&case.guarded(), &ProgressBar::hidden()));
    }
    rows
}

/// Runs `case` once with every check, advancing `progress` by the
/// collisions done (its length is set to the budget).
pub fn run_one(case: &Case, progress: &ProgressBar) -> Row {
    let name = case.name();
    let fail = |m: String| Row {
        case: name.clone(),
        outcome: Outcome::Fail(m),
        detail: String::new(),
        events: 0,
        collisions: 0,
        seconds: 0.0,
    };
    let mut cfg = case.config();
    let mut rng = seeds::rng(SEED, &case.seed_path());
    let placement = match init::place(&cfg, case.energies(), &mut rng) {
        Ok(p) => p,
        Err(e) => return fail(format!("placement: {e}")),
    };
    // The engine's time scale: d over the largest initial speed.
    let v_max = placement
        .discs
        .iter()
        .map(|d| d.speed2())
        .fold(0.0, f64::max)
        .sqrt();
    let tau = cfg.diameter / v_max;
    cfg.tc = case.tc.map(|t| t * tau);
    let mut sim = Edmd::new(cfg, placement.discs, rng);
    if let Err(v) = invariants::check(&sim) {
        return fail(format!("initial state: {v}"));
    }
    progress.set_length(case.collisions);
    let chunk = case.collisions.div_ceil(CHECKS).clamp(1, MAX_CHUNK);
    let before = sim.counts();
    let t0 = sim.time();
    let mut checks = Checks::default();
    let end = checks.run(&mut sim, case.collisions, chunk, tau, progress);
    let after = sim.counts();
    let collisions = after.collisions - before.collisions;
    let events = collisions
        + (after.wall_events - before.wall_events)
        + (after.cell_events - before.cell_events);
    let detail = format!(
        "{collisions} collisions, t = {:.4e}, {} checks{}{}{}",
        sim.time() - t0,
        checks.chunks,
        if checks.chunks > 0 {
            format!(
                ", balance <= {:.1e} of bound ({:.1e} u K)",
                checks.worst_bound_ratio, checks.worst_residual_units
            )
        } else {
            String::new()
        },
        if checks.longest_stall > 0 {
            format!(", time stalled over {} collisions", checks.longest_stall)
        } else {
            String::new()
        },
        if placement.lattice {
            ", lattice start"
        } else {
            ""
        }
    );
    let outcome = match end {
        Ok(()) => Outcome::Pass,
        Err(End::Collapse(m)) if case.collapse_acceptable() => Outcome::Collapse(m),
        Err(End::Collapse(m)) => Outcome::Fail(format!("collapse not acceptable here: {m}")),
        Err(End::Fail(m)) => Outcome::Fail(m),
    };
    Row {
        case: name,
        outcome,
        detail,
        events,
        collisions,
        seconds: checks.seconds,
    }
}

/// Why a checked run ended early.
enum End {
    /// The engine's collapse diagnostic (the state still passes the invariants).
    Collapse(String),
    /// A broken check or another engine error.
    Fail(String),
}

/// What the checks of one run measured.
#[derive(Default)]
struct Checks {
    /// Chunks run and checked.
    chunks: u64,
    /// Seconds inside [`Edmd::run`].
    seconds: f64,
    /// Largest |balance residual| / [`balance_bound`] over the chunks.
    worst_bound_ratio: f64,
    /// Largest |balance residual| / (u K), K the kinetic energy.
    worst_residual_units: f64,
    /// Longest stall, in collisions.
    longest_stall: u64,
}

/// Unit round-off of f64.
const U: f64 = f64::EPSILON / 2.0;

/// Sums over the wall hits of a chunk that scale its round-off.
#[derive(Clone, Copy, Debug, Default)]
struct WallScale {
    /// Sum of the disc's kinetic energy after each hit.
    after: f64,
    /// Sum of before + after.
    both: f64,
    /// Hits.
    hits: u64,
}

impl Observer for WallScale {
    fn wall_hit(&mut self, sim: &View<'_>, w: &WallHit) {
        let after = sim.kinetic(w.i);
        self.after += after;
        self.both += 2.0 * after - w.gain;
        self.hits += 1;
    }
}

/// Total kinetic energy, summed in disc order.
fn kinetic_energy(sim: &Edmd) -> f64 {
    (0..sim.discs().len()).map(|i| sim.kinetic(i)).sum()
}

/// First-order worst-case round-off bound on `(W - L) - (K1 - K0)` over a
/// chunk with `collisions` pair collisions among `n` discs, ledger `ledger`
/// and wall sums `walls`, between kinetic energies `k0` and `k1`.
///
/// Each ledger term (a wall's gain, a pair's loss) is a difference of
/// kinetic energies computed in at most 8 roundings, so it errs by at most
/// 8u times the energies involved: before + after for a wall (summed exactly
/// in `walls`), at most 2 K_max for a pair, with K_max <= K0 + (energy the
/// walls gave out) the largest kinetic energy the chunk can reach. Summing m
/// terms adds at most (m - 1)u times the sum of their sizes, which the same
/// energies bound; each K is a sum of n terms, (n + 3)u K; the final
/// combination three roundings more.
fn balance_bound(
    n: usize,
    collisions: u64,
    ledger: &EnergyLedger,
    walls: &WallScale,
    k0: f64,
    k1: f64,
) -> f64 {
    let k_max = k0 + walls.after;
    let scale = walls.both + 2.0 * collisions as f64 * k_max;
    let terms = (walls.hits + collisions) as f64;
    U * ((terms + 8.0) * scale
        + (n as f64 + 6.0) * (k0 + k1)
        + 3.0 * (ledger.wall_input.abs() + ledger.collision_loss))
}

impl Checks {
    /// Runs `collisions` collisions of `sim` in chunks of `chunk`, checking
    /// after each; `tau` is the engine's time scale.
    fn run(
        &mut self,
        sim: &mut Edmd,
        collisions: u64,
        chunk: u64,
        tau: f64,
        progress: &ProgressBar,
    ) -> Result<(), End> {
        let n = sim.discs().len();
        let stall_limit = n as u64 * (u64::from(COLLAPSE_COUNT) + 1) / 2;
        let mut done = 0;
        let mut stalled = 0;
        while done < collisions || stalled > 0 {
            if stalled > stall_limit {
                return Err(End::Fail(format!(
                    "simulated time stalled for {stalled} collisions with no collapse diagnostic"
                )));
            }
            let k = if done < collisions {
                chunk.min(collisions - done)
            } else {
                chunk
            };
            let k0 = kinetic_energy(sim);
            let t0 = sim.time();
            let c0 = sim.counts().collisions;
            let obs = self.run_chunk(sim, k, done)?;
            let dc = sim.counts().collisions - c0;
            self.check_balance(sim, done, dc, k0, &obs)?;
            let dt = elapsed_time(sim, t0, done)?;
            // Mean time between a disc's collisions over the chunk, 2 n dt / dc.
            if 2.0 * n as f64 * dt < dc as f64 * COLLAPSE_DT * tau {
                stalled += dc;
                self.longest_stall = self.longest_stall.max(stalled);
            } else {
                stalled = 0;
            }
            done += dc;
            self.chunks += 1;
            progress.inc(dc);
        }
        Ok(())
    }

    /// Runs one chunk of `k` collisions of `sim` (`done` before it), timed,
    /// and checks the engine's result and the state's invariants after it;
    /// the energy ledger and wall sums it recorded.
    fn run_chunk(
        &mut self,
        sim: &mut Edmd,
        k: u64,
        done: u64,
    ) -> Result<(EnergyLedger, WallScale), End> {
        let c0 = sim.counts().collisions;
        let mut obs = (EnergyLedger::default(), WallScale::default());
        let start = Instant::now();
        let result = sim.run(Stop::Collisions(k), &mut obs);
        self.seconds += start.elapsed().as_secs_f64();
        sim.synchronise();
        let state = invariants::check(sim);
        match (result, state) {
            (Err(e @ EngineError::Collapse { .. }), Ok(())) => Err(End::Collapse(e.to_string())),
            (Err(e), Ok(())) => Err(End::Fail(format!("engine: {e}"))),
            (Err(e), Err(v)) => Err(End::Fail(format!("engine: {e}; then {v}"))),
            (Ok(()), Err(v)) => Err(End::Fail(format!(
                "after {} collisions: {v}",
                done + (sim.counts().collisions - c0)
            ))),
            (Ok(()), Ok(())) => Ok(obs),
        }
    }

    /// Checks the energy balance of a chunk of `dc` collisions (`done`
    /// before it) that started at kinetic energy `k0` and recorded `obs`:
    /// `(W - L) - (K1 - K0)` within [`balance_bound`]; records the worst
    /// residual relative to the bound and to u K.
    fn check_balance(
        &mut self,
        sim: &Edmd,
        done: u64,
        dc: u64,
        k0: f64,
        (ledger, walls): &(EnergyLedger, WallScale),
    ) -> Result<(), End> {
        let k1 = kinetic_energy(sim);
        let residual = (ledger.wall_input - ledger.collision_loss) - (k1 - k0);
        let bound = balance_bound(sim.discs().len(), dc, ledger, walls, k0, k1);
        if !(residual.is_finite() && k1.is_finite()) || residual.abs() > bound {
            return Err(End::Fail(format!(
                "energy balance after {done} collisions: in {} - lost {} - dK {} = {residual:e}, bound {bound:e}",
                ledger.wall_input,
                ledger.collision_loss,
                k1 - k0
            )));
        }
        self.worst_bound_ratio = self.worst_bound_ratio.max(residual.abs() / bound);
        self.worst_residual_units = self
            .worst_residual_units
            .max(residual.abs() / (U * k1.max(k0)));
        Ok(())
    }
}

/// The simulated time `sim` advanced since `t0` (`done` collisions in), an
/// error unless it is non-negative and the time finite.
fn elapsed_time(sim: &Edmd, t0: f64, done: u64) -> Result<f64, End> {
    let dt = sim.time() - t0;
    if !(dt >= 0.0 && sim.time().is_finite()) {
        return Err(End::Fail(format!(
            "simulated time went from {t0} to {} after {done} collisions",
            sim.time()
        )));
    }
    Ok(dt)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::edmd::observer::PairCollision;

    /// The loss of the latest collision.
    #[derive(Default)]
    struct LastLoss(f64);

    impl Observer for LastLoss {
        fn pair_collision(&mut self, c: &PairCollision) {
            self.0 = c.loss;
        }
    }

    #[test]
    fn the_balance_bound_sees_one_collision_left_out() {
        let case = paper_scene(2000);
        let cfg = case.config();
        let mut rng = seeds::rng(1, &[]);
        let p = init::place(&cfg, case.energies(), &mut rng).unwrap();
        let mut sim = Edmd::new(cfg, p.discs, rng);
        let k0 = kinetic_energy(&sim);
        let mut obs = (
            (EnergyLedger::default(), WallScale::default()),
            LastLoss::default(),
        );
        sim.run(Stop::Collisions(case.collisions), &mut obs)
            .unwrap();
        let k1 = kinetic_energy(&sim);
        let ((ledger, walls), last) = obs;
        let bound = balance_bound(case.n, case.collisions, &ledger, &walls, k0, k1);
        let residual = (ledger.wall_input - ledger.collision_loss) - (k1 - k0);
        assert!(residual.abs() <= bound, "{residual:e} > {bound:e}");
        // A ledger that missed the last collision's loss is out of balance.
        assert!(
            (residual + last.0).abs() > bound,
            "one loss {:e} within the bound {bound:e}",
            last.0
        );
    }

    #[test]
    fn designs_cover_every_level() {
        let full = full_product(MATRIX_N, 1);
        assert_eq!(full.len(), 135);
        let ofat = one_factor_at_a_time(MATRIX_N, 1);
        assert_eq!(ofat.len(), 1 + 4 + 2 + 2 + 2);
        for (k, levels) in [&ETA[..], &MASS_RATIO, &ENERGY_RATIO, &AREA_FRACTION]
            .iter()
            .enumerate()
        {
            for &v in levels.iter() {
                let value = |c: &Case| [c.eta, c.mass_ratio, c.energy_ratio, c.area_fraction][k];
                assert!(ofat.iter().any(|c| value(c) == v), "factor {k} level {v}");
            }
        }
        let phi = paper_scene(1).config().area_fraction();
        assert!((phi - paper::AREA_FRACTION).abs() < 1e-12);
    }
}
