//! Event prediction: disc-disc contact, wall contact and cell-boundary times.

/// Time until two discs at separation `r` (= r_i - r_j, minimum image) with
/// relative velocity `v` (= v_i - v_j) touch at distance `d`, or infinity
/// if they never do.
///
/// Only approaching pairs (`r.v < 0`) collide. The root is the smaller one of
/// `|r + v t| = d`, written as `t = c / (-b + sqrt(b^2 - v^2 c))` with
/// `b = r.v`, `c = r^2 - d^2`: both terms of the denominator are positive, so
/// there is no cancellation when the discs are close. An overlapping
/// approaching pair (`c < 0`, from round-off) collides at once (`t = 0`).
///
/// Every case is computed and the answer selected, without branches:
/// whether a pair approaches or misses is a coin toss to the branch
/// predictor.
#[inline]
pub(crate) fn pair_time(r: [f64; 2], v: [f64; 2], d: f64) -> f64 {
    let b = r[0] * v[0] + r[1] * v[1];
    let c = r[0] * r[0] + r[1] * r[1] - d * d;
    let vv = v[0] * v[0] + v[1] * v[1];
    let disc = b * b - vv * c;
    let root = c / (-b + disc.sqrt());
    let t = if c <= 0.0 { 0.0 } else { root };
    if (b < 0.0) & (disc >= 0.0) {
        t
    } else {
        f64::INFINITY
    }
}

/// Time until a coordinate at `x` moving with `v` reaches `face`, the
/// boundary ahead of it (the caller picks it by the sign of `v`), or
/// infinity when `v = 0` or the state is not finite (NaN: never an event,
/// so a broken state cannot spin on immediate crossings). Already past the
/// face gives 0.
#[inline]
pub fn exit_time(x: f64, v: f64, face: f64) -> f64 {
    if v == 0.0 {
        f64::INFINITY
    } else {
        let t = (face - x) / v;
        if t.is_nan() {
            f64::INFINITY
        } else {
            t.max(0.0)
        }
    }
}

/// Minimum image of `dx` in a periodic length `l`.
#[inline]
pub(crate) fn minimum_image(dx: f64, l: f64) -> f64 {
    dx - l * (dx / l).round()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_on_pair() {
        // Centres 3 apart closing at speed 2: contact at distance 1 after 1.
        let t = pair_time([3.0, 0.0], [-2.0, 0.0], 1.0);
        assert!((t - 1.0).abs() < 1e-15);
    }

    #[test]
    fn receding_and_missing_pairs_never_collide() {
        assert_eq!(pair_time([3.0, 0.0], [2.0, 0.0], 1.0), f64::INFINITY);
        assert_eq!(pair_time([3.0, 2.0], [-1.0, 0.0], 1.0), f64::INFINITY);
        // Same disc (r = v = 0): not approaching.
        assert_eq!(pair_time([0.0, 0.0], [0.0, 0.0], 1.0), f64::INFINITY);
    }

    #[test]
    fn overlap_rules() {
        // Overlapping from round-off and approaching: at once.
        assert_eq!(pair_time([1.0 - 1e-12, 0.0], [-1.0, 0.0], 1.0), 0.0);
        // Overlapping and receding: ignored.
        assert_eq!(
            pair_time([1.0 - 1e-12, 0.0], [1.0, 0.0], 1.0),
            f64::INFINITY
        );
    }

    #[test]
    fn grazing_root_is_accurate_without_cancellation() {
        // Nearly touching, fast approach: the textbook (-b - sqrt)/v^2 form
        // loses all digits here; the product form keeps them.
        let gap = 1e-10;
        let v = 1e6;
        let t = pair_time([1.0 + gap, 0.0], [-v, 0.0], 1.0);
        let exact = gap / v;
        assert!(((t - exact) / exact).abs() < 1e-6, "{t} vs {exact}");
    }

    #[test]
    fn exit_times() {
        assert_eq!(exit_time(0.5, 1.0, 2.0), 1.5);
        assert_eq!(exit_time(0.5, -0.5, 0.0), 1.0);
        assert_eq!(exit_time(0.5, 0.0, 2.0), f64::INFINITY);
        assert_eq!(exit_time(0.5, -0.0, 0.0), f64::INFINITY);
        assert_eq!(exit_time(2.1, 1.0, 2.0), 0.0);
        assert_eq!(exit_time(f64::NAN, 1.0, 2.0), f64::INFINITY);
        assert_eq!(exit_time(0.5, f64::NAN, 2.0), f64::INFINITY);
        assert!((minimum_image(47.0, 48.0) + 1.0).abs() < 1e-15);
    }
}
