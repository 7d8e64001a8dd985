//! Physics claims of the sweep figure (bulk gamma against E_b/E_a from the
//! event-driven discs, model 2 and model 3 at the bulk mean q), checked at
//! its two ends, E_b/E_a = 1 and 100, with more replicas than the quick
//! profile so that each claim holds by a wide margin of K_SIGMA standard errors.

use repro::output::Summary;
use repro::scene::{self, Quality};
use repro::targets::find;
use std::sync::OnceLock;

/// Standard errors a claimed difference must exceed.
const K_SIGMA: f64 = 4.0;

fn ends() -> &'static Summary {
    static SUMMARY: OnceLock<Summary> = OnceLock::new();
    SUMMARY.get_or_init(|| {
        let root = scene::project_root();
        let path = scene::path(&root, "sweep_gamma");
        let text = scene::read(&path).unwrap();
        let from = "values: [1, 2, 5, 10, 25, 50, 100]";
        assert!(text.contains(from), "scene has no `{from}`");
        let quick = "quick:\n    replicas: 4\n";
        assert!(text.contains(quick), "scene has no `{quick}`");
        let text = text.replacen(from, "values: [1, 100]", 1).replacen(
            quick,
            "quick:\n    replicas: 12\n",
            1,
        );
        let t = find("sweep_gamma").unwrap();
        t.run_quiet(&path, text, Quality::Quick).unwrap().summary
    })
}

/// `(value, stderr)` of statistic `name`.
fn get(name: &str) -> (f64, f64) {
    let s = ends()
        .get(name)
        .unwrap_or_else(|| panic!("no statistic `{name}`"));
    (s.value, s.stderr)
}

/// The heating mechanism is remembered in the bulk by every model: gamma
/// falls from E_b/E_a = 1 to 100 by many standard errors (CONVENTIONS.md; the
/// paper's claim, carried to a hundredfold heating contrast).
#[test]
fn every_model_remembers_the_heating_in_the_bulk() {
    for model in ["edmd", "model2", "model3"] {
        let (drop, se) = get(&format!(
            "gamma_drop.{model}.energy_ratio_1_to_energy_ratio_100"
        ));
        assert!(
            drop > K_SIGMA * se,
            "{model}: gamma drop {drop} +- {se} from E_b/E_a = 1 to 100"
        );
    }
}

/// At the same mean q the event-driven bulk remembers the heating less than
/// the mean-field models: its gamma falls by less from E_b/E_a = 1 to 100
/// than model 3's and model 2's. Pooling the whole box instead of its
/// central half (where the wall-heated discs sit) breaks this.
#[test]
fn the_event_driven_bulk_remembers_less_than_the_mean_field_models() {
    let tag = "energy_ratio_1_to_energy_ratio_100";
    let (edmd, se1) = get(&format!("gamma_drop.edmd.{tag}"));
    for model in ["model2", "model3"] {
        let (other, se2) = get(&format!("gamma_drop.{model}.{tag}"));
        let sigma = se1.hypot(se2);
        assert!(
            other - edmd > K_SIGMA * sigma,
            "edmd drop {edmd} +- {se1} vs {model} drop {other} +- {se2}"
        );
    }
}
