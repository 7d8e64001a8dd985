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

#[test]
fn fig1_golden_catches_eta_plus_0_01() {
    assert!(failing_statistics("fig1", "eta: 0.93", "eta: 0.94") > 0);
}

#[test]
fn fig1_golden_catches_mass_ratio_change() {
    assert!(failing_statistics("fig1", "mass_b: 5.0", "mass_b: 4.0") > 0);
}

/// A bug that gave the gaussian-labelled runs flux-weighted walls (and the
/// reverse) must fail the golden test: swap the two walls' statistics.
#[test]
fn fig1_golden_catches_gaussian_and_maxwell_walls_swapped() {
    let root = registry::project_root();
    let t = find("fig1").unwrap();
    let path = registry::scene_path(&root, "fig1");
    let out = registry::run_quiet(t, &path, scene::read(&path).unwrap(), Quality::Quick).unwrap();
    let mut swapped = Snapshot::from(&out.summary);
    for s in &mut swapped.statistics {
        s.name = s
            .name
            .replace("gaussian", "\u{0}")
            .replace("maxwell", "gaussian")
            .replace('\u{0}', "maxwell");
    }
    let g = golden::read(&golden::path(&root, "fig1")).unwrap();
    let rows = golden::compare_all(&g, &swapped, K_SIGMA);
    let failing = rows
        .iter()
        .filter(|r| !r.cmp.pass && r.golden.is_some() && r.new.is_some())
        .count();
    assert!(failing > 0, "swapped wall forms went unnoticed");
}

#[test]
fn fig3_golden_catches_eta_plus_0_01() {
    assert!(failing_statistics("fig3", "eta: 0.93", "eta: 0.94") > 0);
}

#[test]
fn fig3_golden_catches_mass_ratio_change() {
    assert!(failing_statistics("fig3", "mass_b: 5.0", "mass_b: 4.0") > 0);
}

#[test]
fn fig3_golden_catches_maxwell_walls() {
    assert!(failing_statistics("fig3", "wall: gaussian", "wall: maxwell") > 0);
}
