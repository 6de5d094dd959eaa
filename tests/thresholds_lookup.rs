//! Where the thresholds of the assumption checks come from, said in the output: a scenario given by
//! path finds `assumptions.toml` beside its own folder (`<folder>/../assumptions.toml`, as
//! `validation/` holds `scenarios/`) wherever the run starts, and without one the built-in
//! thresholds are used and said so; the assumptions are never silently skipped ("0 checked").

use std::path::Path;
use std::time::Duration;

use crate::output_guards::run_in;
use crate::util::{root, scenario_copy, temp_dir};

/// Longest the short `eigen` run may take.
const RUN_BOUND: Duration = Duration::from_secs(60);

/// A copy of `eigen` in `folder` on the default machine (by absolute path).
fn eigen_in(folder: &Path) -> std::path::PathBuf {
    std::fs::create_dir_all(folder).unwrap();
    scenario_copy(folder, "eigen", "eigen", None, &|t| t)
}

/// The N of "assumptions N checked" in the summary.
fn checked(stdout: &str) -> usize {
    let at = stdout.find("; assumptions ").expect("a summary line") + "; assumptions ".len();
    stdout[at..].split(' ').next().unwrap().parse().expect("a count")
}

#[test]
fn thresholds_are_found_beside_the_scenario_or_built_in_and_said() {
    let dir = temp_dir("thresholds");
    // Beside the scenario's folder, run from a folder without validation/.
    let study = dir.join("study");
    let scenario = eigen_in(&study.join("scenarios"));
    std::fs::copy(
        root().join("validation/assumptions.toml"),
        study.join("assumptions.toml"),
    )
    .unwrap();
    let out = dir.join("out");
    let args = |s: &Path| {
        vec![
            s.display().to_string(),
            "--no-record".to_string(),
            "--out".to_string(),
            out.display().to_string(),
        ]
    };
    let a = args(&scenario);
    let b = run_in(&dir, &a.iter().map(String::as_str).collect::<Vec<_>>(), RUN_BOUND);
    assert_eq!(b.code, Some(0), "{}", b.text());
    let beside = study.join("scenarios/../assumptions.toml").display().to_string();
    assert!(
        b.stdout.contains(&format!("assumption thresholds: {beside}")),
        "{}",
        b.text()
    );
    assert!(checked(&b.stdout) > 0, "{}", b.text());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains(&format!("Assumption thresholds: {beside}")), "{report}");
    // No thresholds file anywhere near: the built-in ones, said so.
    let lone = eigen_in(&dir.join("lone/here"));
    let a = args(&lone);
    let b = run_in(&dir, &a.iter().map(String::as_str).collect::<Vec<_>>(), RUN_BOUND);
    assert_eq!(b.code, Some(0), "{}", b.text());
    assert!(
        b.stdout.contains("assumption thresholds: built-in defaults"),
        "{}",
        b.text()
    );
    assert!(checked(&b.stdout) > 0, "{}", b.text());
    let _ = std::fs::remove_dir_all(&dir);
}
