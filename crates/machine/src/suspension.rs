//! An axle suspension between the body and each wheel ([`Suspension`]): the data of the full-vehicle
//! 7-DOF model (body heave, pitch and roll, and the four wheel displacements) of the
//! active-suspension literature. The paper's machine has none: its body sits on its tires
//! (eq. 2-8), and a machine without a suspension is exactly that 3-DOF machine.
//!
//! In a machine file it is the optional `[suspension]` table with the sub-tables
//! `[suspension.front]` and `[suspension.rear]`, each with the keys of [`SUSPENSION_KEYS`]
//! (`travel_m` optional). The 7-DOF equations are derived in `docs/seven-dof.md`.

use crate::key_error::KeyError;
use crate::machine::{Machine, Wheel};
use crate::toml_table::{self, LoadError, TomlTable};

/// The keys of each axle's table (`[suspension.front]`, `[suspension.rear]`), in file order;
/// `travel_m` is optional.
pub const SUSPENSION_KEYS: [&str; 4] = ["m_u_kg", "k_s_n_m", "c_s_n_s_m", "travel_m"];

/// The axles' tables of `[suspension]`, in file order.
pub const SUSPENSION_AXLES: [&str; 2] = ["front", "rear"];

/// The full names of the suspension keys as errors, checks and `[assumed]` give them
/// (`suspension.front.k_s_n_m`), axle by axle in the order of [`SUSPENSION_AXLES`] and
/// [`SUSPENSION_KEYS`].
pub const SUSPENSION_KEY_PATHS: [&str; 8] = [
    "suspension.front.m_u_kg",
    "suspension.front.k_s_n_m",
    "suspension.front.c_s_n_s_m",
    "suspension.front.travel_m",
    "suspension.rear.m_u_kg",
    "suspension.rear.k_s_n_m",
    "suspension.rear.c_s_n_s_m",
    "suspension.rear.travel_m",
];

/// The suspension of one axle, the same at both of its wheels (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleSuspension {
    /// Unsprung mass of each wheel of the axle (wheel, tire, hub, the axle's share), kg.
    pub m_u_kg: f64,
    /// Suspension stiffness per wheel, between the body corner and the wheel, N/m.
    pub k_s_n_m: f64,
    /// Suspension damping per wheel, N s/m.
    pub c_s_n_s_m: f64,
    /// Travel from the static position to the bump stop, m, if the suspension has a stop.
    pub travel_m: Option<f64>,
}

/// The axle of `validation/machines/mmt45-axle-suspension.toml` (its `[assumed]` gives the sources):
/// an ordinary suspension for the paper's 4 t body, the reference against which a refusal of an
/// out-of-range machine finds the suspension value at fault (as the paper's MMT 45 is for the body's
/// keys, [`Machine::paper_mmt45`]).
pub const REFERENCE_AXLE: AxleSuspension = AxleSuspension {
    m_u_kg: 250.0,
    k_s_n_m: 9.2e4,
    c_s_n_s_m: 5.8e3,
    travel_m: Some(0.15),
};

/// The numeric values of an axle that the matrices of the 7-DOF model are built from, with the key
/// of [`SUSPENSION_KEYS`] that holds each: (key, read, write).
#[allow(clippy::type_complexity)]
pub const AXLE_MATRIX_VALUES: [(&str, fn(&AxleSuspension) -> f64, fn(&mut AxleSuspension, f64)); 3] = [
    ("m_u_kg", |a| a.m_u_kg, |a, v| a.m_u_kg = v),
    ("k_s_n_m", |a| a.k_s_n_m, |a, v| a.k_s_n_m = v),
    ("c_s_n_s_m", |a| a.c_s_n_s_m, |a, v| a.c_s_n_s_m = v),
];

/// The suspensions of the front and the rear axle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Suspension {
    /// The front axle (wheels fd, fs).
    pub front: AxleSuspension,
    /// The rear axle (wheels sd, ss).
    pub rear: AxleSuspension,
}

impl AxleSuspension {
    /// Static deflection of the suspension spring under the static load `load_n` of its corner, m:
    /// load / k_s (Hooke's law; the spring carries the body's share, [`Machine::static_load_n`]).
    pub fn static_sag_m(&self, load_n: f64) -> f64 {
        load_n / self.k_s_n_m
    }

    /// Checks the axle's values: m_u and k_s finite and > 0, c_s finite and >= 0, and a travel, if
    /// any, finite and at least the static sag under `load_n` (the larger static load of the
    /// axle's wheels). `keys` are the full names of [`SUSPENSION_KEYS`] for this axle.
    fn check(&self, load_n: f64, keys: &[&'static str]) -> Result<(), KeyError> {
        let show = toml_table::show;
        for (key, value, zero_allowed) in [
            (keys[0], self.m_u_kg, false),
            (keys[1], self.k_s_n_m, false),
            (keys[2], self.c_s_n_s_m, true),
        ] {
            if !value.is_finite() {
                return Err(KeyError::new(key, format!("must be finite, found {value}")));
            }
            if zero_allowed && value < 0.0 {
                return Err(KeyError::new(key, format!("must be >= 0, found {}", show(value))));
            }
            if !zero_allowed && value <= 0.0 {
                return Err(KeyError::new(key, format!("must be > 0, found {}", show(value))));
            }
        }
        if let Some(travel) = self.travel_m {
            if !travel.is_finite() {
                return Err(KeyError::new(keys[3], format!("must be finite, found {travel}")));
            }
            let sag = self.static_sag_m(load_n);
            if travel < sag {
                return Err(KeyError::new(
                    keys[3],
                    format!(
                        "the bump-stop clearance {} m is below the static sag of the suspension, load / k_s = {} N / {} N/m = {} m: \
                         the stop would be reached under less than twice the static load",
                        show(travel),
                        show(load_n),
                        show(self.k_s_n_m),
                        show(sag)
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl Suspension {
    /// The axle named `axle` (`front` or `rear`, [`SUSPENSION_AXLES`]).
    pub fn axle_mut(&mut self, axle: &str) -> Option<&mut AxleSuspension> {
        match axle {
            "front" => Some(&mut self.front),
            "rear" => Some(&mut self.rear),
            _ => None,
        }
    }

    /// The suspension of the axle of `wheel`.
    pub fn of(&self, wheel: Wheel) -> &AxleSuspension {
        if wheel.is_front() { &self.front } else { &self.rear }
    }

    /// Static sag of the suspension of `wheel` on `machine`, m: its static load
    /// ([`Machine::static_load_n`], the body's weight by the lever rule) over k_s.
    pub fn static_sag_m(&self, machine: &Machine, wheel: Wheel) -> f64 {
        self.of(wheel).static_sag_m(machine.static_load_n(wheel))
    }

    /// Checks the suspension on `machine` (the rules of [`AxleSuspension`]'s fields: m_u, k_s > 0,
    /// c_s >= 0, all finite; a travel at least the static sag of its wheels). Returns the offending
    /// key (`suspension.front.travel_m`, ...) and the reason.
    pub fn check(&self, machine: &Machine) -> Result<(), KeyError> {
        let front_load = machine
            .static_load_n(Wheel::FrontRight)
            .max(machine.static_load_n(Wheel::FrontLeft));
        let rear_load = machine
            .static_load_n(Wheel::RearRight)
            .max(machine.static_load_n(Wheel::RearLeft));
        self.front.check(front_load, &SUSPENSION_KEY_PATHS[0..4])?;
        self.rear.check(rear_load, &SUSPENSION_KEY_PATHS[4..8])
    }

    /// Reads the `[suspension]` table (both axles required, no other key; in each, every key of
    /// [`SUSPENSION_KEYS`] but `travel_m` required) and checks it against `machine`
    /// ([`Suspension::check`]); the error names the file, the key and the reason.
    pub(crate) fn from_table(t: &mut TomlTable, machine: &Machine) -> Result<Suspension, LoadError> {
        t.declare(&SUSPENSION_AXLES);
        let mut axles = Vec::with_capacity(2);
        for axle in SUSPENSION_AXLES {
            let mut a = t.table(axle)?;
            a.declare(&SUSPENSION_KEYS);
            let values = AxleSuspension {
                m_u_kg: a.positive("m_u_kg")?,
                k_s_n_m: a.positive("k_s_n_m")?,
                c_s_n_s_m: a.non_negative("c_s_n_s_m")?,
                travel_m: a.opt_f64("travel_m")?,
            };
            a.finish()?;
            axles.push(values);
        }
        let suspension = Suspension {
            front: axles[0],
            rear: axles[1],
        };
        suspension.check(machine).map_err(|KeyError { key, reason }| {
            let key = key.strip_prefix("suspension.").unwrap_or(key);
            t.error(key, reason)
        })?;
        Ok(suspension)
    }
}

/// Whether `key` names a suspension key with its tables, as `[assumed]` marks it:
/// `suspension.front.k_s_n_m`, ...
pub fn is_suspension_key(key: &str) -> bool {
    SUSPENSION_KEY_PATHS.contains(&key)
}

/// The wheel pattern of a wheel-hop mode: the signs of the four wheel displacements in wheel order
/// (fd, fs, sd, ss) that its wheel part is nearest to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum HopPattern {
    /// (+, +, +, +): all four wheels in phase (couples with body heave).
    Bounce,
    /// (+, +, -, -): front against rear (couples with pitch).
    Pitch,
    /// (+, -, +, -): right against left (couples with roll).
    Roll,
    /// (+, -, -, +): diagonals against each other (axle warp; moves no body coordinate when the
    /// axles are alike and l1 = l2).
    Warp,
}

impl HopPattern {
    /// The four patterns, in this order.
    pub const ALL: [HopPattern; 4] = [
        HopPattern::Bounce,
        HopPattern::Pitch,
        HopPattern::Roll,
        HopPattern::Warp,
    ];

    /// The signs per wheel (wheel order).
    pub fn signs(self) -> [f64; 4] {
        match self {
            HopPattern::Bounce => [1.0, 1.0, 1.0, 1.0],
            HopPattern::Pitch => [1.0, 1.0, -1.0, -1.0],
            HopPattern::Roll => [1.0, -1.0, 1.0, -1.0],
            HopPattern::Warp => [1.0, -1.0, -1.0, 1.0],
        }
    }

    /// Name for reports: `bounce`, `pitch`, `roll`, `warp`.
    pub fn name(self) -> &'static str {
        match self {
            HopPattern::Bounce => "bounce",
            HopPattern::Pitch => "pitch",
            HopPattern::Roll => "roll",
            HopPattern::Warp => "warp",
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;

    /// The paper's machine (m = 4000 kg, l1 = l2 = 2 m, g = 9.81: a static load of 9810 N per
    /// corner) with `extra` appended.
    fn load(extra: &str) -> Result<Machine, LoadError> {
        let text = format!(
            "mass_kg = 4000\nj1_pitch_kg_m2 = 1000.0\nj2_roll_kg_m2 = 1000.0\nk_n_m = 2.5e6\nc_n_s_m = 800.0\n\
             l1_m = 2.0\nl2_m = 2.0\nhalf_track_m = 1.0\nspeed_km_h = 20.0\ng_m_s2 = 9.81\n{extra}"
        );
        Machine::from_toml_str(Path::new("m.toml"), &text)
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
}
