//! Property: whatever finite or non-finite value a machine file gives any of its numeric keys, from
//! 1e-300 to 1e300, zero, negative, NaN or infinite, `validate` ends with exit 0, 1 or 2 within a
//! time bound: never a panic (101), an abort (134), a hang or a signal. The values reach the model's
//! eigen solvers and matrix exponential, the twin's step limit and the budget; what they cannot take
//! must be refused first (exit 2 naming the key).
//!
//! The cases are drawn by proptest from a fixed seed (`TestRng::deterministic_rng`), so a failure
//! reproduces; each runs the short free response of `eigen` (0.5 s: modes, twin, assumptions).

use std::time::Duration;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRng, TestRunner};
use ridecheck_machine::{Machine, NUMERIC_KEYS};

use crate::limits::{edited_machine, set_line, validate_bounded};
use crate::util::{scenario_copy, temp_dir};

/// Longest one case may take: a twin run of 0.5 s with its linearity run takes about 1 s; 60 s
/// allows for the two shared cores of CI and the other tests running beside.
const CASE_BOUND: Duration = Duration::from_secs(60);

/// Cases drawn: each key is hit about 7 times, as the first or the second of a pair.
const CASES: u32 = 48;

/// A value for machine key `k` as TOML: mostly near the paper's value (x 10^-2 .. 10^2, so that
/// runs are made and judged), else magnitudes 10^-300 .. 10^300 of either sign, zero, NaN and the
/// infinities.
fn machine_value(k: usize) -> impl Strategy<Value = String> {
    let paper = (NUMERIC_KEYS[k].get)(&Machine::paper_mmt45());
    let toml = |v: f64| {
        if v.is_finite() {
            format!("{v:e}")
        } else {
            "inf".to_string()
        }
    };
    prop_oneof![
        4 => (-2.0f64..2.0).prop_map(move |u| toml(paper * 10f64.powf(u))),
        3 => (1.0f64..10.0, -300i32..=300, any::<bool>()).prop_map(move |(mantissa, exponent, negative)| {
            let v = mantissa * 10f64.powi(exponent);
            toml(if negative { -v } else { v })
        }),
        1 => Just("0.0".to_string()),
        1 => Just("nan".to_string()),
        1 => Just("inf".to_string()),
        1 => Just("-inf".to_string()),
        1 => Just("1e-300".to_string()),
        1 => Just("1e300".to_string()),
    ]
}

/// A key and a value for it.
fn key_value() -> impl Strategy<Value = (usize, String)> {
    (0..NUMERIC_KEYS.len()).prop_flat_map(|k| (Just(k), machine_value(k)))
}

/// Replaces the first line `key ...` of a machine file (its lines carry comments after the value;
/// `[assumed]` may repeat the key further down).
fn set_machine_line(text: &str, key: &str, value: &str) -> String {
    let mut done = false;
    text.lines()
        .map(|l| {
            if !done && l.starts_with(&format!("{key} ")) {
                done = true;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn any_machine_value_is_run_or_refused_in_time_never_a_panic_abort_or_hang() {
    let dir = temp_dir("machine-values");
    let config = Config {
        cases: CASES,
        // A failing case is reported as drawn: shrinking would rerun the binary many times.
        max_shrink_iters: 0,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(config.clone(), TestRng::deterministic_rng(config.rng_algorithm));
    let strategy = (key_value(), proptest::option::of(key_value()));
    let counter = std::sync::atomic::AtomicUsize::new(0);
    let codes = std::sync::Mutex::new([0usize; 3]);
    let result = runner.run(&strategy, |((k1, v1), second)| {
        let n = counter.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        // One key edited, or two when a second one is drawn.
        let key1 = NUMERIC_KEYS[k1].name;
        let machine = edited_machine(&dir, &format!("m{n}"), key1, &v1);
        let mut what = format!("{key1} = {v1}");
        if let Some((k2, v2)) = second.filter(|(k2, _)| *k2 != k1) {
            let key2 = NUMERIC_KEYS[k2].name;
            let text = std::fs::read_to_string(&machine).unwrap();
            std::fs::write(&machine, set_machine_line(&text, key2, &v2)).unwrap();
            what = format!("{what}, {key2} = {v2}");
        }
        let scenario = scenario_copy(&dir, "eigen", &format!("s{n}"), Some(&machine), &|t| {
            set_line(&t, "duration_s", "0.5")
        });
        let b = validate_bounded(&[scenario.to_str().unwrap()], &dir, CASE_BOUND);
        // Killed at the bound (a hang), or ended by a signal (an abort): no exit code.
        prop_assert!(
            b.code.is_some(),
            "{what}: no exit within {CASE_BOUND:?} (a hang, or a signal): {}",
            b.text()
        );
        prop_assert!(
            matches!(b.code, Some(0..=2)),
            "{what}: exit {:?} is none of 0 (passed), 1 (a check failed), 2 (refused): {}",
            b.code,
            b.text()
        );
        prop_assert!(!b.stderr.contains("panicked"), "{what}: a panic: {}", b.text());
        codes.lock().unwrap()[b.code.unwrap() as usize] += 1;
        println!(
            "{what}: exit {:?} in {:.1} s {}",
            b.code,
            b.wall.as_secs_f64(),
            b.stderr.lines().last().unwrap_or("")
        );
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let [pass, fail, refused] = *codes.lock().unwrap();
    println!("{CASES} machines: exit 0 {pass}, exit 1 {fail}, exit 2 {refused}");
    // The draws must reach the runs too, not only the refusals.
    assert!(
        pass + fail > 0,
        "every case was refused: the property tests nothing past the checks"
    );
}
