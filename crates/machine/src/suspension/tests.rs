use super::*;
use crate::machine::Machine;
use crate::toml_table::LoadError;

/// The paper's machine (m = 4000 kg, l1 = l2 = 2 m, g = 9.81: a static load of 9810 N per
/// corner) with `extra` appended.
fn load(extra: &str) -> Result<Machine, LoadError> {
    crate::machine::load_paper_file_with(extra)
}

/// A `[suspension]` table: front with a travel of 0.1 m, rear without a stop. The sag is
/// 9810 / 2e5 = 0.049 m at the front.
const GOOD: &str = "[suspension.front]\nm_u_kg = 250\nk_s_n_m = 2.0e5\nc_s_n_s_m = 8000\ntravel_m = 0.1\n\
                    [suspension.rear]\nm_u_kg = 260.0\nk_s_n_m = 3.0e5\nc_s_n_s_m = 0\n";

#[test]
fn no_suspension_table_is_the_three_dof_machine() {
    assert_eq!(load("").unwrap().suspension, None);
    assert_eq!(Machine::paper_mmt45().suspension, None);
}

#[test]
fn a_suspension_table_loads_and_may_be_marked_assumed() {
    let m = load(&format!(
        "{GOOD}[assumed]\nsuspension.front.k_s_n_m = \"for 1.5 Hz\"\n\"suspension.rear.m_u_kg\" = \"quoted\"\n\
         half_track_m = \"guess\"\n"
    ))
    .unwrap();
    let s = m.suspension.unwrap();
    assert_eq!(
        s,
        Suspension {
            front: AxleSuspension {
                m_u_kg: 250.0,
                k_s_n_m: 2.0e5,
                c_s_n_s_m: 8000.0,
                travel_m: Some(0.1),
            },
            rear: AxleSuspension {
                m_u_kg: 260.0,
                k_s_n_m: 3.0e5,
                c_s_n_s_m: 0.0,
                travel_m: None,
            },
        }
    );
    assert_eq!(s.of(Wheel::FrontLeft), &s.front);
    assert_eq!(s.of(Wheel::RearRight), &s.rear);
    assert_eq!(s.static_sag_m(&m, Wheel::FrontRight), 9810.0 / 2.0e5);
    assert!(m.is_assumed("suspension.front.k_s_n_m") && m.is_assumed("suspension.rear.m_u_kg"));
    assert!(m.is_assumed("half_track_m") && !m.is_assumed("suspension.front.m_u_kg"));
    m.check().unwrap();
    // A travel equal to the sag is the limit, and allowed.
    load(&GOOD.replace("travel_m = 0.1", "travel_m = 0.04905")).unwrap();
}

#[test]
fn bad_suspensions_are_refused_with_file_key_and_reason() {
    let front_only = GOOD.split("[suspension.rear]").next().unwrap().to_string();
    for (extra, key, reason) in [
        (front_only, "suspension.rear", "missing (a table is required)"),
        (
            GOOD.replace("[suspension.front]", "[suspension.frnt]"),
            "suspension.front",
            "missing",
        ),
        (
            GOOD.replace("m_u_kg = 250", "m_u_kg = 0"),
            "suspension.front.m_u_kg",
            "must be > 0",
        ),
        (
            GOOD.replace("m_u_kg = 260.0", "m_u_kg = -1"),
            "suspension.rear.m_u_kg",
            "must be > 0",
        ),
        (
            GOOD.replace("m_u_kg = 250", "m_u_kg = nan"),
            "suspension.front.m_u_kg",
            "finite",
        ),
        (
            GOOD.replace("k_s_n_m = 2.0e5", "k_s_n_m = 0.0"),
            "suspension.front.k_s_n_m",
            "must be > 0",
        ),
        (
            GOOD.replace("k_s_n_m = 3.0e5", "k_s_n_m = inf"),
            "suspension.rear.k_s_n_m",
            "finite",
        ),
        (
            GOOD.replace("c_s_n_s_m = 8000", "c_s_n_s_m = -1"),
            "suspension.front.c_s_n_s_m",
            "must be >= 0",
        ),
        (
            GOOD.replace("c_s_n_s_m = 0\n", "c_s_n_s_m = 0\nspring = 1\n"),
            "suspension.rear.spring",
            "unknown key",
        ),
        (
            format!("{GOOD}[suspension.middle]\nm_u_kg = 1\n"),
            "suspension.middle",
            "unknown key",
        ),
        (
            GOOD.replace("travel_m = 0.1", "travel_m = 0.04"),
            "suspension.front.travel_m",
            "below the static sag of the suspension",
        ),
        (
            GOOD.replace("travel_m = 0.1", "travel_m = \"far\""),
            "suspension.front.travel_m",
            "expected a number",
        ),
        (
            GOOD.replace("c_s_n_s_m = 0\n", "c_s_n_s_m = 0\ntravel_m = -0.1\n"),
            "suspension.rear.travel_m",
            "below the static sag",
        ),
        ("suspension = 1\n".to_string(), "suspension", "expected a table"),
        (
            format!("{GOOD}[assumed]\nsuspension.front.k_n_m = \"x\"\n"),
            "assumed.suspension.front.k_n_m",
            "not a suspension key",
        ),
        (
            format!("{GOOD}[assumed]\nsuspension.middle.k_s_n_m = \"x\"\n"),
            "assumed.suspension.middle",
            "not a suspension axle",
        ),
        (
            format!("{GOOD}[assumed]\n\"suspension.front.k_sn_m\" = \"x\"\n"),
            "assumed.suspension.front.k_sn_m",
            "did you mean `suspension.front.k_s_n_m`?",
        ),
        (
            format!("{GOOD}[assumed]\nsuspension.rear.m_u_kg = 1\n"),
            "assumed.suspension.rear.m_u_kg",
            "expected a string",
        ),
    ] {
        let err = load(&extra).unwrap_err();
        assert_eq!(err.key(), Some(key), "{extra}: {err}");
        let text = err.to_string();
        assert!(text.starts_with(&format!("m.toml: key `{key}`: ")), "{text}");
        assert!(text.contains(reason), "{extra}: {text}");
    }
}

#[test]
fn machine_check_checks_the_suspension() {
    let good = load(GOOD).unwrap();
    good.check().unwrap();
    let with = |edit: fn(&mut Suspension)| {
        let mut m = good.clone();
        let mut s = m.suspension.unwrap();
        edit(&mut s);
        m.suspension = Some(s);
        m.check().unwrap_err().key
    };
    assert_eq!(with(|s| s.front.m_u_kg = 0.0), "suspension.front.m_u_kg");
    assert_eq!(with(|s| s.rear.k_s_n_m = f64::NAN), "suspension.rear.k_s_n_m");
    assert_eq!(with(|s| s.rear.c_s_n_s_m = -1.0), "suspension.rear.c_s_n_s_m");
    assert_eq!(with(|s| s.front.travel_m = Some(0.01)), "suspension.front.travel_m");
    assert_eq!(
        with(|s| s.rear.travel_m = Some(f64::INFINITY)),
        "suspension.rear.travel_m"
    );
    // A heavier body sags the springs further: the front's 0.1 m travel no longer covers it.
    let mut heavy = good.clone();
    let reason = heavy.set_key("mass_kg", 9000.0).unwrap_err().to_string();
    assert!(reason.contains("suspension.front.travel_m"), "{reason}");
    assert_eq!(heavy, good, "a refused key leaves the machine as it was");
    heavy.set_key("mass_kg", 8000.0).unwrap();
    assert_eq!(heavy.mass_kg, 8000.0);
    heavy.mass_kg = 9000.0;
    assert_eq!(heavy.check().unwrap_err().key, "suspension.front.travel_m");
}
