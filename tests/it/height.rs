//! The height study's exact control: elastic discs between flux-weighted
//! walls at one heating energy are in equilibrium (detailed balance), so
//! gamma(z) = 1 in every bin. The same run with inelastic discs must fail
//! the same test, or the test could not see a broken collision rule.

use repro::output::Summary;
use repro::scene::overrides::{Override, apply};
use repro::scene::{self, Quality};
use repro::targets::find;
use statrs::distribution::{ContinuousCDF, StudentsT};

const REPLICAS: u64 = 16;

/// The height study of the committed scene reduced to its main study, at
/// restitution `eta`, flux-weighted walls, one heating energy.
fn run(eta: f64) -> Summary {
    let root = scene::project_root();
    let path = scene::path(&root, "height");
    let sets: Vec<Override> = [
        format!("physics.eta={eta}"),
        "physics.energy_ratios=[1]".into(),
        "wall=maxwell".into(),
        "boxes.heights=[16, 32]".into(),
        "controls=[]".into(),
        format!("quality.quick.replicas={REPLICAS}"),
        "quality.quick.sample_collisions_per_disc=1500".into(),
    ]
    .iter()
    .map(|s| Override::parse(s).unwrap())
    .collect();
    let text = apply(&scene::read(&path).unwrap(), &sets).unwrap();
    find("height")
        .unwrap()
        .run_quiet(&path, text, Quality::Quick)
        .unwrap()
        .summary
}

/// The largest |gamma(z) - 1| / stderr a true gamma(z) = 1 exceeds with
/// probability 1e-3 over the `bins` bins of a box (Bonferroni, Student t
/// with replicas - 1 degrees of freedom).
fn threshold(bins: usize) -> f64 {
    let t = StudentsT::new(0.0, 1.0, (REPLICAS - 1) as f64).unwrap();
    t.inverse_cdf(1.0 - 1e-3 / (2.0 * bins as f64))
}

fn scores(s: &Summary) -> Vec<(f64, f64)> {
    [16.0, 32.0]
        .iter()
        .map(|&lz| {
            let z = s
                .get(&format!("equipartition_max_abs_z.main.lz_{lz}.ratio_1"))
                .unwrap_or_else(|| panic!("no equipartition score at Lz = {lz}"))
                .value;
            (z, threshold(lz as usize))
        })
        .collect()
}

#[test]
fn elastic_discs_between_flux_weighted_walls_are_equipartitioned_in_every_bin() {
    for (z, limit) in scores(&run(1.0)) {
        assert!(
            z < limit,
            "max |gamma(z) - 1| / stderr = {z:.2} >= {limit:.2}"
        );
    }
}

#[test]
fn inelastic_discs_fail_the_same_test() {
    for (z, limit) in scores(&run(0.93)) {
        assert!(z > limit, "inelastic discs pass: {z:.2} < {limit:.2}");
    }
}
