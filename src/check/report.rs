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
//! (one number inline). A fragment's only part is `markdown`: the
//! benchmarks' Markdown (`figures/<id>.md`), the verdict table (`verdicts`),
//! the sentences on model 2's pair selection (`pair_selection`) and the
//! project's status for the README (`status`).

use crate::output::{RunTime, Statistic, Summary, format_estimate, selects};
use anyhow::{Context, Result, anyhow, bail};
use std::path::Path;

const BEGIN: &str = "<!-- BEGIN generated:";
const END: &str = "<!-- END generated:";
const CLOSE: &str = " -->";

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

/// The README's status block: every target with its replicas and the time
/// of its last computed run (`<id>.time.yaml`), their total, and the number
/// of tests, counted from the `#[test]` attributes under `src/` and `tests/`.
fn status(root: &Path, summaries: &[(&str, &Summary)], figures: &Path) -> Result<String> {
    let mut md =
        String::from("| target | what it computes | replicas | last run |\n|---|---|---|---|\n");
    let mut total = 0.0;
    let mut threads = Vec::new();
    for t in crate::targets::TARGETS {
        let replicas = summaries
            .iter()
            .find(|(id, _)| *id == t.id)
            .and_then(|(_, s)| s.replicas.map(|r| format!("{r} ({})", s.quality)))
            .unwrap_or_else(|| "not run".into());
        let path = RunTime::path(figures, t.id);
        let time = match std::fs::read_to_string(&path) {
            Ok(text) => {
                let r: RunTime = serde_yaml_ng::from_str(&text)
                    .with_context(|| format!("parsing {}", path.display()))?;
                total += r.seconds;
                threads.push(r.threads);
                format!("{:.0} s on {} threads", r.seconds, r.threads)
            }
            Err(_) => "not timed".into(),
        };
        md.push_str(&format!(
            "| `{}` | {} | {replicas} | {time} |\n",
            t.id,
            t.description.replace('|', "\\|")
        ));
    }
    threads.sort_unstable();
    threads.dedup();
    md.push_str(&format!(
        "\nThe last runs took {:.0} s in all (wall time{}, build excluded).",
        total,
        match threads.as_slice() {
            [n] => format!(" on {n} threads"),
            _ => String::new(),
        }
    ));
    let (unit, integration) = (
        count_tests(&root.join("src"))?,
        count_tests(&root.join("tests"))?,
    );
    md.push_str(&format!(
        " The tests are {unit} unit tests beside the code and {integration} in the \
         integration binary `tests/it`, {} in all.\n",
        unit + integration
    ));
    Ok(md)
}

/// `#[test]` attributes in the Rust files under `dir`, recursively.
fn count_tests(dir: &Path) -> Result<usize> {
    let mut n = 0;
    for entry in std::fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        if path.is_dir() {
            n += count_tests(&path)?;
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path)
                .with_context(|| format!("reading {}", path.display()))?;
            n += text.lines().filter(|l| l.trim() == "#[test]").count();
        }
    }
    Ok(n)
}

/// Every target's summary found in `dir` (`<id>.summary.yaml`), in the
/// table's order; a target without one is left out.
pub fn load_summaries(dir: &Path) -> Result<Vec<(&'static str, Summary)>> {
    let mut loaded = Vec::new();
    for t in crate::targets::TARGETS {
        let sp = dir.join(format!("{}.summary.yaml", t.id));
        let Ok(st) = std::fs::read_to_string(&sp) else {
            continue;
        };
        let summary: Summary =
            serde_yaml_ng::from_str(&st).with_context(|| format!("parsing {}", sp.display()))?;
        loaded.push((t.id, summary));
    }
    Ok(loaded)
}

/// The directories of the reruns at other seeds, `<calibration>/seed_<k>`,
/// in increasing k.
fn seed_dirs(calibration: &Path) -> Vec<std::path::PathBuf> {
    let mut dirs: Vec<(u64, std::path::PathBuf)> = std::fs::read_dir(calibration)
        .into_iter()
        .flatten()
        .filter_map(|e| {
            let path = e.ok()?.path();
            let k = path
                .file_name()?
                .to_str()?
                .strip_prefix("seed_")?
                .parse()
                .ok()?;
            path.is_dir().then_some((k, path))
        })
        .collect();
    dirs.sort();
    dirs.into_iter().map(|(_, p)| p).collect()
}

/// The verdict table of the summaries in `dir`, with the seed column from
/// the reruns under `calibration` where there are any.
pub fn verdicts(dir: &Path, calibration: Option<&Path>) -> Result<String> {
    let loaded = load_summaries(dir)?;
    let summaries: Vec<(&str, &Summary)> = loaded.iter().map(|(i, s)| (*i, s)).collect();
    let source = dir.display().to_string();
    let mut seeds = Vec::new();
    for d in calibration.map(seed_dirs).unwrap_or_default() {
        let other = load_summaries(&d)?;
        let refs: Vec<(&str, &Summary)> = other.iter().map(|(i, s)| (*i, s)).collect();
        let name = d.display().to_string();
        seeds.push(super::verdict::judge_all(&super::verdict::Results::new(
            &refs, &name,
        )));
    }
    Ok(super::verdict::table(
        &super::verdict::Results::new(&summaries, &source),
        &seeds,
    ))
}

/// The independent runs each calibration compares, for the table's head:
/// `8 seeds` of a rerun target, `7 replica groups` of a run by name.
fn runs_shown(
    tables: &std::collections::BTreeMap<String, Option<crate::calibration::Calibration>>,
) -> String {
    let mut kinds: Vec<String> = tables
        .iter()
        .filter_map(|(id, t)| t.as_ref().map(|t| (id, t)))
        .map(|(id, t)| match t.grouped() {
            true => format!("{} replica groups ({id})", t.seeds.len()),
            false => format!("{} seeds", t.seeds.len()),
        })
        .collect();
    kinds.sort();
    kinds.dedup();
    kinds.join(", ")
}

/// How the statistics the verdicts read scatter across the calibration
/// seeds: for each, the ratio of the seed-to-seed scatter to its quoted
/// error and the chi-squared p (`calibration/<id>.calibration.yaml`), with
/// the root mean square of the ratios and the count of small p against
/// the count chance gives.
pub fn verdict_inputs(dir: &Path, calibration: &Path) -> Result<String> {
    let loaded = load_summaries(dir)?;
    let summaries: Vec<(&str, &Summary)> = loaded.iter().map(|(i, s)| (*i, s)).collect();
    let results = super::verdict::Results::new(&summaries, "");
    super::verdict::judge_all(&results);
    let mut tables = std::collections::BTreeMap::new();
    let mut rows = Vec::new();
    let mut missing = 0;
    for (id, name) in results.inputs() {
        if !tables.contains_key(&id) {
            let table = crate::calibration::load(calibration, &id).ok();
            tables.insert(id.clone(), table);
        }
        let Some(row) = tables[&id].as_ref().and_then(|t| t.get(&name)) else {
            missing += 1;
            continue;
        };
        rows.push((id, row.clone()));
    }
    if rows.is_empty() {
        return Ok(format!(
            "No calibration of the verdicts' inputs under {} ({missing} inputs).\n",
            calibration.display()
        ));
    }
    let n = rows.len() as f64;
    let rms = (rows
        .iter()
        .map(|(_, r)| r.scatter.ratio.powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    let small = rows.iter().filter(|(_, r)| r.scatter.p < 0.05).count();
    let mut s = format!(
        "{} statistics read by the verdicts with a quoted error, calibrated at {}: \
         root mean square ratio {rms:.2}; {small} with p < 0.05 where chance gives {:.1}{}.\n\n\
         | target | statistic | ratio | p |\n|---|---|---|---|\n",
        rows.len(),
        runs_shown(&tables),
        0.05 * n,
        if missing > 0 {
            format!(" ({missing} exact or not calibrated)")
        } else {
            String::new()
        }
    );
    for (id, r) in &rows {
        s.push_str(&format!(
            "| {id} | `{}` | {:.2} | {:.3} |\n",
            r.name, r.scatter.ratio, r.scatter.p
        ));
    }
    Ok(s)
}

/// `text` with every generated block rewritten from the summaries and
/// timings in `figures`, the scenes in `scenes` and, for the status, the
/// project tree at `root`.
pub fn regenerate(text: &str, root: &Path, figures: &Path, scenes: &Path) -> Result<String> {
    let mut loaded = Vec::new();
    for (id, summary) in load_summaries(figures)? {
        let scene_path = scenes.join(format!("{id}.yaml"));
        let scene_text = std::fs::read_to_string(&scene_path)
            .with_context(|| format!("reading {}", scene_path.display()))?;
        loaded.push((id, summary, scene_text));
    }
    let mut fragments: Vec<(&str, String)> = FRAGMENTS
        .iter()
        .filter_map(|id| {
            let md = std::fs::read_to_string(figures.join(format!("{id}.md"))).ok()?;
            Some((*id, md))
        })
        .collect();
    let summaries: Vec<(&str, &Summary)> = loaded.iter().map(|(i, s, _)| (*i, s)).collect();
    fragments.push((
        "verdicts",
        verdicts(figures, Some(&root.join("calibration")))?,
    ));
    fragments.push(("references", super::references::table(&summaries)));
    fragments.push((
        "verdict_inputs",
        verdict_inputs(figures, &root.join("calibration"))?,
    ));
    fragments.push(("pair_selection", super::verdict::pair_selection(&summaries)));
    fragments.push(("status", status(root, &summaries, figures)?));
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
    rewrite(text, &lookup)
}

/// Rewrites the document at `path` in place, atomically (see [`regenerate`]).
pub fn update(path: &Path, root: &Path, figures: &Path, scenes: &Path) -> Result<()> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let new = regenerate(&text, root, figures, scenes)?;
    crate::output::write_atomic(path, new.as_bytes())?;
    Ok(())
}

/// The documents `repro report` rewrites, relative to the project root.
pub const DOCUMENTS: &[&str] = &["paper/REPRODUCTION.md", "paper/ENGINEERING.md", "README.md"];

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
    use crate::stats::Estimate;

    #[test]
    fn rewrites_between_markers_only() {
        let summary = Summary {
            seeds: "s".into(),
            code_version: "v".into(),
            records_from: Vec::new(),
            ..Summary::for_test(
                "t",
                7,
                vec![
                    Statistic::new(
                        "g",
                        Estimate {
                            value: 0.81234,
                            stderr: 0.0012,
                        },
                    )
                    .paper(0.8),
                ],
            )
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
