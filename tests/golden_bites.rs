//! The golden comparison must catch physics changes: each mutation of the
//! scene below makes the `quick` summary leave the golden tolerance.

use repro::golden::{self, K_SIGMA, Snapshot};
use repro::registry::{self, find};
use repro::scene::{self, Quality};

fn failing_statistics(id: &str, from: &str, to: &str) -> usize {
    let root = registry::project_root();
    let t = find(id).unwrap();
    let path = registry::scene_path(&root, id);
    let text = scene::read(&path).unwrap();
    assert!(text.contains(from), "scene has no `{from}`");
    let mutated = text.replacen(from, to, 1);
    let out = registry::run_quiet(t, &path, mutated, Quality::Quick).unwrap();
    let g = golden::read(&golden::path(&root, id)).unwrap();
    let rows = golden::compare_all(&g, &Snapshot::from(&out.summary), K_SIGMA);
    rows.iter().filter(|r| !r.cmp.pass).count()
}

#[test]
fn fig4_golden_catches_eta_plus_0_01() {
    let n = failing_statistics("fig4", "eta: 0.93", "eta: 0.94");
    assert!(n > 0, "eta 0.93 -> 0.94 went unnoticed");
}

#[test]
fn fig4_golden_catches_mass_ratio_change() {
    let n = failing_statistics("fig4", "mass_b: 5.0", "mass_b: 4.0");
    assert!(n > 0, "m_b 5 -> 4 went unnoticed");
}
