//! Fig. 4's statistics: model 2's gamma at every (size, case, q_avg),
//! model 3's limits and curve values beside it, the closure, and the Monte
//! Carlo check of model 3; then those of the sampling phases and the
//! heating study.

use super::Replica;
use super::figure::figure;
use super::heating_study::{heating_study, study_panel};
use super::phase::{Phase, phase_statistics};
use super::scene::Scene;
use super::{q_tag, ratio_tag};
use crate::models::random_collision::MEAN_COS2_IMPACT;
use crate::models::stochastic::StochasticModel;
use crate::output::{FigureData, Statistic};
use crate::stats::{Estimate, RatioOfReplicaMeans};

/// Every statistic of the replicas, and the figure they draw.
pub(super) fn finish(scene: &Scene, replicas: &[Replica]) -> (Vec<Statistic>, FigureData) {
    let ratios = &scene.physics.energy_ratios;
    let qs = &scene.model2.q_avg;
    let energies = |size: usize, case: usize, point: usize, phase: Phase| {
        let at = (size * ratios.len() + case) * qs.len() + point;
        replicas.iter().map(move |r| phase.of(&r.model2[at]))
    };
    let gamma_in = |size: usize, case: usize, point: usize, phase: Phase| {
        RatioOfReplicaMeans::gamma(energies(size, case, point, phase))
    };
    let gamma2 =
        |size: usize, case: usize, point: usize| gamma_in(size, case, point, Phase::AfterHeating);

    let mut stats = limit_statistics(scene);
    for (c, &r) in ratios.iter().enumerate() {
        stats.extend(model2_statistics(scene, c, r, &gamma2));
        stats.extend(model3_beside_model2(scene, c, r, &gamma2));
        stats.extend(monte_carlo_statistics(scene, replicas, c, r));
    }
    stats.extend(phase_statistics(scene, &|size, case, point, phase| {
        energies(size, case, point, phase).collect()
    }));
    let study = heating_study(scene, replicas);
    stats.extend(study.iter().flat_map(|s| s.statistics(scene)));

    let mut figure = figure(scene, &gamma2);
    figure
        .panels
        .extend(study.as_ref().map(|s| study_panel(scene, s)));
    (stats, figure)
}

/// Model 3's limit of gamma as q_avg grows, for each heating case: with the
/// partner from the other 2N - 1 (the figures' model) and by Eq. 1 as
/// printed (p = 1/2), each beside the caption's asymptote (those of the
/// paper's stochastic model) where it gives one.
fn limit_statistics(scene: &Scene) -> Vec<Statistic> {
    let paper_limits = [(1.0, 0.926), (5.0, 0.798), (25.0, 0.755)];
    let with_paper = |s: Statistic, r: f64| match paper_limits.iter().find(|(pr, _)| *pr == r) {
        Some(&(_, p)) => s.paper(p),
        None => s,
    };
    let mut stats = Vec::new();
    for &r in &scene.physics.energy_ratios {
        let mixture = scene.physics.mixture(r);
        let m3 = scene.model3(r, scene.model2.n_total);
        stats.push(with_paper(
            Statistic::new(
                format!("model3.gamma_inf.{}", ratio_tag(r)),
                Estimate::exact(m3.gamma_limit(mixture.energy)),
            ),
            r,
        ));
        let eq1 = StochasticModel::paper_eq1(&mixture);
        stats.push(with_paper(
            Statistic::new(
                format!("model3_eq1.gamma_inf.{}", ratio_tag(r)),
                Estimate::exact(eq1.gamma_limit(mixture.energy)),
            )
            .headline(),
            r,
        ));
    }
    stats
}

/// Model 2's gamma after heating for heating case `c` (E_b/E_a = `r`) at
/// every system size and q_avg; those at q_avg = 10 and 100 are headlines.
fn model2_statistics(
    scene: &Scene,
    c: usize,
    r: f64,
    gamma2: &dyn Fn(usize, usize, usize) -> Estimate,
) -> Vec<Statistic> {
    let mut stats = Vec::new();
    for (size, &n) in scene.sizes().iter().enumerate() {
        for (k, &q) in scene.model2.q_avg.iter().enumerate() {
            let mut s = Statistic::new(
                format!("model2.n{n}.{}.{}", ratio_tag(r), q_tag(q)),
                gamma2(size, c, k),
            );
            if q == 10.0 || q == 100.0 {
                s = s.headline();
            }
            stats.push(s);
        }
    }
    stats
}

/// Model 3 beside model 2 at every q_avg of heating case `c` (E_b/E_a =
/// `r`): model 3's gamma with the partner drawn from the other 2N - 1 of
/// 2N = n_total (the symbols' system), the closure's, and model 2 minus
/// model 3, which carries model 2's error alone, model 3 being exact.
fn model3_beside_model2(
    scene: &Scene,
    c: usize,
    r: f64,
    gamma2: &dyn Fn(usize, usize, usize) -> Estimate,
) -> Vec<Statistic> {
    let e0 = scene.physics.mixture(r).energy;
    let m3 = scene.model3(r, scene.model2.n_total);
    let mut stats = Vec::new();
    for (k, &q) in scene.model2.q_avg.iter().enumerate() {
        let at = format!("{}.{}", ratio_tag(r), q_tag(q));
        let exact = m3.gamma(q, e0);
        stats.push(Statistic::new(
            format!("model3.gamma.{at}"),
            Estimate::exact(exact),
        ));
        stats.push(Statistic::new(
            format!("closure.gamma.{at}"),
            Estimate::exact(scene.closure(r).gamma(MEAN_COS2_IMPACT * q, e0)),
        ));
        stats.push(Statistic::new(
            format!("model2_minus_model3.{at}"),
            gamma2(0, c, k).minus(Estimate::exact(exact)),
        ));
    }
    stats
}

/// The Monte Carlo check of model 3 for heating case `c` (E_b/E_a = `r`):
/// its gamma over the replicas at each of its q_avg.
fn monte_carlo_statistics(scene: &Scene, replicas: &[Replica], c: usize, r: f64) -> Vec<Statistic> {
    let mc_qs = &scene.model3.monte_carlo_q_avg;
    mc_qs
        .iter()
        .enumerate()
        .map(|(k, &q)| {
            let at = c * mc_qs.len() + k;
            Statistic::new(
                format!("model3_monte_carlo.gamma.{}.{}", ratio_tag(r), q_tag(q)),
                RatioOfReplicaMeans::gamma(replicas.iter().map(|rep| rep.monte_carlo[at])),
            )
        })
        .collect()
}
