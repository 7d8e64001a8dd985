//! The rules on Fig. 4, models 2 and 3 against each other, and the
//! sentences on model 2's relative-speed pairs in the sweep.

use super::shared::{case_label, cases, distinct, fmt, listing, per_case, z};
use super::{COINCIDE_SIGMA, DISTINCT_SIGMA, Judged, Outcome, Results};
use crate::output::{Statistic, Summary};

/// The q_avg values of Fig. 4 and the largest.
fn q_avgs(r: &Results) -> Result<(Vec<f64>, f64), String> {
    let qs = r.list("fig4", "q_avg")?;
    let top = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Ok((qs, top))
}

pub(super) fn model2_depends(r: &Results) -> Result<Judged, String> {
    let (_, q) = q_avgs(r)?;
    let n = r.number("fig4", "n_total")?;
    let values = per_case(r, "fig4", |c| format!("model2.n{n}.ratio_{c}.q_{q}"))?;
    let (o, detail) = distinct(&values);
    Ok(Judged::of(
        format!("2N = {n}, the largest q_avg = {q}, {}", listing(&values)),
        vec![(String::new(), o, detail)],
    ))
}

pub(super) fn asymptotes(r: &Results) -> Result<Judged, String> {
    let s = r.summary("fig4")?;
    let mut parts = Vec::new();
    let mut numbers = Vec::new();
    for (rule, name) in [
        ("partner from the other 2N - 1", "model3.gamma_inf"),
        (
            "Eq. 1 as printed (partner species p = 1/2)",
            "model3_eq1.gamma_inf",
        ),
    ] {
        let mut values = Vec::new();
        for c in cases(r, "fig4")? {
            let stat_name = format!("{name}.ratio_{c}");
            let paper = s
                .get(&format!("model3.gamma_inf.ratio_{c}"))
                .and_then(|st| st.paper)
                .ok_or_else(|| {
                    format!("fig4: `model3.gamma_inf.ratio_{c}` carries no paper value")
                })?;
            let v = r.get("fig4", &stat_name)?.value;
            let digits = (v - paper).abs() <= 0.0005;
            values.push(format!("{v:.4}"));
            parts.push((
                format!("{rule}, {}", case_label(c)),
                if digits {
                    Outcome::Holds
                } else {
                    Outcome::Fails
                },
                format!("{:.3} against {paper}", v),
            ));
        }
        numbers.push(format!("{rule}: {}", values.join(", ")));
    }
    Ok(Judged::of(numbers.join("; "), parts))
}

pub(super) fn model2_against_model3(r: &Results) -> Result<Judged, String> {
    let (qs, top) = q_avgs(r)?;
    let n = r.number("fig4", "n_total")?;
    let cs = cases(r, "fig4")?;
    let m2 = |c: f64, q: f64| r.get("fig4", &format!("model2.n{n}.ratio_{c}.q_{q}"));
    let m3 = |c: f64, q: f64| r.get("fig4", &format!("model3.gamma.ratio_{c}.q_{q}"));
    let (mut reversed, mut largest) = (Vec::new(), (0.0f64, 0.0, 0.0));
    for &q in &qs {
        for (i, &a) in cs.iter().enumerate() {
            let d = m2(a, q)?.minus(m3(a, q)?);
            if d.value.abs() > largest.0.abs() {
                largest = (d.value, a, q);
            }
            for &b in &cs[i + 1..] {
                let sign3 = (m3(a, q)?.value - m3(b, q)?.value).signum();
                let d2 = m2(a, q)?.minus(m2(b, q)?);
                if sign3 * z(d2) < -COINCIDE_SIGMA {
                    reversed.push(format!("{a} and {b} at q_avg = {q}"));
                }
            }
        }
    }
    let trend = if reversed.is_empty() {
        Outcome::Holds
    } else {
        Outcome::Fails
    };
    let mut separation = f64::INFINITY;
    let mut m2_worst = f64::INFINITY;
    for (i, &a) in cs.iter().enumerate() {
        for &b in &cs[i + 1..] {
            separation = separation.min((m3(a, top)?.value - m3(b, top)?.value).abs());
            m2_worst = m2_worst.min(z(m2(a, top)?.minus(m2(b, top)?)).abs());
        }
    }
    let reasonable = if largest.0.abs() < separation {
        Outcome::Holds
    } else {
        Outcome::Fails
    };
    let apart = if separation > 0.0 && m2_worst > DISTINCT_SIGMA {
        Outcome::Holds
    } else if m2_worst < COINCIDE_SIGMA {
        Outcome::Fails
    } else {
        Outcome::Undecided
    };
    Ok(Judged::of(
        format!(
            "2N = {n}, q_avg {} to {top}: the largest model 2 minus model 3 is {:+.4} ({}, q_avg = {}); \
             at q_avg = {top} the cases lie at least {separation:.4} apart in model 3 and \
             {m2_worst:.1} sigma apart in model 2",
            qs.first().copied().unwrap_or(top),
            largest.0,
            case_label(largest.1),
            largest.2
        ),
        vec![
            (
                "same trend".into(),
                trend,
                if reversed.is_empty() {
                    "no ordering of the cases reversed".into()
                } else {
                    format!("reversed: {}", reversed.join(", "))
                },
            ),
            (
                "reasonable agreement".into(),
                reasonable,
                "largest difference against the smallest separation of the cases".into(),
            ),
            (
                "no convergence at the largest q_avg".into(),
                apart,
                String::new(),
            ),
        ],
    ))
}

pub(super) fn heatings_per_step(r: &Results) -> Result<Judged, String> {
    let s = r.summary("fig4")?;
    let diffs: Vec<&Statistic> = s
        .statistics
        .iter()
        .filter(|st| st.name.starts_with("model2_heatings_diff."))
        .collect();
    for st in &diffs {
        r.get("fig4", &st.name)?;
    }
    if diffs.is_empty() {
        return Err("the fig4 summary has no `model2_heatings_diff.*` statistic".into());
    }
    let worst = diffs
        .iter()
        .max_by(|a, b| z(a.estimate()).abs().total_cmp(&z(b.estimate()).abs()))
        .expect("not empty");
    let values: Vec<String> = s
        .statistics
        .iter()
        .filter(|st| st.name.starts_with("model2_heatings."))
        .map(|st| {
            format!(
                "{}: {}",
                st.name.trim_start_matches("model2_heatings."),
                fmt(st.estimate())
            )
        })
        .collect();
    let zz = z(worst.estimate());
    Ok(Judged::of(
        values.join("; "),
        vec![(
            "the symbols do not depend on H".into(),
            if zz.abs() < COINCIDE_SIGMA {
                Outcome::Holds
            } else {
                Outcome::Fails
            },
            format!(
                "largest difference {zz:.1} sigma, {}",
                worst.name.trim_start_matches("model2_heatings_diff.")
            ),
        )],
    ))
}

/// What relative-speed pairs change in model 2 at the sweep's points, as
/// sentences generated by a stated rule: a point counts as moved toward
/// (away from) the event-driven bulk gamma when `|gamma_edmd - gamma_model2|`
/// falls (grows) by more than [`COINCIDE_SIGMA`] standard errors of the
/// paired shift.
pub(crate) fn pair_selection(summaries: &[(&str, &Summary)]) -> String {
    let l = Results::new(summaries, "the figures");
    let Ok(s) = l.summary("sweep_gamma") else {
        return "Not computed (the sweep_gamma summary is missing).\n".into();
    };
    let tags: Vec<&str> = s
        .statistics
        .iter()
        .filter_map(|st| st.name.strip_prefix("gamma.model2_relative_speed."))
        .collect();
    let (mut toward, mut away, mut same) = (Vec::new(), Vec::new(), Vec::new());
    for tag in &tags {
        let get = |name: &str| l.get("sweep_gamma", &format!("{name}.{tag}")).ok();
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
        let (zz, note) = if du.signum() == dr.signum() {
            (-du.signum() * shift.value / shift.stderr, "")
        } else {
            let sigma = edmd.stderr.hypot(uniform.stderr).hypot(relative.stderr);
            ((dr.abs() - du.abs()) / sigma, ", the gap changes sign")
        };
        let entry = format!("{tag} ({zz:+.1} sigma{note})");
        if zz < -COINCIDE_SIGMA {
            toward.push(entry);
        } else if zz > COINCIDE_SIGMA {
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
