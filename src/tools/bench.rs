//! Engine benchmarks behind `repro bench` (throughput of the bare models,
//! no observers, no I/O).

use crate::models::random_collision::{PairSelection, RandomCollisionModel};
use crate::paper;
use crate::seeds;
use serde::Serialize;
use std::time::Instant;

/// Result of the model-2 benchmark.
#[derive(Clone, Debug, Serialize)]
pub struct Model2Bench {
    /// 2N.
    pub n_total: usize,
    /// q_avg of the run.
    pub q_avg: f64,
    /// Pair selection rule.
    pub selection: String,
    /// Collisions performed.
    pub collisions: u64,
    /// Wall-clock seconds on one thread.
    pub seconds: f64,
    /// Collisions per second on one core.
    pub collisions_per_second: f64,
}

/// Times about `collisions` collisions of the paper's model 2 (2N = `n_total`,
/// E_b/E_a = 5, H = 2, C = q_avg) on the calling thread.
pub fn model2(
    n_total: usize,
    q_avg: u64,
    collisions: u64,
    selection: PairSelection,
) -> Model2Bench {
    let model = RandomCollisionModel {
        mixture: paper::mixture(5.0),
        n_per_species: n_total / 2,
        collisions_per_step: q_avg,
        heatings_per_step: 2,
        selection,
    };
    let steps = collisions.div_ceil(q_avg);
    let mut rng = seeds::rng(1, &[]);
    let t = Instant::now();
    let out = model.run(0, steps, &mut rng);
    let seconds = t.elapsed().as_secs_f64();
    std::hint::black_box(out);
    Model2Bench {
        n_total,
        q_avg: q_avg as f64,
        selection: format!("{selection:?}"),
        collisions: out.collisions,
        seconds,
        collisions_per_second: out.collisions as f64 / seconds,
    }
}

/// Result of the event-driven engine benchmark.
#[derive(Clone, Debug, Serialize)]
pub struct EdmdBench {
    /// Discs.
    pub n: usize,
    /// Disc-disc collisions timed.
    pub collisions: u64,
    /// Wall events in the same run.
    pub wall_events: u64,
    /// Cell crossings in the same run.
    pub cell_events: u64,
    /// Stale events popped.
    pub stale_events: u64,
    /// Wall-clock seconds on one thread.
    pub seconds: f64,
    /// Disc-disc collisions per second.
    pub collisions_per_second: f64,
    /// Invariant checks passed during the run (0 without `--check`).
    pub invariant_checks: u64,
}

/// Times `collisions` disc-disc collisions of [`paper::edmd_config`] (E_b/E_a = 5) after a
/// warm-up of 20 collisions per disc, with no observers. With `check`, the
/// invariants (no overlap, inside the box, finite) are checked after every
/// hundredth of the run, and a violation is an error.
pub fn edmd(n: usize, collisions: u64, cell_size: f64, check: bool) -> anyhow::Result<EdmdBench> {
    use crate::models::edmd::{Edmd, engine::Stop, init, invariants};
    let cfg = paper::edmd_config(n, 5.0, cell_size);
    let mut rng = seeds::rng(2, &[n as u64]);
    let placement = init::place(&cfg, paper::mixture(5.0).energy, &mut rng)?;
    let mut sim = Edmd::new(cfg, placement.discs, rng);
    sim.run(Stop::Collisions(20 * n as u64), &mut ())?;
    let before = sim.counts();
    let t = Instant::now();
    let mut invariant_checks = 0;
    if check {
        let chunk = collisions.div_ceil(100).max(1);
        let mut done = 0;
        while done < collisions {
            let k = chunk.min(collisions - done);
            sim.run(Stop::Collisions(k), &mut ())?;
            sim.synchronise();
            invariants::check(&sim)?;
            invariant_checks += 1;
            done += k;
        }
    } else {
        sim.run(Stop::Collisions(collisions), &mut ())?;
    }
    let seconds = t.elapsed().as_secs_f64();
    let after = sim.counts();
    Ok(EdmdBench {
        n,
        collisions: after.collisions - before.collisions,
        wall_events: after.wall_events - before.wall_events,
        cell_events: after.cell_events - before.cell_events,
        stale_events: after.stale_events - before.stale_events,
        seconds,
        collisions_per_second: (after.collisions - before.collisions) as f64 / seconds,
        invariant_checks,
    })
}
