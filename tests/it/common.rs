//! Helpers shared by the integration tests: event-driven starts and boxes,
//! and the quick summaries of the committed scenes.

use repro::check::golden::{self, Snapshot};
use repro::models::edmd::config::DEFAULT_CELL_SIZE;
use repro::models::edmd::{Boundary, Config, Edmd, init};
use repro::output::Summary;
use repro::scene::{self, Quality};
use repro::seeds;
use repro::target::RunContext;
use repro::targets::find;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// The quick-quality summary of target `id` from its committed scene,
/// computed once per test binary: the golden test and the physics checks
/// that assert on the same summary share one run (a second caller waits
/// for the first). Runs are deterministic, so sharing changes no result.
pub fn quick_summary(id: &str) -> Summary {
    quick_run(id).0
}

/// The golden snapshot (with jackknife deviations) of the same run as
/// [`quick_summary`].
pub fn quick_snapshot(id: &str) -> Snapshot {
    quick_run(id).1
}

fn quick_run(id: &str) -> (Summary, Snapshot) {
    type Cells = Mutex<HashMap<String, Arc<OnceLock<(Summary, Snapshot)>>>>;
    static CELLS: OnceLock<Cells> = OnceLock::new();
    let cell = CELLS
        .get_or_init(Cells::default)
        .lock()
        .unwrap()
        .entry(id.to_string())
        .or_default()
        .clone();
    cell.get_or_init(|| {
        let root = scene::project_root();
        let path = scene::path(&root, id);
        let text = scene::read(&path).unwrap();
        let ctx = RunContext::quiet(&path, text, Quality::Quick);
        let (out, snap) = golden::run(find(id).unwrap(), &ctx).unwrap();
        (out.summary, snap)
    })
    .clone()
}

/// A simulation of `cfg` from a random start with mean energies `energy`,
/// seeded by the stream `path` below `seed`.
pub fn start(cfg: &Config, energy: [f64; 2], seed: u64, path: &[u64]) -> Edmd {
    let mut rng = seeds::rng(seed, path);
    let p = init::place(cfg, energy, &mut rng).unwrap();
    Edmd::new(cfg.clone(), p.discs, rng)
}

/// A square box, periodic in both directions, of `n` discs (half of each
/// species, m_a = 1) at area fraction `phi`.
pub fn periodic(n: usize, phi: f64, eta: f64, mass_b: f64) -> Config {
    let l = (n as f64 * std::f64::consts::PI / 4.0 / phi).sqrt();
    Config {
        lx: l,
        lz: l,
        diameter: 1.0,
        n: [n / 2, n - n / 2],
        mass: [1.0, mass_b],
        eta: [[eta; 2]; 2],
        boundary: Boundary::Periodic,
        tc: None,
        cell_size: DEFAULT_CELL_SIZE,
    }
}
