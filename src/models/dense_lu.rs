//! Dense linear systems by LU factorisation with partial pivoting (Golub and
//! Van Loan, Algorithm 3.4.1), with the pivot growth factor and the 1-norm
//! condition number that bound its forward error.
//!
//! Used to solve model 3's stationary equations independently of its closed
//! form (the stress suite); the systems there have a few hundred unknowns,
//! so an `O(n^3)` textbook solve is the right tool.

/// The matrix has a zero pivot: it is singular to working precision.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Singular {
    /// The column where elimination found no non-zero pivot.
    pub column: usize,
}

impl std::fmt::Display for Singular {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "singular matrix: no pivot in column {}", self.column)
    }
}

impl std::error::Error for Singular {}

/// `P A = L U` of a square matrix: `L` (unit diagonal) below the diagonal of
/// `lu`, `U` on and above it, `perm[k]` the row of `A` in row `k` of `P A`.
#[derive(Clone, Debug)]
pub(crate) struct Lu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
    /// `||A||_1`.
    norm_1: f64,
    /// Pivot growth `max |U_ij| / max |A_ij|`.
    growth: f64,
}

impl Lu {
    /// Factors the `n x n` row-major matrix `a`.
    pub(crate) fn factor(n: usize, mut a: Vec<f64>) -> Result<Self, Singular> {
        assert_eq!(a.len(), n * n, "an n x n matrix has n^2 entries");
        let max_abs = |m: &[f64]| m.iter().fold(0.0_f64, |acc, x| acc.max(x.abs()));
        let norm_1 = (0..n)
            .map(|j| (0..n).map(|i| a[i * n + j].abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let a_max = max_abs(&a);
        let mut perm: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let p = (k..n)
                .max_by(|&x, &y| a[x * n + k].abs().total_cmp(&a[y * n + k].abs()))
                .expect("k < n");
            if a[p * n + k] == 0.0 {
                return Err(Singular { column: k });
            }
            if p != k {
                for j in 0..n {
                    a.swap(k * n + j, p * n + j);
                }
                perm.swap(k, p);
            }
            let pivot = a[k * n + k];
            for i in k + 1..n {
                let l = a[i * n + k] / pivot;
                a[i * n + k] = l;
                for j in k + 1..n {
                    a[i * n + j] -= l * a[k * n + j];
                }
            }
        }
        let u_max = (0..n)
            .flat_map(|i| (i..n).map(move |j| (i, j)))
            .fold(0.0_f64, |acc, (i, j)| acc.max(a[i * n + j].abs()));
        Ok(Self {
            n,
            lu: a,
            perm,
            norm_1,
            growth: u_max / a_max,
        })
    }

    /// The solution of `A x = b`.
    pub(crate) fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = self.n;
        assert_eq!(b.len(), n, "right-hand side of length n");
        let mut x: Vec<f64> = self.perm.iter().map(|&p| b[p]).collect();
        for i in 0..n {
            let s: f64 = (0..i).map(|j| self.lu[i * n + j] * x[j]).sum();
            x[i] -= s;
        }
        for i in (0..n).rev() {
            let s: f64 = (i + 1..n).map(|j| self.lu[i * n + j] * x[j]).sum();
            x[i] = (x[i] - s) / self.lu[i * n + i];
        }
        x
    }

    /// Pivot growth factor `max |U| / max |A|` (1 to a few for
    /// well-behaved matrices; it enters the backward-error bound).
    pub(crate) fn growth(&self) -> f64 {
        self.growth
    }

    /// `kappa_1(A) = ||A||_1 ||A^-1||_1`, with `A^-1` formed column by column.
    pub(crate) fn condition_1(&self) -> f64 {
        let n = self.n;
        let inv_norm = (0..n)
            .map(|j| {
                let mut e = vec![0.0; n];
                e[j] = 1.0;
                self.solve(&e).iter().map(|x| x.abs()).sum::<f64>()
            })
            .fold(0.0, f64::max);
        self.norm_1 * inv_norm
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        // a[0][0] = 0 forces a row swap; exact solution (1, 2, 3).
        let a = vec![0.0, 2.0, 1.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0];
        let lu = Lu::factor(3, a).unwrap();
        let x = lu.solve(&[7.0, 6.0, 13.0]);
        for (xi, want) in x.iter().zip([1.0, 2.0, 3.0]) {
            assert!((xi - want).abs() < 1e-14, "{x:?}");
        }
    }

    #[test]
    fn condition_number_of_a_known_matrix() {
        // [[1, 1], [1, 1 + e]]: ||A||_1 = 2 + e, ||A^-1||_1 = (2 + e) / e.
        let e = 1e-6;
        let lu = Lu::factor(2, vec![1.0, 1.0, 1.0, 1.0 + e]).unwrap();
        let want = (2.0 + e) * (2.0 + e) / e;
        assert!((lu.condition_1() / want - 1.0).abs() < 1e-8);
        assert_eq!(
            Lu::factor(2, vec![1.0, 2.0, 2.0, 4.0]).unwrap_err(),
            Singular { column: 1 }
        );
    }
}
