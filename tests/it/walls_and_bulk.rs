//! The claims behind "gamma at the walls is set by the heating" and the
//! bulk estimators of the profile figures, checked on quick runs of the
//! committed scenes: the mean energy a disc leaves a wall with is its
//! exact value, gamma(q = 0) is m_a/m_b where both species leave the walls
//! with the same velocity law, and the bulk and centre gamma are the means
//! of the plotted gamma(z) over their bins (CONVENTIONS.md, "Thermal walls",
//! "Bulk and centre gamma").

use repro::output::Summary;
use repro::scene::{self, Quality};
use repro::targets::find;
use std::sync::OnceLock;

/// Standard errors an exact value may lie from its estimate: the errors
/// come from 12 replicas (Student's t with 11 degrees of freedom), and 20
/// values are checked, so a false alarm is a few percent likely at 4.
const K_SIGMA: f64 = 4.0;

/// A quick run of the committed scene of `id` with 12 replicas.
fn quick(id: &str) -> Summary {
    let root = scene::project_root();
    let path = scene::path(&root, id);
    let text = scene::read(&path).unwrap();
    let from = "quick:\n    replicas: 4\n";
    assert!(text.contains(from), "{id}: scene has no `{from}`");
    let text = text.replacen(from, "quick:\n    replicas: 12\n", 1);
    let t = find(id).unwrap();
    t.run_quiet(&path, text, Quality::Quick).unwrap().summary
}

fn fig1() -> &'static Summary {
    static S: OnceLock<Summary> = OnceLock::new();
    S.get_or_init(|| quick("fig1"))
}

fn fig3() -> &'static Summary {
    static S: OnceLock<Summary> = OnceLock::new();
    S.get_or_init(|| quick("fig3"))
}

fn get(s: &Summary, name: &str) -> (f64, f64) {
    let x = s
        .get(name)
        .unwrap_or_else(|| panic!("no statistic `{name}`"));
    (x.value, x.stderr)
}

#[test]
fn discs_leave_the_walls_with_their_exact_mean_energy() {
    let mut checked = 0;
    for s in [fig1(), fig3()] {
        for stat in &s.statistics {
            let Some(rest) = stat.name.strip_prefix("emission_energy_over_heating.") else {
                continue;
            };
            let tag = rest.split_once('.').unwrap().1;
            let (exact, _) = get(s, &format!("emission_energy_over_heating_exact.{tag}"));
            let z = (stat.value - exact) / stat.stderr;
            assert!(
                z.abs() < K_SIGMA,
                "{}: {} ± {} against the exact {exact} (z = {z:.2})",
                stat.name,
                stat.value,
                stat.stderr
            );
            checked += 1;
        }
    }
    // fig1: 2 walls x 3 cases x 2 species; fig3: 3 cases x 2 species.
    assert_eq!(checked, 18);
}

#[test]
fn gamma_at_q_0_is_the_mass_ratio_where_the_wall_laws_coincide() {
    let (g, se) = get(fig3(), "gamma_q0.ratio_5");
    let (exact, _) = get(fig3(), "gamma_q0_exact.ratio_5");
    assert_eq!(exact, 0.2);
    assert!((g - exact).abs() < K_SIGMA * se, "{g} ± {se}");
    // Only there: elsewhere the exact value does not exist.
    assert!(fig3().get("gamma_q0_exact.ratio_1").is_none());
}

#[test]
fn bulk_and_centre_gamma_are_means_of_the_plotted_profile() {
    let s = fig1();
    let (lz, bins) = (32.0, 32);
    let centre = |k: usize| (k as f64 + 0.5) * lz / bins as f64;
    for wall in ["gaussian", "maxwell"] {
        for r in [1, 5, 25] {
            let tag = format!("{wall}.ratio_{r}");
            let bin = |k: usize| get(s, &format!("gamma_z.{tag}.bin_{k}")).0;
            let mean_over = |keep: &dyn Fn(f64) -> bool| {
                let ks: Vec<usize> = (0..bins).filter(|&k| keep(centre(k))).collect();
                ks.iter().map(|&k| bin(k)).sum::<f64>() / ks.len() as f64
            };
            let bulk = mean_over(&|z| (0.25 * lz..=0.75 * lz).contains(&z));
            let mid = mean_over(&|z| (z - 0.5 * lz).abs() <= 2.0);
            let (b, _) = get(s, &format!("bulk_gamma.{tag}"));
            let (c, _) = get(s, &format!("centre_gamma.{tag}"));
            assert!((b - bulk).abs() < 1e-12, "{tag}: bulk {b} against {bulk}");
            assert!((c - mid).abs() < 1e-12, "{tag}: centre {c} against {mid}");
        }
    }
}

/// In the boxes of the height study from Lz = 64 up the heavy discs gather
/// in the central half (their share there exceeds the box's; below, at
/// E_a = E_b, the excess is about 5 standard errors of 4 replicas, short of
/// the bar, and the paper-quality run shows it), and the spread of the centre
/// gamma between the heating cases is smaller in the tallest box than in
/// the lowest (the quick summary shared with the golden test; 4 replicas,
/// so the bar is 6 standard errors).
#[test]
fn height_study_segregates_and_its_spread_falls() {
    let s = crate::common::quick_summary("height");
    let mut shares = 0;
    for st in &s.statistics {
        if st.name.starts_with("heavy_share_of_central_half.main.")
            && !st.name.contains(".lz_16.")
            && !st.name.contains(".lz_32.")
        {
            shares += 1;
            assert!(
                st.value - 0.5 > 6.0 * st.stderr,
                "{}: {} ± {}",
                st.name,
                st.value,
                st.stderr
            );
        }
    }
    assert_eq!(shares, 6, "2 heights x 3 heating cases");
    let spread = |lz: u32| {
        s.get(&format!(
            "centre_gamma_spread.main.lz_{lz}.ratio_25_minus_ratio_1"
        ))
        .unwrap()
        .estimate()
    };
    let (low, tall) = (spread(16), spread(64));
    assert!(
        low.value.abs() - tall.value.abs() > 6.0 * low.stderr.hypot(tall.stderr),
        "|spread| at Lz = 16: {low:?}, at 64: {tall:?}"
    );
}
