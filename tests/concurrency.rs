//! Two `validate` processes into one output folder: the second run while the first holds the folder
//! is refused (exit 2, naming the lock) instead of replacing the first run's report with its own,
//! and whatever the timing every final file is whole and belongs to one run that exited 0, with no
//! temporary left. The runs are `eigen` and a copy of it named `eigen-b` (same length, so their
//! writes meet), each with `--json` into the folder, `--no-record` to keep the suite fast.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use crate::util::{root, scenario_copy, temp_dir};

/// How long the second run waits after the first starts in a staggered round, s: far longer than
/// the first run needs to load its files and lock the folder (milliseconds), far shorter than its
/// runs (about a second with one worker).
const STAGGER_S: f64 = 0.15;

/// Rounds of the staggered test in the suite.
const SUITE_ROUNDS: usize = 8;

/// The two scenario files: `eigen` and its copy `eigen-b`.
fn scenario_files(dir: &Path) -> [PathBuf; 2] {
    let b = scenario_copy(dir, "eigen", "eigen-b", None, &|t| t);
    [root().join("validation/scenarios/eigen.toml"), b]
}

fn spawn(scenario: &Path, out: &Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_validate"))
        .arg(scenario)
        .args(["--no-record", "--jobs", "1", "--out"])
        .arg(out)
        .arg("--json")
        .arg(out.join("r.json"))
        .current_dir(root())
        .env("CI", "true")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the validate binary runs")
}

/// What a round left: the two runs' outputs (first, second) and which run the final files belong to.
struct Round {
    runs: [Output; 2],
    owner: usize,
}

/// One round: both runs (the second `stagger_s` after the first), then every check that holds
/// whatever the timing. Panics naming the round on a violation.
fn round(i: usize, files: &[PathBuf; 2], dir: &Path, stagger_s: f64) -> Round {
    let out = dir.join(format!("out-{i}"));
    let first = spawn(&files[0], &out);
    std::thread::sleep(Duration::from_secs_f64(stagger_s));
    let second = spawn(&files[1], &out);
    let runs = [first.wait_with_output().unwrap(), second.wait_with_output().unwrap()];
    let say = |what: &str| {
        let show = |o: &Output| format!("{:?}: {}", o.status.code(), String::from_utf8_lossy(&o.stderr).trim());
        format!("round {i}: {what}; first {}; second {}", show(&runs[0]), show(&runs[1]))
    };
    for r in &runs {
        match r.status.code() {
            Some(0) => {}
            Some(2) => assert!(
                String::from_utf8_lossy(&r.stderr).contains("another validate run"),
                "{}",
                say("a refusal that is not the lock's")
            ),
            _ => panic!("{}", say("an exit code other than 0 or 2")),
        }
    }
    assert!(runs.iter().any(|r| r.status.success()), "{}", say("no run succeeded"));
    // The final files are whole and of one run, which exited 0.
    let names = ["eigen", "eigen-b"];
    let report = std::fs::read_to_string(out.join("report.md")).unwrap_or_default();
    let in_report: Vec<usize> = (0..2)
        .filter(|&k| report.contains(&format!("\n| {} | ", names[k])))
        .collect();
    assert!(
        report.starts_with("# ridecheck validation report") && in_report.len() == 1,
        "{}",
        say("report.md is not whole or not of one run")
    );
    let owner = in_report[0];
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("r.json")).unwrap_or_default())
            .unwrap_or_else(|e| panic!("{}", say(&format!("r.json is not whole: {e}"))));
    assert_eq!(
        json["scenarios"][0]["name"],
        serde_json::json!(names[owner]),
        "{}",
        say("report.md and r.json are of different runs")
    );
    assert!(
        runs[owner].status.success(),
        "{}",
        say("the files are of a refused run")
    );
    let temporaries: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".partial"))
        .collect();
    assert!(temporaries.is_empty(), "{}", say(&format!("left {temporaries:?}")));
    let _ = std::fs::remove_dir_all(&out);
    Round { runs, owner }
}

#[test]
fn a_second_run_into_a_held_folder_is_refused_and_files_stay_whole() {
    let dir = temp_dir("concurrent");
    let files = scenario_files(&dir);
    for i in 0..SUITE_ROUNDS {
        let r = round(i, &files, &dir, STAGGER_S);
        // The second run started while the first held the folder: it must not also succeed (it
        // would replace the first run's report, which that run just announced, with its own).
        assert!(
            !r.runs[1].status.success(),
            "round {i}: both runs exited 0 although the second started while the first ran"
        );
        assert_eq!(r.owner, 0, "round {i}: the folder holds the refused run's files");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The long loop behind the figure of the closing note: `ROUNDS` (default 500) rounds started at the
/// same instant (the two runs race for the lock); prints the tally. Run by hand:
/// `cargo test --release --test tests concurrency::stress -- --ignored --nocapture`.
#[test]
#[ignore = "about 500 rounds of two runs: minutes"]
fn stress_two_runs_started_together() {
    let rounds: usize = std::env::var("ROUNDS").ok().and_then(|r| r.parse().ok()).unwrap_or(500);
    let dir = temp_dir("stress");
    let files = scenario_files(&dir);
    let start = Instant::now();
    let (mut both, mut refused) = (0, 0);
    for i in 0..rounds {
        let r = round(i, &files, &dir, 0.0);
        if r.runs.iter().all(|o| o.status.success()) {
            both += 1;
        } else {
            refused += 1;
        }
    }
    eprintln!(
        "{rounds} rounds in {:.0} s: every final file whole and of one run that exited 0, no temporary \
         left; one run refused by the lock in {refused}, both exited 0 (one after the other) in {both}",
        start.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
