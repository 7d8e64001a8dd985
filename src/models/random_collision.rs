//! Model 2: the random-collision model without space, after van Zon and
//! MacKintosh (CONVENTIONS.md, "Model 2: random-collision model"; the symbols of Fig. 4).
//!
//! `2N` particles with 2D velocities. One step: `C` collisions of random
//! pairs with a uniform impact parameter, then `H` heatings (a particle's
//! velocity redrawn from its species' Gaussian), then one sample of the
//! species energies. `q_avg = 2C/H`.

use super::mixture::{A, B, Mixture};
use crate::seeds::ReplicaRng;
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// How the colliding pair is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PairSelection {
    /// Every pair `i != j` equally likely (the paper's model; the large-N
    /// closure of CONVENTIONS.md holds exactly for it).
    Uniform,
    /// Pairs weighted by their relative speed `|g|`, the hard-disc collision
    /// kernel, by rejection against a running bound (Bird's no-time-counter
    /// scheme). A labelled alternative: it changes the numbers.
    RelativeSpeed,
}

/// Parameters of one random-collision system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomCollisionModel {
    /// Masses, restitution and heating energies.
    pub mixture: Mixture,
    /// Particles per species, N (the system has 2N).
    pub n_per_species: usize,
    /// Collisions per step, C.
    pub collisions_per_step: u64,
    /// Heatings per step, H (at least 1).
    pub heatings_per_step: u64,
    /// Pair selection rule.
    pub selection: PairSelection,
}

/// Time averages of one replica.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyAverages {
    /// Mean kinetic energy per particle of each species, averaged over the
    /// samples taken after each step's heating.
    pub mean_energy: [f64; 2],
    /// Collisions performed, warm-up included.
    pub collisions: u64,
}

/// How many update events may pass before the running energy sums are
/// recomputed from the velocities, bounding round-off drift while keeping
/// a step's sample O(1) on average.
const RESYNC_EVENTS: u64 = 1 << 12;

/// One particle, with what a collision needs beside its velocity, so that a
/// collision reads two 32-byte records and no species tables.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
struct Particle {
    v: [f64; 2],
    mass: f64,
    /// 1 for species b, 0 for a: weights b's share of energy changes.
    is_b: f64,
}

impl Particle {
    #[inline(always)]
    fn kinetic(&self) -> f64 {
        0.5 * self.mass * (self.v[0] * self.v[0] + self.v[1] * self.v[1])
    }
}

/// Collides `i` and `j` with impact parameter `b` and returns the kinetic
/// energy changes of both. The normal is the relative velocity's direction
/// rotated by asin(b), so `p = (g.n) n = sqrt(1-b^2) R(asin b) g` needs no
/// normalisation of `g`; then `v_i -= (1+eta) m_j/(m_i+m_j) p` and
/// `v_j += (1+eta) m_i/(m_i+m_j) p` (CONVENTIONS.md, "Model 1: event-driven hard discs").
#[inline(always)]
fn collide(
    particles: &mut [Particle],
    one_plus_eta: f64,
    i: usize,
    j: usize,
    b: f64,
) -> (f64, f64) {
    let (pi, pj) = (particles[i], particles[j]);
    let g = [pi.v[0] - pj.v[0], pi.v[1] - pj.v[1]];
    let c = (1.0 - b * b).sqrt();
    let p = [c * (c * g[0] - b * g[1]), c * (b * g[0] + c * g[1])];
    let f = one_plus_eta / (pi.mass + pj.mass);
    let (ki, kj) = (f * pj.mass, f * pi.mass);
    let vi = [pi.v[0] - ki * p[0], pi.v[1] - ki * p[1]];
    let vj = [pj.v[0] + kj * p[0], pj.v[1] + kj * p[1]];
    particles[i].v = vi;
    particles[j].v = vj;
    let de_i =
        0.5 * pi.mass * (vi[0] * vi[0] + vi[1] * vi[1] - pi.v[0] * pi.v[0] - pi.v[1] * pi.v[1]);
    let de_j =
        0.5 * pj.mass * (vj[0] * vj[0] + vj[1] * vj[1] - pj.v[0] * pj.v[0] - pj.v[1] * pj.v[1]);
    (de_i, de_j)
}

/// A uniform pair `i != j` of `0..m` from one 64-bit draw: each 32-bit half
/// gives an index by Lemire's multiply-shift, made exactly unbiased by his
/// rejection step (taken with probability below m / 2^32).
#[inline(always)]
fn uniform_pair(m: usize, rng: &mut ReplicaRng) -> (usize, usize) {
    let m = m as u64;
    loop {
        let r = rng.next_u64();
        let (pi, pj) = ((r & 0xFFFF_FFFF) * m, (r >> 32) * (m - 1));
        let (li, lj) = (pi & 0xFFFF_FFFF, pj & 0xFFFF_FFFF);
        if (li < m && li < (1u64 << 32) % m) || (lj < m - 1 && lj < (1u64 << 32) % (m - 1)) {
            continue;
        }
        let (i, j) = ((pi >> 32) as usize, (pj >> 32) as usize);
        return (i, j + usize::from(j >= i));
    }
}

/// An impact parameter b ~ U(-1, 1).
#[inline(always)]
fn impact_parameter(rng: &mut ReplicaRng) -> f64 {
    2.0 * rng.random::<f64>() - 1.0
}

struct System {
    /// Species a first (`i < n`), then b.
    particles: Vec<Particle>,
    n: usize,
    one_plus_eta: f64,
    /// Velocity scale of the heating Gaussian: sqrt(E_s / m_s) per component.
    heat_sigma: [f64; 2],
    /// Running total kinetic energy of each species.
    energy: [f64; 2],
    events_since_resync: u64,
    /// Running bound on |g| for the rejection of [`PairSelection::RelativeSpeed`].
    g_max: f64,
}

impl System {
    fn new(model: &RandomCollisionModel, rng: &mut ReplicaRng) -> Self {
        let mix = &model.mixture;
        let n = model.n_per_species;
        let heat_sigma = [A, B].map(|s| (mix.energy[s] / mix.mass[s]).sqrt());
        let particles = (0..2 * n)
            .map(|i| {
                let s = usize::from(i >= n);
                Particle {
                    v: [0.0; 2],
                    mass: mix.mass[s],
                    is_b: s as f64,
                }
            })
            .collect();
        let mut sys = Self {
            particles,
            n,
            one_plus_eta: 1.0 + mix.eta,
            heat_sigma,
            energy: [0.0; 2],
            events_since_resync: 0,
            g_max: 4.0 * heat_sigma[A].max(heat_sigma[B]),
        };
        for i in 0..2 * n {
            sys.heat(i, rng);
        }
        sys.resync();
        sys
    }

    #[inline(always)]
    fn species(&self, i: usize) -> usize {
        usize::from(i >= self.n)
    }

    fn resync(&mut self) {
        let mut e = [0.0; 2];
        for (i, p) in self.particles.iter().enumerate() {
            e[usize::from(i >= self.n)] += p.kinetic();
        }
        self.energy = e;
        self.events_since_resync = 0;
    }

    /// Redraws both velocity components of `i` from N(0, E_s/m_s).
    #[inline(always)]
    fn heat(&mut self, i: usize, rng: &mut ReplicaRng) {
        let s = self.species(i);
        let before = self.particles[i].kinetic();
        self.particles[i].v = [
            self.heat_sigma[s] * rng.sample::<f64, _>(StandardNormal),
            self.heat_sigma[s] * rng.sample::<f64, _>(StandardNormal),
        ];
        self.energy[s] += self.particles[i].kinetic() - before;
    }

    /// `count` collisions of uniformly drawn pairs; returns the energy change
    /// of each species. The changes accumulate in two registers (total, and
    /// species b through its 0/1 weight) rather than an indexed array.
    fn collide_uniform_pairs(&mut self, count: u64, rng: &mut ReplicaRng) -> [f64; 2] {
        let (mut de_total, mut de_b) = (0.0, 0.0);
        let m = self.particles.len();
        for _ in 0..count {
            let (i, j) = uniform_pair(m, rng);
            let b = impact_parameter(rng);
            let (de_i, de_j) = collide(&mut self.particles, self.one_plus_eta, i, j, b);
            de_total += de_i + de_j;
            de_b += self.particles[i].is_b * de_i + self.particles[j].is_b * de_j;
        }
        [de_total - de_b, de_b]
    }

    fn collide_speed_weighted_pairs(&mut self, count: u64, rng: &mut ReplicaRng) -> [f64; 2] {
        let mut de = [0.0; 2];
        for _ in 0..count {
            let (i, j) = self.speed_weighted_pair(rng);
            let b = impact_parameter(rng);
            let (de_i, de_j) = collide(&mut self.particles, self.one_plus_eta, i, j, b);
            de[self.species(i)] += de_i;
            de[self.species(j)] += de_j;
        }
        de
    }

    /// Accepts a uniformly drawn pair with probability `|g| / g_max`. When a
    /// pair exceeds the bound, the bound grows to it (and the pair is taken);
    /// the resulting bias is confined to the first few such events.
    fn speed_weighted_pair(&mut self, rng: &mut ReplicaRng) -> (usize, usize) {
        loop {
            let (i, j) = uniform_pair(self.particles.len(), rng);
            let (vi, vj) = (self.particles[i].v, self.particles[j].v);
            let g = (vi[0] - vj[0]).hypot(vi[1] - vj[1]);
            if g >= self.g_max {
                self.g_max = g;
                return (i, j);
            }
            if rng.random::<f64>() * self.g_max < g {
                return (i, j);
            }
        }
    }

    fn step(&mut self, model: &RandomCollisionModel, rng: &mut ReplicaRng) {
        let de = match model.selection {
            PairSelection::Uniform => self.collide_uniform_pairs(model.collisions_per_step, rng),
            PairSelection::RelativeSpeed => {
                self.collide_speed_weighted_pairs(model.collisions_per_step, rng)
            }
        };
        self.energy[A] += de[A];
        self.energy[B] += de[B];
        for _ in 0..model.heatings_per_step {
            let i = rng.random_range(0..2 * self.n);
            self.heat(i, rng);
        }
        self.events_since_resync += model.collisions_per_step + model.heatings_per_step;
        if self.events_since_resync >= RESYNC_EVENTS {
            self.resync();
        }
    }
}

impl RandomCollisionModel {
    /// `q_avg = 2C/H`, the mean number of collisions per particle between
    /// two heatings of it.
    pub fn q_avg(&self) -> f64 {
        2.0 * self.collisions_per_step as f64 / self.heatings_per_step as f64
    }

    /// Steps in which each particle is heated `heatings_per_particle` times
    /// on average.
    pub fn steps_for(&self, heatings_per_particle: f64) -> u64 {
        (heatings_per_particle * (2 * self.n_per_species) as f64 / self.heatings_per_step as f64)
            .ceil() as u64
    }

    /// Runs one replica: initial velocities from the heating Gaussians,
    /// `warmup_steps` discarded, then `sample_steps` sampled steps.
    pub fn run(
        &self,
        warmup_steps: u64,
        sample_steps: u64,
        rng: &mut ReplicaRng,
    ) -> EnergyAverages {
        let mut sys = System::new(self, rng);
        for _ in 0..warmup_steps {
            sys.step(self, rng);
        }
        let mut acc = [0.0; 2];
        for _ in 0..sample_steps {
            sys.step(self, rng);
            acc[A] += sys.energy[A];
            acc[B] += sys.energy[B];
        }
        let norm = (sample_steps * self.n_per_species as u64) as f64;
        EnergyAverages {
            mean_energy: [acc[A] / norm, acc[B] / norm],
            collisions: (warmup_steps + sample_steps) * self.collisions_per_step,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeds;

    fn model(eta: f64, selection: PairSelection) -> RandomCollisionModel {
        RandomCollisionModel {
            mixture: Mixture {
                eta,
                mass: [1.0, 5.0],
                energy: [1.0, 5.0],
            },
            n_per_species: 10,
            collisions_per_step: 3,
            heatings_per_step: 1,
            selection,
        }
    }

    #[test]
    fn collision_conserves_momentum_and_dissipates_the_rule_amount() {
        let m = model(0.8, PairSelection::Uniform);
        let mut sys = System::new(&m, &mut seeds::rng(1, &[]));
        let (i, j) = (0, 15);
        let momentum = |s: &System| {
            let (a, b) = (s.particles[i], s.particles[j]);
            [a.v[0] + 5.0 * b.v[0], a.v[1] + 5.0 * b.v[1]]
        };
        let p0 = momentum(&sys);
        let e0 = sys.particles[i].kinetic() + sys.particles[j].kinetic();
        let (vi, vj) = (sys.particles[i].v, sys.particles[j].v);
        let g2 = (vi[0] - vj[0]).powi(2) + (vi[1] - vj[1]).powi(2);
        let b = 0.3;
        let (de_i, de_j) = collide(&mut sys.particles, 1.8, i, j, b);
        let p1 = momentum(&sys);
        assert!((p0[0] - p1[0]).abs() < 1e-13 && (p0[1] - p1[1]).abs() < 1e-13);
        // Loss = (1 - eta^2)/2 * mu * (g.n)^2 with g.n = |g| sqrt(1 - b^2).
        let loss = 0.5 * (1.0 - 0.64) * (5.0 / 6.0) * g2 * (1.0 - b * b);
        let e1 = sys.particles[i].kinetic() + sys.particles[j].kinetic();
        assert!((e0 - e1 - loss).abs() < 1e-12 * e0.max(1.0));
        assert!((de_i + de_j + loss).abs() < 1e-12 * e0.max(1.0));
    }

    #[test]
    fn running_energy_sums_track_the_velocities() {
        for sel in [PairSelection::Uniform, PairSelection::RelativeSpeed] {
            let m = model(0.93, sel);
            let mut rng = seeds::rng(2, &[]);
            let mut sys = System::new(&m, &mut rng);
            for _ in 0..500 {
                sys.step(&m, &mut rng);
            }
            let running = sys.energy;
            sys.resync();
            for s in [A, B] {
                assert!((running[s] - sys.energy[s]).abs() < 1e-10 * sys.energy[s]);
            }
        }
    }

    #[test]
    fn uniform_pairs_are_distinct_and_cover_the_range() {
        let mut rng = seeds::rng(4, &[]);
        let mut seen = [0u32; 5];
        for _ in 0..10_000 {
            let (i, j) = uniform_pair(5, &mut rng);
            assert!(i != j && i < 5 && j < 5);
            seen[i] += 1;
            seen[j] += 1;
        }
        // Each index is in a pair with probability 2/5: 4000 +- 49.
        assert!(
            seen.iter().all(|&c| (c as f64 - 4000.0).abs() < 250.0),
            "{seen:?}"
        );
    }

    #[test]
    fn same_seed_same_result() {
        for sel in [PairSelection::Uniform, PairSelection::RelativeSpeed] {
            let m = model(0.93, sel);
            let a = m.run(10, 100, &mut seeds::rng(3, &[]));
            let b = m.run(10, 100, &mut seeds::rng(3, &[]));
            assert_eq!(a, b);
        }
    }
}
