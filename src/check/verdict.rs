//! The verdict table: each claim of the paper, in its order, with the
//! paper's statement or value, the reproduced numbers with their errors,
//! and a verdict computed from them by a rule fixed before the numbers were
//! seen (each rule's reason: CONVENTIONS.md, "Verdict rules").
//!
//! Invariant: a rule reads only statistics and the geometry a summary
//! records of its scene, never a constant of a committed scene, so that
//! the summaries of any run can be judged; a row that cannot be computed
//! says why instead of judging.

use crate::output::{Param, Statistic, Summary};
use crate::stats::Estimate;

/// Combined standard errors a difference must exceed to count as one.
const DISTINCT_SIGMA: f64 = 5.0;
/// Standard errors within which two values coincide.
const COINCIDE_SIGMA: f64 = 3.0;
/// The height study's stationarity rule, for the rule's text (the target
/// applies it and records `stationary.<point>`).
const STATIONARY_SIGMA: f64 = crate::targets::height::STATIONARY_Z;
/// Largest |dome / wall-to-bulk change| that is "nearly constant".
const FLAT_FRACTION: f64 = 0.1;
/// The collision count by which gamma(q) should have reached its plateau
/// (the paper's "small number", after the cited MD result of about 10).
const PLATEAU_ONSET: f64 = 10.0;
/// Bins of P(l) within which two peaks coincide.
const PEAK_BINS: f64 = 2.0;

/// What a rule says of one part of a claim (one heating case, say).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Outcome {
    /// The rule's condition holds beyond its error band.
    Holds,
    /// Its negation holds beyond the error band.
    Fails,
    /// The numbers lie within the error band of the threshold.
    Undecided,
    /// Nothing here can test it.
    NotTestable,
}

impl Outcome {
    fn word(self) -> &'static str {
        match self {
            Outcome::Holds => "holds",
            Outcome::Fails => "does not hold",
            Outcome::Undecided => "undecided",
            Outcome::NotTestable => "not testable here",
        }
    }

    /// `Holds` if `x` exceeds `threshold` by more than `k` errors, `Fails`
    /// if it is below by more, else `Undecided`.
    fn above(e: Estimate, threshold: f64, k: f64) -> Self {
        if e.value - k * e.stderr > threshold {
            Outcome::Holds
        } else if e.value + k * e.stderr < threshold {
            Outcome::Fails
        } else {
            Outcome::Undecided
        }
    }
}

/// One computed row: the numbers, the verdict sentence, and the outcome of
/// each part (compared across seeds).
pub(crate) struct Judged {
    reproduced: String,
    verdict: String,
    pub(crate) parts: Vec<(String, Outcome)>,
}

impl Judged {
    /// A verdict sentence from labelled parts: `label: outcome (detail)`.
    fn of(reproduced: String, parts: Vec<(String, Outcome, String)>) -> Self {
        let verdict = parts
            .iter()
            .map(|(label, o, detail)| {
                let head = if label.is_empty() {
                    o.word().to_string()
                } else {
                    format!("{label}: {}", o.word())
                };
                if detail.is_empty() {
                    head
                } else {
                    format!("{head} ({detail})")
                }
            })
            .collect::<Vec<_>>()
            .join("; ");
        Self {
            reproduced,
            verdict,
            parts: parts.into_iter().map(|(l, o, _)| (l, o)).collect(),
        }
    }
}

/// One claim of the paper and how it is judged.
pub(crate) struct Claim {
    /// The paper's sentence, shortened.
    claim: &'static str,
    /// What the paper states or quotes.
    paper: &'static str,
    /// The rule, fixed before the numbers were seen.
    rule: String,
    judge: fn(&Results) -> Result<Judged, String>,
}

/// The summaries a table is built from, with where they came from (for the
/// messages of rows that cannot be computed).
pub(crate) struct Results<'a> {
    summaries: &'a [(&'a str, &'a Summary)],
    source: &'a str,
    /// Every `(target, statistic)` a rule has read, for the calibration of
    /// the verdicts' inputs.
    read: std::cell::RefCell<std::collections::BTreeSet<(String, String)>>,
}

impl<'a> Results<'a> {
    pub(crate) fn new(summaries: &'a [(&'a str, &'a Summary)], source: &'a str) -> Self {
        Self {
            summaries,
            source,
            read: Default::default(),
        }
    }

    /// The statistics the rules have read so far, by target, in name order.
    pub(crate) fn inputs(&self) -> Vec<(String, String)> {
        self.read.borrow().iter().cloned().collect()
    }

    fn summary(&self, id: &str) -> Result<&'a Summary, String> {
        self.summaries
            .iter()
            .find(|(i, _)| *i == id)
            .map(|(_, s)| *s)
            .ok_or_else(|| format!("needs the {id} summary, which {} lacks", self.source))
    }

    fn get(&self, id: &str, name: &str) -> Result<Estimate, String> {
        let e = self
            .summary(id)?
            .get(name)
            .map(Statistic::estimate)
            .ok_or_else(|| format!("the {id} summary has no statistic `{name}`"))?;
        self.read
            .borrow_mut()
            .insert((id.to_string(), name.to_string()));
        Ok(e)
    }

    fn geometry(&self, id: &str, key: &str) -> Result<&'a Param, String> {
        self.summary(id)?
            .geometry
            .get(key)
            .ok_or_else(|| format!("the {id} summary records no geometry `{key}`"))
    }

    fn number(&self, id: &str, key: &str) -> Result<f64, String> {
        match self.geometry(id, key)? {
            Param::Number(x) => Ok(*x),
            Param::List(_) => Err(format!("the {id} geometry `{key}` is a list, not a number")),
        }
    }

    fn list(&self, id: &str, key: &str) -> Result<Vec<f64>, String> {
        match self.geometry(id, key)? {
            Param::List(v) => Ok(v.clone()),
            Param::Number(x) => Ok(vec![*x]),
        }
    }
}

fn fmt(e: Estimate) -> String {
    crate::output::format_estimate(&Statistic::new("", e))
}

fn z(e: Estimate) -> f64 {
    e.value / e.stderr
}

fn case_label(r: f64) -> String {
    format!("E_b/E_a = {r}")
}

fn listing(values: &[(String, Estimate)]) -> String {
    values
        .iter()
        .map(|(k, e)| format!("{k}: {}", fmt(*e)))
        .collect::<Vec<_>>()
        .join("; ")
}

/// Every pairwise difference of independent estimates beyond
/// [`DISTINCT_SIGMA`] combined errors; fails if one is within
/// [`COINCIDE_SIGMA`], else undecided.
fn distinct(values: &[(String, Estimate)]) -> (Outcome, String) {
    let mut worst = f64::INFINITY;
    for (i, (_, a)) in values.iter().enumerate() {
        for (_, b) in &values[i + 1..] {
            worst = worst.min(z(a.minus(*b)).abs());
        }
    }
    let o = if worst > DISTINCT_SIGMA {
        Outcome::Holds
    } else if worst < COINCIDE_SIGMA {
        Outcome::Fails
    } else {
        Outcome::Undecided
    };
    (o, format!("smallest pairwise difference {worst:.1} sigma"))
}

/// Coincide within [`COINCIDE_SIGMA`], else differ.
fn coincide(d: Estimate) -> (Outcome, String) {
    let zz = z(d);
    if zz.abs() < COINCIDE_SIGMA {
        (Outcome::Holds, format!("z = {zz:.1}"))
    } else {
        (Outcome::Fails, format!("differ by {zz:.1} sigma"))
    }
}

/// The heating cases a summary records.
fn cases(r: &Results, id: &str) -> Result<Vec<f64>, String> {
    r.list(id, "energy_ratios")
}

/// The heating cases of a profile figure with `name` estimates of its
/// gaussian-wall runs.
fn per_case(r: &Results, id: &str, name: &str) -> Result<Vec<(String, Estimate)>, String> {
    cases(r, id)?
        .into_iter()
        .map(|c| {
            Ok((
                case_label(c),
                r.get(id, &format!("{name}.gaussian.ratio_{c}"))?,
            ))
        })
        .collect()
}

fn not_testable(_: &Results) -> Result<Judged, String> {
    Ok(Judged::of(
        "the cited experiment's profiles are not given in the paper, and no experimental data \
         are in this repository"
            .into(),
        vec![(String::new(), Outcome::NotTestable, String::new())],
    ))
}

fn walls_set_by_heating(r: &Results) -> Result<Judged, String> {
    let mut cs = cases(r, "fig1")?;
    // E_a/E_b = 1/ratio: descending E_a/E_b is ascending ratio.
    cs.sort_by(f64::total_cmp);
    let wall: Vec<Estimate> = cs
        .iter()
        .map(|c| r.get("fig1", &format!("wall_gamma.gaussian.ratio_{c}")))
        .collect::<Result<_, _>>()?;
    let bulk: Vec<Estimate> = cs
        .iter()
        .map(|c| r.get("fig1", &format!("bulk_gamma.gaussian.ratio_{c}")))
        .collect::<Result<_, _>>()?;
    let steps: Vec<f64> = wall.windows(2).map(|w| z(w[0].minus(w[1]))).collect();
    let worst = steps.iter().copied().fold(f64::INFINITY, f64::min);
    let ordered = Outcome::above(
        Estimate {
            value: worst,
            stderr: 1.0,
        },
        DISTINCT_SIGMA,
        0.0,
    );
    let mut parts = vec![(
        "ordered as E_a/E_b".to_string(),
        if worst < -COINCIDE_SIGMA {
            Outcome::Fails
        } else if ordered == Outcome::Holds {
            Outcome::Holds
        } else {
            Outcome::Undecided
        },
        format!("smallest step {worst:.1} sigma"),
    )];
    let mut numbers = Vec::new();
    for (k, c) in cs.iter().enumerate() {
        let nearer = r.get(
            "fig1",
            &format!("wall_nearer_heating_ratio_than_bulk.gaussian.ratio_{c}"),
        )?;
        parts.push((
            format!("{}: nearer E_a/E_b than the bulk", case_label(*c)),
            Outcome::above(nearer, 0.0, COINCIDE_SIGMA),
            format!("by {:.1} sigma", z(nearer)),
        ));
        numbers.push(format!(
            "{}: wall {}, bulk {}, E_a/E_b = {:.4}",
            case_label(*c),
            fmt(wall[k]),
            fmt(bulk[k]),
            1.0 / c
        ));
    }
    let bins = r.number("fig1", "bins")?;
    let lz = r.number("fig1", "lz")?;
    Ok(Judged::of(
        format!(
            "gamma of the wall layers (the first and last of {bins} bins, {} d each): {}",
            lz / bins,
            numbers.join("; ")
        ),
        parts,
    ))
}

fn nearly_constant(r: &Results) -> Result<Judged, String> {
    let mut parts = Vec::new();
    let mut numbers = Vec::new();
    for c in cases(r, "fig1")? {
        let tag = format!("gaussian.ratio_{c}");
        let dome = r.get("fig1", &format!("bulk_dome.{tag}"))?;
        let change = r.get("fig1", &format!("wall_to_bulk_change.{tag}"))?;
        let ratio = r.get("fig1", &format!("bulk_dome_over_wall_change.{tag}"))?;
        let size = Estimate {
            value: ratio.value.abs(),
            stderr: ratio.stderr,
        };
        let o = match Outcome::above(size, FLAT_FRACTION, COINCIDE_SIGMA) {
            Outcome::Holds => Outcome::Fails,
            Outcome::Fails => Outcome::Holds,
            o => o,
        };
        parts.push((case_label(c), o, format!("ratio {}", fmt(ratio))));
        numbers.push(format!(
            "{}: dome {}, wall-to-bulk change {}",
            case_label(c),
            fmt(dome),
            fmt(change)
        ));
    }
    Ok(Judged::of(
        format!(
            "inner minus outer half of the central half (the dome) against the change from the \
             wall layers to the bulk: {}",
            numbers.join("; ")
        ),
        parts,
    ))
}

fn bulk_depends(r: &Results, id: &str) -> Result<Judged, String> {
    let values = per_case(r, id, "bulk_gamma")?;
    let (o, detail) = distinct(&values);
    Ok(Judged::of(
        listing(&values),
        vec![(String::new(), o, detail)],
    ))
}

fn segregation(r: &Results) -> Result<Judged, String> {
    let mut worst = f64::INFINITY;
    let mut numbers = Vec::new();
    let (low, tall) = (r.number("fig1", "lz")?, r.number("fig2", "lz")?);
    for c in cases(r, "fig1")? {
        let name = format!("centre_density_ratio.gaussian.ratio_{c}");
        let (a, b) = (r.get("fig1", &name)?, r.get("fig2", &name)?);
        worst = worst.min(z(a.minus(b)));
        numbers.push(format!(
            "{}: {} (Lz = {low}) against {} (Lz = {tall})",
            case_label(c),
            fmt(a),
            fmt(b)
        ));
    }
    let o = if worst > DISTINCT_SIGMA {
        Outcome::Holds
    } else if worst < -COINCIDE_SIGMA {
        Outcome::Fails
    } else {
        Outcome::Undecided
    };
    Ok(Judged::of(
        format!("n_a/n_b at the centre, {}", numbers.join("; ")),
        vec![(String::new(), o, format!("smallest step {worst:.1} sigma"))],
    ))
}

fn p_of_l(r: &Results) -> Result<Judged, String> {
    let bounds = r.list("fig3", "p_l_q_bounds")?;
    let l_bin = r.number("fig3", "l_bin")?;
    let half = r.number("fig3", "lz")? / 2.0;
    let case = r.number("fig3", "l_ratio")?;
    let get = |stat: &str, k: usize| {
        r.get(
            "fig3",
            &format!("{stat}.ratio_{case}.q_{}_{}", bounds[k], bounds[k + 1]),
        )
    };
    let ranges = bounds.len() - 1;
    let (mut mean, mut mode, mut width) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..ranges {
        mean.push(get("mean_l", k)?);
        mode.push(get("mode_l", k)?.value);
        width.push(get("fwhm_l", k)?.value);
    }
    let worst = mean
        .windows(2)
        .map(|w| z(w[1].minus(w[0])))
        .fold(f64::INFINITY, f64::min);
    let never_back = |v: &[f64]| v.windows(2).all(|w| w[1] >= w[0] - l_bin);
    let shifts = if worst > DISTINCT_SIGMA && never_back(&mode) {
        Outcome::Holds
    } else if worst < -COINCIDE_SIGMA || !never_back(&mode) {
        Outcome::Fails
    } else {
        Outcome::Undecided
    };
    let broadens = if never_back(&width) {
        Outcome::Holds
    } else {
        Outcome::Fails
    };
    let last = mode[ranges - 1];
    let saturates = if (last - half).abs() <= PEAK_BINS * l_bin {
        Outcome::Holds
    } else {
        Outcome::Fails
    };
    let label = |k: usize| {
        if k + 1 == ranges {
            format!("q >= {}", bounds[k])
        } else {
            format!("{} <= q < {}", bounds[k], bounds[k + 1])
        }
    };
    let numbers: Vec<String> = (0..ranges)
        .map(|k| {
            format!(
                "{}: peak {}, width {}, mean {}",
                label(k),
                mode[k],
                width[k],
                fmt(mean[k])
            )
        })
        .collect();
    Ok(Judged::of(
        format!(
            "E_b/E_a = {case}, bins of {l_bin} d; {}",
            numbers.join("; ")
        ),
        vec![
            (
                "shifts".into(),
                shifts,
                format!("smallest step of the mean {worst:.1} sigma"),
            ),
            ("broadens".into(), broadens, String::new()),
            (
                format!("peaks at the half height {half}"),
                saturates,
                format!("last peak {last}"),
            ),
        ],
    ))
}

fn plateau_onset(r: &Results) -> Result<Judged, String> {
    let edges = r.list("fig3", "onset_windows")?;
    let plateau = r.list("fig3", "plateau")?;
    let q_max = r.number("fig3", "q_max")?;
    let mut windows: Vec<(f64, f64)> = edges.windows(2).map(|e| (e[0], e[1] - 1.0)).collect();
    windows.push((plateau[1] + 1.0, q_max - 1.0));
    let mut parts = Vec::new();
    let mut numbers = Vec::new();
    for c in cases(r, "fig3")? {
        let d: Vec<Estimate> = windows
            .iter()
            .map(|(lo, hi)| {
                r.get(
                    "fig3",
                    &format!("gamma_q_window_minus_plateau.ratio_{c}.q_{lo}_{hi}"),
                )
            })
            .collect::<Result<_, _>>()?;
        let on = |e: &Estimate| z(*e).abs() < COINCIDE_SIGMA;
        let (o, detail) = if !on(d.last().expect("one window at least")) {
            (
                Outcome::Fails,
                format!(
                    "no plateau: q above it differs by {:.1} sigma",
                    z(d[d.len() - 1])
                ),
            )
        } else {
            // The earliest window from which every later one is on the plateau.
            let first = (0..d.len())
                .rev()
                .take_while(|&k| on(&d[k]))
                .last()
                .unwrap_or(d.len() - 1);
            let onset = if first == d.len() - 1 {
                plateau[0]
            } else {
                windows[first].0
            };
            let o = if onset <= PLATEAU_ONSET {
                Outcome::Holds
            } else {
                Outcome::Fails
            };
            (o, format!("on the plateau from q = {onset}"))
        };
        parts.push((case_label(c), o, detail));
        numbers.push(format!(
            "{}: {}",
            case_label(c),
            windows
                .iter()
                .zip(&d)
                .map(|((lo, hi), e)| format!("{lo}-{hi}: {}", fmt(*e)))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    Ok(Judged::of(
        format!(
            "gamma(q) of each window minus the plateau ({}-{}), {}",
            plateau[0],
            plateau[1],
            numbers.join("; ")
        ),
        parts,
    ))
}

fn plateau_depends(r: &Results) -> Result<Judged, String> {
    let values: Vec<(String, Estimate)> = cases(r, "fig3")?
        .into_iter()
        .map(|c| {
            Ok((
                case_label(c),
                r.get("fig3", &format!("plateau_gamma.ratio_{c}"))?,
            ))
        })
        .collect::<Result<_, String>>()?;
    let plateau = r.list("fig3", "plateau")?;
    let (o, detail) = distinct(&values);
    Ok(Judged::of(
        format!(
            "plateau {} <= q <= {}, {}",
            plateau[0],
            plateau[1],
            listing(&values)
        ),
        vec![(String::new(), o, detail)],
    ))
}

fn wall_to_wall(r: &Results) -> Result<Judged, String> {
    let mut parts = Vec::new();
    let mut numbers = Vec::new();
    for c in cases(r, "fig3")? {
        let d = r.get("fig3", &format!("wall_to_wall_minus_all.ratio_{c}"))?;
        let (o, detail) = coincide(d);
        parts.push((case_label(c), o, detail));
        numbers.push(format!("{}: {}", case_label(c), fmt(d)));
    }
    Ok(Judged::of(
        format!("wall-to-wall minus all, {}", numbers.join("; ")),
        parts,
    ))
}

/// The q_avg values of Fig. 4 and the largest.
fn q_avgs(r: &Results) -> Result<(Vec<f64>, f64), String> {
    let qs = r.list("fig4", "q_avg")?;
    let top = qs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Ok((qs, top))
}

fn model2_depends(r: &Results) -> Result<Judged, String> {
    let (_, q) = q_avgs(r)?;
    let n = r.number("fig4", "n_total")?;
    let values: Vec<(String, Estimate)> = cases(r, "fig4")?
        .into_iter()
        .map(|c| {
            Ok((
                case_label(c),
                r.get("fig4", &format!("model2.n{n}.ratio_{c}.q_{q}"))?,
            ))
        })
        .collect::<Result<_, String>>()?;
    let (o, detail) = distinct(&values);
    Ok(Judged::of(
        format!("2N = {n}, the largest q_avg = {q}, {}", listing(&values)),
        vec![(String::new(), o, detail)],
    ))
}

fn asymptotes(r: &Results) -> Result<Judged, String> {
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

fn model2_against_model3(r: &Results) -> Result<Judged, String> {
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

fn heatings_per_step(r: &Results) -> Result<Judged, String> {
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

/// Acceptable fit: chi-square p-value above this.
const FIT_P: f64 = 0.01;
/// Observables whose half-windows must agree for a point to count.
const HEIGHT_STATIONARITY: [&str; 6] = [
    "centre_gamma",
    "bulk_gamma",
    "heavy_share_of_central_half",
    "peak_area_fraction",
    "transverse_mode_power_per_disc",
    "recollision_fraction",
];

fn regime_word(code: f64) -> &'static str {
    match code as i64 {
        0 => "gas",
        1 => "band",
        _ => "cluster",
    }
}

/// The central claim on target `id`'s height study: the spread of centre
/// gamma between the last and the first heating case, fitted against the
/// height with a free limit by the target (from its stationary points).
fn boundary_remembered(r: &Results, id: &str) -> Result<Judged, String> {
    let heights = r.list(id, "heights")?;
    let cs = cases(r, id)?;
    if cs.len() < 2 {
        return Err(format!("the {id} summary has fewer than two heating cases"));
    }
    let (lo_c, hi_c) = (cs[0], cs[cs.len() - 1]);
    let mut points = Vec::new();
    let mut unsettled = Vec::new();
    for &lz in &heights {
        let spread = r.get(
            id,
            &format!("centre_gamma_spread.main.lz_{lz}.ratio_{hi_c}_minus_ratio_{lo_c}"),
        )?;
        // The target decides which points are stationary; the worst
        // score of an unsettled point names it.
        let mut worst: Option<(String, f64)> = None;
        for c in [lo_c, hi_c] {
            if r.get(id, &format!("stationary.main.lz_{lz}.ratio_{c}"))?
                .value
                == 1.0
            {
                continue;
            }
            for obs in HEIGHT_STATIONARITY {
                let zv = r
                    .get(id, &format!("stationarity_z.{obs}.main.lz_{lz}.ratio_{c}"))?
                    .value;
                if worst.as_ref().is_none_or(|w| zv.abs() > w.1.abs()) {
                    worst = Some((format!("{obs} at E_b/E_a = {c}"), zv));
                }
            }
        }
        let regimes: Vec<&str> = cs
            .iter()
            .map(|c| {
                Ok(regime_word(
                    r.get(id, &format!("regime.main.lz_{lz}.ratio_{c}"))?.value,
                ))
            })
            .collect::<Result<_, String>>()?;
        if let Some((what, zv)) = worst {
            unsettled.push(format!("Lz = {lz} ({what}, z = {zv:.1})"));
        }
        points.push(format!(
            "Lz = {lz}: {} ({})",
            fmt(spread),
            regimes.join("/")
        ));
    }
    let fit = |name: &str| r.get(id, &format!("spread_fit.main.{name}"));
    let limits: Vec<String> = cs
        .iter()
        .filter_map(|c| {
            r.get(id, &format!("centre_gamma_fit.main.ratio_{c}.limit"))
                .ok()
                .filter(|e| e.value.is_finite())
                .map(|e| format!("{}: {}", case_label(*c), fmt(e)))
        })
        .collect();
    let elastic = r
        .get(id, "spread_fit.elastic.limit")
        .ok()
        .filter(|e| e.value.is_finite())
        .map(|e| format!("; elastic control's limit {}", fmt(e)))
        .unwrap_or_default();
    let reproduced = format!(
        "centre gamma, E_b/E_a = {hi_c} minus {lo_c} (regimes per case): {}; fitted limits of \
         centre gamma {}{elastic}",
        points.join(", "),
        if limits.is_empty() {
            "none".to_string()
        } else {
            limits.join(", ")
        },
    );
    let fitted = fit("fitted").is_ok_and(|f| f.value == 1.0);
    let (outcome, detail) = match (fit("limit"), fit("dof")) {
        (Ok(s_inf), Ok(dof)) if fitted => {
            let p = fit("p_value")
                .ok()
                .map(|e| e.value)
                .filter(|p| p.is_finite());
            let zs = z(s_inf);
            match p {
                Some(p) if p > FIT_P && zs.abs() > COINCIDE_SIGMA => (
                    Outcome::Holds,
                    format!(
                        "s_inf = {}, {zs:.1} sigma from 0; fit p = {p:.3}",
                        fmt(s_inf)
                    ),
                ),
                Some(p) if p > FIT_P => (
                    Outcome::Fails,
                    format!(
                        "s_inf = {}, {zs:.1} sigma from 0; fit p = {p:.3}: any spread the bulk \
                         keeps is below {:.4} ({COINCIDE_SIGMA} standard errors)",
                        fmt(s_inf),
                        COINCIDE_SIGMA * s_inf.stderr
                    ),
                ),
                Some(p) => (
                    Outcome::Undecided,
                    format!(
                        "the fit is not acceptable (p = {p:.2e} <= {FIT_P}): the spreads do not \
                         follow s_inf + c Lz^-p; a height of {} would show whether the curve turns",
                        2.0 * heights[heights.len() - 1]
                    ),
                ),
                None => (
                    Outcome::Undecided,
                    format!(
                        "{} stationary heights fit three parameters exactly (no test of the fit); \
                         one more stationary height decides",
                        dof.value as i64 + 3
                    ),
                ),
            }
        }
        _ => (
            Outcome::Undecided,
            match fit("points") {
                Ok(n) if n.value < 3.0 => format!(
                    "{} stationary heights, fewer than the three parameters: no fit",
                    n.value
                ),
                _ => "no fit: the best exponent lies at its bound (the spreads do not decay \
                      as a power of the height)"
                    .to_string(),
            },
        ),
    };
    let detail = if unsettled.is_empty() {
        detail
    } else {
        format!(
            "{detail}; left out as not stationary, to rerun longer: {}",
            unsettled.join(", ")
        )
    };
    Ok(Judged::of(
        reproduced,
        vec![("remembered as Lz grows".to_string(), outcome, detail)],
    ))
}

fn height(r: &Results) -> Result<Judged, String> {
    boundary_remembered(r, "height")
}

fn height_long(r: &Results) -> Result<Judged, String> {
    boundary_remembered(r, "height_long")
}

fn height_rule() -> String {
    format!(
        "fit spread(Lz) = s_inf + c Lz^-p to the stationary heights (every observable's \
         half-windows within {STATIONARY_SIGMA} sigma); holds (remembered) if the fit is \
         acceptable (chi-square p > {FIT_P}) and |s_inf| exceeds {COINCIDE_SIGMA} standard \
         errors, does not hold (forgotten) if acceptable and within them, else undecided"
    )
}

/// The rule of [`distinct`].
fn distinct_rule() -> String {
    format!(
        "holds if every pairwise difference exceeds {DISTINCT_SIGMA} combined standard errors, \
         fails if one is within {COINCIDE_SIGMA}"
    )
}

/// The claims, in the paper's order, then those beyond it.
pub(crate) fn claims() -> Vec<Claim> {
    vec![
        Claim {
            claim: "Fig. 1 profiles are similar to the cited experiment's",
            paper: "stated (E_b/E_a = 5 against Klebert et al.)",
            rule: "not testable: no experimental profile to compare with".into(),
            judge: not_testable,
        },
        Claim {
            claim: "gamma at the boundaries is determined by the heating",
            paper: "stated",
            rule: format!(
                "holds if the wall-layer gamma of the cases is ordered as E_a/E_b, each step beyond \
                 {DISTINCT_SIGMA} combined standard errors, and in every case lies nearer E_a/E_b \
                 than the bulk gamma by more than {COINCIDE_SIGMA} (jackknife) standard errors"
            ),
            judge: walls_set_by_heating,
        },
        Claim {
            claim: "... but changes to a nearly constant value in the bulk (Fig. 1)",
            paper: "stated",
            rule: format!(
                "per case: holds if |dome / wall-to-bulk change| is below {FLAT_FRACTION} by more \
                 than {COINCIDE_SIGMA} standard errors, fails if above by more, else undecided"
            ),
            judge: nearly_constant,
        },
        Claim {
            claim: "the bulk gamma depends on E_b/E_a (Fig. 1)",
            paper: "stated",
            rule: distinct_rule(),
            judge: |r| bulk_depends(r, "fig1"),
        },
        Claim {
            claim: "the same holds in the taller box (Fig. 2)",
            paper: "stated",
            rule: distinct_rule(),
            judge: |r| bulk_depends(r, "fig2"),
        },
        Claim {
            claim: "heavier discs segregate more to the centre in the taller box",
            paper: "stated (Fig. 2 caption)",
            rule: format!(
                "holds if n_a/n_b at the centre falls from the lower to the taller box by more than \
                 {DISTINCT_SIGMA} combined standard errors in every case"
            ),
            judge: segregation,
        },
        Claim {
            claim: "P(l) broadens and shifts to larger l with q, saturating at the half height",
            paper: "stated (16 d)",
            rule: format!(
                "shifts: the mean rises by more than {DISTINCT_SIGMA} combined standard errors from \
                 each q range to the next and the peak (the highest bin) never falls by more than \
                 one bin; broadens: the full width at half maximum never falls by more than one \
                 bin; saturates: the peak of the last range lies within {PEAK_BINS} bins of the \
                 half height"
            ),
            judge: p_of_l,
        },
        Claim {
            claim: "gamma(q) reaches a plateau after a small number of collisions",
            paper: "stated (about 10, after Dahl et al.)",
            rule: format!(
                "per case: the onset is the lower edge of the earliest window of q from which every \
                 later window, and the one above the plateau, lies within {COINCIDE_SIGMA} paired \
                 standard errors of the plateau; holds if the onset is at most {PLATEAU_ONSET}, \
                 fails otherwise or if the window above the plateau differs"
            ),
            judge: plateau_onset,
        },
        Claim {
            claim: "the plateau of gamma(q) remains a function of E_b/E_a (Fig. 3)",
            paper: "stated",
            rule: distinct_rule(),
            judge: plateau_depends,
        },
        Claim {
            claim: "the wall-to-wall plateau coincides with the all-trajectory one",
            paper: "stated",
            rule: format!(
                "per case: coincide if the paired difference is within {COINCIDE_SIGMA} standard \
                 errors of 0"
            ),
            judge: wall_to_wall,
        },
        Claim {
            claim: "model 2: gamma differs between the heatings even at large q_avg (Fig. 4)",
            paper: "stated",
            rule: format!(
                "at the largest q_avg: holds if every pairwise difference exceeds \
                 {DISTINCT_SIGMA} combined standard errors"
            ),
            judge: model2_depends,
        },
        Claim {
            claim: "model 3: gamma(q_avg -> infinity) for E_b/E_a = 1, 5, 25",
            paper: "0.926, 0.798, 0.755",
            rule: "per partner rule and case: holds if the value rounds to the caption's digits"
                .into(),
            judge: asymptotes,
        },
        Claim {
            claim: "models 2 and 3 agree reasonably, follow the same trend and do not converge",
            paper: "stated",
            rule: format!(
                "same trend: no pair of cases ordered in model 2 against model 3's order by more \
                 than {COINCIDE_SIGMA} standard errors at any q_avg; reasonable: the largest \
                 |model 2 - model 3| is below the smallest separation of the cases in model 3 at \
                 the largest q_avg; no convergence: there model 2's cases differ by more than \
                 {DISTINCT_SIGMA} combined standard errors"
            ),
            judge: model2_against_model3,
        },
        Claim {
            claim: "beyond the paper: model 2 does not depend on the heated discs per step H",
            paper: "H not given",
            rule: format!(
                "holds if every difference between the H values, in every case, is within \
                 {COINCIDE_SIGMA} combined standard errors"
            ),
            judge: heatings_per_step,
        },
        Claim {
            claim: "the effect of the boundary is never forgotten, at the cost of a figure (height)",
            paper: "stated (conclusion); the taller boxes are left open",
            rule: height_rule(),
            judge: height,
        },
        Claim {
            claim: "the effect of the boundary is never forgotten, decided (height_long)",
            paper: "stated (conclusion); the taller boxes are left open",
            rule: height_rule(),
            judge: height_long,
        },
    ]
}

/// Every claim judged on `results`: a row's outcome parts, or why it could
/// not be computed.
pub(crate) fn judge_all(results: &Results) -> Vec<Result<Judged, String>> {
    claims().iter().map(|c| (c.judge)(results)).collect()
}

/// The verdict table in Markdown. `seeds`, where given, are the same
/// claims judged on the reruns at other seeds: the last column counts the
/// seeds (the committed one included) whose outcome matches the committed
/// one part by part.
pub(crate) fn table(results: &Results, seeds: &[Vec<Result<Judged, String>>]) -> String {
    let claims = claims();
    let rows = judge_all(results);
    let seeded = !seeds.is_empty();
    let mut s = String::from(
        "| # | claim of the paper | paper | reproduced (± one standard error) | verdict | rule |",
    );
    if seeded {
        s.push_str(" same verdict at |");
    }
    s.push('\n');
    s.push_str("|---|---|---|---|---|---|");
    if seeded {
        s.push_str("---|");
    }
    s.push('\n');
    // A cell may not hold a bare `|` (|x| in a rule, say).
    let cell = |t: &str| t.replace('|', "\\|");
    for (k, (claim, row)) in claims.iter().zip(&rows).enumerate() {
        let (reproduced, verdict) = match row {
            Ok(j) => (j.reproduced.clone(), format!("**{}**", j.verdict)),
            Err(why) => ("—".to_string(), format!("**not computed: {why}**")),
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} |",
            k + 1,
            cell(claim.claim),
            cell(claim.paper),
            cell(&reproduced),
            cell(&verdict),
            cell(&claim.rule)
        ));
        if seeded {
            let same = seeds
                .iter()
                .filter(|other| match (row, &other[k]) {
                    (Ok(a), Ok(b)) => a.parts == b.parts,
                    _ => false,
                })
                .count()
                + usize::from(row.is_ok());
            s.push_str(&format!(" {same} of {} seeds |", seeds.len() + 1));
        }
        s.push('\n');
    }
    s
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::geometry;
    use crate::scene::Quality;

    fn e(value: f64, stderr: f64) -> Estimate {
        Estimate { value, stderr }
    }

    fn summary(
        target: &str,
        geometry: crate::output::Geometry,
        stats: &[(&str, Estimate)],
    ) -> Summary {
        Summary {
            target: target.into(),
            quality: Quality::Quick,
            seed: 1,
            seeds: String::new(),
            code_version: String::new(),
            replicas: Some(4),
            scene: None,
            overrides: Vec::new(),
            geometry,
            statistics: stats.iter().map(|(n, v)| Statistic::new(*n, *v)).collect(),
        }
    }

    #[test]
    fn rules_judge_by_their_stated_thresholds() {
        let far = [("x".into(), e(1.0, 0.01)), ("y".into(), e(0.8, 0.01))];
        assert_eq!(distinct(&far).0, Outcome::Holds);
        let near = [("x".into(), e(1.0, 0.05)), ("y".into(), e(0.9, 0.05))];
        assert_eq!(distinct(&near).0, Outcome::Fails);
        let between = [("x".into(), e(1.0, 0.01)), ("y".into(), e(0.94, 0.01))];
        assert_eq!(distinct(&between).0, Outcome::Undecided);
        assert_eq!(coincide(e(0.02, 0.01)).0, Outcome::Holds);
        assert_eq!(coincide(e(0.04, 0.01)).0, Outcome::Fails);
        assert_eq!(Outcome::above(e(0.2, 0.01), 0.1, 3.0), Outcome::Holds);
        assert_eq!(Outcome::above(e(0.05, 0.01), 0.1, 3.0), Outcome::Fails);
        assert_eq!(Outcome::above(e(0.11, 0.01), 0.1, 3.0), Outcome::Undecided);
    }

    #[test]
    fn a_missing_summary_is_named_in_every_row_that_needs_it() {
        let t = table(&Results::new(&[], "DIR"), &[]);
        assert_eq!(t.matches("not computed").count(), claims().len() - 1, "{t}");
        assert!(t.contains("needs the fig3 summary, which DIR lacks"), "{t}");
        assert!(t.contains("not testable here"), "{t}");
    }

    /// A dome fails "nearly constant" and a flat bulk passes, whatever the
    /// 10 % rule of the largest deviation would have said.
    #[test]
    fn a_dome_fails_nearly_constant_and_a_flat_bulk_passes() {
        let g = geometry([
            ("lz", 32.0.into()),
            ("bins", 32.0.into()),
            ("energy_ratios", vec![1.0, 25.0].into()),
        ]);
        let s = summary(
            "fig1",
            g,
            &[
                ("bulk_dome.gaussian.ratio_1", e(0.002, 0.002)),
                ("wall_to_bulk_change.gaussian.ratio_1", e(0.5, 0.01)),
                (
                    "bulk_dome_over_wall_change.gaussian.ratio_1",
                    e(0.004, 0.004),
                ),
                ("bulk_dome.gaussian.ratio_25", e(0.09, 0.005)),
                ("wall_to_bulk_change.gaussian.ratio_25", e(0.6, 0.01)),
                (
                    "bulk_dome_over_wall_change.gaussian.ratio_25",
                    e(0.15, 0.008),
                ),
            ],
        );
        let j = nearly_constant(&Results::new(&[("fig1", &s)], "test")).unwrap();
        assert_eq!(
            j.parts.iter().map(|p| p.1).collect::<Vec<_>>(),
            [Outcome::Holds, Outcome::Fails]
        );
    }

    /// The onset is the first window from which every later one is on the
    /// plateau: an excursion before a return does not count, one after
    /// does.
    #[test]
    fn plateau_onset_reads_windows_from_the_recorded_geometry() {
        let g = geometry([
            ("onset_windows", vec![0.0, 5.0, 10.0, 20.0].into()),
            ("plateau", vec![20.0, 40.0].into()),
            ("q_max", 60.0.into()),
            ("energy_ratios", vec![1.0, 25.0].into()),
        ]);
        let w = |c: u32, lo: u32, hi: u32| {
            format!("gamma_q_window_minus_plateau.ratio_{c}.q_{lo}_{hi}")
        };
        let names = [
            w(1, 0, 4),
            w(1, 5, 9),
            w(1, 10, 19),
            w(1, 41, 59),
            w(25, 0, 4),
            w(25, 5, 9),
            w(25, 10, 19),
            w(25, 41, 59),
        ];
        let values = [
            e(-0.5, 0.01),
            e(0.0, 0.01),
            e(0.01, 0.01),
            e(0.0, 0.01),
            e(-0.5, 0.01),
            e(0.0, 0.01),
            e(-0.05, 0.01),
            e(0.0, 0.01),
        ];
        let stats: Vec<(&str, Estimate)> = names.iter().map(String::as_str).zip(values).collect();
        let s = summary("fig3", g, &stats);
        let j = plateau_onset(&Results::new(&[("fig3", &s)], "test")).unwrap();
        assert_eq!(
            j.parts.iter().map(|p| p.1).collect::<Vec<_>>(),
            [Outcome::Holds, Outcome::Fails],
            "{}",
            j.verdict
        );
        assert!(j.verdict.contains("from q = 5"), "{}", j.verdict);
        assert!(j.verdict.contains("from q = 20"), "{}", j.verdict);
    }

    /// A height summary of three stationary heights and the target's fit.
    fn height_summary(fit: &[(&str, Estimate)], drift_at_64: f64) -> Summary {
        let mut stats: Vec<(String, Estimate)> = Vec::new();
        for lz in [16.0, 32.0, 64.0, 128.0] {
            stats.push((
                format!("centre_gamma_spread.main.lz_{lz}.ratio_25_minus_ratio_1"),
                e(-4.0 / lz, 0.003),
            ));
            for c in [1.0, 25.0] {
                stats.push((format!("regime.main.lz_{lz}.ratio_{c}"), e(0.0, 0.0)));
                let settled = lz != 64.0 || drift_at_64.abs() < 3.0;
                stats.push((
                    format!("stationary.main.lz_{lz}.ratio_{c}"),
                    e(if settled { 1.0 } else { 0.0 }, 0.0),
                ));
                for obs in HEIGHT_STATIONARITY {
                    let zv = if lz == 64.0 && obs == "peak_area_fraction" {
                        drift_at_64
                    } else {
                        0.5
                    };
                    stats.push((
                        format!("stationarity_z.{obs}.main.lz_{lz}.ratio_{c}"),
                        e(zv, 1.0),
                    ));
                }
            }
        }
        for (n, v) in fit {
            stats.push((format!("spread_fit.main.{n}"), *v));
        }
        let refs: Vec<(&str, Estimate)> = stats.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        summary(
            "height",
            geometry([
                ("heights", vec![16.0, 32.0, 64.0, 128.0].into()),
                ("energy_ratios", vec![1.0, 25.0].into()),
            ]),
            &refs,
        )
    }

    fn height_outcome(s: &Summary) -> (Outcome, String) {
        let j = height(&Results::new(&[("height", s)], "test")).unwrap();
        (j.parts[0].1, j.verdict.clone())
    }

    #[test]
    fn the_boundary_rule_reads_the_fitted_limit_and_the_fit_quality() {
        let fit = |limit: Estimate, p: f64| {
            vec![
                ("fitted", e(1.0, 0.0)),
                ("points", e(4.0, 0.0)),
                ("limit", limit),
                ("dof", e(1.0, 0.0)),
                ("p_value", e(p, 0.0)),
            ]
        };
        // A limit 5 sigma from 0 with a good fit: remembered.
        assert_eq!(
            height_outcome(&height_summary(&fit(e(0.05, 0.01), 0.5), 0.5)).0,
            Outcome::Holds
        );
        // Within 3 sigma of 0: forgotten.
        assert_eq!(
            height_outcome(&height_summary(&fit(e(0.02, 0.01), 0.5), 0.5)).0,
            Outcome::Fails
        );
        // A bad fit decides nothing, whatever the limit.
        assert_eq!(
            height_outcome(&height_summary(&fit(e(0.05, 0.01), 0.001), 0.5)).0,
            Outcome::Undecided
        );
        // An exact fit (no p-value) decides nothing either.
        let exact = vec![
            ("fitted", e(1.0, 0.0)),
            ("points", e(3.0, 0.0)),
            ("limit", e(0.05, 0.01)),
            ("dof", e(0.0, 0.0)),
            ("p_value", e(f64::NAN, 0.0)),
        ];
        assert_eq!(
            height_outcome(&height_summary(&exact, 0.5)).0,
            Outcome::Undecided
        );
        // No fit: the count of stationary heights says why.
        let nan = e(f64::NAN, f64::NAN);
        let none = [
            ("fitted", e(0.0, 0.0)),
            ("points", e(2.0, 0.0)),
            ("limit", nan),
            ("dof", e(f64::NAN, 0.0)),
            ("p_value", e(f64::NAN, 0.0)),
        ];
        let (o, v) = height_outcome(&height_summary(&none, 0.5));
        assert_eq!(o, Outcome::Undecided);
        assert!(v.contains("2 stationary heights"), "{v}");
        // A drifting band at Lz = 64 is named, to be rerun longer.
        let (_, v) = height_outcome(&height_summary(&fit(e(0.02, 0.01), 0.5), 3.2));
        assert!(v.contains("Lz = 64 (peak_area_fraction"), "{v}");
    }
}
