//! The size of the golden test: how often it rejects a correct run. Each
//! draw compares two independent runs of the same code (different seeds),
//! so every rejection is a false alarm; the rate is reported with its
//! binomial error next to the nominal rate, for the golden rule
//! (`golden::passes`: every |z| <= 4 and the joint rotation test at
//! `FAMILY_ALPHA`) and for the rule with the independence chi-squared as
//! its joint test (`golden::independent_chi2`).
//!
//! Ignored in `cargo test`: they take minutes. Run them with
//!
//!     cargo test --locked golden_size -- --ignored --nocapture
//!
//! `GOLDEN_NULL_DRAWS` sets the number of draws of each experiment
//! (paper/ENGINEERING.md, "Size of the golden test", has the results).

use repro::check::golden::{self, FAMILY_ALPHA, K_SIGMA, Row, Snapshot};
use repro::output::{Statistic, Summary};
use repro::scene::{self, Quality, overrides};
use repro::seeds;
use repro::stats::Estimate;
use repro::target::RunContext;
use repro::targets::find;

/// Levels at which the joint tests' p-values are checked for uniformity
/// besides `FAMILY_ALPHA` (the rotation p-value is exact at every level).
const LEVELS: [f64; 3] = [0.1, 0.05, 0.01];

fn draws(default: usize) -> usize {
    std::env::var("GOLDEN_NULL_DRAWS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Rejection counts over the draws of one experiment.
#[derive(Default)]
struct Tally {
    draws: usize,
    statistics: usize,
    effective: f64,
    per_statistic: usize,
    old_joint: usize,
    new_joint: usize,
    old_rule: usize,
    new_rule: usize,
    new_at: [usize; 3],
    old_at: [usize; 3],
}

impl Tally {
    fn add(&mut self, rows: &[Row]) {
        let per = rows.iter().all(|r| r.cmp.pass);
        let old = golden::independent_chi2(rows);
        let new = golden::family(rows);
        assert_eq!(new.unpaired, 0, "rows without replica deviations");
        self.draws += 1;
        self.statistics = new.statistics;
        self.effective += new.effective;
        self.per_statistic += usize::from(!per);
        self.old_joint += usize::from(!old.pass);
        self.new_joint += usize::from(!new.pass);
        self.old_rule += usize::from(!(per && old.pass));
        self.new_rule += usize::from(!(per && new.pass));
        for (k, &a) in LEVELS.iter().enumerate() {
            self.new_at[k] += usize::from(new.p_value <= a);
            self.old_at[k] += usize::from(old.p_value <= a);
        }
    }

    /// Prints the table of rates.
    fn report(&self, name: &str) {
        let n = self.draws as f64;
        let rate = |c: usize| {
            let p = c as f64 / n;
            // With no rejection, the error is that of one in n draws.
            let e = (p.max(1.0 / n) * (1.0 - p) / n).sqrt();
            format!("{p:.4} ± {e:.4} ({c}/{})", self.draws)
        };
        let bound = FAMILY_ALPHA + self.statistics as f64 * 6.3e-5;
        let mut s = format!(
            "\n{name}: {} draws, {} statistics (effective dimension {:.1} on average)\n\n\
             | test | nominal | rejection rate |\n|---|---|---|\n",
            self.draws,
            self.statistics,
            self.effective / n
        );
        s += &format!(
            "| every z within {K_SIGMA} | <= {:.4} | {} |\n",
            self.statistics as f64 * 6.3e-5,
            rate(self.per_statistic)
        );
        s += &format!(
            "| independence chi2 | {FAMILY_ALPHA} | {} |\n",
            rate(self.old_joint)
        );
        s += &format!(
            "| rotation test | {FAMILY_ALPHA} | {} |\n",
            rate(self.new_joint)
        );
        for (k, &a) in LEVELS.iter().enumerate() {
            s += &format!("| independence chi2 | {a} | {} |\n", rate(self.old_at[k]));
            s += &format!("| rotation test | {a} | {} |\n", rate(self.new_at[k]));
        }
        s += &format!(
            "| old rule (z and chi2) | <= {bound:.4} | {} |\n",
            rate(self.old_rule)
        );
        s += &format!(
            "| golden rule (z and rotation) | <= {bound:.4} | {} |\n",
            rate(self.new_rule)
        );
        eprintln!("{s}");
    }
}

/// A snapshot of means of replicas: `x[r][i]` is replica `r`'s value of
/// statistic `i`, and the statistics are exactly what a target's means of
/// replicas would report (value, standard error, jackknife).
fn means_of(x: &[Vec<f64>]) -> Snapshot {
    let n = x.len();
    let m = x[0].len();
    let mean =
        |rows: &[&Vec<f64>], i: usize| rows.iter().map(|r| r[i]).sum::<f64>() / rows.len() as f64;
    let all: Vec<&Vec<f64>> = x.iter().collect();
    let statistics = (0..m)
        .map(|i| {
            let mu = mean(&all, i);
            let var = x.iter().map(|r| (r[i] - mu).powi(2)).sum::<f64>() / (n - 1) as f64;
            Statistic::new(
                format!("s.bin_{i}"),
                Estimate {
                    value: mu,
                    stderr: (var / n as f64).sqrt(),
                },
            )
        })
        .collect();
    let loo: Vec<Vec<Statistic>> = (0..n)
        .map(|out| {
            let rest: Vec<&Vec<f64>> = x
                .iter()
                .enumerate()
                .filter(|&(r, _)| r != out)
                .map(|(_, v)| v)
                .collect();
            (0..m)
                .map(|i| Statistic::new(format!("s.bin_{i}"), Estimate::exact(mean(&rest, i))))
                .collect()
        })
        .collect();
    let summary = Summary {
        target: "synthetic".into(),
        quality: Quality::Quick,
        seed: 0,
        seeds: String::new(),
        code_version: String::new(),
        records_from: Vec::new(),
        replicas: Some(n as u64),
        scene: None,
        overrides: Vec::new(),
        geometry: Default::default(),
        statistics,
    };
    Snapshot::jackknifed(&summary, &loo)
}

/// One replica of a synthetic profile of `bins` bins: a replica-level
/// amplitude times a smooth shape (the whole profile moving together, as a
/// replica's temperature does), an AR(1) term with correlation `rho`
/// between neighbouring bins and white noise; then the profile's mean and
/// the difference of its halves as derived statistics, which share every
/// bin's replicas.
fn synthetic_replica(rng: &mut impl rand::Rng, bins: usize, amplitude: f64, rho: f64) -> Vec<f64> {
    use rand::RngExt;
    use rand_distr::StandardNormal;
    let mut g = || -> f64 { rng.sample(StandardNormal) };
    let u = g();
    let mut ar = g();
    let mut x: Vec<f64> = (0..bins)
        .map(|i| {
            if i > 0 {
                ar = rho * ar + (1.0 - rho * rho).sqrt() * g();
            }
            let shape = (std::f64::consts::PI * i as f64 / bins as f64).cos();
            1.0 + amplitude * u * (0.5 + shape) + 0.5 * ar + 0.2 * g()
        })
        .collect();
    if amplitude > 0.0 || rho > 0.0 {
        let mean = x.iter().sum::<f64>() / bins as f64;
        let half = x[..bins / 2].iter().sum::<f64>() - x[bins / 2..].iter().sum::<f64>();
        x.push(mean);
        x.push(half / bins as f64);
    }
    x
}

fn synthetic(case: u64, name: &str, amplitude: f64, rho: f64) -> Tally {
    let n = draws(4000);
    let mut t = Tally::default();
    for d in 0..n as u64 {
        let mut rng = seeds::rng(0x6e75_6c6c, &[case, d]);
        let mut group = || {
            let x: Vec<Vec<f64>> = (0..4)
                .map(|_| synthetic_replica(&mut rng, 64, amplitude, rho))
                .collect();
            means_of(&x)
        };
        let (g, new) = (group(), group());
        t.add(&golden::compare_all(&g, &new, K_SIGMA));
    }
    t.report(name);
    t
}

/// Whether `count` rejections in `draws` are within 4 binomial errors of
/// the rate `level`.
fn at_level(count: usize, draws: usize, level: f64) -> bool {
    let n = draws as f64;
    (count as f64 / n - level).abs() <= 4.0 * (level * (1.0 - level) / n).sqrt()
}

#[test]
#[ignore = "null experiment: a few minutes"]
fn golden_size_synthetic_profiles() {
    let independent = synthetic(0, "synthetic, 64 independent bins", 0.0, 0.0);
    let correlated = synthetic(1, "synthetic, 64 correlated bins and 2 derived", 1.0, 0.9);
    // The rotation test is exact for Gaussian replicas of any covariance:
    // its rate at every level is the level, within binomial error.
    for t in [&independent, &correlated] {
        assert!(at_level(t.new_joint, t.draws, FAMILY_ALPHA));
        for (k, &a) in LEVELS.iter().enumerate() {
            assert!(
                at_level(t.new_at[k], t.draws, a),
                "level {a}: {}",
                t.new_at[k]
            );
        }
    }
    // The independence chi-squared reads a replica's whole-profile
    // fluctuation as 66 independent ones.
    assert!(
        correlated.old_joint as f64 > 10.0 * FAMILY_ALPHA * correlated.draws as f64,
        "{}",
        correlated.old_joint
    );
}

/// `draws` pairs of independent quick runs of target `id` with the
/// overrides `set` (each run its own seed, derived from the scene's), each
/// pair compared by the golden rule.
fn engine(id: &str, set: &[&str], default_draws: usize) -> Tally {
    let root = scene::project_root();
    let t = find(id).unwrap();
    let path = scene::path(&root, id);
    let text = scene::read(&path).unwrap();
    let n = draws(default_draws);
    let run = |k: u64| {
        let mut o: Vec<overrides::Override> = set
            .iter()
            .map(|s| overrides::Override::parse(s).unwrap())
            .collect();
        let seed = seeds::derive(0x6e75_6c6c, &[k]) >> 1;
        o.push(overrides::Override::parse(&format!("seed={seed}")).unwrap());
        let scene_text = overrides::apply(&text, &o).unwrap();
        let (_, mut snap) =
            golden::run(t, &RunContext::quiet(&path, scene_text, Quality::Quick)).unwrap();
        // Two seeds of one scene: the provenance row would fail every pair.
        snap.seed = 0;
        snap
    };
    let mut tally = Tally::default();
    let start = std::time::Instant::now();
    let mut dropped = 0;
    for d in 0..n as u64 {
        let (mut g, mut new) = (run(2 * d), run(2 * d + 1));
        dropped += common_rows(&mut g, &mut new);
        tally.add(&golden::compare_all(&g, &new, K_SIGMA));
        if (d + 1) % 25 == 0 {
            eprintln!(
                "{id}: {} of {n} draws, {:.0} s, {} old / {} new rejections",
                d + 1,
                start.elapsed().as_secs_f64(),
                tally.old_rule,
                tally.new_rule
            );
        }
    }
    tally.report(&format!(
        "{id} ({}), pairs of independent runs; {:.1} rows a pair on one side only or without deviations, left out",
        set.join(", "),
        dropped as f64 / n as f64
    ));
    tally
}

/// Keeps the statistics both snapshots have, with replica deviations where
/// they carry an error; returns how many entries it dropped. Short runs
/// leave sparse bins (Fig. 3's wall-to-wall flights at high q) empty in
/// some replica sets, and a statistic on one side only fails whatever the
/// test: the experiment measures the size of the test on the rest.
fn common_rows(a: &mut Snapshot, b: &mut Snapshot) -> usize {
    let usable = |e: &golden::Entry| e.stderr == 0.0 || !e.jackknife.is_empty();
    let keep = |x: &Snapshot, y: &Snapshot| -> Vec<golden::Entry> {
        x.statistics
            .iter()
            .filter(|e| usable(e) && y.statistics.iter().any(|f| f.name == e.name && usable(f)))
            .cloned()
            .collect()
    };
    let before = a.statistics.len() + b.statistics.len();
    let (ka, kb) = (keep(a, b), keep(b, a));
    a.statistics = ka;
    b.statistics = kb;
    before - a.statistics.len() - b.statistics.len()
}

/// Whether `count` rejections in `draws` are no more than 4 binomial
/// errors (and one draw) above the rate `level`.
fn at_most(count: usize, draws: usize, level: f64) -> bool {
    let expect = level * draws as f64;
    count as f64 <= expect + 4.0 * expect.sqrt() + 1.0
}

/// The golden rule's joint test on a real target rejects at its level,
/// within binomial error, and the whole rule within its union bound.
fn check_engine(t: &Tally) {
    assert!(
        at_most(t.new_joint, t.draws, FAMILY_ALPHA),
        "{}",
        t.new_joint
    );
    for (k, &a) in LEVELS.iter().enumerate() {
        assert!(
            at_level(t.new_at[k], t.draws, a),
            "level {a}: {}",
            t.new_at[k]
        );
    }
    let bound = FAMILY_ALPHA + t.statistics as f64 * 6.3e-5;
    assert!(at_most(t.new_rule, t.draws, bound), "{}", t.new_rule);
}

#[test]
#[ignore = "null experiment: about 5 minutes on 2 cores"]
fn golden_size_fig1_short_runs() {
    check_engine(&engine(
        "fig1",
        &[
            "quality.quick.sample_collisions_per_disc=30",
            "quality.quick.warmup_collisions_per_disc_per_lz2=0.02",
        ],
        300,
    ));
}

#[test]
#[ignore = "null experiment: about 5 minutes on 2 cores"]
fn golden_size_fig3_short_runs() {
    check_engine(&engine(
        "fig3",
        &[
            "quality.quick.sample_collisions_per_disc=40",
            "quality.quick.warmup_collisions_per_disc_per_lz2=0.02",
            "q.q_max=20",
            "q.plateau=[8, 16]",
        ],
        300,
    ));
}
