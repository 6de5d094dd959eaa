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
    let paper = Machine::paper_mmt45();
    assert_eq!(m.name, paper.name);
    assert_eq!(m.mass_kg, paper.mass_kg);
    assert_eq!(m.j1_pitch_kg_m2, paper.j1_pitch_kg_m2);
    assert_eq!(m.j2_roll_kg_m2, paper.j2_roll_kg_m2);
    assert_eq!(m.k_n_m, paper.k_n_m);
    assert_eq!(m.c_n_s_m, paper.c_n_s_m);
    assert_eq!(m.l1_m, paper.l1_m);
    assert_eq!(m.l2_m, paper.l2_m);
    assert_eq!(m.half_track_m, paper.half_track_m);
    assert!((m.speed_m_s - paper.speed_m_s).abs() < 1e-12);
    assert_eq!(m.g_m_s2, paper.g_m_s2);
    assert!(
        m.is_assumed("half_track_m"),
        "the half track must be marked as an assumption"
    );
}

/// `key = value` pairs of one table, in file order.
type Pairs = Vec<(String, String)>;

/// The `key = value` lines of a machine file's top table and of its `[assumed]` table, read from the
/// text without the loader: values without their comments, strings without their quotes.
fn key_values(text: &str) -> (Pairs, Pairs) {
    let (mut top, mut assumed) = (Vec::new(), Vec::new());
    let mut in_assumed = false;
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if line.starts_with('[') {
            assert_eq!(line, "[assumed]", "the only table of a machine file");
            in_assumed = true;
            continue;
        }
        let (key, value) = line.split_once('=').expect("a `key = value` line");
        let value = value.trim();
        let value = match value.strip_prefix('"') {
            Some(quoted) => quoted.split_once('"').expect("a closed string").0,
            None => value.split('#').next().unwrap().trim(),
        };
        let pair = (key.trim().to_string(), value.to_string());
        if in_assumed {
            assumed.push(pair);
        } else {
            top.push(pair);
        }
    }
    (top, assumed)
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
        let (top, assumed) = key_values(&std::fs::read_to_string(&path).unwrap());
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
        assert_eq!(m.assumed, assumed, "{file}: [assumed]");
        assert_eq!(m.source.as_deref(), Some(path.as_path()), "{file}: source");
        n += 1;
    }
    assert!(n >= 2, "the paper's machine and its soft-tire variant, found {n}");
}
