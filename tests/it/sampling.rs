//! Exact time averages and snapshot averages of a stationary process have
//! the same expectation (CONVENTIONS.md, "Sampling"). Both observers watch the
//! same trajectories, so the per-replica differences of their estimates
//! are small and a wrongly integrated flight stands out: each statistic's
//! mean difference over independent replicas must be zero within its
//! standard error (bulk gamma: |z| <= 4; bins: chi-squared at the 0.1% level).

use crate::common::{periodic, start};
use repro::models::edmd::config::DEFAULT_CELL_SIZE;
use repro::models::edmd::engine::Stop;
use repro::models::edmd::observers::{ProfileSums, SnapshotProfile, TimeAverageProfile};
use repro::models::edmd::{Boundary, Config, WallKind};
use repro::paper;
use repro::stats::MeanOfReplicas;
use statrs::distribution::{ChiSquared, ContinuousCDF, Normal, StudentsT};

const REPLICAS: u64 = 16;
const BINS: usize = 16;
/// Snapshot interval: much shorter than the bulk gamma's correlation time
/// (about 2, `repro bench sampling`), so that the paired differences are
/// small.
const INTERVAL: f64 = 0.25;

/// The paper's 48 x 32 box of 200 discs between gaussian walls.
fn fig1_box(energy_b: f64) -> Config {
    let mut cfg = paper::edmd_config(200, 5.0, DEFAULT_CELL_SIZE);
    cfg.boundary = Boundary::Walls {
        kind: WallKind::Gaussian,
        energy: [1.0, energy_b],
    };
    cfg
}

fn mean_energy(p: &ProfileSums, s: usize, k: usize) -> f64 {
    p.energy[s][k] / p.count[s][k]
}

fn bulk_gamma(p: &ProfileSums) -> f64 {
    (p.bulk[0][1] / p.bulk[0][0]) / (p.bulk[1][1] / p.bulk[1][0])
}

/// Per statistic, the replicas' differences (time average minus snapshots):
/// bulk gamma, then per bin gamma(z), n_a/n_b(z) and the share of all discs
/// found there (the ratios alone would hide an error common to both species).
struct Differences {
    bulk: MeanOfReplicas,
    gamma: Vec<MeanOfReplicas>,
    density: Vec<MeanOfReplicas>,
    occupancy: Vec<MeanOfReplicas>,
}

fn paired_differences(cfg: &Config, energy: [f64; 2], seed: u64, time: f64) -> Differences {
    let mut d = Differences {
        bulk: MeanOfReplicas::new(),
        gamma: vec![MeanOfReplicas::new(); BINS],
        density: vec![MeanOfReplicas::new(); BINS],
        occupancy: vec![MeanOfReplicas::new(); BINS],
    };
    for r in 0..REPLICAS {
        let mut sim = start(cfg, energy, seed, &[r]);
        sim.run(Stop::Collisions(20_000), &mut ()).unwrap();
        let mut obs = (
            SnapshotProfile::new(cfg.lz, BINS, INTERVAL),
            TimeAverageProfile::new(&sim.view(), BINS),
        );
        sim.run(Stop::Time(time), &mut obs).unwrap();
        let (snap, avg) = (&obs.0.sums, &obs.1.sums);
        assert!(
            (obs.1.duration - time).abs() < 1e-9 * time,
            "time covered {} != {time}",
            obs.1.duration
        );
        // Every disc is somewhere at every instant: the disc-time sums to
        // N times the duration.
        let disc_time: f64 = avg.count.iter().flatten().sum();
        let n = cfg.n_total() as f64;
        assert!(
            (disc_time / (n * time) - 1.0).abs() < 1e-9,
            "disc-time {disc_time} != {n} x {time}"
        );
        d.bulk.push(bulk_gamma(avg) - bulk_gamma(snap));
        for k in 0..BINS {
            let gamma = |p: &ProfileSums| mean_energy(p, 0, k) / mean_energy(p, 1, k);
            let density = |p: &ProfileSums| p.count[0][k] / p.count[1][k];
            let share = |p: &ProfileSums| {
                let all: f64 = p.count.iter().flatten().sum();
                (p.count[0][k] + p.count[1][k]) / all
            };
            d.gamma[k].push(gamma(avg) - gamma(snap));
            d.density[k].push(density(avg) - density(snap));
            d.occupancy[k].push(share(avg) - share(snap));
        }
    }
    d
}

/// The mean difference over its standard error, mapped from Student's t
/// (R - 1 degrees of freedom) to a standard normal score.
fn normal_score(m: &MeanOfReplicas) -> f64 {
    let e = m.estimate();
    let t = StudentsT::new(0.0, 1.0, (m.len() - 1) as f64).unwrap();
    Normal::new(0.0, 1.0)
        .unwrap()
        .inverse_cdf(t.cdf(e.value / e.stderr))
}

fn assert_zero_bins(what: &str, bins: &[MeanOfReplicas]) {
    let z: Vec<f64> = bins.iter().map(normal_score).collect();
    let chi2: f64 = z.iter().map(|z| z * z).sum();
    let limit = ChiSquared::new(z.len() as f64).unwrap().inverse_cdf(0.999);
    assert!(
        chi2 <= limit,
        "{what}: time average and snapshots differ, chi2 = {chi2:.1} > {limit:.1}, z = {z:.2?}"
    );
}

fn assert_agree(d: &Differences, what: &str) {
    let e = d.bulk.estimate();
    let z = normal_score(&d.bulk);
    eprintln!(
        "{what}: bulk gamma, time average - snapshots = {:.2e} ± {:.2e}",
        e.value, e.stderr
    );
    assert!(z.abs() <= 4.0, "{what}: bulk gamma differs, z = {z:.2}");
    assert_zero_bins(&format!("{what}, gamma(z)"), &d.gamma);
    assert_zero_bins(&format!("{what}, n_a/n_b(z)"), &d.density);
    assert_zero_bins(&format!("{what}, share of discs per bin"), &d.occupancy);
}

/// The paper's box between gaussian walls, E_b/E_a = 5 and 25.
#[test]
fn time_average_and_snapshots_agree_between_walls() {
    for (c, ratio) in [5.0, 25.0].into_iter().enumerate() {
        let cfg = fig1_box(ratio);
        let d = paired_differences(&cfg, [1.0, ratio], 31 + c as u64, 400.0);
        assert_agree(&d, &format!("walls, E_b/E_a = {ratio}"));
    }
}

/// Elastic discs in a box periodic in z too (equilibrium, stationary):
/// flights cross the z boundary between the events
/// the observer sees, so the bins must wrap.
#[test]
fn time_average_and_snapshots_agree_in_a_periodic_box() {
    let cfg = periodic(200, 0.1, 1.0, 5.0);
    let d = paired_differences(&cfg, [1.0, 5.0], 41, 100.0);
    assert_agree(&d, "periodic box");
}
