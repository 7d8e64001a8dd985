//! The `validation` target: the engines held to exact results and to kinetic
//! theory (CONVENTIONS.md, "Independent checks"), every estimate with a
//! standard error from independent replicas, so that the tests assert on
//! this summary (`tests/it/edmd_physics.rs`) and the report can show it.
//!
//! Six parts; a replica index stands for one job of each (several for
//! parts 5 and 6, pooled into one replica value):
//!
//! 1. **Equilibrium.** Elastic discs (`eta = 1`) between flux-weighted
//!    walls that heat both species alike (`E_a = E_b = E`, wall temperature
//!    `T = 2E`) are in equilibrium: `gamma(z) = 1` and `n_a(z)/n_b(z) = 1`
//!    in every bin, and the velocity components are Gaussian with variance
//!    `T/m_s`. Started at the wall temperature.
//! 2. **Energy balance.** At the paper's point, once the total energy has
//!    settled, the walls put in what the collisions dissipate:
//!    `(P_wall - P_loss)/P_loss = 0`, for each wall form.
//! 3. **Collision frequency.** Elastic discs in a periodic box collide at
//!    the Enskog rate with Henderson's contact value, each replica against
//!    its own species temperatures.
//! 4. **Haff's law.** One species (both species of one mass) cooling in a
//!    periodic box: `T^(-1/2)` grows linearly with slope `zeta0/(2 sqrt T0)`.
//! 5. **Homogeneous cooling state of the mixture.** In a periodic box below
//!    the size at which the shear mode grows, `gamma` settles at the root of
//!    `zeta_a = zeta_b` (Garzó-Dufty, Maxwellian approximation, computed by
//!    `models::kinetic_theory`). The box is the Haff box and `eta = 0.98`:
//!    a cooling gas shears once the box is wider than
//!    `2 pi / k_c`, `k_c = n d sqrt(pi chi (1 - eta^2))` (shear viscosity
//!    of dilute discs against half the cooling rate), about 55 mean free
//!    paths at `eta = 0.98` and 30 at the paper's 0.93, where the same box
//!    would shear and the flow energy, mostly the heavy discs', would lower
//!    `gamma`.
//! 6. **The same state by DSMC.** Model 2 with pairs weighted by their
//!    relative speed and no heating solves the homogeneous Boltzmann
//!    equation of the mixture (equal sizes: the Enskog factor cancels from
//!    `gamma`). At `cooling.eta` it is part 5's oracle, free of the
//!    Maxwellian approximation; at the paper's 0.93 it measures that
//!    approximation's error (about +1% in `gamma`, against +0.2% at 0.98).
//!
//! The periodic runs start with the total momentum of each species set to
//! zero (collisions conserve it, so its kinetic energy would never cool and
//! would end up a growing share of a cooling gas, mostly the heavy
//! species'), then each species' velocities are scaled to the mean energy
//! `T0` exactly. The total momentum stays zero, which constrains a finite
//! system: with velocities otherwise independent, species `s` keeps
//! `T_s (1 - m_s T_s / sum_i m_i T_i)`, raising `gamma` by about 0.14% in
//! the 1000-disc cooling box (within the tests' allowance).

use crate::models::Mixture;
use crate::models::edmd::engine::Stop;
use crate::models::edmd::observers::{
    CollisionCount, EnergyLedger, SnapshotProfile, SpeciesEnergy, VelocityHistogram,
    VelocityMoments,
};
use crate::models::edmd::{Boundary, Config, Edmd, WallKind, init};
use crate::models::kinetic_theory::{self as theory, Mixture2d};
use crate::models::random_collision::{PairSelection, RandomCollisionModel};
use crate::output::{FigureData, Legend, Mark, Note, Panel, Point, Series, Statistic};
use crate::scene::event_driven::{NOMINAL_COLLISIONS_PER_SECOND, System, warmed_up};
use crate::scene::{
    ByQuality, FieldError, Physics, Quality, Validate, check,
    keys::{common, quality, validation as keys},
};
use crate::seeds;
use crate::stats::tolerance::normal_score;
use crate::stats::{Estimate, MeanOfReplicas, RatioOfReplicaMeans};
use crate::target::{Figure, scene_file};
use anyhow::{Result, bail};
use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal};

/// The `validation` target.
pub(crate) struct Validation;

/// A model-2 collision with relative-speed pairs (its rejection loop
/// included, in a cooling gas) costs about this fraction of an
/// event-driven one (for the work count of `repro list` and progress only).
const DSMC_WORK_PER_COLLISION: f64 = 0.3;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Scene {
    target: String,
    seed: u64,
    /// The paper's point: restitution and masses of the energy balance, the
    /// cooling state and the DSMC; one heating case for the energy balance.
    physics: Physics,
    equilibrium: EquilibriumPart,
    energy_balance: BalancePart,
    collision_frequency: FrequencyPart,
    haff: HaffPart,
    cooling: CoolingPart,
    dsmc: DsmcPart,
    quality: ByQuality<Lengths>,
}

/// Part 1: the box, the heating energy `E` of both species and the sampling.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct EquilibriumPart {
    system: System,
    /// `E_a = E_b`; the wall temperature is `2E`.
    energy: f64,
    /// z-bins of the profiles.
    bins: usize,
    /// Time between snapshots.
    sample_interval: f64,
    /// Bins of the velocity histogram over `[-range, range]` (even).
    velocity_bins: usize,
    /// Half-width of the velocity histogram, in units of `sqrt(T/m)`.
    velocity_range: f64,
}

/// Part 2: the box and the wall forms, at `physics`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BalancePart {
    system: System,
    walls: Vec<WallKind>,
}

/// A square periodic box.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct PeriodicBox {
    /// Discs in all, half of each species.
    discs: usize,
    area_fraction: f64,
    /// Minimum cell width of the engine.
    cell_size: f64,
}

impl PeriodicBox {
    fn side(&self) -> f64 {
        (self.discs as f64 * std::f64::consts::FRAC_PI_4 / self.area_fraction).sqrt()
    }

    fn config(&self, mass: [f64; 2], eta: f64) -> Config {
        let l = self.side();
        Config {
            lx: l,
            lz: l,
            diameter: 1.0,
            n: [self.discs / 2, self.discs - self.discs / 2],
            mass,
            eta: [[eta; 2]; 2],
            boundary: Boundary::Periodic,
            tc: None,
            cell_size: self.cell_size,
        }
    }

    /// The homogeneous mixture of the box for the kinetic theory.
    fn mixture(&self, mass: [f64; 2], eta: f64) -> Mixture2d {
        let cfg = self.config(mass, eta);
        let area = cfg.lx * cfg.lz;
        Mixture2d {
            density: [cfg.n[0] as f64 / area, cfg.n[1] as f64 / area],
            mass,
            diameter: 1.0,
            chi: theory::henderson_chi(self.area_fraction),
            eta,
        }
    }

    /// The side in Enskog mean free paths.
    fn mean_free_paths(&self) -> f64 {
        let n = self.discs as f64 / self.side().powi(2);
        self.side() / theory::mean_free_path(n, 1.0, theory::henderson_chi(self.area_fraction))
    }

    fn validate(&self, at: &str) -> Result<(), FieldError> {
        keys::BOX_DISCS.check_at(&format!("{at}.discs"), self.discs)?;
        keys::BOX_AREA_FRACTION.check_at(&format!("{at}.area_fraction"), self.area_fraction)?;
        keys::BOX_CELL_SIZE.check_at(&format!("{at}.cell_size"), self.cell_size)?;
        check(
            &format!("{at}.discs"),
            self.discs,
            self.side() >= 4.0,
            "values giving a box side of at least 4 diameters",
        )
    }
}

/// Part 3: elastic discs at the mean energy `temperature`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FrequencyPart {
    #[serde(rename = "box")]
    periodic: PeriodicBox,
    temperature: f64,
    /// Time between the snapshots of the species temperatures.
    sample_interval: f64,
}

/// Part 4: one mass, restitution `eta`, from `T0 = 1`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HaffPart {
    #[serde(rename = "box")]
    periodic: PeriodicBox,
    eta: f64,
    /// The mass of every disc.
    mass: f64,
    /// The fit window `[start, end]` in units of `zeta0 t`; the run ends
    /// at `end`.
    fit: [f64; 2],
    /// Snapshots of the temperature over `[0, end]`.
    samples: usize,
}

/// Part 5: the mixture at `eta` from `T_a = T_b = 1`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CoolingPart {
    #[serde(rename = "box")]
    periodic: PeriodicBox,
    eta: f64,
    /// Snapshots of the species energies per collision per disc.
    snapshots_per_collision: usize,
    /// The window `[start, end]` of the gamma estimate, in collisions per
    /// disc; the run ends at `end`.
    window: [usize; 2],
}

/// Part 6: model 2, relative-speed pairs, no heating, at each `eta`; the
/// one equal to `cooling.eta` is the event-driven run's oracle.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DsmcPart {
    eta: Vec<f64>,
    n_per_species: usize,
    /// The window `[start, end]`, in collisions per particle.
    window: [u64; 2],
}

/// Run lengths of a quality. The cooling parts are fixed by their windows;
/// the steady-state parts sample for as long as the quality asks.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Lengths {
    replicas: u64,
    /// Warm-up of parts 1 and 3, in collisions per disc (both start at
    /// their steady state's temperature).
    warmup_collisions_per_disc: u64,
    /// Warm-up of part 2 from the heating Gaussians, in collisions per disc:
    /// long enough for the total energy to settle, else the window sees
    /// the walls' input fall short of the loss.
    warmup_balance_collisions_per_disc: u64,
    /// Sampled collisions per disc of part 1.
    sample_equilibrium_collisions_per_disc: u64,
    /// Sampled collisions per disc of part 2, each wall form.
    sample_balance_collisions_per_disc: u64,
    /// Sampled collisions per disc of part 3.
    sample_frequency_collisions_per_disc: u64,
    /// Independent boxes of part 5 per replica index (pooled: one replica
    /// value).
    sample_cooling_runs: u64,
    /// Independent runs of part 6 per replica index and `eta` (pooled).
    sample_dsmc_runs: u64,
}

impl Validate for Scene {
    fn validate(&self) -> Result<(), FieldError> {
        self.physics.validate("physics")?;
        check(
            "physics.energy_ratios",
            format!("{:?}", self.physics.energy_ratios),
            self.physics.energy_ratios.len() == 1,
            "a list of exactly one value (the energy balance's heating case)",
        )?;
        let eq = &self.equilibrium;
        eq.system.validate_at("equilibrium.system", &self.physics)?;
        keys::ENERGY.check(eq.energy)?;
        common::BINS.check_at("equilibrium.bins", eq.bins)?;
        common::SAMPLE_INTERVAL.check_at("equilibrium.sample_interval", eq.sample_interval)?;
        keys::VELOCITY_BINS.check(eq.velocity_bins)?;
        keys::VELOCITY_RANGE.check(eq.velocity_range)?;
        self.energy_balance
            .system
            .validate_at("energy_balance.system", &self.physics)?;
        keys::BALANCE_WALLS.require(
            "energy_balance.walls",
            "[]",
            !self.energy_balance.walls.is_empty(),
        )?;
        let f = &self.collision_frequency;
        f.periodic.validate("collision_frequency.box")?;
        keys::TEMPERATURE.check(f.temperature)?;
        common::SAMPLE_INTERVAL
            .check_at("collision_frequency.sample_interval", f.sample_interval)?;
        let h = &self.haff;
        h.periodic.validate("haff.box")?;
        keys::ETA.check_at("haff.eta", h.eta)?;
        keys::HAFF_MASS.check(h.mass)?;
        check(
            "haff.fit",
            format!("{:?}", h.fit),
            h.fit[0] >= 0.0 && h.fit[0] < h.fit[1] && h.fit[1].is_finite(),
            "[start, end] with 0 <= start < end",
        )?;
        keys::HAFF_SAMPLES.check(h.samples)?;
        let c = &self.cooling;
        c.periodic.validate("cooling.box")?;
        keys::SNAPSHOTS_PER_COLLISION.check(c.snapshots_per_collision)?;
        check(
            "cooling.box.discs",
            c.periodic.discs,
            c.periodic
                .discs
                .is_multiple_of(2 * c.snapshots_per_collision),
            "multiples of 2 snapshots_per_collision (whole pair collisions a snapshot)",
        )?;
        check(
            "cooling.window",
            format!("{:?}", c.window),
            c.window[0] < c.window[1],
            "[start, end] with start < end",
        )?;
        keys::ETA.check_at("cooling.eta", c.eta)?;
        let d = &self.dsmc;
        for (k, &e) in d.eta.iter().enumerate() {
            keys::ETA.check_at(&format!("dsmc.eta[{k}]"), e)?;
        }
        check(
            "dsmc.eta",
            format!("{:?}", d.eta),
            d.eta.contains(&c.eta),
            "values in (0, 1), one of them cooling.eta",
        )?;
        keys::DSMC_N_PER_SPECIES.check(d.n_per_species)?;
        check(
            "dsmc.window",
            format!("{:?}", d.window),
            d.window[0] < d.window[1],
            "[start, end] with start < end",
        )?;
        self.quality.validate(|at, q| {
            quality::REPLICAS.check_at(&format!("{at}.replicas"), q.replicas)?;
            for (name, v) in [
                (
                    "sample_equilibrium_collisions_per_disc",
                    q.sample_equilibrium_collisions_per_disc,
                ),
                (
                    "sample_balance_collisions_per_disc",
                    q.sample_balance_collisions_per_disc,
                ),
                (
                    "sample_frequency_collisions_per_disc",
                    q.sample_frequency_collisions_per_disc,
                ),
                ("sample_cooling_runs", q.sample_cooling_runs),
                ("sample_dsmc_runs", q.sample_dsmc_runs),
            ] {
                quality::SAMPLE.check_at(&format!("{at}.{name}"), v)?;
            }
            Ok(())
        })
    }
}

scene_file!(Scene);

impl Scene {
    fn mass(&self) -> [f64; 2] {
        [self.physics.mass_a, self.physics.mass_b]
    }

    /// The equilibrium system: the paper's masses, `eta = 1`, both species
    /// heated with `E`.
    fn equilibrium_config(&self) -> Config {
        let physics = Physics {
            eta: 1.0,
            energy_a: self.equilibrium.energy,
            energy_ratios: vec![1.0],
            ..self.physics.clone()
        };
        self.equilibrium
            .system
            .config(&physics, WallKind::Maxwell, 1.0)
    }

    /// Haff's `zeta0` at `T0 = 1`.
    fn haff_zeta0(&self) -> f64 {
        let h = &self.haff;
        let n = h.periodic.discs as f64 / h.periodic.side().powi(2);
        theory::haff_zeta0(
            h.eta,
            n,
            1.0,
            theory::henderson_chi(h.periodic.area_fraction),
            1.0,
            h.mass,
        )
    }

    /// The Garzó-Dufty gamma of the cooling box's mixture at `eta`.
    fn garzo_dufty(&self, eta: f64) -> Result<f64> {
        let mix = self.cooling.periodic.mixture(self.mass(), eta);
        theory::hcs_gamma(&mix)
            .ok_or_else(|| anyhow::anyhow!("no root of zeta_a = zeta_b for {mix:?}"))
    }
}

/// Which part a job runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Equilibrium,
    /// Index into `energy_balance.walls`.
    EnergyBalance(usize),
    CollisionFrequency,
    Haff,
    /// Run `k` of the replica's `sample_cooling_runs`.
    Cooling(usize),
    /// Index into `dsmc.eta`, and run `k` of the replica's
    /// `sample_dsmc_runs`.
    Dsmc(usize, usize),
}

/// One run: a part, replica `replica`.
pub struct Job {
    part: Part,
    replica: u64,
}

impl Job {
    /// The seed path: the part's index (and the wall's), then the replica.
    fn path(&self) -> Vec<u64> {
        match self.part {
            Part::Equilibrium => vec![0, self.replica],
            Part::EnergyBalance(w) => vec![1, w as u64, self.replica],
            Part::CollisionFrequency => vec![2, self.replica],
            Part::Haff => vec![3, self.replica],
            Part::Cooling(k) => vec![4, k as u64, self.replica],
            Part::Dsmc(e, k) => vec![5, e as u64, k as u64, self.replica],
        }
    }
}

/// Part 1's sums.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct EquilibriumRun {
    /// Snapshot counts per species and z-bin.
    count: [Vec<f64>; 2],
    /// Snapshot kinetic energies per species and z-bin.
    energy: [Vec<f64>; 2],
    /// `[count, sum v_c^2, sum v_c^4]` per species.
    moments: [[f64; 3]; 2],
    /// The velocity histogram folded about 0: bin `k` counts bins `k` and
    /// `velocity_bins - 1 - k` (k = 0 the outermost), per species.
    folded: [Vec<u64>; 2],
    /// Every component sampled, per species (histogrammed or outside).
    components: [u64; 2],
}

/// Part 2's sums.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct BalanceRun {
    wall_input: f64,
    collision_loss: f64,
    duration: f64,
}

/// Part 3's sums.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FrequencyRun {
    /// Collisions suffered by the discs of each species.
    suffered: [u64; 2],
    duration: f64,
    /// The species' mean energies, averaged over snapshots.
    temperature: [f64; 2],
}

/// Part 4: the temperature at `k zeta0^-1 fit_end / samples`, k = 0..=samples.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct HaffRun {
    temperature: Vec<f64>,
}

/// Part 5: the species' mean energies at `k / snapshots_per_collision`
/// collisions per disc, k = 0..=end * snapshots_per_collision.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CoolingRun {
    energy: Vec<[f64; 2]>,
}

/// Part 6: the species' mean energies averaged over the window's steps.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct DsmcRun {
    mean_energy: [f64; 2],
}

/// What one job returns.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) enum Outcome {
    Equilibrium(EquilibriumRun),
    EnergyBalance(BalanceRun),
    CollisionFrequency(FrequencyRun),
    Haff(HaffRun),
    Cooling(CoolingRun),
    Dsmc(DsmcRun),
}

/// A periodic system of `cfg` at mean energy `t0` per disc for both
/// species, with each species' momentum zero (see the module doc).
fn periodic_start(cfg: &Config, t0: f64, mut rng: seeds::ReplicaRng) -> Result<Edmd> {
    let mut p = init::place(cfg, [t0, t0], &mut rng)?;
    for s in 0..2u8 {
        let m = cfg.mass[s as usize];
        let mut v_sum = [0.0; 2];
        let mut count = 0.0;
        for d in p.discs.iter().filter(|d| d.species == s) {
            v_sum[0] += d.v[0];
            v_sum[1] += d.v[1];
            count += 1.0;
        }
        let mean = [v_sum[0] / count, v_sum[1] / count];
        let mut e = 0.0;
        for d in p.discs.iter_mut().filter(|d| d.species == s) {
            d.v = [d.v[0] - mean[0], d.v[1] - mean[1]];
            e += 0.5 * m * d.speed2();
        }
        let scale = (t0 * count / e).sqrt();
        for d in p.discs.iter_mut().filter(|d| d.species == s) {
            d.v = [d.v[0] * scale, d.v[1] * scale];
        }
    }
    Ok(Edmd::new(cfg.clone(), p.discs, rng))
}

/// The species' mean kinetic energies now.
fn species_energies(sim: &Edmd) -> [f64; 2] {
    let mut e = [0.0; 2];
    let mut n = [0.0; 2];
    for (i, d) in sim.discs().iter().enumerate() {
        e[d.species as usize] += sim.kinetic(i);
        n[d.species as usize] += 1.0;
    }
    [e[0] / n[0], e[1] / n[1]]
}

/// Pair collisions of `n` discs for `per_disc` collisions per disc.
fn pair_collisions(per_disc: u64, n: usize) -> u64 {
    (per_disc * n as u64).div_ceil(2)
}

fn run_equilibrium(scene: &Scene, q: &Lengths, path: &[u64]) -> Result<EquilibriumRun> {
    let eq = &scene.equilibrium;
    let cfg = scene.equilibrium_config();
    let t_wall = 2.0 * eq.energy;
    let mut rng = seeds::rng(scene.seed, path);
    let start = init::place(&cfg, [t_wall; 2], &mut rng)?;
    let mut sim = Edmd::new(cfg.clone(), start.discs, rng);
    let n = cfg.n_total();
    sim.run(
        Stop::Collisions(pair_collisions(q.warmup_collisions_per_disc, n)),
        &mut (),
    )?;
    let dt = eq.sample_interval;
    let mut obs = (
        SnapshotProfile::new(cfg.lz, eq.bins, dt),
        (
            VelocityHistogram::new(t_wall, eq.velocity_range, eq.velocity_bins, dt),
            VelocityMoments::new(dt),
        ),
    );
    sim.run(
        Stop::Collisions(pair_collisions(q.sample_equilibrium_collisions_per_disc, n)),
        &mut obs,
    )?;
    let (profile, (hist, moments)) = obs;
    let nb = eq.velocity_bins;
    let folded = [0, 1].map(|s| {
        (0..nb / 2)
            .map(|k| hist.counts[s][k] + hist.counts[s][nb - 1 - k])
            .collect()
    });
    let components = [0, 1].map(|s| hist.counts[s].iter().sum::<u64>() + hist.outside[s]);
    Ok(EquilibriumRun {
        count: profile.sums.count,
        energy: profile.sums.energy,
        moments: moments.sums,
        folded,
        components,
    })
}

fn run_balance(scene: &Scene, q: &Lengths, wall: usize, path: &[u64]) -> Result<BalanceRun> {
    let b = &scene.energy_balance;
    let cfg = b.system.config(
        &scene.physics,
        b.walls[wall],
        scene.physics.energy_ratios[0],
    );
    let n = cfg.n_total();
    let warm = pair_collisions(q.warmup_balance_collisions_per_disc, n);
    let mut sim = warmed_up(&cfg, seeds::rng(scene.seed, path), warm)?;
    let t0 = sim.time();
    let mut ledger = EnergyLedger::default();
    sim.run(
        Stop::Collisions(pair_collisions(q.sample_balance_collisions_per_disc, n)),
        &mut ledger,
    )?;
    Ok(BalanceRun {
        wall_input: ledger.wall_input,
        collision_loss: ledger.collision_loss,
        duration: sim.time() - t0,
    })
}

fn run_frequency(scene: &Scene, q: &Lengths, path: &[u64]) -> Result<FrequencyRun> {
    let f = &scene.collision_frequency;
    let cfg = f.periodic.config(scene.mass(), 1.0);
    let n = cfg.n_total();
    let mut sim = periodic_start(&cfg, f.temperature, seeds::rng(scene.seed, path))?;
    sim.run(
        Stop::Collisions(pair_collisions(q.warmup_collisions_per_disc, n)),
        &mut (),
    )?;
    let t0 = sim.time();
    let mut obs = (
        CollisionCount::default(),
        SpeciesEnergy::new(f.sample_interval),
    );
    sim.run(
        Stop::Collisions(pair_collisions(q.sample_frequency_collisions_per_disc, n)),
        &mut obs,
    )?;
    let (count, series) = obs;
    if series.series.is_empty() {
        bail!("collision_frequency: no snapshot in the run (raise its length)");
    }
    let mut temperature = [0.0; 2];
    for (_, e) in &series.series {
        temperature[0] += e[0];
        temperature[1] += e[1];
    }
    let k = series.series.len() as f64;
    Ok(FrequencyRun {
        suffered: [count.suffered_by(0), count.suffered_by(1)],
        duration: sim.time() - t0,
        temperature: [temperature[0] / k, temperature[1] / k],
    })
}

fn run_haff(scene: &Scene, path: &[u64]) -> Result<HaffRun> {
    let h = &scene.haff;
    let cfg = h.periodic.config([h.mass; 2], h.eta);
    let mut sim = periodic_start(&cfg, 1.0, seeds::rng(scene.seed, path))?;
    let dt = h.fit[1] / scene.haff_zeta0() / h.samples as f64;
    let mut series = SpeciesEnergy::new(dt);
    // Half an interval past the last snapshot, so that round-off in the
    // sampling clock cannot drop it.
    sim.run(Stop::Time((h.samples as f64 + 0.5) * dt), &mut series)?;
    if series.series.len() < h.samples {
        bail!(
            "haff: {} snapshots for {} asked",
            series.series.len(),
            h.samples
        );
    }
    let mean =
        |e: [f64; 2]| (cfg.n[0] as f64 * e[0] + cfg.n[1] as f64 * e[1]) / cfg.n_total() as f64;
    let mut temperature = vec![1.0];
    temperature.extend(series.series[..h.samples].iter().map(|(_, e)| mean(*e)));
    Ok(HaffRun { temperature })
}

fn run_cooling(scene: &Scene, path: &[u64]) -> Result<CoolingRun> {
    let c = &scene.cooling;
    let cfg = c.periodic.config(scene.mass(), c.eta);
    let mut sim = periodic_start(&cfg, 1.0, seeds::rng(scene.seed, path))?;
    // Validated: a whole number of pair collisions a snapshot.
    let chunk = (c.periodic.discs / (2 * c.snapshots_per_collision)) as u64;
    let snapshots = c.window[1] * c.snapshots_per_collision;
    let mut energy = Vec::with_capacity(snapshots + 1);
    energy.push(species_energies(&sim));
    for _ in 0..snapshots {
        sim.run(Stop::Collisions(chunk), &mut ())?;
        energy.push(species_energies(&sim));
    }
    Ok(CoolingRun { energy })
}

fn dsmc_model(scene: &Scene, eta: f64) -> RandomCollisionModel {
    let d = &scene.dsmc;
    RandomCollisionModel {
        mixture: Mixture {
            eta,
            mass: scene.mass(),
            // The initial draws: both species at mean energy 1.
            energy: [1.0, 1.0],
        },
        n_per_species: d.n_per_species,
        // One collision per particle a step: 2C/2N = 1.
        collisions_per_step: d.n_per_species as u64,
        // No heating: the homogeneous cooling state. `run` copes with
        // H = 0; `q_avg` and `steps_for` divide by H and are not called.
        heatings_per_step: 0,
        selection: PairSelection::RelativeSpeed,
    }
}

fn run_dsmc(scene: &Scene, case: usize, path: &[u64]) -> DsmcRun {
    let [w0, w1] = scene.dsmc.window;
    let model = dsmc_model(scene, scene.dsmc.eta[case]);
    let out = model.run(w0, w1 - w0, &mut seeds::rng(scene.seed, path));
    DsmcRun {
        mean_energy: out.mean_energy,
    }
}

impl Figure for Validation {
    const ID: &'static str = "validation";
    const DESCRIPTION: &'static str = "the engines against equilibrium, energy balance, Enskog, Haff \
         and the Garzó-Dufty cooling state (event-driven and DSMC)";
    const WORK_PER_SECOND: f64 = NOMINAL_COLLISIONS_PER_SECOND;
    type Scene = Scene;
    type Job = Job;
    type Outcome = Outcome;

    fn jobs(scene: &Scene, quality: Quality, replica: u64) -> Vec<Job> {
        let q = scene.quality.get(quality);
        let mut parts = vec![Part::Equilibrium];
        parts.extend((0..scene.energy_balance.walls.len()).map(Part::EnergyBalance));
        parts.extend([Part::CollisionFrequency, Part::Haff]);
        parts.extend((0..q.sample_cooling_runs as usize).map(Part::Cooling));
        for e in 0..scene.dsmc.eta.len() {
            parts.extend((0..q.sample_dsmc_runs as usize).map(|k| Part::Dsmc(e, k)));
        }
        parts
            .into_iter()
            .map(|part| Job { part, replica })
            .collect()
    }

    /// Collisions (estimated for Haff's run; scaled for the DSMC's cheaper
    /// ones).
    fn work(scene: &Scene, quality: Quality, job: &Job) -> u64 {
        let q = scene.quality.get(quality);
        match job.part {
            Part::Equilibrium => pair_collisions(
                q.warmup_collisions_per_disc + q.sample_equilibrium_collisions_per_disc,
                scene.equilibrium.system.n_total() as usize,
            ),
            Part::EnergyBalance(_) => pair_collisions(
                q.warmup_balance_collisions_per_disc + q.sample_balance_collisions_per_disc,
                scene.energy_balance.system.n_total() as usize,
            ),
            Part::CollisionFrequency => pair_collisions(
                q.warmup_collisions_per_disc + q.sample_frequency_collisions_per_disc,
                scene.collision_frequency.periodic.discs,
            ),
            Part::Haff => {
                // Collisions per disc to zeta0 t = end: (2 omega0/zeta0)
                // ln(1 + end/2), with omega0/zeta0 = 2/(1 - eta^2).
                let h = &scene.haff;
                let per_disc = 4.0 / (1.0 - h.eta * h.eta) * (1.0 + 0.5 * h.fit[1]).ln();
                (0.5 * per_disc * h.periodic.discs as f64).ceil() as u64
            }
            Part::Cooling(_) => {
                pair_collisions(scene.cooling.window[1] as u64, scene.cooling.periodic.discs)
            }
            Part::Dsmc(..) => {
                let collisions = scene.dsmc.window[1] * scene.dsmc.n_per_species as u64;
                (collisions as f64 * DSMC_WORK_PER_COLLISION).ceil() as u64
            }
        }
    }

    fn run(scene: &Scene, quality: Quality, job: &Job) -> Result<Outcome> {
        let q = scene.quality.get(quality);
        let path = job.path();
        Ok(match job.part {
            Part::Equilibrium => Outcome::Equilibrium(run_equilibrium(scene, q, &path)?),
            Part::EnergyBalance(w) => Outcome::EnergyBalance(run_balance(scene, q, w, &path)?),
            Part::CollisionFrequency => {
                Outcome::CollisionFrequency(run_frequency(scene, q, &path)?)
            }
            Part::Haff => Outcome::Haff(run_haff(scene, &path)?),
            Part::Cooling(_) => Outcome::Cooling(run_cooling(scene, &path)?),
            Part::Dsmc(case, _) => Outcome::Dsmc(run_dsmc(scene, case, &path)),
        })
    }

    fn finish(
        scene: &Scene,
        quality: Quality,
        records: &[Vec<Outcome>],
    ) -> Result<(Vec<Statistic>, FigureData)> {
        finish(scene, quality, records)
    }
}

/// The outcomes of every replica, sorted by part, in replica order.
struct ByPart<'a> {
    equilibrium: Vec<&'a EquilibriumRun>,
    /// `[wall][replica]`.
    balance: Vec<Vec<&'a BalanceRun>>,
    frequency: Vec<&'a FrequencyRun>,
    haff: Vec<&'a HaffRun>,
    /// `[replica][run]`.
    cooling: Vec<Vec<&'a CoolingRun>>,
    /// `[case][replica]`: the sum of the replica's runs' mean energies.
    dsmc: Vec<Vec<[f64; 2]>>,
}

impl<'a> ByPart<'a> {
    /// Pairs each replica's outcomes with the jobs that made them (the
    /// record is in [`Figure::jobs`] order) and checks their shapes, so
    /// that a malformed merged record is an error, not a panic.
    fn sort(scene: &Scene, quality: Quality, records: &'a [Vec<Outcome>]) -> Result<Self> {
        let mut by = ByPart {
            equilibrium: Vec::new(),
            balance: vec![Vec::new(); scene.energy_balance.walls.len()],
            frequency: Vec::new(),
            haff: Vec::new(),
            cooling: Vec::new(),
            dsmc: vec![vec![[0.0; 2]; records.len()]; scene.dsmc.eta.len()],
        };
        let eq = &scene.equilibrium;
        let haff_len = scene.haff.samples + 1;
        let cooling_len = scene.cooling.window[1] * scene.cooling.snapshots_per_collision + 1;
        for (r, record) in records.iter().enumerate() {
            let jobs = Validation::jobs(scene, quality, r as u64);
            if jobs.len() != record.len() {
                bail!(
                    "replica {r}: {} outcomes for {} jobs",
                    record.len(),
                    jobs.len()
                );
            }
            let mut cooling = Vec::new();
            for (job, outcome) in jobs.iter().zip(record) {
                let shaped = match (job.part, outcome) {
                    (Part::Equilibrium, Outcome::Equilibrium(x)) => {
                        by.equilibrium.push(x);
                        x.count.iter().chain(&x.energy).all(|v| v.len() == eq.bins)
                            && x.folded.iter().all(|v| v.len() == eq.velocity_bins / 2)
                    }
                    (Part::EnergyBalance(w), Outcome::EnergyBalance(x)) => {
                        by.balance[w].push(x);
                        true
                    }
                    (Part::CollisionFrequency, Outcome::CollisionFrequency(x)) => {
                        by.frequency.push(x);
                        true
                    }
                    (Part::Haff, Outcome::Haff(x)) => {
                        by.haff.push(x);
                        x.temperature.len() == haff_len
                    }
                    (Part::Cooling(_), Outcome::Cooling(x)) => {
                        cooling.push(x);
                        x.energy.len() == cooling_len
                    }
                    (Part::Dsmc(e, _), Outcome::Dsmc(x)) => {
                        let sum = &mut by.dsmc[e][r];
                        sum[0] += x.mean_energy[0];
                        sum[1] += x.mean_energy[1];
                        true
                    }
                    (part, _) => bail!("replica {r}: the outcome of {part:?} is of another part"),
                };
                if !shaped {
                    bail!(
                        "replica {r}: the outcome of {:?} does not fit the scene",
                        job.part
                    );
                }
            }
            by.cooling.push(cooling);
        }
        Ok(by)
    }
}

/// The normal score of `(e.value - reference)/e.stderr`, a Student t with
/// `replicas - 1` degrees of freedom (the error is from the replicas'
/// spread), so that squares of scores sum to a chi-squared.
fn score(e: Estimate, reference: f64, replicas: usize) -> f64 {
    normal_score((e.value - reference) / e.stderr, (replicas - 1) as f64)
}

/// The chi-squared per degree of freedom of normal scores over `dof`
/// degrees of freedom, with the standard deviation `sqrt(2/dof)` it has
/// when the scores are N(0, 1) given as its error: not a replica standard
/// error, but the spread of a correct run about 1, which the golden
/// comparison can use as one.
fn chi2_per_dof(scores: &[f64], dof: usize) -> Estimate {
    let dof = dof as f64;
    Estimate {
        value: scores.iter().map(|z| z * z).sum::<f64>() / dof,
        stderr: (2.0 / dof).sqrt(),
    }
}

/// `e / reference`, its error scaled alike.
fn relative(e: Estimate, reference: f64) -> Estimate {
    Estimate {
        value: e.value / reference,
        stderr: e.stderr / reference,
    }
}

const SPECIES: [&str; 2] = ["a", "b"];

fn finish(
    scene: &Scene,
    quality: Quality,
    records: &[Vec<Outcome>],
) -> Result<(Vec<Statistic>, FigureData)> {
    let by = ByPart::sort(scene, quality, records)?;
    let replicas = records.len();
    let mut stats = Vec::new();
    let equilibrium_panel = equilibrium(scene, &by.equilibrium, replicas, &mut stats);
    energy_balance(scene, &by.balance, &mut stats);
    collision_frequency(scene, &by.frequency, &mut stats);
    let haff_panel = haff(scene, &by.haff, &mut stats);
    let [cooling_panel, eta_panel] = cooling(scene, &by.cooling, &by.dsmc, &mut stats)?;
    Ok((
        stats,
        FigureData {
            target: Validation::ID.into(),
            panels: vec![haff_panel, cooling_panel, eta_panel, equilibrium_panel],
        },
    ))
}

fn equilibrium(
    scene: &Scene,
    runs: &[&EquilibriumRun],
    replicas: usize,
    stats: &mut Vec<Statistic>,
) -> Panel {
    let eq = &scene.equilibrium;
    let lz = eq.system.lz;
    let width = lz / eq.bins as f64;
    let centre = |k: usize| (k as f64 + 0.5) * width;
    let central: Vec<usize> = (0..eq.bins)
        .filter(|&k| (0.25 * lz..=0.75 * lz).contains(&centre(k)))
        .collect();
    // Per bin: gamma(z) = (E_a/N_a)/(E_b/N_b) and n_a/n_b as ratios of
    // pooled replica means; their scores against 1.
    let mut gamma_points = Vec::new();
    let mut density_points = Vec::new();
    let (mut z_gamma, mut z_density) = (Vec::new(), Vec::new());
    for k in 0..eq.bins {
        let g = RatioOfReplicaMeans::of(runs.iter().map(|r| {
            (
                r.energy[0][k] / r.count[0][k],
                r.energy[1][k] / r.count[1][k],
            )
        }));
        let d = RatioOfReplicaMeans::of(runs.iter().map(|r| (r.count[0][k], r.count[1][k])));
        z_gamma.push(score(g, 1.0, replicas));
        z_density.push(score(d, 1.0, replicas));
        stats.push(Statistic::new(format!("equilibrium.gamma_z.bin_{k}"), g));
        stats.push(Statistic::new(
            format!("equilibrium.density_ratio_z.bin_{k}"),
            d,
        ));
        gamma_points.push(Point {
            x: centre(k),
            y: g.value,
            y_err: g.stderr,
        });
        density_points.push(Point {
            x: centre(k),
            y: d.value,
            y_err: d.stderr,
        });
    }
    // The bulk values: the mean over the central half's bins of each
    // replica's local ratios, each bin weighted equally (CONVENTIONS.md).
    let bulk = |num: &dyn Fn(&EquilibriumRun, usize) -> f64| {
        let mut m = MeanOfReplicas::new();
        for r in runs {
            m.push(central.iter().map(|&k| num(r, k)).sum::<f64>() / central.len() as f64);
        }
        m.estimate()
    };
    stats.push(
        Statistic::new(
            "equilibrium.bulk_gamma",
            bulk(&|r, k| (r.energy[0][k] / r.count[0][k]) / (r.energy[1][k] / r.count[1][k])),
        )
        .headline(),
    );
    stats.push(Statistic::new(
        "equilibrium.bulk_density_ratio",
        bulk(&|r, k| r.count[0][k] / r.count[1][k]),
    ));
    stats.push(Statistic::new(
        "equilibrium.gamma_z.chi2_per_dof",
        chi2_per_dof(&z_gamma, z_gamma.len()),
    ));
    stats.push(Statistic::new(
        "equilibrium.density_ratio_z.chi2_per_dof",
        chi2_per_dof(&z_density, z_density.len()),
    ));
    // Maxwellian moments: m <v_c^2>/T = 1 and <v_c^4>/(3 <v_c^2>^2) = 1.
    let t_wall = 2.0 * eq.energy;
    let mass = scene.mass();
    let normal = Normal::standard();
    let nb = eq.velocity_bins;
    let edge = |k: usize| -eq.velocity_range + 2.0 * eq.velocity_range * k as f64 / nb as f64;
    for (s, name) in SPECIES.iter().enumerate() {
        let (mut temp, mut kurt) = (MeanOfReplicas::new(), MeanOfReplicas::new());
        for r in runs {
            let [n, v2, v4] = r.moments[s];
            let m2 = v2 / n;
            temp.push(mass[s] * m2 / t_wall);
            kurt.push(v4 / n / (3.0 * m2 * m2));
        }
        stats.push(Statistic::new(
            format!("equilibrium.temperature_over_wall.{name}"),
            temp.estimate(),
        ));
        stats.push(Statistic::new(
            format!("equilibrium.kurtosis_over_gaussian.{name}"),
            kurt.estimate(),
        ));
        // The shape: the folded histogram against the bin probabilities of
        // the Gaussian with the replica's own second moment. Folding
        // cancels the shift of a replica's histogram by its slowly relaxing
        // x momentum (odd in v); the replica's own width removes the
        // fluctuation of the gas's energy, which the walls exchange slowly
        // and which moves every bin of a replica together (the width is
        // `temperature_over_wall`'s to test). Both would correlate the
        // bins' scores and inflate their chi-squared. Fitting the width
        // takes one degree of freedom.
        let scores: Vec<f64> = (0..nb / 2)
            .map(|k| {
                let mut residual = MeanOfReplicas::new();
                for r in runs {
                    let [n, v2, _] = r.moments[s];
                    let width = (mass[s] * v2 / n / t_wall).sqrt();
                    let cdf = |k: usize| normal.cdf(edge(k) / width);
                    let expected = 2.0 * (cdf(k + 1) - cdf(k));
                    residual.push(r.folded[s][k] as f64 / r.components[s] as f64 - expected);
                }
                score(residual.estimate(), 0.0, replicas)
            })
            .collect();
        stats.push(Statistic::new(
            format!("equilibrium.velocity_shape.chi2_per_dof.{name}"),
            chi2_per_dof(&scores, nb / 2 - 1),
        ));
    }
    stats.push(Statistic::new(
        "equilibrium.velocity_shape.dof",
        Estimate::exact((nb / 2 - 1) as f64),
    ));
    let one = Series {
        name: "equilibrium".into(),
        label: Some("equilibrium: 1".into()),
        e_ratio: 1.0,
        color: 5,
        mark: Mark::Solid,
        join: None,
        points: vec![
            Point {
                x: 0.0,
                y: 1.0,
                y_err: 0.0,
            },
            Point {
                x: lz,
                y: 1.0,
                y_err: 0.0,
            },
        ],
    };
    Panel {
        id: "d".into(),
        title: format!(
            "(d) η = 1, flux-weighted walls, E_a = E_b, {} x {}",
            eq.system.lx, lz
        ),
        x_label: "z / d".into(),
        y_label: "ratio".into(),
        x_log: false,
        y_log: false,
        x_range: (0.0, lz),
        y_range: (0.94, 1.06),
        series: vec![
            one,
            Series {
                name: "gamma_z".into(),
                label: Some("γ(z) = T_a/T_b".into()),
                e_ratio: 1.0,
                color: 0,
                mark: Mark::Circle,
                join: None,
                points: gamma_points,
            },
            Series {
                name: "density_ratio_z".into(),
                label: Some("n_a(z)/n_b(z)".into()),
                e_ratio: 1.0,
                color: 1,
                mark: Mark::Square,
                join: None,
                points: density_points,
            },
        ],
        notes: Vec::new(),
        legend: Legend::UpperRight,
        equal_aspect: false,
    }
}

fn energy_balance(scene: &Scene, runs: &[Vec<&BalanceRun>], stats: &mut Vec<Statistic>) {
    for (w, wall) in scene.energy_balance.walls.iter().enumerate() {
        let tag = format!("energy_balance.{}", wall.name());
        let (mut input, mut loss, mut diff) = (
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
        );
        for r in &runs[w] {
            input.push(r.wall_input / r.duration);
            loss.push(r.collision_loss / r.duration);
            diff.push((r.wall_input - r.collision_loss) / r.collision_loss);
        }
        stats.push(Statistic::new(
            format!("{tag}.wall_power"),
            input.estimate(),
        ));
        stats.push(Statistic::new(
            format!("{tag}.collision_power"),
            loss.estimate(),
        ));
        stats
            .push(Statistic::new(format!("{tag}.relative_difference"), diff.estimate()).headline());
    }
}

fn collision_frequency(scene: &Scene, runs: &[&FrequencyRun], stats: &mut Vec<Statistic>) {
    let f = &scene.collision_frequency;
    let mix = f.periodic.mixture(scene.mass(), 1.0);
    let cfg = f.periodic.config(scene.mass(), 1.0);
    stats.push(Statistic::new(
        "collision_frequency.chi_henderson",
        Estimate::exact(mix.chi),
    ));
    for (s, name) in SPECIES.iter().enumerate() {
        let (mut measured, mut predicted, mut ratio) = (
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
            MeanOfReplicas::new(),
        );
        for r in runs {
            // Each replica against Enskog at its own species temperatures.
            let omega = r.suffered[s] as f64 / (cfg.n[s] as f64 * r.duration);
            let enskog = theory::enskog_collision_frequency(&mix, s, r.temperature);
            measured.push(omega);
            predicted.push(enskog);
            ratio.push(omega / enskog);
        }
        stats.push(Statistic::new(
            format!("collision_frequency.omega.{name}"),
            measured.estimate(),
        ));
        stats.push(Statistic::new(
            format!("collision_frequency.omega_enskog.{name}"),
            predicted.estimate(),
        ));
        stats.push(
            Statistic::new(
                format!("collision_frequency.ratio_to_enskog.{name}"),
                ratio.estimate(),
            )
            .headline(),
        );
    }
}

fn haff(scene: &Scene, runs: &[&HaffRun], stats: &mut Vec<Statistic>) -> Panel {
    let h = &scene.haff;
    let zeta0 = scene.haff_zeta0();
    let dt = h.fit[1] / zeta0 / h.samples as f64;
    let time = |k: usize| k as f64 * dt;
    // T^(-1/2) = T0^(-1/2) (1 + zeta0 t/2): slope zeta0/(2 sqrt T0), T0 = 1.
    let slope_theory = 0.5 * zeta0;
    let fit: Vec<usize> = (0..=h.samples)
        .filter(|&k| zeta0 * time(k) >= h.fit[0] - 1e-9)
        .collect();
    let mut ratio = MeanOfReplicas::new();
    for r in runs {
        // Least-squares slope of T^(-1/2) against t over the window.
        let pts: Vec<(f64, f64)> = fit
            .iter()
            .map(|&k| (time(k), r.temperature[k].powf(-0.5)))
            .collect();
        let m = pts.len() as f64;
        let (mx, my) = (
            pts.iter().map(|p| p.0).sum::<f64>() / m,
            pts.iter().map(|p| p.1).sum::<f64>() / m,
        );
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
        ratio.push(sxy / sxx / slope_theory);
    }
    stats.push(Statistic::new("haff.zeta0_theory", Estimate::exact(zeta0)));
    stats.push(Statistic::new(
        "haff.box_mean_free_paths",
        Estimate::exact(h.periodic.mean_free_paths()),
    ));
    let fitted = ratio.estimate();
    stats.push(Statistic::new("haff.zeta_ratio", fitted).headline());
    let mut end = MeanOfReplicas::new();
    for r in runs {
        end.push(r.temperature[h.samples] / theory::haff_temperature(time(h.samples), 1.0, zeta0));
    }
    stats.push(Statistic::new("haff.end_temperature_ratio", end.estimate()));
    let measured: Vec<Point> = (0..=h.samples)
        .map(|k| {
            let mut t = MeanOfReplicas::new();
            for r in runs {
                t.push(r.temperature[k]);
            }
            let e = t.estimate();
            Point {
                x: zeta0 * time(k),
                y: e.value,
                y_err: e.stderr,
            }
        })
        .collect();
    let curve: Vec<Point> = (0..=100)
        .map(|k| {
            let x = h.fit[1] * k as f64 / 100.0;
            Point {
                x,
                y: theory::haff_temperature(x / zeta0, 1.0, zeta0),
                y_err: 0.0,
            }
        })
        .collect();
    Panel {
        id: "a".into(),
        title: format!(
            "(a) Haff's law, η = {}, {} discs, φ = {}",
            h.eta, h.periodic.discs, h.periodic.area_fraction
        ),
        x_label: "ζ0 t".into(),
        y_label: "T(t) / T0".into(),
        x_log: false,
        y_log: false,
        x_range: (0.0, h.fit[1]),
        y_range: (0.0, 1.05),
        notes: vec![Note {
            x: 0.35 * h.fit[1],
            y: 0.62,
            text: format!(
                "fit over ζ0 t in [{}, {}]: ζ/ζ0 = {:.4} ± {:.4}",
                h.fit[0], h.fit[1], fitted.value, fitted.stderr
            ),
            color: 0,
        }],
        series: vec![
            Series {
                name: "haff_theory".into(),
                label: Some("T0 / (1 + ζ0 t/2)^2".into()),
                e_ratio: 1.0,
                color: 5,
                mark: Mark::Solid,
                join: None,
                points: curve,
            },
            Series {
                name: "haff_edmd".into(),
                label: Some("event-driven".into()),
                e_ratio: 1.0,
                color: 0,
                mark: Mark::Circle,
                join: None,
                points: measured,
            },
        ],
        legend: Legend::UpperRight,
        equal_aspect: false,
    }
}

fn cooling(
    scene: &Scene,
    runs: &[Vec<&CoolingRun>],
    dsmc: &[Vec<[f64; 2]>],
    stats: &mut Vec<Statistic>,
) -> Result<[Panel; 2]> {
    let c = &scene.cooling;
    let spc = c.snapshots_per_collision;
    let theory = scene.garzo_dufty(c.eta)?;
    // gamma over the window: each snapshot's energies normalised by their
    // sum, so that every snapshot weighs the same while the gas cools,
    // pooled over the window and the replica's runs, then over replicas.
    let window = c.window[0] * spc..=c.window[1] * spc;
    let gamma = RatioOfReplicaMeans::gamma(runs.iter().map(|replica| {
        let mut s = [0.0; 2];
        for run in replica {
            for e in &run.energy[window.clone()] {
                let total = e[0] + e[1];
                s[0] += e[0] / total;
                s[1] += e[1] / total;
            }
        }
        s
    }));
    stats.push(Statistic::new(
        "cooling.gamma_garzo_dufty",
        Estimate::exact(theory),
    ));
    stats.push(Statistic::new(
        "cooling.box_mean_free_paths",
        Estimate::exact(c.periodic.mean_free_paths()),
    ));
    stats.push(Statistic::new("cooling.gamma", gamma));
    stats.push(Statistic::new("cooling.gamma_ratio", relative(gamma, theory)).headline());
    // DSMC: the energy-weighted mean over the window's steps (model 2's
    // sample), the same gamma where gamma has settled.
    let mut oracle = None;
    let mut dsmc_points = Vec::new();
    for (k, &eta) in scene.dsmc.eta.iter().enumerate() {
        let g = RatioOfReplicaMeans::gamma(dsmc[k].iter().copied());
        let gd = scene.garzo_dufty(eta)?;
        let tag = format!("dsmc.eta_{eta}");
        stats.push(Statistic::new(
            format!("{tag}.gamma_garzo_dufty"),
            Estimate::exact(gd),
        ));
        stats.push(Statistic::new(format!("{tag}.gamma"), g));
        stats.push(Statistic::new(format!("{tag}.gamma_ratio"), relative(g, gd)).headline());
        if eta == c.eta {
            oracle = Some(g);
        }
        dsmc_points.push(Point {
            x: eta,
            y: g.value,
            y_err: g.stderr,
        });
    }
    let oracle = oracle.expect("validated: dsmc.eta holds cooling.eta");
    stats.push(Statistic::new("cooling.gamma_minus_dsmc", gamma.minus(oracle)).headline());
    // gamma(tau) at every whole collision per disc, pooled over runs.
    let edmd: Vec<Point> = (0..=c.window[1])
        .map(|tau| {
            let g = RatioOfReplicaMeans::gamma(runs.iter().map(|replica| {
                replica.iter().fold([0.0; 2], |s, run| {
                    let e = run.energy[tau * spc];
                    [s[0] + e[0], s[1] + e[1]]
                })
            }));
            Point {
                x: tau as f64,
                y: g.value,
                y_err: g.stderr,
            }
        })
        .collect();
    let level = |y: f64, from: f64| {
        vec![
            Point {
                x: from,
                y,
                y_err: 0.0,
            },
            Point {
                x: c.window[1] as f64,
                y,
                y_err: 0.0,
            },
        ]
    };
    let [d0, d1] = scene.dsmc.window;
    let low = (theory - 0.02).min(gamma.value - 0.02);
    let time_panel = Panel {
        id: "b".into(),
        title: format!(
            "(b) cooling state, η = {}, m_b/m_a = {}, {} discs, L = {:.0} λ",
            c.eta,
            scene.physics.mass_b / scene.physics.mass_a,
            c.periodic.discs,
            c.periodic.mean_free_paths()
        ),
        x_label: "collisions per disc".into(),
        y_label: "γ = T_a / T_b".into(),
        x_log: false,
        y_log: false,
        x_range: (0.0, c.window[1] as f64),
        y_range: (low, 1.0 + 0.5 * (1.0 - low)),
        series: vec![
            Series {
                name: "garzo_dufty".into(),
                label: Some(format!("Garzó-Dufty (Maxwellian) {theory:.4}")),
                e_ratio: 1.0,
                color: 5,
                mark: Mark::Solid,
                join: None,
                points: level(theory, 0.0),
            },
            Series {
                name: "dsmc_window".into(),
                label: Some(format!(
                    "DSMC, {} particles, {d0}-{d1}: {:.4} ± {:.4}",
                    2 * scene.dsmc.n_per_species,
                    oracle.value,
                    oracle.stderr
                )),
                e_ratio: 1.0,
                color: 2,
                mark: Mark::Dashed,
                join: None,
                points: level(oracle.value, d0 as f64),
            },
            Series {
                name: "edmd_window".into(),
                label: Some(format!(
                    "event-driven, {}-{}: {:.4} ± {:.4}",
                    c.window[0], c.window[1], gamma.value, gamma.stderr
                )),
                e_ratio: 1.0,
                color: 0,
                mark: Mark::Dotted,
                join: None,
                points: level(gamma.value, c.window[0] as f64),
            },
            Series {
                name: "gamma_edmd".into(),
                label: Some("event-driven γ".into()),
                e_ratio: 1.0,
                color: 0,
                mark: Mark::Circle,
                join: None,
                points: edmd,
            },
        ],
        notes: Vec::new(),
        legend: Legend::UpperRight,
        equal_aspect: false,
    };
    // gamma against eta: the theory's curve, DSMC and event-driven points.
    let lowest = scene.dsmc.eta.iter().copied().fold(c.eta, f64::min);
    let eta0 = (lowest - 0.03).max(0.5);
    let curve = (0..=60)
        .map(|k| {
            let eta = eta0 + (1.0 - eta0) * k as f64 / 60.0;
            Ok(Point {
                x: eta,
                y: scene.garzo_dufty(eta)?,
                y_err: 0.0,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let bottom = curve[0]
        .y
        .min(dsmc_points.iter().map(|p| p.y).fold(1.0, f64::min))
        - 0.02;
    let eta_panel = Panel {
        id: "c".into(),
        title: format!(
            "(c) cooling-state γ against η, m_b/m_a = {}",
            scene.physics.mass_b / scene.physics.mass_a
        ),
        x_label: "η".into(),
        y_label: "γ = T_a / T_b".into(),
        x_log: false,
        y_log: false,
        x_range: (eta0, 1.0),
        y_range: (bottom, 1.01),
        series: vec![
            Series {
                name: "garzo_dufty_curve".into(),
                label: Some("Garzó-Dufty (Maxwellian)".into()),
                e_ratio: 1.0,
                color: 5,
                mark: Mark::Solid,
                join: None,
                points: curve,
            },
            Series {
                name: "dsmc".into(),
                label: Some("DSMC (model 2, |g| pairs, no heating)".into()),
                e_ratio: 1.0,
                color: 2,
                mark: Mark::Square,
                join: None,
                points: dsmc_points,
            },
            Series {
                name: "edmd".into(),
                label: Some("event-driven".into()),
                e_ratio: 1.0,
                color: 0,
                mark: Mark::Circle,
                join: None,
                points: vec![Point {
                    x: c.eta,
                    y: gamma.value,
                    y_err: gamma.stderr,
                }],
            },
        ],
        notes: Vec::new(),
        legend: Legend::LowerMiddle,
        equal_aspect: false,
    };
    Ok([time_panel, eta_panel])
}
