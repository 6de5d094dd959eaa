//! Loading scenario files: what loads, and that every unusable key is an error naming the file and
//! the key (misspelled names included: nothing falls back to a default).

use std::path::{Path, PathBuf};

use ridecheck_machine::Coord;
use ridecheck_record::{Focus, Quantity, SweepParameter};

use super::load;
use super::load::lexically_normal;

/// The machine file of the scenarios written here: the paper's.
const MACHINE: &str = ridecheck_machine::PAPER_MMT45_TOML;

const GOOD: &str = r#"
description = "free"
cites = "Fig. 2"
machine = "m.toml"
duration_s = 2.0
outputs = ["p_heave_rad_s", "max_error_over_peak"]
[machine_overrides]
c_n_s_m = 0.0
[initial]
qd = [0.1, 0.1, 0.1]
[terrain]
kind = "flat"
[[check]]
quantity = "p_heave_rad_s"
tolerance = 1e-3
why = "reason"
"#;

fn dir_with(files: &[(&str, &str)]) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "ridecheck-scenario-test-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("m.toml"), MACHINE).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir
}

#[test]
fn machine_paths_are_shown_without_dot_dot() {
    assert_eq!(
        lexically_normal(Path::new("validation/scenarios/../machines/m.toml")),
        PathBuf::from("validation/machines/m.toml")
    );
    assert_eq!(lexically_normal(Path::new("../m.toml")), PathBuf::from("../m.toml"));
    assert_eq!(lexically_normal(Path::new("./s/../m.toml")), PathBuf::from("m.toml"));
}

#[test]
fn good_file_loads_with_overrides() {
    let dir = dir_with(&[("s.toml", GOOD)]);
    let s = load(&dir.join("s.toml"), None).unwrap();
    assert_eq!(s.name, "s");
    assert_eq!(s.cases.len(), 1);
    assert_eq!(s.cases[0].machine.c_n_s_m, 0.0);
    assert_eq!(s.cases[0].initial.qd, [0.1; 3]);
    assert!(s.wants_modes());
}

#[test]
fn errors_name_file_and_key() {
    let cases = [
        (GOOD.replace("cites", "citez"), "cites"),
        (GOOD.replace("duration_s = 2.0", "duration_s = -2.0"), "duration_s"),
        (GOOD.replace("\"m.toml\"", "\"nope.toml\""), "machine"),
        (
            GOOD.replace("c_n_s_m = 0.0", "c_n_s_m = -1.0"),
            "machine_overrides.c_n_s_m",
        ),
        (GOOD.replace("c_n_s_m = 0.0", "color = 1.0"), "machine_overrides.color"),
        (GOOD.replace("tolerance = 1e-3", "tolerance = 0"), "check[0].tolerance"),
        (
            GOOD.replace("quantity = \"p_heave_rad_s\"", "quantity = \"peak_z_m\""),
            "check[0].quantity",
        ),
        (
            GOOD.replace("kind = \"flat\"", "kind = \"flat\"\nheight_m = 1"),
            "terrain.height_m",
        ),
        (GOOD.replace("qd = [0.1, 0.1, 0.1]", "qd = [0.1, 0.0, 0.1]"), "initial"),
    ];
    for (text, key) in cases {
        let dir = dir_with(&[("s.toml", &text)]);
        let err = load(&dir.join("s.toml"), None).unwrap_err();
        assert_eq!(err.key(), Some(key), "{err}");
        assert!(err.to_string().contains("s.toml: key"), "{err}");
    }
}

#[test]
fn misspelled_names_are_errors_naming_file_key_and_known_names() {
    let three_checks = GOOD.replace(
        "[[check]]",
        "[[check]]\nquantity = \"max_error_over_peak\"\ntolerance = 1e-3\nwhy = \"r\"\n\
         [[check]]\nquantity = \"p_heave_rad_s\"\ntolerance = 1e-3\nwhy = \"r\"\n[[check]]",
    );
    let all_quantities = Quantity::known_names();
    let cases = [
        (
            GOOD.replace("\"max_error_over_peak\"]", "\"max_eror_over_peak\"]"),
            "outputs",
            "unknown quantity `max_eror_over_peak`",
            all_quantities.as_str(),
        ),
        (
            GOOD.replace("[machine_overrides]", "focus = \"acceleration\"\n[machine_overrides]"),
            "focus",
            "`acceleration`",
            "heave, pitch, roll, accel",
        ),
        (
            three_checks.replace(
                "quantity = \"p_heave_rad_s\"\ntolerance = 1e-3\nwhy = \"reason\"",
                "quantity = \"p_heave\"\ntolerance = 1e-3\nwhy = \"reason\"",
            ),
            "check[2].quantity",
            "unknown quantity `p_heave`",
            all_quantities.as_str(),
        ),
        (
            GOOD.replace(
                "[[check]]",
                "[sweep]\nparameter = \"k\"\nvalues = [1e6, 2e6]\n[[check]]",
            ),
            "sweep.parameter",
            "`k`",
            "k_n_m, c_n_s_m",
        ),
        (
            GOOD.replace("[[check]]", "[reference]\np_heave = 50.0\n[[check]]"),
            "reference.p_heave",
            "unknown quantity `p_heave`",
            all_quantities.as_str(),
        ),
    ];
    for (text, key, what, known) in cases {
        let dir = dir_with(&[("s.toml", &text)]);
        let err = load(&dir.join("s.toml"), None).unwrap_err();
        assert_eq!(err.key(), Some(key), "{err}");
        let message = err.to_string();
        assert!(message.contains(&format!("s.toml: key `{key}`")), "{message}");
        assert!(message.contains(what) && message.contains(known), "{message}");
    }
}

#[test]
fn names_are_read_into_their_types() {
    let dir = dir_with(&[("s.toml", GOOD)]);
    let s = load(&dir.join("s.toml"), None).unwrap();
    assert_eq!(
        s.outputs,
        vec![Quantity::Pulsation(Coord::Heave), Quantity::MaxErrorOverPeak]
    );
    assert_eq!(s.focus, Focus::Coord(Coord::Heave), "default focus");
    assert_eq!(s.checks[0].quantity, Quantity::Pulsation(Coord::Heave));
    let damping = GOOD
        .replace("[machine_overrides]", "focus = \"accel\"\n[machine_overrides]")
        .replace(
            "[[check]]",
            "[sweep]\nparameter = \"c_n_s_m\"\nvalues = [0.0, 800.0]\n[[check]]",
        );
    std::fs::write(dir.join("s.toml"), damping).unwrap();
    let s = load(&dir.join("s.toml"), None).unwrap();
    assert_eq!(s.focus, Focus::Accel);
    assert_eq!(s.sweep.as_ref().unwrap().parameter, SweepParameter::TireDamping);
    assert_eq!(s.cases[1].parameter, Some((SweepParameter::TireDamping, 800.0)));
    assert_eq!(s.cases[1].machine.c_n_s_m, 800.0);
}

#[test]
fn sweep_and_over() {
    let sweep = GOOD.replace(
        "[[check]]",
        "[sweep]\nparameter = \"k_n_m\"\nfrom = 3.5e5\nto = 4.5e5\nstep = 1e4\ntwin_at = [3.5e5, 4.0e5, 4.5e5]\n[[check]]",
    );
    let over = r#"
description = "dlc"
cites = "eq. (9)"
machine = "m.toml"
outputs = ["peak_dlc"]
over = ["s"]
[machine_overrides]
c_n_s_m = 800.0
[reference]
peak_dlc = 1.6
"#;
    let dir = dir_with(&[("s.toml", &sweep), ("d.toml", over)]);
    let s = load(&dir.join("s.toml"), None).unwrap();
    assert_eq!(s.cases.len(), 11);
    assert_eq!(s.cases.iter().filter(|c| c.twin).count(), 3);
    assert_eq!(s.cases[10].machine.k_n_m, 4.5e5);
    // A sweep is not a single run: `over` refuses it.
    let err = load(&dir.join("d.toml"), None).unwrap_err();
    assert_eq!(err.key(), Some("over"));
    std::fs::write(dir.join("s.toml"), GOOD).unwrap();
    let d = load(&dir.join("d.toml"), None).unwrap();
    assert_eq!(d.cases.len(), 1);
    assert_eq!(d.cases[0].machine.c_n_s_m, 800.0);
    assert_eq!(d.reference, vec![(Quantity::PeakDlc, 1.6)]);
}

/// Fig. 3 around the machine's own k: 0.5 k .. 1.5 k with the twin at both ends and the middle.
#[test]
fn the_machine_stiffness_sweep_spans_half_to_one_and_a_half_k() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/scenarios");
    let s = load(&dir.join("sensitivity-stiffness-machine.toml"), None).unwrap();
    let sweep = s.sweep.as_ref().unwrap();
    let k = s.machine.k_n_m;
    assert_eq!(sweep.parameter, SweepParameter::TireStiffness);
    assert_eq!(sweep.values.first().copied(), Some(0.5 * k));
    assert_eq!(sweep.values.last().copied(), Some(1.5 * k));
    let twin: Vec<f64> = sweep
        .values
        .iter()
        .zip(&sweep.twin)
        .filter(|(_, t)| **t)
        .map(|(v, _)| *v)
        .collect();
    assert_eq!(twin, vec![0.5 * k, k, 1.5 * k]);
    // The paper's own range is far below it (section 4 against section 3).
    let paper = load(&dir.join("sensitivity-stiffness.toml"), None).unwrap();
    let top = paper.sweep.as_ref().unwrap().values.last().copied().unwrap();
    assert!(top < 0.2 * k, "{top}");
}

#[test]
fn readings_are_named_and_need_their_runs() {
    let bad_name = GOOD.replace("[machine_overrides]", "readings = [\"dlc16\"]\n[machine_overrides]");
    let dir = dir_with(&[("s.toml", &bad_name)]);
    let e = load(&dir.join("s.toml"), None).unwrap_err().to_string();
    assert!(
        e.contains("readings") && e.contains("`dlc16` is not one of dlc, damping_amplitude"),
        "{e}"
    );
    let no_sweep = GOOD.replace(
        "[machine_overrides]",
        "readings = [\"damping_amplitude\"]\n[machine_overrides]",
    );
    let dir = dir_with(&[("s.toml", &no_sweep)]);
    let e = load(&dir.join("s.toml"), None).unwrap_err().to_string();
    assert!(e.contains("readings") && e.contains("[sweep] over c_n_s_m"), "{e}");
    let ok = GOOD.replace("[machine_overrides]", "readings = [\"dlc\"]\n[machine_overrides]");
    let dir = dir_with(&[("s.toml", &ok)]);
    let s = load(&dir.join("s.toml"), None).unwrap();
    assert_eq!(s.readings.kinds, vec![super::PaperReading::Dlc]);
}

#[test]
fn output_steps_and_sweeps_are_bounded_before_any_value_is_made() {
    let bump = GOOD
        .replace("duration_s = 2.0", "duration_s = 0.8")
        .replace("outputs = [\"p_heave_rad_s\", \"max_error_over_peak\"]", "outputs = [\"peak_z_m\"]")
        .replace("[initial]\nqd = [0.1, 0.1, 0.1]\n", "")
        .replace(
            "kind = \"flat\"",
            "kind = \"bump\"\nheight_m = 0.2\nomega_rad_s = 11.0\naxle = \"front\"\nreach_time_s = 0.1\ntrack = \"right\"",
        )
        .replace("quantity = \"p_heave_rad_s\"", "quantity = \"peak_z_m\"");
    let over = |output_dt: &str| {
        format!(
            "description = \"d\"\ncites = \"c\"\nmachine = \"m.toml\"\noutputs = [\"peak_z_m\"]\n{output_dt}over = [\"b\"]\n"
        )
    };
    // `over`: every case keeps its own 0.8 s, so 0.1 s leaves 8 samples in it: refused; 0.05 s is fine.
    let dir = dir_with(&[("b.toml", &bump), ("o.toml", &over("output_dt_s = 0.1\n"))]);
    let err = load(&dir.join("o.toml"), None).unwrap_err();
    assert_eq!(err.key(), Some("output_dt_s"), "{err}");
    let dir = dir_with(&[("b.toml", &bump), ("o.toml", &over("output_dt_s = 0.05\n"))]);
    load(&dir.join("o.toml"), None).unwrap();
    // A sweep of 1e11 values is refused on its step before one value is made; so is a long list.
    let sweep = |s: &str| GOOD.replace("[terrain]", &format!("[sweep]\nparameter = \"k_n_m\"\n{s}\n[terrain]"));
    let dir = dir_with(&[("s.toml", &sweep("from = 3.5e5\nto = 4.5e5\nstep = 1e-6"))]);
    let err = load(&dir.join("s.toml"), None).unwrap_err();
    assert_eq!(err.key(), Some("sweep.step"), "{err}");
    let many: Vec<String> = (0..=super::sweep::MAX_SWEEP_POINTS)
        .map(|i| format!("{}", 1e5 + i as f64))
        .collect();
    let dir = dir_with(&[("s.toml", &sweep(&format!("values = [{}]", many.join(", "))))]);
    let err = load(&dir.join("s.toml"), None).unwrap_err();
    assert_eq!(err.key(), Some("sweep.values"), "{err}");
}
