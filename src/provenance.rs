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

/// Whether two recorded code versions (as [`code_version`] writes them)
/// name the same code: the same crate version and the same hash of the
/// build inputs. The commit may differ (a commit that touches no build
/// input changes no number), and so may `-dirty`, which the hash already
/// accounts for.
pub fn same_code(a: &str, b: &str) -> bool {
    let parts = |v: &str| {
        let (crate_version, rest) = v.split_once('+')?;
        let (_, hash) = rest.rsplit_once(".src-")?;
        Some((crate_version.to_string(), hash.to_string()))
    };
    matches!((parts(a), parts(b)), (Some(x), Some(y)) if x == y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_code_reads_the_crate_version_and_the_source_hash() {
        let here = "0.1.0+abc.src-00ff";
        assert!(same_code(here, "0.1.0+def-dirty.src-00ff"));
        assert!(!same_code(here, "0.1.0+abc.src-00fe"));
        assert!(!same_code(here, "0.2.0+abc.src-00ff"));
        assert!(!same_code(here, "garbage"));
        assert!(same_code(&code_version(), &code_version()));
    }
}
