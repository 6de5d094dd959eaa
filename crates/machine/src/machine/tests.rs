use super::*;
use std::path::Path;

use crate::toml_table::LoadError;

/// The one machine fixture: the paper's file as it is.
const GOOD: &str = PAPER_MMT45_TOML;

/// `text` without the line of `key`.
fn without(text: &str, key: &str) -> String {
    text.lines()
        .filter(|l| !l.starts_with(&format!("{key} =")))
        .collect::<Vec<_>>()
        .join("\n")
}

fn load(text: &str) -> Result<Machine, LoadError> {
    Machine::from_toml_str(Path::new("m.toml"), text)
}

#[test]
fn good_file_loads() {
    // Every value differs from the paper's machine (which `from_table` starts from) and from
    // every other, so a key that is not read, or read into the wrong field, shows.
    const DISTINCT: &str = r#"
name = "t"
mass_kg = 4100
j1_pitch_kg_m2 = 1100.0
j2_roll_kg_m2 = 1200.0
k_n_m = 2.6e6
c_n_s_m = 810.0
l1_m = 2.1
l2_m = 1.9
half_track_m = 0.9
speed_km_h = 18.0
g_m_s2 = 9.8
[assumed]
half_track_m = "guess"
"#;
    let expected = Machine {
        name: "t".to_string(),
        mass_kg: 4100.0,
        j1_pitch_kg_m2: 1100.0,
        j2_roll_kg_m2: 1200.0,
        k_n_m: 2.6e6,
        c_n_s_m: 810.0,
        l1_m: 2.1,
        l2_m: 1.9,
        half_track_m: 0.9,
        speed_m_s: 18.0 / 3.6,
        g_m_s2: 9.8,
        seat: Seat::CENTRE_OF_MASS,
        seat_from_file: false,
        suspension: None,
        assumed: vec![("half_track_m".to_string(), "guess".to_string())],
        source: Some(PathBuf::from("m.toml")),
    };
    assert_eq!(load(DISTINCT).unwrap(), expected);
    // The paper's file loads, and so does an integer where a float is expected.
    assert_eq!(load(GOOD).unwrap().mass_kg, 4000.0);
    assert_eq!(
        load(&GOOD.replace("mass_kg = 4000.0", "mass_kg = 4000"))
            .unwrap()
            .mass_kg,
        4000.0
    );
}

#[test]
fn impossible_values_name_the_key() {
    for (key, bad) in [
        ("mass_kg", "0"),
        ("j1_pitch_kg_m2", "-1.0"),
        ("k_n_m", "nan"),
        ("half_track_m", "0.0"),
        ("c_n_s_m", "-1.0"),
        ("l2_m", "inf"),
    ] {
        let text = GOOD
            .lines()
            .map(|l| {
                if l.starts_with(&format!("{key} =")) {
                    format!("{key} = {bad}")
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        let err = load(&text).unwrap_err();
        assert_eq!(err.key(), Some(key), "{err}");
        assert!(err.to_string().starts_with("m.toml: key"), "{err}");
    }
}

#[test]
fn unknown_and_missing_keys_are_rejected() {
    let err = load(&GOOD.replace("\nname = ", "\nnme = ")).unwrap_err();
    assert_eq!(err.key(), Some("nme"));
    let err = load(&without(GOOD, "k_n_m")).unwrap_err();
    assert_eq!(err.key(), Some("k_n_m"));
    assert!(err.to_string().contains("missing"));
    let err = load(&GOOD.replace("[assumed]\nhalf_track_m =", "[assumed]\ntrack =")).unwrap_err();
    assert_eq!(err.key(), Some("assumed.track"));
}

#[test]
fn a_misspelled_key_is_named_with_the_key_it_stands_for() {
    let err = load(&GOOD.replace("mass_kg = 4000", "mass_kgs = 4000")).unwrap_err();
    assert_eq!(err.key(), Some("mass_kg"));
    assert!(
        err.to_string()
            .contains("missing (a number is required); found unknown key `mass_kgs`: did you mean `mass_kg`?"),
        "{err}"
    );
    // A present key near a missing one is not a typo when it is a key of its own.
    let err = load(&without(GOOD, "l1_m")).unwrap_err();
    assert_eq!(err.key(), Some("l1_m"));
    assert!(!err.to_string().contains("did you mean"), "{err}");
    let mut m = Machine::paper_mmt45();
    let reason = m.set_key("k_nm", 1.0).unwrap_err().to_string();
    assert!(reason.contains("(did you mean `k_n_m`?)"), "{reason}");
}

#[test]
fn static_loads_balance_weight_and_pitch_moment() {
    let m = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let f = m.static_loads_n();
    let weight = m.mass_kg * m.g_m_s2;
    assert!((f.iter().sum::<f64>() - weight).abs() < 1e-9 * weight);
    let moment: f64 = Wheel::ALL.iter().map(|&w| f[w.index()] * m.wheel_x_m(w)).sum();
    assert!(moment.abs() < 1e-9 * weight);
}
