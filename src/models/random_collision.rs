//! Model 2: the random-collision model without space, after van Zon and
//! MacKintosh (PHYSICS.md, model 2; the symbols of Fig. 4).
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
    /// closure of PHYSICS.md holds exactly for it).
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
    /// Number of samples (production steps).
    pub samples: u64,
    /// Collisions performed, warm-up included.
    pub collisions: u64,
}

/// How many update events may pass before the running energy sums are
/// recomputed from the velocities, bounding round-off drift while keeping
/// a step's sample O(1) on average.
const RESYNC_EVENTS: u64 = 1 << 12;

struct System {
    /// Velocities; species a first (`i < n`), then b.
    v: Vec<[f64; 2]>,
    n: usize,
    mass: [f64; 2],
    /// `kick[s][t]` = (1 + eta) m_t / (m_s + m_t).
    kick: [[f64; 2]; 2],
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
        let heat_sigma = [0, 1].map(|s| (mix.energy[s] / mix.mass[s]).sqrt());
        let mut sys = Self {
            v: vec![[0.0; 2]; 2 * n],
            n,
            mass: mix.mass,
            kick: [
                [mix.kick(A, A), mix.kick(A, B)],
                [mix.kick(B, A), mix.kick(B, B)],
            ],
            heat_sigma,
            energy: [0.0; 2],
            events_since_resync: 0,
            g_max: 0.0,
        };
        for i in 0..2 * n {
            sys.heat(i, rng);
        }
        sys.resync();
        sys.g_max = 4.0 * heat_sigma[A].max(heat_sigma[B]);
        sys
    }

    #[inline(always)]
    fn species(&self, i: usize) -> usize {
        usize::from(i >= self.n)
    }

    #[inline(always)]
    fn kinetic(&self, i: usize) -> f64 {
        let v = self.v[i];
        0.5 * self.mass[self.species(i)] * (v[0] * v[0] + v[1] * v[1])
    }

    fn resync(&mut self) {
        let mut e = [0.0; 2];
        for i in 0..2 * self.n {
            e[self.species(i)] += self.kinetic(i);
        }
        self.energy = e;
        self.events_since_resync = 0;
    }

    /// Redraws both velocity components of `i` from N(0, E_s/m_s).
    #[inline(always)]
    fn heat(&mut self, i: usize, rng: &mut ReplicaRng) {
        let s = self.species(i);
        let before = self.kinetic(i);
        self.v[i] = [
            self.heat_sigma[s] * rng.sample::<f64, _>(StandardNormal),
            self.heat_sigma[s] * rng.sample::<f64, _>(StandardNormal),
        ];
        self.energy[s] += self.kinetic(i) - before;
    }

    fn step(&mut self, model: &RandomCollisionModel, rng: &mut ReplicaRng) {
        let [de_a, de_b] = match model.selection {
            PairSelection::Uniform => {
                let kernel = CollisionKernel::new(self);
                kernel.collide_uniform_pairs(&mut self.v, model.collisions_per_step, rng)
            }
            PairSelection::RelativeSpeed => {
                let mut de = [0.0; 2];
                for _ in 0..model.collisions_per_step {
                    let (i, j) = self.speed_weighted_pair(rng);
                    let b = 2.0 * rng.random::<f64>() - 1.0;
                    let kernel = CollisionKernel::new(self);
                    let (de_i, de_j) = kernel.collide(&mut self.v, i, j, b);
                    de[kernel.species(i)] += de_i;
                    de[kernel.species(j)] += de_j;
                }
                de
            }
        };
        self.energy[A] += de_a;
        self.energy[B] += de_b;
        for _ in 0..model.heatings_per_step {
            let i = rng.random_range(0..2 * self.n);
            self.heat(i, rng);
        }
        self.events_since_resync += model.collisions_per_step + model.heatings_per_step;
        if self.events_since_resync >= RESYNC_EVENTS {
            self.resync();
        }
    }

    /// Accepts a uniformly drawn pair with probability `|g| / g_max`. When a
    /// pair exceeds the bound, the bound grows to it (and the pair is taken);
    /// the resulting bias is confined to the first few such events.
    fn speed_weighted_pair(&mut self, rng: &mut ReplicaRng) -> (usize, usize) {
        loop {
            let (i, j) = uniform_pair(2 * self.n, rng);
            let g = (self.v[i][0] - self.v[j][0]).hypot(self.v[i][1] - self.v[j][1]);
            if g >= self.g_max {
                self.g_max = g;
                return (i, j);
            }
            if rng.random::<f64>() * self.g_max < g {
                return (i, j);
            }
        }
    }
}

/// A uniform pair `i != j` of `0..m` from one 64-bit draw: each 32-bit
/// half gives an index by Lemire's multiply-shift, made exactly unbiased by
/// his rejection step (taken with probability below m / 2^32).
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

/// The constants of a collision, copied out of [`System`] so that the hot
/// loop keeps them in registers while it writes the velocities.
#[derive(Clone, Copy)]
struct CollisionKernel {
    n: usize,
    mass: [f64; 2],
    kick: [[f64; 2]; 2],
}

impl CollisionKernel {
    fn new(sys: &System) -> Self {
        Self {
            n: sys.n,
            mass: sys.mass,
            kick: sys.kick,
        }
    }

    #[inline(always)]
    fn species(&self, i: usize) -> usize {
        usize::from(i >= self.n)
    }

    /// Collides `i` and `j` with impact parameter `b` and returns the kinetic
    /// energy changes of both. The normal is the relative velocity's
    /// direction rotated by asin(b), so `p = (g.n) n = sqrt(1-b^2) R(asin b) g`
    /// needs no normalisation of `g`; `v_i -= k_i p`, `v_j += k_j p`.
    #[inline(always)]
    fn collide(&self, v: &mut [[f64; 2]], i: usize, j: usize, b: f64) -> (f64, f64) {
        let (si, sj) = (self.species(i), self.species(j));
        let (vi, vj) = (v[i], v[j]);
        let g = [vi[0] - vj[0], vi[1] - vj[1]];
        let c = (1.0 - b * b).sqrt();
        let p = [c * (c * g[0] - b * g[1]), c * (b * g[0] + c * g[1])];
        let (ki, kj) = (self.kick[si][sj], self.kick[sj][si]);
        let vi2 = [vi[0] - ki * p[0], vi[1] - ki * p[1]];
        let vj2 = [vj[0] + kj * p[0], vj[1] + kj * p[1]];
        v[i] = vi2;
        v[j] = vj2;
        let de_i = 0.5
            * self.mass[si]
            * (vi2[0] * vi2[0] + vi2[1] * vi2[1] - vi[0] * vi[0] - vi[1] * vi[1]);
        let de_j = 0.5
            * self.mass[sj]
            * (vj2[0] * vj2[0] + vj2[1] * vj2[1] - vj[0] * vj[0] - vj[1] * vj[1]);
        (de_i, de_j)
    }

    /// `count` collisions of uniformly drawn pairs; returns the energy change
    /// of each species. The changes accumulate in two registers (total, and
    /// species b through a 0/1 weight) rather than an indexed array.
    fn collide_uniform_pairs(
        &self,
        v: &mut [[f64; 2]],
        count: u64,
        rng: &mut ReplicaRng,
    ) -> [f64; 2] {
        let (mut de_total, mut de_b) = (0.0, 0.0);
        for _ in 0..count {
            let (i, j) = uniform_pair(v.len(), rng);
            let b = 2.0 * rng.random::<f64>() - 1.0;
            let (de_i, de_j) = self.collide(v, i, j, b);
            de_total += de_i + de_j;
            de_b += self.species(i) as f64 * de_i + self.species(j) as f64 * de_j;
        }
        [de_total - de_b, de_b]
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
            samples: sample_steps,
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
        let mut rng = seeds::rng(1, &[]);
        let mut sys = System::new(&m, &mut rng);
        let (i, j) = (0, 15);
        let p0 = (
            sys.v[i][0] + 5.0 * sys.v[j][0],
            sys.v[i][1] + 5.0 * sys.v[j][1],
        );
        let e0 = sys.kinetic(i) + sys.kinetic(j);
        let (gx, gy) = (sys.v[i][0] - sys.v[j][0], sys.v[i][1] - sys.v[j][1]);
        let b = 0.3;
        let (de_i, de_j) = CollisionKernel::new(&sys).collide(&mut sys.v, i, j, b);
        let p1 = (
            sys.v[i][0] + 5.0 * sys.v[j][0],
            sys.v[i][1] + 5.0 * sys.v[j][1],
        );
        assert!((p0.0 - p1.0).abs() < 1e-13 && (p0.1 - p1.1).abs() < 1e-13);
        // Loss = (1 - eta^2)/2 * mu * (g.n)^2 with g.n = |g| sqrt(1 - b^2).
        let mu = 5.0 / 6.0;
        let gn2 = (gx * gx + gy * gy) * (1.0 - b * b);
        let loss = 0.5 * (1.0 - 0.64) * mu * gn2;
        let e1 = sys.kinetic(i) + sys.kinetic(j);
        assert!((e0 - e1 - loss).abs() < 1e-12 * e0.max(1.0));
        assert!((de_i + de_j + loss).abs() < 1e-12 * e0.max(1.0));
    }

    #[test]
    fn running_energy_sums_track_the_velocities() {
        let m = model(0.93, PairSelection::Uniform);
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
