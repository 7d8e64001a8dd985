//! Every scene key with a numeric range: the range `repro scene` prints is
//! the range the scene's validation enforces. Each committed scene's key is
//! set just outside each end of its printed range (it must fail, naming the
//! key and its range) and just inside (an open upper end: a large value),
//! where the scene must pass, or fail only on a constraint other than the
//! key's range (a relation with other fields, such as the area fraction a
//! short box gives); every key passes outright at one probe at least.

use repro::scene::keys::{self, Key, Range};
use repro::scene::overrides::{self, Override};
use repro::scene::{self, SceneError};
use repro::targets::TARGETS;
use std::collections::HashSet;

/// A value allowed or not at one end of a range.
#[derive(Clone, Copy, Debug)]
struct Probe {
    value: f64,
    allowed: bool,
}

/// The probes of `range`: each end just inside and just outside.
fn probes(range: Range) -> Vec<Probe> {
    let p = |value, allowed| Probe { value, allowed };
    match range {
        Range::Words => Vec::new(),
        Range::Real {
            lo,
            lo_closed,
            hi,
            hi_closed,
        } => {
            let step = |x: f64| x.abs().max(1.0) * 1e-6;
            let mut v = if lo_closed {
                vec![p(lo - step(lo), false), p(lo, true)]
            } else {
                vec![p(lo, false), p(lo + step(lo), true)]
            };
            // Well inside, for keys whose ends other fields limit.
            let mid = if hi.is_infinite() {
                lo.abs().max(1.0) * 2.0
            } else {
                (lo + hi) / 2.0
            };
            v.push(p(mid, true));
            if hi.is_infinite() {
                v.push(p(lo.abs().max(1.0) * 1e3, true));
            } else if hi_closed {
                v.extend([p(hi, true), p(hi + step(hi), false)]);
            } else {
                v.extend([p(hi - step(hi), true), p(hi, false)]);
            }
            v
        }
        Range::Whole { min, max, even } => {
            let mut v = vec![p(min as f64, true)];
            if min > 0 {
                v.push(p((min - 1) as f64, false));
            }
            if even {
                v.push(p((min + 1) as f64, false));
            }
            match max {
                Some(m) => v.extend([p(m as f64, true), p((m + 1) as f64, false)]),
                None => v.push(p((min * 1000) as f64, true)),
            }
            v
        }
    }
}

/// Overrides that make room for a value at an end of a range that the
/// rest of the committed scene would refuse for another reason (the check
/// under test is the key's own).
fn room(key: &str, value: f64) -> Vec<String> {
    let leaf = key.rsplit('.').next().unwrap();
    let block = key.strip_suffix(leaf).unwrap();
    match leaf {
        // As many discs as allowed need a box big enough to hold them.
        "n_per_species" if value > 1e6 => ["lx=1e5", "lz=1e5", "cell_size=10"]
            .map(|s| format!("{block}{s}"))
            .to_vec(),
        // The largest box needs wider cells, and the fewest discs.
        "lx" | "lz" if value > 1e4 => [format!("{block}cell_size=10")].to_vec(),
        _ => Vec::new(),
    }
}

/// Whether an error's allowed values are a range (as [`Key::check`] words
/// it), not a relation with other fields.
fn is_range(allowed: &str) -> bool {
    allowed.starts_with(['(', '['])
        || allowed.starts_with("whole numbers")
        || allowed.starts_with("even whole numbers")
}

/// A YAML number: whole numbers without a fraction, so that integer fields parse.
fn yaml(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:?}")
    }
}

/// Loads scene `text` of `id` with `sets` applied.
fn load(id: &str, text: &str, sets: &[String]) -> Result<(), SceneError> {
    let t = TARGETS.iter().find(|t| t.id == id).unwrap();
    let overrides: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    let text = overrides::apply(text, &overrides).unwrap();
    t.load(&text, &scene::path(&scene::project_root(), id))
        .map(|_| ())
}

/// Probes `key` at `path` of scene `id`, whose value there is `value`
/// (a list: its first element is probed). Returns the failures.
fn probe(
    id: &str,
    text: &str,
    path: &str,
    value: &str,
    key: &Key,
    pre: &[String],
    passed: &mut HashSet<&'static str>,
) -> Vec<String> {
    let mut failures = Vec::new();
    // The key's own errors: its range (a number) or its words (a list).
    let outside = probes(key.range).iter().find(|p| !p.allowed).unwrap().value;
    let own = [
        key.check_at(path, outside).unwrap_err().allowed,
        key.allowed(),
    ];
    let printed = keys::lookup(path).unwrap().1;
    if !printed.contains(&key.range.text()) {
        failures.push(format!(
            "{id}: {path}: printed `{printed}` lacks `{}`",
            key.range.text()
        ));
    }
    let list = value.starts_with('[');
    for Probe { value: v, allowed } in probes(key.range) {
        let set = if list {
            let rest = value.trim_start_matches('[').trim_end_matches(']');
            let tail = rest.split_once(", ").map_or("", |(_, t)| t);
            let items = if tail.is_empty() {
                yaml(v)
            } else if key.pattern == "boxes.heights" {
                // One height: a longer list might not stay increasing.
                yaml(v)
            } else {
                format!("{}, {tail}", yaml(v))
            };
            format!("{path}=[{items}]")
        } else {
            format!("{path}={}", yaml(v))
        };
        let mut sets = pre.to_vec();
        sets.extend(room(path, v));
        sets.push(set.clone());
        let mut got = load(id, text, &sets);
        // A whole-number field reads the next whole number as just inside.
        if allowed && matches!(got, Err(SceneError::Parse(..))) && v.fract() != 0.0 {
            let n = sets.len();
            sets[n - 1] = set.replace(&yaml(v), &yaml(v.ceil()));
            got = load(id, text, &sets);
        }
        match (allowed, got) {
            (true, Ok(())) => {
                passed.insert(key.pattern);
            }
            // Refused for its relation with other fields, or on another
            // field: not by a range of its own.
            (true, Err(SceneError::Field(_, e)))
                if !own.contains(&e.allowed)
                    && (!is_range(&e.allowed)
                        || (e.field != path && e.field != format!("{path}[0]"))) => {}
            (false, Err(SceneError::Field(_, e)))
                if (e.field == path || e.field == format!("{path}[0]"))
                    && own.contains(&e.allowed) => {}
            // An integer field refuses a negative or fractional value by its type.
            (false, Err(SceneError::Parse(..))) if v < 0.0 || v.fract() != 0.0 => {}
            (_, got) => failures.push(format!(
                "{id}: --set {} ({}): {got:?}",
                sets.join(" --set "),
                if allowed { "inside" } else { "outside" }
            )),
        }
    }
    failures
}

/// Keys no committed scene sets, probed where they may be given: (target,
/// overrides that make room for the key, the key path).
const ABSENT: &[(&str, &[&str], &str)] = &[
    (
        "fig1",
        &["system.n_per_species=null"],
        "system.area_fraction",
    ),
    ("fig1", &[], "system.heavy_fraction"),
    ("height", &[], "boxes.heavy_fraction"),
    (
        "fig1",
        &["profile.sampling=snapshots"],
        "profile.sample_interval",
    ),
    (
        "sweep_gamma",
        &[
            "sweep.values=null",
            "sweep.from=1",
            "sweep.to=100",
            "sweep.spacing=log",
        ],
        "sweep.points",
    ),
];

#[test]
fn printed_ranges_are_the_enforced_ranges() {
    let root = scene::project_root();
    let mut failures = Vec::new();
    let mut probed = HashSet::new();
    let mut passed = HashSet::new();
    for t in TARGETS {
        let text = scene::read(&scene::path(&root, t.id)).unwrap();
        let mut cases: Vec<(String, String, Vec<String>)> = keys::leaves(&text)
            .unwrap()
            .into_iter()
            .map(|(k, v)| (k, v, Vec::new()))
            .collect();
        for (id, pre, path) in ABSENT {
            if *id == t.id {
                let pre: Vec<String> = pre.iter().map(|s| s.to_string()).collect();
                cases.push((path.to_string(), "0.5".into(), pre));
            }
        }
        for (path, value, pre) in cases {
            let Some(key) = keys::find(&path) else {
                continue;
            };
            if key.range == Range::Words {
                continue;
            }
            probed.insert(key.pattern);
            failures.extend(probe(t.id, &text, &path, &value, key, &pre, &mut passed));
        }
    }
    let unprobed: Vec<&str> = keys::TABLES
        .iter()
        .flat_map(|t| t.iter())
        .filter(|k| k.range != Range::Words && !probed.contains(k.pattern))
        .map(|k| k.pattern)
        .collect();
    let never_passed: Vec<&&str> = probed.difference(&passed).collect();
    assert!(
        failures.is_empty() && unprobed.is_empty() && never_passed.is_empty(),
        "{}\nranged keys never probed: {unprobed:?}\nkeys passing at no probe: {never_passed:?}",
        failures.join("\n")
    );
}
