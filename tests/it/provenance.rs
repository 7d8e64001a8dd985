//! Every committed figure comes from a committed tree: each summary under
//! `figures/` records a code version without `-dirty`, whose source hash is
//! the hash of the sources this test was built from, and so does every
//! calibration under `calibration/`. The flow (README, "Two commands"):
//! commit the code, run `make figures` (and `make calibrate`), commit the
//! results.

use repro::output::Summary;
use repro::scene;

/// Why a summary's `code_version` does not vouch for the present sources
/// `here` (this build's code version), if it does not.
fn stale(recorded: &str, here: &str) -> Option<String> {
    let source = |v: &str| v.rsplit_once(".src-").map(|(_, h)| h.to_string());
    if recorded.contains("-dirty") {
        return Some(format!("`{recorded}` was built from uncommitted sources"));
    }
    match (source(recorded), source(here)) {
        (Some(a), Some(b)) if a == b => None,
        _ => Some(format!(
            "`{recorded}` was built from other sources than this tree (`{here}`): run `make figures`"
        )),
    }
}

/// Why a study run by name (`Target::in_all` false, hours of compute)
/// does not come from committed code, if it does not: it may come from an
/// earlier commit than these sources, which its summary names and the
/// report prints, if that commit is clean and in this history (`git
/// checkout <commit> && make <study>` rebuilds it bit for bit).
fn stale_study(recorded: &str, here: &str, root: &std::path::Path) -> Option<String> {
    let why = stale(recorded, here)?;
    if recorded.contains("-dirty") {
        return Some(why);
    }
    let commit = recorded
        .split_once('+')
        .and_then(|(_, rest)| rest.split_once(".src-"))
        .map(|(c, _)| c)
        .filter(|c| !c.is_empty() && c.chars().all(|x| x.is_ascii_hexdigit()))?;
    let ancestor = std::process::Command::new("git")
        .args(["merge-base", "--is-ancestor", commit, "HEAD"])
        .current_dir(root)
        .status()
        .is_ok_and(|s| s.success());
    (!ancestor).then(|| format!("{why}, and its commit {commit} is not in this history"))
}

#[test]
fn committed_summaries_come_from_these_committed_sources() {
    let root = scene::project_root();
    let dir = root.join("figures");
    let here = repro::provenance::code_version();
    let mut bad = Vec::new();
    let mut seen = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if !path.to_string_lossy().ends_with(".summary.yaml") {
            continue;
        }
        let s: Summary = serde_yaml_ng::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        seen.push(s.target.clone());
        let in_all = repro::targets::TARGETS
            .iter()
            .find(|t| t.id == s.target)
            .is_none_or(|t| t.in_all);
        let why = if in_all {
            stale(&s.code_version, &here)
        } else {
            stale_study(&s.code_version, &here, &root)
        };
        if let Some(why) = why {
            bad.push(format!("{}: {why}", path.display()));
        }
    }
    // Every target `--all` runs has its own summary; a study run by name
    // (height_long) may not have been run yet.
    let missing: Vec<&str> = repro::targets::TARGETS
        .iter()
        .filter(|t| t.in_all && !seen.iter().any(|id| id == t.id))
        .map(|t| t.id)
        .collect();
    assert!(
        missing.is_empty(),
        "no summary in {} of {missing:?}",
        dir.display()
    );
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The committed calibrations (`calibration/`, written by `make
/// calibrate`) come from the committed sources like the figures: every
/// rerun's summary and every table, and each table is what its summaries
/// give now (so that it cannot go stale against `figures/`, its seed 0).
#[test]
fn committed_calibrations_come_from_these_committed_sources() {
    let root = scene::project_root();
    let dir = root.join("calibration");
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return;
    };
    let here = repro::provenance::code_version();
    let mut bad = Vec::new();
    let mut paths: Vec<_> = entries.map(|e| e.unwrap().path()).collect();
    for seed_dir in paths.clone().iter().filter(|p| p.is_dir()) {
        paths.extend(
            std::fs::read_dir(seed_dir)
                .unwrap()
                .map(|e| e.unwrap().path()),
        );
    }
    for path in paths {
        let name = path.to_string_lossy().into_owned();
        let read = || std::fs::read_to_string(&path).unwrap();
        let code = if name.ends_with(".summary.yaml") {
            serde_yaml_ng::from_str::<Summary>(&read())
                .unwrap()
                .code_version
        } else if let Some(id) = name
            .strip_suffix(".calibration.yaml")
            .and_then(|stem| stem.rsplit('/').next())
        {
            let table = repro::calibration::load(&dir, id).unwrap();
            let summaries: Vec<(String, Summary)> = table
                .files
                .iter()
                .map(|f| {
                    let text = std::fs::read_to_string(root.join(f)).unwrap();
                    (f.clone(), serde_yaml_ng::from_str(&text).unwrap())
                })
                .collect();
            match repro::calibration::Calibration::of(&summaries) {
                Ok(now) if now == table => {}
                Ok(_) => bad.push(format!(
                    "{name}: not what its summaries give (run `make calibrate`)"
                )),
                Err(e) => bad.push(format!("{name}: {e:#}")),
            }
            table.code_version
        } else {
            continue;
        };
        if let Some(why) = stale(&code, &here) {
            bad.push(format!("{name}: {why} (run `make calibrate`)"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn a_dirty_or_stale_code_version_is_refused() {
    let here = "0.1.0+abc123.src-00ff";
    assert!(stale("0.1.0+abc123.src-00ff", here).is_none());
    assert!(
        stale("0.1.0+def456.src-00ff", here).is_none(),
        "the commit may differ"
    );
    assert!(
        stale("0.1.0+abc123-dirty.src-00ff", here)
            .unwrap()
            .contains("uncommitted")
    );
    assert!(
        stale("0.1.0+abc123.src-1234", here)
            .unwrap()
            .contains("make figures")
    );
    assert!(stale("garbage", here).is_some());
    let root = scene::project_root();
    assert!(
        stale_study("0.1.0+0000000000aa.src-1234", here, &root).is_some(),
        "a commit outside the history"
    );
    assert!(stale_study("0.1.0+abc123-dirty.src-1234", here, &root).is_some());
}

/// The README's status and every generated block of the report are what
/// `repro report` writes from the committed summaries, timings and tree:
/// a number in them cannot go stale.
#[test]
fn generated_documents_are_current() {
    let root = scene::project_root();
    let (figures, scenes) = (root.join("figures"), root.join("paper").join("scenes"));
    let mut stale = Vec::new();
    for doc in repro::check::report::DOCUMENTS {
        let text = std::fs::read_to_string(root.join(doc)).unwrap();
        let now = repro::check::report::regenerate(&text, &root, &figures, &scenes).unwrap();
        if now != text {
            let line = text
                .lines()
                .zip(now.lines())
                .position(|(a, b)| a != b)
                .map_or(text.lines().count().min(now.lines().count()), |k| k);
            stale.push(format!("{doc}, from line {}", line + 1));
        }
    }
    assert!(
        stale.is_empty(),
        "not what `repro report` writes now (run `make figures` or `repro report`): {}",
        stale.join("; ")
    );
}
