//! The particle system of one model-2 replica: the particles, the
//! collision rule and the pair choice, the running energy and momentum sums
//! that make every sample O(1) an event, and one step of collisions and
//! heatings with its samples.

use super::{PairSelection, RandomCollisionModel};
use crate::models::mixture::{A, B};
use crate::seeds::ReplicaRng;
use rand::{Rng, RngExt};
use rand_distr::StandardNormal;

/// How many update events may pass before the running energy and momentum
/// sums are recomputed from the velocities, bounding round-off drift while
/// keeping a step's samples O(1) an event on average.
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
/// energy changes of both and the momentum `j` gains (and `i` loses). The
/// normal is the relative velocity's direction rotated by asin(b), so
/// `p = (g.n) n = sqrt(1-b^2) R(asin b) g` needs no normalisation of `g`;
/// then `v_i -= (1+eta) m_j/(m_i+m_j) p` and `v_j += (1+eta) m_i/(m_i+m_j) p`
/// (CONVENTIONS.md, "Model 1: event-driven hard discs"). The impulse is
/// computed beside the velocities and does not enter them.
#[inline(always)]
fn collide(
    particles: &mut [Particle],
    one_plus_eta: f64,
    i: usize,
    j: usize,
    b: f64,
) -> (f64, f64, [f64; 2]) {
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
    let mu = kj * pj.mass;
    (de_i, de_j, [mu * p[0], mu * p[1]])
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

/// What one step's collisions did, summed in the order they happened.
#[derive(Clone, Copy, Debug, Default)]
struct CollisionSums {
    /// Energy change of each species over the step's collisions.
    de: [f64; 2],
    /// Sum over the step's collisions of each species' energy change from
    /// the start of the step to just after that collision. With `E` the
    /// energy at the start, `C E + sum_de` is the sum of the `C`
    /// post-collision energies.
    sum_de: [f64; 2],
    /// Momentum change of species b over the step's collisions. That of a is
    /// its negative: a collision conserves the pair's momentum.
    dp_b: [f64; 2],
    /// Sum over the collisions of b's momentum change so far, as `sum_de`.
    sum_dp_b: [f64; 2],
}

/// One step's samples besides the after-heating one (species `[a, b]`, sums
/// over the system, not per particle).
#[derive(Clone, Copy, Debug)]
pub(super) struct StepSample {
    /// Energies after the collisions, before the heatings.
    pub(super) before_heating: [f64; 2],
    /// Sum of the energies over the step's `C + H` events, each taken right
    /// after its event.
    pub(super) event_sum: [f64; 2],
    /// The same sum of the peculiar energies (centre-of-mass frame).
    pub(super) peculiar_sum: [f64; 2],
}

pub(super) struct System {
    /// Species a first (`i < n`), then b.
    particles: Vec<Particle>,
    n: usize,
    one_plus_eta: f64,
    /// Velocity scale of the heating Gaussian: sqrt(E_s / m_s) per component.
    heat_sigma: [f64; 2],
    /// Total mass of each species, `N m_s`.
    species_mass: [f64; 2],
    /// `1 / (N (m_a + m_b))`: a multiplication, not a division, an event.
    inverse_total_mass: f64,
    /// Running total kinetic energy of each species.
    pub(super) energy: [f64; 2],
    /// Running total momentum `[x, y]` of each species. Collisions move
    /// momentum between the species and conserve its total; heatings change it.
    momentum: [[f64; 2]; 2],
    events_since_resync: u64,
    /// Running bound on |g| for the rejection of [`PairSelection::RelativeSpeed`].
    g_max: f64,
}

impl System {
    pub(super) fn new(model: &RandomCollisionModel, rng: &mut ReplicaRng) -> Self {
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
            species_mass: [A, B].map(|s| n as f64 * mix.mass[s]),
            inverse_total_mass: 1.0 / (n as f64 * (mix.mass[A] + mix.mass[B])),
            energy: [0.0; 2],
            momentum: [[0.0; 2]; 2],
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
        let mut p = [[0.0; 2]; 2];
        for (i, q) in self.particles.iter().enumerate() {
            let s = usize::from(i >= self.n);
            e[s] += q.kinetic();
            p[s][0] += q.mass * q.v[0];
            p[s][1] += q.mass * q.v[1];
        }
        self.energy = e;
        self.momentum = p;
        self.events_since_resync = 0;
    }

    /// Redraws both velocity components of `i` from N(0, E_s/m_s).
    #[inline(always)]
    fn heat(&mut self, i: usize, rng: &mut ReplicaRng) {
        let s = self.species(i);
        let old = self.particles[i];
        let before = old.kinetic();
        self.particles[i].v = [
            self.heat_sigma[s] * rng.sample::<f64, _>(StandardNormal),
            self.heat_sigma[s] * rng.sample::<f64, _>(StandardNormal),
        ];
        self.energy[s] += self.particles[i].kinetic() - before;
        let v = self.particles[i].v;
        self.momentum[s][0] += old.mass * (v[0] - old.v[0]);
        self.momentum[s][1] += old.mass * (v[1] - old.v[1]);
    }

    /// The centre-of-mass velocity of all `2N` particles for species
    /// momenta `p`.
    #[inline(always)]
    fn centre_of_mass_velocity(&self, p: [[f64; 2]; 2]) -> [f64; 2] {
        let w = self.inverse_total_mass;
        [(p[A][0] + p[B][0]) * w, (p[A][1] + p[B][1]) * w]
    }

    /// Peculiar energies `[a, b]` summed over `count` states whose species
    /// energies and momenta sum to `energy` and `momentum`, all with the
    /// centre-of-mass velocity `v`. For one state this is
    /// `sum_{i in s} (1/2) m_i |v_i - V|^2 = E_s - P_s.V + (1/2) M_s V^2`;
    /// the expansion is linear in `E_s` and `P_s`, so it sums.
    #[inline(always)]
    fn peculiar(
        &self,
        energy: [f64; 2],
        momentum: [[f64; 2]; 2],
        count: f64,
        v: [f64; 2],
    ) -> [f64; 2] {
        let v2 = v[0] * v[0] + v[1] * v[1];
        [A, B].map(|s| {
            energy[s] - (momentum[s][0] * v[0] + momentum[s][1] * v[1])
                + count * 0.5 * self.species_mass[s] * v2
        })
    }

    /// `count` collisions of uniformly drawn pairs. The energy changes
    /// accumulate in two registers (total, and species b through its 0/1
    /// weight) rather than an indexed array, and so do their running sums.
    fn collide_uniform_pairs(&mut self, count: u64, rng: &mut ReplicaRng) -> CollisionSums {
        let (mut de_total, mut de_b) = (0.0, 0.0);
        let (mut sum_de_total, mut sum_de_b) = (0.0, 0.0);
        let (mut dp_b, mut sum_dp_b) = ([0.0; 2], [0.0; 2]);
        let m = self.particles.len();
        for _ in 0..count {
            let (i, j) = uniform_pair(m, rng);
            let b = impact_parameter(rng);
            let (de_i, de_j, impulse) = collide(&mut self.particles, self.one_plus_eta, i, j, b);
            let (b_i, b_j) = (self.particles[i].is_b, self.particles[j].is_b);
            de_total += de_i + de_j;
            de_b += b_i * de_i + b_j * de_j;
            // j gains the impulse and i loses it: b's momentum changes only
            // in a collision across the species, by +-1 times the impulse.
            let w = b_j - b_i;
            dp_b[0] += w * impulse[0];
            dp_b[1] += w * impulse[1];
            sum_de_total += de_total;
            sum_de_b += de_b;
            sum_dp_b[0] += dp_b[0];
            sum_dp_b[1] += dp_b[1];
        }
        CollisionSums {
            de: [de_total - de_b, de_b],
            sum_de: [sum_de_total - sum_de_b, sum_de_b],
            dp_b,
            sum_dp_b,
        }
    }

    fn collide_speed_weighted_pairs(&mut self, count: u64, rng: &mut ReplicaRng) -> CollisionSums {
        let mut sums = CollisionSums::default();
        for _ in 0..count {
            let (i, j) = self.speed_weighted_pair(rng);
            let b = impact_parameter(rng);
            let (de_i, de_j, impulse) = collide(&mut self.particles, self.one_plus_eta, i, j, b);
            sums.de[self.species(i)] += de_i;
            sums.de[self.species(j)] += de_j;
            let w = self.particles[j].is_b - self.particles[i].is_b;
            sums.dp_b = [sums.dp_b[0] + w * impulse[0], sums.dp_b[1] + w * impulse[1]];
            sums.sum_de = [sums.sum_de[A] + sums.de[A], sums.sum_de[B] + sums.de[B]];
            sums.sum_dp_b = [
                sums.sum_dp_b[0] + sums.dp_b[0],
                sums.sum_dp_b[1] + sums.dp_b[1],
            ];
        }
        sums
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

    /// One step: the collisions, then the heatings, with the samples of the
    /// step taken on the way. Afterwards `energy` is the after-heating
    /// sample.
    pub(super) fn step(
        &mut self,
        model: &RandomCollisionModel,
        rng: &mut ReplicaRng,
    ) -> StepSample {
        let (energy0, momentum0) = (self.energy, self.momentum);
        let sums = match model.selection {
            PairSelection::Uniform => self.collide_uniform_pairs(model.collisions_per_step, rng),
            PairSelection::RelativeSpeed => {
                self.collide_speed_weighted_pairs(model.collisions_per_step, rng)
            }
        };
        self.energy[A] += sums.de[A];
        self.energy[B] += sums.de[B];
        for k in 0..2 {
            self.momentum[A][k] -= sums.dp_b[k];
            self.momentum[B][k] += sums.dp_b[k];
        }
        let before_heating = self.energy;
        // The collisions' share of the event sums: C states, all with the
        // step's starting centre-of-mass velocity (collisions conserve it).
        let c = model.collisions_per_step as f64;
        let mut event_sum = [A, B].map(|s| c * energy0[s] + sums.sum_de[s]);
        let momentum_sum = [
            [0, 1].map(|k| c * momentum0[A][k] - sums.sum_dp_b[k]),
            [0, 1].map(|k| c * momentum0[B][k] + sums.sum_dp_b[k]),
        ];
        let v0 = self.centre_of_mass_velocity(momentum0);
        let mut peculiar_sum = self.peculiar(event_sum, momentum_sum, c, v0);
        for _ in 0..model.heatings_per_step {
            let i = rng.random_range(0..2 * self.n);
            self.heat(i, rng);
            let v = self.centre_of_mass_velocity(self.momentum);
            let pec = self.peculiar(self.energy, self.momentum, 1.0, v);
            for s in [A, B] {
                event_sum[s] += self.energy[s];
                peculiar_sum[s] += pec[s];
            }
        }
        self.events_since_resync += model.collisions_per_step + model.heatings_per_step;
        if self.events_since_resync >= RESYNC_EVENTS {
            self.resync();
        }
        StepSample {
            before_heating,
            event_sum,
            peculiar_sum,
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::models::Mixture;
    use crate::seeds;

    pub(in crate::models::random_collision) fn model(
        eta: f64,
        selection: PairSelection,
    ) -> RandomCollisionModel {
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
        let vj0 = sys.particles[j].v;
        let (de_i, de_j, impulse) = collide(&mut sys.particles, 1.8, i, j, b);
        let p1 = momentum(&sys);
        assert!((p0[0] - p1[0]).abs() < 1e-13 && (p0[1] - p1[1]).abs() < 1e-13);
        for k in 0..2 {
            let gained = 5.0 * (sys.particles[j].v[k] - vj0[k]);
            assert!(
                (gained - impulse[k]).abs() < 1e-13,
                "{gained} vs {impulse:?}"
            );
        }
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
            let (running, running_p) = (sys.energy, sys.momentum);
            sys.resync();
            // Momenta are sums of both signs: compare on the scale of one
            // particle's, sqrt(m E) with m E = 25 for b.
            for s in [A, B] {
                assert!((running[s] - sys.energy[s]).abs() < 1e-10 * sys.energy[s]);
                for (p, exact) in running_p[s].iter().zip(sys.momentum[s]) {
                    assert!((p - exact).abs() < 1e-10 * 5.0);
                }
            }
        }
    }

    /// The species energies and peculiar energies of `sys`, from scratch.
    fn energies_from_velocities(sys: &System) -> ([f64; 2], [f64; 2]) {
        let (mut e, mut p, mut mass) = ([0.0; 2], [0.0; 2], 0.0);
        for q in &sys.particles {
            p[0] += q.mass * q.v[0];
            p[1] += q.mass * q.v[1];
            mass += q.mass;
        }
        let v = [p[0] / mass, p[1] / mass];
        let mut pec = [0.0; 2];
        for (i, q) in sys.particles.iter().enumerate() {
            let s = sys.species(i);
            e[s] += q.kinetic();
            let u = [q.v[0] - v[0], q.v[1] - v[1]];
            pec[s] += 0.5 * q.mass * (u[0] * u[0] + u[1] * u[1]);
        }
        (e, pec)
    }

    /// The four phases of `run`, against a brute-force replay of the same
    /// draws: collisions one at a time (the per-collision draws do not
    /// depend on the count asked for), energies recomputed from the
    /// velocities after every event.
    #[test]
    fn phase_samples_match_a_brute_force_replay() {
        for sel in [PairSelection::Uniform, PairSelection::RelativeSpeed] {
            let m = model(0.8, sel);
            let (warm, steps) = (20, 300);
            let fast = m.run(warm, steps, &mut seeds::rng(5, &[]));
            let mut rng = seeds::rng(5, &[]);
            let mut sys = System::new(&m, &mut rng);
            for _ in 0..warm {
                sys.step(&m, &mut rng);
            }
            let (mut after, mut before, mut events, mut peculiar) =
                ([0.0; 2], [0.0; 2], [0.0; 2], [0.0; 2]);
            let add = |acc: &mut [f64; 2], x: [f64; 2]| {
                acc[A] += x[A];
                acc[B] += x[B];
            };
            for _ in 0..steps {
                for _ in 0..m.collisions_per_step {
                    match sel {
                        PairSelection::Uniform => sys.collide_uniform_pairs(1, &mut rng),
                        PairSelection::RelativeSpeed => {
                            sys.collide_speed_weighted_pairs(1, &mut rng)
                        }
                    };
                    let (e, pec) = energies_from_velocities(&sys);
                    add(&mut events, e);
                    add(&mut peculiar, pec);
                }
                add(&mut before, energies_from_velocities(&sys).0);
                for _ in 0..m.heatings_per_step {
                    let i = rng.random_range(0..2 * sys.n);
                    sys.heat(i, &mut rng);
                    let (e, pec) = energies_from_velocities(&sys);
                    add(&mut events, e);
                    add(&mut peculiar, pec);
                }
                add(&mut after, energies_from_velocities(&sys).0);
            }
            let norm = (steps * m.n_per_species as u64) as f64;
            let event_norm = norm * (m.collisions_per_step + m.heatings_per_step) as f64;
            let close = |fast: [f64; 2], slow: [f64; 2], norm: f64, what: &str| {
                for s in [A, B] {
                    let slow = slow[s] / norm;
                    assert!(
                        (fast[s] / slow - 1.0).abs() < 1e-10,
                        "{sel:?} {what}: {fast:?} vs {slow}"
                    );
                }
            };
            close(fast.mean_energy, after, norm, "after heating");
            close(fast.before_heating, before, norm, "before heating");
            close(fast.event_average, events, event_norm, "event average");
            close(fast.peculiar, peculiar, event_norm, "peculiar");
            // The centre-of-mass share is positive and lies in both species.
            for s in [A, B] {
                assert!(
                    fast.peculiar[s] < fast.event_average[s],
                    "{sel:?}: {fast:?}"
                );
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
}
