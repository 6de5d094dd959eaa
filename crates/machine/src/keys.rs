//! The one table of machine-file keys ([`NUMERIC_KEYS`]): name with its unit, rule, meaning, and
//! how each reads and sets a [`Machine`]. Loading, checks, scenario overrides, sweeps, the markdown
//! and the JSON of a machine all go through it, so a key is described once.

use crate::key_error::KeyError;
use crate::machine::Machine;
use crate::toml_table;

/// How a numeric machine key is bounded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyRule {
    /// Finite and > 0 (a mass, a stiffness, a length).
    Positive,
    /// Finite and >= 0 (a damping, a speed, gravity: zero is a meaningful limit case).
    NonNegative,
}

/// One numeric key of a machine file: its name (with the unit, as in the file), unit, rule and
/// meaning, and how it reads and sets the [`Machine`]. [`NUMERIC_KEYS`] is the one list of them that
/// loading, checking, scenario overrides, sweeps, reports and JSON use.
#[derive(Debug, Clone, Copy)]
pub struct MachineKey {
    /// The key in files and reports, e.g. `k_n_m`.
    pub name: &'static str,
    /// SI unit of the file's value (`km/h` for the speed, the one non-SI input of the paper).
    pub unit: &'static str,
    /// Its bounds.
    pub rule: KeyRule,
    /// What it is, with the paper's symbol.
    pub meaning: &'static str,
    /// The value in the file's unit.
    pub get: fn(&Machine) -> f64,
    /// Sets the value given in the file's unit.
    pub set: fn(&mut Machine, f64),
    /// For a key whose file unit is not SI (the speed, in km/h): the name and value that reports
    /// give ([`MachineKey::si`]).
    pub si: Option<SiForm>,
    /// Whether the matrices M, C, K of eq. (2)-(5) are built from it (the speed and gravity are
    /// not: they move the road's timing and the static loads).
    pub in_matrices: bool,
}

/// The SI form of a machine key whose file unit is not SI.
#[derive(Debug, Clone, Copy)]
pub struct SiForm {
    /// The name with the SI unit, e.g. `speed_m_s`.
    pub name: &'static str,
    /// The value in SI units (the field itself, not a conversion of the file's value).
    pub get: fn(&Machine) -> f64,
}

impl MachineKey {
    /// The numeric key of a name.
    pub fn find(name: &str) -> Option<&'static MachineKey> {
        NUMERIC_KEYS.iter().find(|k| k.name == name)
    }

    /// The name and value in SI units, as the JSON report gives them: the key and value of the file,
    /// except for the speed, `speed_m_s` in m/s ([`SiForm`]).
    pub fn si(&self, m: &Machine) -> (&'static str, f64) {
        match self.si {
            Some(si) => (si.name, (si.get)(m)),
            None => (self.name, (self.get)(m)),
        }
    }

    /// Whether `value` obeys the rule; this key and the reason when it does not.
    pub fn check(&self, value: f64) -> Result<(), KeyError> {
        let refuse = |reason: String| Err(KeyError::new(self.name, reason));
        if !value.is_finite() {
            return refuse(format!("must be finite, found {value}"));
        }
        match self.rule {
            KeyRule::Positive if value <= 0.0 => refuse(format!("must be > 0, found {}", toml_table::show(value))),
            KeyRule::NonNegative if value < 0.0 => refuse(format!("must be >= 0, found {}", toml_table::show(value))),
            _ => Ok(()),
        }
    }
}

/// Every numeric key of a machine file, in the order of the file and the reports (section 3 of the
/// paper; the half track is not in the paper).
pub const NUMERIC_KEYS: [MachineKey; 10] = [
    MachineKey {
        name: "mass_kg",
        unit: "kg",
        rule: KeyRule::Positive,
        meaning: "m, mass",
        get: |m| m.mass_kg,
        set: |m, v| m.mass_kg = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "j1_pitch_kg_m2",
        unit: "kg m^2",
        rule: KeyRule::Positive,
        meaning: "J1, pitch inertia (th1)",
        get: |m| m.j1_pitch_kg_m2,
        set: |m, v| m.j1_pitch_kg_m2 = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "j2_roll_kg_m2",
        unit: "kg m^2",
        rule: KeyRule::Positive,
        meaning: "J2, roll inertia (th2)",
        get: |m| m.j2_roll_kg_m2,
        set: |m, v| m.j2_roll_kg_m2 = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "k_n_m",
        unit: "N/m",
        rule: KeyRule::Positive,
        meaning: "k, tire stiffness",
        get: |m| m.k_n_m,
        set: |m, v| m.k_n_m = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "c_n_s_m",
        unit: "N s/m",
        rule: KeyRule::NonNegative,
        meaning: "c, tire damping",
        get: |m| m.c_n_s_m,
        set: |m, v| m.c_n_s_m = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "l1_m",
        unit: "m",
        rule: KeyRule::Positive,
        meaning: "l1, centre of mass to front axle",
        get: |m| m.l1_m,
        set: |m, v| m.l1_m = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "l2_m",
        unit: "m",
        rule: KeyRule::Positive,
        meaning: "l2, centre of mass to rear axle",
        get: |m| m.l2_m,
        set: |m, v| m.l2_m = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "half_track_m",
        unit: "m",
        rule: KeyRule::Positive,
        meaning: "l, half track (not given in the paper)",
        get: |m| m.half_track_m,
        set: |m, v| m.half_track_m = v,
        si: None,
        in_matrices: true,
    },
    MachineKey {
        name: "speed_km_h",
        unit: "km/h",
        rule: KeyRule::NonNegative,
        meaning: "v, travel speed",
        get: |m| m.speed_m_s * 3.6,
        set: |m, v| m.speed_m_s = v / 3.6,
        si: Some(SiForm {
            name: "speed_m_s",
            get: |m| m.speed_m_s,
        }),
        in_matrices: false,
    },
    MachineKey {
        name: "g_m_s2",
        unit: "m/s^2",
        rule: KeyRule::NonNegative,
        meaning: "g, gravity",
        get: |m| m.g_m_s2,
        set: |m, v| m.g_m_s2 = v,
        si: None,
        in_matrices: false,
    },
];

/// The tire stiffness's key, `k_n_m`, from the table (for reports that name it).
pub const K_N_M: &str = NUMERIC_KEYS[3].name;

/// The tire damping's key, `c_n_s_m`, from the table (for reports that name it).
pub const C_N_S_M: &str = NUMERIC_KEYS[4].name;

/// Whether `key` is a key of a machine file (`name` or a numeric key).
pub fn is_machine_key(key: &str) -> bool {
    key == "name" || MachineKey::find(key).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_named_keys_are_the_tables_and_the_matrices_skip_speed_and_gravity() {
        assert_eq!((K_N_M, C_N_S_M), ("k_n_m", "c_n_s_m"));
        let not_in_matrices: Vec<&str> = NUMERIC_KEYS.iter().filter(|k| !k.in_matrices).map(|k| k.name).collect();
        assert_eq!(not_in_matrices, ["speed_km_h", "g_m_s2"]);
    }
}
