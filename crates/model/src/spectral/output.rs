//! The outputs whose transfer functions and PSDs are computed, and why a spectral quantity cannot be.

use ridecheck_machine::{Coord, Wheel};

use crate::bounds::ModelError;

/// Number of [`Output`]s: q (3), q'' (3), tire forces (4), seat accelerations (3).
pub const OUTPUT_COUNT: usize = 13;

/// An axis of the operator's seat ([`ridecheck_machine::Seat`]), in the body's axes: the one
/// definition, ISO 2631-1's, with its weighting.
pub use ridecheck_signal::SeatAxis;

/// One output of the model whose transfer functions and PSDs are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Output {
    /// A coordinate of q: z (m), th1 or th2 (rad).
    Q(Coord),
    /// Its second derivative q'' = -w^2 q: m/s^2 or rad/s^2.
    Qdd(Coord),
    /// The dynamic force of a tire on the machine, -(k delta + c delta') (eq. 2, 4-5), N (the static
    /// load is constant and has no spectrum); on a machine with an axle suspension, the tire's on its
    /// wheel, -(k d + c d') with d = z_w - z_r.
    TireForce(Wheel),
    /// The acceleration of the operator's seat along an axis, m/s^2: the linearised kinematics of
    /// [`ridecheck_machine::Seat::kinematics`] applied to q''.
    SeatAccel(SeatAxis),
}

impl Output {
    /// All outputs in the order of the rows of [`WheelTransfer::h`](super::WheelTransfer::h): q, q'', tire forces.
    pub const ALL: [Output; OUTPUT_COUNT] = [
        Output::Q(Coord::Heave),
        Output::Q(Coord::Pitch),
        Output::Q(Coord::Roll),
        Output::Qdd(Coord::Heave),
        Output::Qdd(Coord::Pitch),
        Output::Qdd(Coord::Roll),
        Output::TireForce(Wheel::FrontRight),
        Output::TireForce(Wheel::FrontLeft),
        Output::TireForce(Wheel::RearRight),
        Output::TireForce(Wheel::RearLeft),
        Output::SeatAccel(SeatAxis::X),
        Output::SeatAccel(SeatAxis::Y),
        Output::SeatAccel(SeatAxis::Z),
    ];

    /// Row in [`WheelTransfer::h`](super::WheelTransfer::h) and index in every per-output array.
    pub fn index(self) -> usize {
        match self {
            Output::Q(c) => c.index(),
            Output::Qdd(c) => 3 + c.index(),
            Output::TireForce(w) => 6 + w.index(),
            Output::SeatAccel(a) => 10 + a.index(),
        }
    }

    /// Name used in reports and file keys: `heave`, `heave_acceleration`, `tire_force_front_right`.
    pub fn name(self) -> &'static str {
        match self {
            Output::Q(c) => c.name(),
            Output::Qdd(Coord::Heave) => "heave_acceleration",
            Output::Qdd(Coord::Pitch) => "pitch_acceleration",
            Output::Qdd(Coord::Roll) => "roll_acceleration",
            Output::TireForce(Wheel::FrontRight) => "tire_force_front_right",
            Output::TireForce(Wheel::FrontLeft) => "tire_force_front_left",
            Output::TireForce(Wheel::RearRight) => "tire_force_rear_right",
            Output::TireForce(Wheel::RearLeft) => "tire_force_rear_left",
            Output::SeatAccel(SeatAxis::X) => "seat_acceleration_x",
            Output::SeatAccel(SeatAxis::Y) => "seat_acceleration_y",
            Output::SeatAccel(SeatAxis::Z) => "seat_acceleration_z",
        }
    }

    /// The paper's symbol: `z`, `th1''`, `F_fd`.
    pub fn symbol(self) -> &'static str {
        match self {
            Output::Q(c) => c.symbol(),
            Output::Qdd(Coord::Heave) => "z''",
            Output::Qdd(Coord::Pitch) => "th1''",
            Output::Qdd(Coord::Roll) => "th2''",
            Output::TireForce(Wheel::FrontRight) => "F_fd",
            Output::TireForce(Wheel::FrontLeft) => "F_fs",
            Output::TireForce(Wheel::RearRight) => "F_sd",
            Output::TireForce(Wheel::RearLeft) => "F_ss",
            Output::SeatAccel(SeatAxis::X) => "a_x",
            Output::SeatAccel(SeatAxis::Y) => "a_y",
            Output::SeatAccel(SeatAxis::Z) => "a_z",
        }
    }

    /// SI unit of the output: `m`, `rad`, `m/s^2`, `rad/s^2` or `N`.
    pub fn unit(self) -> &'static str {
        match self {
            Output::Q(c) => c.unit(),
            Output::Qdd(Coord::Heave) => "m/s^2",
            Output::Qdd(_) => "rad/s^2",
            Output::TireForce(_) => "N",
            Output::SeatAccel(_) => "m/s^2",
        }
    }

    /// Unit of its one-sided PSD: `m^2/Hz`, `(m/s^2)^2/Hz`, `N^2/Hz`, ...
    pub fn psd_unit(self) -> &'static str {
        match self {
            Output::Q(Coord::Heave) => "m^2/Hz",
            Output::Q(_) => "rad^2/Hz",
            Output::Qdd(Coord::Heave) => "(m/s^2)^2/Hz",
            Output::Qdd(_) => "(rad/s^2)^2/Hz",
            Output::TireForce(_) => "N^2/Hz",
            Output::SeatAccel(_) => "(m/s^2)^2/Hz",
        }
    }
}

/// Why a spectral quantity cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpectralError {
    /// The model's matrices or modes cannot be computed.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The machine does not move: the road reaches the wheels only at a speed v > 0.
    #[error(
        "the machine must move for a road spectrum to reach it (S(f) = Gd(f/v)/v and the wheelbase delay need v > 0), found v = {speed_m_s} m/s"
    )]
    Speed {
        /// The speed, m/s.
        speed_m_s: f64,
    },
    /// K - w^2 M + i w C is singular: an undamped machine exactly at a natural pulsation.
    #[error("the response is unbounded at w = {omega_rad_s} rad/s: K - w^2 M + i w C is singular (no damping)")]
    Singular {
        /// The pulsation, rad/s.
        omega_rad_s: f64,
    },
    /// A frequency of a grid is negative or not finite.
    #[error("a frequency must be finite and >= 0, found {freq_hz} Hz")]
    Frequency {
        /// The frequency, Hz.
        freq_hz: f64,
    },
    /// A band is not 0 < lo < hi < infinity.
    #[error("a frequency band must have 0 < lo < hi, both finite, found [{lo_hz}, {hi_hz}] Hz")]
    Band {
        /// Lower edge, Hz.
        lo_hz: f64,
        /// Upper edge, Hz.
        hi_hz: f64,
    },
    /// The road's PSD is negative or not finite.
    #[error("the road PSD must be finite and >= 0, found Gd({n_cycles_m} cycles/m) = {gd_m3} m^3")]
    RoadPsd {
        /// Spatial frequency, cycles/m.
        n_cycles_m: f64,
        /// The value returned.
        gd_m3: f64,
    },
    /// The road's coherence is outside [-1, 1] (the input spectral matrix would not be a covariance).
    #[error("the coherence of the two tracks must be within [-1, 1], found {coherence} at {n_cycles_m} cycles/m")]
    Coherence {
        /// Spatial frequency, cycles/m.
        n_cycles_m: f64,
        /// The value returned.
        coherence: f64,
    },
    /// An undamped mode lies in the band: its mean square is infinite.
    #[error("the {mode} mode is undamped (zeta = 0) at {freq_hz:.4} Hz, inside the band: its mean square is infinite")]
    Undamped {
        /// Name of the mode's coordinate.
        mode: &'static str,
        /// Its frequency, Hz.
        freq_hz: f64,
    },
    /// The band needs more integration cells than [`MAX_GRID_CELLS`](super::MAX_GRID_CELLS).
    #[error("the band [{lo_hz}, {hi_hz}] Hz needs more than {limit} integration cells")]
    Grid {
        /// Lower edge, Hz.
        lo_hz: f64,
        /// Upper edge, Hz.
        hi_hz: f64,
        /// [`MAX_GRID_CELLS`](super::MAX_GRID_CELLS).
        limit: usize,
    },
}
