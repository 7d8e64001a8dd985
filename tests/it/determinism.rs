//! The same scene and seed give the same summary whatever the thread count.

use repro::scene::{self, Quality};
use repro::targets::{self, TARGETS};

fn summary_with_threads(id: &str, threads: usize) -> String {
    let root = scene::project_root();
    let t = targets::find(id).unwrap();
    let path = scene::path(&root, id);
    let text = scene::read(&path).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let out = pool.install(|| t.run_quiet(&path, text, Quality::Quick).unwrap());
    serde_yaml_ng::to_string(&out.summary).unwrap()
}

#[test]
fn summaries_are_bit_identical_for_one_and_two_threads() {
    // height_long runs the code of height (here) in longer boxes.
    for t in TARGETS.iter().filter(|t| t.in_all) {
        assert_eq!(
            summary_with_threads(t.id, 1),
            summary_with_threads(t.id, 2),
            "{}",
            t.id
        );
    }
}
