//! `repro diff`: with `--base REV`, the committed outputs of a revision
//! against the working tree (or `--head REV`), in standard errors, with
//! overlays and a pull-request comment; without it, targets recomputed at
//! quick quality against their golden snapshots (what `make test` checks).

use super::{Jobs, progress_bar, selected};
use anyhow::{Context, Result, bail};
use clap::Args;
use repro::check::golden;
use repro::check::review::{self, File, Outputs, Review, Sides, Status};
use repro::output::FigureData;
use repro::render::{self, Arrange};
use repro::scene::Quality;
use repro::target::{RunContext, Target};
use repro::targets::TARGETS;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

#[derive(Args)]
pub(crate) struct DiffArgs {
    /// Target ids [default: every target with committed outputs on either
    /// side with --base; every target `--all` runs without].
    ids: Vec<String>,
    /// Compare the committed outputs (figures/<id>.summary.yaml and .csv,
    /// paper/scenes/<id>.yaml) at this git revision with the working tree.
    #[arg(long, value_name = "REV")]
    base: Option<String>,
    /// The other side: this revision instead of the working tree.
    #[arg(long, value_name = "REV", requires = "base")]
    head: Option<String>,
    /// Write overlay figures (PNG and SVG per changed panel) to DIR.
    #[arg(long, value_name = "DIR", requires = "base")]
    plot: Option<PathBuf>,
    /// Write the comparison as Markdown to FILE (a pull-request comment).
    #[arg(long, value_name = "FILE")]
    markdown: Option<PathBuf>,
    #[command(flatten)]
    jobs: Jobs,
}

pub(crate) fn diff(root: &Path, a: &DiffArgs) -> Result<ExitCode> {
    match &a.base {
        Some(base) => committed(root, a, base),
        None => against_golden(root, a),
    }
}

/// One side of the comparison: a revision read with git, or the tree.
enum Side {
    Rev(String),
    Tree,
}

impl Side {
    fn label(&self) -> String {
        match self {
            Self::Rev(r) => r.clone(),
            Self::Tree => "working tree".into(),
        }
    }

    /// The file at `rel` (below the project root), or `None` if absent.
    fn read(&self, root: &Path, rel: &str) -> Result<Option<File>> {
        match self {
            Self::Tree => {
                let p = root.join(rel);
                match std::fs::read_to_string(&p) {
                    Ok(text) => Ok(Some(File {
                        origin: p.display().to_string(),
                        text,
                    })),
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
                    Err(e) => Err(e).with_context(|| format!("reading {}", p.display())),
                }
            }
            Self::Rev(rev) => {
                let spec = format!("{rev}:./{rel}");
                let exists = git(root)
                    .args(["cat-file", "-e", &spec])
                    .output()
                    .context("running git")?
                    .status
                    .success();
                if !exists {
                    return Ok(None);
                }
                let out = git(root)
                    .args(["show", &spec])
                    .output()
                    .context("running git")?;
                if !out.status.success() {
                    bail!(
                        "git show {spec}: {}",
                        String::from_utf8_lossy(&out.stderr).trim()
                    );
                }
                let text = String::from_utf8(out.stdout)
                    .with_context(|| format!("{spec}: not UTF-8 text"))?;
                Ok(Some(File { origin: spec, text }))
            }
        }
    }

    fn outputs(&self, root: &Path, id: &str) -> Result<Outputs> {
        Ok(Outputs {
            summary: self.read(root, &format!("figures/{id}.summary.yaml"))?,
            csv: self.read(root, &format!("figures/{id}.csv"))?,
            scene: self.read(root, &format!("paper/scenes/{id}.yaml"))?,
        })
    }
}

fn git(root: &Path) -> Command {
    let mut c = Command::new("git");
    c.arg("-C").arg(root);
    c
}

/// The revision named by `--flag`, checked to be a commit of the
/// repository at `root`.
fn revision(root: &Path, flag: &str, rev: &str) -> Result<Side> {
    let out = git(root)
        .args([
            "rev-parse",
            "--verify",
            "--quiet",
            &format!("{rev}^{{commit}}"),
        ])
        .output()
        .context("running git (is it installed?)")?;
    if !out.status.success() {
        bail!(
            "--{flag}: `{rev}` is not a commit of the git repository at {} \
             (give a branch, a tag or a commit)",
            root.display()
        );
    }
    Ok(Side::Rev(rev.to_string()))
}

fn committed(root: &Path, a: &DiffArgs, base: &str) -> Result<ExitCode> {
    let base = revision(root, "base", base)?;
    let head = match &a.head {
        Some(h) => revision(root, "head", h)?,
        None => Side::Tree,
    };
    let sides = Sides {
        base: base.label(),
        head: head.label(),
    };
    let (reviews, figures) = review_all(root, a, [&base, &head], &sides)?;
    let images = match &a.plot {
        Some(dir) => write_overlays(dir, a.markdown.as_deref(), &figures)?,
        None => BTreeMap::new(),
    };
    print_reviews(&reviews);
    if let Some(md) = &a.markdown {
        write_markdown(md, &review::markdown(&reviews, &sides, &images))?;
    }
    let moved = count(&reviews, Status::Moved);
    Ok(if moved == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// An overlay figure and its file name, `<id>.<panel>`.
type Overlay = (String, FigureData);

/// The review of every target asked for (or every target with outputs on
/// either side), and with `--plot` the overlays of their changed panels,
/// named `<id>.<panel>`.
fn review_all(
    root: &Path,
    a: &DiffArgs,
    [base, head]: [&Side; 2],
    sides: &Sides,
) -> Result<(Vec<Review>, Vec<Overlay>)> {
    let ids: Vec<&str> = if a.ids.is_empty() {
        TARGETS.iter().map(|t| t.id).collect()
    } else {
        selected(&a.ids, false)?.iter().map(|t| t.id).collect()
    };
    let mut reviews = Vec::new();
    let mut figures = Vec::new();
    for id in ids {
        let (old, new) = (base.outputs(root, id)?, head.outputs(root, id)?);
        if !old.exists() && !new.exists() {
            if !a.ids.is_empty() {
                bail!(
                    "{id}: no figures/{id}.summary.yaml at {} or at {}",
                    sides.base,
                    sides.head
                );
            }
            continue;
        }
        let r = review::review(id, &old, &new)?;
        if a.plot.is_some() && r.points_changed > 0 {
            let read = |o: &Outputs| o.csv.as_ref().map(review::csv).transpose();
            let (cb, ch) = (
                read(&old)?.unwrap_or_default(),
                read(&new)?.unwrap_or_default(),
            );
            for (panel, fig) in review::overlays(id, &cb, &ch, sides) {
                figures.push((format!("{id}.{panel}"), fig));
            }
        }
        reviews.push(r);
    }
    Ok((reviews, figures))
}

/// Writes each overlay as `<dir>/<name>.{png,svg}`; returns, per target,
/// the PNGs as the Markdown file links them.
fn write_overlays(
    dir: &Path,
    markdown: Option<&Path>,
    figures: &[Overlay],
) -> Result<BTreeMap<String, Vec<String>>> {
    std::fs::create_dir_all(dir).with_context(|| format!("--plot: creating {}", dir.display()))?;
    let rel = relative_to_markdown(markdown, dir);
    let mut images: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (name, fig) in figures {
        render::png_arranged(fig, Arrange::Column, &dir.join(format!("{name}.png")))?;
        let svg_path = dir.join(format!("{name}.svg"));
        let svg = render::svg_arranged(fig, Arrange::Column)?;
        repro::output::write_atomic(&svg_path, svg.as_bytes())
            .with_context(|| format!("writing {}", svg_path.display()))?;
        let id = name.split_once('.').map_or(name.as_str(), |(id, _)| id);
        images
            .entry(id.to_string())
            .or_default()
            .push(format!("{rel}{name}.png"));
    }
    Ok(images)
}

/// Per target its line and its first flagged statistics, then the count.
fn print_reviews(reviews: &[Review]) {
    const SHOWN: usize = 12;
    for r in reviews {
        println!("{}", review::line(r));
        for row in r.flagged().take(SHOWN) {
            println!("    {}", flagged_line(row));
        }
        let more = r.flagged().count().saturating_sub(SHOWN);
        if more > 0 {
            println!("    ... and {more} more (see --markdown)");
        }
    }
    println!(
        "{} targets: {} identical, {} within noise, {} moved",
        reviews.len(),
        count(reviews, Status::Identical),
        count(reviews, Status::WithinNoise),
        count(reviews, Status::Moved)
    );
}

fn count(reviews: &[Review], s: Status) -> usize {
    reviews.iter().filter(|r| r.status == s).count()
}

fn flagged_line(r: &golden::Row) -> String {
    let side =
        |e: Option<(f64, f64)>| e.map_or("—".to_string(), |(v, s)| format!("{v:.6} ± {s:.2e}"));
    format!(
        "{}: {} -> {} (z = {})",
        r.name,
        side(r.golden),
        side(r.new),
        if r.golden.is_none() {
            "added".to_string()
        } else if r.new.is_none() {
            "removed".to_string()
        } else {
            format!("{:+.2}", r.cmp.z)
        }
    )
}

/// The overlays' directory as the Markdown file links it: relative to the
/// file's own directory where the one holds the other, else as given.
fn relative_to_markdown(md: Option<&Path>, dir: &Path) -> String {
    let base = md.and_then(Path::parent).unwrap_or(Path::new(""));
    let rel = dir.strip_prefix(base).unwrap_or(dir);
    let s = rel.display().to_string();
    if s.is_empty() { s } else { format!("{s}/") }
}

fn write_markdown(path: &Path, text: &str) -> Result<()> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d)
            .with_context(|| format!("--markdown: creating {}", d.display()))?;
    }
    repro::output::write_atomic(path, text.as_bytes())
        .with_context(|| format!("--markdown: writing {}", path.display()))
}

fn against_golden(root: &Path, a: &DiffArgs) -> Result<ExitCode> {
    a.jobs.apply()?;
    let mut all_pass = true;
    let mut text = String::new();
    for t in selected(&a.ids, true)? {
        let golden = golden::read(&golden::path(root, t.id))?;
        let new = run_snapshot(root, t, Quality::Quick)?;
        let rows = golden::compare_all(&golden, &new, golden::K_SIGMA);
        all_pass &= golden::within_noise(&rows);
        let table = golden::markdown(t.id, &rows, golden::K_SIGMA);
        println!("{table}");
        text.push_str(&table);
        text.push('\n');
    }
    if let Some(md) = &a.markdown {
        write_markdown(md, &text)?;
    }
    Ok(if all_pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// A quick run of `t` and its snapshot with the replicas' jackknife
/// deviations, which the joint test needs.
pub(crate) fn run_snapshot(root: &Path, t: &Target, quality: Quality) -> Result<golden::Snapshot> {
    let ctx = RunContext::committed(root, t.id, quality, progress_bar(t.id))?;
    let out = golden::run(t, &ctx);
    ctx.progress.finish_and_clear();
    Ok(out?.1)
}
