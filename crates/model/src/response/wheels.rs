//! The exact response of the 7-DOF model to road inputs (first-order hold on the heights, as
//! [`crate::response::ExactStepper`]) and to actuator forces (zero-order hold), as the general [`Trace`] with its `wheels`.

use nalgebra::{SMatrix, Vector4};
use ridecheck_control::{ActuatorTrace, Sensed};
use ridecheck_machine::{InitialState, Machine, Trace, WheelSample};

use super::hold::{Feedback, Hold, Rates};
use super::{RoadInputs, prepare_trace};
use crate::bounds::{ModelError, check_exponential, check_matrices};

use crate::plant::{Vector7, WHEEL_OFFSET, WheeledMatrices};

/// Size of the step's augmented exponential: 14 states, the held heights, the held actuator forces
/// and the heights' ramp.
const AUGMENTED: usize = 14 + 4 + 4 + 4;

/// Actuator forces u_w (N, wheel order) as a function of time; each is held over a step at its value
/// at the step's start.
pub type ActuatorInputs<'a> = &'a dyn Fn(f64) -> [f64; 4];

/// The forces of a step from its start: `law(n, t, q, q', h, h')`.
type Law<'a> = super::hold::Law<'a, 7>;

/// The initial state of the 7-DOF model, from the static equilibrium on a flat road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheeledState {
    /// q(0) = (z m, th1 rad, th2 rad, four wheel displacements m).
    pub q: [f64; 7],
    /// q'(0).
    pub qd: [f64; 7],
}

impl WheeledState {
    /// At rest in the static equilibrium.
    pub const REST: WheeledState = WheeledState {
        q: [0.0; 7],
        qd: [0.0; 7],
    };

    /// The body's q(0), q'(0) and the wheels' z_w(0), z_w'(0) from `initial` (the wheels at rest at
    /// their static position unless it says otherwise): the initial state of the ordinary response
    /// of a machine with an axle suspension ([`crate::try_response_every`]), and of the twin's.
    pub fn from_body(initial: InitialState) -> WheeledState {
        let mut state = WheeledState::REST;
        state.q[..3].copy_from_slice(&initial.q);
        state.qd[..3].copy_from_slice(&initial.qd);
        state.q[3..].copy_from_slice(&initial.wheel_q_m);
        state.qd[3..].copy_from_slice(&initial.wheel_qd_m_s);
        state
    }
}

/// The exact discrete-time 7-DOF system at one output step h.
///
/// As for [`crate::response::ExactStepper`] (see its docs for the derivation and references), the state is
/// x = (q, w) with w = q' - G h_r, G = M^-1 Cr, so that the road rate needs no derivative of the
/// input:
/// ```text
/// q' = w + G h_r
/// w' = -M^-1 K q - M^-1 C w + (M^-1 Kr - M^-1 C G) h_r + M^-1 F u     i.e. x' = A x + Bz h_r + Bu u
/// ```
/// Between samples the road heights are linear (first-order hold) and the actuator forces constant
/// (zero-order hold); then exactly
/// ```text
/// x_n+1 = Phi x_n + Gamma1 h_n + Gamma2 (h_n+1 - h_n) + Gu u_n
/// exp([[A h, Bz h, Bu h, 0], [0, 0, 0, I], [0, 0, 0, 0], [0, 0, 0, 0]])
///   = [[Phi, Gamma1, Gu, Gamma2], [0, I, 0, I], [0, 0, I, 0], [0, 0, 0, I]]
/// ```
/// (blocks 14, 4, 4, 4: Van Loan 1978; the 26x26 exponential by nalgebra's scaling and squaring,
/// Al-Mohy & Higham 2009). Each sample then costs a 14x14 and three 14x4 matrix-vector products.
#[derive(Debug, Clone, PartialEq)]
pub struct WheeledStepper {
    /// Phi, Gamma1, Gamma2, Gu (the response to a unit actuator force held over the step) and
    /// G = M^-1 Cr at the step h.
    pub hold: Hold<7, 14>,
    minv_body: [f64; 3],
    minv_wheel: [f64; 4],
    wheel: SMatrix<f64, 4, 3>,
    k_s_n_m: [f64; 4],
    c_s_n_s_m: [f64; 4],
    k_n_m: f64,
    c_n_s_m: f64,
    body_load_n: [f64; 4],
    tire_load_n: [f64; 4],
}

impl WheeledStepper {
    /// Discretizes `matrices` (built for `machine`) at the step `dt_s`, after checking the step,
    /// M^-1 K and M^-1 C, and the exponential's argument ([`check_exponential`]).
    pub fn try_new(machine: &Machine, matrices: &WheeledMatrices, dt_s: f64) -> Result<WheeledStepper, ModelError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(ModelError::Step { dt_s });
        }
        check_matrices(matrices)?;
        let md = matrices.mass_diagonal();
        let rates = Rates::of(matrices);
        let mut aug = rates.augmented::<AUGMENTED>(dt_s, 22);
        aug.fixed_view_mut::<7, 4>(7, 18).copy_from(&(rates.minv_f * dt_s));
        check_exponential(&aug, dt_s)?;
        let e = aug.exp();
        let body_load_n = machine.static_loads_n();
        let tire_load_n = std::array::from_fn(|i| body_load_n[i] + md[WHEEL_OFFSET + i] * machine.g_m_s2);
        Ok(WheeledStepper {
            hold: Hold {
                dt_s,
                phi: e.fixed_view::<14, 14>(0, 0).into_owned(),
                gamma1: e.fixed_view::<14, 4>(0, 14).into_owned(),
                gamma_u: e.fixed_view::<14, 4>(0, 18).into_owned(),
                gamma2: e.fixed_view::<14, 4>(0, 22).into_owned(),
                g: rates.g,
            },
            minv_body: std::array::from_fn(|i| 1.0 / md[i]),
            minv_wheel: std::array::from_fn(|i| 1.0 / md[WHEEL_OFFSET + i]),
            wheel: matrices.wheel,
            k_s_n_m: matrices.k_s_n_m,
            c_s_n_s_m: matrices.c_s_n_s_m,
            k_n_m: matrices.k_n_m,
            c_n_s_m: matrices.c_n_s_m,
            body_load_n,
            tire_load_n,
        })
    }

    /// The 7-DOF response as the workspace's general [`Trace`] of `machine` (the machine these
    /// matrices were built for), keeping every `every`-th sample (from the first; the road is still
    /// interpolated every step h), n_steps / every + 1 samples:
    /// - q, q', q'' are the body's (z, th1, th2);
    /// - `road_m` is the road under each wheel, `deflection_m` the tire's, z_w - h_w, and
    ///   `tire_force_n` the tire's total force on its wheel, m_u g + body share - k d_w - c d_w';
    ///   `static_load_n` is [`Machine::tire_static_loads_n`];
    /// - `seat_accel_m_s2` is the linearised seat kinematics of the body's q''
    ///   ([`ridecheck_machine::Seat::linear_accel_m_s2`], as for the 3-DOF model);
    /// - `wheels` holds one [`WheelSample`] per sample: z_w, z_w', z_w'', the suspension travel and
    ///   force, and the actuator force.
    ///
    /// Every value is the one [`WheeledStepper::run`] gives at that sample, to the bit (one
    /// computation writes both).
    ///
    /// # Panics
    /// If `every` is 0.
    pub fn run_trace_every(
        &self,
        machine: &Machine,
        road: &dyn Fn(f64) -> RoadInputs,
        actuator: Option<ActuatorInputs<'_>>,
        initial: WheeledState,
        n_steps: usize,
        every: usize,
    ) -> Trace {
        assert!(every > 0, "keep every n-th sample with n >= 1, found 0");
        let mut trace = Trace::with_capacity(machine, n_steps / every + 1);
        self.run_trace_into(&mut trace, machine, road, actuator, initial, n_steps, every);
        trace
    }

    /// As [`WheeledStepper::run_trace_every`], into `trace`, whose buffers are cleared and reused.
    ///
    /// # Panics
    /// If `every` is 0.
    #[allow(clippy::too_many_arguments)]
    pub fn run_trace_into(
        &self,
        trace: &mut Trace,
        machine: &Machine,
        road: &dyn Fn(f64) -> RoadInputs,
        actuator: Option<ActuatorInputs<'_>>,
        initial: WheeledState,
        n_steps: usize,
        every: usize,
    ) {
        assert!(every > 0, "keep every n-th sample with n >= 1, found 0");
        prepare_trace(trace, machine.tire_static_loads_n(), n_steps / every + 1, true);
        let seat = machine.seat;
        let sink = |s: &Sample| s.push_trace(trace, &seat);
        match actuator {
            Some(f) => self.for_each_sample(road, Some(&mut |_, t, _, _, _, _| f(t)), initial, n_steps, every, sink),
            None => self.for_each_sample(road, None, initial, n_steps, every, sink),
        }
    }

    /// The closed loop of [`super::Stepper::run_closed_loop_every`] on the 7-DOF plant, into
    /// `trace` (as [`WheeledStepper::run_trace_every`] writes it) and `actuators`: the actuator
    /// between body corner i and wheel i, sensed by [`Sensed::from_state`]; the actuator's
    /// extension rate is the suspension's, s' = b_i . q_b' - z_w'.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn closed_loop_into(
        &self,
        trace: &mut Trace,
        actuators: &mut ActuatorTrace,
        machine: &Machine,
        road: &dyn Fn(f64) -> RoadInputs,
        feedback: Feedback<'_>,
        initial: WheeledState,
        n_steps: usize,
        every: usize,
    ) {
        prepare_trace(trace, machine.tire_static_loads_n(), n_steps / every + 1, true);
        let seat = machine.seat;
        let rows = feedback.corner_rows;
        let rates = |qd: &Vector7, _: &Vector4<f64>| (*qd).into();
        let sensed = move |t: f64, q: &Vector7, qd: &Vector7, z: &Vector4<f64>, _: &Vector4<f64>| {
            Sensed::from_state(t, &(*q).into(), &(*qd).into(), &(*z).into(), rows)
        };
        let mut law = feedback.law(self.hold.dt_s, rates, sensed);
        self.for_each_sample(road, Some(&mut law), initial, n_steps, every, |s| {
            s.push_trace(trace, &seat);
            actuators.push(s.actuator_n, s.travel_rate_m_s);
        });
    }

    /// Steps from `initial` and hands every `every`-th sample (from the first) to `sink`: the one
    /// loop behind every writer; the forces of each step are `law(n, t, q, q', h, h')` at its start
    /// (none: passive).
    fn for_each_sample(
        &self,
        road: &dyn Fn(f64) -> RoadInputs,
        law: Option<&mut Law<'_>>,
        initial: WheeledState,
        n_steps: usize,
        every: usize,
        mut sink: impl FnMut(&Sample),
    ) {
        let zero = Vector4::zeros();
        let sink =
            |t: f64, q: &Vector7, qd: &Vector7, z: &Vector4<f64>, zd: &Vector4<f64>, u: Option<&Vector4<f64>>| {
                sink(&self.sample(t, q, qd, z, zd, u.unwrap_or(&zero)))
            };
        self.hold.run(road, &initial.q, &initial.qd, law, n_steps, every, sink);
    }

    fn sample(
        &self,
        t_s: f64,
        q: &Vector7,
        qd: &Vector7,
        z: &Vector4<f64>,
        zd: &Vector4<f64>,
        u: &Vector4<f64>,
    ) -> Sample {
        let corner = self.wheel * q.fixed_rows::<3>(0);
        let corner_d = self.wheel * qd.fixed_rows::<3>(0);
        let mut tire = [0.0; 4];
        let mut travel = [0.0; 4];
        let mut travel_rate = [0.0; 4];
        let mut suspension = [0.0; 4];
        // M q'' = -K q - C q' + Kr h + Cr h' + F u, written per corner (the same sums, structured:
        // measured ~2x faster than the dense 7x7 and 7x4 products): with the dynamic forces
        // P_w = -k_s s_w - c_s s_w' + u_w on corner w (upwards; -P_w on wheel w) and
        // T_w = -k d_w - c d_w' on wheel w, m z'' = sum P_w, J th'' = sum B_w^T P_w,
        // m_u z_w'' = T_w - P_w.
        let mut qdd = [0.0; 7];
        let mut body_force = nalgebra::Vector4::zeros();
        for i in 0..4 {
            let (zw, zwd) = (q[WHEEL_OFFSET + i], qd[WHEEL_OFFSET + i]);
            let dynamic_tire = -self.k_n_m * (zw - z[i]) - self.c_n_s_m * (zwd - zd[i]);
            let (s, sd) = (corner[i] - zw, corner_d[i] - zwd);
            let p = -self.k_s_n_m[i] * s - self.c_s_n_s_m[i] * sd + u[i];
            body_force[i] = p;
            qdd[WHEEL_OFFSET + i] = (dynamic_tire - p) * self.minv_wheel[i];
            tire[i] = self.tire_load_n[i] + dynamic_tire;
            travel[i] = s;
            travel_rate[i] = sd;
            suspension[i] = self.body_load_n[i] + p;
        }
        let generalized = self.wheel.transpose() * body_force;
        for c in 0..3 {
            qdd[c] = generalized[c] * self.minv_body[c];
        }
        Sample {
            t_s,
            q: (*q).into(),
            qd: (*qd).into(),
            qdd,
            road_m: (*z).into(),
            actuator_n: (*u).into(),
            tire_force_n: tire,
            travel_m: travel,
            travel_rate_m_s: travel_rate,
            suspension_force_n: suspension,
        }
    }
}

/// One sample of the 7-DOF response, computed once for every writer (the meanings as in [`Trace`] and
/// [`WheelSample`]).
struct Sample {
    t_s: f64,
    q: [f64; 7],
    qd: [f64; 7],
    qdd: [f64; 7],
    road_m: [f64; 4],
    actuator_n: [f64; 4],
    tire_force_n: [f64; 4],
    travel_m: [f64; 4],
    /// The suspension's extension rate s' = b_i . q_b' - z_w', m/s.
    travel_rate_m_s: [f64; 4],
    suspension_force_n: [f64; 4],
}

impl Sample {
    /// Appends this sample to the general [`Trace`] (see [`WheeledStepper::run_trace_every`]),
    /// `seat` the machine's.
    fn push_trace(&self, trace: &mut Trace, seat: &ridecheck_machine::Seat) {
        let body = |v: &[f64; 7]| [v[0], v[1], v[2]];
        let wheels = |v: &[f64; 7]| [v[3], v[4], v[5], v[6]];
        let qdd = body(&self.qdd);
        let z_w = wheels(&self.q);
        trace.t_s.push(self.t_s);
        trace.q.push(body(&self.q));
        trace.qd.push(body(&self.qd));
        trace.qdd.push(qdd);
        trace.road_m.push(self.road_m);
        trace
            .deflection_m
            .push(std::array::from_fn(|i| z_w[i] - self.road_m[i]));
        trace.tire_force_n.push(self.tire_force_n);
        trace.seat_accel_m_s2.push(seat.linear_accel_m_s2(qdd));
        trace.wheels.push(WheelSample {
            z_m: z_w,
            zd_m_s: wheels(&self.qd),
            zdd_m_s2: wheels(&self.qdd),
            travel_m: self.travel_m,
            suspension_force_n: self.suspension_force_n,
            actuator_n: self.actuator_n,
        });
    }
}
