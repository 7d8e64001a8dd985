//! SLURM batch scripts for a sharded run: a job array whose task K computes
//! shard K of M of a target's replicas (`repro run --shard K/M`, partial
//! results), and a merge job (`repro merge`) that the submission makes
//! depend on the whole array with `--dependency=afterok:<array id>` and
//! `--kill-on-invalid-dep=yes`, so a failed shard cancels the merge instead
//! of leaving it pending forever.
//!
//! The scripts call this binary by its absolute path with absolute
//! directories: on a cluster, the binary, the project root and the work
//! directory must be on a file system the compute nodes share.

use crate::output::write_atomic;
use crate::scene::Quality;
use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A sharded run to submit.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Target id.
    pub target: String,
    /// Quality profile.
    pub quality: Quality,
    /// Shards (array tasks), at most the replica count.
    pub shards: u64,
    /// SLURM partition, or the cluster's default.
    pub partition: Option<String>,
    /// Cores each task asks for (and the threads `repro` uses).
    pub cpus_per_task: u64,
    /// Time limit of each task (`--time`), or the partition's default.
    pub time: Option<String>,
    /// The `repro` binary, absolute.
    pub exe: PathBuf,
    /// Project root, absolute.
    pub root: PathBuf,
    /// Scripts, partial results and logs, absolute.
    pub work: PathBuf,
    /// Where the merge writes the outputs, absolute.
    pub out: PathBuf,
}

/// A word quoted for the shell.
fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', r"'\''"))
}

fn path_word(p: &Path) -> String {
    quote(&p.to_string_lossy())
}

impl Plan {
    /// Directory of the shards' partial results.
    pub fn partials(&self) -> PathBuf {
        self.work.join("partials")
    }

    fn logs(&self) -> PathBuf {
        self.work.join("logs")
    }

    /// The `#SBATCH` lines (sbatch reads them up to the first command),
    /// with `extra` ones last, then the shell options.
    fn header(&self, name: &str, log: &str, extra: &str) -> String {
        let mut h = format!(
            "#!/bin/bash\n\
             # Written by `repro slurm {id} --shards {m} --quality {q}`.\n\
             #SBATCH --job-name={name}\n\
             #SBATCH --output={log}\n\
             #SBATCH --cpus-per-task={c}\n",
            id = self.target,
            m = self.shards,
            q = self.quality,
            log = self.logs().join(log).display(),
            c = self.cpus_per_task,
        );
        if let Some(p) = &self.partition {
            h += &format!("#SBATCH --partition={p}\n");
        }
        if let Some(t) = &self.time {
            h += &format!("#SBATCH --time={t}\n");
        }
        h + extra + "set -euo pipefail\n"
    }

    /// The job-array script: task K computes shard K of M.
    pub(crate) fn shards_script(&self) -> String {
        format!(
            "{}exec {exe} --root {root} run {id} --quality {q} \
             --shard \"$SLURM_ARRAY_TASK_ID/{m}\" --jobs \"${{SLURM_CPUS_PER_TASK:-1}}\" --out {out}\n",
            self.header(
                &format!("repro-{}", self.target),
                &format!("{}-%A_%a.out", self.target),
                &format!("#SBATCH --array=0-{}\n", self.shards - 1),
            ),
            exe = path_word(&self.exe),
            root = path_word(&self.root),
            id = self.target,
            q = self.quality,
            m = self.shards,
            out = path_word(&self.partials()),
        )
    }

    /// The merge script.
    pub(crate) fn merge_script(&self) -> String {
        format!(
            "{}exec {exe} --root {root} merge {partials} --out {out}\n",
            self.header(
                &format!("repro-{}-merge", self.target),
                &format!("{}-merge-%j.out", self.target),
                "",
            ),
            exe = path_word(&self.exe),
            root = path_word(&self.root),
            partials = path_word(&self.partials()),
            out = path_word(&self.out),
        )
    }

    /// Checks the values written into `#SBATCH` lines: one word each, so
    /// that none can end its line and add a directive.
    fn check(&self) -> Result<()> {
        let word = |c: char| c.is_ascii_alphanumeric() || "-_.:,+".contains(c);
        for (flag, v) in [("--partition", &self.partition), ("--time", &self.time)] {
            if let Some(v) = v
                && (v.is_empty() || !v.chars().all(word))
            {
                bail!("{flag} `{v}`: expected letters, digits and - _ . : , + only");
            }
        }
        Ok(())
    }

    /// Writes both scripts to the work directory (after removing partial
    /// results of the target left there by an earlier submission, which
    /// would otherwise join the merge); returns (shards, merge) paths and
    /// the number of stale files removed.
    pub fn write(&self) -> Result<(PathBuf, PathBuf, usize)> {
        self.check()?;
        for d in [self.partials(), self.logs()] {
            std::fs::create_dir_all(&d).with_context(|| format!("creating {}", d.display()))?;
        }
        let prefix = format!("{}.partial-", self.target);
        let mut removed = 0;
        for e in std::fs::read_dir(self.partials())? {
            let p = e?.path();
            if p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(&prefix))
            {
                std::fs::remove_file(&p).with_context(|| format!("removing {}", p.display()))?;
                removed += 1;
            }
        }
        let shards = self.work.join(format!("{}.shards.sbatch", self.target));
        let merge = self.work.join(format!("{}.merge.sbatch", self.target));
        for (path, text) in [
            (&shards, self.shards_script()),
            (&merge, self.merge_script()),
        ] {
            write_atomic(path, text.as_bytes())
                .with_context(|| format!("writing {}", path.display()))?;
        }
        Ok((shards, merge, removed))
    }
}

/// Whether `sbatch` is on the PATH.
pub fn sbatch_available() -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|d| d.join("sbatch").is_file()))
}

/// The `sbatch` arguments that submit the merge after the array `array_id`.
pub fn merge_dependency(array_id: &str) -> [String; 2] {
    [
        format!("--dependency=afterok:{array_id}"),
        "--kill-on-invalid-dep=yes".into(),
    ]
}

/// Runs `sbatch --parsable <args> <script>`; returns the job id.
fn sbatch(args: &[String], script: &Path) -> Result<String> {
    let o = Command::new("sbatch")
        .arg("--parsable")
        .args(args)
        .arg(script)
        .output()
        .context("running sbatch")?;
    if !o.status.success() {
        bail!(
            "sbatch {} failed: {}",
            script.display(),
            String::from_utf8_lossy(&o.stderr).trim()
        );
    }
    // `--parsable` prints `<id>` or `<id>;<cluster>`.
    let out = String::from_utf8_lossy(&o.stdout);
    let id = out.trim().split(';').next().unwrap_or_default().to_string();
    if id.is_empty() {
        bail!("sbatch {} printed no job id", script.display());
    }
    Ok(id)
}

/// Submits the array, then the merge depending on it; returns their job ids.
pub fn submit(shards: &Path, merge: &Path) -> Result<(String, String)> {
    let array = sbatch(&[], shards)?;
    let merged = sbatch(&merge_dependency(&array), merge)?;
    Ok((array, merged))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan() -> Plan {
        Plan {
            target: "fig4".into(),
            quality: Quality::Quick,
            shards: 4,
            partition: Some("short".into()),
            cpus_per_task: 2,
            time: None,
            exe: "/opt/it's/repro".into(),
            root: "/r".into(),
            work: "/w".into(),
            out: "/o".into(),
        }
    }

    #[test]
    fn a_partition_cannot_smuggle_in_a_directive() {
        let mut p = plan();
        p.partition = Some("short\n#SBATCH --mem=1T".into());
        assert!(p.check().is_err());
        p.partition = Some("gpu-a100".into());
        p.time = Some("1-00:30:00".into());
        assert!(p.check().is_ok());
    }

    #[test]
    fn the_array_runs_one_shard_a_task_and_the_merge_reads_their_output() {
        let p = plan();
        let s = p.shards_script();
        assert!(s.starts_with("#!/bin/bash\n"));
        let directives = s.split("set -euo pipefail").next().unwrap();
        assert!(directives.contains("#SBATCH --array=0-3\n"), "{s}");
        assert!(s.contains("#SBATCH --partition=short\n"));
        assert!(s.contains("#SBATCH --cpus-per-task=2\n"));
        assert!(!s.contains("--time"));
        assert!(s.contains(r"exec '/opt/it'\''s/repro' --root '/r' run fig4 --quality quick"));
        assert!(s.contains("--shard \"$SLURM_ARRAY_TASK_ID/4\""));
        assert!(s.contains("--out '/w/partials'"));
        let m = p.merge_script();
        assert!(m.contains("merge '/w/partials' --out '/o'"));
        assert!(!m.contains("--array"));
        assert_eq!(
            merge_dependency("17"),
            ["--dependency=afterok:17", "--kill-on-invalid-dep=yes"]
        );
    }
}
