//! A refusal names the key that drives the checked quantity out of range, not the last key the check
//! read, and prints its numbers readably (6 significant digits: `1e300`, never 300 digits). Each
//! case edits a default machine or scenario in a temporary folder and runs the `validate` binary.

use std::path::Path;

use crate::limits::{REFUSAL_BOUND, assert_refused, edited_machine_from, set_line, validate_bounded};
use crate::util::{scenario_copy, temp_dir};

/// Most digits a number in a message may run to: 6 significant digits, plus the zeros of a plain
/// value below 1e9 (`100000000`) and a three-digit exponent.
const MAX_DIGIT_RUN: usize = 9;

/// The longest run of consecutive digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

/// Runs `file` and asserts a refusal naming `file_name` and `key`, with `shown` (the value as the
/// message gives it) in stderr and no unreadable number.
fn assert_blames(what: &str, file: &Path, dir: &Path, file_name: &str, key: &str, shown: &str) {
    let b = validate_bounded(&[file.to_str().unwrap()], dir, REFUSAL_BOUND);
    assert_refused(what, &b, file_name, key);
    assert!(b.stderr.contains(shown), "{what}: `{shown}` not in: {}", b.text());
    assert!(
        longest_digit_run(&b.stderr) <= MAX_DIGIT_RUN,
        "{what}: a number beyond 6 significant digits: {}",
        b.text()
    );
}

#[test]
fn an_axle_value_out_of_range_is_named_not_the_half_track() {
    let dir = temp_dir("blame-axle");
    // Before: each named `half_track_m` ("1e0"), the last body key, all at the paper's values.
    for (key, value, shown) in [
        ("k_s_n_m", "1e12", "1e12"),
        ("k_s_n_m", "1e300", "1e300"),
        ("m_u_kg", "1e-3", "0.001"),
        ("c_s_n_s_m", "1e300", "1e300"),
    ] {
        let name = format!("axle-{key}-{value}");
        let machine = edited_machine_from(&dir, "mmt45-axle-suspension.toml", &name, key, value);
        let file = scenario_copy(&dir, "axle-free", &format!("s-{name}"), Some(&machine), &|t| t);
        assert_blames(
            &format!("{key} = {value}"),
            &file,
            &dir,
            &format!("{name}.toml"),
            &format!("suspension.front.{key}"),
            shown,
        );
    }
}

#[test]
fn an_lqr_force_size_out_of_range_is_named_not_the_road_cutoff() {
    let dir = temp_dir("blame-lqr");
    // 1e-300: a weight 1 / size^2 that overflows; 1e150: one so small beside the seat's term that R
    // is not positive definite in f64. Before: both named `road_cutoff_cycles_m`.
    for (value, shown) in [("1e-300", "1e-300"), ("1e150", "1e150")] {
        let file = scenario_copy(&dir, "axle-control-road-c", &format!("lqr-{value}"), None, &|t| {
            set_line(&t, "force_n", value)
        });
        assert_blames(
            &format!("force_n = {value}"),
            &file,
            &dir,
            &format!("lqr-{value}.toml"),
            "controller.lqr.force_n",
            shown,
        );
    }
}

#[test]
fn a_fade_in_longer_than_the_run_is_named_not_the_duration() {
    let dir = temp_dir("blame-fade");
    // Before: `duration_s`, though the run would hold its window with the default fade-in.
    let file = scenario_copy(&dir, "road-class-a", "fade", None, &|t| {
        t.replace("length_m = 2000.0", "length_m = 2000.0\nfade_in_m = 1e9")
    });
    assert_blames("fade_in_m = 1e9", &file, &dir, "fade.toml", "terrain.fade_in_m", "1e9");
}

#[test]
fn road_lengths_and_spacings_out_of_range_are_named_with_readable_numbers() {
    let dir = temp_dir("blame-road");
    // Before: `dx_m` for both, and 300-digit numbers ("1000...0 m of road", "0.000...01 m").
    for (what, edit, key, shown) in [
        ("length_m = 1e300", "length_m = 1e300", "terrain.length_m", "1e300"),
        (
            "dx_m = 1e-300",
            "length_m = 2000.0\ndx_m = 1e-300",
            "terrain.dx_m",
            "1e-300",
        ),
    ] {
        let name = if key.ends_with("length_m") { "long" } else { "fine" };
        let file = scenario_copy(&dir, "road-class-a", name, None, &|t| {
            t.replace("length_m = 2000.0", edit)
        });
        assert_blames(what, &file, &dir, &format!("{name}.toml"), key, shown);
    }
}
