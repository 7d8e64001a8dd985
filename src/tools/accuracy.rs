//! `repro bench accuracy`: run time against statistical error, per target.
//!
//! Each target runs at its `quick` profile with the sampling lengths (every
//! quality key named `sample_*`, the scene convention) multiplied by 2^k,
//! on one thread, so that wall time is core time. The standard error of
//! each headline statistic is fitted as sigma = A t^(-1/2); A^2 / sigma^2
//! is then the core time a run needs for a given sigma, and
//! (A / 0.001)^2 the cost quoted for sigma = 0.001. The free slope is
//! reported too: it is shallower than -1/2 while a fixed cost (the
//! warm-up) still weighs on the shortest runs.

use crate::output::{self, FigureData, Legend, Mark, Panel, Point, Series};
use crate::scene::{self, Quality};
use crate::target::Target;
use anyhow::{Context, Result, bail};
use indicatif::ProgressBar;
use serde::Serialize;
use serde_yaml_ng::Value;
use std::path::Path;
use std::time::Instant;

/// The error the cost of accuracy is quoted for.
pub(crate) const SIGMA_TARGET: f64 = 0.001;

/// One run of one target at one length.
#[derive(Clone, Debug, Serialize)]
pub struct Measurement {
    /// Target id.
    pub target: String,
    /// Statistic name.
    pub statistic: String,
    /// Sampling-length factor (2^k).
    pub factor: u64,
    /// Core seconds of the whole run (one thread).
    pub seconds: f64,
    /// The statistic's standard error.
    pub sigma: f64,
}

/// The fit of one statistic's errors.
#[derive(Clone, Debug, Serialize)]
pub struct Fit {
    /// Target id.
    pub target: String,
    /// Statistic name.
    pub statistic: String,
    /// `A` in sigma = A t^(-1/2) (core seconds^(1/2)).
    pub a: f64,
    /// Standard error of `ln A`, from the scatter about the fit.
    pub ln_a_stderr: f64,
    /// The least-squares slope of log sigma against log t.
    pub slope: f64,
    /// Its standard error, from the noise of a measured sigma:
    /// sd(ln sigma) = 1 / sqrt(2 (replicas - 1)) for replicas of Gaussian
    /// spread, divided by sqrt(sum (ln t - mean)^2).
    pub slope_stderr: f64,
    /// Whether the slope is within 3 standard errors of -1/2: if not, the
    /// error does not fall as 1/sqrt(time) over these lengths (warm-up
    /// bias, correlated replicas, or a statistic dominated by rare events),
    /// and A does not predict the cost of a smaller error.
    pub slope_consistent: bool,
    /// Core seconds to reach `SIGMA_TARGET`: (A / sigma)^2.
    pub seconds_to_target: f64,
}

/// `text` with every integer `quality.<quality>.sample_*` key multiplied by
/// `factor`, and the profile's `replicas` set to `replicas`.
pub(crate) fn scale_sampling(
    text: &str,
    file: &Path,
    quality: Quality,
    factor: u64,
    replicas: u64,
) -> Result<String> {
    let mut doc: Value =
        serde_yaml_ng::from_str(text).with_context(|| format!("{}: parsing", file.display()))?;
    let profile = doc
        .get_mut("quality")
        .and_then(|q| q.get_mut(quality.to_string()))
        .and_then(Value::as_mapping_mut)
        .with_context(|| format!("{}: no quality.{quality} profile", file.display()))?;
    profile.insert(Value::from("replicas"), Value::from(replicas));
    let mut scaled = 0;
    for (key, value) in profile.iter_mut() {
        let is_sampling = key.as_str().is_some_and(|k| k.starts_with("sample_"));
        if let (true, Some(n)) = (is_sampling, value.as_u64()) {
            *value = Value::from(n * factor);
            scaled += 1;
        }
    }
    if scaled == 0 {
        bail!(
            "{}: quality.{quality} has no integer `sample_*` key to scale",
            file.display()
        );
    }
    serde_yaml_ng::to_string(&doc).context("writing the scaled scene")
}

/// Runs `targets` at 2^0 .. 2^doublings times their quick sampling length,
/// with `replicas` replicas, and measures the error of their headline
/// statistics (those with a statistical error; targets without one are
/// skipped). More replicas than quick's 4 make each measured sigma less
/// noisy (its relative error is about 1 / sqrt(2 (replicas - 1))).
pub fn measure(
    root: &Path,
    targets: &[&'static Target],
    doublings: u32,
    replicas: u64,
    progress: &ProgressBar,
) -> Result<Vec<Measurement>> {
    let mut out = Vec::new();
    progress.set_length(targets.len() as u64 * (doublings as u64 + 1));
    for t in targets {
        let path = scene::path(root, t.id);
        let text = scene::read(&path)?;
        for k in 0..=doublings {
            let factor = 1u64 << k;
            progress.set_message(format!("{} x{factor}", t.id));
            let scaled = scale_sampling(&text, &path, Quality::Quick, factor, replicas)?;
            let start = Instant::now();
            let run = t.run_quiet(&path, scaled, Quality::Quick)?;
            let seconds = start.elapsed().as_secs_f64();
            for s in run.summary.statistics.iter().filter(|s| s.headline) {
                if s.stderr > 0.0 && s.stderr.is_finite() {
                    out.push(Measurement {
                        target: t.id.into(),
                        statistic: s.name.clone(),
                        factor,
                        seconds,
                        sigma: s.stderr,
                    });
                }
            }
            progress.inc(1);
        }
    }
    Ok(out)
}

/// Fits every statistic's measurements (in the order first measured).
pub fn fit(measurements: &[Measurement], replicas: u64) -> Vec<Fit> {
    let sd_ln_sigma = 1.0 / (2.0 * (replicas as f64 - 1.0)).sqrt();
    let mut keys: Vec<(&str, &str)> = Vec::new();
    for m in measurements {
        let key = (m.target.as_str(), m.statistic.as_str());
        if !keys.contains(&key) {
            keys.push(key);
        }
    }
    keys.into_iter()
        .map(|(target, statistic)| {
            let pts: Vec<(f64, f64)> = measurements
                .iter()
                .filter(|m| m.target == target && m.statistic == statistic)
                .map(|m| (m.seconds.ln(), m.sigma.ln()))
                .collect();
            let n = pts.len() as f64;
            // Slope fixed at -1/2: ln A = mean(ln sigma + ln t / 2).
            let ln_a = pts.iter().map(|(lt, ls)| ls + 0.5 * lt).sum::<f64>() / n;
            let (mt, ms) = (
                pts.iter().map(|p| p.0).sum::<f64>() / n,
                pts.iter().map(|p| p.1).sum::<f64>() / n,
            );
            let sxy: f64 = pts.iter().map(|(t, s)| (t - mt) * (s - ms)).sum();
            let sxx: f64 = pts.iter().map(|(t, _)| (t - mt).powi(2)).sum();
            let a = ln_a.exp();
            let scatter = pts
                .iter()
                .map(|(lt, ls)| (ls + 0.5 * lt - ln_a).powi(2))
                .sum::<f64>()
                / (n - 1.0).max(1.0);
            let slope = if sxx > 0.0 { sxy / sxx } else { f64::NAN };
            let slope_stderr = sd_ln_sigma / sxx.sqrt();
            Fit {
                target: target.into(),
                statistic: statistic.into(),
                a,
                ln_a_stderr: (scatter / n).sqrt(),
                slope,
                slope_stderr,
                slope_consistent: (slope + 0.5).abs() <= 3.0 * slope_stderr,
                seconds_to_target: (a / SIGMA_TARGET).powi(2),
            }
        })
        .collect()
}

/// The log-log plot of sigma against core seconds, with the fits, for
/// each target's first headline statistic (the table has them all).
pub fn figure(measurements: &[Measurement], fits: &[Fit]) -> FigureData {
    let mut series = Vec::new();
    let (mut t_lo, mut t_hi, mut s_lo, mut s_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    let mut shown: Vec<&Fit> = Vec::new();
    for f in fits {
        if !shown.iter().any(|s| s.target == f.target) {
            shown.push(f);
        }
    }
    for (c, f) in shown.into_iter().enumerate() {
        let pts: Vec<Point> = measurements
            .iter()
            .filter(|m| m.target == f.target && m.statistic == f.statistic)
            .map(|m| Point::exact(m.seconds.log10(), m.sigma.log10()))
            .collect();
        for p in &pts {
            (t_lo, t_hi) = (t_lo.min(p.x), t_hi.max(p.x));
            (s_lo, s_hi) = (s_lo.min(p.y), s_hi.max(p.y));
        }
        let (x0, x1) = (
            pts.first().map_or(0.0, |p| p.x),
            pts.last().map_or(0.0, |p| p.x),
        );
        let line = |x: f64| Point::exact(x, f.a.log10() - 0.5 * x);
        let name = format!("{}:{}", f.target, f.statistic);
        let mark = [Mark::Circle, Mark::Cross, Mark::Square][(c / output::COLOURS) % 3];
        series.push(Series::new(name.clone(), Some(name.clone()), c, mark, pts).case(0.0));
        let fit = vec![line(x0), line(x1)];
        series.push(Series::new(format!("{name}:fit"), None, c, Mark::Solid, fit).case(0.0));
    }
    let pad = |lo: f64, hi: f64| (lo - 0.1 * (hi - lo).max(0.5), hi + 0.1 * (hi - lo).max(0.5));
    FigureData {
        target: "bench_accuracy".into(),
        panels: vec![Panel {
            id: "a".into(),
            title: "First headline statistic of each target; lines: sigma = A t^(-1/2)".into(),
            x_label: "log10 core seconds".into(),
            y_label: "log10 standard error".into(),
            x_log: false,
            y_log: false,
            x_range: pad(t_lo, t_hi),
            y_range: pad(s_lo, s_hi),
            series,
            notes: vec![],
            legend: Legend::Right,
            equal_aspect: false,
        }],
    }
}

/// The fits as a Markdown table (for the report).
pub fn markdown(fits: &[Fit], doublings: u32, replicas: u64) -> String {
    let mut s = format!(
        "Quick profile with its `sample_*` lengths times 1 to {}, {replicas} replicas, one \
         thread (`repro bench accuracy`). A is fitted with the slope fixed at -1/2; its \
         error is from the scatter about the fit, and the cost's relative error is twice \
         that. The free slope's error is from the noise of a measured sigma, \
         1/sqrt(2 (replicas - 1)) in ln sigma; a slope more than 3 errors from -1/2 is \
         flagged: there A does not predict the cost of a smaller error.\n\n\
         | target | statistic | free slope | consistent with -1/2 | A (core s^1/2) | core s to sigma = {SIGMA_TARGET} |\n\
         |---|---|---|---|---|---|\n",
        1u64 << doublings
    );
    for f in fits {
        s.push_str(&format!(
            "| {} | `{}` | {:.2} ± {:.2} | {} | {:.4} ± {:.4} | {:.0} ± {:.0} |\n",
            f.target,
            f.statistic,
            f.slope,
            f.slope_stderr,
            if f.slope_consistent { "yes" } else { "**no**" },
            f.a,
            f.a * f.ln_a_stderr,
            f.seconds_to_target,
            2.0 * f.ln_a_stderr * f.seconds_to_target
        ));
    }
    s
}

/// Writes `figures/bench_accuracy.{png,svg,csv,md}` below `dir`.
pub fn write(
    dir: &Path,
    measurements: &[Measurement],
    fits: &[Fit],
    doublings: u32,
    replicas: u64,
) -> Result<()> {
    std::fs::create_dir_all(dir)?;
    let fig = figure(measurements, fits);
    crate::render::png(&fig, &dir.join("bench_accuracy.png"))?;
    output::write_atomic(
        &dir.join("bench_accuracy.svg"),
        crate::render::svg(&fig)?.as_bytes(),
    )?;
    let mut w = csv::Writer::from_writer(Vec::new());
    for m in measurements {
        w.serialize(m)?;
    }
    output::write_atomic(&dir.join("bench_accuracy.csv"), &w.into_inner()?)?;
    output::write_atomic(
        &dir.join("bench_accuracy.md"),
        markdown(fits, doublings, replicas).as_bytes(),
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_only_the_sampling_keys_of_the_profile() {
        let text = "quality:\n  quick:\n    replicas: 4\n    sample_collisions: 10\n    \
                    sample_x: 3\n  paper:\n    sample_collisions: 7\n";
        let out = scale_sampling(text, Path::new("s.yaml"), Quality::Quick, 4, 8).unwrap();
        let v: Value = serde_yaml_ng::from_str(&out).unwrap();
        assert_eq!(
            v["quality"]["quick"]["sample_collisions"].as_u64(),
            Some(40)
        );
        assert_eq!(v["quality"]["quick"]["sample_x"].as_u64(), Some(12));
        assert_eq!(v["quality"]["quick"]["replicas"].as_u64(), Some(8));
        assert_eq!(v["quality"]["paper"]["sample_collisions"].as_u64(), Some(7));
        let bare = "quality:\n  quick:\n    replicas: 4\n";
        assert!(scale_sampling(bare, Path::new("s.yaml"), Quality::Quick, 2, 8).is_err());
    }

    #[test]
    fn fit_recovers_a_and_the_slope() {
        let m: Vec<Measurement> = [1.0, 2.0, 4.0, 8.0]
            .iter()
            .map(|&t: &f64| Measurement {
                target: "t".into(),
                statistic: "g".into(),
                factor: t as u64,
                seconds: t,
                sigma: 0.01 / t.sqrt(),
            })
            .collect();
        let f = &fit(&m, 8)[0];
        assert!((f.a - 0.01).abs() < 1e-12 && (f.slope + 0.5).abs() < 1e-12);
        assert!((f.seconds_to_target - 100.0).abs() < 1e-6);
    }
}
