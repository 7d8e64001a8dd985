//! Physics validation of the engines (CONVENTIONS.md, "Independent checks"):
//! assertions on the `validation` target's quick summary, run once for all
//! the tests of this module and the golden test. Every statistic there has a standard error
//! from independent replicas.
//!
//! A check passes when `|value - reference| <= allowance + 3 sigma`, where
//! "3 sigma" is read on the normal score of the replicas' Student t (with
//! few replicas t has heavier tails than the normal law: `stats::compare_replicas`)
//! and the allowance is a stated systematic error of the reference (the
//! kinetic theory's approximation, a finite-size effect), zero where the
//! reference is exact. The chi-squared sums of the equilibrium profiles are
//! tested at the 0.1% level.

use crate::common::quick_summary;
use repro::output::{Statistic, Summary};
use repro::stats::compare_replicas;
use statrs::distribution::{ChiSquared, ContinuousCDF};
use std::sync::OnceLock;

/// Standard errors (normal scores) a check allows beyond its allowance.
const K_SIGMA: f64 = 3.0;

/// The quick summary, computed once (shared with the golden test).
fn summary() -> &'static Summary {
    static SUMMARY: OnceLock<Summary> = OnceLock::new();
    SUMMARY.get_or_init(|| quick_summary("validation"))
}

fn stat(name: &str) -> &'static Statistic {
    summary()
        .get(name)
        .unwrap_or_else(|| panic!("the validation summary has no `{name}`"))
}

/// Checks `|value - reference| <= allowance + K_SIGMA sigma`: the
/// difference beyond the (absolute) allowance is scored as a Student t of
/// the summary's replicas.
fn assert_agrees(name: &str, reference: f64, allowance: f64) {
    let s = stat(name);
    let d = s.value - reference;
    let beyond = d.signum() * (d.abs() - allowance).max(0.0);
    let c = compare_replicas(
        (reference + beyond, s.stderr, summary().replicas),
        (reference, 0.0, None),
        K_SIGMA,
    );
    let msg = format!(
        "{name} = {} ± {} against {reference} (allowance {allowance}): score {:.2} beyond the allowance",
        s.value, s.stderr, c.z
    );
    eprintln!("{msg}");
    assert!(c.pass, "{msg}");
}

/// A chi-squared per degree of freedom within the 0.1% tail of its law.
fn assert_chi2(name: &str, dof: usize) {
    let s = stat(name);
    let limit = ChiSquared::new(dof as f64).unwrap().inverse_cdf(0.999) / dof as f64;
    eprintln!("{name} = {:.3} (limit {limit:.3}, {dof} dof)", s.value);
    assert!(s.value <= limit, "{name} = {} > {limit}", s.value);
}

/// Statistics whose names start with `prefix`.
fn count(prefix: &str) -> usize {
    summary()
        .statistics
        .iter()
        .filter(|s| s.name.starts_with(prefix))
        .count()
}

/// (a) Elastic discs between flux-weighted walls at equal wall temperature
/// are in equilibrium: gamma(z) = 1 and n_a/n_b = 1 in every bin (a
/// chi-squared over the bins, each score from the replicas) and in the
/// bulk, and the velocity components are Gaussian with variance T/m: the
/// second moment over the wall's and the kurtosis over the Gaussian's are
/// 1, and the folded histogram has the Gaussian's shape.
#[test]
fn a_elastic_maxwell_walls_give_equilibrium() {
    let bins = count("equilibrium.gamma_z.bin_");
    assert!(bins >= 4, "{bins} bins");
    assert_chi2("equilibrium.gamma_z.chi2_per_dof", bins);
    assert_chi2("equilibrium.density_ratio_z.chi2_per_dof", bins);
    assert_agrees("equilibrium.bulk_gamma", 1.0, 0.0);
    assert_agrees("equilibrium.bulk_density_ratio", 1.0, 0.0);
    let shape_dof = stat("equilibrium.velocity_shape.dof").value as usize;
    for s in ["a", "b"] {
        assert_agrees(&format!("equilibrium.temperature_over_wall.{s}"), 1.0, 0.0);
        assert_agrees(&format!("equilibrium.kurtosis_over_gaussian.{s}"), 1.0, 0.0);
        assert_chi2(
            &format!("equilibrium.velocity_shape.chi2_per_dof.{s}"),
            shape_dof,
        );
    }
}

/// (b) In the steady state at the paper's point the walls put in what the
/// collisions dissipate, for both wall forms: (P_wall - P_loss)/P_loss = 0.
#[test]
fn b_energy_balance_in_the_steady_state() {
    for wall in ["gaussian", "maxwell"] {
        assert_agrees(
            &format!("energy_balance.{wall}.relative_difference"),
            0.0,
            0.0,
        );
        assert!(stat(&format!("energy_balance.{wall}.collision_power")).value > 0.0);
    }
}

/// (c) Elastic discs in a periodic box collide at the Enskog rate with
/// Henderson's contact value, each species. Allowance 0.3%: Henderson's
/// chi is within 0.02% of the virial series at phi = 0.1, and the contact
/// value of a finite periodic system differs by O(1/N) (the ratios are
/// 0.9997 ± 0.0004 and 1.0007 ± 0.0004 at paper quality).
#[test]
fn c_collision_frequency_matches_enskog() {
    for s in ["a", "b"] {
        assert_agrees(
            &format!("collision_frequency.ratio_to_enskog.{s}"),
            1.0,
            0.003,
        );
    }
}

/// (d) Haff's law in 2D: the fitted slope of T^(-1/2) over zeta0 t in the
/// fit window is zeta0/(2 sqrt T0), zeta0 = (1 - eta^2) n d chi sqrt(pi
/// T0/m). Allowance 1%: the Maxwellian zeta0 leaves out the cumulant a2 of
/// the cooling state (3 a2/16 = -0.17% at eta = 0.98) and the velocity
/// correlations and hydrodynamic fluctuations of a dense cooling gas in a
/// finite box, which the code does not model (the ratio is 0.9924 ± 0.0013
/// at 64 replicas, 0.9912 ± 0.0017 at paper quality).
#[test]
fn d_haffs_law() {
    assert_agrees("haff.zeta_ratio", 1.0, 0.01);
}

/// (e) The homogeneous cooling state of the binary mixture (m_b/m_a = 5),
/// in a box below the size at which shear sets in: gamma agrees with the
/// Garzó-Dufty root of zeta_a = zeta_b (Maxwellian approximation, computed
/// in `models::kinetic_theory`) within 1%, and with DSMC of the same
/// mixture (model 2, relative-speed pairs, no heating).
///
/// Allowances: against DSMC 0.3% of gamma (the finite box: the momentum
/// constraint raises gamma by about 0.14% at 1000 discs, and its
/// hydrodynamic fluctuations carry flow energy, mostly the heavy
/// species'); against the Maxwellian theory 0.5% at eta = 0.98 (DSMC finds
/// it 0.2% low there) and 1.5% at eta = 0.93, where DSMC finds it about 1%
/// low. Besides, the event-driven gamma must lie within 1% of the theory
/// outright: with the quick errors (0.4%) the 3-sigma rule alone would let
/// the theory's eta be off by 0.01 (1.7% in gamma) unnoticed.
#[test]
fn e_homogeneous_cooling_state() {
    assert_agrees("cooling.gamma_ratio", 1.0, 0.005);
    let edmd = stat("cooling.gamma_ratio");
    assert!(
        (edmd.value - 1.0).abs() <= 0.01,
        "cooling-state gamma {} of the Garzó-Dufty value: not within 1%",
        edmd.value
    );
    let gamma = stat("cooling.gamma").value;
    assert_agrees("cooling.gamma_minus_dsmc", 0.0, 0.003 * gamma);
    assert_agrees("dsmc.eta_0.98.gamma_ratio", 1.0, 0.005);
    assert_agrees("dsmc.eta_0.93.gamma_ratio", 1.0, 0.015);
    // The theory itself, computed in code, at the quoted points.
    assert!((stat("cooling.gamma_garzo_dufty").value - 0.964).abs() < 5e-4);
    assert!((stat("dsmc.eta_0.93.gamma_garzo_dufty").value - 0.878).abs() < 5e-4);
}
