//! The frame and signs fixed once for every crate: the generalized coordinates q = (z, th1, th2)
//! ([`Coord`]), the wheel order ([`Wheel`]) with the signs of eq. (2), and the height of the centre
//! of mass over the road at rest in the world frame ([`RIDE_HEIGHT_M`]).

/// Height of the centre of mass above the road at static equilibrium, m. The paper's model has no
/// such height (its corners are in the plane of the centre of mass); the twin and the 3-D views put
/// the chassis this high so that the tires can be drawn.
pub const RIDE_HEIGHT_M: f64 = 1.0;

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
