//! Physics validation of the event-driven engine (CONVENTIONS.md, "Independent
//! physics checks"). Every estimate has a standard error from independent
//! replicas; tolerances are stated beside each check.

use crate::common::{periodic, start};
use repro::models::edmd::config::DEFAULT_CELL_SIZE;
use repro::models::edmd::engine::Stop;
use repro::models::edmd::observers::{
    CollisionCount, EnergyLedger, SnapshotProfile, SpeciesEnergy, VelocityHistogram,
};
use repro::models::edmd::{Boundary, Config, WallKind};
use repro::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans};
use statrs::distribution::{ChiSquared, ContinuousCDF, Normal, StudentsT};

const REPLICAS: u64 = 8;

fn walls(kind: WallKind, eta: f64, energy: [f64; 2]) -> Config {
    Config {
        lx: 48.0,
        lz: 32.0,
        diameter: 1.0,
        n: [100, 100],
        mass: [1.0, 5.0],
        eta: [[eta; 2]; 2],
        boundary: Boundary::Walls { kind, energy },
        tc: None,
        cell_size: DEFAULT_CELL_SIZE,
    }
}

/// Sum of squared z-scores and the number of terms, for a chi-squared test.
fn chi2_of(z: &[f64]) -> (f64, usize) {
    (z.iter().map(|z| z * z).sum(), z.len())
}

/// Fails if the z-scores are not consistent with N(0, 1) at the 0.1% level.
fn assert_chi2(what: &str, z: &[f64]) {
    let (chi2, dof) = chi2_of(z);
    let limit = ChiSquared::new(dof as f64).unwrap().inverse_cdf(0.999);
    let zmax = z.iter().fold(0.0f64, |m, z| m.max(z.abs()));
    assert!(
        chi2 <= limit,
        "{what}: chi2 = {chi2:.1} > {limit:.1} ({dof} dof), max |z| = {zmax:.2}"
    );
}

/// (a) Elastic discs between flux-weighted walls at equal wall temperature
/// are in equilibrium: gamma(z) = 1 and n_a/n_b = 1 in every bin, and the
/// velocity components are Gaussian with variance T/m. Tested by chi-squared
/// over the bins, each z-score from the spread of 8 replicas.
#[test]
fn a_elastic_maxwell_walls_give_equilibrium() {
    let cfg = walls(WallKind::Maxwell, 1.0, [1.0, 1.0]);
    // Wall temperature: v_x variance 2E/m, so T = 2E.
    let temperature = 2.0;
    let bins = 8;
    let mut gamma_bins = vec![RatioOfReplicaMeans::new(); bins];
    let mut density_bins = vec![RatioOfReplicaMeans::new(); bins];
    let mut hist_runs = Vec::new();
    for r in 0..REPLICAS {
        let mut sim = start(&cfg, [temperature, temperature], 11, &[r]);
        sim.run(Stop::Collisions(20_000), &mut ()).unwrap();
        let mut obs = (
            SnapshotProfile::new(cfg.lz, bins, 2.0),
            VelocityHistogram::new(temperature, 4.0, 16, 2.0),
        );
        sim.run(Stop::Collisions(400_000), &mut obs).unwrap();
        let (p, h) = obs;
        for k in 0..bins {
            // Temperature ratio: (E_a/N_a)/(E_b/N_b) as a ratio of pooled means.
            let p = &p.sums;
            let ta = p.energy[0][k] / p.count[0][k];
            let tb = p.energy[1][k] / p.count[1][k];
            gamma_bins[k].push(ta, tb);
            density_bins[k].push(p.count[0][k], p.count[1][k]);
        }
        hist_runs.push(h);
    }
    let z_gamma: Vec<f64> = gamma_bins.iter().map(|e| z_of(e.estimate(), 1.0)).collect();
    let z_density: Vec<f64> = density_bins
        .iter()
        .map(|e| z_of(e.estimate(), 1.0))
        .collect();
    assert_chi2("gamma(z) = 1", &z_gamma);
    assert_chi2("n_a(z)/n_b(z) = 1", &z_density);

    let normal = Normal::new(0.0, 1.0).unwrap();
    let edges = hist_runs[0].edges();
    let nb = edges.len() - 1;
    for s in 0..2 {
        // Bins folded about v = 0: a replica's histogram is shifted as a
        // whole by its slowly relaxing x momentum, which makes the bins'
        // errors strongly correlated (and the chi-squared sum too large for
        // a correct engine); the shift is odd in v and cancels on folding.
        let mut z = Vec::new();
        for k in 0..nb / 2 {
            let mirror = nb - 1 - k;
            let expected = 2.0 * (normal.cdf(edges[k + 1]) - normal.cdf(edges[k]));
            let mut f = MeanOfReplicas::new();
            for h in &hist_runs {
                let total: u64 = h.counts[s].iter().sum::<u64>() + h.outside[s];
                f.push((h.counts[s][k] + h.counts[s][mirror]) as f64 / total as f64);
            }
            z.push(z_of(f.estimate(), expected));
        }
        assert_chi2(&format!("Maxwellian velocities, species {s}"), &z);
    }
}

/// Prints and checks `|e / reference - 1| < tol`.
fn assert_relative(what: &str, e: Estimate, reference: f64, tol: f64) {
    let rel = e.value / reference - 1.0;
    let msg = format!(
        "{what}: {} ± {} vs {reference} ({rel:+.4})",
        e.value, e.stderr
    );
    eprintln!("{msg}");
    assert!(rel.abs() < tol, "{msg}");
}

/// The normal score of the t statistic `(value - reference) / stderr`: with
/// the stderr from only `REPLICAS` replicas the statistic follows Student's
/// t with `REPLICAS - 1` degrees of freedom, whose tails are much heavier
/// than the normal's; mapping it through the CDFs makes the squares
/// chi-squared, as `assert_chi2` assumes. (Summing raw t^2 fails a correct
/// engine for about one seed in three.)
fn z_of(e: Estimate, reference: f64) -> f64 {
    let t = (e.value - reference) / e.stderr;
    let student = StudentsT::new(0.0, 1.0, (REPLICAS - 1) as f64).unwrap();
    let normal = Normal::new(0.0, 1.0).unwrap();
    // Through the smaller tail, so that large |t| keep their precision.
    let tail = student.cdf(-t.abs());
    -t.signum() * normal.inverse_cdf(tail)
}

/// (b) In the steady state the walls put in what the collisions dissipate:
/// the mean of (input - loss) / (input + loss) over replicas is 0 within 3
/// standard errors, for both wall forms at the paper's parameters.
#[test]
fn b_energy_balance_in_the_steady_state() {
    for kind in [WallKind::Gaussian, WallKind::Maxwell] {
        let cfg = walls(kind, 0.93, [1.0, 5.0]);
        let mut imbalance = MeanOfReplicas::new();
        let mut relative_loss = MeanOfReplicas::new();
        for r in 0..REPLICAS {
            let mut sim = start(&cfg, [1.0, 5.0], 12, &[r]);
            sim.run(Stop::Collisions(20_000), &mut ()).unwrap();
            let mut ledger = EnergyLedger::default();
            sim.run(Stop::Collisions(200_000), &mut ledger).unwrap();
            let total = ledger.wall_input + ledger.collision_loss;
            imbalance.push((ledger.wall_input - ledger.collision_loss) / total);
            relative_loss.push(ledger.collision_loss);
        }
        let e = imbalance.estimate();
        assert!(
            e.value.abs() <= 3.0 * e.stderr,
            "{kind:?}: imbalance {} ± {}",
            e.value,
            e.stderr
        );
        assert!(relative_loss.estimate().value > 0.0);
    }
}

/// Henderson's contact value for hard discs.
fn henderson(phi: f64) -> f64 {
    (1.0 - 7.0 * phi / 16.0) / (1.0 - phi).powi(2)
}

/// (c) The collision frequency per disc in an elastic periodic box matches
/// Enskog with Henderson's contact value within 2% (statistical error about
/// 0.3%), for both species of the binary mixture.
#[test]
fn c_collision_frequency_matches_enskog() {
    let phi = 0.1;
    let cfg = periodic(2000, phi, 1.0, 5.0);
    let area = cfg.lx * cfg.lz;
    let n = [cfg.n[0] as f64 / area, cfg.n[1] as f64 / area];
    let chi = henderson(phi);
    let mut omega = [MeanOfReplicas::new(), MeanOfReplicas::new()];
    let mut temperature = MeanOfReplicas::new();
    for r in 0..4 {
        let mut sim = start(&cfg, [1.0, 1.0], 13, &[r]);
        sim.run(Stop::Collisions(20_000), &mut ()).unwrap();
        let t0 = sim.time();
        let mut count = CollisionCount::default();
        sim.run(Stop::Collisions(400_000), &mut count).unwrap();
        let dt = sim.time() - t0;
        for (s, o) in omega.iter_mut().enumerate() {
            o.push(count.suffered_by(s) as f64 / (cfg.n[s] as f64 * dt));
        }
        // Elastic: the temperature (mean KE per disc in 2D) is conserved.
        let e: f64 = (0..sim.discs().len()).map(|i| sim.kinetic(i)).sum();
        temperature.push(e / sim.discs().len() as f64);
    }
    let t = temperature.estimate().value;
    for (s, o) in omega.iter().enumerate() {
        let enskog: f64 = (0..2)
            .map(|u| {
                n[u] * chi
                    * cfg.diameter
                    * (2.0 * std::f64::consts::PI * (t / cfg.mass[s] + t / cfg.mass[u])).sqrt()
            })
            .sum();
        let e = o.estimate();
        assert_relative(
            &format!("species {s}: collision frequency vs Enskog"),
            e,
            enskog,
            0.02,
        );
        assert!(
            e.stderr / e.value < 0.01,
            "statistical error too large for a 2% test"
        );
    }
}

/// (d) Homogeneous cooling: Haff's law T(t) = T0 / (1 + zeta0 t / 2)^2 in
/// 2D, so T^(-1/2) grows linearly with slope zeta0 / (2 sqrt(T0)); the
/// measured slope agrees with zeta0 = (1 - eta^2) n d chi sqrt(pi T0 / m)
/// within 2%. Then the binary mixture (m_b = 5 m_a, eta = 0.93) in its
/// cooling state has gamma near the Maxwellian kinetic theory's 0.878.
#[test]
fn d_homogeneous_cooling() {
    // A small, weakly inelastic box (L about 25 mean free paths) stays below
    // the shear and clustering instabilities over the fit window.
    let phi = 0.1;
    let eta = 0.98;
    let cfg = periodic(1000, phi, eta, 1.0);
    let n = 1000.0 / (cfg.lx * cfg.lz);
    let t0 = 1.0;
    let zeta0 = (1.0 - eta * eta) * n * henderson(phi) * (std::f64::consts::PI * t0).sqrt();
    // Fit over zeta0 t in [0.5, 3] (T falls by ~6), after the initial transient.
    let (ta, tb) = (0.5 / zeta0, 3.0 / zeta0);
    let mut slope = MeanOfReplicas::new();
    for r in 0..8 {
        let mut sim = start(&cfg, [t0, t0], 14, &[r]);
        let mut series = SpeciesEnergy::new((tb - ta) / 40.0);
        sim.run(Stop::Time(ta), &mut ()).unwrap();
        sim.run(Stop::Time(tb - ta), &mut series).unwrap();
        // Least-squares slope of T^(-1/2) against t (T = mean KE in 2D).
        let pts: Vec<(f64, f64)> = series
            .series
            .iter()
            .map(|&(t, e)| (t, (0.5 * (e[0] + e[1])).powf(-0.5)))
            .collect();
        let m = pts.len() as f64;
        let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
        let (mx, my) = (sx / m, sy / m);
        let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), p| {
            (a + (p.0 - mx) * (p.1 - my), b + (p.0 - mx).powi(2))
        });
        slope.push(sxy / sxx);
    }
    let haff = zeta0 / (2.0 * t0.sqrt());
    assert_relative("Haff slope of T^(-1/2)", slope.estimate(), haff, 0.02);

    let cfg = periodic(2000, phi, 0.93, 5.0);
    let mut gamma = RatioOfReplicaMeans::new();
    for r in 0..4 {
        let mut sim = start(&cfg, [1.0, 1.0], 15, &[r]);
        // About 15 collisions per disc to reach the cooling state, then sample.
        sim.run(Stop::Collisions(15_000), &mut ()).unwrap();
        let mut series = SpeciesEnergy::new(0.2);
        sim.run(Stop::Collisions(15_000), &mut series).unwrap();
        // Ratio of the species energies, normalised by the instantaneous total
        // so that each sample weighs the same while the gas cools.
        let (mut a, mut b) = (0.0, 0.0);
        for (_, e) in &series.series {
            let tot = e[0] + e[1];
            a += e[0] / tot;
            b += e[1] / tot;
        }
        gamma.push(a, b);
    }
    let g = gamma.estimate();
    eprintln!("cooling-state gamma {} ± {}", g.value, g.stderr);
    // Kinetic theory (Maxwellian approximation) is good to a few percent.
    let theory = 0.878;
    assert!(
        (g.value - theory).abs() <= 3.0 * g.stderr + 0.03 * theory,
        "cooling-state gamma {} ± {} vs {theory}",
        g.value,
        g.stderr
    );
}
