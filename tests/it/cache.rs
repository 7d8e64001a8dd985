//! `repro run` skips a target whose outputs are up to date, and rebuilds
//! on `--force`, a changed scene, another quality or a missing output.

use crate::cli::{Scratch, bytes, repro_ok};

const SKIPPED: &str = "system: up to date (hash ";
const BUILT: &str = "system: quick quality in ";

#[test]
fn an_unchanged_target_is_skipped_and_force_rebuilds_it() {
    let s = Scratch::new("cache");
    let out = s.join("out");
    let root = s.root("root", "system", str::to_string);
    let run = |extra: &[&str]| {
        let mut a = vec!["--root", root.to_str().unwrap(), "run", "system"];
        a.extend(["--quality", "quick", "--out", out.to_str().unwrap()]);
        a.extend(extra);
        repro_ok(&a).stderr
    };
    let first = run(&[]);
    assert!(
        first.contains(BUILT) && first.contains("system: running: no key "),
        "{first}"
    );
    let summary = bytes(&out, "system.summary.yaml");
    let second = run(&[]);
    assert!(
        second.contains(SKIPPED) && second.contains("skipped; --force rebuilds"),
        "{second}"
    );
    assert!(!second.contains(BUILT), "{second}");
    let forced = run(&["--force"]);
    assert!(
        forced.contains(BUILT) && forced.contains("system: running: --force"),
        "{forced}"
    );
    assert_eq!(bytes(&out, "system.summary.yaml"), summary);

    std::fs::remove_file(out.join("system.svg")).unwrap();
    let missing = run(&[]);
    assert!(missing.contains(BUILT), "a missing output must rebuild");
    assert!(
        missing.contains("running: system.svg is missing"),
        "{missing}"
    );
    assert!(run(&[]).contains(SKIPPED));

    s.root("root", "system", |t| format!("{t}# an edit\n"));
    let edited = run(&[]);
    assert!(edited.contains(BUILT), "an edited scene must rebuild");
    assert!(edited.contains("running: the scene changed"), "{edited}");
    assert!(run(&[]).contains(SKIPPED));
    let reseeded = run(&["--set", "seed=5"]);
    assert!(reseeded.contains("running: the seed changed"), "{reseeded}");
}
