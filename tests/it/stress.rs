//! The fast part of the numerical stress suite (`repro stress --fast`; the
//! full one is `repro stress`, see src/stress/). Every case must end
//! acceptably: its checks hold, or (low eta only) the engine diagnoses an
//! inelastic collapse that the TC guard then holds off.

use indicatif::ProgressBar;
use repro::stress::{self, Design, Outcome, Row};

fn run(design: &Design) -> Vec<Row> {
    let rows = stress::run(design, &ProgressBar::hidden());
    println!("{}", stress::markdown(&rows));
    rows
}

fn assert_all_ok(rows: &[Row]) {
    let failed: Vec<String> = rows
        .iter()
        .filter(|r| !r.outcome.ok())
        .map(|r| format!("{}: {:?}", r.case, r.outcome))
        .collect();
    assert!(failed.is_empty(), "failed cases:\n{}", failed.join("\n"));
}

fn only<F: FnOnce(&mut Design, Design)>(pick: F) -> Design {
    let mut d = Design {
        edmd: Vec::new(),
        model2: Vec::new(),
        model3: Vec::new(),
    };
    pick(&mut d, Design::fast());
    d
}

#[test]
fn edmd_one_factor_at_a_time() {
    let rows = run(&only(|d, fast| {
        d.edmd = fast
            .edmd
            .into_iter()
            .filter(|c| c != &stress::edmd::collapse_case())
            .collect();
    }));
    assert_eq!(rows.len(), 11, "every level of every factor once");
    assert_all_ok(&rows);
}

#[test]
fn collapse_is_diagnosed_and_the_tc_guard_holds_it_off() {
    let rows = stress::edmd::run_case(&stress::edmd::collapse_case());
    println!("{}", stress::markdown(&rows));
    assert_eq!(rows.len(), 2, "the case and its guarded rerun");
    match &rows[0].outcome {
        Outcome::Collapse(m) => assert!(m.contains("inelastic collapse"), "{m}"),
        other => panic!("expected a collapse diagnostic, got {other:?}"),
    }
    assert_eq!(rows[1].outcome, Outcome::Pass, "{}", rows[1].detail);
    assert!(rows[1].case.ends_with("+TC guard"));
}

#[test]
fn model2_up_to_q_avg_1e4() {
    let rows = run(&only(|d, fast| d.model2 = fast.model2));
    assert!(rows.iter().any(|r| r.case.ends_with("q_avg=10000")));
    assert_all_ok(&rows);
}

#[test]
fn model3_closed_form_against_the_dense_solve_down_to_f_1e_12() {
    let rows = run(&only(|d, fast| d.model3 = fast.model3));
    assert!(rows.iter().any(|r| r.case.ends_with("f=1e-12")));
    assert_all_ok(&rows);
}
