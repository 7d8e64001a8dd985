//! The rules on Fig. 3: the distribution P(l) of the heights l reached
//! between collisions, and gamma after q collisions.

use super::shared::{case_label, cases, coincide, distinct, fmt, listing, per_case, z};
use super::{COINCIDE_SIGMA, DISTINCT_SIGMA, Judged, Outcome, Results};
use crate::stats::Estimate;

/// The collision count by which gamma(q) should have reached its plateau
/// (the paper's "small number", after the cited MD result of about 10).
pub(super) const PLATEAU_ONSET: f64 = 10.0;
/// Bins of P(l) within which two peaks coincide.
pub(super) const PEAK_BINS: f64 = 2.0;

pub(super) fn p_of_l(r: &Results) -> Result<Judged, String> {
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

pub(super) fn plateau_onset(r: &Results) -> Result<Judged, String> {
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

pub(super) fn plateau_depends(r: &Results) -> Result<Judged, String> {
    let values = per_case(r, "fig3", |c| format!("plateau_gamma.ratio_{c}"))?;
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

pub(super) fn wall_to_wall(r: &Results) -> Result<Judged, String> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::verdict::fixtures::{e, summary};
    use crate::output::geometry;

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
}
