//! The Markdown of a calibration, `<id>.calibration.md`.

use super::table::{
    Calibration, EXCEPTION_P, EXCEPTION_RATIO, Row, exception_probability, rms_ratio,
};
use std::fmt::Write as _;

impl Calibration {
    /// The Markdown table, `<id>.calibration.md`: the headline statistics,
    /// then the exceptions, and the rms ratios.
    pub fn markdown(&self) -> String {
        let mut md = String::new();
        let head: Vec<&Row> = self.headline().collect();
        let exceptions: Vec<&Row> = self.exceptions().collect();
        self.preamble(&mut md);
        self.overview(&mut md, &head, &exceptions);
        for (title, rows) in [
            ("Headline statistics", head),
            ("Exceptions (p < 0.05 or ratio > 1.3)", exceptions),
        ] {
            rows_table(&mut md, title, &rows);
        }
        md
    }

    /// The title and what the table is of.
    fn preamble(&self, md: &mut String) {
        let first = self.files.first().map(String::as_str).unwrap_or("?");
        let (of, flag, unit, members) = if self.grouped() {
            (
                "independent groups of its replicas",
                " --from-parts",
                "group",
                format!(
                    "The replicas of the committed run in {} groups of consecutive replicas, \
                     each aggregated alone as an independent run (CONVENTIONS.md, \"Estimators \
                     and errors\"): {first} to {}.",
                    self.seeds.len(),
                    self.files.last().map(String::as_str).unwrap_or("?"),
                ),
            )
        } else {
            (
                "seeds",
                "",
                "seed",
                format!(
                    "The target at {} base seeds: k = 0 is the committed seed ({first}), \
                     k = 1..{} the derived ones (CONVENTIONS.md, \"Seeds and determinism\").",
                    self.seeds.len(),
                    self.further_seeds(),
                ),
            )
        };
        let _ = writeln!(md, "# Error bars of `{}` across {of}\n", self.target);
        let _ = writeln!(
            md,
            "Written by `repro calibrate {}{flag}` ({} quality{}; code `{}`). {members} For \
             each statistic with a quoted standard error, `ratio` = sqrt(chi2/dof) of the \
             {unit}s' values about their weighted mean, in units of the quoted errors (about 1 \
             when they are right), chi2 on dof = {} and `p` its upper tail.\n",
            self.target,
            self.quality,
            self.replicas
                .map(|r| format!(", {r} replicas a {unit}"))
                .unwrap_or_default(),
            self.code_version,
            self.further_seeds(),
        );
    }

    /// The rms ratios, the count of exceptions against chance, and the
    /// statistics with no scatter.
    fn overview(&self, md: &mut String, head: &[&Row], exceptions: &[&Row]) {
        let n = self.statistics.len();
        let below = self
            .statistics
            .iter()
            .filter(|r| r.scatter.p < EXCEPTION_P)
            .count();
        let _ = writeln!(
            md,
            "- rms ratio over the {} headline statistics: {}",
            head.len(),
            fmt_ratio(rms_ratio(head.iter().copied()))
        );
        let _ = writeln!(
            md,
            "- rms ratio over all {n} statistics with an error: {}",
            fmt_ratio(rms_ratio(&self.statistics))
        );
        let dof = self.further_seeds() as f64;
        let _ = writeln!(
            md,
            "- p < {EXCEPTION_P}: {below} of {n} ({:.1} expected by chance); \
             exceptions (p < {EXCEPTION_P} or ratio > {EXCEPTION_RATIO}): {} ({:.1} expected \
             by chance on {dof} degrees of freedom)",
            EXCEPTION_P * n as f64,
            exceptions.len(),
            exception_probability(dof) * n as f64
        );
        if let Some(r) = self.replicas.filter(|&r| r > 3) {
            let r = r as f64;
            let _ = writeln!(
                md,
                "- an error from the spread of {r} Gaussian replicas is itself uncertain: \
                 the rms ratio of a right error is then about sqrt((n-1)/(n-3)) = {:.2} \
                 (a z-score or chi-squared per degree of freedom, quoted at its exact \
                 spread, expects 1)",
                ((r - 1.0) / (r - 3.0)).sqrt()
            );
        }
        if !self.undefined.is_empty() {
            let _ = writeln!(
                md,
                "- no scatter (an error zero or undefined at some seed): {}",
                self.undefined
                    .iter()
                    .map(|s| format!("`{s}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
    }
}

/// One section of rows under `title`, "None." when there are none.
fn rows_table(md: &mut String, title: &str, rows: &[&Row]) {
    let _ = writeln!(md, "\n## {title}\n");
    if rows.is_empty() {
        let _ = writeln!(md, "None.");
        return;
    }
    let _ = writeln!(
        md,
        "| statistic | weighted mean | rms quoted error | ratio | chi2 / dof | p |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|");
    for r in rows {
        let _ = writeln!(
            md,
            "| `{}` | {:.6} | {:.2e} | {} | {:.2} / {} | {:.3} |",
            r.name,
            r.scatter.weighted_mean,
            r.typical_stderr(),
            fmt_ratio(r.scatter.ratio),
            r.scatter.chi2,
            r.scatter.dof,
            r.scatter.p
        );
    }
}

fn fmt_ratio(r: f64) -> String {
    format!("{r:.2}")
}
