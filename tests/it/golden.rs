//! Golden tests: every registered target, recomputed at `quick` quality,
//! must agree with `golden/<id>.snap` statistic by statistic within
//! `golden::K_SIGMA` combined standard errors (normal scores of Welch's t;
//! exact values to ~1e-9), and the joint rotation test over all statistics
//! (`golden::family`), which takes their correlations from the replicas'
//! jackknife deviations stored in the snapshot, must not reject.
//!
//! Review workflow (README, "Reviewing snapshot changes"): a failing run
//! writes `golden/<id>.snap.new` (never under CI=true); accept it with
//! `cargo insta review`, or rerun with `INSTA_UPDATE=always cargo test`.

use crate::common::quick_snapshot;
use repro::check::golden::{self, K_SIGMA};
use repro::scene;
use repro::targets::TARGETS;

fn update_requested() -> bool {
    std::env::var("INSTA_UPDATE").is_ok_and(|v| v == "always")
}

#[test]
fn every_target_matches_its_golden_snapshot() {
    let root = scene::project_root();
    let mut failures = Vec::new();
    // A study run by name only (height_long) shares its code with a target
    // that is here; its quick profile is too short to be a snapshot.
    for t in TARGETS.iter().filter(|t| t.in_all) {
        let new = quick_snapshot(t.id);
        let verdict = golden::read(&golden::path(&root, t.id))
            .map(|g| golden::compare_all(&g, &new, K_SIGMA));
        let pass = match &verdict {
            Ok(rows) => {
                let pass = golden::within_noise(rows);
                if !pass {
                    let bad: Vec<_> = rows.iter().filter(|r| !r.cmp.pass).cloned().collect();
                    eprintln!("{}", golden::markdown(t.id, &bad, K_SIGMA));
                    eprintln!("{:?}", golden::family(rows));
                }
                pass
            }
            Err(e) => {
                eprintln!("{e}");
                false
            }
        };
        if pass && !update_requested() {
            continue;
        }
        // Out of tolerance (or asked to update): hand the new summary to insta,
        // which writes golden/<id>.snap.new for review (or the .snap itself
        // under INSTA_UPDATE=always, and nothing under CI).
        insta::with_settings!({
            snapshot_path => "../../golden",
            prepend_module_to_snapshot => false,
            omit_expression => true,
        }, {
            insta::assert_yaml_snapshot!(t.id, new);
        });
        if !pass && !update_requested() {
            failures.push(t.id);
        }
    }
    assert!(
        failures.is_empty(),
        "outside {K_SIGMA} sigma of golden: {failures:?}"
    );
}
