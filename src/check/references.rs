//! Every statistic that has an exact or an independently computed
//! reference, against it, in one table: its z, its two-sided p (Student's t
//! with the summary's replicas less one degrees of freedom), and Holm's
//! step-down test over the whole family at a stated family-wise level.
//!
//! Invariant: golden snapshots are not references (quick and paper runs
//! share seed streams), so none is read here; a reference is a closed form,
//! an exact property of the model, or another method (kinetic theory,
//! DSMC, a mean-field recursion). Each entry says which, and an approximate
//! reference says what it neglects: a failure of an exact one is a bug.

use crate::output::{Statistic, Summary, selects};
use crate::stats::Estimate;
use statrs::distribution::{ContinuousCDF, Normal, StudentsT};

/// The family-wise error rate of Holm's test over the table.
pub(crate) const FAMILY_LEVEL: f64 = 0.01;

/// Where an entry's reference value comes from.
enum Reference {
    /// A fixed value (1 for a ratio to an exact law, 0 for a difference).
    Value(f64),
    /// The statistic of the same summary named by replacing the first
    /// `from` in the measured name by `to` (its own error, if any, counts).
    Rename(&'static str, &'static str),
}

/// One family of comparisons.
struct Entry {
    target: &'static str,
    /// The measured statistics: a name pattern, `*` standing for any text.
    measured: &'static str,
    reference: Reference,
    /// What the reference is.
    what: &'static str,
    /// For an approximate reference, what it neglects; `None` where the
    /// reference is exact, so that a failure is a bug.
    approximation: Option<&'static str>,
}

const ENTRIES: &[Entry] = &[
    Entry {
        target: "fig1",
        measured: "emission_energy_over_heating.a.*",
        reference: Reference::Rename(
            "emission_energy_over_heating.a.",
            "emission_energy_over_heating_exact.",
        ),
        what: "mean energy of an emitted disc over E_s: the wall law's exact moment",
        approximation: None,
    },
    Entry {
        target: "fig1",
        measured: "emission_energy_over_heating.b.*",
        reference: Reference::Rename(
            "emission_energy_over_heating.b.",
            "emission_energy_over_heating_exact.",
        ),
        what: "the same for species b",
        approximation: None,
    },
    Entry {
        target: "fig3",
        measured: "gamma_q0.*",
        reference: Reference::Rename("gamma_q0.", "gamma_q0_exact."),
        what: "gamma of discs not yet collided where E_b/E_a = m_b/m_a: m_a/m_b exactly",
        approximation: None,
    },
    Entry {
        target: "validation",
        measured: "equilibrium.gamma_z.bin_*",
        reference: Reference::Value(1.0),
        what: "elastic discs, flux-weighted walls, E_a = E_b: equipartition in every bin",
        approximation: None,
    },
    Entry {
        target: "validation",
        measured: "equilibrium.density_ratio_z.bin_*",
        reference: Reference::Value(1.0),
        what: "the same: uniform composition in every bin",
        approximation: None,
    },
    Entry {
        target: "validation",
        measured: "equilibrium.temperature_over_wall.*",
        reference: Reference::Value(1.0),
        what: "the same: the gas at the walls' temperature",
        approximation: None,
    },
    Entry {
        target: "validation",
        measured: "equilibrium.kurtosis_over_gaussian.*",
        reference: Reference::Value(1.0),
        what: "the same: Maxwellian velocities",
        approximation: None,
    },
    Entry {
        target: "validation",
        measured: "energy_balance.*.relative_difference",
        reference: Reference::Value(0.0),
        what: "steady state: wall power equals collisional loss",
        approximation: None,
    },
    Entry {
        target: "validation",
        measured: "collision_frequency.ratio_to_enskog.*",
        reference: Reference::Value(1.0),
        what: "Enskog collision frequency with Henderson's contact value",
        approximation: Some("molecular chaos and an approximate contact value"),
    },
    Entry {
        target: "validation",
        measured: "haff.zeta_ratio",
        reference: Reference::Value(1.0),
        what: "Haff's cooling rate",
        approximation: Some("a Maxwellian cooling state (the Sonine correction) and Enskog's rate"),
    },
    Entry {
        target: "validation",
        measured: "haff.end_temperature_ratio",
        reference: Reference::Value(1.0),
        what: "Haff's law at the end of the run",
        approximation: Some("the same, integrated over the run"),
    },
    Entry {
        target: "validation",
        measured: "cooling.gamma_ratio",
        reference: Reference::Value(1.0),
        what: "Garzó-Dufty cooling-state gamma, event-driven discs",
        approximation: Some("Maxwellian distributions in the cooling rates"),
    },
    Entry {
        target: "validation",
        measured: "dsmc.*.gamma_ratio",
        reference: Reference::Value(1.0),
        what: "Garzó-Dufty cooling-state gamma, DSMC of the same Boltzmann-Enskog equation",
        approximation: Some("Maxwellian distributions in the cooling rates"),
    },
    Entry {
        target: "validation",
        measured: "cooling.gamma_minus_dsmc",
        reference: Reference::Value(0.0),
        what: "event-driven discs against DSMC in the same cooling state",
        approximation: Some(
            "molecular chaos (DSMC has none of the velocity correlations of real discs)",
        ),
    },
    Entry {
        target: "fig4",
        measured: "model3_monte_carlo.gamma.*",
        reference: Reference::Rename("model3_monte_carlo.gamma.", "model3.gamma."),
        what: "model 3's closed form against a Monte Carlo run of the same process",
        approximation: None,
    },
    Entry {
        target: "fig4",
        measured: "model2_event_average.n2000.*",
        reference: Reference::Rename("model2_event_average.n2000.", "closure.gamma."),
        what: "model 2 (2N = 2000, event average) against its large-N closure",
        approximation: Some("finite N: the closure is exact only as N -> infinity"),
    },
    Entry {
        target: "fig4",
        measured: "model2.n*",
        reference: Reference::Rename("model2.", "recursion.gamma."),
        what: "model 2 after heating against its one-step mean-field recursion",
        approximation: Some(
            "mean field: the recursion neglects fluctuations of the energies within a step",
        ),
    },
];

/// One compared statistic.
struct Row<'a> {
    entry: &'a Entry,
    name: String,
    measured: Estimate,
    reference: Estimate,
    z: f64,
    p: f64,
    fails: bool,
}

/// Holm's step-down test: which of the p-values are rejected at family
/// level `alpha` (the smallest is tested at `alpha / m`, the next at
/// `alpha / (m - 1)`, ..., stopping at the first that passes).
pub(crate) fn holm(p: &[f64], alpha: f64) -> Vec<bool> {
    let mut order: Vec<usize> = (0..p.len()).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let m = p.len();
    let mut rejected = vec![false; m];
    for (rank, &i) in order.iter().enumerate() {
        if p[i] <= alpha / (m - rank) as f64 {
            rejected[i] = true;
        } else {
            break;
        }
    }
    rejected
}

fn rows<'a>(summaries: &[(&str, &Summary)]) -> Vec<Row<'a>> {
    let normal = Normal::standard();
    let mut rows = Vec::new();
    for entry in ENTRIES {
        let Some((_, s)) = summaries.iter().find(|(i, _)| *i == entry.target) else {
            continue;
        };
        for st in s
            .statistics
            .iter()
            .filter(|st| selects(entry.measured, &st.name))
        {
            let reference = match entry.reference {
                Reference::Value(v) => Some(Estimate::exact(v)),
                Reference::Rename(from, to) => st
                    .name
                    .starts_with(from)
                    .then(|| st.name.replacen(from, to, 1))
                    .and_then(|n| s.get(&n))
                    .map(Statistic::estimate),
            };
            let Some(reference) = reference else { continue };
            let d = st.estimate().minus(reference);
            let z = d.value / d.stderr;
            // The error comes from the summary's replicas: z follows
            // Student's t with one degree of freedom fewer.
            let p = match s.replicas.filter(|&n| n >= 2) {
                Some(n) => StudentsT::new(0.0, 1.0, (n - 1) as f64)
                    .map_or(f64::NAN, |t| 2.0 * t.sf(z.abs())),
                None => 2.0 * normal.sf(z.abs()),
            };
            rows.push(Row {
                entry,
                name: st.name.clone(),
                measured: st.estimate(),
                reference,
                z,
                p,
                fails: false,
            });
        }
    }
    let p: Vec<f64> = rows.iter().map(|r| r.p).collect();
    for (r, f) in rows.iter_mut().zip(holm(&p, FAMILY_LEVEL)) {
        r.fails = f;
    }
    rows
}

/// How many statistics of `summaries` each family of the table compares,
/// `(target, pattern, count)`, so that a test can catch a family that a
/// renamed statistic left empty.
pub fn family_sizes(summaries: &[(&str, &Summary)]) -> Vec<(&'static str, &'static str, usize)> {
    let rows = rows(summaries);
    ENTRIES
        .iter()
        .map(|e| {
            let n = rows.iter().filter(|r| std::ptr::eq(r.entry, e)).count();
            (e.target, e.measured, n)
        })
        .collect()
}

fn fmt(e: Estimate) -> String {
    crate::output::format_estimate(&Statistic::new("", e))
}

/// The table in Markdown: one line a family (count, largest |z|, failures
/// of Holm's test, each failure named with what its reference neglects),
/// then every comparison, folded.
pub(crate) fn table(summaries: &[(&str, &Summary)]) -> String {
    let rows = rows(summaries);
    let m = rows.len();
    let failures: Vec<&Row> = rows.iter().filter(|r| r.fails).collect();
    let mut s = format!(
        "{m} comparisons with a reference; Holm's step-down test at a family-wise level of \
         {FAMILY_LEVEL} rejects {}.\n\n",
        failures.len()
    );
    s.push_str(
        "| target | measured | reference | kind | comparisons | largest \\|z\\| | rejected |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for entry in ENTRIES {
        let family: Vec<&Row> = rows
            .iter()
            .filter(|r| std::ptr::eq(r.entry, entry))
            .collect();
        if family.is_empty() {
            continue;
        }
        let worst = family.iter().map(|r| r.z.abs()).fold(0.0, f64::max);
        let rejected = family.iter().filter(|r| r.fails).count();
        s.push_str(&format!(
            "| {} | `{}` | {} | {} | {} | {worst:.1} | {rejected} |\n",
            entry.target,
            entry.measured,
            entry.what,
            entry
                .approximation
                .map_or("exact".to_string(), |a| format!("approximate: {a}")),
            family.len(),
        ));
    }
    s.push('\n');
    if failures.is_empty() {
        s.push_str("No comparison is rejected.\n");
    } else {
        s.push_str("Rejected:\n\n");
        for r in &failures {
            let why = match r.entry.approximation {
                Some(a) => format!("the reference is approximate ({a})"),
                None => "the reference is exact: a bug".to_string(),
            };
            s.push_str(&format!(
                "- {} `{}`: {} against {} (z = {:.1}); {why}.\n",
                r.entry.target,
                r.name,
                fmt(r.measured),
                fmt(r.reference),
                r.z
            ));
        }
    }
    s.push_str("\n<details><summary>Every comparison</summary>\n\n");
    s.push_str("| target | statistic | measured | reference | z | p | rejected |\n|---|---|---|---|---|---|---|\n");
    for r in &rows {
        s.push_str(&format!(
            "| {} | `{}` | {} | {} | {:.2} | {:.2e} | {} |\n",
            r.entry.target,
            r.name,
            fmt(r.measured),
            fmt(r.reference),
            r.z,
            r.p,
            if r.fails { "yes" } else { "no" }
        ));
    }
    s.push_str("\n</details>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holm_steps_down_and_stops_at_the_first_pass() {
        // m = 4, alpha = 0.05: thresholds 0.0125, 0.0167, 0.025, 0.05.
        let p = [0.04, 0.001, 0.015, 0.03];
        assert_eq!(holm(&p, 0.05), [false, true, true, false]);
        // 0.03 > 0.05/2 stops the descent: 0.04 <= 0.05 is not rejected.
        assert_eq!(holm(&[0.001, 0.03, 0.04], 0.05), [true, false, false]);
        assert_eq!(holm(&[], 0.05), Vec::<bool>::new());
    }
}
