//! Helpers shared by the end-to-end test modules: where the repository is, and fresh temporary
//! folders.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The repository root (the root package's folder): `validation/`, `recordings/` and the binary's
/// working directory are relative to it.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A new, empty folder under the system's temporary folder, unique to this test process and call:
/// `ridecheck-<tag>-<process id>-<call number>`.
pub fn temp_dir(tag: &str) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "ridecheck-{tag}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Whether a scenario file compares controllers (has a `[controller]` table).
fn compares_controllers(file: &std::path::Path) -> bool {
    std::fs::read_to_string(file).is_ok_and(|t| t.lines().any(|l| l.trim() == "[controller]"))
}

/// Every scenario file of `validation/scenarios` but the comparisons of controllers, run once for
/// the whole test binary with the default options (the tests that check every file share it: one
/// run of the folder, not one per test). The comparisons run in [`control_reports`]; all of them
/// run in `validate --all` (`.ci/run`).
pub fn every_scenario_report() -> &'static [ridecheck_validate::ScenarioReport] {
    static REPORTS: std::sync::OnceLock<Vec<ridecheck_validate::ScenarioReport>> = std::sync::OnceLock::new();
    REPORTS.get_or_init(|| {
        let files = ridecheck_validate::scenario::list_dir(&root().join("validation/scenarios")).unwrap();
        let files: Vec<_> = files.into_iter().filter(|f| !compares_controllers(f)).collect();
        let options = ridecheck_validate::run::RunOptions::default();
        ridecheck_validate::validate(&files, None, &options, &|_, _, _| {}).unwrap()
    })
}

/// The comparisons of controllers the tests look into, run once: the paper's machine (its LQR runs
/// away), a bump and the LQR's poles on the axle-suspension machine (three of the seven; the others
/// run in `validate --all`).
pub fn control_reports() -> &'static [ridecheck_validate::ScenarioReport] {
    static REPORTS: std::sync::OnceLock<Vec<ridecheck_validate::ScenarioReport>> = std::sync::OnceLock::new();
    REPORTS.get_or_init(|| {
        let files: Vec<_> = ["control-road-c", "axle-control-bump-rear-right", "axle-control-eigen"]
            .iter()
            .map(|n| root().join("validation/scenarios").join(format!("{n}.toml")))
            .collect();
        assert!(files.iter().all(|f| compares_controllers(f)));
        let options = ridecheck_validate::run::RunOptions::default();
        ridecheck_validate::validate(&files, None, &options, &|_, _, _| {}).unwrap()
    })
}
