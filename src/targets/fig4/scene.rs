//! Fig. 4's scene: the physics, model 2's system sizes and q_avg, model 3's
//! partner rule and Monte Carlo points, the optional heating study and the
//! run lengths of each quality, with the models they make.

use crate::models::random_collision::{PairSelection, RandomCollisionModel};
use crate::models::stochastic::{PartnerRule, StochasticModel};
use crate::scene::{
    ByQuality, FieldError, Physics, Validate, check,
    keys::{fig4 as keys, quality},
};
use crate::target::scene_file;
use serde::Deserialize;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    pub(super) target: String,
    pub(super) seed: u64,
    pub(super) physics: Physics,
    pub(super) model2: Model2,
    pub(super) model3: Model3,
    pub(super) quality: ByQuality<Fig4RunLengths>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
enum Selection {
    Uniform,
    RelativeSpeed,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Model2 {
    pub(super) n_total: u64,
    pub(super) n_total_large: u64,
    pub(super) heatings_per_step: u64,
    pair_selection: Selection,
    pub(super) q_avg: Vec<f64>,
    #[serde(default)]
    pub(super) heating_study: Option<HeatingStudy>,
}

/// Model 2 at one `q_avg` and 2N = `model2.n_total` with several numbers
/// `H` of particles heated a step. The paper does not give H; at a fixed
/// `q_avg = 2C/H` a larger H heats more particles at once, between the
/// same number of collisions per particle, so the symbols' after-heating
/// sample weighs more freshly heated particles.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct HeatingStudy {
    pub(super) q_avg: f64,
    pub(super) heatings_per_step: Vec<u64>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
enum Partner {
    OtherParticles,
    Half,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Model3 {
    partner: Partner,
    pub(super) curve_points: u64,
    pub(super) monte_carlo_q_avg: Vec<f64>,
}

/// Run lengths of one quality.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Fig4RunLengths {
    pub(super) replicas: u64,
    /// Warm-up, in heatings per particle (the relaxation time is about one).
    pub(super) warmup_heatings: f64,
    /// Sampled heating events in all, whatever 2N: the variance of gamma
    /// falls as 1/(N x heatings per particle), so a fixed total gives both
    /// system sizes about the same error for the same collision count.
    pub(super) sample_heating_events: f64,
    /// Floor on sampled collisions per replica: cheap low-q_avg points get
    /// more heating events, since there gamma fluctuates most per event.
    pub(super) sample_collisions: f64,
    pub(super) monte_carlo_sweeps: u64,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        let m2 = &self.model2;
        keys::N_TOTAL.check(m2.n_total)?;
        keys::N_TOTAL_LARGE.check(m2.n_total_large)?;
        keys::HEATINGS_PER_STEP.check(m2.heatings_per_step)?;
        keys::Q_AVG.require("model2.q_avg", "[]", !m2.q_avg.is_empty())?;
        for (k, &q) in m2.q_avg.iter().enumerate() {
            let field = format!("model2.q_avg[{k}]");
            keys::Q_AVG.check_at(&field, q)?;
            let c = q * m2.heatings_per_step as f64 / 2.0;
            check(
                &field,
                q,
                c.fract() == 0.0,
                "values with q_avg * heatings_per_step / 2 whole (C = q_avg H / 2 collisions a step)",
            )?;
        }
        if let Some(study) = &m2.heating_study {
            study.validate(m2.n_total)?;
        }
        keys::CURVE_POINTS.check(self.model3.curve_points)?;
        for (k, &q) in self.model3.monte_carlo_q_avg.iter().enumerate() {
            keys::MONTE_CARLO_Q_AVG.check_at(&format!("model3.monte_carlo_q_avg[{k}]"), q)?;
        }
        self.quality.validate(|at, s| {
            quality::REPLICAS.check_at(&format!("{at}.replicas"), s.replicas)?;
            quality::WARMUP.check_at(&format!("{at}.warmup_heatings"), s.warmup_heatings)?;
            quality::SAMPLE.check_at(
                &format!("{at}.sample_heating_events"),
                s.sample_heating_events,
            )?;
            quality::SAMPLE_COLLISIONS
                .check_at(&format!("{at}.sample_collisions"), s.sample_collisions)?;
            quality::MONTE_CARLO_SWEEPS
                .check_at(&format!("{at}.monte_carlo_sweeps"), s.monte_carlo_sweeps)
        })
    }
}

impl HeatingStudy {
    pub(super) fn validate(&self, n_total: u64) -> Result<(), FieldError> {
        let at = "model2.heating_study";
        let hs = &self.heatings_per_step;
        check(
            &format!("{at}.heatings_per_step"),
            "[]",
            !hs.is_empty(),
            "a non-empty, strictly increasing list of whole numbers in [1, model2.n_total]",
        )?;
        for (k, &h) in hs.iter().enumerate() {
            check(
                &format!("{at}.heatings_per_step[{k}]"),
                h,
                (1..=n_total).contains(&h) && (k == 0 || hs[k - 1] < h),
                &format!("whole numbers in [1, {n_total}] (model2.n_total), strictly increasing"),
            )?;
        }
        let q = self.q_avg;
        keys::STUDY_Q_AVG.check(q)?;
        for &h in hs {
            check(
                &format!("{at}.q_avg"),
                q,
                (q * h as f64 / 2.0).fract() == 0.0,
                &format!(
                    "values with q_avg * H / 2 whole for every H of {at}.heatings_per_step \
                     (C = q_avg H / 2 collisions a step; H = {h} gives {})",
                    q * h as f64 / 2.0
                ),
            )?;
        }
        Ok(())
    }
}

scene_file!(Scene);

impl Scene {
    /// Model 2 with the scene's `H` (`model2.heatings_per_step`).
    pub(super) fn model2(&self, ratio: f64, n_total: u64, q: f64) -> RandomCollisionModel {
        self.model2_heated(ratio, n_total, q, self.model2.heatings_per_step)
    }

    /// Model 2 with `h` particles heated a step; `C = q h / 2` is whole
    /// (validated).
    pub(super) fn model2_heated(
        &self,
        ratio: f64,
        n_total: u64,
        q: f64,
        h: u64,
    ) -> RandomCollisionModel {
        RandomCollisionModel {
            mixture: self.physics.mixture(ratio),
            n_per_species: (n_total / 2) as usize,
            collisions_per_step: (q * h as f64 / 2.0) as u64,
            heatings_per_step: h,
            selection: match self.model2.pair_selection {
                Selection::Uniform => PairSelection::Uniform,
                Selection::RelativeSpeed => PairSelection::RelativeSpeed,
            },
        }
    }

    pub(super) fn sizes(&self) -> [u64; 2] {
        [self.model2.n_total, self.model2.n_total_large]
    }

    pub(super) fn partner(&self, n_total: u64) -> PartnerRule {
        match self.model3.partner {
            Partner::OtherParticles => PartnerRule::OtherParticles {
                n_per_species: (n_total / 2) as usize,
            },
            Partner::Half => PartnerRule::Half,
        }
    }

    pub(super) fn model3(&self, ratio: f64, n_total: u64) -> StochasticModel {
        StochasticModel::new(&self.physics.mixture(ratio), self.partner(n_total))
    }

    /// The large-N closure of model 2: model 3 with p = 1/2 at q_eff = (2/3) q_avg.
    pub(super) fn closure(&self, ratio: f64) -> StochasticModel {
        StochasticModel::new(&self.physics.mixture(ratio), PartnerRule::Half)
    }

    /// The heating study's `H` values (none without a study).
    pub(super) fn study_heatings(&self) -> &[u64] {
        self.model2
            .heating_study
            .as_ref()
            .map_or(&[], |s| &s.heatings_per_step)
    }
}
