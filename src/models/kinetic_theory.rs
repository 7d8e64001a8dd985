//! Kinetic theory of smooth inelastic hard discs in 2D: the closed forms the
//! `validation` target holds the engines to (CONVENTIONS.md, "Independent
//! checks"). Every species has the same diameter `d`.
//!
//! Temperatures are the mean kinetic energy per disc, `T_i = <m_i |v|^2/2>`
//! (CONVENTIONS.md, "Units and parameters"); in 2D this is the usual
//! `k_B T`, so the velocity components of a Maxwellian at `T_i` have
//! variance `T_i/m_i`.
//!
//! # Collision frequency and cooling rate of a binary mixture
//!
//! A disc of species `i` meets discs of species `j` at the rate (per disc)
//! `n_j chi d |g| (1/|g|) \int dθ |g.σ| Θ(-g.σ) = 2 n_j chi d |g|`, with `g` the
//! relative velocity, `σ` the unit vector along the line of centres at
//! contact (over the half circle of approach) and `chi` the pair
//! distribution at contact (the Enskog factor; equal sizes give one `chi`
//! for every pair). For Maxwellians at `T_i`, `T_j` the components of `g`
//! are Gaussian with variance `s_ij^2 = T_i/m_i + T_j/m_j`, so `|g|` is
//! Rayleigh with `<|g|> = s_ij sqrt(pi/2)`, `<|g|^3> = 3 s_ij^3 sqrt(pi/2)`,
//! and the Enskog frequency is
//!
//! `omega_i = sum_j n_j chi d sqrt(2 pi (T_i/m_i + T_j/m_j))` ([`enskog_collision_frequency`]).
//!
//! Energy change of the `i` disc in one collision with normal `n`
//! (`g.n > 0` in the convention of model 2; the rule is even in `n`):
//! `v_i' = v_i - (1+eta) mu_j (g.n) n`, `mu_j = m_j/(m_i+m_j)`. Writing
//! `v_i = V + mu_j g` with `V` the centre-of-mass velocity,
//!
//! `dE_i = (m_i/2)(1+eta)^2 mu_j^2 (g.n)^2 - m_i (1+eta) mu_j (g.n) [mu_j (g.n) + V.n]`.
//!
//! `V` and `g` are correlated when `T_i != T_j`: per component
//! `Cov(V, g) = (T_i - T_j)/(m_i + m_j)`, so `E[V | g] = c g` with
//! `c = (T_i - T_j)/((m_i+m_j) s_ij^2)`. The collision rate and the normal
//! depend on `g` only, hence `E[V.n | g, n] = c (g.n)` and
//!
//! `E[dE_i | g, n] = c_ij (g.n)^2`,
//! `c_ij = (1+eta)^2 mu_j^2 m_i/2 - (1+eta) mu_j m_i (mu_j + c)`.
//!
//! Weighting by the rate, `\int dθ |g.σ|^3 = (4/3)|g|^3` over the half circle,
//! so `dT_i/dt = sum_j n_j chi d (4/3) <|g|^3> c_ij = sum_j n_j chi d 2 sqrt(2 pi) s_ij^3 c_ij`,
//! and with `m_i s_ij^2 / T_i = 1 + m_i T_j/(m_j T_i)` the cooling rate
//! `zeta_i = -(1/T_i) dT_i/dt` becomes ([`cooling_rate`])
//!
//! `zeta_i = 2 sqrt(2 pi) chi d sum_j n_j mu_j (1+eta) s_ij [1 - (mu_j/2)(1+eta)(1 + m_i T_j/(m_j T_i))]`,
//!
//! the Maxwellian (first Sonine) approximation of Garzó and Dufty, Phys.
//! Rev. E 60, 5706 (1999), at `d = 2` and equal diameters. One species
//! (`m_i = m_j`, `T_i = T_j`) gives Haff's `zeta0 = (1 - eta^2) n d chi
//! sqrt(pi T/m)` ([`haff_zeta0`]); `eta = 1` and `T_i = T_j` give
//! `zeta_i = 0` (the bracket is `1 - mu_j - mu_i = 0`).
//!
//! # The homogeneous cooling state
//!
//! Both temperatures fall, and their ratio `gamma = T_a/T_b` is fixed when
//! both species cool at the same rate, `zeta_a(gamma) = zeta_b(gamma)`
//! ([`hcs_gamma`], solved numerically). Each `zeta_i` is homogeneous of
//! degree 1/2 in `(T_a, T_b)`, and `chi d` is a common factor, so the root
//! depends only on the masses, the density ratio and `eta`.
//!
//! The approximation leaves out the cumulants of the cooling state's
//! velocity distributions. For `m_b/m_a = 5`, `n_a = n_b` it gives 0.9637
//! at `eta = 0.98` and 0.8779 at 0.93, where DSMC of the Boltzmann equation
//! (the `validation` target) finds `gamma` about 0.2% and 1% higher.

/// Henderson's contact value of the pair distribution of hard discs at
/// area fraction `phi`: `chi = (1 - 7 phi/16)/(1 - phi)^2`.
pub(crate) fn henderson_chi(phi: f64) -> f64 {
    (1.0 - 7.0 * phi / 16.0) / (1.0 - phi).powi(2)
}

/// The Enskog mean free path `lambda = 1/(2 sqrt 2 n d chi)` of discs of
/// diameter `d` at number density `n` (all species) and contact value `chi`.
pub(crate) fn mean_free_path(n: f64, d: f64, chi: f64) -> f64 {
    1.0 / (2.0 * std::f64::consts::SQRT_2 * n * d * chi)
}

/// A homogeneous binary mixture of discs of one diameter: what the rates
/// below need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Mixture2d {
    /// Number densities `[n_a, n_b]` (discs per unit area).
    pub density: [f64; 2],
    /// Masses `[m_a, m_b]`.
    pub mass: [f64; 2],
    /// Disc diameter.
    pub diameter: f64,
    /// Pair distribution at contact (the same for every pair).
    pub chi: f64,
    /// Normal restitution of every pair.
    pub eta: f64,
}

impl Mixture2d {
    /// `s_ij^2 = T_i/m_i + T_j/m_j`, the variance of a component of `g`.
    fn s2(&self, i: usize, j: usize, t: [f64; 2]) -> f64 {
        t[i] / self.mass[i] + t[j] / self.mass[j]
    }
}

/// The Enskog collision frequency of a disc of species `i` (collisions it
/// suffers per unit time) for Maxwellians at temperatures `t`:
/// `omega_i = sum_j n_j chi d sqrt(2 pi (T_i/m_i + T_j/m_j))`.
pub(crate) fn enskog_collision_frequency(mix: &Mixture2d, i: usize, t: [f64; 2]) -> f64 {
    (0..2)
        .map(|j| {
            mix.density[j]
                * mix.chi
                * mix.diameter
                * (2.0 * std::f64::consts::PI * mix.s2(i, j, t)).sqrt()
        })
        .sum()
}

/// The cooling rate `zeta_i = -(1/T_i) dT_i/dt` of species `i` in the
/// Maxwellian approximation (module documentation):
/// `2 sqrt(2 pi) chi d sum_j n_j mu_j (1+eta) s_ij [1 - (mu_j/2)(1+eta)(1 + m_i T_j/(m_j T_i))]`.
pub(crate) fn cooling_rate(mix: &Mixture2d, i: usize, t: [f64; 2]) -> f64 {
    let m = mix.mass;
    let e1 = 1.0 + mix.eta;
    let sum: f64 = (0..2)
        .map(|j| {
            let mu_j = m[j] / (m[i] + m[j]);
            let bracket = 1.0 - 0.5 * mu_j * e1 * (1.0 + m[i] * t[j] / (m[j] * t[i]));
            mix.density[j] * mu_j * e1 * mix.s2(i, j, t).sqrt() * bracket
        })
        .sum();
    2.0 * (2.0 * std::f64::consts::PI).sqrt() * mix.chi * mix.diameter * sum
}

/// Haff's cooling rate of a one-species gas at temperature `t0`:
/// `zeta0 = (1 - eta^2) n d chi sqrt(pi t0/m)`, so that
/// `T(t) = t0/(1 + zeta0 t/2)^2` ([`haff_temperature`]).
pub(crate) fn haff_zeta0(eta: f64, n: f64, d: f64, chi: f64, t0: f64, m: f64) -> f64 {
    (1.0 - eta * eta) * n * d * chi * (std::f64::consts::PI * t0 / m).sqrt()
}

/// Haff's law in 2D: `T(t) = t0/(1 + zeta0 t/2)^2`.
pub(crate) fn haff_temperature(t: f64, t0: f64, zeta0: f64) -> f64 {
    t0 / (1.0 + 0.5 * zeta0 * t).powi(2)
}

/// The homogeneous-cooling temperature ratio `gamma = T_a/T_b`: the root of
/// `zeta_a = zeta_b` ([`cooling_rate`]), found by bisection in `ln gamma`.
///
/// The difference `zeta_a - zeta_b` tends to `-inf` as `gamma -> 0` (the
/// cold species is heated by the other) and to `+inf` as `gamma -> inf`;
/// the root is bracketed in `[1e-6, 1e6]`, and `None` is returned if the
/// bracket does not change sign (parameters outside any physical range).
pub(crate) fn hcs_gamma(mix: &Mixture2d) -> Option<f64> {
    let f = |ln_g: f64| {
        let t = [ln_g.exp(), 1.0];
        cooling_rate(mix, 0, t) - cooling_rate(mix, 1, t)
    };
    let (mut lo, mut hi) = (
        -6.0 * std::f64::consts::LN_10,
        6.0 * std::f64::consts::LN_10,
    );
    // NaN (parameters outside any physical range) fails the test too.
    let bracketed = f(lo) < 0.0 && f(hi) > 0.0;
    if !bracketed {
        return None;
    }
    // 100 halvings of a bracket 28 wide reach below the spacing of f64.
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        let fm = f(mid);
        if fm == 0.0 {
            return Some(mid.exp());
        }
        if fm < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((0.5 * (lo + hi)).exp())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeds;
    use rand::RngExt;
    use rand_distr::StandardNormal;

    fn paper_mixture(eta: f64) -> Mixture2d {
        Mixture2d {
            density: [0.5, 0.5],
            mass: [1.0, 5.0],
            diameter: 1.0,
            chi: 1.0,
            eta,
        }
    }

    #[test]
    fn garzo_dufty_gamma_at_the_quoted_points() {
        // m_b/m_a = 5, n_a = n_b: 0.878 at eta = 0.93 and 0.964 at 0.98
        // (CONVENTIONS.md, "Independent checks").
        let g93 = hcs_gamma(&paper_mixture(0.93)).unwrap();
        let g98 = hcs_gamma(&paper_mixture(0.98)).unwrap();
        assert!((g93 - 0.878).abs() < 5e-4, "{g93}");
        assert!((g98 - 0.964).abs() < 5e-4, "{g98}");
        // The root is a root, and the rates are positive there.
        for (eta, g) in [(0.93, g93), (0.98, g98)] {
            let m = paper_mixture(eta);
            let (za, zb) = (cooling_rate(&m, 0, [g, 1.0]), cooling_rate(&m, 1, [g, 1.0]));
            assert!(za > 0.0 && ((za - zb) / za).abs() < 1e-12, "{za} {zb}");
        }
    }

    #[test]
    fn limits_equal_masses_elastic_and_density_independence() {
        // Equal masses: no species is special, gamma = 1 at any eta.
        let mut m = paper_mixture(0.8);
        m.mass = [2.0, 2.0];
        assert!((hcs_gamma(&m).unwrap() - 1.0).abs() < 1e-12);
        // Elastic: equipartition, and no cooling at T_a = T_b.
        let m = paper_mixture(1.0);
        assert!((hcs_gamma(&m).unwrap() - 1.0).abs() < 1e-12);
        assert!(cooling_rate(&m, 0, [1.0, 1.0]).abs() < 1e-14);
        // chi, d and the overall density scale both rates alike.
        let mut dense = paper_mixture(0.93);
        dense.chi = 1.7;
        dense.density = [3.0, 3.0];
        dense.diameter = 0.5;
        let g = hcs_gamma(&paper_mixture(0.93)).unwrap();
        assert!((hcs_gamma(&dense).unwrap() - g).abs() < 1e-12);
    }

    #[test]
    fn one_species_cools_at_haffs_rate() {
        let (eta, n, chi, t, mass) = (0.9, 0.12, 1.18, 2.5, 3.0);
        let m = Mixture2d {
            density: [0.3 * n, 0.7 * n],
            mass: [mass, mass],
            diameter: 1.0,
            chi,
            eta,
        };
        let haff = haff_zeta0(eta, n, 1.0, chi, t, mass);
        for i in 0..2 {
            let z = cooling_rate(&m, i, [t, t]);
            assert!((z / haff - 1.0).abs() < 1e-12, "{z} vs {haff}");
        }
        assert!((haff_temperature(2.0 / haff, t, haff) - t / 4.0).abs() < 1e-12);
    }

    #[test]
    fn henderson_and_mean_free_path_at_the_paper_density() {
        let chi = henderson_chi(0.1);
        assert!((chi - 0.95625 / 0.81).abs() < 1e-15);
        let n = 0.1 / std::f64::consts::FRAC_PI_4;
        assert!((mean_free_path(n, 1.0, chi) - 2.353).abs() < 1e-3);
    }

    /// The closed forms against a direct Monte Carlo average of the
    /// collision rule: Gaussian velocities at unequal temperatures, each
    /// pair weighted by its rate `2|g|` and its normal drawn with the
    /// density `cos θ / 2` of the hard-disc kernel (the impact parameter
    /// of model 2, `θ = asin b`, `b ~ U(-1, 1)`). This checks the
    /// derivation of `c_ij` (the centre-of-mass correlation included)
    /// independently of the algebra.
    #[test]
    fn rates_match_a_monte_carlo_average_of_the_collision_rule() {
        let mix = Mixture2d {
            density: [1.0, 1.0],
            mass: [1.0, 5.0],
            diameter: 1.0,
            chi: 1.0,
            eta: 0.7,
        };
        let t = [0.6, 1.3];
        let mut rng = seeds::rng(20, &[]);
        let samples = 400_000;
        let mut rate = [[0.0; 2]; 2];
        let mut de = [[0.0; 2]; 2];
        let mut de2 = [[0.0; 2]; 2];
        for _ in 0..samples {
            for i in 0..2 {
                for j in 0..2 {
                    let draw = |s: usize, rng: &mut seeds::ReplicaRng| {
                        let sd = (t[s] / mix.mass[s]).sqrt();
                        [
                            sd * rng.sample::<f64, _>(StandardNormal),
                            sd * rng.sample::<f64, _>(StandardNormal),
                        ]
                    };
                    let (vi, vj) = (draw(i, &mut rng), draw(j, &mut rng));
                    let g = [vi[0] - vj[0], vi[1] - vj[1]];
                    let speed = g[0].hypot(g[1]);
                    let b = 2.0 * rng.random::<f64>() - 1.0;
                    let c = (1.0 - b * b).sqrt();
                    // n: g-hat rotated by asin b, so g.n = |g| c.
                    let n = [(c * g[0] - b * g[1]) / speed, (b * g[0] + c * g[1]) / speed];
                    let gn = speed * c;
                    let k = (1.0 + mix.eta) * mix.mass[j] / (mix.mass[i] + mix.mass[j]) * gn;
                    let vi1 = [vi[0] - k * n[0], vi[1] - k * n[1]];
                    let d_e = 0.5
                        * mix.mass[i]
                        * (vi1[0] * vi1[0] + vi1[1] * vi1[1] - vi[0] * vi[0] - vi[1] * vi[1]);
                    let w = 2.0 * speed;
                    rate[i][j] += w;
                    de[i][j] += w * d_e;
                    de2[i][j] += (w * d_e).powi(2);
                }
            }
        }
        let n = samples as f64;
        for i in 0..2 {
            let mut dtdt = 0.0;
            let mut var = 0.0;
            for j in 0..2 {
                let omega = mix.density[j] * rate[i][j] / n;
                let one = Mixture2d {
                    density: [
                        if j == 0 { mix.density[0] } else { 0.0 },
                        if j == 1 { mix.density[1] } else { 0.0 },
                    ],
                    ..mix
                };
                let want = enskog_collision_frequency(&one, i, t);
                // Rayleigh: var(2|g|) = 4 s^2 (2 - pi/2); error well below 0.5%.
                assert!((omega / want - 1.0).abs() < 5e-3, "omega {i}{j}");
                let mean = de[i][j] / n;
                dtdt += mix.density[j] * mean;
                var += mix.density[j].powi(2) * (de2[i][j] / n - mean * mean) / n;
            }
            let zeta = cooling_rate(&mix, i, t);
            let z = (-dtdt / t[i] - zeta) / (var.sqrt() / t[i]);
            assert!(
                z.abs() < 4.0,
                "species {i}: MC {} vs {zeta} (z = {z})",
                -dtdt / t[i]
            );
        }
    }
}
