//! Every scenario catches a wrong twin: each file of `validation/scenarios` runs with the twin alone
//! perturbed (its tire stiffness by 1 %, then, in a second run, its tire damping by 10 %; the
//! analytic model keeps the file's values) and at least one of its checks must fail. A scenario that
//! cannot see one of these perturbations says so and why in its file (`perturbation_blind_k =
//! "reason"`, `perturbation_blind_c = "reason"`), which this test reads. The binary prints the perturbation in
//! the report's header so that such a run is never taken for a real one.

use std::time::Instant;

use ridecheck_validate::run::{RunOptions, TwinPerturbation};
use ridecheck_validate::scenario::list_dir;

use crate::cli::{text, validate};
use crate::util::{root, temp_dir};

/// The stiffness perturbation: 1 %, a fifth of the 5 % goal of the paper's tire data.
const K_FACTOR: f64 = 1.01;

/// The damping perturbation: 10 %, twice the 5 % goal for damping ratios.
const C_FACTOR: f64 = 1.1;

/// The reason a scenario file gives for not seeing the perturbation `key`
/// (`perturbation_blind_k` or `perturbation_blind_c`), if it gives one.
fn blind_reason(file: &std::path::Path, key: &str) -> Option<String> {
    std::fs::read_to_string(file).unwrap().lines().find_map(|l| {
        l.trim()
            .strip_prefix(key)
            .and_then(|r| r.trim_start().strip_prefix('='))
            .map(|r| r.trim().trim_matches('"').to_string())
    })
}

/// The scenarios whose checks all pass with the twin perturbed by `p` (none should, but for the blind
/// files), with the largest error over tolerance of each.
fn uncaught(p: TwinPerturbation) -> Vec<String> {
    let files = list_dir(&root().join("validation/scenarios")).unwrap();
    let options = RunOptions {
        twin_perturbation: p,
        ..RunOptions::default()
    };
    let start = Instant::now();
    let reports = ridecheck_validate::run_scenarios(
        ridecheck_validate::load_all(&files, None).unwrap(),
        &options,
        &|_, _, _| {},
    )
    .unwrap();
    println!(
        "twin perturbed k x{} c x{}: {} scenarios in {:.1} s",
        p.k_factor,
        p.c_factor,
        reports.len(),
        start.elapsed().as_secs_f64()
    );
    let key = if p.k_factor != 1.0 {
        "perturbation_blind_k"
    } else {
        "perturbation_blind_c"
    };
    let mut missed = Vec::new();
    for r in &reports {
        let failed = r.failed_count();
        let worst = r
            .rows
            .iter()
            .filter_map(|row| row.verdict.as_ref().map(|v| (row.label(), v.error / v.tolerance)))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        println!(
            "  {}: {failed} of {} checks failed; largest error / tolerance {:?}",
            r.scenario.name,
            r.check_count(),
            worst
        );
        match blind_reason(&r.scenario.file, key) {
            Some(why) if failed == 0 => println!("    blind ({key}): {why}"),
            Some(_) => println!("    {key} is stale: the scenario catches the perturbation now"),
            None if failed == 0 => {
                missed.push(format!("{} (largest error / tolerance {:?})", r.scenario.name, worst));
            }
            None => {}
        }
    }
    missed
}

#[test]
fn every_scenario_fails_with_the_twins_tire_stiffness_off_by_one_percent() {
    let missed = uncaught(TwinPerturbation {
        k_factor: K_FACTOR,
        c_factor: 1.0,
    });
    assert!(
        missed.is_empty(),
        "passed with a wrong twin (k x{K_FACTOR}): {missed:#?}"
    );
}

#[test]
fn every_scenario_fails_with_the_twins_tire_damping_off_by_ten_percent() {
    let missed = uncaught(TwinPerturbation {
        k_factor: 1.0,
        c_factor: C_FACTOR,
    });
    assert!(
        missed.is_empty(),
        "passed with a wrong twin (c x{C_FACTOR}): {missed:#?}"
    );
}

#[test]
fn a_perturbed_run_says_so_in_every_report_and_fails() {
    let dir = temp_dir("perturbed");
    let json = dir.join("r.json");
    let o = validate(
        &[
            "free-damped",
            "--no-record",
            "--perturb-twin-c",
            "1.1",
            "--json",
            json.to_str().unwrap(),
        ],
        &dir,
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(
        stdout.starts_with("== TWIN PERTURBED: tire k x1, tire c x1.1"),
        "{}",
        text(&o)
    );
    assert!(stdout.contains("FAIL (TWIN PERTURBED): "), "{}", text(&o));
    let md = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(md.contains("TWIN PERTURBED"), "{md}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["twin_perturbation"]["c_factor"], 1.1);
    // Without the option, the same scenario passes and says nothing of a perturbation.
    let o = validate(&["free-damped", "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(!String::from_utf8_lossy(&o.stdout).contains("PERTURBED"));
}

#[test]
fn a_perturbation_factor_that_is_not_a_positive_number_is_refused() {
    let dir = temp_dir("perturb-bad");
    for (flag, value) in [
        ("--perturb-twin-k", "0"),
        ("--perturb-twin-c", "-1"),
        ("--perturb-twin-k", "nan"),
        ("--perturb-twin-c", "inf"),
    ] {
        let o = validate(&["free-damped", "--no-record", &format!("{flag}={value}")], &dir);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}: {}", text(&o));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(flag) && err.contains("finite number > 0"), "{err}");
    }
}
