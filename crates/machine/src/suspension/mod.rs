//! An axle suspension between the body and each wheel ([`Suspension`]): the data of the full-vehicle
//! 7-DOF model (body heave, pitch and roll, and the four wheel displacements) of the
//! active-suspension literature. The paper's machine has none: its body sits on its tires
//! (eq. 2-8), and a machine without a suspension is exactly that 3-DOF machine.
//!
//! In a machine file it is the optional `[suspension]` table with the sub-tables
//! `[suspension.front]` and `[suspension.rear]`, each with the keys of [`SUSPENSION_KEYS`]
//! (`travel_m` optional). The 7-DOF equations are derived in `docs/seven-dof.md`.

use crate::frame::Wheel;
use crate::key_error::KeyError;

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
    pub(crate) fn check(&self, load_n: f64, keys: &[&'static str]) -> Result<(), KeyError> {
        let show = crate::toml_table::show;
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
mod tests;
