//! The sampled response of a model: the one output type of the analytic model and the twin.

use crate::machine::Machine;

/// A response sampled at times `t_s`. Every per-sample vector has the same length; coordinates are
/// in the order (z, th1, th2) and tires in the wheel order of eq. (2).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// q = (z m, th1 rad, th2 rad): motion about static equilibrium.
    pub q: Vec<[f64; 3]>,
    /// q', (m/s, rad/s, rad/s).
    pub qd: Vec<[f64; 3]>,
    /// q'', (m/s^2, rad/s^2, rad/s^2); `qdd[i][0]` is the vertical acceleration of the centre of mass.
    pub qdd: Vec<[f64; 3]>,
    /// Road height under each tire, m.
    pub road_m: Vec<[f64; 4]>,
    /// Tire deflection delta_i of eq. (2): corner height above its static position minus road height,
    /// m (positive: the tire is less compressed than at rest).
    pub deflection_m: Vec<[f64; 4]>,
    /// Total vertical force of each tire on the machine, N: static load + dynamic force
    /// (-k delta - c delta'). Below zero the tire would pull the ground.
    pub tire_force_n: Vec<[f64; 4]>,
    /// Acceleration of the operator's seat point ([`Machine::seat`](crate::Machine::seat)) in the
    /// body's axes (x fore-aft, y lateral, z vertical), m/s^2: kinematic, without the component of
    /// gravity a tilted accelerometer would also sense. The analytic model gives the linearised
    /// kinematics of eq. (2) ([`Seat::linear_accel_m_s2`](crate::Seat::linear_accel_m_s2)), the twin
    /// the exact ones of its rigid body.
    pub seat_accel_m_s2: Vec<[f64; 3]>,
    /// Static load of each tire, N ([`Machine::tire_static_load_n`]: the weight split by l1, l2,
    /// plus the wheel's weight on a machine with an axle suspension).
    pub static_load_n: [f64; 4],
    /// The wheels of a machine with an axle suspension ([`Machine::suspension`]), one entry per
    /// sample; empty for the paper's machine, whose tires sit at the body's corners. On such a
    /// machine `road_m`, `deflection_m` and `tire_force_n` belong to the tire under each wheel:
    /// the deflection is the wheel's height above its static position minus the road's, the force
    /// the tire's on its wheel (`docs/seven-dof.md`).
    pub wheels: Vec<WheelSample>,
}

/// The state of the four wheels of a machine with an axle suspension at one sample (wheel order;
/// `docs/seven-dof.md`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelSample {
    /// Height of each wheel's centre above its static position, z_w, m.
    pub z_m: [f64; 4],
    /// z_w', m/s.
    pub zd_m_s: [f64; 4],
    /// z_w'', m/s^2.
    pub zdd_m_s2: [f64; 4],
    /// Suspension travel (extension) s_w = B_w q - z_w: the body corner's rise above the wheel, from
    /// the static position, m (negative: towards the bump stop).
    pub travel_m: [f64; 4],
    /// Force of each suspension spring, damper and actuator on its body corner (upwards), the
    /// static load included: body load - k_s s_w - c_s s_w' + u_w, N.
    pub suspension_force_n: [f64; 4],
    /// Actuator force u_w between the corner and the wheel, held from this sample to the next, N
    /// (+u_w on the corner, -u_w on the wheel; zero on a passive run).
    pub actuator_n: [f64; 4],
}

impl Trace {
    /// An empty trace for `machine` with room for `capacity` samples.
    pub fn with_capacity(machine: &Machine, capacity: usize) -> Trace {
        Trace {
            t_s: Vec::with_capacity(capacity),
            q: Vec::with_capacity(capacity),
            qd: Vec::with_capacity(capacity),
            qdd: Vec::with_capacity(capacity),
            road_m: Vec::with_capacity(capacity),
            deflection_m: Vec::with_capacity(capacity),
            tire_force_n: Vec::with_capacity(capacity),
            seat_accel_m_s2: Vec::with_capacity(capacity),
            static_load_n: machine.tire_static_loads_n(),
            wheels: Vec::with_capacity(if machine.suspension.is_some() { capacity } else { 0 }),
        }
    }

    /// Bytes one sample takes on `machine`: the element of every per-sample vector, the wheels'
    /// only with an axle suspension (25 f64 on the paper's machine, 49 with `[suspension]`).
    /// Destructured field by field, so that a field added to the trace cannot be left out of the
    /// count (the run budget's trace sizes, `ridecheck_validate::run::budget`).
    pub fn bytes_per_sample(machine: &Machine) -> usize {
        fn element<T>(_: &[T]) -> usize {
            std::mem::size_of::<T>()
        }
        let Trace {
            t_s,
            q,
            qd,
            qdd,
            road_m,
            deflection_m,
            tire_force_n,
            seat_accel_m_s2,
            static_load_n: _,
            wheels,
        } = Trace::default();
        let wheels = if machine.suspension.is_some() {
            element(&wheels)
        } else {
            0
        };
        element(&t_s)
            + element(&q)
            + element(&qd)
            + element(&qdd)
            + element(&road_m)
            + element(&deflection_m)
            + element(&tire_force_n)
            + element(&seat_accel_m_s2)
            + wheels
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// The series of coordinate `i` of q.
    pub fn q_series(&self, i: usize) -> Vec<f64> {
        self.q.iter().map(|q| q[i]).collect()
    }

    /// Whether the trace has the wheels of an axle suspension ([`Trace::wheels`]).
    pub fn has_wheels(&self) -> bool {
        !self.wheels.is_empty()
    }

    /// Dynamic force of each tire (total minus static), N.
    pub fn dynamic_force_n(&self, sample: usize) -> [f64; 4] {
        let f = self.tire_force_n[sample];
        [0, 1, 2, 3].map(|i| f[i] - self.static_load_n[i])
    }

    /// Checks that every per-sample vector has one entry per time (for tests and writers).
    pub fn is_consistent(&self) -> bool {
        let n = self.t_s.len();
        [
            self.q.len(),
            self.qd.len(),
            self.qdd.len(),
            self.road_m.len(),
            self.deflection_m.len(),
            self.tire_force_n.len(),
            self.seat_accel_m_s2.len(),
        ]
        .iter()
        .all(|&len| len == n)
            && (self.wheels.is_empty() || self.wheels.len() == n)
    }
}

/// Initial state about static equilibrium: q(0) and q'(0) in the order (z, th1, th2), and on a
/// machine with an axle suspension the wheels' (zero on the paper's machine, which has no wheel
/// coordinates; a body motion alone never excites the wheels' warp hop, so a free response that
/// shows every wheel-hop mode needs wheel velocities).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InitialState {
    /// q(0): (m, rad, rad).
    pub q: [f64; 3],
    /// q'(0): (m/s, rad/s, rad/s).
    pub qd: [f64; 3],
    /// Each wheel's height above its static position z_w(0), m (wheel order).
    pub wheel_q_m: [f64; 4],
    /// z_w'(0), m/s.
    pub wheel_qd_m_s: [f64; 4],
}

impl InitialState {
    /// At rest in static equilibrium.
    pub const REST: InitialState = InitialState {
        q: [0.0; 3],
        qd: [0.0; 3],
        wheel_q_m: [0.0; 4],
        wheel_qd_m_s: [0.0; 4],
    };

    /// Whether the wheels start away from rest at their static position.
    pub fn moves_wheels(&self) -> bool {
        self.wheel_q_m.iter().chain(&self.wheel_qd_m_s).any(|&x| x != 0.0)
    }

    /// The paper's free vibration of Fig. 2: q(0) = 0, z'(0) = 0.1 m/s, th1'(0) = th2'(0) = 0.1 rad/s.
    pub const PAPER_FIG2: InitialState = InitialState {
        q: [0.0; 3],
        qd: [0.1, 0.1, 0.1],
        wheel_q_m: [0.0; 4],
        wheel_qd_m_s: [0.0; 4],
    };
}
