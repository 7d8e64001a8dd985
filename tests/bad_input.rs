//! Bad input: a clear message naming file, field and allowed range, a
//! non-zero exit, and nothing written.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str, scene: &str) -> PathBuf {
    let root = std::env::temp_dir().join(format!("repro-bad-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.join("paper/scenes")).unwrap();
    std::fs::write(root.join("paper/scenes/fig4.yaml"), scene).unwrap();
    root
}

fn original() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("paper/scenes/fig4.yaml"))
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
    let text = original();
    assert!(text.contains(from), "scene has no `{from}`");
    let root = scratch(name, &text.replacen(from, to, 1));
    let (code, err, written) = run(&root, "fig4");
    assert_ne!(code, 0, "{name}: exit 0");
    assert!(err.contains("fig4.yaml"), "{name}: no file in `{err}`");
    assert!(err.contains(field), "{name}: no field `{field}` in `{err}`");
    assert!(err.contains(range), "{name}: no range `{range}` in `{err}`");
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
