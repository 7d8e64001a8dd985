//! The reference table finds every family it declares in the quick
//! summaries of the committed scenes: a renamed statistic cannot silently
//! drop its comparison with an exact or independent reference.

use repro::check::references::family_sizes;

#[test]
fn every_reference_family_compares_some_statistics() {
    let ids = ["fig1", "fig3", "fig4", "validation"];
    let loaded: Vec<_> = ids
        .iter()
        .map(|id| (*id, crate::common::quick_summary(id)))
        .collect();
    let summaries: Vec<(&str, &repro::output::Summary)> =
        loaded.iter().map(|(i, s)| (*i, s)).collect();
    for (target, pattern, n) in family_sizes(&summaries) {
        assert!(
            n > 0,
            "{target}: no statistic matches `{pattern}` with its reference"
        );
    }
}
