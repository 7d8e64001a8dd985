//! Helpers for the tests that drive the `repro` binary.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A scratch directory, removed when dropped.
pub struct Scratch(PathBuf);

impl Scratch {
    /// A fresh, empty scratch directory for test `name`.
    pub fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("repro-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Self(dir)
    }

    /// A path below the scratch directory.
    pub fn join(&self, rel: &str) -> PathBuf {
        self.0.join(rel)
    }

    /// A project root at `rel` holding the scene of `id`, edited by `edit`.
    pub fn root(&self, rel: &str, id: &str, edit: impl Fn(&str) -> String) -> PathBuf {
        let root = self.join(rel);
        let scenes = root.join("paper/scenes");
        std::fs::create_dir_all(&scenes).unwrap();
        let scene = format!("{id}.yaml");
        let text = std::fs::read_to_string(
            repro::scene::project_root()
                .join("paper/scenes")
                .join(&scene),
        )
        .unwrap();
        std::fs::write(scenes.join(scene), edit(&text)).unwrap();
        root
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The outcome of one command.
pub struct Outcome {
    /// Exit code.
    pub code: i32,
    /// Standard output (tables a subcommand prints).
    pub stdout: String,
    /// Standard error (progress, status lines and errors).
    pub stderr: String,
}

/// Runs `repro` with `args`.
pub fn repro<S: AsRef<OsStr>>(args: &[S]) -> Outcome {
    let o = Command::new(env!("CARGO_BIN_EXE_repro"))
        .args(args)
        .output()
        .unwrap();
    Outcome {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    }
}

/// Runs `repro` with `args` and asserts that it succeeds.
pub fn repro_ok<S: AsRef<OsStr>>(args: &[S]) -> Outcome {
    let o = repro(args);
    assert_eq!(o.code, 0, "repro failed: {}", o.stderr);
    o
}

/// The bytes of `dir/name`.
pub fn bytes(dir: &Path, name: &str) -> Vec<u8> {
    std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{}/{name}: {e}", dir.display()))
}
