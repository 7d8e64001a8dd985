//! Custom runs as a new user makes them: an override written into its own
//! directory and recorded, the committed figures left alone, and a sweep
//! whose points draw their own seeds into one tidy table and figure.

use crate::cli::{Scratch, repro_ok};
use repro::output::Summary;

fn summary(path: &std::path::Path) -> Summary {
    serde_yaml_ng::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn an_override_writes_a_full_recorded_set_elsewhere() {
    let s = Scratch::new("custom-set");
    let root = s.root("root", "fig1", str::to_string);
    let out = s.join("mb2");
    let o = repro_ok(&[
        "--root".as_ref(),
        root.as_os_str(),
        "run".as_ref(),
        "fig1".as_ref(),
        "--quality".as_ref(),
        "quick".as_ref(),
        "--set".as_ref(),
        "physics.mass_b=2".as_ref(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert!(
        o.stderr.contains("differs from the committed one"),
        "{}",
        o.stderr
    );
    for ext in ["png", "svg", "csv", "summary.yaml", "scene.yaml"] {
        assert!(out.join(format!("fig1.{ext}")).exists(), "no fig1.{ext}");
    }
    let sm = summary(&out.join("fig1.summary.yaml"));
    assert_eq!(sm.overrides, ["physics.mass_b=2"]);
    assert!(sm.scene.is_some());
    let scene = std::fs::read_to_string(out.join("fig1.scene.yaml")).unwrap();
    assert!(scene.contains("mass_b: 2"), "{scene}");
    assert!(!root.join("figures").exists(), "wrote into figures/");
}

#[test]
fn a_sweep_runs_every_point_with_its_own_seed() {
    let s = Scratch::new("custom-sweep");
    let root = s.root("root", "fig1", str::to_string);
    let out = s.join("sweep");
    repro_ok(&[
        "--root".as_ref(),
        root.as_os_str(),
        "run".as_ref(),
        "fig1".as_ref(),
        "--quality".as_ref(),
        "quick".as_ref(),
        "--set".as_ref(),
        "walls=[gaussian]".as_ref(),
        "--sweep".as_ref(),
        "physics.eta=0.9,0.95".as_ref(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    let seeds: Vec<u64> = ["0.9", "0.95"]
        .iter()
        .map(|v| summary(&out.join(format!("physics.eta_{v}/fig1.summary.yaml"))).seed)
        .collect();
    assert_ne!(seeds[0], seeds[1], "the points share a seed");
    let table = std::fs::read_to_string(out.join("fig1.sweep.csv")).unwrap();
    assert!(table.starts_with("target,statistic,physics.eta,value,stderr\n"));
    for v in ["0.9", "0.95"] {
        assert!(
            table.contains(&format!("fig1,bulk_gamma.gaussian.ratio_5,{v},")),
            "no point {v}"
        );
    }
    assert!(out.join("fig1.sweep.png").exists() && out.join("fig1.sweep.svg").exists());
}

#[test]
fn a_custom_scene_without_out_goes_to_runs_not_figures() {
    let s = Scratch::new("custom-default");
    let root = s.root("root", "system", str::to_string);
    let o = repro_ok(&[
        "--root".as_ref(),
        root.as_os_str(),
        "run".as_ref(),
        "system".as_ref(),
        "--quality".as_ref(),
        "quick".as_ref(),
        "--set".as_ref(),
        "seed=7".as_ref(),
    ]);
    let runs: Vec<_> = std::fs::read_dir(root.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(runs.len(), 1, "{runs:?}");
    let dir = &runs[0];
    assert!(
        dir.file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with("system-")
    );
    assert!(
        o.stderr.contains(&dir.display().to_string()),
        "{}",
        o.stderr
    );
    assert!(dir.join("system.summary.yaml").exists());
    assert!(!root.join("figures").exists(), "wrote into figures/");
}

/// A rerun of fig1 with other bins and another height is judged from what
/// its summary records: every row that needs only fig1 is computed, and the
/// rows that need another target name it.
#[test]
fn verdicts_judge_a_custom_run_from_its_recorded_geometry() {
    let s = Scratch::new("custom-verdicts");
    let root = s.root("root", "fig1", str::to_string);
    let out = s.join("d");
    repro_ok(&[
        "--root".as_ref(),
        root.as_os_str(),
        "run".as_ref(),
        "fig1".as_ref(),
        "--quality".as_ref(),
        "quick".as_ref(),
        "--set".as_ref(),
        "profile.bins=16".as_ref(),
        "--set".as_ref(),
        "system.lz=40".as_ref(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    let o = repro_ok(&["verdicts".as_ref(), "--figures".as_ref(), out.as_os_str()]);
    let rows: Vec<&str> = o
        .stdout
        .lines()
        .filter(|l| l.starts_with("| "))
        .skip(1)
        .collect();
    let fig1_only = [
        "gamma at the boundaries",
        "nearly constant value in the bulk",
        "the bulk gamma depends on E_b/E_a (Fig. 1)",
    ];
    for claim in fig1_only {
        let row = rows.iter().find(|r| r.contains(claim)).expect(claim);
        assert!(!row.contains("not computed"), "{row}");
    }
    let walls = rows
        .iter()
        .find(|r| r.contains("gamma at the boundaries"))
        .unwrap();
    assert!(walls.contains("of 16 bins, 2.5 d each"), "{walls}");
    let taller = rows
        .iter()
        .find(|r| r.contains("taller box (Fig. 2)"))
        .unwrap();
    assert!(taller.contains("needs the fig2 summary"), "{taller}");
    assert!(!o.stdout.contains("| |"), "a blank cell: {}", o.stdout);
}
