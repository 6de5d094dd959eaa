//! Every scenario file of `validation/scenarios/` parses and runs, and passes its own checks with the
//! twin's default settings (compensated joints): a new file is a new check. This is the library side
//! of `validate --all`; tests/cli.rs covers the binary.

use std::path::PathBuf;

use ridecheck_validate::run::RunOptions;
use ridecheck_validate::scenario::{self, list_dir};

fn scenarios_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("validation/scenarios")
}

#[test]
fn every_scenario_file_parses_runs_and_passes() {
    let files = list_dir(&scenarios_dir()).unwrap();
    assert!(files.len() >= 11, "expected the paper's scenarios, found {files:?}");
    let reports = crate::util::every_scenario_report();
    let controls = crate::util::control_reports();
    // Every file is run once, by its name: the comparisons of controllers in `control_reports`,
    // the others in `every_scenario_report`.
    let stems = |compares: bool| -> Vec<String> {
        files
            .iter()
            .filter(|f| crate::util::compares_controllers(f) == compares)
            .map(|f| f.file_stem().unwrap().to_str().unwrap().to_string())
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect()
    };
    let names = |rs: &[ridecheck_validate::ScenarioReport]| -> Vec<String> {
        let mut n: Vec<String> = rs.iter().map(|r| r.scenario.name.clone()).collect();
        n.sort();
        n
    };
    assert_eq!(names(reports), stems(false), "the files without a [controller] table");
    assert_eq!(names(controls), stems(true), "the comparisons of controllers");
    assert!(!controls.is_empty(), "the folder compares controllers");
    for r in reports.iter().chain(controls) {
        let name = &r.scenario.name;
        assert!(!r.rows.is_empty(), "{name}: no quantities");
        assert!(r.check_count() > 0, "{name}: no checks");
        for row in &r.rows {
            if let Some(v) = &row.verdict {
                assert!(
                    v.error.is_finite(),
                    "{name}: {} {}: error {}",
                    row.quantity,
                    row.qualifier(),
                    v.error
                );
                assert!(!v.why.trim().is_empty());
            }
        }
        let failed: Vec<String> = r
            .rows
            .iter()
            .filter(|row| row.failed())
            .map(|row| {
                let v = row.verdict.as_ref().unwrap();
                format!("{} {}: {} > {}", row.quantity, row.qualifier(), v.error, v.tolerance)
            })
            .collect();
        assert!(failed.is_empty(), "{name}: failed checks {failed:#?}");
    }
}

#[test]
fn no_provisional_tolerances_remain() {
    for f in list_dir(&scenarios_dir()).unwrap() {
        let s = scenario::load(&f, None).unwrap();
        for c in &s.checks {
            assert!(
                !c.why.contains("PROVISIONAL"),
                "{}: the tolerance of {} has no reason yet",
                f.display(),
                c.quantity
            );
        }
    }
}

/// The budget of `validate --all` (every file, the default settings, with the assumption checks'
/// runs) stays far inside the default limits, so that they refuse only what is out of the ordinary:
/// at most a quarter of the steps and a third of the memory.
#[test]
fn the_default_limits_leave_room_for_every_scenario() {
    use ridecheck_validate::run::budget::{DEFAULT_MAX_MEMORY_MB, DEFAULT_MAX_STEPS};
    use ridecheck_validate::run::preflight::check_plan;
    /// Room for four such runs of steps: the step count is exact.
    const MARGIN: u64 = 4;
    /// Room for three such runs of memory: the estimate counts every sample a job holds (within
    /// 25 % of its measured peak, crates/validate/tests/budget.rs), 632 MB for `--all`.
    const MEMORY_MARGIN: u64 = 3;
    let files = list_dir(&scenarios_dir()).unwrap();
    let scenarios = ridecheck_validate::load_all(&files, None).unwrap();
    let thresholds = ridecheck_validate::ridecheck_assumptions::Thresholds::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("validation/assumptions.toml"),
    )
    .unwrap();
    let options = RunOptions {
        assumptions: Some(std::sync::Arc::new(thresholds)),
        ..RunOptions::default()
    };
    let budget = check_plan(&scenarios, &options).unwrap();
    println!(
        "validate --all: {} jobs, {:.3e} steps, {:.1} MB kept",
        budget.jobs,
        budget.steps as f64,
        budget.bytes as f64 / 1e6
    );
    assert!(budget.steps * MARGIN <= DEFAULT_MAX_STEPS, "{budget:?}");
    assert!(
        budget.bytes * MEMORY_MARGIN <= DEFAULT_MAX_MEMORY_MB * 1_000_000,
        "{budget:?}"
    );
}
