//! The verdict table at the top of the report: each claim of the paper, in
//! its order, with the paper's statement or value, the reproduced numbers
//! with their errors, and a verdict computed from them by a stated rule.
//! Nothing here is typed by hand but the claims and the rules.

use crate::output::{Statistic, Summary};
use crate::stats::Estimate;

/// How a claim is judged.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Rule {
    /// Every pairwise difference between the heating cases exceeds
    /// [`DISTINCT_SIGMA`] combined standard errors.
    Distinct,
    /// Every estimate lies within [`COINCIDE_SIGMA`] standard errors of its
    /// exact value.
    Exact,
    /// A difference lies within [`COINCIDE_SIGMA`] standard errors of zero.
    Coincide,
    /// Each value lies within half a unit of the paper's last digit.
    Digits,
    /// Every listed difference is positive by more than [`DISTINCT_SIGMA`].
    Increasing,
    /// The largest deviation of gamma(z) from the bulk gamma over the
    /// central half is below [`FLAT_FRACTION`] of the bulk gamma.
    NearlyConstant,
    /// The magnitude of a difference at the largest box against the
    /// smallest: shrinks or grows by more than [`DISTINCT_SIGMA`] combined
    /// standard errors, else no significant change.
    Shrinks,
}

/// Combined standard errors a difference must exceed to count.
const DISTINCT_SIGMA: f64 = 5.0;
/// Standard errors within which two values coincide.
const COINCIDE_SIGMA: f64 = 3.0;
/// Largest relative deviation from the bulk gamma over the central half
/// that is "nearly constant".
const FLAT_FRACTION: f64 = 0.1;

impl Rule {
    fn text(self) -> String {
        match self {
            Rule::Distinct => format!(
                "holds if every pairwise difference exceeds {DISTINCT_SIGMA} combined standard errors"
            ),
            Rule::Exact => {
                format!(
                    "holds if every value is within {COINCIDE_SIGMA} standard errors of its exact value"
                )
            }
            Rule::Coincide => format!(
                "coincide if the difference is within {COINCIDE_SIGMA} standard errors of 0, else differ by z sigma"
            ),
            Rule::Digits => "reproduced if each value rounds to the paper's digits".into(),
            Rule::Increasing => {
                format!("holds if each step up exceeds {DISTINCT_SIGMA} combined standard errors")
            }
            Rule::Shrinks => format!(
                "shrinks (grows) if |spread| at the tallest box is below (above) its value in the \
                 lowest by more than {DISTINCT_SIGMA} combined standard errors; each case against \
                 the cooling gamma: coincide within {COINCIDE_SIGMA} sigma, else differ by z sigma"
            ),
            Rule::NearlyConstant => format!(
                "holds if the largest deviation of gamma(z) from the bulk gamma over the central \
                 half is below {FLAT_FRACTION} of the bulk gamma"
            ),
        }
    }
}

/// One row of the table.
struct Row {
    claim: &'static str,
    paper: String,
    reproduced: String,
    rule: Rule,
    verdict: String,
}

fn fmt(e: Estimate) -> String {
    crate::output::format_estimate(&Statistic::new("", e))
}

/// The statistics the verdicts read, by target id.
struct Lookup<'a>(&'a [(&'a str, &'a Summary)]);

impl Lookup<'_> {
    fn get(&self, id: &str, name: &str) -> Option<Estimate> {
        let (_, s) = self.0.iter().find(|(i, _)| *i == id)?;
        s.get(name).map(Statistic::estimate)
    }
}

/// The verdict of `Rule::Distinct` on named estimates.
fn distinct(values: &[(String, Estimate)]) -> String {
    let mut worst = f64::INFINITY;
    for (i, (_, a)) in values.iter().enumerate() {
        for (_, b) in &values[i + 1..] {
            let d = a.minus(*b);
            worst = worst.min((d.value / d.stderr).abs());
        }
    }
    if worst > DISTINCT_SIGMA {
        format!("holds (smallest pairwise difference {worst:.1} sigma)")
    } else {
        format!("does not hold (smallest pairwise difference {worst:.1} sigma)")
    }
}

fn listing(values: &[(String, Estimate)]) -> String {
    values
        .iter()
        .map(|(k, e)| format!("{k}: {}", fmt(*e)))
        .collect::<Vec<_>>()
        .join("; ")
}

fn coincide(d: Estimate) -> String {
    let z = d.value / d.stderr;
    if z.abs() < COINCIDE_SIGMA {
        format!("coincide (z = {z:.1})")
    } else {
        format!("differ by {z:.1} sigma")
    }
}

const CASES: [f64; 3] = [1.0, 5.0, 25.0];

fn case_label(r: f64) -> String {
    format!("E_b/E_a = {r}")
}

/// The bulk-gamma claims of one profile figure.
fn bulk_depends(l: &Lookup, id: &str) -> Option<(String, String)> {
    let values: Vec<(String, Estimate)> = CASES
        .iter()
        .map(|&r| {
            Some((
                case_label(r),
                l.get(id, &format!("bulk_gamma.gaussian.ratio_{r}"))?,
            ))
        })
        .collect::<Option<_>>()?;
    Some((listing(&values), distinct(&values)))
}

fn rows(l: &Lookup) -> Vec<Row> {
    let mut rows = Vec::new();
    let mut push = |claim, paper: &str, rule, body: Option<(String, String)>| {
        let (reproduced, verdict) =
            body.unwrap_or_else(|| ("—".into(), "not computed (summary missing)".into()));
        rows.push(Row {
            claim,
            paper: paper.into(),
            reproduced,
            rule,
            verdict,
        });
    };

    // 1. gamma at the walls is set by the heating.
    let walls = (|| {
        let mut zs = Vec::new();
        let mut exact_value = f64::NAN;
        for &r in &CASES {
            let exact = l.get(
                "fig1",
                &format!("emission_energy_over_heating_exact.gaussian.ratio_{r}"),
            )?;
            exact_value = exact.value;
            for s in ["a", "b"] {
                let e = l.get(
                    "fig1",
                    &format!("emission_energy_over_heating.{s}.gaussian.ratio_{r}"),
                )?;
                zs.push((e.value - exact.value) / e.stderr);
            }
        }
        let q0 = l.get("fig3", "gamma_q0.ratio_5")?;
        let q0_exact = l.get("fig3", "gamma_q0_exact.ratio_5")?;
        zs.push((q0.value - q0_exact.value) / q0.stderr);
        let worst = zs.iter().fold(0.0f64, |m, z| m.max(z.abs()));
        let verdict = if worst < COINCIDE_SIGMA {
            format!("holds (largest z in magnitude {worst:.1})")
        } else {
            format!("does not hold (largest z in magnitude {worst:.1})")
        };
        Some((
            format!(
                "emitted energy / heating energy against its exact value {exact_value} for both \
                 species and cases (Fig. 1, gaussian walls); gamma(q = 0) at E_b/E_a = 5: {} (exact {})",
                fmt(q0),
                q0_exact.value
            ),
            verdict,
        ))
    })();
    push(
        "gamma at the walls is set by the heating",
        "stated; boundary values near the heating ratios",
        Rule::Exact,
        walls,
    );

    // 2. gamma nearly constant in the bulk.
    let flat = (|| {
        let mut worst_ratio = 0.0f64;
        let mut parts = Vec::new();
        for &r in &CASES {
            let tag = format!("gaussian.ratio_{r}");
            let bulk = l.get("fig1", &format!("bulk_gamma.{tag}"))?;
            let wall = l.get("fig1", &format!("wall_gamma.{tag}"))?;
            let (lz, bins) = (32.0, 32);
            let mut dev = 0.0f64;
            for k in 0..bins {
                let c = (k as f64 + 0.5) * lz / bins as f64;
                if (0.25 * lz..=0.75 * lz).contains(&c) {
                    let g = l.get("fig1", &format!("gamma_z.{tag}.bin_{k}"))?;
                    dev = dev.max((g.value - bulk.value).abs());
                }
            }
            worst_ratio = worst_ratio.max(dev / bulk.value);
            parts.push(format!(
                "{}: {dev:.3} about {:.3} (wall {:.3})",
                case_label(r),
                bulk.value,
                wall.value
            ));
        }
        let verdict = if worst_ratio < FLAT_FRACTION {
            format!("holds (largest ratio {worst_ratio:.2})")
        } else {
            format!("does not hold (largest ratio {worst_ratio:.2})")
        };
        Some((
            format!(
                "largest deviation of gamma(z) over the central half about the bulk gamma, {}",
                parts.join("; ")
            ),
            verdict,
        ))
    })();
    push(
        "gamma is nearly constant in the bulk (Fig. 1)",
        "stated",
        Rule::NearlyConstant,
        flat,
    );

    // 3-4. The bulk gamma depends on E_b/E_a, in both boxes.
    push(
        "the bulk gamma depends on E_b/E_a (Fig. 1, 48 x 32)",
        "stated",
        Rule::Distinct,
        bulk_depends(l, "fig1"),
    );
    push(
        "the same holds in the taller box (Fig. 2, 48 x 64)",
        "stated",
        Rule::Distinct,
        bulk_depends(l, "fig2"),
    );

    // 5. Heavier discs segregate more to the centre in the taller box.
    let segregation = (|| {
        let mut worst = f64::INFINITY;
        let mut parts = Vec::new();
        for &r in &CASES {
            let name = format!("centre_density_ratio.gaussian.ratio_{r}");
            let (short, tall) = (l.get("fig1", &name)?, l.get("fig2", &name)?);
            let d = short.minus(tall);
            worst = worst.min(d.value / d.stderr);
            parts.push(format!(
                "{}: {} (32) against {} (64)",
                case_label(r),
                fmt(short),
                fmt(tall)
            ));
        }
        let verdict = if worst > DISTINCT_SIGMA {
            format!("holds (smallest step {worst:.1} sigma)")
        } else {
            format!("does not hold (smallest step {worst:.1} sigma)")
        };
        Some((
            format!("n_a/n_b at the centre, {}", parts.join("; ")),
            verdict,
        ))
    })();
    push(
        "heavier discs segregate more to the centre in the taller box",
        "stated (Fig. 2 caption)",
        Rule::Increasing,
        segregation,
    );

    // 6. P(l) broadens and shifts with q, saturating at half the height.
    let p_l = (|| {
        let bounds = ["0_3", "3_10", "10_20", "20_40", "40_100000"];
        let means: Vec<Estimate> = bounds
            .iter()
            .map(|b| l.get("fig3", &format!("mean_l.ratio_5.q_{b}")))
            .collect::<Option<_>>()?;
        let worst = means
            .windows(2)
            .map(|w| {
                let d = w[1].minus(w[0]);
                d.value / d.stderr
            })
            .fold(f64::INFINITY, f64::min);
        let last = *means.last()?;
        let half = Estimate {
            value: last.value - 16.0,
            stderr: last.stderr,
        };
        let shift = if worst > DISTINCT_SIGMA {
            format!("shifts up (smallest step {worst:.1} sigma)")
        } else {
            format!("does not shift up throughout (smallest step {worst:.1} sigma)")
        };
        Some((
            format!(
                "mean l by q range: {}",
                bounds
                    .iter()
                    .zip(&means)
                    .map(|(b, m)| format!("{}: {}", b.replace('_', "-"), fmt(*m)))
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
            format!(
                "{shift}; the last against the half height 16: {}",
                coincide(half)
            ),
        ))
    })();
    push(
        "P(l) shifts to larger l with q, saturating at half the height",
        "saturates at 16 d",
        Rule::Increasing,
        p_l,
    );

    // 7. gamma(q) plateaus at a value that depends on E_b/E_a.
    let plateau = (|| {
        let values: Vec<(String, Estimate)> = CASES
            .iter()
            .map(|&r| {
                Some((
                    case_label(r),
                    l.get("fig3", &format!("plateau_gamma.ratio_{r}"))?,
                ))
            })
            .collect::<Option<_>>()?;
        Some((
            format!("plateau 20 <= q <= 40, {}", listing(&values)),
            distinct(&values),
        ))
    })();
    push(
        "gamma(q) plateaus at a value that depends on E_b/E_a (Fig. 3)",
        "stated",
        Rule::Distinct,
        plateau,
    );

    // 8. The wall-to-wall plateau equals the all-trajectory one.
    let w2w = (|| {
        let mut parts = Vec::new();
        let mut verdicts = Vec::new();
        for &r in &CASES {
            let d = l.get("fig3", &format!("wall_to_wall_minus_all.ratio_{r}"))?;
            parts.push(format!("{}: {}", case_label(r), fmt(d)));
            verdicts.push(format!("{}: {}", case_label(r), coincide(d)));
        }
        Some((
            format!("wall-to-wall minus all, {}", parts.join("; ")),
            verdicts.join("; "),
        ))
    })();
    push(
        "the wall-to-wall plateau coincides with the all-trajectory one",
        "stated",
        Rule::Coincide,
        w2w,
    );

    // 9. Model 2 depends on E_b/E_a at large q_avg.
    let model2 = (|| {
        let values: Vec<(String, Estimate)> = CASES
            .iter()
            .map(|&r| {
                Some((
                    case_label(r),
                    l.get("fig4", &format!("model2.n200.ratio_{r}.q_100"))?,
                ))
            })
            .collect::<Option<_>>()?;
        Some((
            format!("2N = 200, q_avg = 100, {}", listing(&values)),
            distinct(&values),
        ))
    })();
    push(
        "model 2: gamma depends on E_b/E_a even at large q_avg (Fig. 4)",
        "stated",
        Rule::Distinct,
        model2,
    );

    // 10. Model 3's asymptotes.
    let asymptotes = (|| {
        let (_, s) = l.0.iter().find(|(i, _)| *i == "fig4")?;
        let mut parts = Vec::new();
        let mut ok = true;
        for &r in &CASES {
            let st = s.get(&format!("model3.gamma_inf.ratio_{r}"))?;
            let paper = st.paper?;
            ok &= (st.value - paper).abs() <= 0.0005;
            parts.push(format!("{:.4} (paper {paper})", st.value));
        }
        Some((
            parts.join(", "),
            if ok {
                "reproduced".into()
            } else {
                "not reproduced".into()
            },
        ))
    })();
    push(
        "model 3: gamma(q_avg -> infinity) for E_b/E_a = 1, 5, 25",
        "0.926, 0.798, 0.755",
        Rule::Digits,
        asymptotes,
    );

    // 11. Beyond the paper: does the heating's effect on the centre gamma
    // fade in taller boxes, and toward what?
    let height = (|| {
        let (_, s) = l.0.iter().find(|(i, _)| *i == "height")?;
        let spreads: Vec<(f64, Estimate)> = s
            .statistics
            .iter()
            .filter_map(|st| {
                let rest = st.name.strip_prefix("centre_gamma_spread.lz_")?;
                let lz: f64 = rest.split_once(".ratio_")?.0.parse().ok()?;
                Some((lz, st.estimate()))
            })
            .collect();
        if spreads.len() < 2 {
            return None;
        }
        let (&(lo, a), &(hi, b)) = (spreads.first()?, spreads.last()?);
        let label = s
            .statistics
            .iter()
            .find_map(|st| st.name.strip_prefix("centre_gamma_spread.lz_"))
            .and_then(|rest| rest.split_once(".ratio_"))
            .map_or("", |(_, r)| r)
            .replace("_minus_ratio_", " minus ");
        let cooling = l.get("height", "cooling_gamma_garzo_dufty")?;
        let d = Estimate {
            value: b.value.abs() - a.value.abs(),
            stderr: a.stderr.hypot(b.stderr),
        };
        let z = d.value / d.stderr;
        let trend = if z < -DISTINCT_SIGMA {
            format!("the spread shrinks ({z:.1} sigma from Lz = {lo} to {hi})")
        } else if z > DISTINCT_SIGMA {
            format!("the spread grows ({z:.1} sigma from Lz = {lo} to {hi})")
        } else {
            format!("no significant change of the spread ({z:.1} sigma from Lz = {lo} to {hi})")
        };
        let mut tallest = Vec::new();
        let mut against = Vec::new();
        for &r in &CASES {
            let g = l.get("height", &format!("centre_gamma.lz_{hi}.ratio_{r}"))?;
            tallest.push(format!("{}: {}", case_label(r), fmt(g)));
            against.push(format!("{}: {}", case_label(r), coincide(g.minus(cooling))));
        }
        Some((
            format!(
                "centre gamma, E_b/E_a = {label}: {}; at Lz = {hi}: {}; cooling gamma {}",
                spreads
                    .iter()
                    .map(|(lz, e)| format!("Lz = {lz}: {}", fmt(*e)))
                    .collect::<Vec<_>>()
                    .join(", "),
                tallest.join(", "),
                fmt(cooling)
            ),
            format!(
                "{trend}; at Lz = {hi} against the cooling gamma, {}",
                against.join("; ")
            ),
        ))
    })();
    push(
        "beyond the paper: the heating's effect on the centre gamma in taller boxes (the `height` target)",
        "open: \"straightforward to simulate substantially taller systems\"",
        Rule::Shrinks,
        height,
    );
    rows
}

/// What relative-speed pairs change in model 2 at the sweep's points, as
/// sentences generated by a stated rule: a point counts as moved toward
/// (away from) the event-driven bulk gamma when `|gamma_edmd - gamma_model2|`
/// falls (grows) by more than [`COINCIDE_SIGMA`] standard errors of the
/// paired shift.
pub(crate) fn pair_selection(summaries: &[(&str, &Summary)]) -> String {
    let l = Lookup(summaries);
    let Some((_, s)) = summaries.iter().find(|(i, _)| *i == "sweep_gamma") else {
        return "Not computed (the sweep_gamma summary is missing).\n".into();
    };
    let tags: Vec<&str> = s
        .statistics
        .iter()
        .filter_map(|st| st.name.strip_prefix("gamma.model2_relative_speed."))
        .collect();
    let (mut toward, mut away, mut same) = (Vec::new(), Vec::new(), Vec::new());
    for tag in &tags {
        let get = |name: &str| l.get("sweep_gamma", &format!("{name}.{tag}"));
        let (Some(edmd), Some(uniform), Some(relative)) = (
            get("gamma.edmd"),
            get("gamma.model2"),
            get("gamma.model2_relative_speed"),
        ) else {
            continue;
        };
        let Some(shift) = get("gamma_shift.model2_relative_speed_minus_uniform") else {
            continue;
        };
        let (du, dr) = (edmd.value - uniform.value, edmd.value - relative.value);
        // On one side of the event-driven value the change of the gap is
        // the shift itself, whose error is paired by replica; if the two
        // model-2 values straddle it, the errors are combined.
        let (z, note) = if du.signum() == dr.signum() {
            (-du.signum() * shift.value / shift.stderr, "")
        } else {
            let sigma = edmd.stderr.hypot(uniform.stderr).hypot(relative.stderr);
            ((dr.abs() - du.abs()) / sigma, ", the gap changes sign")
        };
        let entry = format!("{tag} ({z:+.1} sigma{note})");
        if z < -COINCIDE_SIGMA {
            toward.push(entry);
        } else if z > COINCIDE_SIGMA {
            away.push(entry);
        } else {
            same.push(entry);
        }
    }
    let list = |v: &[String]| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.join(", ")
        }
    };
    format!(
        "Relative-speed pairs move model 2 toward the event-driven bulk gamma at {} of {} points \
         ({}), away from it at {} ({}), and leave the gap unchanged within {COINCIDE_SIGMA} standard \
         errors at {} ({}). The z is the change of |gamma_edmd - gamma_model2| \
         in units of the error of the paired shift (of the three errors combined where the two \
         model-2 values lie on either side of the event-driven one).\n",
        toward.len(),
        tags.len(),
        list(&toward),
        away.len(),
        list(&away),
        same.len(),
        list(&same)
    )
}

/// The verdict table in Markdown from the summaries `(id, summary)`.
pub(crate) fn table(summaries: &[(&str, &Summary)]) -> String {
    let rows = rows(&Lookup(summaries));
    let mut s = String::from(
        "| # | claim of the paper | paper | reproduced (± one standard error) | verdict | rule |\n\
         |---|---|---|---|---|---|\n",
    );
    // A cell may not hold a bare `|` (|x| in a rule, say).
    let cell = |t: &str| t.replace('|', "\\|");
    for (k, r) in rows.iter().enumerate() {
        s.push_str(&format!(
            "| {} | {} | {} | {} | **{}** | {} |\n",
            k + 1,
            cell(r.claim),
            cell(&r.paper),
            cell(&r.reproduced),
            cell(&r.verdict),
            cell(&r.rule.text())
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(value: f64, stderr: f64) -> Estimate {
        Estimate { value, stderr }
    }

    #[test]
    fn rules_judge_by_their_stated_thresholds() {
        let far = [("x".into(), e(1.0, 0.01)), ("y".into(), e(0.8, 0.01))];
        assert!(distinct(&far).starts_with("holds"), "{}", distinct(&far));
        let near = [("x".into(), e(1.0, 0.05)), ("y".into(), e(0.8, 0.05))];
        assert!(distinct(&near).starts_with("does not hold"));
        assert!(coincide(e(0.02, 0.01)).starts_with("coincide"));
        assert!(coincide(e(0.04, 0.01)).starts_with("differ by 4.0"));
    }

    #[test]
    fn a_missing_summary_says_so_instead_of_judging() {
        let t = table(&[]);
        assert_eq!(t.matches("not computed").count(), 11, "{t}");
    }
}
