//! `repro run --until-se`: replicas added round after round give exactly
//! the run of the scene with the count reached, and bad input stops before
//! anything is written.
//!
//! `system` at quick quality is the cheapest target (4 replicas, under a
//! second); its largest headline error at 4 replicas is 0.035
//! (`heavy_fraction_in_central_half.48x64`).

use crate::cli::{Outcome, Scratch, bytes, repro, repro_ok};
use repro::output::Summary;
use repro::scene::overrides::{self, Override};
use repro::scene::{self, Quality};
use repro::targets::find;
use std::ffi::OsString;
use std::path::Path;

/// The committed scene of `id` with `quality.quick.replicas` set to `count`.
fn with_replicas(text: &str, count: u64) -> String {
    let set = Override::parse(&format!("quality.quick.replicas={count}")).unwrap();
    overrides::apply(text, &[set]).unwrap()
}

/// What the rounds rely on: the records of replicas `0..a` of the scene
/// with `a` replicas, followed by those of `a..r` of the scene with `r`,
/// are the records of `0..r` of the scene with `r`.
fn records_extend(id: &str, a: u64, r: u64) {
    let root = scene::project_root();
    let path = scene::path(&root, id);
    let text = scene::read(&path).unwrap();
    let target = find(id).unwrap();
    let records = |count: u64, range: std::ops::Range<u64>| {
        target
            .load(&with_replicas(&text, count), &path)
            .unwrap()
            .simulate(Quality::Quick, range, &indicatif::ProgressBar::hidden())
            .unwrap()
    };
    let mut grown = records(a, 0..a);
    grown.extend(records(r, a..r));
    assert_eq!(grown, records(r, 0..r), "{id}: {a} then {} replicas", r - a);
}

#[test]
fn replicas_added_later_are_the_replicas_of_a_larger_run() {
    records_extend("system", 2, 5);
    records_extend("fig4", 2, 3);
}

/// `repro --root <here> run system --quality quick --out <out> <extra>`.
fn run_system(out: &Path, extra: &[&str]) -> Outcome {
    let mut args: Vec<OsString> = vec![
        "--root".into(),
        scene::project_root().into(),
        "run".into(),
        "system".into(),
        "--quality".into(),
        "quick".into(),
        "--out".into(),
        out.into(),
    ];
    args.extend(extra.iter().map(OsString::from));
    repro(&args)
}

fn summary(dir: &Path) -> Summary {
    serde_yaml_ng::from_str(&String::from_utf8(bytes(dir, "system.summary.yaml")).unwrap()).unwrap()
}

/// The run `--until-se` made in `grown` is, output for output, the plain
/// run with `--set quality.quick.replicas=<its count>`; returns the count.
fn same_as_a_plain_run(s: &Scratch, grown: &Path) -> u64 {
    let count = summary(grown).replicas.unwrap();
    let plain = s.join("plain");
    let o = run_system(
        &plain,
        &["--set", &format!("quality.quick.replicas={count}")],
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
    for file in [
        "system.summary.yaml",
        "system.csv",
        "system.svg",
        "system.scene.yaml",
        "system.hash",
    ] {
        assert!(
            bytes(grown, file) == bytes(&plain, file),
            "{file} differs from the plain run with {count} replicas"
        );
    }
    assert_eq!(
        summary(grown).overrides,
        [format!("quality.quick.replicas={count}")]
    );
    count
}

#[test]
fn until_se_reaches_the_error_with_the_outputs_of_a_plain_run() {
    let s = Scratch::new("until-se");
    let out = s.join("grown");
    // Between the error at 4 replicas (0.035) and at about 8.
    let o = run_system(&out, &["--until-se", "0.025"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(
        o.stderr.contains(
            "system: 4 replicas, largest SE 0.035 (heavy_fraction_in_central_half.48x64) \
             > 0.025: running 9 replicas"
        ),
        "{}",
        o.stderr
    );
    assert!(o.stderr.contains("reached SE "), "{}", o.stderr);
    assert!(
        o.stderr.contains("<= 0.025 with 9 replicas"),
        "{}",
        o.stderr
    );
    let largest = summary(&out)
        .statistics
        .iter()
        .filter(|st| st.headline)
        .map(|st| st.stderr)
        .fold(0.0, f64::max);
    assert!(largest <= 0.025, "largest headline error {largest}");
    assert_eq!(same_as_a_plain_run(&s, &out), 9);
}

/// Two rounds of growth, then the cap: the records of every round are
/// reused, and a run the cap stops still writes its outputs and says so.
#[test]
fn until_se_stopped_by_max_replicas_writes_the_capped_run() {
    let s = Scratch::new("until-se-cap");
    let out = s.join("grown");
    let o = run_system(
        &out,
        &[
            "--until-se",
            "0.007",
            "--statistic",
            "heavy_fraction_minus*",
            "--max-replicas",
            "16",
        ],
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
    let rounds: Vec<&str> = o
        .stderr
        .lines()
        .filter(|l| l.contains(": running "))
        .collect();
    assert!(rounds.len() >= 2, "{}", o.stderr);
    assert!(
        rounds.iter().all(|l| l.contains("(heavy_fraction_minus_")),
        "{}",
        o.stderr
    );
    assert!(
        o.stderr
            .contains("stopped at --max-replicas 16: largest SE ")
            && o.stderr.contains("> 0.007 (would need about ")
            && o.stderr.contains("not reached"),
        "{}",
        o.stderr
    );
    assert_eq!(same_as_a_plain_run(&s, &out), 16);
}

/// `--until-se` input that fails with exit code 2, the message holding
/// every piece of `expected`, nothing written.
fn refused(name: &str, extra: &[&str], expected: &[&str]) {
    let s = Scratch::new(&format!("until-se-bad-{name}"));
    let out = s.join("out");
    let o = run_system(&out, extra);
    assert_eq!(o.code, 2, "{name}: {}", o.stderr);
    for e in expected {
        assert!(o.stderr.contains(e), "{name}: no `{e}` in `{}`", o.stderr);
    }
    assert!(!out.exists(), "{name}: wrote {}", out.display());
}

#[test]
fn until_se_refuses_an_error_that_is_not_finite_and_positive() {
    for x in ["0", "-0.01", "nan", "inf", "abc"] {
        refused(
            &format!("x{x}"),
            &[&format!("--until-se={x}")],
            &["--until-se", &format!("`{x}`"), "(0, inf)"],
        );
    }
}

#[test]
fn until_se_refuses_a_pattern_that_matches_no_error() {
    refused(
        "pattern",
        &["--until-se", "0.01", "--statistic", "no_such_statistic*"],
        &[
            "--statistic `no_such_statistic*`",
            "matches no statistic of system",
            "heavy_fraction_in_central_half.48x32",
        ],
    );
}

#[test]
fn until_se_refuses_a_cap_below_the_scenes_replicas() {
    refused(
        "max-below",
        &["--until-se", "0.01", "--max-replicas", "3"],
        &["--max-replicas 3", "4 replicas", "whole numbers >= 4"],
    );
}

#[test]
fn until_se_conflicts_with_partial_runs_sweeps_and_all() {
    for (name, extra) in [
        ("replicas", &["--replicas", "0..2"][..]),
        ("shard", &["--shard", "0/2"][..]),
        ("sweep", &["--sweep", "seed=1,2"][..]),
    ] {
        let mut args = vec!["--until-se", "0.01"];
        args.extend(extra);
        refused(
            name,
            &args,
            &[
                "--until-se <SE>",
                "cannot be used with",
                &format!("--{name}"),
            ],
        );
    }
    // Without a target id: `--all` conflicts with naming one, too.
    let s = Scratch::new("until-se-bad-all");
    let out = s.join("out");
    let o = repro(&[
        "run".as_ref(),
        "--all".as_ref(),
        "--until-se".as_ref(),
        "0.01".as_ref(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr
            .contains("'--until-se <SE>' cannot be used with '--all'")
            || o.stderr
                .contains("'--all' cannot be used with '--until-se <SE>'"),
        "{}",
        o.stderr
    );
    assert!(!out.exists());
    let o = repro_ok(&["run", "--help"]);
    assert!(o.stdout.contains("--until-se <SE>"), "{}", o.stdout);
}
