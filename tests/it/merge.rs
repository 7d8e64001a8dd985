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
        mismatched.contains("do not belong together") && mismatched.contains("has seed"),
        "{mismatched}"
    );
    let empty = s.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let nothing = failed_merge(&s, &[&empty]);
    assert!(nothing.contains("no partial results"), "{nothing}");
}
