//! The rules on the profiles of Figs. 1 and 2: gamma at the walls and in
//! the bulk, and the segregation of the heavier discs.

use super::shared::{case_label, cases, distinct, fmt, listing, per_case, z};
use super::{COINCIDE_SIGMA, DISTINCT_SIGMA, Judged, Outcome, Results};
use crate::stats::Estimate;

/// Largest |dome / wall-to-bulk change| that is "nearly constant".
pub(super) const FLAT_FRACTION: f64 = 0.1;

pub(super) fn not_testable(_: &Results) -> Result<Judged, String> {
    Ok(Judged::of(
        "the cited experiment's profiles are not given in the paper, and no experimental data \
         are in this repository"
            .into(),
        vec![(String::new(), Outcome::NotTestable, String::new())],
    ))
}

pub(super) fn walls_set_by_heating(r: &Results) -> Result<Judged, String> {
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

pub(super) fn nearly_constant(r: &Results) -> Result<Judged, String> {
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

pub(super) fn bulk_depends(r: &Results, id: &str) -> Result<Judged, String> {
    let values = per_case(r, id, |c| format!("bulk_gamma.gaussian.ratio_{c}"))?;
    let (o, detail) = distinct(&values);
    Ok(Judged::of(
        listing(&values),
        vec![(String::new(), o, detail)],
    ))
}

pub(super) fn segregation(r: &Results) -> Result<Judged, String> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::verdict::fixtures::{e, summary};
    use crate::output::geometry;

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
}
