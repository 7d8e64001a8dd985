//! The heating study: model 2 at one q_avg with several H, the number of
//! particles heated a step, its statistics and its panel (c).

use super::Replica;
use super::figure::{CURVES, SYMBOLS};
use super::phase::Phase;
use super::scene::Scene;
use super::{q_tag, ratio_tag};
use crate::models::recursion;
use crate::output::{Legend, Mark, Note, Panel, Point, Series, Statistic};
use crate::stats::{Estimate, RatioOfReplicaMeans};

/// The heating study's gamma, after heating as the symbols, by case and H.
pub(super) struct StudyGammas {
    q_avg: f64,
    heatings: Vec<u64>,
    /// `gamma[case][k]` for `H = heatings[k]`.
    gamma: Vec<Vec<Estimate>>,
}

pub(super) fn heating_study(scene: &Scene, replicas: &[Replica]) -> Option<StudyGammas> {
    let study = scene.model2.heating_study.as_ref()?;
    let hs = &study.heatings_per_step;
    let gamma = (0..scene.physics.energy_ratios.len())
        .map(|c| {
            (0..hs.len())
                .map(|k| {
                    let at = c * hs.len() + k;
                    RatioOfReplicaMeans::gamma(
                        replicas
                            .iter()
                            .map(|rep| Phase::AfterHeating.of(&rep.heatings[at])),
                    )
                })
                .collect()
        })
        .collect();
    Some(StudyGammas {
        q_avg: study.q_avg,
        heatings: hs.clone(),
        gamma,
    })
}

impl StudyGammas {
    /// `model2_heatings.h_<H>.ratio_<r>.q_<q>` and, for every pair `H1 <
    /// H2` of the list, `model2_heatings_diff.h_<H1>_minus_h_<H2>.ratio_<r>`.
    /// The runs of two H have their own seed paths, so the difference's
    /// error is the two errors in quadrature.
    pub(super) fn statistics(&self, scene: &Scene) -> Vec<Statistic> {
        let mut stats = Vec::new();
        for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
            let g = &self.gamma[c];
            for (k, &h) in self.heatings.iter().enumerate() {
                stats.push(Statistic::new(
                    format!(
                        "model2_heatings.h_{h}.{}.{}",
                        ratio_tag(r),
                        q_tag(self.q_avg)
                    ),
                    g[k],
                ));
            }
            for i in 0..self.heatings.len() {
                for j in i + 1..self.heatings.len() {
                    let (h1, h2) = (self.heatings[i], self.heatings[j]);
                    stats.push(Statistic::new(
                        format!("model2_heatings_diff.h_{h1}_minus_h_{h2}.{}", ratio_tag(r)),
                        g[i].minus(g[j]),
                    ));
                }
            }
        }
        stats
    }
}

/// Panel (c): the heating study, gamma against H at the study's q_avg and
/// 2N = n_total, with the one-step recursion of the same phase at whole H
/// (thin) and model 3, which does not depend on H (flat lines). A linear
/// H axis from 0: H is a small whole number.
pub(super) fn study_panel(scene: &Scene, study: &StudyGammas) -> Panel {
    let n = scene.model2.n_total;
    let q = study.q_avg;
    let (h_min, h_max) = (study.heatings[0], study.heatings[study.heatings.len() - 1]);
    let x_range = (0.0, h_max as f64 + 1.0);
    let whole_h: Vec<f64> = (h_min..=h_max).map(|h| h as f64).collect();
    let mut series = Vec::new();
    let (mut y_lo, mut y_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (c, &r) in scene.physics.energy_ratios.iter().enumerate() {
        let mixture = scene.physics.mixture(r);
        let pts: Vec<Point> = study
            .heatings
            .iter()
            .zip(&study.gamma[c])
            .map(|(&h, &g)| Point::new(h as f64, g))
            .collect();
        let recursion_points = Point::curve(&whole_h, |h| {
            recursion::gamma_after_heating(&mixture, n, h as u64, q)
        });
        let m3 = scene.model3(r, n).gamma(q, mixture.energy);
        for p in pts.iter().chain(&recursion_points) {
            y_lo = y_lo.min(p.y - p.y_err).min(m3);
            y_hi = y_hi.max(p.y + p.y_err).max(m3);
        }
        // Unjoined symbols: the thin lines are the recursion.
        series
            .push(Series::new("model2_heatings", None, c, SYMBOLS[c % SYMBOLS.len()], pts).case(r));
        series
            .push(Series::new("recursion_heatings", None, c, Mark::Thin, recursion_points).case(r));
        let flat = Point::curve(&[x_range.0, x_range.1], |_| m3);
        series.push(Series::new("model3", None, c, CURVES[c % CURVES.len()], flat).case(r));
    }
    // Headroom above the data for the notes, as panels (a) and (b) have.
    let span = y_hi - y_lo;
    let y_range = (y_lo - 0.05 * span, y_hi + 0.35 * span);
    let line = 0.06 * (y_range.1 - y_range.0);
    let notes = [
        "symbols: model 2, sampled after heating".to_string(),
        "thin: one-step recursion".to_string(),
        format!("flat: model 3 at q_avg = {q}, which has no H"),
    ]
    .into_iter()
    .enumerate()
    .map(|(k, text)| Note {
        x: x_range.0 + 0.03 * x_range.1,
        y: y_range.1 - line * (0.6 + k as f64),
        text,
        color: 5,
    })
    .collect();
    Panel {
        id: "c".into(),
        title: format!("(c) 2N = {n}, q_avg = {q}: H heated a step"),
        x_label: "H, particles heated a step".into(),
        y_label: "γ = T_a / T_b".into(),
        x_log: false,
        y_log: false,
        x_range,
        y_range,
        series,
        notes,
        legend: Legend::LowerRight,
        equal_aspect: false,
    }
}
