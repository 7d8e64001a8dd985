//! The code version recorded in summaries, partial results and the cache,
//! from the build script (`build.rs`).

/// The code version recorded in summaries and partial results: crate
/// version, git commit (`-dirty` when a build input differs from it;
/// `unknown` outside a git checkout) and the hash of the build inputs.
pub fn code_version() -> String {
    format!(
        "{}+{}.src-{}",
        env!("CARGO_PKG_VERSION"),
        env!("REPRO_GIT_COMMIT"),
        env!("REPRO_SOURCE_HASH")
    )
}

/// What decides a build's numbers, for the cache: crate version and the
/// hash of the build inputs (sources, manifest, lock file, build script,
/// compiler flags), not the commit, so a commit that touches no build input
/// (figures, report, README) keeps the cache, and an uncommitted edit of a
/// source file invalidates it.
pub(crate) fn source_version() -> String {
    format!(
        "{}+src-{}",
        env!("CARGO_PKG_VERSION"),
        env!("REPRO_SOURCE_HASH")
    )
}
