//! `repro list`: the registered targets with their rough cost.

use anyhow::Result;
use repro::scene::{self, Quality};
use repro::targets::TARGETS;
use std::path::Path;
use std::process::ExitCode;

pub(crate) fn list(root: &Path) -> Result<ExitCode> {
    println!("{:<12} {:>12} {:>12}  description", "id", "quick", "paper");
    for t in TARGETS {
        let path = scene::path(root, t.id);
        let loaded = t.load(&scene::read(&path)?, &path)?;
        let q = loaded.cost(Quality::Quick);
        let p = loaded.cost(Quality::Paper);
        println!(
            "{:<12} {:>10.1} s {:>10.1} s  {}",
            t.id, q.core_seconds, p.core_seconds, t.description
        );
    }
    println!("(cost in core-seconds, estimated from the work count at the nominal engine speed)");
    Ok(ExitCode::SUCCESS)
}
