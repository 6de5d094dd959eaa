//! The machine files under `validation/machines/` load, and the paper's file holds the paper's values.

use ridecheck_machine::{Machine, NUMERIC_KEYS};

use crate::util::root;

/// A file value read back through the key table against the text: the speed is stored in m/s and
/// read back in km/h (v / 3.6 x 3.6), a rounding of one or two ulps; every other key is stored as
/// written.
const READ_BACK_REL_TOL: f64 = 1e-15;

#[test]
fn mmt45_file_is_the_papers_machine() {
    let m = Machine::load(&root().join("validation/machines/mmt45.toml")).unwrap();
    // Every field, the seat, the (absent) suspension and the assumptions' reasons included; only
    // the source differs (the compiled-in text has no file).
    assert_eq!(
        Machine {
            source: None,
            ..m.clone()
        },
        Machine::paper_mmt45()
    );
    assert!(
        m.is_assumed("half_track_m"),
        "the half track must be marked as an assumption"
    );
}

/// `key = value` pairs of one table, in file order.
type Pairs = Vec<(String, String)>;

/// The `key = value` lines of a machine file, read from the text without the loader: the top
/// table's, the `[assumed]` table's, and the `[suspension.front]` and `[suspension.rear]` tables'
/// (keys with their table, `suspension.front.k_s_n_m`); values without their comments, strings
/// without their quotes.
fn key_values(text: &str) -> (Pairs, Pairs, Pairs) {
    let (mut top, mut assumed, mut suspension) = (Vec::new(), Vec::new(), Vec::new());
    let mut table = String::new();
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(name) = line.strip_prefix('[') {
            table = name.strip_suffix(']').expect("a closed table header").to_string();
            assert!(
                ["assumed", "suspension.front", "suspension.rear"].contains(&table.as_str()),
                "the tables of a machine file: [{table}]"
            );
            continue;
        }
        let (key, value) = line.split_once('=').expect("a `key = value` line");
        let value = value.trim();
        let value = match value.strip_prefix('"') {
            Some(quoted) => quoted.split_once('"').expect("a closed string").0,
            None => value.split('#').next().unwrap().trim(),
        };
        let key = key.trim();
        match table.as_str() {
            "" => top.push((key.to_string(), value.to_string())),
            "assumed" => assumed.push((key.to_string(), value.to_string())),
            axle => suspension.push((format!("{axle}.{key}"), value.to_string())),
        }
    }
    (top, assumed, suspension)
}

/// The value of a suspension key (`suspension.front.k_s_n_m`) of a loaded machine.
fn suspension_value(m: &Machine, key: &str) -> Option<f64> {
    let s = m.suspension?;
    let (axle, name) = key.strip_prefix("suspension.")?.split_once('.')?;
    let a = match axle {
        "front" => s.front,
        "rear" => s.rear,
        _ => return None,
    };
    match name {
        "m_u_kg" => Some(a.m_u_kg),
        "k_s_n_m" => Some(a.k_s_n_m),
        "c_s_n_s_m" => Some(a.c_s_n_s_m),
        "travel_m" => a.travel_m,
        _ => None,
    }
}

#[test]
fn every_machine_file_loads_the_values_it_holds() {
    let dir = root().join("validation/machines");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let m = Machine::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let (top, assumed, suspension) = key_values(&std::fs::read_to_string(&path).unwrap());
        let file = path.display();
        for (key, text) in &top {
            if key == "name" {
                assert_eq!(&m.name, text, "{file}: name");
                continue;
            }
            let rule = NUMERIC_KEYS
                .iter()
                .find(|k| k.name == key)
                .unwrap_or_else(|| panic!("{file}: `{key}` is no machine key"));
            let written: f64 = text.parse().unwrap_or_else(|e| panic!("{file}: {key} = {text}: {e}"));
            let loaded = (rule.get)(&m);
            assert!(
                (loaded - written).abs() <= READ_BACK_REL_TOL * written.abs(),
                "{file}: {key} = {written} in the file, {loaded} loaded"
            );
        }
        // Every numeric key is in the file (none falls back to a default).
        for k in NUMERIC_KEYS {
            assert!(top.iter().any(|(key, _)| key == k.name), "{file}: no `{}`", k.name);
        }
        // Every value of the suspension tables is loaded as written (the loader keeps the numbers).
        assert_eq!(m.suspension.is_some(), !suspension.is_empty(), "{file}: [suspension]");
        for (key, text) in &suspension {
            let written: f64 = text.parse().unwrap_or_else(|e| panic!("{file}: {key} = {text}: {e}"));
            assert_eq!(suspension_value(&m, key), Some(written), "{file}: {key}");
        }
        // The loader lists `[assumed]` in key order (TOML tables are sorted); so does the comparison.
        let (mut loaded, mut written) = (m.assumed.clone(), assumed);
        loaded.sort();
        written.sort();
        assert_eq!(loaded, written, "{file}: [assumed]");
        assert_eq!(m.source.as_deref(), Some(path.as_path()), "{file}: source");
        n += 1;
    }
    assert!(n >= 2, "the paper's machine and its soft-tire variant, found {n}");
}

#[test]
fn the_axle_suspension_machine_loads_and_wheel_states_are_refused_without_it() {
    let path = root().join("validation/machines/mmt45-axle-suspension.toml");
    let m = Machine::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let s = m.suspension.expect("the file has a [suspension] table");
    // The body and tires are the paper's (section 3); only the suspension is added.
    let paper = Machine::paper_mmt45();
    for k in NUMERIC_KEYS {
        assert_eq!((k.get)(&m), (k.get)(&paper), "{}", k.name);
    }
    for axle in [s.front, s.rear] {
        assert_eq!(axle.m_u_kg, 250.0);
        assert_eq!(axle.k_s_n_m, 9.2e4);
        assert_eq!(axle.c_s_n_s_m, 5.8e3);
        assert_eq!(axle.travel_m, Some(0.15));
    }
    for key in ridecheck_machine::SUSPENSION_KEY_PATHS {
        assert!(m.is_assumed(key), "`{key}` must be marked in [assumed] with its source");
    }
    m.check().unwrap();

    // Wheel initial states belong to a machine with a suspension: on the paper's machine they are
    // exit 2, naming the scenario file and the key.
    let dir = crate::util::temp_dir("wheel-initial");
    let path = crate::util::scenario_copy(&dir, "free-damped", "wheels-on-paper", None, &|t| {
        t.replace(
            "qd = [0.1, 0.1, 0.1]",
            "qd = [0.1, 0.1, 0.1]\nwheel_qd_m_s = [0.1, 0.0, 0.0, 0.0]",
        )
    });
    let o = crate::cli::validate(&[path.to_str().unwrap(), "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", crate::cli::text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("wheels-on-paper.toml"), "the file is not named: {err}");
    assert!(err.contains("`initial.wheel_qd_m_s`"), "the key is not named: {err}");
    assert!(err.contains("has no [suspension]"), "the reason is not given: {err}");
}
