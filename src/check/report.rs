//! The generated parts of the literate report (`paper/REPRODUCTION.md`, `paper/ENGINEERING.md`).
//!
//! Everything between `<!-- BEGIN generated:<id>:<part> -->` and the matching
//! `<!-- END generated:<id>:<part> -->` is rewritten from the target's
//! summary (`figures/<id>.summary.yaml`) and scene; nothing there is typed
//! by hand. Parts: `headline` (table of the headline statistics against the
//! paper), `all` (every statistic), `scene` (the scene file), `provenance`
//! (quality, seed, code version), `select:<pattern>` (a table of the
//! statistics whose names start with the pattern, `*` matching any run of
//! characters) and `value:<statistic>`
//! (one number inline).

use crate::output::{Statistic, Summary, format_estimate};
use anyhow::{Context, Result, anyhow, bail};
use std::path::Path;

const BEGIN: &str = "<!-- BEGIN generated:";
const END: &str = "<!-- END generated:";
const CLOSE: &str = " -->";

/// Whether `name` starts with `pattern`, where each `*` of the pattern
/// stands for any run of characters.
fn selects(pattern: &str, name: &str) -> bool {
    let mut parts = pattern.split('*');
    let first = parts.next().unwrap_or("");
    let Some(mut rest) = name.strip_prefix(first) else {
        return false;
    };
    for part in parts {
        match rest.find(part) {
            Some(i) => rest = &rest[i + part.len()..],
            None => return false,
        }
    }
    true
}

fn table(stats: &[&Statistic]) -> String {
    let mut s = String::from("| statistic | paper | reproduced |\n|---|---|---|\n");
    for st in stats {
        let paper = st
            .paper
            .map(|p| format!("{p}"))
            .unwrap_or_else(|| "—".into());
        s.push_str(&format!(
            "| `{}` | {} | {} |\n",
            st.name,
            paper,
            format_estimate(st)
        ));
    }
    s
}

/// Inputs of one target's generated parts.
pub struct TargetParts<'a> {
    /// The target's summary.
    pub summary: &'a Summary,
    /// The scene file's text.
    pub scene_text: &'a str,
}

/// What a marker's id names.
pub enum Source<'a> {
    /// A target's summary and scene.
    Target(TargetParts<'a>),
    /// A Markdown fragment written by a benchmark (`figures/<id>.md`), for
    /// `<!-- BEGIN generated:<id>:markdown -->`.
    Fragment(&'a str),
}

/// Benchmark outputs whose Markdown fragments the report includes.
pub(crate) const FRAGMENTS: &[&str] = &["bench_accuracy", "stress", "stress_long"];

fn generate(part: &str, t: &TargetParts) -> Result<String> {
    let s = t.summary;
    Ok(match part {
        "headline" => table(
            &s.statistics
                .iter()
                .filter(|x| x.headline)
                .collect::<Vec<_>>(),
        ),
        "all" => format!(
            "<details><summary>All {} statistics</summary>\n\n{}\n</details>\n",
            s.statistics.len(),
            table(&s.statistics.iter().collect::<Vec<_>>())
        ),
        "scene" => format!("```yaml\n{}\n```\n", t.scene_text.trim_end()),
        "provenance" => format!(
            "Quality `{}`, base seed {} ({}), code version `{}`.\n",
            s.quality, s.seed, s.seeds, s.code_version
        ),
        _ if part.starts_with("select:") => {
            let pattern = &part["select:".len()..];
            let rows: Vec<&Statistic> = s
                .statistics
                .iter()
                .filter(|x| selects(pattern, &x.name))
                .collect();
            if rows.is_empty() {
                bail!(
                    "no statistic matching `{pattern}` in the {} summary",
                    s.target
                );
            }
            table(&rows)
        }
        _ => match part.strip_prefix("value:") {
            Some(name) => format_estimate(
                s.get(name)
                    .ok_or_else(|| anyhow!("no statistic `{name}` in the {} summary", s.target))?,
            ),
            None => bail!("unknown generated part `{part}`"),
        },
    })
}

/// Rewrites every generated block of `text` for which `lookup(id)` gives
/// the target's parts; blocks of other targets are left as they are.
pub fn rewrite<'a>(text: &str, lookup: &dyn Fn(&str) -> Option<Source<'a>>) -> Result<String> {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(b) = rest.find(BEGIN) {
        let after_begin = &rest[b + BEGIN.len()..];
        let close = after_begin
            .find(CLOSE)
            .ok_or_else(|| anyhow!("unclosed BEGIN marker"))?;
        let key = &after_begin[..close];
        let body_start = b + BEGIN.len() + close + CLOSE.len();
        let end_marker = format!("{END}{key}{CLOSE}");
        let end = rest[body_start..]
            .find(&end_marker)
            .ok_or_else(|| anyhow!("no `{end_marker}` for `{key}`"))?
            + body_start;
        let (id, part) = key
            .split_once(':')
            .ok_or_else(|| anyhow!("marker `{key}` has no part"))?;
        out.push_str(&rest[..body_start]);
        match lookup(id) {
            Some(source) => {
                let inline = part.starts_with("value:");
                let body = match source {
                    Source::Target(parts) => generate(part, &parts),
                    Source::Fragment(md) if part == "markdown" => Ok(md.to_string()),
                    Source::Fragment(_) => Err(anyhow!(
                        "`{id}` is a Markdown fragment: its only part is `markdown`"
                    )),
                }
                .with_context(|| format!("marker `{key}`"))?;
                if !inline {
                    out.push('\n');
                }
                out.push_str(&body);
            }
            None => out.push_str(&rest[body_start..end]),
        }
        out.push_str(&end_marker);
        rest = &rest[end + end_marker.len()..];
    }
    out.push_str(rest);
    Ok(out)
}

/// Rewrites the report at `report` from the summaries in `figures` and the
/// scenes in `scenes`, atomically.
pub fn update(report: &Path, figures: &Path, scenes: &Path) -> Result<Vec<String>> {
    let text =
        std::fs::read_to_string(report).with_context(|| format!("reading {}", report.display()))?;
    let mut loaded = Vec::new();
    for t in crate::targets::TARGETS {
        let sp = figures.join(format!("{}.summary.yaml", t.id));
        let Ok(st) = std::fs::read_to_string(&sp) else {
            continue;
        };
        let summary: Summary =
            serde_yaml_ng::from_str(&st).with_context(|| format!("parsing {}", sp.display()))?;
        let scene_path = scenes.join(format!("{}.yaml", t.id));
        let scene_text = std::fs::read_to_string(&scene_path)
            .with_context(|| format!("reading {}", scene_path.display()))?;
        loaded.push((t.id, summary, scene_text));
    }
    let mut fragments: Vec<(&str, String)> = FRAGMENTS
        .iter()
        .filter_map(|id| {
            let md = std::fs::read_to_string(figures.join(format!("{id}.md"))).ok()?;
            Some((*id, md))
        })
        .collect();
    let summaries: Vec<(&str, &Summary)> = loaded.iter().map(|(i, s, _)| (*i, s)).collect();
    fragments.push(("verdicts", super::verdict::table(&summaries)));
    let lookup = |id: &str| {
        loaded
            .iter()
            .find(|(i, _, _)| *i == id)
            .map(|(_, s, t)| {
                Source::Target(TargetParts {
                    summary: s,
                    scene_text: t,
                })
            })
            .or_else(|| {
                fragments
                    .iter()
                    .find(|(i, _)| *i == id)
                    .map(|(_, md)| Source::Fragment(md))
            })
    };
    let new = rewrite(&text, &lookup)?;
    crate::output::write_atomic(report, new.as_bytes())?;
    Ok(loaded.iter().map(|(i, _, _)| i.to_string()).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn select_patterns_match_prefixes_with_wildcards() {
        assert!(selects(
            "bulk_gamma.gaussian",
            "bulk_gamma.gaussian.ratio_5"
        ));
        assert!(!selects(
            "bulk_gamma.gaussian",
            "centre_gamma.gaussian.ratio_5"
        ));
        assert!(selects(
            "deviation.*.ratio_5.q_100",
            "deviation.phase.n200.ratio_5.q_100"
        ));
        assert!(!selects(
            "deviation.*.ratio_5.q_100",
            "deviation.phase.n200.ratio_25.q_100"
        ));
    }
    use crate::scene::Quality;
    use crate::stats::Estimate;

    #[test]
    fn rewrites_between_markers_only() {
        let summary = Summary {
            target: "t".into(),
            quality: Quality::Quick,
            seed: 7,
            seeds: "s".into(),
            code_version: "v".into(),
            replicas: Some(4),
            statistics: vec![
                Statistic::new(
                    "g",
                    Estimate {
                        value: 0.81234,
                        stderr: 0.0012,
                    },
                )
                .paper(0.8),
            ],
        };
        let text = "a <!-- BEGIN generated:t:value:g -->old<!-- END generated:t:value:g --> b\n\
                    <!-- BEGIN generated:u:headline -->keep<!-- END generated:u:headline -->\n\
                    <!-- BEGIN generated:f:markdown -->old<!-- END generated:f:markdown -->";
        let lookup = |id: &str| match id {
            "t" => Some(Source::Target(TargetParts {
                summary: &summary,
                scene_text: "",
            })),
            "f" => Some(Source::Fragment("| x |\n")),
            _ => None,
        };
        let out = rewrite(text, &lookup).unwrap();
        assert!(out.contains("-->0.8123 ± 0.0012<!--"));
        assert!(out.contains("-->keep<!--"));
        assert!(out.contains("-->\n| x |\n<!--"));
        // Idempotent.
        assert_eq!(rewrite(&out, &lookup).unwrap(), out);
    }
}
