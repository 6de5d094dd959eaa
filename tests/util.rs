//! Helpers shared by the end-to-end test modules: where the repository is, fresh temporary folders,
//! the one way to copy a shipped scenario out of the repository, and the runs of the scenario folder
//! that several tests share.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The repository root (the root package's folder): `validation/`, `recordings/` and the binary's
/// working directory are relative to it.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A new, empty folder for one test, unique to this test process and call:
/// `<cargo's tmp folder for tests>/ridecheck/<process id>/<tag>-<call number>`. The first call of a
/// process removes the folders of earlier test processes that have ended (a process's folder is
/// kept while `/proc/<id>` exists), so runs do not pile up folders, and a failed test's files stay
/// for a look until the next run.
pub fn temp_dir(tag: &str) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    static SWEPT: std::sync::Once = std::sync::Once::new();
    let base = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("ridecheck");
    SWEPT.call_once(|| {
        let Ok(entries) = std::fs::read_dir(&base) else { return };
        for entry in entries.flatten() {
            let ended = entry
                .file_name()
                .to_str()
                .and_then(|pid| pid.parse::<u32>().ok())
                .is_some_and(|pid| pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists());
            if ended && Path::new("/proc/self").exists() {
                let _ = std::fs::remove_dir_all(entry.path());
            }
        }
    });
    let dir = base
        .join(std::process::id().to_string())
        .join(format!("{tag}-{}", N.fetch_add(1, Ordering::SeqCst)));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A copy of the shipped scenario `validation/scenarios/<from>.toml`, written into `dir` as
/// `<name>.toml` and edited by `edit`, that runs from any folder: its machine file is named by
/// absolute path, `machine` or, when `None`, its own of `validation/machines`. The one fixture the
/// end-to-end tests edit (a scenario file names its machine relative to itself, `../machines/`).
pub fn scenario_copy(
    dir: &Path,
    from: &str,
    name: &str,
    machine: Option<&Path>,
    edit: &dyn Fn(String) -> String,
) -> PathBuf {
    let mut text = std::fs::read_to_string(root().join("validation/scenarios").join(format!("{from}.toml"))).unwrap();
    let machines = root().join("validation/machines");
    for entry in std::fs::read_dir(&machines).unwrap() {
        let file = entry.unwrap().file_name().into_string().unwrap();
        let own = machines.join(&file);
        text = text.replace(
            &format!("\"../machines/{file}\""),
            &format!("{:?}", machine.unwrap_or(&own).display().to_string()),
        );
    }
    assert!(
        !text.contains("\"../machines/"),
        "{from}: a machine file outside validation/machines"
    );
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, edit(text)).unwrap();
    path
}

/// Whether a scenario file compares controllers (has a `[controller]` table).
pub fn compares_controllers(file: &std::path::Path) -> bool {
    std::fs::read_to_string(file).is_ok_and(|t| t.lines().any(|l| l.trim() == "[controller]"))
}

/// Every scenario file of `validation/scenarios` but the comparisons of controllers, run once for
/// the whole test binary with the default options (the tests that check every file share it: one
/// run of the folder, not one per test). The comparisons run in [`control_reports`].
pub fn every_scenario_report() -> &'static [ridecheck_validate::ScenarioReport] {
    static REPORTS: std::sync::OnceLock<Vec<ridecheck_validate::ScenarioReport>> = std::sync::OnceLock::new();
    REPORTS.get_or_init(|| {
        let files = ridecheck_validate::scenario::list_dir(&root().join("validation/scenarios")).unwrap();
        let files: Vec<_> = files.into_iter().filter(|f| !compares_controllers(f)).collect();
        let options = ridecheck_validate::run::RunOptions::default();
        ridecheck_validate::run_scenarios(
            ridecheck_validate::load_all(&files, None).unwrap(),
            &options,
            &|_, _, _| {},
        )
        .unwrap()
    })
}

/// Every comparison of controllers of `validation/scenarios` (the files with a `[controller]`
/// table), run once for the whole test binary with the default options.
pub fn control_reports() -> &'static [ridecheck_validate::ScenarioReport] {
    static REPORTS: std::sync::OnceLock<Vec<ridecheck_validate::ScenarioReport>> = std::sync::OnceLock::new();
    REPORTS.get_or_init(|| {
        let files = ridecheck_validate::scenario::list_dir(&root().join("validation/scenarios")).unwrap();
        let files: Vec<_> = files.into_iter().filter(|f| compares_controllers(f)).collect();
        let options = ridecheck_validate::run::RunOptions::default();
        ridecheck_validate::run_scenarios(
            ridecheck_validate::load_all(&files, None).unwrap(),
            &options,
            &|_, _, _| {},
        )
        .unwrap()
    })
}
