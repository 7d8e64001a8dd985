//! Bad input: a clear message naming file, field and allowed range, a
//! non-zero exit, and nothing written.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str, scene: &str) -> PathBuf {
    scratch_for("fig4", name, scene)
}

/// A scratch project root holding `scene` as the scene of target `id`.
fn scratch_for(id: &str, name: &str, scene: &str) -> PathBuf {
    let root = std::env::temp_dir().join(format!("repro-bad-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.join("paper/scenes")).unwrap();
    std::fs::write(root.join(format!("paper/scenes/{id}.yaml")), scene).unwrap();
    root
}

fn original() -> String {
    original_of("fig4")
}

fn original_of(id: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("paper/scenes/{id}.yaml")),
    )
    .unwrap()
}

/// Runs `repro run <id>` on a scratch root; returns (exit code, stderr, files written).
fn run(root: &Path, id: &str) -> (i32, String, usize) {
    let out = root.join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_repro"))
        .arg("--root")
        .arg(root)
        .args(["run", id, "--quality", "quick", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let written = std::fs::read_dir(&out).map(|d| d.count()).unwrap_or(0);
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stderr).into_owned(),
        written,
    )
}

fn expect_field_error(name: &str, from: &str, to: &str, field: &str, range: &str) {
    expect_error_in("fig4", name, from, to, &[field, range]);
}

/// The scene of `id` with `from` replaced by `to` fails naming the file and
/// every piece of `expected` (field, allowed range), and writes nothing.
fn expect_error_in(id: &str, name: &str, from: &str, to: &str, expected: &[&str]) {
    let text = original_of(id);
    assert!(text.contains(from), "scene has no `{from}`");
    let root = scratch_for(id, name, &text.replacen(from, to, 1));
    let (code, err, written) = run(&root, id);
    assert_ne!(code, 0, "{name}: exit 0");
    assert!(
        err.contains(&format!("{id}.yaml")),
        "{name}: no file in `{err}`"
    );
    for e in expected {
        assert!(err.contains(e), "{name}: no `{e}` in `{err}`");
    }
    assert_eq!(written, 0, "{name}: files written");
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn eta_outside_0_1() {
    expect_field_error("eta-high", "eta: 0.93", "eta: 1.5", "physics.eta", "(0, 1]");
    expect_field_error("eta-zero", "eta: 0.93", "eta: 0", "physics.eta", "(0, 1]");
}

#[test]
fn non_positive_mass_or_energy() {
    expect_field_error(
        "mass",
        "mass_b: 5.0",
        "mass_b: -5.0",
        "physics.mass_b",
        "(0, inf)",
    );
    expect_field_error(
        "energy",
        "energy_a: 1.0",
        "energy_a: 0.0",
        "physics.energy_a",
        "(0, inf)",
    );
    expect_field_error(
        "ratio",
        "energy_ratios: [1, 5, 25]",
        "energy_ratios: [1, -5, 25]",
        "physics.energy_ratios[1]",
        "(0, inf)",
    );
}

#[test]
fn fewer_than_two_particles_per_species() {
    expect_field_error(
        "n",
        "n_total: 200",
        "n_total: 2",
        "model2.n_total",
        "N >= 2 per species",
    );
}

/// The heating study's `C = q_avg H / 2` must be whole for every H, and
/// its H a strictly increasing list in [1, 2N].
#[test]
fn heating_study_with_a_fractional_collision_count_or_a_bad_h() {
    let text = original();
    let root = scratch(
        "study-odd",
        &text.replacen("    q_avg: 100\n", "    q_avg: 101\n", 1),
    );
    let (code, err, written) = run(&root, "fig4");
    assert_eq!(code, 2, "{err}");
    for e in [
        "fig4.yaml",
        "model2.heating_study.q_avg",
        "101",
        "q_avg * H / 2 whole",
    ] {
        assert!(err.contains(e), "no `{e}` in `{err}`");
    }
    assert_eq!(written, 0);
    std::fs::remove_dir_all(&root).unwrap();
    expect_field_error(
        "study-h0",
        "heatings_per_step: [1, 2, 10]",
        "heatings_per_step: [0, 2, 10]",
        "model2.heating_study.heatings_per_step[0]",
        "[1, 200]",
    );
    expect_field_error(
        "study-order",
        "heatings_per_step: [1, 2, 10]",
        "heatings_per_step: [2, 1, 10]",
        "model2.heating_study.heatings_per_step[1]",
        "strictly increasing",
    );
}

#[test]
fn no_heating() {
    expect_field_error(
        "h",
        "heatings_per_step: 2",
        "heatings_per_step: 0",
        "model2.heatings_per_step",
        ">= 1",
    );
}

#[test]
fn unknown_key_and_malformed_yaml() {
    let root = scratch("unknown", &format!("{}\ncolour: blue\n", original()));
    let (code, err, written) = run(&root, "fig4");
    assert!(
        code != 0 && err.contains("fig4.yaml") && err.contains("unknown field `colour`"),
        "{err}"
    );
    assert_eq!(written, 0);
    let root = scratch("malformed", "target: fig4\nphysics: [unclosed\n");
    let (code, err, written) = run(&root, "fig4");
    assert!(
        code != 0 && err.contains("fig4.yaml") && err.contains("invalid scene"),
        "{err}"
    );
    assert_eq!(written, 0);
    let root = scratch("missing", "");
    std::fs::remove_file(root.join("paper/scenes/fig4.yaml")).unwrap();
    let (code, err, _) = run(&root, "fig4");
    assert!(
        code != 0 && err.contains("fig4.yaml") && err.contains("cannot read"),
        "{err}"
    );
}

#[test]
fn unknown_target_id() {
    let root = scratch("target", &original());
    let (code, err, written) = run(&root, "fig9");
    assert!(
        code != 0 && err.contains("unknown target `fig9`") && err.contains("fig4"),
        "{err}"
    );
    assert_eq!(written, 0);
    std::fs::remove_dir_all(&root).unwrap();
}

const SWEEP: &str = "parameter: energy_ratio\n  values: [1, 2, 5, 10, 25, 50, 100]";

fn expect_sweep_error(name: &str, sweep: &str, expected: &[&str]) {
    expect_error_in("sweep_gamma", name, SWEEP, sweep, expected);
}

#[test]
fn sweep_over_an_unknown_parameter() {
    expect_sweep_error(
        "sweep-parameter",
        "parameter: temperature\n  values: [1, 2]",
        &[
            "sweep",
            "unknown variant `temperature`",
            "energy_ratio",
            "eta",
            "mass_b",
        ],
    );
}

#[test]
fn sweep_values_empty_out_of_range_or_not_increasing() {
    expect_sweep_error(
        "sweep-empty",
        "parameter: energy_ratio\n  values: []",
        &["sweep.values", "a non-empty list"],
    );
    expect_sweep_error(
        "sweep-negative",
        "parameter: energy_ratio\n  values: [1, -2]",
        &["sweep.values[1]", "(0, inf)"],
    );
    expect_sweep_error(
        "sweep-order",
        "parameter: energy_ratio\n  values: [1, 5, 2]",
        &["sweep.values[2]", "strictly increasing"],
    );
    expect_sweep_error(
        "sweep-eta",
        "parameter: eta\n  values: [0.5, 1.5]",
        &["sweep.values[1]", "(0, 1]"],
    );
}

#[test]
fn sweep_range_reversed_incomplete_or_mixed() {
    expect_sweep_error(
        "sweep-reversed",
        "parameter: energy_ratio\n  from: 100\n  to: 1\n  points: 8\n  spacing: log",
        &["sweep.to", "greater than sweep.from = 100"],
    );
    expect_sweep_error(
        "sweep-points",
        "parameter: energy_ratio\n  from: 1\n  to: 100\n  points: 1\n  spacing: log",
        &["sweep.points", ">= 2"],
    );
    expect_sweep_error(
        "sweep-spacing",
        "parameter: energy_ratio\n  from: 1\n  to: 100\n  points: 8",
        &["sweep.spacing", "log or linear"],
    );
    expect_sweep_error(
        "sweep-spacing-name",
        "parameter: energy_ratio\n  from: 1\n  to: 100\n  points: 8\n  spacing: cubic",
        &["sweep", "unknown variant `cubic`", "linear", "log"],
    );
    expect_sweep_error(
        "sweep-both",
        "parameter: energy_ratio\n  values: [1, 2]\n  from: 1",
        &[
            "`sweep`",
            "either `values: [...]` or `from`, `to`, `points` and `spacing`",
        ],
    );
}

#[test]
fn sweep_and_heating_cases_disagree() {
    expect_error_in(
        "sweep_gamma",
        "sweep-cases",
        "energy_a: 1.0",
        "energy_a: 1.0\n  energy_ratios: [1, 5]",
        &[
            "physics.energy_ratios",
            "left out: the sweep over energy_ratio sets E_b/E_a",
        ],
    );
    expect_sweep_error(
        "sweep-eta-cases",
        "parameter: eta\n  values: [0.5, 0.9]",
        &["physics.energy_ratios", "a single heating case"],
    );
}

/// `repro run fig1 <args>` on a scratch copy of the committed scenes of fig1
/// and fig2: (exit code, stderr, whether anything was written).
fn run_with(name: &str, args: &[&str]) -> (i32, String, bool) {
    let root = scratch_for("fig1", name, &original_of("fig1"));
    std::fs::write(root.join("paper/scenes/fig2.yaml"), original_of("fig2")).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_repro"))
        .current_dir(&root)
        .arg("--root")
        .arg(&root)
        .args(["run", "--quality", "quick"])
        .args(args)
        .output()
        .unwrap();
    let written =
        root.join("out").exists() || root.join("runs").exists() || root.join("figures").exists();
    std::fs::remove_dir_all(&root).unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stderr).into_owned(),
        written,
    )
}

/// Every bad flag of a custom run exits 2 naming the flag or key and what
/// is allowed, and writes nothing (neither `--out` nor `runs/`).
#[test]
fn bad_overrides_sweeps_and_scene_files() {
    let cases: &[(&str, &[&str], &[&str])] = &[
        (
            "unknown key",
            &["fig1", "--set", "physics.mass_bb=2"],
            &[
                "physics.mass_bb=2",
                "unknown field `mass_bb`",
                "expected one of",
                "mass_b",
            ],
        ),
        (
            "unknown block",
            &["fig1", "--set", "physic.mass_b=2"],
            &["unknown key `physic.mass_b`", "physics"],
        ),
        (
            "wrong type",
            &["fig1", "--set", "physics.mass_b=abc"],
            &["physics.mass_b", "invalid type", "expected f64"],
        ),
        (
            "out of range",
            &["fig1", "--set", "physics.eta=1.5"],
            &[
                "fig1.yaml with --set physics.eta=1.5",
                "physics.eta",
                "(0, 1]",
            ],
        ),
        (
            "a box too large for the engine",
            &["fig1", "--set", "system.lx=1e10"],
            &["system.lx", "[4, 1e5]"],
        ),
        (
            "too many discs",
            &["fig1", "--set", "system.n_per_species=9223372036854775807"],
            &["system.n_per_species", "[2, 5e6]"],
        ),
        (
            "a sweep over the seed",
            &["fig1", "--sweep", "seed=1,2"],
            &["derives its own seed"],
        ),
        (
            "a value swept twice",
            &["fig1", "--sweep", "system.lz=16,16"],
            &["given twice"],
        ),
        (
            "malformed set",
            &["fig1", "--set", "physics"],
            &["--set `physics`", "expected key.path=value"],
        ),
        (
            "sweep over a list",
            &["fig1", "--sweep", "walls=1,2"],
            &["--sweep walls", "is a list, not a number"],
        ),
        (
            "sweep over a name",
            &["fig1", "--sweep", "system.lz=16,big"],
            &["`big` is not a number"],
        ),
        (
            "empty sweep",
            &["fig1", "--sweep", "system.lz="],
            &["--sweep `system.lz=`", "no values"],
        ),
        (
            "sweep point out of range",
            &["fig1", "--sweep", "physics.eta=0.9,1.5"],
            &["sweep point physics.eta=1.5", "physics.eta", "(0, 1]"],
        ),
        (
            "missing scene file",
            &["fig1", "--scene", "no-such-scene.yaml"],
            &["no-such-scene.yaml", "cannot read scene file"],
        ),
        (
            "foreign scene file",
            &["fig1", "--scene", "paper/scenes/fig2.yaml"],
            &["field `target` is `fig2`", "not the `fig1` named"],
        ),
    ];
    for (name, args, expected) in cases {
        let (code, err, written) = run_with(&name.replace(' ', "-"), args);
        assert_eq!(code, 2, "{name}: exit {code}: {err}");
        for e in *expected {
            assert!(err.contains(e), "{name}: no `{e}` in `{err}`");
        }
        assert!(!written, "{name}: something was written");
    }
}

/// `repro verdicts` refuses a missing directory and a malformed summary,
/// naming the flag or the file, with exit code 2.
#[test]
fn verdicts_of_a_missing_directory_or_a_malformed_summary() {
    let s = crate::cli::Scratch::new("bad-verdicts");
    let missing = s.join("nowhere");
    let o = crate::cli::repro(&[
        "verdicts".as_ref(),
        "--figures".as_ref(),
        missing.as_os_str(),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains("--figures") && o.stderr.contains("not a directory"),
        "{}",
        o.stderr
    );
    let dir = s.join("d");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("fig1.summary.yaml"), "target: [").unwrap();
    let o = crate::cli::repro(&["verdicts".as_ref(), "--figures".as_ref(), dir.as_os_str()]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("fig1.summary.yaml"), "{}", o.stderr);
}

#[test]
fn a_rerun_of_a_point_the_study_does_not_have() {
    for (name, entry, expected) in [
        (
            "rerun-study",
            "{study: nope, height: 16, warmup_factor: 2}",
            ["reruns[0].study", "main or the name of a control"],
        ),
        (
            "rerun-height",
            "{study: elastic, height: 128, warmup_factor: 2}",
            ["reruns[0].height", "one of the study's heights"],
        ),
        (
            "rerun-factor",
            "{study: main, height: 16, warmup_factor: 0.5}",
            ["reruns[0].warmup_factor", "1000"],
        ),
    ] {
        expect_error_in(
            "height",
            name,
            "\nquality:\n",
            &format!("\nreruns: [{entry}]\nquality:\n"),
            &expected,
        );
    }
}
