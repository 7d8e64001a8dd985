//! The code map of ARCHITECTURE.md, checked: no import cycle between sibling
//! modules, the top-level layers in order, and observers that never see the
//! engine. Imports are read from the source text (`crate::`, `super::`,
//! `self::` paths outside `#[cfg(test)]` and comments), lifted to the
//! children of the two modules' common ancestor.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

type Module = Vec<String>;

/// Every module of `src/` (the library and the binary) with its source.
fn modules(src: &Path) -> BTreeMap<Module, String> {
    let mut out = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let rel = path.strip_prefix(src).unwrap().with_extension("");
                let mut m: Module = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(m.last().map(String::as_str), Some("mod" | "lib" | "main")) {
                    m.pop();
                }
                out.insert(m, std::fs::read_to_string(&path).unwrap());
            }
        }
    }
    out
}

/// The source without its tests and line comments.
fn code(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap();
    text.lines()
        .map(|l| l.split("//").next().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The longest known module that `path` (absolute, in segments) lies in.
fn resolve(mods: &BTreeMap<Module, String>, path: &[String]) -> Option<Module> {
    (0..=path.len())
        .rev()
        .map(|k| path[..k].to_vec())
        .find(|m| mods.contains_key(m))
}

/// Module-to-module references, each `(from, to)`.
fn references(mods: &BTreeMap<Module, String>) -> BTreeSet<(Module, Module)> {
    let mut refs = BTreeSet::new();
    for (m, text) in mods {
        let code = code(text);
        let bytes = code.as_bytes();
        // The binary (`main`, `cli`) reaches the library as `repro::`.
        for head in ["crate::", "repro::", "super::", "self::"] {
            let mut at = 0;
            while let Some(k) = code[at..].find(head) {
                let start = at + k;
                at = start + head.len();
                if start > 0
                    && (bytes[start - 1].is_ascii_alphanumeric() || bytes[start - 1] == b'_')
                {
                    continue;
                }
                // The path: segments of identifiers joined by `::`.
                let rest = &code[start..];
                let end = rest
                    .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':'))
                    .unwrap_or(rest.len());
                let segs: Vec<String> = rest[..end]
                    .split("::")
                    .filter(|s| !s.is_empty())
                    .map(String::from)
                    .collect();
                let mut base: Module = match segs[0].as_str() {
                    "crate" | "repro" => Vec::new(),
                    "self" => m.clone(),
                    _ => m[..m.len().saturating_sub(1)].to_vec(),
                };
                let mut tail = &segs[1..];
                while tail.first().is_some_and(|s| s == "super") {
                    base.pop();
                    tail = &tail[1..];
                }
                let mut path = base;
                path.extend(tail.iter().cloned());
                let Some(target) = resolve(mods, &path) else {
                    continue;
                };
                let mut targets = vec![target.clone()];
                // A group `a::{b, c}` names submodules too.
                if rest[end..].starts_with('{') {
                    let close = rest[end..].find('}').unwrap_or(0);
                    for name in rest[end + 1..end + close].split([',', ' ', '\n']) {
                        let mut sub = target.clone();
                        sub.push(name.trim().to_string());
                        if mods.contains_key(&sub) {
                            targets.push(sub);
                        }
                    }
                }
                for t in targets {
                    refs.insert((m.clone(), t));
                }
            }
        }
    }
    refs
}

/// References lifted to the children of the common ancestor of both ends;
/// a module's references to its own ancestors or descendants are dropped.
fn sibling_edges(refs: &BTreeSet<(Module, Module)>) -> BTreeSet<(Module, Module)> {
    refs.iter()
        .filter_map(|(a, b)| {
            let k = a.iter().zip(b).take_while(|(x, y)| x == y).count();
            (k < a.len() && k < b.len()).then(|| (a[..=k].to_vec(), b[..=k].to_vec()))
        })
        .collect()
}

/// The strongly connected components of more than one module.
fn cycles(edges: &BTreeSet<(Module, Module)>) -> Vec<Vec<Module>> {
    let nodes: BTreeSet<&Module> = edges.iter().flat_map(|(a, b)| [a, b]).collect();
    let reach = |from: &Module| {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(n) = stack.pop() {
            for (a, b) in edges {
                if *a == n && seen.insert(b.clone()) {
                    stack.push(b.clone());
                }
            }
        }
        seen
    };
    let reachable: BTreeMap<&Module, BTreeSet<Module>> =
        nodes.iter().map(|&n| (n, reach(n))).collect();
    let mut done = BTreeSet::new();
    let mut out = Vec::new();
    for &n in &nodes {
        if done.contains(n) || !reachable[n].contains(n) {
            continue;
        }
        let comp: Vec<Module> = nodes
            .iter()
            .filter(|&&m| reachable[n].contains(m) && reachable[m].contains(n))
            .map(|&m| m.clone())
            .collect();
        done.extend(comp.iter().cloned());
        out.push(comp);
    }
    out
}

fn show(m: &Module) -> String {
    m.join("::")
}

fn src() -> BTreeMap<Module, String> {
    modules(&repro::scene::project_root().join("src"))
}

#[test]
fn no_import_cycle_between_sibling_modules() {
    let found = cycles(&sibling_edges(&references(&src())));
    let text: Vec<String> = found
        .iter()
        .map(|c| c.iter().map(show).collect::<Vec<_>>().join(" <-> "))
        .collect();
    assert!(text.is_empty(), "import cycles: {text:?}");
}

/// The layers of ARCHITECTURE.md: a top-level module imports only modules
/// of its own layer or above (smaller numbers).
const LAYERS: &[(&str, u8)] = &[
    ("seeds", 1),
    ("provenance", 1),
    ("models", 1),
    ("stats", 1),
    ("paper", 2),
    ("scene", 2),
    ("output", 3),
    ("target", 3),
    ("targets", 4),
    ("render", 5),
    ("check", 5),
    ("pipeline", 5),
    ("calibration", 5),
    ("tools", 5),
    ("stress", 5),
    ("cli", 6),
];

#[test]
fn top_level_modules_import_only_their_layer_and_above() {
    let layer = |m: &Module| {
        LAYERS
            .iter()
            .find(|(n, _)| m.first().is_some_and(|f| f == n))
            .map(|&(_, l)| l)
    };
    let mut wrong = Vec::new();
    for (a, b) in sibling_edges(&references(&src())) {
        if a.len() != 1 {
            continue;
        }
        let (la, lb) = (layer(&a), layer(&b));
        assert!(
            la.is_some() && lb.is_some(),
            "{} or {} is missing from LAYERS and ARCHITECTURE.md",
            show(&a),
            show(&b)
        );
        if lb > la {
            wrong.push(format!("{} -> {}", show(&a), show(&b)));
        }
    }
    assert!(wrong.is_empty(), "imports from a lower layer: {wrong:?}");
}

#[test]
fn observers_see_a_view_never_the_engine() {
    let engine: Module = ["models", "edmd", "engine"].map(String::from).to_vec();
    let bad: Vec<String> = references(&src())
        .into_iter()
        .filter(|(a, b)| {
            a.starts_with(&["models".into(), "edmd".into(), "observers".into()]) && *b == engine
        })
        .map(|(a, _)| show(&a))
        .collect();
    assert!(bad.is_empty(), "observers importing the engine: {bad:?}");
}

#[test]
fn the_checker_sees_a_cycle_and_a_layer_breach() {
    let m = |s: &str| s.split("::").map(String::from).collect::<Module>();
    let mut mods = BTreeMap::new();
    mods.insert(m("a"), "use crate::b::x::Thing;".to_string());
    mods.insert(m("b"), String::new());
    mods.insert(
        m("b::x"),
        "use super::super::a::f; // crate::c::ignored".to_string(),
    );
    mods.insert(m("c"), String::new());
    let refs = references(&mods);
    assert!(refs.contains(&(m("a"), m("b::x"))));
    assert!(refs.contains(&(m("b::x"), m("a"))));
    assert!(
        !refs.iter().any(|(_, b)| *b == m("c")),
        "comments are not imports"
    );
    assert_eq!(cycles(&sibling_edges(&refs)), vec![vec![m("a"), m("b")]]);
}

/// One row of ARCHITECTURE.md's "Import rules" table: a top-level module,
/// the modules it imports (exactly), and whether it may do I/O.
struct Rule {
    module: String,
    imports: BTreeSet<String>,
    io: bool,
}

/// The "Import rules" table of ARCHITECTURE.md: rows
/// `| `m` | `a`, `b` | yes/no |`, the second column `nothing` for none.
fn rules() -> Vec<Rule> {
    let text =
        std::fs::read_to_string(repro::scene::project_root().join("ARCHITECTURE.md")).unwrap();
    let table = text
        .split("## Import rules")
        .nth(1)
        .expect("ARCHITECTURE.md has a section `## Import rules`");
    let names = |cell: &str| -> BTreeSet<String> {
        cell.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    };
    table
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .skip(2)
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            let module = names(cells[1]).into_iter().next().expect("a module name");
            Rule {
                module,
                imports: names(cells[2]),
                io: cells[3].starts_with("yes"),
            }
        })
        .collect()
}

/// Which top-level modules each top-level module imports.
fn top_level_imports() -> BTreeMap<String, BTreeSet<String>> {
    let mods = src();
    let mut out: BTreeMap<String, BTreeSet<String>> = mods
        .keys()
        .filter(|m| m.len() == 1)
        .map(|m| (m[0].clone(), BTreeSet::new()))
        .collect();
    for (a, b) in sibling_edges(&references(&mods)) {
        if a.len() == 1 {
            out.entry(a[0].clone()).or_default().insert(b[0].clone());
        }
    }
    out
}

/// Whether module `m`'s code (tests and comments aside) touches files,
/// streams or the terminal.
fn does_io(m: &str) -> Vec<String> {
    const IO: [&str; 7] = [
        "std::fs",
        "std::io",
        "File::",
        "println!",
        "eprintln!",
        "print!",
        "stdout()",
    ];
    src()
        .iter()
        .filter(|(k, _)| k.first().is_some_and(|f| f == m))
        .flat_map(|(k, text)| {
            let code = code(text);
            IO.iter()
                .filter(|w| code.contains(**w))
                .map(|w| format!("{} uses {w}", show(k)))
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn every_module_imports_what_the_map_says_and_no_more() {
    let actual = top_level_imports();
    let rules = rules();
    let mut wrong = Vec::new();
    for (m, imports) in &actual {
        if m == "main" || m == "lib" {
            continue;
        }
        let Some(rule) = rules.iter().find(|r| r.module == *m) else {
            wrong.push(format!(
                "`{m}` has no row in ARCHITECTURE.md's import rules"
            ));
            continue;
        };
        let extra: Vec<_> = imports.difference(&rule.imports).collect();
        let unused: Vec<_> = rule.imports.difference(imports).collect();
        if !extra.is_empty() || !unused.is_empty() {
            wrong.push(format!(
                "`{m}` imports {imports:?}; the map says {:?}",
                rule.imports
            ));
        }
        if !rule.io {
            wrong.extend(does_io(m));
        }
    }
    for r in &rules {
        if !actual.contains_key(&r.module) {
            wrong.push(format!(
                "the map has a row for `{}`, which does not exist",
                r.module
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn only_the_binary_knows_the_command_line() {
    let bad: Vec<String> = src()
        .iter()
        .filter(|(m, _)| m.first().is_some_and(|f| f != "cli"))
        .filter(|(_, text)| code(text).contains("clap"))
        .map(|(m, _)| show(m))
        .collect();
    assert!(
        bad.is_empty(),
        "modules naming clap outside the binary: {bad:?}"
    );
}
