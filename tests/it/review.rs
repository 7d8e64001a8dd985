//! `repro diff --base` in scratch git repositories: a commit that changes
//! the code and its rerun outputs is "moved", naming the statistics; a
//! changed scene is said to be one; an unchanged tree is "identical"; and
//! every bad input exits 2 with a message naming it.
//!
//! The code change is the restitution of the collision rule scaled by
//! 1.01. Rebuilding the binary inside a test would cost minutes, so the
//! head's outputs are computed with the committed scene's text but eta
//! times 1.01, which is what that code would compute, while the committed
//! scene file stays as it was and a source file changes beside the
//! outputs in the same commit: for the diff, exactly a code change.

use crate::cli::{Outcome, Scratch, repro};
use repro::pipeline::cache::{self, Stamp};
use repro::scene::{self, Quality};
use repro::target::{RunContext, TargetOutput};
use repro::targets::find;
use std::path::Path;
use std::process::Command;
use std::sync::OnceLock;

const ID: &str = "fig4";
const ETA: &str = "eta: 0.93";

/// The quick outputs of fig4's scene with `eta` replaced, computed once.
fn outputs(eta: &'static str) -> &'static TargetOutput {
    static RUNS: OnceLock<std::sync::Mutex<Vec<(&'static str, &'static TargetOutput)>>> =
        OnceLock::new();
    let runs = RUNS.get_or_init(Default::default);
    let mut runs = runs.lock().unwrap();
    if let Some((_, o)) = runs.iter().find(|(e, _)| *e == eta) {
        return o;
    }
    let root = scene::project_root();
    let path = scene::path(&root, ID);
    let text = scene::read(&path).unwrap();
    assert!(text.contains(ETA), "fig4's scene has no `{ETA}`");
    let ctx = RunContext::quiet(&path, text.replacen(ETA, eta, 1), Quality::Quick);
    let out: &'static TargetOutput = Box::leak(Box::new(find(ID).unwrap().run(&ctx).unwrap()));
    runs.push((eta, out));
    out
}

fn git(root: &Path, args: &[&str]) {
    let o = Command::new("git")
        .arg("-C")
        .arg(root)
        .args([
            "-c",
            "user.name=t",
            "-c",
            "user.email=t@t",
            "-c",
            "commit.gpgsign=false",
        ])
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "git {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// A scratch repository holding fig4's scene (eta as given) and the
/// outputs of `out`, committed.
fn repository(s: &Scratch, scene_eta: &str, out: &TargetOutput) -> std::path::PathBuf {
    let root = s.root("repo", ID, |t| t.replacen(ETA, scene_eta, 1));
    git(&root, &["init", "-q"]);
    write_outputs(&root, out);
    std::fs::create_dir_all(root.join("src")).unwrap();
    std::fs::write(root.join("src/collision.rs"), "let e = eta;\n").unwrap();
    commit(&root, "base");
    root
}

fn write_outputs(root: &Path, out: &TargetOutput) {
    let figures = root.join("figures");
    std::fs::create_dir_all(&figures).unwrap();
    let stamp = Stamp::new(ID, Quality::Quick, out.summary.seed, "scene");
    cache::write(&figures, out, &stamp).unwrap();
}

fn commit(root: &Path, message: &str) {
    git(root, &["add", "-A"]);
    git(root, &["commit", "-q", "-m", message]);
}

fn diff(root: &Path, args: &[&str]) -> Outcome {
    let mut a = vec![
        "--root".to_string(),
        root.display().to_string(),
        "diff".into(),
    ];
    a.extend(args.iter().map(|s| s.to_string()));
    repro(&a)
}

#[test]
fn a_code_change_that_moves_results_is_moved_and_names_the_statistics() {
    let s = Scratch::new("review-code");
    let root = repository(&s, ETA, outputs(ETA));
    // eta * 1.01 = 0.9393.
    std::fs::write(root.join("src/collision.rs"), "let e = 1.01 * eta;\n").unwrap();
    write_outputs(&root, outputs("eta: 0.9393"));
    commit(&root, "restitution scaled by 1.01");
    let d = s.join("d");
    let md = d.join("diff.md");
    let o = diff(
        &root,
        &[
            "--base",
            "HEAD~1",
            "--plot",
            d.to_str().unwrap(),
            "--markdown",
            md.to_str().unwrap(),
        ],
    );
    assert_eq!(o.code, 1, "{}\n{}", o.stdout, o.stderr);
    let line = o.stdout.lines().find(|l| l.starts_with("fig4: ")).unwrap();
    assert!(line.starts_with("fig4: moved"), "{line}");
    assert!(
        !line.contains("scene changed"),
        "a code change is not a scene change: {line}"
    );
    // Model 3's closed-form gamma moves with eta: an exact value changed.
    assert!(
        o.stdout.contains("model3_eq1.gamma_inf.ratio_25:"),
        "{}",
        o.stdout
    );
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(text.contains("| fig4 | **moved** |"), "{text}");
    assert!(
        text.contains("![d/fig4.") || text.contains("](fig4."),
        "{text}"
    );
    let pngs = std::fs::read_dir(&d)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "png")
        })
        .count();
    assert!(pngs >= 1, "no overlay written");
    for l in text.lines().filter(|l| l.starts_with("![")) {
        let target = l.split_once("](").unwrap().1.trim_end_matches(')');
        assert!(
            d.join(target).is_file() || md.parent().unwrap().join(target).is_file(),
            "{l}"
        );
    }
    // Compared with --head, the same answer without the working tree.
    let o = diff(&root, &["--base", "HEAD~1", "--head", "HEAD", "fig4"]);
    assert_eq!(o.code, 1);
}

#[test]
fn a_change_of_eta_in_the_scene_is_reported_as_a_scene_change() {
    let s = Scratch::new("review-scene");
    let root = repository(&s, ETA, outputs(ETA));
    let scene = root.join("paper/scenes/fig4.yaml");
    let text = std::fs::read_to_string(&scene).unwrap();
    std::fs::write(&scene, text.replacen(ETA, "eta: 0.9393", 1)).unwrap();
    write_outputs(&root, outputs("eta: 0.9393"));
    commit(&root, "eta 0.9393");
    let o = diff(&root, &["--base", "HEAD~1"]);
    assert_eq!(o.code, 1, "{}", o.stderr);
    assert!(
        o.stdout.contains("scene changed (`eta: 0.9393`)"),
        "{}",
        o.stdout
    );
}

#[test]
fn an_unchanged_tree_is_identical_twice() {
    let s = Scratch::new("review-same");
    let root = repository(&s, ETA, outputs(ETA));
    for _ in 0..2 {
        let o = diff(&root, &["--base", "HEAD"]);
        assert_eq!(o.code, 0, "{}", o.stderr);
        assert!(o.stdout.contains("fig4: identical"), "{}", o.stdout);
        assert!(
            o.stdout
                .contains("1 targets: 1 identical, 0 within noise, 0 moved")
        );
    }
}

#[test]
fn bad_input_exits_2_and_names_it() {
    let s = Scratch::new("review-bad");
    let root = repository(&s, ETA, outputs(ETA));
    let expect = |o: Outcome, words: &[&str]| {
        assert_eq!(o.code, 2, "{}\n{}", o.stdout, o.stderr);
        for w in words {
            assert!(o.stderr.contains(w), "`{w}` not in: {}", o.stderr);
        }
    };
    expect(
        diff(&root, &["--base", "no-such-rev"]),
        &["--base", "no-such-rev", "not a commit"],
    );
    expect(
        diff(&root, &["--base", "HEAD", "--head", "nope"]),
        &["--head", "nope"],
    );
    expect(
        diff(&root, &["--base", "HEAD", "fig1"]),
        &["fig1", "no figures/fig1.summary.yaml"],
    );
    expect(diff(&root, &["--base", "HEAD", "fig9"]), &["fig9"]);
    expect(diff(&root, &["--plot", "d"]), &["--base"]);
    std::fs::write(root.join("figures/fig4.summary.yaml"), "target: [\n").unwrap();
    expect(
        diff(&root, &["--base", "HEAD"]),
        &["figures/fig4.summary.yaml", "not a summary"],
    );
    std::fs::write(root.join("figures/fig4.summary.yaml"), "").unwrap();
    let csv = root.join("figures/fig4.csv");
    git(&root, &["checkout", "--", "figures/fig4.summary.yaml"]);
    std::fs::write(&csv, "target,panel\n").unwrap();
    expect(
        diff(&root, &["--base", "HEAD"]),
        &["figures/fig4.csv", "header"],
    );
    let plain = s.join("plain");
    std::fs::create_dir_all(&plain).unwrap();
    expect(
        diff(&plain, &["--base", "HEAD"]),
        &["--base", "not a commit"],
    );
}

#[test]
fn golden_accept_rewrites_only_the_named_snapshot_and_says_what_moved() {
    let s = Scratch::new("review-accept");
    let root = s.root("root", ID, |t| t.replacen(ETA, "eta: 0.9393", 1));
    let golden = root.join("golden");
    std::fs::create_dir_all(&golden).unwrap();
    let committed = scene::project_root().join("golden");
    for id in ["fig4", "fig1"] {
        std::fs::copy(
            committed.join(format!("{id}.snap")),
            golden.join(format!("{id}.snap")),
        )
        .unwrap();
    }
    let fig1 = std::fs::read(golden.join("fig1.snap")).unwrap();
    let accept = |ids: &[&str]| {
        let mut a = vec!["--root", root.to_str().unwrap(), "golden", "accept"];
        a.extend(ids);
        repro(&a)
    };
    let o = accept(&["fig4"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stdout.contains("fig4: moved"), "{}", o.stdout);
    assert!(
        o.stdout.contains("model3_eq1.gamma_inf.ratio_25"),
        "{}",
        o.stdout
    );
    assert_eq!(
        std::fs::read(golden.join("fig1.snap")).unwrap(),
        fig1,
        "fig1 was touched"
    );
    // Accepted: the same run now agrees, bit for bit.
    let o = accept(&["fig4"]);
    assert!(o.stdout.contains("fig4: identical"), "{}", o.stdout);
    let o = accept(&[]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("name the targets"), "{}", o.stderr);
}
