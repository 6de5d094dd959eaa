//! The machine of the paper (section 3): its data and geometry (wheel positions, the rows of
//! eq. 2, static loads). Its file is read in [`crate::machine_file`]; the order and signs of wheels
//! and coordinates are fixed in [`crate::frame`].

use std::path::{Path, PathBuf};

use crate::frame::Wheel;
use crate::seat::Seat;
use crate::suspension::Suspension;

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
pub const PAPER_MMT45_TOML: &str = include_str!("../../../../validation/machines/mmt45.toml");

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

/// The paper's machine file (`validation/machines/mmt45.toml`) without its `[assumed]` table, with
/// `extra` appended, read as `m.toml`: the one machine fixture of the crate's tests.
#[cfg(test)]
pub(crate) fn load_paper_file_with(extra: &str) -> Result<Machine, crate::toml_table::LoadError> {
    let keys = PAPER_MMT45_TOML.split("\n[assumed]").next().unwrap_or(PAPER_MMT45_TOML);
    Machine::from_toml_str(Path::new("m.toml"), &format!("{keys}\n{extra}"))
}

#[cfg(test)]
mod tests;
