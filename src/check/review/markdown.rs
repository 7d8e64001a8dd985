//! The text of a review: one line a target for the terminal, and the
//! Markdown of a pull-request comment.

use super::{Review, Sides, Status};
use crate::check::golden::{K_SIGMA, Row};
use std::collections::BTreeMap;
use std::fmt::Write;

fn est(e: Option<(f64, f64)>) -> String {
    match e {
        Some((v, 0.0)) => format!("{v}"),
        Some((v, s)) => format!("{v:.6} ± {s:.2e}"),
        None => "—".into(),
    }
}

pub(super) fn z_text(r: &Row) -> String {
    match (r.golden, r.new) {
        (None, _) => "added".into(),
        (_, None) => "removed".into(),
        _ if r.cmp.z.is_finite() => format!("{:+.2}", r.cmp.z),
        _ => format!("{}", r.cmp.z),
    }
}

fn table(rows: &[&Row]) -> String {
    let mut s = String::from("| statistic | base | head | z |\n|---|---|---|---|\n");
    for r in rows {
        let _ = writeln!(
            s,
            "| `{}` | {} | {} | {} |",
            r.name,
            est(r.golden),
            est(r.new),
            z_text(r)
        );
    }
    s
}

/// A target's one-line summary, for the terminal and the table.
pub fn line(r: &Review) -> String {
    let flagged = r.flagged().count();
    let mut s = format!(
        "{}: {} ({} statistics, {} changed, {flagged} beyond {K_SIGMA} sigma or one-sided; {} plotted points changed)",
        r.id,
        r.status,
        r.statistics,
        r.changed.len(),
        r.points_changed
    );
    for n in &r.notes {
        let _ = write!(s, "; {n}");
    }
    s
}

/// The Markdown of a pull-request comment: a table of the targets, then
/// per changed target its flagged statistics, the others folded, and the
/// overlay images (`images[id]`: paths relative to the Markdown file).
pub fn markdown(
    reviews: &[Review],
    sides: &Sides,
    images: &BTreeMap<String, Vec<String>>,
) -> String {
    let mut s = format!(
        "## repro diff: {} → {}\n\n\
         z: the change in combined standard errors (normal score of Welch's t). \
         \"within noise\" is the golden test's rule: every |z| ≤ {K_SIGMA} and the joint \
         test where replica deviations exist.\n\n\
         | target | result | statistics | changed | flagged | points changed | notes |\n\
         |---|---|---|---|---|---|---|\n",
        sides.base, sides.head
    );
    let mut order: Vec<&Review> = reviews.iter().collect();
    order.sort_by(|a, b| b.status.cmp(&a.status).then(a.id.cmp(&b.id)));
    for r in &order {
        let status = match r.status {
            Status::Moved => "**moved**".to_string(),
            st => st.to_string(),
        };
        let _ = writeln!(
            s,
            "| {} | {status} | {} | {} | {} | {} | {} |",
            r.id,
            r.statistics,
            r.changed.len(),
            r.flagged().count(),
            r.points_changed,
            r.notes.join("; ")
        );
    }
    for r in order.iter().filter(|r| r.status != Status::Identical) {
        let _ = write!(s, "\n### {}: {}\n\n", r.id, r.status);
        let flagged: Vec<&Row> = r.flagged().collect();
        let rest: Vec<&Row> = r.changed.iter().filter(|x| x.cmp.pass).collect();
        if !flagged.is_empty() {
            s.push_str(&table(&flagged));
        }
        if !rest.is_empty() {
            let _ = write!(
                s,
                "\n<details><summary>{} changed statistics within {K_SIGMA} sigma</summary>\n\n{}\n</details>\n",
                rest.len(),
                table(&rest)
            );
        }
        for img in images.get(&r.id).into_iter().flatten() {
            let _ = write!(s, "\n![{img}]({img})\n");
        }
    }
    s
}
