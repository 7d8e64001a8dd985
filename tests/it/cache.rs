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
    assert!(run(&[]).contains(BUILT));
    let summary = bytes(&out, "system.summary.yaml");
    let second = run(&[]);
    assert!(
        second.contains(SKIPPED) && second.contains("skipped; --force rebuilds"),
        "{second}"
    );
    assert!(!second.contains(BUILT), "{second}");
    assert!(run(&["--force"]).contains(BUILT));
    assert_eq!(bytes(&out, "system.summary.yaml"), summary);

    std::fs::remove_file(out.join("system.svg")).unwrap();
    assert!(run(&[]).contains(BUILT), "a missing output must rebuild");
    assert!(run(&[]).contains(SKIPPED));

    s.root("root", "system", |t| format!("{t}# an edit\n"));
    assert!(run(&[]).contains(BUILT), "an edited scene must rebuild");
    assert!(run(&[]).contains(SKIPPED));
}
