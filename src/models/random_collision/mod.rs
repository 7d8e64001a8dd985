//! Model 2: the random-collision model without space, after van Zon and
//! MacKintosh (CONVENTIONS.md, "Model 2: random-collision model"; the symbols of Fig. 4).
//!
//! `2N` particles with 2D velocities. One step: `C` collisions of random
//! pairs with a uniform impact parameter, then `H` heatings (a particle's
//! velocity redrawn from its species' Gaussian). `q_avg = 2C/H`.
//!
//! The species energies are sampled in four phases (CONVENTIONS.md, "Model 2
//! sampling phase and the one-step recursion"): after each step's heatings,
//! before them, averaged over every event of the step, and the same event
//! average of the energies in the centre-of-mass frame of all `2N`
//! particles. The last three are running sums beside the first that draw
//! nothing, so the random stream and the after-heating averages do not
//! depend on them.
//!
//! The model, its parameters and its time averages are here; the particle
//! system one replica steps, with its collision rule and running sums, is
//! `system`.

mod system;

use super::mixture::{A, B, Mixture};
use crate::seeds::ReplicaRng;
use system::System;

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

/// Mean of cos^2 of the impact angle for b ~ U(-1, 1): a collision changes
/// the mean energies by this fraction of the head-on change along `g`, the
/// factor between `q_avg` and the effective collision number of the large-N
/// closure (CONVENTIONS.md, "Model 2: random-collision model").
pub const MEAN_COS2_IMPACT: f64 = 2.0 / 3.0;

/// Time averages of one replica: the mean kinetic energy per particle of
/// each species `[a, b]`, in each sampling phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyAverages {
    /// Sampled once per step, right after the step's heatings.
    pub mean_energy: [f64; 2],
    /// Sampled once per step, after the step's collisions and before its
    /// heatings.
    pub before_heating: [f64; 2],
    /// Sampled after every event (each collision and each heating), every
    /// event weighing the same: `C + H` samples a step.
    pub event_average: [f64; 2],
    /// As `event_average`, but of the peculiar kinetic energy: velocities
    /// taken relative to the centre-of-mass velocity of all `2N` particles
    /// (both species), `V = sum m v / sum m`. `event_average - peculiar` is
    /// the share of the centre-of-mass motion, `(1/2) m_s V^2` a particle.
    pub peculiar: [f64; 2],
    /// Collisions performed, warm-up included.
    pub collisions: u64,
}

/// The peculiar energies per particle `[a, b]` that independent, isotropic,
/// zero-mean velocities with mean energies `energy` per particle would
/// give in a system of `n_per_species` of each species, the floor of
/// `EnergyAverages::event_average - EnergyAverages::peculiar`: the
/// centre-of-mass motion's share of the energy when nothing correlates the
/// velocities. With `M = N (m_a + m_b)`, `<P_s.V> = 2 N m_s E_s / M` and
/// `<V^2> = 2 N (m_a E_a + m_b E_b) / M^2`, so a particle of species `s`
/// keeps `E_s (1 - 2 m_s/M) + m_s N (m_a E_a + m_b E_b) / M^2`; at equal
/// energies `E (1 - m_s/M)`, one degree of freedom of `2N` shared by mass.
pub fn uncorrelated_peculiar(mass: [f64; 2], n_per_species: usize, energy: [f64; 2]) -> [f64; 2] {
    let n = n_per_species as f64;
    let total = n * (mass[A] + mass[B]);
    let shared = n * (mass[A] * energy[A] + mass[B] * energy[B]) / (total * total);
    [A, B].map(|s| energy[s] * (1.0 - 2.0 * mass[s] / total) + mass[s] * shared)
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
    /// `warmup_steps` discarded, then `sample_steps` steps sampled in the
    /// four phases of [`EnergyAverages`]. Every sample is O(1) an event,
    /// from running sums that a resync refreshes every `RESYNC_EVENTS`
    /// events or so. They are not free: against the after-heating sample
    /// alone, `repro bench model2` (2N = 200) runs about 20% longer at
    /// q_avg = 100 and 10, and about 65% longer at q_avg = 1, where each
    /// step's two heatings recompute the centre-of-mass velocity and the
    /// peculiar energies and the step's fixed work is shared by only one
    /// collision.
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
        let (mut before, mut events, mut peculiar) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        for _ in 0..sample_steps {
            let sample = sys.step(self, rng);
            acc[A] += sys.energy[A];
            acc[B] += sys.energy[B];
            for s in [A, B] {
                before[s] += sample.before_heating[s];
                events[s] += sample.event_sum[s];
                peculiar[s] += sample.peculiar_sum[s];
            }
        }
        let norm = (sample_steps * self.n_per_species as u64) as f64;
        let event_norm = norm * (self.collisions_per_step + self.heatings_per_step) as f64;
        EnergyAverages {
            mean_energy: [acc[A] / norm, acc[B] / norm],
            before_heating: before.map(|e| e / norm),
            event_average: events.map(|e| e / event_norm),
            peculiar: peculiar.map(|e| e / event_norm),
            collisions: (warmup_steps + sample_steps) * self.collisions_per_step,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::system::tests::model;
    use super::*;
    use crate::seeds;
    use rand::RngExt;
    use rand_distr::StandardNormal;

    /// The floor against independent Gaussian velocities drawn directly.
    #[test]
    fn uncorrelated_peculiar_energies_match_independent_draws() {
        let (mass, energy, n): ([f64; 2], [f64; 2], usize) = ([1.0, 5.0], [0.3, 2.0], 3);
        let sigma = [A, B].map(|s| (energy[s] / mass[s]).sqrt());
        let mut rng = seeds::rng(6, &[]);
        let draws = 200_000;
        let mut sum = [0.0; 2];
        for _ in 0..draws {
            let v: Vec<[f64; 2]> = (0..2 * n)
                .map(|i| {
                    let s = usize::from(i >= n);
                    [0, 1].map(|_| sigma[s] * rng.sample::<f64, _>(StandardNormal))
                })
                .collect();
            let m = |i: usize| mass[usize::from(i >= n)];
            let total: f64 = (0..2 * n).map(m).sum();
            let cm = [0, 1].map(|k| (0..2 * n).map(|i| m(i) * v[i][k]).sum::<f64>() / total);
            for (i, vi) in v.iter().enumerate() {
                let u2 = (vi[0] - cm[0]).powi(2) + (vi[1] - cm[1]).powi(2);
                sum[usize::from(i >= n)] += 0.5 * m(i) * u2 / n as f64;
            }
        }
        let expected = uncorrelated_peculiar(mass, n, energy);
        for s in [A, B] {
            // A particle's energy has relative spread 1 (2D); 1% is > 4 SE.
            let got = sum[s] / draws as f64;
            assert!(
                (got / expected[s] - 1.0).abs() < 0.01,
                "{s}: {got} vs {expected:?}"
            );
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
