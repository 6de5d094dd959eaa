//! Runs that cannot be made are refused up front, within seconds, with exit 2 naming the file and
//! the key; none hangs, panics or exhausts memory; and no verdict is given on traces that measure
//! nothing. Each case edits a scenario of `validation/scenarios/` (or its machine) in a temporary
//! folder and runs the `validate` binary with a time bound, killing it past the bound.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::util::{root, scenario_copy, temp_dir};

/// Longest a refused run may take: the budget and the numerics checks are arithmetic on a few
/// 3x3 and 14x14 matrices; 20 s leaves room for a loaded machine (before these checks, the cases
/// below hung for minutes or took 8 GB).
pub const REFUSAL_BOUND: Duration = Duration::from_secs(20);

/// What a bounded run gave: the exit code (`None` when killed at the bound or by a signal), the
/// streams and the wall time.
pub struct Bounded {
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
    pub wall: Duration,
}

impl Bounded {
    /// Everything, for assertion messages.
    pub fn text(&self) -> String {
        format!(
            "exit {:?} after {:.1} s\n--- stdout\n{}\n--- stderr\n{}",
            self.code,
            self.wall.as_secs_f64(),
            self.stdout,
            self.stderr
        )
    }
}

/// Runs `validate ARGS --out DIR/out --no-record` from the repository root, killed after `bound`.
pub fn validate_bounded(args: &[&str], dir: &Path, bound: Duration) -> Bounded {
    let mut command = Command::new(env!("CARGO_BIN_EXE_validate"));
    command.args(args);
    run_bounded(command, dir, bound)
}

/// Runs `command` (the validate binary, directly or through a shell) with `--out DIR/out
/// --no-record` from the repository root, its pipes drained, killed after `bound`.
pub fn run_bounded(mut command: Command, dir: &Path, bound: Duration) -> Bounded {
    command
        .arg("--out")
        .arg(dir.join("out"))
        .arg("--no-record")
        .current_dir(root());
    wait_bounded(command, bound)
}

/// Runs `command` as it is set up (arguments, folder) with `CI=true`, its pipes drained, killed
/// after `bound`.
pub fn wait_bounded(mut command: Command, bound: Duration) -> Bounded {
    let start = Instant::now();
    let mut child = command
        .env("CI", "true")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the validate binary runs");
    // Drain both pipes on threads so a chatty child never blocks on a full pipe.
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let out_t = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let err_t = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let code = loop {
        match child.try_wait().unwrap() {
            Some(status) => break status.code(),
            None if start.elapsed() > bound => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            None => std::thread::sleep(Duration::from_millis(20)),
        }
    };
    Bounded {
        code,
        stdout: out_t.join().unwrap(),
        stderr: err_t.join().unwrap(),
        wall: start.elapsed(),
    }
}

/// A copy of `validation/machines/mmt45.toml` in `dir` with `key = value` (written as TOML; the
/// first line of the key, not the `[assumed]` note of the same name), and its path.
pub fn edited_machine(dir: &Path, name: &str, key: &str, value: &str) -> PathBuf {
    edited_machine_from(dir, "mmt45.toml", name, key, value)
}

/// A copy of `validation/machines/<from>` in `dir` as `<name>.toml` with the first line of `key`
/// set to `value` (the front axle's, for a suspension key), and its path.
pub fn edited_machine_from(dir: &Path, from: &str, name: &str, key: &str, value: &str) -> PathBuf {
    let text = std::fs::read_to_string(root().join("validation/machines").join(from)).unwrap();
    let mut found = false;
    let text: String = text
        .lines()
        .map(|l| {
            if !found && l.starts_with(&format!("{key} ")) {
                found = true;
                format!("{key} = {value}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    assert!(found, "no key {key} in {from}");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

/// Replaces the line `key = ...` of a scenario text.
pub fn set_line(text: &str, key: &str, value: &str) -> String {
    let mut found = false;
    let out = text
        .lines()
        .map(|l| {
            if l.starts_with(&format!("{key} = ")) {
                found = true;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert!(found, "no line `{key} = ` in {text}");
    out
}

/// Asserts a refusal: exit 2 within the bound, stderr naming `file` and the key.
pub fn assert_refused(what: &str, b: &Bounded, file: &str, key: &str) {
    assert_eq!(b.code, Some(2), "{what}: {}", b.text());
    assert!(b.wall < REFUSAL_BOUND, "{what}: {}", b.text());
    assert!(
        b.stderr.contains(file),
        "{what}: the file {file} is not named: {}",
        b.text()
    );
    assert!(
        b.stderr.contains(&format!("key `{key}`")),
        "{what}: the key `{key}` is not named: {}",
        b.text()
    );
}

#[test]
fn runs_beyond_the_budget_are_refused_before_any_work() {
    let dir = temp_dir("budget");
    let s = |name: &str, from: &str, edit: &dyn Fn(String) -> String| {
        scenario_copy(&dir, from, name, None, edit).display().to_string()
    };
    // At standstill the road is short: only the budget stops the analytic run's 8e13 bytes.
    let still = |d: &'static str| {
        move |t: String| set_line(&t, "duration_s", d).replace("c_n_s_m = 800.0", "c_n_s_m = 800.0\nspeed_km_h = 0.0")
    };
    let cases: Vec<(&str, String, Vec<&str>, &str, &str)> = vec![
        (
            "duration 1e9 s",
            s("still-1e9", "free-damped", &still("1e9")),
            vec![],
            "still-1e9.toml",
            "duration_s",
        ),
        (
            "duration 1e4 s",
            s("still-1e4", "free-damped", &still("1e4")),
            vec![],
            "still-1e4.toml",
            "duration_s",
        ),
        (
            "--dt 1e-8",
            s("dt", "free-damped", &|t| t),
            vec!["--dt", "1e-8"],
            "",
            "--dt",
        ),
        (
            "substeps 1e9",
            s("substeps", "free-damped", &|t| {
                t.replace("duration_s = 2.0", "duration_s = 2.0\nsubsteps = 1000000000")
            }),
            vec![],
            "substeps.toml",
            "substeps",
        ),
        (
            "sweep step 1e-6",
            s("sweep", "sensitivity-stiffness", &|t| set_line(&t, "step", "1e-6")),
            vec![],
            "sweep.toml",
            "sweep.step",
        ),
        (
            "bump of 1000 s: a 5.6 km road",
            s("long-bump", "bump-front-right", &|t| {
                set_line(&t, "duration_s", "1000.0")
            }),
            vec![],
            "long-bump.toml",
            "duration_s",
        ),
    ];
    for (what, file, extra, name, key) in cases {
        let mut args = vec![file.as_str()];
        args.extend(extra);
        let b = validate_bounded(&args, &dir, REFUSAL_BOUND * 2);
        assert_refused(what, &b, name, key);
        assert!(b.stderr.contains("limit"), "{what}: no limit stated: {}", b.text());
    }
}

#[test]
fn the_limits_can_be_raised_and_lowered() {
    let dir = temp_dir("raise");
    let file = scenario_copy(&dir, "free-damped", "short", None, &|t| {
        set_line(&t, "duration_s", "0.5")
    });
    let file = file.to_str().unwrap();
    // 0.5 s: 2e4 twin substeps per twin run, 5e3 analytic steps; a limit of 1e4 refuses it.
    let b = validate_bounded(&[file, "--max-steps", "1e4"], &dir, REFUSAL_BOUND);
    assert_refused("--max-steps 1e4", &b, "short.toml", "duration_s");
    assert!(b.stderr.contains("(--max-steps)"), "{}", b.text());
    let b = validate_bounded(&[file, "--max-memory-mb", "0.1"], &dir, REFUSAL_BOUND);
    assert_eq!(b.code, Some(2), "{}", b.text());
    assert!(b.stderr.contains("--max-memory-mb"), "{}", b.text());
    let b = validate_bounded(
        &[file, "--max-steps", "1e6", "--max-memory-mb", "100"],
        &dir,
        REFUSAL_BOUND * 6,
    );
    assert_eq!(b.code, Some(0), "{}", b.text());
    let b = validate_bounded(&[file, "--max-steps", "0"], &dir, REFUSAL_BOUND);
    assert_eq!(b.code, Some(2), "{}", b.text());
}

#[test]
fn extreme_machine_values_are_refused_naming_the_key() {
    let dir = temp_dir("extreme");
    // k = 1e100 at an analytic-only sweep point: before, nalgebra's Matrix::exp spun forever.
    let sweep = scenario_copy(&dir, "sensitivity-stiffness", "stiff-sweep", None, &|t| {
        t.replace("from = 3.5e5\nto = 4.5e5\nstep = 1e4", "values = [3.5e5, 4.5e5, 1e100]")
            .replace("twin_at = [3.5e5, 4.0e5, 4.5e5]", "twin_at = [3.5e5, 4.5e5]")
    });
    let b = validate_bounded(&[sweep.to_str().unwrap()], &dir, REFUSAL_BOUND);
    assert_refused("k = 1e100 in a sweep", &b, "stiff-sweep.toml", "sweep.values");
    assert!(b.stderr.contains("exponential"), "{}", b.text());
    // Before: index out of bounds in the damped modes (exit 101), or StepTooLarge by luck.
    for (key, value, why) in [
        ("mass_kg", "1e-300", "overflow"),
        ("c_n_s_m", "1e300", "overflow"),
        ("k_n_m", "1e100", "exponential"),
    ] {
        let name = format!("m-{key}");
        let machine = edited_machine(&dir, &name, key, value);
        let file = scenario_copy(&dir, "eigen", &format!("s-{key}"), Some(&machine), &|t| t);
        let b = validate_bounded(&[file.to_str().unwrap()], &dir, REFUSAL_BOUND);
        assert_refused(&format!("{key} = {value}"), &b, &format!("{name}.toml"), key);
        assert!(b.stderr.contains(why), "{key}: {}", b.text());
    }
}

#[test]
fn runs_that_measure_nothing_are_not_verdicts() {
    let dir = temp_dir("vacuous");
    let cases: Vec<(&str, PathBuf, &str)> = vec![
        (
            // Before: 15 checks on traces of 1 sample, some "passed".
            "duration 1e-6 s with the default output step",
            scenario_copy(&dir, "free-damped", "tiny", None, &|t| {
                set_line(&t, "duration_s", "1e-6")
            }),
            "duration_s",
        ),
        (
            "duration 5 ms: fewer than 10 default output steps",
            scenario_copy(&dir, "free-damped", "short", None, &|t| {
                set_line(&t, "duration_s", "0.005")
            }),
            "duration_s",
        ),
        (
            // The bump is met at t = 0.1 s.
            "a run that ends before the bump",
            scenario_copy(&dir, "bump-front-right", "early", None, &|t| {
                set_line(&t, "duration_s", "0.05")
            }),
            "duration_s",
        ),
        (
            // Before: PASS 9/9 on less than half a heave period.
            "an identification over 0.4 periods",
            scenario_copy(&dir, "eigen", "eigen-short", None, &|t| {
                set_line(&t, "duration_s", "0.05")
            }),
            "duration_s",
        ),
        (
            "a free run from rest",
            scenario_copy(&dir, "bump-front-right", "rest", None, &|t| {
                t.replace(
                    "kind = \"bump\"\nheight_m = 0.2\nomega_rad_s = 11.0\naxle = \"front\"\nreach_time_s = 0.1\ntrack = \"right\"",
                    "kind = \"flat\"",
                )
                // The seat's comfort needs a road, refused on its own (tests/comfort.rs).
                .replace(", \"seat_aw_m_s2\", \"seat_vdv_m_s175\", \"seat_mtvv_m_s2\"", "")
                .split("\n[[check]]")
                .filter(|c| !c.contains("quantity = \"seat_"))
                .collect::<Vec<_>>()
                .join("\n[[check]]")
            }),
            "initial",
        ),
    ];
    for (what, file, key) in cases {
        let b = validate_bounded(&[file.to_str().unwrap()], &dir, REFUSAL_BOUND);
        let name = file.file_name().unwrap().to_string_lossy().into_owned();
        assert_refused(what, &b, &name, key);
    }
}

#[test]
fn a_scenario_without_checks_is_not_a_pass() {
    let dir = temp_dir("no-checks");
    let file = scenario_copy(&dir, "free-damped", "unchecked", None, &|t| {
        let cut = t.find("[[check]]").unwrap();
        t[..cut].to_string()
    });
    let b = validate_bounded(&[file.to_str().unwrap()], &dir, REFUSAL_BOUND * 6);
    // Before: "PASS: 0 checks" and exit 0.
    assert_eq!(b.code, Some(2), "{}", b.text());
    assert!(b.stdout.contains("0 checks: nothing validated"), "{}", b.text());
    assert!(!b.stdout.contains("PASS"), "{}", b.text());
    let report = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(report.contains("0 checks: nothing validated"), "{report}");
}

#[test]
fn a_misspelled_key_is_named_with_the_key_it_stands_for() {
    let dir = temp_dir("typo");
    let machine = dir.join("typo-machine.toml");
    let text = std::fs::read_to_string(root().join("validation/machines/mmt45.toml")).unwrap();
    std::fs::write(&machine, text.replace("mass_kg = ", "mass_kgs = ")).unwrap();
    let file = scenario_copy(&dir, "eigen", "typo", Some(&machine), &|t| t);
    let b = validate_bounded(&[file.to_str().unwrap()], &dir, REFUSAL_BOUND);
    assert_refused("mass_kgs", &b, "typo-machine.toml", "mass_kg");
    assert!(
        b.stderr.contains("unknown key `mass_kgs`: did you mean `mass_kg`?"),
        "{}",
        b.text()
    );
    // An unknown key with every required one present: "did you mean" in the scenario too.
    let file = scenario_copy(&dir, "eigen", "typo2", None, &|t| t.replace("focus = ", "focuss = "));
    let b = validate_bounded(&[file.to_str().unwrap()], &dir, REFUSAL_BOUND);
    assert_refused("focuss", &b, "typo2.toml", "focuss");
    assert!(b.stderr.contains("(did you mean `focus`?)"), "{}", b.text());
}
