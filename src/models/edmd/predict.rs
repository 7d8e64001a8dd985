//! Event prediction: disc-disc contact, wall contact and cell-boundary times.

/// Time until two discs at separation `r` (= r_i - r_j, minimum image) with
/// relative velocity `v` (= v_i - v_j) touch at distance `d`, or `None`.
///
/// Only approaching pairs (`r.v < 0`) collide. The root is the smaller one of
/// `|r + v t| = d`, written as `t = c / (-b + sqrt(b^2 - v^2 c))` with
/// `b = r.v`, `c = r^2 - d^2`: both terms of the denominator are positive, so
/// there is no cancellation when the discs are close. An overlapping
/// approaching pair (`c < 0`, from round-off) collides at once (`t = 0`).
#[inline]
pub fn pair_time(r: [f64; 2], v: [f64; 2], d: f64) -> Option<f64> {
    let b = r[0] * v[0] + r[1] * v[1];
    if b >= 0.0 {
        return None;
    }
    let c = r[0] * r[0] + r[1] * r[1] - d * d;
    if c <= 0.0 {
        return Some(0.0);
    }
    let vv = v[0] * v[0] + v[1] * v[1];
    let disc = b * b - vv * c;
    if disc < 0.0 {
        return None;
    }
    Some(c / (-b + disc.sqrt()))
}

/// Time until a coordinate at `x` moving with `v` reaches `lo` (moving
/// down) or `hi` (moving up), with the side reached (0 = lo, 1 = hi).
/// Already past the boundary while moving out gives 0.
#[inline]
pub fn exit_time(x: f64, v: f64, lo: f64, hi: f64) -> Option<(f64, usize)> {
    if v > 0.0 {
        Some((((hi - x) / v).max(0.0), 1))
    } else if v < 0.0 {
        Some((((lo - x) / v).max(0.0), 0))
    } else {
        None
    }
}

/// Minimum image of `dx` in a periodic length `l`.
#[inline]
pub fn minimum_image(dx: f64, l: f64) -> f64 {
    dx - l * (dx / l).round()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_on_pair() {
        // Centres 3 apart closing at speed 2: contact at distance 1 after 1.
        let t = pair_time([3.0, 0.0], [-2.0, 0.0], 1.0).unwrap();
        assert!((t - 1.0).abs() < 1e-15);
    }

    #[test]
    fn receding_and_missing_pairs_never_collide() {
        assert_eq!(pair_time([3.0, 0.0], [2.0, 0.0], 1.0), None);
        assert_eq!(pair_time([3.0, 2.0], [-1.0, 0.0], 1.0), None);
    }

    #[test]
    fn overlap_rules() {
        // Overlapping from round-off and approaching: at once.
        assert_eq!(pair_time([1.0 - 1e-12, 0.0], [-1.0, 0.0], 1.0), Some(0.0));
        // Overlapping and receding: ignored.
        assert_eq!(pair_time([1.0 - 1e-12, 0.0], [1.0, 0.0], 1.0), None);
    }

    #[test]
    fn grazing_root_is_accurate_without_cancellation() {
        // Nearly touching, fast approach: the textbook (-b - sqrt)/v^2 form
        // loses all digits here; the product form keeps them.
        let gap = 1e-10;
        let v = 1e6;
        let t = pair_time([1.0 + gap, 0.0], [-v, 0.0], 1.0).unwrap();
        let exact = gap / v;
        assert!(((t - exact) / exact).abs() < 1e-6, "{t} vs {exact}");
    }

    #[test]
    fn exit_times() {
        assert_eq!(exit_time(0.5, 1.0, 0.0, 2.0), Some((1.5, 1)));
        assert_eq!(exit_time(0.5, -0.5, 0.0, 2.0), Some((1.0, 0)));
        assert_eq!(exit_time(0.5, 0.0, 0.0, 2.0), None);
        assert_eq!(exit_time(2.1, 1.0, 0.0, 2.0), Some((0.0, 1)));
        assert!((minimum_image(47.0, 48.0) + 1.0).abs() < 1e-15);
    }
}
