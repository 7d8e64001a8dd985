//! `repro bench sampling`: for the profiles of Figs. 1-2, snapshots at fixed
//! time intervals against exact time averages between events
//! (CONVENTIONS.md, "Sampling"). Every method runs the same replicas (same seeds,
//! same warm-up) for the same simulated time on the calling thread, and is
//! judged by the cost of accuracy, sigma^2 x CPU seconds: the CPU seconds
//! that would bring sigma to 1 (divide by 1e-6 for sigma = 0.001). The
//! snapshot series also gives the integrated autocorrelation time, which
//! says when shorter intervals stop adding information.

use crate::models::edmd::config::DEFAULT_CELL_SIZE;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::SnapshotProfile;
use crate::models::edmd::{Observer, View};
use crate::paper;
use crate::scene::event_driven::{Sampling, warmed_up};
use crate::seeds;
use crate::stats::Estimate;
use crate::targets::ratio_profiles::{ProfileRecord, case_of};
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use serde::Serialize;

/// What to measure.
#[derive(Clone, Debug, Serialize)]
pub struct SamplingBench {
    /// Independent replicas of each (ratio, method).
    pub replicas: u64,
    /// Simulated time sampled by each replica (units of d / sqrt(E_a/m_a)).
    pub time: f64,
    /// Snapshot intervals to compare with the time average.
    pub intervals: Vec<f64>,
    /// Heating cases E_b/E_a.
    pub ratios: Vec<f64>,
    /// Warm-up before sampling, in collisions per disc.
    pub warmup_collisions_per_disc: f64,
}

impl SamplingBench {
    /// Checks the ranges, naming the command-line option at fault.
    pub fn validate(&self) -> Result<()> {
        if self.replicas < 3 {
            bail!("--replicas must be at least 3 (a spread of spreads needs them)");
        }
        if !(self.time.is_finite() && self.time > 0.0) {
            bail!("--time must be a positive simulated time");
        }
        if self.intervals.is_empty()
            || self
                .intervals
                .iter()
                .any(|&dt| !(dt > 0.0 && dt < self.time))
        {
            bail!("--intervals must be a non-empty list of values in (0, --time)");
        }
        if self.ratios.is_empty() || self.ratios.iter().any(|&r| !(r.is_finite() && r > 0.0)) {
            bail!("--ratios must be a non-empty list of positive E_b/E_a");
        }
        Ok(())
    }
}

/// Integrated autocorrelation time of a snapshot series.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Autocorrelation {
    /// tau_int = 1/2 + sum of the autocorrelations, in snapshots; the
    /// statistical inefficiency (snapshots per independent sample) is twice it.
    pub tau_snapshots: f64,
    /// Its standard error (Sokal's estimate).
    pub tau_stderr: f64,
    /// The same in simulated time.
    pub tau_time: f64,
    /// Summation window (Sokal's automatic window, M >= 5 tau).
    pub window: usize,
}

/// One (ratio, method) row of the table.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// E_b/E_a.
    pub ratio: f64,
    /// `time_average` or `snapshots`.
    pub method: &'static str,
    /// The snapshot interval.
    pub interval: Option<f64>,
    /// CPU seconds of the sampling runs, all replicas (warm-up excluded).
    pub cpu_seconds: f64,
    /// Median CPU seconds of one replica.
    pub median_replica_seconds: f64,
    /// Bulk gamma over the replicas.
    pub bulk_gamma: Estimate,
    /// Median over bins of the standard error of gamma(z).
    pub median_bin_sigma_gamma: f64,
    /// Median over bins of the standard error of n_a/n_b(z).
    pub median_bin_sigma_density: f64,
    /// Bulk gamma's sigma^2 x replicas x median replica seconds.
    pub cost_bulk: f64,
    /// The same with the median bin sigma of gamma(z).
    pub cost_bins: f64,
    /// Relative standard error of a sigma from this many replicas,
    /// 1/sqrt(2(R-1)); a cost's is twice it (before timing noise).
    pub sigma_relative_error: f64,
    /// Snapshots per replica.
    pub snapshots: Option<usize>,
    /// Of the linearised bulk-gamma snapshot series.
    pub autocorrelation: Option<Autocorrelation>,
}

/// CPU time of the calling thread, in seconds (Linux: the scheduler's own
/// count of the thread's run time, so other processes on a shared machine
/// do not inflate it).
pub(crate) fn thread_cpu_seconds() -> Result<f64> {
    const PATH: &str = "/proc/thread-self/schedstat";
    let text = std::fs::read_to_string(PATH)
        .with_context(|| format!("reading {PATH} (thread CPU time; Linux only)"))?;
    let ns: u64 = text
        .split_whitespace()
        .next()
        .and_then(|f| f.parse().ok())
        .with_context(|| format!("unexpected contents of {PATH}: {text:?}"))?;
    Ok(ns as f64 * 1e-9)
}

/// A snapshot profile that also keeps each snapshot's bulk sums (the series
/// for the autocorrelation time).
struct Recorded {
    profile: SnapshotProfile,
    bulk: Vec<[[f64; 2]; 2]>,
}

impl Observer for Recorded {
    fn sample_interval(&self) -> Option<f64> {
        self.profile.sample_interval()
    }
    fn sample(&mut self, sim: &View<'_>) {
        let before = self.profile.sums.bulk;
        self.profile.sample(sim);
        let after = self.profile.sums.bulk;
        self.bulk.push(std::array::from_fn(|s| {
            std::array::from_fn(|k| after[s][k] - before[s][k])
        }));
    }
}

/// The bulk-gamma snapshot series linearised about the run's pooled means:
/// the relative change of gamma = (E_a/N_a)/(E_b/N_b) each snapshot would
/// cause, so that its autocorrelation is gamma's.
fn linearised(bulk: &[[[f64; 2]; 2]]) -> Vec<f64> {
    let n = bulk.len() as f64;
    let mean: [[f64; 2]; 2] = std::array::from_fn(|s| {
        std::array::from_fn(|k| bulk.iter().map(|b| b[s][k]).sum::<f64>() / n)
    });
    bulk.iter()
        .map(|b| {
            b[0][1] / mean[0][1] - b[0][0] / mean[0][0] - b[1][1] / mean[1][1]
                + b[1][0] / mean[1][0]
        })
        .collect()
}

/// Integrated autocorrelation time of stationary series of equal length
/// (independent replicas of one process), from their autocovariances
/// averaged over the series, with Sokal's automatic window: the smallest
/// M with M >= `c` tau(M). `None` if the series are too short to find one.
pub(crate) fn integrated_autocorrelation(series: &[Vec<f64>], c: f64) -> Option<(f64, f64, usize)> {
    let n = series.iter().map(Vec::len).min()?;
    if n < 4 {
        return None;
    }
    let centred: Vec<Vec<f64>> = series
        .iter()
        .map(|x| {
            let m = x[..n].iter().sum::<f64>() / n as f64;
            x[..n].iter().map(|v| v - m).collect()
        })
        .collect();
    let autocov = |t: usize| -> f64 {
        centred
            .iter()
            .map(|x| (0..n - t).map(|k| x[k] * x[k + t]).sum::<f64>() / n as f64)
            .sum::<f64>()
            / centred.len() as f64
    };
    let c0 = autocov(0);
    if c0 <= 0.0 {
        return None;
    }
    let mut tau = 0.5;
    for m in 1..n / 2 {
        tau += autocov(m) / c0;
        if m as f64 >= c * tau {
            let total = (n * series.len()) as f64;
            let stderr = tau * (2.0 * (2 * m + 1) as f64 / total).sqrt();
            return Some((tau, stderr, m));
        }
    }
    None
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// One method's replicas: sums, CPU seconds and (snapshots) bulk series.
struct Runs {
    sums: Vec<ProfileRecord>,
    seconds: Vec<f64>,
    series: Vec<Vec<f64>>,
}

/// Base seed of the benchmark's replicas.
const SEED: u64 = 2007_1035;

/// Runs the comparison, reporting progress in replica runs.
pub fn run(settings: &SamplingBench, progress: &ProgressBar) -> Result<Vec<Row>> {
    settings.validate()?;
    let methods: Vec<Sampling> = std::iter::once(Sampling::TimeAverage)
        .chain(settings.intervals.iter().map(|&dt| Sampling::Snapshots(dt)))
        .collect();
    progress.set_length((settings.ratios.len() * methods.len()) as u64 * settings.replicas);
    let mut rows = Vec::new();
    for (c, &ratio) in settings.ratios.iter().enumerate() {
        let cfg = paper::edmd_config(2 * paper::N_PER_SPECIES, ratio, DEFAULT_CELL_SIZE);
        // Bins one diameter wide, as in the scenes of Figs. 1-2.
        let bins = cfg.lz.round() as usize;
        let warm = (settings.warmup_collisions_per_disc * cfg.n_total() as f64 / 2.0).ceil() as u64;
        let mut runs: Vec<Runs> = methods
            .iter()
            .map(|_| Runs {
                sums: Vec::new(),
                seconds: Vec::new(),
                series: Vec::new(),
            })
            .collect();
        // Methods interleaved replica by replica, so that a slow spell of
        // the shared machine is spread over all of them.
        for r in 0..settings.replicas {
            for (m, method) in methods.iter().enumerate() {
                let mut sim = warmed_up(&cfg, seeds::rng(SEED, &[c as u64, r]), warm)?;
                let stop = Stop::Time(settings.time);
                let t0 = thread_cpu_seconds()?;
                let sums = match *method {
                    Sampling::TimeAverage => Sampling::TimeAverage.run(&mut sim, stop, bins)?,
                    Sampling::Snapshots(dt) => {
                        let mut obs = Recorded {
                            profile: SnapshotProfile::new(cfg.lz, bins, dt),
                            bulk: Vec::new(),
                        };
                        sim.run(stop, &mut obs)?;
                        runs[m].series.push(linearised(&obs.bulk));
                        obs.profile.sums
                    }
                };
                runs[m].seconds.push(thread_cpu_seconds()? - t0);
                runs[m].sums.push(ProfileRecord::from(sums));
                progress.inc(1);
            }
        }
        for (method, run) in methods.iter().zip(runs) {
            rows.push(row(settings, ratio, *method, run));
        }
    }
    Ok(rows)
}

fn row(settings: &SamplingBench, ratio: f64, method: Sampling, run: Runs) -> Row {
    let refs: Vec<&ProfileRecord> = run.sums.iter().collect();
    let case = case_of(&refs, paper::BOX[1]);
    let r = settings.replicas as f64;
    let replica_seconds = median(run.seconds.clone());
    let median_bin_sigma_gamma = median(case.gamma.iter().map(|e| e.stderr).collect());
    let (interval, snapshots, autocorrelation) = match method {
        Sampling::TimeAverage => (None, None, None),
        Sampling::Snapshots(dt) => (
            Some(dt),
            run.series.iter().map(Vec::len).min(),
            integrated_autocorrelation(&run.series, 5.0).map(|(tau, stderr, window)| {
                Autocorrelation {
                    tau_snapshots: tau,
                    tau_stderr: stderr,
                    tau_time: tau * dt,
                    window,
                }
            }),
        ),
    };
    Row {
        ratio,
        method: match method {
            Sampling::TimeAverage => "time_average",
            Sampling::Snapshots(_) => "snapshots",
        },
        interval,
        cpu_seconds: run.seconds.iter().sum(),
        median_replica_seconds: replica_seconds,
        bulk_gamma: case.bulk_gamma,
        median_bin_sigma_gamma,
        median_bin_sigma_density: median(case.density_ratio.iter().map(|e| e.stderr).collect()),
        cost_bulk: case.bulk_gamma.stderr.powi(2) * r * replica_seconds,
        cost_bins: median_bin_sigma_gamma.powi(2) * r * replica_seconds,
        sigma_relative_error: 1.0 / (2.0 * (r - 1.0)).sqrt(),
        snapshots,
        autocorrelation,
    }
}

/// The rows as a Markdown table.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "| E_b/E_a | method | CPU s | bulk gamma | sigma^2 s (bulk) | median bin sigma gamma(z) | sigma^2 s (bins) | median bin sigma n_a/n_b | tau_int (snapshots) | tau_int (time) |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let method = match r.interval {
            Some(dt) => format!("snapshots every {dt}"),
            None => "time average".into(),
        };
        let (tau_n, tau_t) = match r.autocorrelation {
            Some(a) => (
                format!("{:.2} ± {:.2}", a.tau_snapshots, a.tau_stderr),
                format!(
                    "{:.2} ± {:.2}",
                    a.tau_time,
                    a.tau_stderr * r.interval.unwrap_or(0.0)
                ),
            ),
            None => ("—".into(), "—".into()),
        };
        // A cost is a variance: twice a sigma's relative error.
        let cost_error = format!("± {:.0}%", 200.0 * r.sigma_relative_error);
        s.push_str(&format!(
            "| {} | {} | {:.1} | {:.4} ± {:.4} | {:.2e} {cost_error} | {:.4} | {:.2e} {cost_error} | {:.4} | {} | {} |\n",
            r.ratio,
            method,
            r.cpu_seconds,
            r.bulk_gamma.value,
            r.bulk_gamma.stderr,
            r.cost_bulk,
            r.median_bin_sigma_gamma,
            r.cost_bins,
            r.median_bin_sigma_density,
            tau_n,
            tau_t,
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    /// An AR(1) series x_k = a x_{k-1} + noise has tau_int = (1/2)(1+a)/(1-a).
    #[test]
    fn autocorrelation_time_of_an_ar1_process() {
        let a: f64 = 0.8;
        let mut rng = seeds::rng(5, &[]);
        let series: Vec<Vec<f64>> = (0..8)
            .map(|_| {
                let mut x = 0.0;
                (0..20_000)
                    .map(|_| {
                        let noise: f64 = rng.random::<f64>() - 0.5;
                        x = a * x + noise;
                        x
                    })
                    .collect()
            })
            .collect();
        let (tau, stderr, window) = integrated_autocorrelation(&series, 5.0).unwrap();
        let exact = 0.5 * (1.0 + a) / (1.0 - a);
        assert!(
            (tau - exact).abs() < 4.0 * stderr,
            "tau {tau} ± {stderr} vs {exact} (window {window})"
        );
    }

    #[test]
    fn white_noise_has_tau_one_half() {
        let mut rng = seeds::rng(6, &[]);
        let series: Vec<Vec<f64>> = (0..4)
            .map(|_| (0..10_000).map(|_| rng.random::<f64>()).collect())
            .collect();
        let (tau, stderr, _) = integrated_autocorrelation(&series, 5.0).unwrap();
        assert!((tau - 0.5).abs() < 4.0 * stderr, "tau {tau} ± {stderr}");
    }
}
