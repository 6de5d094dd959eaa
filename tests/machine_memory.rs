//! A plan within raised limits that this machine cannot hold is refused before any run (exit 2),
//! naming `--max-memory-mb` and the memory the machine has, instead of aborting on the first trace
//! buffer the allocator cannot give ("memory allocation of ... bytes failed", exit 134).

use crate::limits::{REFUSAL_BOUND, set_line, validate_bounded};
use crate::util::{scenario_copy, temp_dir};

#[test]
fn a_plan_larger_than_the_machine_is_refused_naming_the_limit_and_the_memory() {
    let dir = temp_dir("machine-memory");
    let file = scenario_copy(&dir, "free-damped", "million-s", None, &|t| {
        set_line(&t, "duration_s", "1e6")
    });
    let b = validate_bounded(
        &[file.to_str().unwrap(), "--max-steps", "1e13", "--max-memory-mb", "1e9"],
        &dir,
        REFUSAL_BOUND,
    );
    assert_eq!(b.code, Some(2), "{}", b.text());
    assert!(b.wall < REFUSAL_BOUND, "{}", b.text());
    assert!(
        b.stderr.contains("million-s") && b.stderr.contains("--max-memory-mb"),
        "{}",
        b.text()
    );
    if std::path::Path::new("/proc/meminfo").exists() {
        assert!(
            b.stderr.contains("available of") && b.stderr.contains("/proc/meminfo"),
            "the machine's memory is not named: {}",
            b.text()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
