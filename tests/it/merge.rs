//! Sharded replicas merge into exactly the outputs of a single run, and a
//! merge of partial results that do not belong together fails clearly.

use crate::cli::{Scratch, bytes, repro, repro_ok};
use repro::scene::project_root;
use repro::target::TargetOutput;
use std::path::{Path, PathBuf};

#[test]
fn merged_shards_are_bit_identical_to_a_single_run() {
    let s = Scratch::new("merge-same");
    let (single, parts, merged) = (s.join("single"), s.join("parts"), s.join("merged"));
    // Every kind of replica record; fig2 is fig1's code on a taller box.
    let ids = ["fig1", "fig3", "fig4", "system", "sweep_gamma"];
    let with = |extra: &[&str], out: &Path| {
        let mut a = vec!["run"];
        a.extend(ids);
        a.extend(["--quality", "quick", "--out", out.to_str().unwrap()]);
        a.extend(extra);
        repro_ok(&a);
    };
    with(&[], &single);
    // Three uneven shards of the quick profile's four replicas (1, 1, 2).
    for k in 0..3 {
        with(&["--shard", &format!("{k}/3")], &parts);
    }
    repro_ok(&[
        "merge",
        parts.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    for id in ids {
        for ext in TargetOutput::FILES.iter().chain(&["hash"]) {
            let name = format!("{id}.{ext}");
            assert!(
                bytes(&single, &name) == bytes(&merged, &name),
                "{name} differs between the single run and the merge"
            );
        }
    }
}

/// `repro merge` of `files` into a fresh directory: the error it prints,
/// after checking that it failed and wrote nothing.
fn failed_merge(s: &Scratch, files: &[&Path]) -> String {
    let out = s.join("out");
    let mut a = vec!["merge"];
    a.extend(files.iter().map(|f| f.to_str().unwrap()));
    a.extend(["--out", out.to_str().unwrap()]);
    let o = repro(&a);
    assert_eq!(o.code, 2, "merge should fail: {}", o.stderr);
    assert!(!out.exists(), "a failed merge wrote {}", out.display());
    o.stderr
}

/// Computes replicas `range` of `system` on the scene below `root` into
/// `s/dir`; returns the file written.
fn shard(s: &Scratch, root: &Path, range: &str, dir: &str) -> PathBuf {
    let out = s.join(dir);
    repro_ok(&[
        "--root",
        root.to_str().unwrap(),
        "run",
        "system",
        "--quality",
        "quick",
        "--replicas",
        range,
        "--out",
        out.to_str().unwrap(),
    ]);
    out.join(format!("system.partial-{}.json", range.replace("..", "-")))
}

#[test]
fn a_bad_merge_names_what_is_wrong() {
    let s = Scratch::new("merge-bad");
    let here = project_root();
    let a = shard(&s, &here, "0..1", "parts");
    let b = shard(&s, &here, "1..2", "parts");
    let c = shard(&s, &here, "2..4", "parts");
    let wide = shard(&s, &here, "0..2", "parts");
    let other_root = s.root("other", "system", |t| t.replace("seed: ", "seed: 1"));
    let other = shard(&s, &other_root, "0..1", "other-parts");

    let missing = failed_merge(&s, &[&a, &c]);
    assert!(
        missing.contains("replicas 1..2 of 0..4 are missing"),
        "{missing}"
    );
    let duplicated = failed_merge(&s, &[&a, &wide, &b, &c]);
    assert!(
        duplicated.contains("replicas 0..1 are in both"),
        "{duplicated}"
    );
    let mismatched = failed_merge(&s, &[&other, &b, &c]);
    assert!(
        mismatched.contains("do not belong together") && mismatched.contains("have seed"),
        "{mismatched}"
    );
    let empty = s.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let nothing = failed_merge(&s, &[&empty]);
    assert!(nothing.contains("no partial results"), "{nothing}");
}

/// The shard of replicas `range` of `system` at quick quality, computed
/// under the committed scene with `sets` overrides, into `s/dir`.
fn shard_with(s: &Scratch, range: &str, dir: &str, sets: &[&str]) -> PathBuf {
    let out = s.join(dir);
    let mut a = vec!["run", "system", "--quality", "quick", "--replicas", range];
    for set in sets {
        a.extend(["--set", set]);
    }
    a.extend(["--out", out.to_str().unwrap()]);
    repro_ok(&a);
    out.join(format!("system.partial-{}.json", range.replace("..", "-")))
}

/// Rewrites the partial-results file `path` through `edit`.
fn edit_partial(path: &Path, edit: impl Fn(&mut serde_json::Value)) {
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    edit(&mut v);
    std::fs::write(path, serde_json::to_string(&v).unwrap()).unwrap();
}

/// The first number below `v`, depth first.
fn first_number(v: &mut serde_json::Value) -> Option<&mut serde_json::Value> {
    match v {
        serde_json::Value::Number(_) => Some(v),
        serde_json::Value::Array(a) => a.iter_mut().find_map(first_number),
        serde_json::Value::Object(o) => o.values_mut().find_map(first_number),
        _ => None,
    }
}

#[test]
fn a_replica_set_grows_by_later_shards_of_other_code() {
    let s = Scratch::new("merge-grow");
    let single = s.join("single");
    repro_ok(&[
        "run",
        "system",
        "--quality",
        "quick",
        "--out",
        single.to_str().unwrap(),
    ]);
    // The first two replicas ran when the scene asked for two, the last two
    // under the committed four; one part claims other code.
    let early = shard_with(&s, "0..2", "parts", &["quality.quick.replicas=2"]);
    let late = shard_with(&s, "2..3", "parts", &[]);
    let last = shard_with(&s, "3..4", "parts", &[]);
    let foreign = "0.1.0+000000000000.src-0000000000000000";
    edit_partial(&last, |v| v["code_version"] = foreign.into());
    let merged = s.join("merged");
    let parts = s.join("parts");
    let o = repro_ok(&[
        "merge",
        parts.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    for (part, replica) in [(&early, 0), (&last, 3)] {
        let said = format!("replica {replica} of {}", part.display());
        assert!(o.stderr.contains(&said), "{said}: {}", o.stderr);
    }
    assert!(
        !o.stderr.contains(&late.display().to_string()),
        "{}",
        o.stderr
    );
    for ext in TargetOutput::FILES
        .iter()
        .filter(|e| **e != "summary.yaml")
        .chain(&["hash"])
    {
        let name = format!("system.{ext}");
        assert!(
            bytes(&single, &name) == bytes(&merged, &name),
            "{name} differs"
        );
    }
    // The summary is the single run's, naming the records' code versions.
    let read = |d: &Path| -> repro::output::Summary {
        serde_yaml_ng::from_slice(&bytes(d, "system.summary.yaml")).unwrap()
    };
    let (one, both) = (read(&single), read(&merged));
    assert_eq!(both.records_from, [one.code_version.as_str(), foreign]);
    assert_eq!(
        repro::output::Summary {
            records_from: Vec::new(),
            ..both
        },
        one
    );

    // A record the merging code does not reproduce stops the merge.
    edit_partial(&last, |v| {
        // One count one off (this target's records are counts).
        let x = first_number(&mut v["records"][0]).unwrap();
        *x = (x.as_u64().unwrap() + 1).into();
    });
    let refused = failed_merge(&s, &[&early, &late, &last]);
    assert!(
        refused.contains(&last.display().to_string()) && refused.contains("is not what this repro"),
        "{refused}"
    );
    // Nor one of this code computed in the smaller set: its jobs would
    // depend on the replica count.
    let tampered = s.join("tampered.json");
    std::fs::copy(&early, &tampered).unwrap();
    edit_partial(&tampered, |v| {
        let x = first_number(&mut v["records"][0]).unwrap();
        *x = (x.as_u64().unwrap() + 1).into();
    });
    let late_ok = shard_with(&s, "3..4", "parts-again", &[]);
    let refused = failed_merge(&s, &[&tampered, &late, &late_ok]);
    assert!(
        refused.contains(&tampered.display().to_string())
            && refused.contains("depend on the replica count"),
        "{refused}"
    );
    // Nor does a set grow from a scene that differs in more than its count.
    let other = shard_with(&s, "3..4", "other", &["physics.eta=0.9"]);
    let mixed = failed_merge(&s, &[&early, &late, &other]);
    assert!(
        mixed.contains("do not belong together") && mixed.contains("not only in their replica"),
        "{mixed}"
    );
    let other = shard_with(&s, "3..4", "other2", &["quality.quick.replicas=5"]);
    let gap = failed_merge(&s, &[&early, &late, &other]);
    assert!(gap.contains("replicas 4..5 of 0..5 are missing"), "{gap}");
}

/// The quick height study on two heights with one control, before
/// (`rerun` false) and after the edit that reruns the control at Lz = 16
/// with three times the warm-up.
fn height_scene(text: &str, rerun: bool) -> String {
    let head = &text[..text.find("controls:").unwrap()];
    let tail = &text[text.find("quality:").unwrap()..];
    let mut t = head.replace("heights: [16, 32, 64, 128]", "heights: [16, 32]");
    t.push_str("controls:\n  - name: elastic\n    eta: 1.0\n    heights: [16]\n");
    if rerun {
        t.push_str("reruns:\n  - study: elastic\n    height: 16\n    warmup_factor: 3\n");
    }
    t + tail
}

#[test]
fn an_edited_scene_merges_from_the_reruns_of_the_jobs_it_changed() {
    let s = Scratch::new("merge-rerun");
    let before = s.root("before", "height", |t| height_scene(t, false));
    let after = s.root("after", "height", |t| height_scene(t, true));
    let dir = |d: &str| s.join(d).to_str().unwrap().to_string();
    let run = |root: &Path, extra: &[&str]| {
        let mut a = vec!["--root", root.to_str().unwrap(), "run", "height"];
        a.extend(["--quality", "quick"]);
        a.extend(extra);
        repro_ok(&a)
    };
    run(&after, &["--out", &dir("single")]);
    for range in ["0..1", "1..4"] {
        run(&before, &["--replicas", range, "--out", &dir("parts")]);
    }
    let merge = |extra: &[&str]| {
        let mut a = vec![
            "--root",
            after.to_str().unwrap(),
            "merge",
            &*dir("parts").leak(),
        ];
        a.extend(extra);
        repro(&a)
    };
    let o = merge(&["--rerun-changed", "--out", &dir("merged")]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let first = s.join("parts/height.partial-0-1.json");
    let said = format!("replica 0 of {}", first.display());
    assert!(o.stderr.contains(&said), "{said}: {}", o.stderr);
    for ext in TargetOutput::FILES.iter().chain(&["hash"]) {
        let name = format!("height.{ext}");
        assert!(
            bytes(&s.join("single"), &name) == bytes(&s.join("merged"), &name),
            "{name} differs between the single run and the merge"
        );
    }
    // Only the control's three cases at Lz = 16, after the main study's
    // two heights of three cases, were rerun.
    let rerun = s.join("parts/height.partial-0-4.rerun.json");
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&rerun).unwrap()).unwrap();
    assert_eq!(v["jobs"], serde_json::json!([6, 7, 8]));
    assert_eq!(v["records"][0].as_array().unwrap().len(), 3);

    // A reused job the merging code does not reproduce stops the merge.
    let held = std::fs::read(&first).unwrap();
    edit_partial(&first, |v| {
        let x = first_number(&mut v["records"][0][0]).unwrap();
        *x = (x.as_f64().unwrap() * 1.5).into();
    });
    let refused = failed_merge(
        &s,
        &[&first, &s.join("parts/height.partial-1-4.json"), &rerun],
    );
    assert!(
        refused.contains("is not what this repro") && refused.contains("under the edited scene"),
        "{refused}"
    );
    std::fs::write(&first, held).unwrap();
    // Nor does a merge fill a changed job that no rerun holds.
    edit_partial(&rerun, |v| {
        v["jobs"] = serde_json::json!([6, 7]);
        for r in v["records"].as_array_mut().unwrap() {
            r.as_array_mut().unwrap().pop();
        }
    });
    let o = merge(&["--out", &dir("merged-again")]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains("job 8 of replica 0 changed") && o.stderr.contains("--rerun-changed"),
        "{}",
        o.stderr
    );
    // As the message says, --rerun-changed replaces that rerun, here named
    // twice, once through a detour, beside the directory that holds it.
    let detour = s.join("parts/../parts/height.partial-0-4.rerun.json");
    let mut a = vec![
        "--root",
        after.to_str().unwrap(),
        "merge",
        "--rerun-changed",
    ];
    let parts = dir("parts");
    a.extend([parts.as_str(), detour.to_str().unwrap()]);
    let again = dir("merged-again");
    a.extend(["--out", again.as_str()]);
    let o = repro(&a);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stderr.contains("rerun of the jobs"), "{}", o.stderr);
    let name = "height.summary.yaml";
    assert!(bytes(&s.join("single"), name) == bytes(&s.join("merged-again"), name));
    // A rerun of a scene the committed one no longer is stops a merge that
    // would rerun against the committed scene.
    let mut a = vec![
        "--root",
        before.to_str().unwrap(),
        "merge",
        "--rerun-changed",
    ];
    a.extend([parts.as_str(), "--out", again.as_str()]);
    let o = repro(&a);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains(&rerun.display().to_string()) && o.stderr.contains("remove it"),
        "{}",
        o.stderr
    );
}
