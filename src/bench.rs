//! Engine benchmarks behind `repro bench` (throughput of the bare models,
//! no observers, no I/O).

use crate::models::Mixture;
use crate::models::random_collision::{PairSelection, RandomCollisionModel};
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
        mixture: Mixture {
            eta: 0.93,
            mass: [1.0, 5.0],
            energy: [1.0, 5.0],
        },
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
