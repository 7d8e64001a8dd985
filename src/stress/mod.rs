//! The numerical stress suite behind `repro stress`:
//! every model at the edges of its parameter space, each case with a bounded
//! amount of work, checked and timed. One file a model: [`edmd`] (model 1,
//! the parameter matrix, large N, inelastic collapse, the long run),
//! [`model2`] (large q_avg) and [`model3`] (closed form against a dense
//! linear solve as f -> 0).
//!
//! A [`Design`] says which cases run: [`Design::full`] for `repro stress`,
//! [`Design::fast`] for `cargo test` (tests/stress.rs). The result is one
//! [`Row`] per case, written as a Markdown table and a CSV.

pub mod edmd;
pub mod model2;
pub mod model3;

use indicatif::ProgressBar;
use rayon::prelude::*;
use serde::Serialize;

/// Base seed of every stress case; a case's stream is derived
/// from its parameters, so it does not depend on the design that runs it.
pub(crate) const SEED: u64 = 5;

/// How a case ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Every check held.
    Pass,
    /// The engine stopped with an inelastic-collapse diagnostic where one is
    /// an acceptable end (low eta; see `edmd::Case::collapse_acceptable`).
    Collapse(String),
    /// A check failed, or the run ended in a way not acceptable for the case.
    Fail(String),
}

impl Outcome {
    /// Whether the outcome is acceptable.
    pub fn ok(&self) -> bool {
        !matches!(self, Self::Fail(_))
    }

    /// Short label for the table.
    pub(crate) fn label(&self) -> &'static str {
        match self {
            Self::Pass => "pass",
            Self::Collapse(_) => "collapse (diagnosed)",
            Self::Fail(_) => "FAIL",
        }
    }
}

/// One case of the suite.
#[derive(Clone, Debug)]
pub struct Row {
    /// Case name (model and parameters).
    pub case: String,
    /// How it ended.
    pub outcome: Outcome,
    /// What was measured (checks, errors, condition numbers).
    pub detail: String,
    /// Events processed (model-specific, see each module; 0 for model 3).
    pub events: u64,
    /// Collisions among them.
    pub collisions: u64,
    /// Core-seconds spent in the model's own loop (checks excluded).
    pub seconds: f64,
}

impl Row {
    /// Events per core-second, where the case has events.
    pub(crate) fn events_per_second(&self) -> Option<f64> {
        (self.events > 0 && self.seconds > 0.0).then(|| self.events as f64 / self.seconds)
    }

    /// Collisions per core-second, where the case has collisions.
    pub fn collisions_per_second(&self) -> Option<f64> {
        (self.collisions > 0 && self.seconds > 0.0).then(|| self.collisions as f64 / self.seconds)
    }

    /// The outcome's message, if it has one, else the detail.
    fn message(&self) -> String {
        match &self.outcome {
            Outcome::Pass => self.detail.clone(),
            Outcome::Collapse(m) | Outcome::Fail(m) => {
                if self.detail.is_empty() {
                    m.clone()
                } else {
                    format!("{m}; {}", self.detail)
                }
            }
        }
    }
}

/// Which cases run.
#[derive(Clone, Debug)]
pub struct Design {
    /// Event-driven cases.
    pub edmd: Vec<edmd::Case>,
    /// Model-2 cases.
    pub model2: Vec<model2::Case>,
    /// Model-3 cases.
    pub model3: Vec<model3::Case>,
}

impl Design {
    /// `repro stress`: the full EDMD product at N = 200, large-N cases up to
    /// 2e5, the collapse case, model 2 up to q_avg = 1e4, model 3 down to
    /// f = 1e-12.
    pub fn full() -> Self {
        // The longest cases first, so that the others fill in beside them.
        let mut cases = edmd::large_n();
        cases.push(edmd::collapse_case());
        cases.extend(edmd::full_product(
            edmd::MATRIX_N,
            edmd::MATRIX_COLLISIONS_PER_DISC,
        ));
        Self {
            edmd: cases,
            model2: model2::cases(model2::FULL_HEATINGS_PER_PARTICLE),
            model3: model3::cases(),
        }
    }

    /// `cargo test`: one factor at a time around the paper's point, the
    /// collapse case, model 2 up to q_avg = 1e4 with shorter runs, model 3
    /// in full (it is cheap).
    pub fn fast() -> Self {
        let mut cases = edmd::one_factor_at_a_time(edmd::MATRIX_N, edmd::FAST_COLLISIONS_PER_DISC);
        cases.push(edmd::collapse_case());
        Self {
            edmd: cases,
            model2: model2::cases(model2::FAST_HEATINGS_PER_PARTICLE),
            model3: model3::cases(),
        }
    }

    /// Number of cases (EDMD cases that collapse add a guarded rerun).
    pub fn len(&self) -> usize {
        self.edmd.len() + self.model2.len() + self.model3.len()
    }

    /// Whether the design has no case.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Runs every case of `design` (in parallel over cases; each case runs on
/// one thread), advancing `progress` by one a case. Rows come back in the
/// design's order whatever the thread count.
pub fn run(design: &Design, progress: &ProgressBar) -> Vec<Row> {
    progress.set_length(design.len() as u64);
    let mut rows = par_rows(&design.edmd, edmd::run_case, progress);
    rows.extend(par_rows(
        &design.model2,
        |c| vec![model2::run_case(c)],
        progress,
    ));
    rows.extend(par_rows(
        &design.model3,
        |c| vec![model3::run_case(c)],
        progress,
    ));
    rows
}

/// The rows of every case, run in parallel, in the order of `cases`.
fn par_rows<C: Sync>(
    cases: &[C],
    run: impl Fn(&C) -> Vec<Row> + Sync,
    progress: &ProgressBar,
) -> Vec<Row> {
    cases
        .par_iter()
        .flat_map_iter(|c| {
            let rows = run(c);
            progress.inc(1);
            rows
        })
        .collect()
}

fn rate(x: Option<f64>) -> String {
    x.map_or_else(|| "-".into(), |r| format!("{r:.3e}"))
}

/// The rows as a Markdown table: case, outcome, events and collisions per
/// core-second, detail.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "| case | outcome | events/s | collisions/s | detail |\n|---|---|---:|---:|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            r.case,
            r.outcome.label(),
            rate(r.events_per_second()),
            rate(r.collisions_per_second()),
            r.message().replace('|', "/"),
        ));
    }
    let failed = rows.iter().filter(|r| !r.outcome.ok()).count();
    s.push_str(&format!(
        "\n{} cases, {} failed; rates per core-second (2-core machine, shared: indicative).\n",
        rows.len(),
        failed
    ));
    s
}

#[derive(Serialize)]
struct CsvRow<'a> {
    case: &'a str,
    outcome: &'a str,
    ok: bool,
    events: u64,
    collisions: u64,
    seconds: f64,
    events_per_second: Option<f64>,
    collisions_per_second: Option<f64>,
    detail: String,
}

/// The rows as CSV (`case,outcome,ok,events,collisions,seconds,
/// events_per_second,collisions_per_second,detail`).
pub fn csv(rows: &[Row]) -> anyhow::Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(CsvRow {
            case: &r.case,
            outcome: r.outcome.label(),
            ok: r.outcome.ok(),
            events: r.events,
            collisions: r.collisions,
            seconds: r.seconds,
            events_per_second: r.events_per_second(),
            collisions_per_second: r.collisions_per_second(),
            detail: r.message(),
        })?;
    }
    Ok(w.into_inner()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(outcome: Outcome) -> Row {
        Row {
            case: "c".into(),
            outcome,
            detail: "d".into(),
            events: 10,
            collisions: 4,
            seconds: 2.0,
        }
    }

    #[test]
    fn a_failure_is_counted_and_written() {
        let rows = [row(Outcome::Pass), row(Outcome::Fail("broken".into()))];
        assert!(markdown(&rows).contains("2 cases, 1 failed"));
        let text = String::from_utf8(csv(&rows).unwrap()).unwrap();
        assert!(text.starts_with("case,outcome,ok,"), "{text}");
        assert!(
            text.contains("c,FAIL,false,10,4,2.0,5.0,2.0,broken; d"),
            "{text}"
        );
        assert!(row(Outcome::Collapse("x".into())).outcome.ok());
    }
}
