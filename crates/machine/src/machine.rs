//! The machine of the paper (section 3) and the fixed order and signs of wheels and coordinates.

use std::path::{Path, PathBuf};

use crate::key_error::KeyError;
use crate::keys::{KeyRule, MachineKey, NUMERIC_KEYS, is_machine_key};
use crate::seat::{SEAT_KEYS, Seat};
use crate::suspension::{SUSPENSION_AXLES, SUSPENSION_KEY_PATHS, SUSPENSION_KEYS, Suspension, is_suspension_key};
use crate::toml_table::{self, LoadError, TomlTable};

/// The generalized coordinates q = (z, th1, th2), in this order everywhere (eq. 7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Coord {
    /// z: vertical translation of the centre of mass, m, up positive.
    Heave = 0,
    /// th1: rotation about the lateral y axis, rad, nose up positive (inertia J1).
    Pitch = 1,
    /// th2: rotation about the longitudinal x axis, rad, right side up positive (inertia J2).
    Roll = 2,
}

impl Coord {
    /// All coordinates in the order of q.
    pub const ALL: [Coord; 3] = [Coord::Heave, Coord::Pitch, Coord::Roll];

    /// Index in q.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Name used in reports and file keys: `heave`, `pitch`, `roll`.
    pub fn name(self) -> &'static str {
        match self {
            Coord::Heave => "heave",
            Coord::Pitch => "pitch",
            Coord::Roll => "roll",
        }
    }

    /// The paper's symbol: `z`, `th1`, `th2`.
    pub fn symbol(self) -> &'static str {
        match self {
            Coord::Heave => "z",
            Coord::Pitch => "th1",
            Coord::Roll => "th2",
        }
    }

    /// SI unit of the coordinate: `m` or `rad`.
    pub fn unit(self) -> &'static str {
        match self {
            Coord::Heave => "m",
            Coord::Pitch | Coord::Roll => "rad",
        }
    }
}

/// The four wheels, in the order of eq. (2): front-right (fd), front-left (fs), rear-right (sd),
/// rear-left (ss). Arrays of per-wheel values use this order everywhere.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Wheel {
    /// Front right (paper: fd).
    FrontRight = 0,
    /// Front left (paper: fs).
    FrontLeft = 1,
    /// Rear right (paper: sd).
    RearRight = 2,
    /// Rear left (paper: ss).
    RearLeft = 3,
}

impl Wheel {
    /// All wheels in the order of eq. (2).
    pub const ALL: [Wheel; 4] = [Wheel::FrontRight, Wheel::FrontLeft, Wheel::RearRight, Wheel::RearLeft];

    /// Index in per-wheel arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Name used in reports and entity paths: `front_right`, ...
    pub fn name(self) -> &'static str {
        match self {
            Wheel::FrontRight => "front_right",
            Wheel::FrontLeft => "front_left",
            Wheel::RearRight => "rear_right",
            Wheel::RearLeft => "rear_left",
        }
    }

    /// The paper's subscript: `fd`, `fs`, `sd`, `ss`.
    pub fn paper_label(self) -> &'static str {
        match self {
            Wheel::FrontRight => "fd",
            Wheel::FrontLeft => "fs",
            Wheel::RearRight => "sd",
            Wheel::RearLeft => "ss",
        }
    }

    /// Whether the wheel is on the front axle.
    pub fn is_front(self) -> bool {
        matches!(self, Wheel::FrontRight | Wheel::FrontLeft)
    }

    /// Whether the wheel is on the right side.
    pub fn is_right(self) -> bool {
        matches!(self, Wheel::FrontRight | Wheel::RearRight)
    }
}

/// The rigid machine on four identical linear tires (section 2 and 3 of the paper), and optionally
/// an axle suspension between the body and each wheel ([`Suspension`], the 7-DOF machine).
#[derive(Debug, Clone, PartialEq)]
pub struct Machine {
    /// A name for reports.
    pub name: String,
    /// m, kg.
    pub mass_kg: f64,
    /// J1: moment of inertia about the lateral y axis (pitch th1), kg m^2.
    pub j1_pitch_kg_m2: f64,
    /// J2: moment of inertia about the longitudinal x axis (roll th2), kg m^2.
    pub j2_roll_kg_m2: f64,
    /// k: vertical stiffness of each tire, N/m.
    pub k_n_m: f64,
    /// c: vertical damping of each tire, N s/m.
    pub c_n_s_m: f64,
    /// l1: distance from the centre of mass forward to the front axle, m.
    pub l1_m: f64,
    /// l2: distance from the centre of mass back to the rear axle, m.
    pub l2_m: f64,
    /// l: half track (centre of mass to each wheel, laterally), m. The paper uses it in eq. (2) but
    /// never gives its value.
    pub half_track_m: f64,
    /// v: travel speed, m/s (the file gives km/h).
    pub speed_m_s: f64,
    /// g, m/s^2.
    pub g_m_s2: f64,
    /// The operator's seat point relative to the centre of mass (the `[seat]` table); the centre of
    /// mass itself when the file has none (see [`Seat`] for why).
    pub seat: Seat,
    /// Whether `seat` came from the file's `[seat]` table (false: the default, the centre of mass).
    pub seat_from_file: bool,
    /// The axle suspension between the body and each wheel (the `[suspension]` table): the 7-DOF
    /// machine, whose body of mass m sits on four suspensions, each on a wheel of mass m_u on its
    /// tire (k, c). None: the paper's 3-DOF machine, the body directly on its tires (eq. 2-8).
    pub suspension: Option<Suspension>,
    /// Values that are assumptions rather than data of the paper: (key, reason).
    pub assumed: Vec<(String, String)>,
    /// The file it was loaded from, if any.
    pub source: Option<PathBuf>,
}

/// The paper's machine file, `validation/machines/mmt45.toml`, as text: what
/// [`Machine::paper_mmt45`] is built from.
pub const PAPER_MMT45_TOML: &str = include_str!("../../../validation/machines/mmt45.toml");

/// Why [`Machine::set_key`] refused a value (the messages name no file: its caller's does).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SetKeyError {
    /// No numeric machine key of that name.
    #[error("not a numeric machine key{suggestion} (known: {known})")]
    Unknown {
        /// ` (did you mean `k_n_m`?)`, or nothing.
        suggestion: String,
        /// Every numeric key, comma separated.
        known: String,
    },
    /// The value breaks the key's rule.
    #[error("{}", .0.reason)]
    Rule(KeyError),
    /// The value makes the suspension impossible (a sag beyond its travel).
    #[error("makes `{}` impossible: {}", .0.key, .0.reason)]
    Suspension(KeyError),
}

impl Machine {
    /// The MMT 45 wheel loader of section 3 with the assumed half track of 1.0 m: built from
    /// `validation/machines/mmt45.toml` (compiled in, [`PAPER_MMT45_TOML`]), so that the code's
    /// machine and the file are one; no source file (`source` is `None`).
    pub fn paper_mmt45() -> Machine {
        let mut m = Machine::from_toml_str(Path::new("validation/machines/mmt45.toml"), PAPER_MMT45_TOML)
            .expect("validation/machines/mmt45.toml is a valid machine file");
        m.source = None;
        m
    }

    /// Loads a machine file. Every key is required except `name`, the `[seat]` table (`x_m`, `y_m`,
    /// `z_m`, all three; [`Seat::check`]), the `[suspension]` table (`[suspension.front]` and
    /// `[suspension.rear]`, both, each with `m_u_kg`, `k_s_n_m`, `c_s_n_s_m` and an optional
    /// `travel_m`; [`Suspension::check`]) and the `[assumed]` table (key = reason; the seat's keys as
    /// `seat.x_m`, the suspension's as `suspension.front.k_s_n_m`); unknown keys and impossible
    /// values are rejected with the file, key and reason.
    pub fn load(path: &Path) -> Result<Machine, LoadError> {
        let mut t = toml_table::read_file(path)?;
        let machine = Self::from_table(&mut t)?;
        t.finish()?;
        Ok(machine)
    }

    /// Parses machine text as if it came from `path` (for tests and embedded defaults).
    pub fn from_toml_str(path: &Path, text: &str) -> Result<Machine, LoadError> {
        let mut t = toml_table::parse(path, text)?;
        let machine = Self::from_table(&mut t)?;
        t.finish()?;
        Ok(machine)
    }

    fn from_table(t: &mut TomlTable) -> Result<Machine, LoadError> {
        let mut keys: Vec<&str> = NUMERIC_KEYS.iter().map(|k| k.name).collect();
        keys.extend(["name", "seat", "suspension", "assumed"]);
        t.declare(&keys);
        let name = t.opt_string("name")?.unwrap_or_else(|| {
            t.file()
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        });
        // Every numeric field is set from the file below, through its key.
        let mut machine = Machine {
            name,
            mass_kg: 0.0,
            j1_pitch_kg_m2: 0.0,
            j2_roll_kg_m2: 0.0,
            k_n_m: 0.0,
            c_n_s_m: 0.0,
            l1_m: 0.0,
            l2_m: 0.0,
            half_track_m: 0.0,
            speed_m_s: 0.0,
            g_m_s2: 0.0,
            seat: Seat::CENTRE_OF_MASS,
            seat_from_file: false,
            suspension: None,
            assumed: Vec::new(),
            source: Some(t.file().to_path_buf()),
        };
        for key in &NUMERIC_KEYS {
            let value = match key.rule {
                KeyRule::Positive => t.positive(key.name)?,
                KeyRule::NonNegative => t.non_negative(key.name)?,
            };
            (key.set)(&mut machine, value);
        }
        if let Some(mut s) = t.opt_table("seat")? {
            machine.seat = Seat::from_table(&mut s, &machine)?;
            machine.seat_from_file = true;
            s.finish()?;
        }
        if let Some(mut s) = t.opt_table("suspension")? {
            machine.suspension = Some(Suspension::from_table(&mut s, &machine)?);
            s.finish()?;
        }
        let mut assumed = Vec::new();
        if let Some(mut a) = t.opt_table("assumed")? {
            for key in a.keys() {
                // `seat.x_m = "..."` is a dotted key, which TOML reads as a `seat` table in `[assumed]`.
                if key == "seat" {
                    let mut seat = a.table("seat")?;
                    for sub in seat.keys() {
                        let reason = seat.string(&sub)?;
                        if !SEAT_KEYS.contains(&sub.as_str()) {
                            return Err(seat.error(
                                &sub,
                                format!(
                                    "not a seat key, so it cannot be marked as assumed{} (seat keys: {})",
                                    toml_table::suggestion(toml_table::did_you_mean(&sub, SEAT_KEYS)),
                                    SEAT_KEYS.join(", ")
                                ),
                            ));
                        }
                        assumed.push((format!("seat.{sub}"), reason));
                    }
                    seat.finish()?;
                    continue;
                }
                // `suspension.front.k_s_n_m = "..."`: a `suspension` table of axle tables.
                if key == "suspension" {
                    assumed.extend(assumed_suspension_keys(&mut a.table("suspension")?)?);
                    continue;
                }
                let reason = a.string(&key)?;
                if !is_machine_key(&key) && !is_seat_key(&key) && !is_suspension_key(&key) {
                    let seat_keys = SEAT_KEYS.map(|k| format!("seat.{k}"));
                    let known = std::iter::once("name")
                        .chain(NUMERIC_KEYS.iter().map(|k| k.name))
                        .chain(seat_keys.iter().map(String::as_str))
                        .chain(SUSPENSION_KEY_PATHS);
                    return Err(a.error(
                        &key,
                        format!(
                            "not a machine key, so it cannot be marked as assumed{}",
                            toml_table::suggestion(toml_table::did_you_mean(&key, known))
                        ),
                    ));
                }
                assumed.push((key, reason));
            }
            a.finish()?;
        }
        Ok(Machine { assumed, ..machine })
    }

    /// Checks the values a machine built in code must satisfy (the rules of [`NUMERIC_KEYS`], the
    /// seat's and the suspension's, the same as [`Machine::load`]); returns the offending key and the
    /// reason.
    pub fn check(&self) -> Result<(), KeyError> {
        for key in &NUMERIC_KEYS {
            key.check((key.get)(self))?;
        }
        self.seat.check(self)?;
        match &self.suspension {
            Some(s) => s.check(self),
            None => Ok(()),
        }
    }

    /// Sets the numeric key `name` to `value` (in the file's unit: `speed_km_h` in km/h) and checks
    /// it by its rule; an unknown key or an impossible value gives the reason.
    pub fn set_key(&mut self, name: &str, value: f64) -> Result<(), SetKeyError> {
        let key = MachineKey::find(name).ok_or_else(|| SetKeyError::Unknown {
            suggestion: toml_table::suggestion(toml_table::did_you_mean(name, NUMERIC_KEYS.iter().map(|k| k.name))),
            known: NUMERIC_KEYS.map(|k| k.name).join(", "),
        })?;
        key.check(value).map_err(SetKeyError::Rule)?;
        let mut changed = self.clone();
        (key.set)(&mut changed, value);
        // A new mass, axle distance or gravity moves the static loads, so the suspension's sag.
        if let Some(s) = &changed.suspension {
            s.check(&changed).map_err(SetKeyError::Suspension)?;
        }
        *self = changed;
        Ok(())
    }

    /// Wheel base l1 + l2, m.
    pub fn wheelbase_m(&self) -> f64 {
        self.l1_m + self.l2_m
    }

    /// Longitudinal position of the wheel relative to the centre of mass, m: +l1 front, -l2 rear.
    pub fn wheel_x_m(&self, w: Wheel) -> f64 {
        if w.is_front() { self.l1_m } else { -self.l2_m }
    }

    /// Lateral position of the wheel relative to the centre of mass, m (y to the left): -l right,
    /// +l left.
    pub fn wheel_y_m(&self, w: Wheel) -> f64 {
        if w.is_right() {
            -self.half_track_m
        } else {
            self.half_track_m
        }
    }

    /// The row of eq. (2) for wheel `w`: d(delta_w)/dq, so that the corner above the wheel rises by
    /// `row . q` = z + x_w th1 + s_w l th2 (x_w = +l1 front, -l2 rear; s_w = +1 right, -1 left).
    /// Eq. (2) as printed writes l1 for the rear; eq. (6) uses l2, as here.
    pub fn corner_row(&self, w: Wheel) -> [f64; 3] {
        let side = if w.is_right() { 1.0 } else { -1.0 };
        [1.0, self.wheel_x_m(w), side * self.half_track_m]
    }

    /// Static load of each tire, N: the weight m g split between the axles by the lever rule
    /// (front axle m g l2 / (l1 + l2), rear axle m g l1 / (l1 + l2)), and equally left and right.
    pub fn static_load_n(&self, w: Wheel) -> f64 {
        let weight_n = self.mass_kg * self.g_m_s2;
        let axle_share = if w.is_front() { self.l2_m } else { self.l1_m } / self.wheelbase_m();
        0.5 * weight_n * axle_share
    }

    /// Static loads of the four wheels in wheel order, N.
    pub fn static_loads_n(&self) -> [f64; 4] {
        Wheel::ALL.map(|w| self.static_load_n(w))
    }

    /// Static load of tire `w` on the road, N: the body's share ([`Machine::static_load_n`]) plus,
    /// on a machine with an axle suspension, the weight m_u g of its wheel (`docs/seven-dof.md`);
    /// the same as the body's share on the paper's machine, whose tires sit at the body's corners.
    pub fn tire_static_load_n(&self, w: Wheel) -> f64 {
        let wheel_n = self.suspension.as_ref().map_or(0.0, |s| s.of(w).m_u_kg * self.g_m_s2);
        self.static_load_n(w) + wheel_n
    }

    /// [`Machine::tire_static_load_n`] of the four wheels in wheel order, N.
    pub fn tire_static_loads_n(&self) -> [f64; 4] {
        Wheel::ALL.map(|w| self.tire_static_load_n(w))
    }

    /// Whether `key` is recorded as an assumption.
    pub fn is_assumed(&self, key: &str) -> bool {
        self.assumed.iter().any(|(k, _)| k == key)
    }
}

/// Whether `key` names a seat key with its table, as `[assumed]` marks it: `seat.x_m`, ...
fn is_seat_key(key: &str) -> bool {
    key.strip_prefix("seat.").is_some_and(|k| SEAT_KEYS.contains(&k))
}

/// The `suspension` table of `[assumed]` (TOML's reading of `suspension.front.k_s_n_m = "..."`):
/// (`suspension.<axle>.<key>`, reason) for each entry; an axle or a key that the `[suspension]`
/// table does not have is refused.
fn assumed_suspension_keys(s: &mut TomlTable) -> Result<Vec<(String, String)>, LoadError> {
    let mut assumed = Vec::new();
    for axle in s.keys() {
        if !SUSPENSION_AXLES.contains(&axle.as_str()) {
            return Err(s.error(
                &axle,
                format!(
                    "not a suspension axle, so it cannot be marked as assumed{} (axles: {})",
                    toml_table::suggestion(toml_table::did_you_mean(&axle, SUSPENSION_AXLES)),
                    SUSPENSION_AXLES.join(", ")
                ),
            ));
        }
        let mut a = s.table(&axle)?;
        for sub in a.keys() {
            let reason = a.string(&sub)?;
            if !SUSPENSION_KEYS.contains(&sub.as_str()) {
                return Err(a.error(
                    &sub,
                    format!(
                        "not a suspension key, so it cannot be marked as assumed{} (suspension keys: {})",
                        toml_table::suggestion(toml_table::did_you_mean(&sub, SUSPENSION_KEYS)),
                        SUSPENSION_KEYS.join(", ")
                    ),
                ));
            }
            assumed.push((format!("suspension.{axle}.{sub}"), reason));
        }
        a.finish()?;
    }
    Ok(assumed)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "t"
mass_kg = 4000
j1_pitch_kg_m2 = 1000.0
j2_roll_kg_m2 = 1000.0
k_n_m = 2.5e6
c_n_s_m = 800.0
l1_m = 2.0
l2_m = 2.0
half_track_m = 1.0
speed_km_h = 20.0
g_m_s2 = 9.81
[assumed]
half_track_m = "guess"
"#;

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
        // The shared text (an integer where a float is expected) loads too.
        assert_eq!(load(GOOD).unwrap().mass_kg, 4000.0);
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
        let err = load(&GOOD.replace("name = \"t\"", "nme = \"t\"")).unwrap_err();
        assert_eq!(err.key(), Some("nme"));
        let err = load(&GOOD.replace("k_n_m = 2.5e6\n", "")).unwrap_err();
        assert_eq!(err.key(), Some("k_n_m"));
        assert!(err.to_string().contains("missing"));
        let err = load(&GOOD.replace("half_track_m = \"guess\"", "track = \"guess\"")).unwrap_err();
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
        let err = load(&GOOD.replace("l1_m = 2.0\n", "")).unwrap_err();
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
}
