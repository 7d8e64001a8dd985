//! Thermal walls at z = 0 and z = Lz (CONVENTIONS.md, "Thermal walls").

use crate::seeds::ReplicaRng;
use rand::RngExt;
use rand_distr::StandardNormal;

/// The form of the thermal wall. Its scene-file spelling, `name`, is read
/// and written by `scene::wall_kind`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallKind {
    /// The paper's: v_x ~ N(0, s^2) and v_z = |N(0, s^2)| into the box.
    Gaussian,
    /// Flux-weighted: v_x ~ N(0, s^2), v_z Rayleigh with scale s. The only
    /// form with detailed balance (exact equilibrium when eta = 1, E_a = E_b).
    Maxwell,
}

impl WallKind {
    /// The mean kinetic energy of a disc leaving the wall, in units of its
    /// species' heating energy E_s: with per-component variance s^2 = 2E_s/m_s,
    /// (m/2)(s^2 + <v_z^2>) is 2 E_s for the gaussian wall (<v_z^2> = s^2)
    /// and 3 E_s for the flux-weighted one (<v_z^2> = 2 s^2).
    pub fn emission_energy_over_heating(self) -> f64 {
        match self {
            Self::Gaussian => 2.0,
            Self::Maxwell => 3.0,
        }
    }

    /// The scene-file name of the form.
    pub fn name(self) -> &'static str {
        match self {
            Self::Gaussian => "gaussian",
            Self::Maxwell => "maxwell",
        }
    }
}

/// One of the two walls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum WallSide {
    /// At z = 0. Its discriminant, 0, is the wall's number in
    /// [`super::state::Disc::last_wall`].
    Bottom = 0,
    /// At z = Lz: number 1.
    Top = 1,
}

impl WallSide {
    /// The wall a disc moving up (`up`) or down reaches.
    #[inline(always)]
    pub fn ahead(up: bool) -> Self {
        if up { Self::Top } else { Self::Bottom }
    }

    /// The wall's number, as [`super::state::Disc::last_wall`] keeps it.
    #[inline(always)]
    pub fn number(self) -> i8 {
        self as i8
    }
}

/// Draws a disc's velocity leaving `wall` (moving up from the bottom, down
/// from the top), with per-component variance `s2 = 2 E_s / m_s` (the paper's
/// `<v_x^2> = 2E/m`).
pub(crate) fn draw(kind: WallKind, wall: WallSide, s2: f64, rng: &mut ReplicaRng) -> [f64; 2] {
    let s = s2.sqrt();
    let vx = s * rng.sample::<f64, _>(StandardNormal);
    let vz = match kind {
        WallKind::Gaussian => (s * rng.sample::<f64, _>(StandardNormal)).abs(),
        // Inverse CDF of the Rayleigh law; 1 - u in (0, 1] keeps ln finite.
        WallKind::Maxwell => s * (-2.0 * (1.0 - rng.random::<f64>()).ln()).sqrt(),
    };
    match wall {
        WallSide::Bottom => [vx, vz],
        WallSide::Top => [vx, -vz],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeds;

    #[test]
    fn moments_of_both_forms() {
        // Gaussian: <vz^2> = s^2; Rayleigh: <vz^2> = 2 s^2, <vz> = s sqrt(pi/2).
        let mut rng = seeds::rng(5, &[]);
        let n = 200_000;
        for (kind, vz2) in [(WallKind::Gaussian, 4.0), (WallKind::Maxwell, 8.0)] {
            let (mut sx2, mut sz2) = (0.0, 0.0);
            for k in 0..n {
                let w = WallSide::ahead(k % 2 == 1);
                let v = draw(kind, w, 4.0, &mut rng);
                assert!(if w == WallSide::Bottom {
                    v[1] >= 0.0
                } else {
                    v[1] <= 0.0
                });
                sx2 += v[0] * v[0];
                sz2 += v[1] * v[1];
            }
            // Relative standard error of a mean square ~ sqrt(2/n) = 0.003.
            assert!((sx2 / n as f64 / 4.0 - 1.0).abs() < 0.015, "{kind:?} vx");
            assert!((sz2 / n as f64 / vz2 - 1.0).abs() < 0.015, "{kind:?} vz");
        }
    }
}
