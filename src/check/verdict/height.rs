//! The rule on the height study: whether the effect of the boundary is
//! remembered as the box grows taller.

use super::shared::{case_label, cases, fmt, z};
use super::{COINCIDE_SIGMA, Judged, Outcome, Results};

/// The height study's stationarity rule, for the rule's text (the target
/// applies it and records `stationary.<point>`).
const STATIONARY_SIGMA: f64 = crate::targets::height::STATIONARY_Z;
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
    let mut fitted: Vec<Fitted> = Vec::new();
    for &lz in &heights {
        let (point, worst, at) = height_point(r, id, lz, &cs)?;
        match worst {
            Some((what, zv)) => unsettled.push(format!("Lz = {lz} ({what}, z = {zv:.1})")),
            None => fitted.push(at),
        }
        points.push(point);
    }
    let reproduced = format!(
        "centre gamma, E_b/E_a = {hi_c} minus {lo_c} (regimes per case): {}; fitted limits of \
         centre gamma {}",
        points.join(", "),
        fitted_limits(r, id, &cs),
    );
    let (outcome, detail) = match one_state(&fitted) {
        Ok(()) => fit_verdict(r, id, &heights),
        Err(why) => (Outcome::Undecided, not_one_state(r, id, &why)),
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

/// The worst stationarity score of a height not stationary: (observable
/// and case, z).
type Worst = Option<(String, f64)>;

/// A height the fit reads: its spread and the regime of every case.
struct Fitted {
    lz: f64,
    spread: crate::stats::Estimate,
    regimes: Vec<&'static str>,
}

/// Whether the fitted heights can be one state that `s_inf + c Lz^-p`
/// describes: every case in one regime at every height (centre gamma of a
/// band or a cluster is another quantity than a gas's), and |spread| never
/// growing with Lz by more than `COINCIDE_SIGMA` combined errors (the form
/// only decays). Else why not.
fn one_state(fitted: &[Fitted]) -> Result<(), String> {
    let mut seen: Vec<&str> = fitted.iter().flat_map(|f| f.regimes.clone()).collect();
    seen.sort_unstable();
    seen.dedup();
    if seen.len() > 1 {
        let at: Vec<String> = fitted
            .iter()
            .map(|f| format!("Lz = {}: {}", f.lz, f.regimes.join("/")))
            .collect();
        return Err(format!(
            "the fitted heights are in more than one regime ({}), and s_inf + c Lz^-p \
             describes one state",
            at.join(", ")
        ));
    }
    for w in fitted.windows(2) {
        let rise = w[1].spread.value.abs() - w[0].spread.value.abs();
        let sigma = w[0].spread.stderr.hypot(w[1].spread.stderr);
        if rise > COINCIDE_SIGMA * sigma {
            return Err(format!(
                "|spread| grows from Lz = {} to {} by {:.1} standard errors, where \
                 s_inf + c Lz^-p only decays",
                w[0].lz,
                w[1].lz,
                rise / sigma
            ));
        }
    }
    Ok(())
}

/// The undecided verdict's detail when the heights are not one state: why,
/// the fit the target made over them anyway, and what would decide.
fn not_one_state(r: &Results, id: &str, why: &str) -> String {
    let fit = |name: &str| r.get(id, &format!("spread_fit.main.{name}")).ok();
    let made = match (fit("limit"), fit("exponent"), fit("p_value")) {
        (Some(l), Some(e), Some(p)) if l.value.is_finite() => format!(
            " (the fit over them, not read: s_inf = {}, exponent p = {}, chi-square p-value \
             {:.3})",
            fmt(l),
            fmt(e),
            p.value
        ),
        _ => String::new(),
    };
    format!(
        "{why}{made}; deciding needs more heights in one regime: taller boxes at a lower \
         area fraction, which stay a gas, or the cluster's own series beyond Lz = 256"
    )
}

/// One height's spread with the regime of each case, and, if the target
/// found a case there not stationary, its worst score by observable.
fn height_point(
    r: &Results,
    id: &str,
    lz: f64,
    cs: &[f64],
) -> Result<(String, Worst, Fitted), String> {
    let (lo_c, hi_c) = (cs[0], cs[cs.len() - 1]);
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
    let point = format!("Lz = {lz}: {} ({})", fmt(spread), regimes.join("/"));
    let at = Fitted {
        lz,
        spread,
        regimes,
    };
    Ok((point, worst, at))
}

/// The limits the target fitted to each case's centre gamma and to the
/// elastic control's spread, those it could fit.
fn fitted_limits(r: &Results, id: &str, cs: &[f64]) -> String {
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
    if limits.is_empty() {
        format!("none{elastic}")
    } else {
        format!("{}{elastic}", limits.join(", "))
    }
}

/// The outcome of the spread's fit with a free limit, and why.
fn fit_verdict(r: &Results, id: &str, heights: &[f64]) -> (Outcome, String) {
    let fit = |name: &str| r.get(id, &format!("spread_fit.main.{name}"));
    let fitted = fit("fitted").is_ok_and(|f| f.value == 1.0);
    match (fit("limit"), fit("dof")) {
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
    }
}

pub(super) fn height(r: &Results) -> Result<Judged, String> {
    boundary_remembered(r, "height")
}

pub(super) fn height_long(r: &Results) -> Result<Judged, String> {
    boundary_remembered(r, "height_long")
}

pub(super) fn height_rule() -> String {
    format!(
        "fit spread(Lz) = s_inf + c Lz^-p to the stationary heights (every observable's \
         half-windows within {STATIONARY_SIGMA} sigma); holds (remembered) if the fit is \
         acceptable (chi-square p > {FIT_P}) and |s_inf| exceeds {COINCIDE_SIGMA} standard \
         errors, does not hold (forgotten) if acceptable and within them, else undecided; \
         undecided too, the fit not read, if the fitted heights are not one state (a case in \
         another regime, gas, band or cluster, at some height, or |spread| growing with Lz by \
         more than {COINCIDE_SIGMA} standard errors)"
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::verdict::fixtures::{e, summary};
    use crate::output::Summary;
    use crate::output::geometry;
    use crate::stats::Estimate;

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
                ("exponent", e(1.5, 0.1)),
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
        // A band at one height: not one state, undecided whatever the fit.
        let mut banded = height_summary(&fit(e(0.05, 0.01), 0.5), 0.5);
        for st in &mut banded.statistics {
            if st.name == "regime.main.lz_128.ratio_25" {
                st.value = 1.0;
            }
        }
        let (o, v) = height_outcome(&banded);
        assert_eq!(o, Outcome::Undecided);
        assert!(v.contains("Lz = 128: gas/band"), "{v}");
        assert!(
            v.contains(
                "the fit over them, not read: s_inf = 0.050 ± 0.010, exponent p = 1.50 ± 0.10, \
                 chi-square p-value 0.500"
            ),
            "{v}"
        );
        // |spread| rising by more than 3 errors: not one state either.
        let mut rising = height_summary(&fit(e(0.05, 0.01), 0.5), 0.5);
        for st in &mut rising.statistics {
            if st.name == "centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1" {
                st.value = -0.2;
            }
        }
        let (o, v) = height_outcome(&rising);
        assert_eq!(o, Outcome::Undecided);
        assert!(v.contains("grows from Lz = 64 to 128"), "{v}");
        // A drifting band at Lz = 64 is named, to be rerun longer.
        let (_, v) = height_outcome(&height_summary(&fit(e(0.02, 0.01), 0.5), 3.2));
        assert!(v.contains("Lz = 64 (peak_area_fraction"), "{v}");
    }
}
