//! A machine file read and checked: [`Machine::load`] and the rules every machine satisfies,
//! whether read from a file or built in code ([`Machine::check`]): the numeric keys of
//! [`NUMERIC_KEYS`], the seat over the machine ([`Seat::check`]), a suspension travel at least its
//! static sag ([`Suspension::check`]). These rules read the whole machine, so they stand above the
//! data of [`crate::machine`], [`crate::seat`] and [`crate::suspension`].

use std::path::Path;

use crate::frame::{RIDE_HEIGHT_M, Wheel};
use crate::key_error::KeyError;
use crate::keys::{KeyRule, MachineKey, NUMERIC_KEYS, is_machine_key};
use crate::machine::Machine;
use crate::seat::{SEAT_KEYS, Seat};
use crate::suspension::{
    AxleSuspension, SUSPENSION_AXLES, SUSPENSION_KEY_PATHS, SUSPENSION_KEYS, Suspension, is_suspension_key,
};
use crate::toml_table::{self, LoadError, TomlTable};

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
}

impl Seat {
    /// Checks the seat against `machine`: finite, over the machine's footprint (x in [-l2, l1],
    /// |y| <= half track) and above the road (z > -[`RIDE_HEIGHT_M`], the height of the centre of
    /// mass over the road at rest). Returns the offending key (`seat.x_m`, ...) and the reason.
    pub fn check(&self, machine: &Machine) -> Result<(), KeyError> {
        let show = toml_table::show;
        for (key, value) in [("seat.x_m", self.x_m), ("seat.y_m", self.y_m), ("seat.z_m", self.z_m)] {
            if !value.is_finite() {
                return Err(KeyError::new(key, format!("must be finite, found {value}")));
            }
        }
        let (l1, l2, l) = (machine.l1_m, machine.l2_m, machine.half_track_m);
        if self.x_m < -l2 || self.x_m > l1 {
            return Err(KeyError::new(
                "seat.x_m",
                format!(
                    "must lie over the machine, between the rear axle -l2 = {} and the front axle l1 = {} m, found {}",
                    show(-l2),
                    show(l1),
                    show(self.x_m)
                ),
            ));
        }
        if self.y_m.abs() > l {
            return Err(KeyError::new(
                "seat.y_m",
                format!(
                    "must lie over the machine, |y| <= half track {} m, found {}",
                    show(l),
                    show(self.y_m)
                ),
            ));
        }
        if self.z_m <= -RIDE_HEIGHT_M {
            return Err(KeyError::new(
                "seat.z_m",
                format!(
                    "must be above the road, > -{} m (the centre of mass is {} m above the road at rest), found {}",
                    show(RIDE_HEIGHT_M),
                    show(RIDE_HEIGHT_M),
                    show(self.z_m)
                ),
            ));
        }
        Ok(())
    }

    /// Reads the `[seat]` table (every key required, no other key) and checks it against `machine`
    /// ([`Seat::check`]); the error names the file, the key and the reason.
    pub(crate) fn from_table(t: &mut TomlTable, machine: &Machine) -> Result<Seat, LoadError> {
        t.declare(&SEAT_KEYS);
        let seat = Seat {
            x_m: t.f64("x_m")?,
            y_m: t.f64("y_m")?,
            z_m: t.f64("z_m")?,
        };
        seat.check(machine).map_err(|KeyError { key, reason }| {
            let key = key.strip_prefix("seat.").unwrap_or(key);
            t.error(key, reason)
        })?;
        Ok(seat)
    }
}

impl Suspension {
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
            let [m_u, k_s, c_s, travel] = SUSPENSION_KEYS;
            let values = AxleSuspension {
                m_u_kg: a.positive(m_u)?,
                k_s_n_m: a.positive(k_s)?,
                c_s_n_s_m: a.non_negative(c_s)?,
                travel_m: a.opt_f64(travel)?,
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
