//! Records the code version for summaries, partial results and the cache:
//! the git commit (`REPRO_GIT_COMMIT`, with `-dirty` when a build input
//! differs from it) and a hash of the build inputs themselves
//! (`REPRO_SOURCE_HASH`), which tells apart two builds of one commit whose
//! working trees differ, and does not change when a commit touches no build
//! input.
use std::path::{Path, PathBuf};
use std::process::Command;

#[allow(dead_code)]
#[path = "src/pipeline/fingerprint.rs"]
mod fingerprint;

/// Everything that goes into the binary: the crate's sources (fonts
/// included), its manifest and lock file, the build script and the compiler
/// flags of `.cargo/config.toml`.
const INPUTS: &[&str] = &[
    "src",
    "build.rs",
    "Cargo.toml",
    "Cargo.lock",
    ".cargo/config.toml",
];

fn files_below(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
            .unwrap_or_else(|e| panic!("reading {}: {e}", path.display()))
            .map(|e| e.expect("directory entry").path())
            .collect();
        entries.sort();
        for e in entries {
            files_below(&e, out);
        }
    } else if path.is_file() {
        out.push(path.to_path_buf());
    }
}

fn git(args: &[&str]) -> Option<String> {
    Command::new("git")
        .args(args)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

fn main() {
    let mut files = Vec::new();
    for input in INPUTS {
        files_below(Path::new(input), &mut files);
        println!("cargo:rerun-if-changed={input}");
    }
    let hash = files
        .iter()
        .fold(fingerprint::Fingerprint::new(), |h, f| {
            let bytes = std::fs::read(f).unwrap_or_else(|e| panic!("reading {}: {e}", f.display()));
            h.field(f.to_string_lossy().as_bytes()).field(&bytes)
        })
        .hex();
    println!("cargo:rustc-env=REPRO_SOURCE_HASH={hash}");

    let commit = git(&["rev-parse", "--short=12", "HEAD"]).map(|c| {
        let mut status = vec!["status", "--porcelain", "--untracked-files=all", "--"];
        status.extend(INPUTS);
        match git(&status) {
            Some(s) if s.is_empty() => c,
            _ => format!("{c}-dirty"),
        }
    });
    println!(
        "cargo:rustc-env=REPRO_GIT_COMMIT={}",
        commit.unwrap_or_else(|| "unknown".into())
    );
    // The commit moves without a build input changing: watch HEAD, the
    // branch it names and packed-refs, where git keeps them (in a worktree
    // `.git` is a file, and refs live in the common directory). Watching the
    // whole of refs/heads would rebuild on every commit to any branch.
    let branch = git(&["symbolic-ref", "-q", "HEAD"]);
    let mut watched: Vec<String> = ["HEAD", "packed-refs"]
        .into_iter()
        .filter_map(|p| git(&["rev-parse", "--git-path", p]))
        .collect();
    if let Some(b) = branch.and_then(|b| git(&["rev-parse", "--git-path", &b])) {
        let dir = Path::new(&b).parent().map(|d| d.display().to_string());
        watched.extend(if Path::new(&b).exists() { Some(b) } else { dir });
    }
    for p in watched.into_iter().filter(|p| Path::new(p).exists()) {
        println!("cargo:rerun-if-changed={p}");
    }
}
