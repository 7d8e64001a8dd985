//! The golden comparison must catch physics changes: each mutation of the
//! scene below makes the `quick` summary fail the golden comparison (a
//! statistic outside k sigma, or the joint rotation test).
//!
//! What the quick snapshots can resolve, measured with honest (Student-t)
//! errors and the correlation-aware joint test (p-values of the rotation
//! test; 1e-5 is the smallest of its 1e5 directions): Fig. 4 sees
//! eta + 0.01 (p = 1e-5) and m_b 5 -> 4 (1e-5). The event-driven Figs. 1
//! and 3, at 4 replicas of 300 collisions per disc, do not resolve eta +
//! 0.01 (the bulk-gamma shift, about 0.005, is below one quick standard
//! error), so their bites are eta - 0.03 (Fig. 1: p = 1e-5; Fig. 3:
//! p = 1.1e-3, just above the level, and caught by statistics beyond
//! 4 sigma), m_b 5 -> 3 (3e-5 and 1e-5) and, for Fig. 3, Maxwell walls
//! (2.4e-4). Finer changes are the paper-quality report's job, not the
//! CI's.

use repro::check::golden::{self, K_SIGMA};
use repro::scene::{self, Quality};
use repro::target::RunContext;
use repro::targets::find;

/// Whether the golden comparison rejects the scene mutated `from` -> `to`.
fn rejected(id: &str, from: &str, to: &str) -> bool {
    let root = scene::project_root();
    let t = find(id).unwrap();
    let path = scene::path(&root, id);
    let text = scene::read(&path).unwrap();
    assert!(text.contains(from), "scene has no `{from}`");
    let mutated = text.replacen(from, to, 1);
    let ctx = RunContext::quiet(&path, mutated, Quality::Quick);
    let (_, new) = golden::run(t, &ctx).unwrap();
    let g = golden::read(&golden::path(&root, id)).unwrap();
    let rows = golden::compare_all(&g, &new, K_SIGMA);
    eprintln!("{id} {from} -> {to}: {:?}", golden::family(&rows));
    !golden::passes(&rows)
}

#[test]
fn fig4_golden_catches_eta_plus_0_01() {
    assert!(
        rejected("fig4", "eta: 0.93", "eta: 0.94"),
        "eta 0.93 -> 0.94 went unnoticed"
    );
}

#[test]
fn fig4_golden_catches_mass_ratio_change() {
    assert!(
        rejected("fig4", "mass_b: 5.0", "mass_b: 4.0"),
        "m_b 5 -> 4 went unnoticed"
    );
}

#[test]
fn fig1_golden_catches_eta_minus_0_03() {
    assert!(rejected("fig1", "eta: 0.93", "eta: 0.90"));
}

#[test]
fn fig1_golden_catches_mass_ratio_change() {
    assert!(rejected("fig1", "mass_b: 5.0", "mass_b: 3.0"));
}

/// A bug that gave the gaussian-labelled runs flux-weighted walls (and the
/// reverse) must fail the golden test: swap the two walls' statistics.
#[test]
fn fig1_golden_catches_gaussian_and_maxwell_walls_swapped() {
    let root = scene::project_root();
    let t = find("fig1").unwrap();
    let path = scene::path(&root, "fig1");
    let ctx = RunContext::quiet(&path, scene::read(&path).unwrap(), Quality::Quick);
    let (_, mut swapped) = golden::run(t, &ctx).unwrap();
    for s in &mut swapped.statistics {
        s.name = s
            .name
            .replace("gaussian", "\u{0}")
            .replace("maxwell", "gaussian")
            .replace('\u{0}', "maxwell");
    }
    let g = golden::read(&golden::path(&root, "fig1")).unwrap();
    let rows = golden::compare_all(&g, &swapped, K_SIGMA);
    assert!(!golden::passes(&rows), "swapped wall forms went unnoticed");
}

#[test]
fn fig3_golden_catches_eta_minus_0_03() {
    assert!(rejected("fig3", "eta: 0.93", "eta: 0.90"));
}

#[test]
fn fig3_golden_catches_mass_ratio_change() {
    assert!(rejected("fig3", "mass_b: 5.0", "mass_b: 3.0"));
}

#[test]
fn fig3_golden_catches_maxwell_walls() {
    assert!(rejected("fig3", "wall: gaussian", "wall: maxwell"));
}
