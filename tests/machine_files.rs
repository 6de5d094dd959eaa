//! The machine files under `validation/machines/` load, and the paper's file holds the paper's values.

use std::path::Path;

use ridecheck_machine::Machine;

fn repo(path: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

#[test]
fn mmt45_file_is_the_papers_machine() {
    let m = Machine::load(&repo("validation/machines/mmt45.toml")).unwrap();
    let paper = Machine::paper_mmt45();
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

#[test]
fn every_machine_file_loads() {
    let dir = repo("validation/machines");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let m = Machine::load(&path).unwrap_or_else(|e| panic!("{e}"));
            assert!(m.check().is_ok(), "{}", path.display());
            n += 1;
        }
    }
    assert!(n >= 1);
}
