//! The exact response of the 7-DOF model to road inputs (first-order hold on the heights, as
//! [`crate::ExactStepper`]) and to actuator forces (zero-order hold), as a [`SevenDofTrace`].

use nalgebra::SMatrix;
use ridecheck_machine::{InitialState, Machine, SevenDofTrace, Terrain, Trace, WheelSample};

use crate::bounds::{ModelError, check_exponential};
use crate::response::{RoadInputs, output_steps, road_inputs};

use super::matrices::{Matrix7, Matrix7x4, SEVEN_DOF, SevenDofMatrices, Vector7, WHEEL_OFFSET};
use super::modes::check_rates;

type Matrix14 = SMatrix<f64, 14, 14>;
type Matrix14x4 = SMatrix<f64, 14, 4>;
/// Size of the step's augmented exponential: 14 states, the held heights, the held actuator forces
/// and the heights' ramp.
const AUGMENTED: usize = 14 + 4 + 4 + 4;

/// Actuator forces u_w (N, wheel order) as a function of time; each is held over a step at its value
/// at the step's start.
pub type ActuatorInputs<'a> = &'a dyn Fn(f64) -> [f64; 4];

/// The initial state of the 7-DOF model, from the static equilibrium on a flat road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SevenDofState {
    /// q(0) = (z m, th1 rad, th2 rad, four wheel displacements m).
    pub q: [f64; 7],
    /// q'(0).
    pub qd: [f64; 7],
}

impl SevenDofState {
    /// At rest in the static equilibrium.
    pub const REST: SevenDofState = SevenDofState {
        q: [0.0; 7],
        qd: [0.0; 7],
    };

    /// The body's q(0), q'(0) from `initial` with every wheel at rest at its static position
    /// (z_w = 0, z_w' = 0): the convention of the ordinary response of a machine with an axle
    /// suspension ([`crate::try_response_every`]), and of the twin's.
    pub fn from_body(initial: InitialState) -> SevenDofState {
        let mut state = SevenDofState::REST;
        state.q[..3].copy_from_slice(&initial.q);
        state.qd[..3].copy_from_slice(&initial.qd);
        state
    }
}

/// The exact discrete-time 7-DOF system at one output step h.
///
/// As for [`crate::ExactStepper`] (see its docs for the derivation and references), the state is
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
pub struct SevenDofStepper {
    /// The output step h, s.
    pub dt_s: f64,
    /// Phi = exp(A h).
    pub phi: Matrix14,
    /// Gamma1: response to a unit road height held over the step.
    pub gamma1: Matrix14x4,
    /// Gamma2: response to a unit road height ramping from 0 to 1 over the step.
    pub gamma2: Matrix14x4,
    /// Gu: response to a unit actuator force held over the step.
    pub gamma_u: Matrix14x4,
    /// G = M^-1 Cr: q' = w + G h_r.
    pub g: Matrix7x4,
    /// The columns of [Phi, Gamma1 - Gamma2, Gamma2, Gu] as plain arrays: the one product of a
    /// step, x_n+1 = Phi x_n + (Gamma1 - Gamma2) h_n + Gamma2 h_n+1 (+ Gu u_n), on the stack.
    step_columns: [[f64; 14]; 26],
    /// The columns of G, plain.
    g_columns: [[f64; 7]; 4],
    /// The rows of B (corner rise = B q_body), plain.
    wheel_rows: [[f64; 3]; 4],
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

impl SevenDofStepper {
    /// Discretizes `matrices` (built for `machine`) at the step `dt_s`, after checking the step,
    /// M^-1 K and M^-1 C, and the exponential's argument ([`check_exponential`]).
    pub fn try_new(machine: &Machine, matrices: &SevenDofMatrices, dt_s: f64) -> Result<SevenDofStepper, ModelError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(ModelError::Step { dt_s });
        }
        check_rates(matrices)?;
        let md = matrices.mass_diagonal();
        let minv = Matrix7::from_diagonal(&Vector7::from(md.map(|m| 1.0 / m)));
        let minv_k = minv * matrices.stiffness;
        let minv_c = minv * matrices.damping;
        let minv_kr = minv * matrices.road_stiffness;
        let minv_f = minv * matrices.actuator;
        let g = minv * matrices.road_damping;
        let mut aug = SMatrix::<f64, AUGMENTED, AUGMENTED>::zeros();
        aug.fixed_view_mut::<7, 7>(0, 7)
            .copy_from(&(Matrix7::identity() * dt_s));
        aug.fixed_view_mut::<7, 7>(7, 0).copy_from(&(-minv_k * dt_s));
        aug.fixed_view_mut::<7, 7>(7, 7).copy_from(&(-minv_c * dt_s));
        aug.fixed_view_mut::<7, 4>(0, 14).copy_from(&(g * dt_s));
        aug.fixed_view_mut::<7, 4>(7, 14)
            .copy_from(&((minv_kr - minv_c * g) * dt_s));
        aug.fixed_view_mut::<7, 4>(7, 18).copy_from(&(minv_f * dt_s));
        aug.fixed_view_mut::<4, 4>(14, 22)
            .copy_from(&SMatrix::<f64, 4, 4>::identity());
        check_exponential(&aug, dt_s)?;
        let e = aug.exp();
        let body_load_n = machine.static_loads_n();
        let tire_load_n = std::array::from_fn(|i| body_load_n[i] + md[WHEEL_OFFSET + i] * machine.g_m_s2);
        let phi: Matrix14 = e.fixed_view::<14, 14>(0, 0).into_owned();
        let gamma1: Matrix14x4 = e.fixed_view::<14, 4>(0, 14).into_owned();
        let gamma_u: Matrix14x4 = e.fixed_view::<14, 4>(0, 18).into_owned();
        let gamma2: Matrix14x4 = e.fixed_view::<14, 4>(0, 22).into_owned();
        let gamma_now = gamma1 - gamma2;
        let step_columns = std::array::from_fn(|j| {
            std::array::from_fn(|i| match j {
                0..14 => phi[(i, j)],
                14..18 => gamma_now[(i, j - 14)],
                18..22 => gamma2[(i, j - 18)],
                _ => gamma_u[(i, j - 22)],
            })
        });
        Ok(SevenDofStepper {
            dt_s,
            phi,
            gamma1,
            gamma_u,
            gamma2,
            g,
            step_columns,
            g_columns: std::array::from_fn(|j| std::array::from_fn(|i| g[(i, j)])),
            wheel_rows: std::array::from_fn(|w| std::array::from_fn(|c| matrices.wheel[(w, c)])),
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

    /// Runs `n_steps` steps from `initial` (at t = 0, the road at `road(0)`), returning n_steps + 1
    /// samples at t = n h. `road(t)` gives the heights and rates under the wheels (the heights drive
    /// the state, the rates only q', q'' and the forces), `actuator(t)` the forces, held over each
    /// step at their value at its start (none: zero).
    pub fn run(
        &self,
        road: &dyn Fn(f64) -> RoadInputs,
        actuator: Option<ActuatorInputs<'_>>,
        initial: SevenDofState,
        n_steps: usize,
    ) -> SevenDofTrace {
        let mut trace = SevenDofTrace::default();
        self.run_into(&mut trace, road, actuator, initial, n_steps);
        trace
    }

    /// As [`SevenDofStepper::run`], into `trace`, whose buffers are cleared and reused.
    pub fn run_into(
        &self,
        trace: &mut SevenDofTrace,
        road: &dyn Fn(f64) -> RoadInputs,
        actuator: Option<ActuatorInputs<'_>>,
        initial: SevenDofState,
        n_steps: usize,
    ) {
        trace.clear_and_reserve(n_steps + 1);
        self.for_each_sample(road, actuator, initial, n_steps, 1, |s| {
            trace.t_s.push(s.t_s);
            trace.q.push(s.q);
            trace.qd.push(s.qd);
            trace.qdd.push(s.qdd);
            trace.road_m.push(s.road_m);
            trace.actuator_n.push(s.actuator_n);
            trace.tire_force_n.push(s.tire_force_n);
            trace.suspension_travel_m.push(s.travel_m);
            trace.suspension_force_n.push(s.suspension_force_n);
        });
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
    /// Every value is the one [`SevenDofStepper::run`] gives at that sample, to the bit (one
    /// computation writes both).
    ///
    /// # Panics
    /// If `every` is 0.
    pub fn run_trace_every(
        &self,
        machine: &Machine,
        road: &dyn Fn(f64) -> RoadInputs,
        actuator: Option<ActuatorInputs<'_>>,
        initial: SevenDofState,
        n_steps: usize,
        every: usize,
    ) -> Trace {
        assert!(every > 0, "keep every n-th sample with n >= 1, found 0");
        let mut trace = Trace::with_capacity(machine, n_steps / every + 1);
        self.run_trace_into(&mut trace, machine, road, actuator, initial, n_steps, every);
        trace
    }

    /// As [`SevenDofStepper::run_trace_every`], into `trace`, whose buffers are cleared and reused.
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
        initial: SevenDofState,
        n_steps: usize,
        every: usize,
    ) {
        assert!(every > 0, "keep every n-th sample with n >= 1, found 0");
        let samples = n_steps / every + 1;
        macro_rules! each {
            ($($field:ident),*) => {$(trace.$field.clear(); trace.$field.reserve_exact(samples);)*};
        }
        each!(
            t_s,
            q,
            qd,
            qdd,
            road_m,
            deflection_m,
            tire_force_n,
            seat_accel_m_s2,
            wheels
        );
        trace.static_load_n = machine.tire_static_loads_n();
        let seat = machine.seat;
        self.for_each_sample(road, actuator, initial, n_steps, every, |s| {
            let body = |v: &[f64; 7]| [v[0], v[1], v[2]];
            let wheels = |v: &[f64; 7]| [v[3], v[4], v[5], v[6]];
            let qdd = body(&s.qdd);
            let z_w = wheels(&s.q);
            trace.t_s.push(s.t_s);
            trace.q.push(body(&s.q));
            trace.qd.push(body(&s.qd));
            trace.qdd.push(qdd);
            trace.road_m.push(s.road_m);
            trace.deflection_m.push(std::array::from_fn(|i| z_w[i] - s.road_m[i]));
            trace.tire_force_n.push(s.tire_force_n);
            trace.seat_accel_m_s2.push(seat.linear_accel_m_s2(qdd));
            trace.wheels.push(WheelSample {
                z_m: z_w,
                zd_m_s: wheels(&s.qd),
                zdd_m_s2: wheels(&s.qdd),
                travel_m: s.travel_m,
                suspension_force_n: s.suspension_force_n,
                actuator_n: s.actuator_n,
            });
        });
    }

    /// Steps `n_steps` from `initial` and hands every `every`-th sample (from the first) to `sink`:
    /// the one loop behind every writer. Plain arrays on the stack, one product of the step
    /// columns per step (measured ~2x faster than nalgebra's three products, which are not inlined).
    fn for_each_sample(
        &self,
        road: &dyn Fn(f64) -> RoadInputs,
        actuator: Option<ActuatorInputs<'_>>,
        initial: SevenDofState,
        n_steps: usize,
        every: usize,
        mut sink: impl FnMut(&Sample),
    ) {
        let (mut z, mut zd) = road(0.0);
        let mut x = [0.0; 14];
        x[..SEVEN_DOF].copy_from_slice(&initial.q);
        x[SEVEN_DOF..].copy_from_slice(&initial.qd);
        for (j, column) in self.g_columns.iter().enumerate() {
            for i in 0..SEVEN_DOF {
                x[SEVEN_DOF + i] -= column[i] * z[j];
            }
        }
        let mut next_sample = 0;
        for n in 0..=n_steps {
            let t = n as f64 * self.dt_s;
            let u = actuator.map_or([0.0; 4], |f| f(t));
            if n == next_sample {
                sink(&self.sample(t, &x, &z, &zd, &u));
                next_sample += every;
            }
            if n == n_steps {
                break;
            }
            let (z_next, zd_next) = road((n + 1) as f64 * self.dt_s);
            let mut input = [0.0; 26];
            input[..14].copy_from_slice(&x);
            input[14..18].copy_from_slice(&z);
            input[18..22].copy_from_slice(&z_next);
            input[22..].copy_from_slice(&u);
            let columns = if actuator.is_some() { 26 } else { 22 };
            let mut next = [0.0; 14];
            for (column, &a) in self.step_columns[..columns].iter().zip(&input) {
                for i in 0..14 {
                    next[i] += column[i] * a;
                }
            }
            x = next;
            z = z_next;
            zd = zd_next;
        }
    }

    #[inline]
    fn sample(&self, t_s: f64, x: &[f64; 14], z: &[f64; 4], zd: &[f64; 4], u: &[f64; 4]) -> Sample {
        let q: [f64; 7] = std::array::from_fn(|i| x[i]);
        let mut qd: [f64; 7] = std::array::from_fn(|i| x[SEVEN_DOF + i]);
        for (j, column) in self.g_columns.iter().enumerate() {
            for i in 0..SEVEN_DOF {
                qd[i] += column[i] * z[j];
            }
        }
        let rise = |v: &[f64; 7], w: usize| {
            let b = &self.wheel_rows[w];
            b[0] * v[0] + b[1] * v[1] + b[2] * v[2]
        };
        let mut tire = [0.0; 4];
        let mut travel = [0.0; 4];
        let mut suspension = [0.0; 4];
        // M q'' = -K q - C q' + Kr h + Cr h' + F u, written per corner (the same sums, structured:
        // measured ~2x faster than the dense 7x7 and 7x4 products): with the dynamic forces
        // P_w = -k_s s_w - c_s s_w' + u_w on corner w (upwards; -P_w on wheel w) and
        // T_w = -k d_w - c d_w' on wheel w, m z'' = sum P_w, J th'' = sum B_w^T P_w,
        // m_u z_w'' = T_w - P_w.
        let mut qdd = [0.0; 7];
        let mut generalized = [0.0; 3];
        for i in 0..4 {
            let (zw, zwd) = (q[WHEEL_OFFSET + i], qd[WHEEL_OFFSET + i]);
            let dynamic_tire = -self.k_n_m * (zw - z[i]) - self.c_n_s_m * (zwd - zd[i]);
            let (s, sd) = (rise(&q, i) - zw, rise(&qd, i) - zwd);
            let p = -self.k_s_n_m[i] * s - self.c_s_n_s_m[i] * sd + u[i];
            for (c, g) in generalized.iter_mut().enumerate() {
                *g += self.wheel_rows[i][c] * p;
            }
            qdd[WHEEL_OFFSET + i] = (dynamic_tire - p) * self.minv_wheel[i];
            tire[i] = self.tire_load_n[i] + dynamic_tire;
            travel[i] = s;
            suspension[i] = self.body_load_n[i] + p;
        }
        for c in 0..3 {
            qdd[c] = generalized[c] * self.minv_body[c];
        }
        Sample {
            t_s,
            q,
            qd,
            qdd,
            road_m: *z,
            actuator_n: *u,
            tire_force_n: tire,
            travel_m: travel,
            suspension_force_n: suspension,
        }
    }
}

/// One sample of the 7-DOF response, computed once for every writer (see [`SevenDofTrace`]'s
/// fields for the meanings).
struct Sample {
    t_s: f64,
    q: [f64; 7],
    qd: [f64; 7],
    qdd: [f64; 7],
    road_m: [f64; 4],
    actuator_n: [f64; 4],
    tire_force_n: [f64; 4],
    travel_m: [f64; 4],
    suspension_force_n: [f64; 4],
}

/// The exact 7-DOF response of `machine` on `suspension` driving over `terrain` (the road inputs of
/// [`road_inputs`]) with actuator forces `actuator` (none: passive), from `initial`, sampled every
/// `dt_s` for round(duration / dt) steps.
pub fn seven_dof_response(
    machine: &Machine,
    suspension: &ridecheck_machine::Suspension,
    terrain: &Terrain,
    actuator: Option<ActuatorInputs<'_>>,
    initial: SevenDofState,
    duration_s: f64,
    dt_s: f64,
) -> Result<SevenDofTrace, ModelError> {
    let stepper = SevenDofStepper::try_new(machine, &SevenDofMatrices::new(machine, suspension), dt_s)?;
    let inputs = road_inputs(machine, terrain);
    Ok(stepper.run(&inputs, actuator, initial, output_steps(duration_s, dt_s)))
}
