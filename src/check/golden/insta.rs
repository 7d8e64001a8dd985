//! The file format of `golden/<id>.snap`: insta's header between `---`
//! lines, then the snapshot's YAML as insta's emitter writes it. Reading
//! and writing here give byte for byte the file `cargo insta` would write,
//! so that accepting a snapshot with `repro golden accept` or with insta
//! makes the same diff (checked on every committed snapshot).

use super::{Entry, Snapshot};
use std::fmt::Write;
use std::path::Path;

/// The header insta writes above the body (the golden test's source file;
/// the expression is omitted).
const HEADER: &str = "---\nsource: tests/it/golden.rs\n---\n";

/// Reads an insta snapshot file: an insta header between `---` lines, then
/// the YAML body.
pub fn read(path: &Path) -> anyhow::Result<Snapshot> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow::anyhow!("{}: cannot read golden snapshot: {e}", path.display()))?;
    let body = text
        .strip_prefix("---\n")
        .and_then(|rest| rest.split_once("\n---\n"))
        .map(|(_, body)| body)
        .ok_or_else(|| {
            anyhow::anyhow!(
                "{}: not an insta snapshot (no `---` header)",
                path.display()
            )
        })?;
    serde_yaml_ng::from_str(body)
        .map_err(|e| anyhow::anyhow!("{}: invalid golden snapshot: {e}", path.display()))
}

/// The snapshot file's text: insta's header, then the YAML body in insta's
/// layout (two-space indented lists, numbers by Rust's `Display`, a string
/// quoted where YAML would read it as something else).
pub fn text(s: &Snapshot) -> String {
    let mut out = String::from(HEADER);
    let _ = writeln!(out, "target: {}", scalar(&s.target));
    let _ = writeln!(out, "quality: {}", scalar(&s.quality.to_string()));
    let _ = writeln!(out, "seed: {}", s.seed);
    if let Some(r) = s.replicas {
        let _ = writeln!(out, "replicas: {r}");
    }
    out.push_str("statistics:\n");
    for e in &s.statistics {
        entry(&mut out, e);
    }
    out
}

fn entry(out: &mut String, e: &Entry) {
    let _ = writeln!(out, "  - name: {}", scalar(&e.name));
    let _ = writeln!(out, "    value: {}", e.value);
    let _ = writeln!(out, "    stderr: {}", e.stderr);
    if let Some(p) = e.paper {
        let _ = writeln!(out, "    paper: {p}");
    }
    if e.headline {
        out.push_str("    headline: true\n");
    }
    if !e.jackknife.is_empty() {
        let words: Vec<String> = e.jackknife.iter().map(|x| format!("{x:.2}")).collect();
        let _ = writeln!(out, "    jackknife: {}", scalar(&words.join(" ")));
    }
}

/// Writes the snapshot file at `path` atomically.
pub fn write(path: &Path, s: &Snapshot) -> anyhow::Result<()> {
    crate::output::write_atomic(path, text(s).as_bytes())
        .map_err(|e| anyhow::anyhow!("{}: cannot write golden snapshot: {e}", path.display()))
}

/// A string as insta's YAML emitter writes it: plain, or double-quoted with
/// escapes where a reader would take it for a number, a boolean, null or
/// syntax.
fn scalar(v: &str) -> String {
    if !needs_quotes(v) {
        return v.to_string();
    }
    let mut s = String::from("\"");
    for c in v.chars() {
        match c {
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            '\t' => s.push_str("\\t"),
            '\n' => s.push_str("\\n"),
            '\r' => s.push_str("\\r"),
            '\u{8}' => s.push_str("\\b"),
            '\u{c}' => s.push_str("\\f"),
            c if (c as u32) < 0x20 || c == '\u{7f}' => {
                let _ = write!(s, "\\u{:04x}", c as u32);
            }
            c => s.push(c),
        }
    }
    s.push('"');
    s
}

/// insta's rule (`need_quotes` of its vendored emitter).
fn needs_quotes(v: &str) -> bool {
    const WORDS: [&str; 22] = [
        "yes", "Yes", "YES", "no", "No", "NO", "True", "TRUE", "true", "False", "FALSE", "false",
        "on", "On", "ON", "off", "Off", "OFF", "null", "Null", "NULL", "~",
    ];
    v.is_empty()
        || v.starts_with(' ')
        || v.ends_with(' ')
        || v.starts_with(['&', '*', '?', '|', '-', '<', '>', '=', '!', '%', '@'])
        || v.contains(|c: char| {
            matches!(
                c,
                ':' | '{'
                    | '}'
                    | '['
                    | ']'
                    | ','
                    | '#'
                    | '`'
                    | '"'
                    | '\''
                    | '\\'
                    | '\0'..='\x06'
                    | '\t'
                    | '\n'
                    | '\r'
                    | '\x0e'..='\x1a'
                    | '\x1c'..='\x1f'
            )
        })
        || WORDS.contains(&v)
        || v.starts_with('.')
        || v.starts_with("0x")
        || v.parse::<i64>().is_ok()
        || v.parse::<f64>().is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every committed snapshot reads and writes back byte for byte, so
    /// the writer is insta's format wherever it has been used.
    #[test]
    fn every_committed_snapshot_writes_back_unchanged() {
        let dir = crate::scene::project_root().join("golden");
        let mut seen = 0;
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "snap") {
                let on_disk = std::fs::read_to_string(&p).unwrap();
                assert_eq!(text(&read(&p).unwrap()), on_disk, "{}", p.display());
                seen += 1;
            }
        }
        assert!(seen >= 8, "{seen} snapshots");
    }

    #[test]
    fn strings_are_quoted_where_yaml_would_misread_them() {
        assert_eq!(scalar("bulk_gamma.ratio_1"), "bulk_gamma.ratio_1");
        assert_eq!(scalar("-1.50 0.25"), "\"-1.50 0.25\"");
        assert_eq!(scalar("1.5"), "\"1.5\"");
        assert_eq!(scalar("true"), "\"true\"");
        assert_eq!(scalar("a: b"), "\"a: b\"");
        assert_eq!(scalar("say \"x\"\n"), "\"say \\\"x\\\"\\n\"");
        // insta leaves a bell or an escape character unquoted.
        assert_eq!(scalar("a\x07b"), "a\x07b");
    }
}
