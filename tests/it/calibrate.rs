//! `repro calibrate`: the summaries of further seeds, the table of the
//! scatter against the quoted errors, resuming, refusing mixed code, and
//! bad input.

use crate::cli::{Scratch, bytes, repro, repro_ok};
use repro::calibration::{self, summary_path};
use repro::output::Summary;

fn summary(path: &std::path::Path) -> Summary {
    serde_yaml_ng::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn calibrate_writes_each_seed_and_a_table_and_resumes() {
    let dir = Scratch::new("calibrate");
    let out = dir.join("cal");
    let args = [
        "calibrate",
        "fig4",
        "--seeds",
        "2",
        "--quality",
        "quick",
        "--rerun-committed",
        "--out",
        out.to_str().unwrap(),
    ];
    repro_ok(&args);
    let base = summary(&summary_path(&out, 0, "fig4")).seed;
    for k in 0..=2 {
        let s = summary(&summary_path(&out, k, "fig4"));
        assert_eq!(s.seed, calibration::seed(base, k), "seed {k}");
        assert_eq!(s.quality, repro::scene::Quality::Quick);
    }
    // Only summaries: no picture or table of a rerun.
    for k in 0..=2 {
        let names: Vec<String> = std::fs::read_dir(out.join(format!("seed_{k}")))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["fig4.summary.yaml"], "seed {k}");
    }
    let c = calibration::load(&out, "fig4").unwrap();
    assert_eq!(c.seeds.len(), 3);
    assert!(c.headline().count() > 0);
    for r in &c.statistics {
        assert_eq!((r.values.len(), r.stderrs.len(), r.scatter.dof), (3, 3, 2));
        assert!(r.scatter.ratio.is_finite(), "{}: {:?}", r.name, r.scatter);
        assert!(
            (0.0..=1.0).contains(&r.scatter.p),
            "{}: {:?}",
            r.name,
            r.scatter
        );
    }
    let md = String::from_utf8(bytes(&out, "fig4.calibration.md")).unwrap();
    assert!(
        md.contains("## Headline statistics") && md.contains("rms ratio"),
        "{md}"
    );
    // A second run computes nothing and writes the same table.
    let table = bytes(&out, "fig4.calibration.yaml");
    let again = repro_ok(&args);
    assert_eq!(
        again.stderr.matches("up to date, skipped").count(),
        3,
        "{}",
        again.stderr
    );
    assert_eq!(bytes(&out, "fig4.calibration.yaml"), table);
    // A summary from other code is not mixed into a table: a shard that
    // does not compute it refuses, naming it, and leaves the table alone.
    let other = summary_path(&out, 2, "fig4");
    let text = std::fs::read_to_string(&other).unwrap();
    let code = summary(&other).code_version;
    let (head, _) = code.rsplit_once(".src-").unwrap();
    std::fs::write(
        &other,
        text.replace(&code, &format!("{head}.src-0000000000000000")),
    )
    .unwrap();
    let mut shard = args.to_vec();
    shard.extend(["--shard", "0/2"]);
    let o = repro(&shard);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains(&other.display().to_string()) && o.stderr.contains("mixes no code"),
        "{}",
        o.stderr
    );
    assert_eq!(bytes(&out, "fig4.calibration.yaml"), table);
}

/// Bad input exits 2 with a message naming the flag and what is allowed,
/// and writes nothing.
#[test]
fn calibrate_refuses_bad_input() {
    let dir = Scratch::new("calibrate-bad");
    let out = dir.join("cal");
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let out_s = out.to_str().unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["calibrate", "fig9", "--out", out_s],
            &["unknown target `fig9`", "fig4"],
        ),
        (
            &["calibrate", "fig4", "--seeds", "0", "--out", out_s],
            &["--seeds", "1..=64"],
        ),
        (
            &["calibrate", "fig4", "--seeds", "65", "--out", out_s],
            &["--seeds", "1..=64"],
        ),
        (
            &["calibrate", "fig4", "--seeds", "two", "--out", out_s],
            &["--seeds"],
        ),
        (
            // The committed summary is at paper quality.
            &["calibrate", "fig4", "--quality", "quick", "--out", out_s],
            &["fig4.summary.yaml", "paper quality", "--rerun-committed"],
        ),
        (
            &[
                "calibrate",
                "fig4",
                "--quality",
                "quick",
                "--rerun-committed",
                "--out",
                file.to_str().unwrap(),
            ],
            &["--out", "not writable"],
        ),
        (
            &["calibrate", "fig4", "--shard", "2/2", "--out", out_s],
            &["--shard", "0 <= K < M"],
        ),
    ];
    for (args, expected) in cases {
        let o = repro(args);
        assert_eq!(o.code, 2, "{args:?}: {}", o.stderr);
        for e in *expected {
            assert!(o.stderr.contains(e), "{args:?}: `{e}` not in {}", o.stderr);
        }
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
        assert_eq!(std::fs::read(&file).unwrap(), b"", "{args:?}");
    }
}

/// `--from-parts`: the shards of one run in independent groups; each
/// group's summary is the target aggregated on its replicas alone, and the
/// parts must reproduce the committed summary, or nothing is written.
#[test]
fn calibrate_from_parts_splits_one_run_into_independent_groups() {
    let dir = Scratch::new("calibrate-parts");
    let root = dir.root("root", "fig4", |t| t.to_string());
    let parts = dir.join("parts");
    let r = root.to_str().unwrap();
    for range in ["0..2", "2..4"] {
        repro_ok(&[
            "--root",
            r,
            "run",
            "fig4",
            "--quality",
            "quick",
            "--replicas",
            range,
            "--out",
            parts.to_str().unwrap(),
        ]);
    }
    repro_ok(&["--root", r, "merge", parts.to_str().unwrap()]);
    let out = dir.join("cal");
    let args = [
        "--root",
        r,
        "calibrate",
        "fig4",
        "--from-parts",
        parts.to_str().unwrap(),
        "--groups",
        "2",
        "--out",
        out.to_str().unwrap(),
    ];
    let o = repro_ok(&args);
    assert!(
        o.stderr.contains("bit for bit; 2 groups of 2"),
        "{}",
        o.stderr
    );
    let c = calibration::load(&out, "fig4").unwrap();
    assert_eq!((c.files.len(), c.replicas), (2, Some(2)));
    let md = String::from_utf8(bytes(&out, "fig4.calibration.md")).unwrap();
    assert!(
        md.starts_with("# Error bars of `fig4` across independent groups of its replicas"),
        "{md}"
    );
    // Group 1 is replicas 2 and 3 alone: the summary a 2-replica run of
    // them gives, whatever the parts' boundaries.
    let g1 = summary(&calibration::group_path(&out, "fig4", 1));
    assert_eq!(g1.replicas, Some(2));
    let committed = summary(&root.join("figures/fig4.summary.yaml"));
    assert_eq!(g1.statistics.len(), committed.statistics.len());
    let i = committed
        .statistics
        .iter()
        .position(|s| s.stderr > 0.0)
        .unwrap();
    assert_ne!(g1.statistics[i].value, committed.statistics[i].value);
    // Three groups do not divide four replicas.
    let mut bad = args.to_vec();
    bad[7] = "3";
    let o = repro(&bad);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr.contains("--groups: 3 does not split 4 replicas"),
        "{}",
        o.stderr
    );
    // A committed summary the parts do not give: refused, nothing written.
    std::fs::remove_dir_all(&out).unwrap();
    let path = root.join("figures/fig4.summary.yaml");
    let text = std::fs::read_to_string(&path).unwrap();
    let first = &committed.statistics[i];
    let edited = text.replacen(&format!("value: {}", first.value), "value: 0.5", 1);
    assert_ne!(edited, text);
    std::fs::write(&path, edited).unwrap();
    let o = repro(&args);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr.contains("is not the committed summary"),
        "{}",
        o.stderr
    );
    assert!(!out.join("fig4.calibration.yaml").exists());
}
