//! Exact response: the linear system of eq. (6) discretized exactly with the matrix exponential and a
//! first-order hold on the road inputs.

use nalgebra::{SMatrix, Vector3, Vector4};
use ridecheck_control::ActuatorTrace;
use ridecheck_machine::{InitialState, Machine, Seat, Terrain, Trace, Wheel};

use crate::bounds::{ModelError, check_exponential, check_matrices};
use crate::plant::{Matrices, Plant, Variant};
pub use hold::Hold;
use hold::Rates;

type Matrix6x4 = SMatrix<f64, 6, 4>;
type Matrix3x4 = SMatrix<f64, 3, 4>;

/// The road inputs at one time: (heights z_r in m, rates z_r' in m/s), in wheel order.
pub type RoadInputs = ([f64; 4], [f64; 4]);

/// The exact discrete-time system of one [`Matrices`] at one output step.
///
/// # State
/// The road rate z_r' enters eq. (6) through Cr z_r'. To discretize with a hold on z_r alone, the
/// state is x = (q, w) with w = q' - G z_r, G = M^-1 Cr. Then
/// ```text
/// q' = w + G z_r
/// w' = -M^-1 K q - M^-1 C w + (M^-1 Kr - M^-1 C G) z_r      i.e. x' = A x + Bz z_r
/// ```
/// with no derivative of the input, and M q'' = -C q' - K q + Kr z_r + Cr z_r' is recovered exactly.
///
/// # Discretization
/// First-order hold: between samples t_n and t_n+1 = t_n + h the road heights are taken linear,
/// z_r = z_n + (t - t_n)/h (z_n+1 - z_n). Then exactly (no truncation error for such an input)
/// ```text
/// x_n+1 = Phi x_n + Gamma1 z_n + Gamma2 (z_n+1 - z_n)
/// exp([[A h, Bz h, 0], [0, 0, I], [0, 0, 0]]) = [[Phi, Gamma1, Gamma2], [0, I, I], [0, 0, I]]
/// ```
/// (blocks 6, 4, 4: the block-triangular exponential of Van Loan (1978), "Computing integrals
/// involving the matrix exponential", IEEE Trans. Automat. Control 23(3), 395-404, applied to the
/// "triangle" first-order hold). The 14x14 exponential is nalgebra's `Matrix::exp`, the scaling and
/// squaring algorithm with Padé approximants of Al-Mohy & Higham (2009), "A new scaling and squaring
/// algorithm for the matrix exponential", SIAM J. Matrix Anal. Appl. 31(3), 970-989 (a port of
/// SciPy's `expm`); the tests check it against closed forms. For a road that is not piecewise linear
/// between samples (a sinusoid) the only error is that of the linear interpolation of z_r,
/// at most h^2/8 max|z_r''| on the input, and a kink between two samples (a bump edge) at most
/// h |jump of z_r'| / 4 over that one step (on the section-4 bump at h = 1e-4 s: ~1e-7 of the peak
/// response, 4x less at h/2; see the tests).
///
/// Everything here depends on h only: it is computed once, and each sample then costs one 6x6 and
/// two 6x4 matrix-vector products on the stack.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactStepper {
    /// Which variant the matrices are.
    pub variant: Variant,
    /// Phi, Gamma1 (the response at t_n+1 to a unit input held from t_n), Gamma2 (to a unit input
    /// ramping from 0 at t_n to 1 at t_n+1), G = M^-1 Cr (q' = w + G z_r) at the output step h;
    /// and Gu, the response at t_n+1 to a unit actuator force held from t_n (zero-order hold). The actuator
    /// of the paper's machine acts in parallel with each tire, between the body corner and the road
    /// (the limit of a massless wheel): +u_i on corner i is the generalized force F3 u, F3 = B^T
    /// (B's rows the corner rows b_i of eq. 2, [`Machine::corner_row`]; positive u pushes the
    /// corner up, as a compressed tire does). See [`Stepper::run_closed_loop_every`].
    pub hold: Hold<3, 6>,
    /// M^-1 K, M^-1 C, M^-1 Kr, M^-1 Cr and M^-1 F3 = M^-1 B^T (the actuator's part of q'').
    rates: Rates<3>,
    wheel: SMatrix<f64, 4, 3>,
    k_n_m: f64,
    c_n_s_m: f64,
    static_load_n: [f64; 4],
    seat: Seat,
}

impl ExactStepper {
    /// Discretizes `matrices` (built for `machine`) at the output step `dt_s`.
    ///
    /// # Panics
    /// Where [`ExactStepper::try_new`] returns an error: `dt_s` not finite and > 0, matrices beyond
    /// [`check_matrices`], or an exponential beyond [`check_exponential`].
    pub fn new(machine: &Machine, matrices: &Matrices, dt_s: f64) -> ExactStepper {
        Self::try_new(machine, matrices, dt_s).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Discretizes `matrices` (built for `machine`) at the output step `dt_s`, after checking the
    /// step, the matrices ([`check_matrices`]) and the exponential's argument
    /// ([`check_exponential`]): an error instead of a hang or a panic in the solver.
    pub fn try_new(machine: &Machine, matrices: &Matrices, dt_s: f64) -> Result<ExactStepper, ModelError> {
        let (aug, rates) = augmented(matrices, dt_s)?;
        let e = aug.exp();
        let gamma_u = actuator::actuator_input(&rates.minv_f, &aug, dt_s);
        Ok(ExactStepper {
            variant: matrices.variant,
            hold: Hold {
                dt_s,
                phi: e.fixed_view::<6, 6>(0, 0).into_owned(),
                gamma1: e.fixed_view::<6, 4>(0, 6).into_owned(),
                gamma2: e.fixed_view::<6, 4>(0, 10).into_owned(),
                gamma_u,
                g: rates.g,
            },
            rates,
            wheel: matrices.wheel,
            k_n_m: machine.k_n_m,
            c_n_s_m: machine.c_n_s_m,
            static_load_n: machine.static_loads_n(),
            seat: machine.seat,
        })
    }

    /// Runs `n_steps` steps from `initial` (given at t = 0 with the road at `inputs(0)`), keeping
    /// every `every`-th sample at t = n h (from the first; the last one is kept when `n_steps` is a
    /// multiple of `every`): the road is still interpolated every step h, while the trace holds
    /// n_steps / every + 1 samples. `inputs(t)` gives the road heights and rates at t; the heights
    /// drive the state, the rates only the outputs q'' and delta'.
    ///
    /// Per sample: q'' = M^-1 (-C q' - K q + Kr z_r + Cr z_r') (eq. 6), delta = B q - z_r (eq. 2) and
    /// tire force = static load - k delta - c delta' (eq. 4-5: the force of one tire on the machine);
    /// the seat's acceleration by the linearised kinematics of eq. (2)
    /// ([`Seat::linear_accel_m_s2`] of `machine.seat`).
    /// For [`Variant::PrintedEq7`] the motion comes from the printed matrices but the tire force is
    /// still -k delta - c delta' of eq. (2), the only per-tire force the paper defines.
    ///
    /// # Panics
    /// If `every` is 0.
    pub fn run_every(
        &self,
        machine: &Machine,
        inputs: &dyn Fn(f64) -> RoadInputs,
        initial: InitialState,
        n_steps: usize,
        every: usize,
    ) -> Trace {
        assert!(every > 0, "keep every n-th sample with n >= 1, found 0");
        let mut trace = Trace::with_capacity(machine, n_steps / every + 1);
        self.drive(&mut trace, None, inputs, None, initial, n_steps, every);
        trace
    }

    /// As [`ExactStepper::run_every`] with every sample, but into `trace`, whose buffers are
    /// cleared and reused (so repeated runs of the same length allocate nothing and touch no fresh
    /// memory).
    pub fn run_into(
        &self,
        trace: &mut Trace,
        inputs: &dyn Fn(f64) -> RoadInputs,
        initial: InitialState,
        n_steps: usize,
    ) {
        self.drive(trace, None, inputs, None, initial, n_steps, 1);
    }

    /// The one loop behind every run: steps from `initial`, the forces of each step `law(n, t, q,
    /// q', z_r, z_r')` at its start (none: passive, and no actuator term at all), every `every`-th
    /// sample into `trace` (and `actuators`).
    #[allow(clippy::too_many_arguments)]
    fn drive(
        &self,
        trace: &mut Trace,
        mut actuators: Option<&mut ActuatorTrace>,
        inputs: &dyn Fn(f64) -> RoadInputs,
        law: Option<&mut Law<'_>>,
        initial: InitialState,
        n_steps: usize,
        every: usize,
    ) {
        prepare_trace(trace, self.static_load_n, n_steps / every + 1, false);
        let sink = |t: f64,
                    q: &Vector3<f64>,
                    qd: &Vector3<f64>,
                    z: &Vector4<f64>,
                    zd: &Vector4<f64>,
                    u: Option<&Vector4<f64>>| {
            if let (Some(a), Some(u)) = (actuators.as_mut(), u) {
                a.push((*u).into(), (self.wheel * qd - zd).into());
            }
            // A force of exactly zero adds nothing (the passive controller gives the open loop).
            self.push_sample(trace, t, q, qd, z, zd, u.filter(|u| **u != Vector4::zeros()));
        };
        self.hold
            .run(inputs, &initial.q, &initial.qd, law, n_steps, every, sink);
    }

    #[allow(clippy::too_many_arguments)]
    fn push_sample(
        &self,
        trace: &mut Trace,
        t_s: f64,
        q: &Vector3<f64>,
        qd: &Vector3<f64>,
        z: &Vector4<f64>,
        zd: &Vector4<f64>,
        u: Option<&Vector4<f64>>,
    ) {
        // Structured small products: measured ~3x faster here than one dense 14x14 output matrix.
        // Eq. (6): q'' = M^-1 (-K q - C q' + Kr z_r + Cr z_r').
        let r = &self.rates;
        let mut qdd = r.minv_kr * z + r.g * zd - r.minv_k * q - r.minv_c * qd;
        // The actuator in parallel with the tires: + M^-1 B^T u.
        if let Some(u) = u {
            qdd += r.minv_f * u;
        }
        // Eq. (2): delta = B q - z_r; eq. (4)-(5): dynamic force -k delta - c delta'.
        let delta = self.wheel * q - z;
        let delta_d = self.wheel * qd - zd;
        trace.t_s.push(t_s);
        trace.q.push((*q).into());
        trace.qd.push((*qd).into());
        trace.qdd.push(qdd.into());
        // The seat: the linearised kinematics of eq. (2).
        trace.seat_accel_m_s2.push(self.seat.linear_accel_m_s2(qdd.into()));
        trace.road_m.push((*z).into());
        trace.deflection_m.push(delta.into());
        trace
            .tire_force_n
            .push([0, 1, 2, 3].map(|i| self.static_load_n[i] - self.k_n_m * delta[i] - self.c_n_s_m * delta_d[i]));
    }
}

/// Clears `trace` and reserves `samples` in every buffer (the wheels' only `with_wheels`), the
/// static tire loads `static_load_n`: the trace of either plant, its buffers reused.
fn prepare_trace(trace: &mut Trace, static_load_n: [f64; 4], samples: usize, with_wheels: bool) {
    macro_rules! each {
        ($($field:ident),*) => {$(trace.$field.clear(); trace.$field.reserve_exact(samples);)*};
    }
    each!(t_s, q, qd, qdd, road_m, deflection_m, tire_force_n, seat_accel_m_s2);
    trace.wheels.clear();
    if with_wheels {
        trace.wheels.reserve_exact(samples);
    }
    trace.static_load_n = static_load_n;
}

/// The forces of a closed-loop step from its start: `law(n, t, q, q', z_r, z_r')`.
type Law<'a> = hold::Law<'a, 3>;

/// The 14x14 argument of the step's exponential (see [`ExactStepper`]) and the products it is built
/// from, after [`check_matrices`] and [`check_exponential`].
fn augmented(matrices: &Matrices, dt_s: f64) -> Result<(SMatrix<f64, 14, 14>, Rates<3>), ModelError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(ModelError::Step { dt_s });
    }
    check_matrices(matrices)?;
    let rates = Rates::of(matrices);
    let aug = rates.augmented::<14>(dt_s, 10);
    check_exponential(&aug, dt_s)?;
    Ok((aug, rates))
}

/// Checks what [`ExactStepper::try_new`] checks, without computing the exponential: whether the
/// model of `matrices` can be stepped exactly at `dt_s` (a few small products).
pub fn check_step(matrices: &Matrices, dt_s: f64) -> Result<(), ModelError> {
    augmented(matrices, dt_s).map(|_| ())
}

/// Checks whether `machine`'s own model of `variant` can be stepped exactly at `dt_s`, as
/// [`try_response_every`] will step it: [`check_step`] on the 3-DOF matrices of the paper's
/// machine; on a machine with an axle suspension the 7-DOF step ([`WheeledStepper::try_new`],
/// whose 26x26 exponential takes ~0.05 ms) and [`ModelError::PrintedWheeled`] for the printed
/// variant.
pub fn check_machine_step(machine: &Machine, variant: Variant, dt_s: f64) -> Result<(), ModelError> {
    Stepper::check(machine, &Plant::new(machine, variant)?, dt_s)
}

/// Number of output steps for `duration_s` at `dt_s`: round(duration / dt), so the samples are
/// t = n dt for n = 0..=steps and the last one is within dt/2 of `duration_s`.
///
/// # Panics
/// If `duration_s` is not finite and >= 0, or `dt_s` not finite and > 0.
pub fn output_steps(duration_s: f64, dt_s: f64) -> usize {
    assert!(
        duration_s.is_finite() && duration_s >= 0.0,
        "duration must be finite and >= 0, found {duration_s} s"
    );
    assert!(
        dt_s.is_finite() && dt_s > 0.0,
        "output step must be finite and > 0, found {dt_s} s"
    );
    (duration_s / dt_s).round() as usize
}

/// Exact response of `variant` for `machine` to road inputs given as a function of time
/// (`inputs(t)` = (heights z_r m, rates z_r' m/s) in wheel order), from `initial` at t = 0, sampled at
/// t = n dt for n = 0..=round(duration / dt). See [`ExactStepper`] for the method; a machine with an
/// axle suspension gets the 7-DOF response ([`try_response_with_inputs_every`]).
///
/// # Panics
/// If `duration_s` is not finite and >= 0, or `dt_s` not finite and > 0, or where
/// [`try_response_with_inputs_every`] returns an error.
pub fn response_with_inputs(
    machine: &Machine,
    variant: Variant,
    inputs: &dyn Fn(f64) -> RoadInputs,
    initial: InitialState,
    duration_s: f64,
    dt_s: f64,
) -> Trace {
    let steps = output_steps(duration_s, dt_s);
    try_response_with_inputs_every(machine, variant, inputs, initial, steps, dt_s, 1).unwrap_or_else(|e| panic!("{e}"))
}

/// The exact response of `machine` to `inputs` over `n_steps` steps of `dt_s` from `initial`,
/// keeping every `every`-th sample (0 is taken as 1), for either kind of machine:
/// - the paper's machine (no `suspension`): the 3-DOF model of `variant` ([`ExactStepper`]);
/// - a machine with an axle suspension: the exact 7-DOF response
///   ([`WheeledStepper::run_trace_every`], passive: no actuator force) as the same [`Trace`], its
///   `wheels` filled. The initial state is the body's q(0), q'(0) and the wheels' z_w(0), z_w'(0)
///   from `initial` (zero: at rest at their static position; [`WheeledState::from_body`]), the road at its
///   t = 0 height (the twin's convention too). `variant` must be [`Variant::Derived`]: the
///   paper prints only its 3-DOF system, and reading its printed coefficients into the 7-DOF
///   model's tire rows would be a model the paper never wrote ([`ModelError::PrintedWheeled`]).
pub fn try_response_with_inputs_every(
    machine: &Machine,
    variant: Variant,
    inputs: &dyn Fn(f64) -> RoadInputs,
    initial: InitialState,
    n_steps: usize,
    dt_s: f64,
    every: usize,
) -> Result<Trace, ModelError> {
    let every = every.max(1);
    let plant = Plant::new(machine, variant)?;
    Ok(Stepper::try_new(machine, &plant, dt_s)?.run_every(machine, inputs, initial, n_steps, every))
}

/// Exact response of `variant` for `machine` on `terrain` from `initial`, sampled every
/// `output_dt_s` for `duration_s` (matrix exponential, first-order hold on the road inputs).
///
/// The road inputs are `terrain.wheel_heights_m` and `terrain.wheel_rates_m_s` at the sample times
/// (see [`response_with_inputs`] and [`ExactStepper`]); a machine with an axle suspension gets the
/// 7-DOF response ([`try_response_with_inputs_every`]).
///
/// # Panics
/// If `duration_s` is not finite and >= 0, or `output_dt_s` not finite and > 0.
pub fn response(
    machine: &Machine,
    variant: Variant,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    output_dt_s: f64,
) -> Trace {
    let inputs = road_inputs(machine, terrain);
    response_with_inputs(machine, variant, &inputs, initial, duration_s, output_dt_s)
}

/// The exact response of [`response`] computed at the step `dt_s` and kept every `every`-th
/// sample (t = n every dt), thinned while stepping ([`ExactStepper::run_every`]): the samples are
/// those of the full response at those times, and memory holds only the kept ones. Checks the
/// inputs first ([`ExactStepper::try_new`]): an error, never a hang or a panic in the solvers.
///
/// A machine with an axle suspension (`machine.suspension`) gets the exact 7-DOF response in the
/// same [`Trace`] (see [`try_response_with_inputs_every`] for its contents, initial state and
/// variant).
pub fn try_response_every(
    machine: &Machine,
    variant: Variant,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    dt_s: f64,
    every: usize,
) -> Result<Trace, ModelError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(ModelError::Step { dt_s });
    }
    let steps = output_steps(duration_s, dt_s);
    let inputs = road_inputs(machine, terrain);
    try_response_with_inputs_every(machine, variant, &inputs, initial, steps, dt_s, every)
}

/// The road inputs of `machine` on `terrain` as a function of time: the same values as
/// (`terrain.wheel_heights_m(machine, t)`, `terrain.wheel_rates_m_s(machine, t)`), with the wheel
/// positions at t = 0 computed once (wheel w is at (x_w + v t, y_w); a test checks the equality).
///
/// On a [`Terrain::Profile`] each wheel's track is chosen once and its height and slope come from
/// one cell lookup ([`ridecheck_machine::RoadProfile::track_height_and_slope`], which
/// `RoadProfile::height_m` and `RoadProfile::slope` use too, so the values are identical): 4 lookups per time instead of 8 through the terrain's dispatch, measured
/// ~4x faster on a 60 s random road at 1e-4 s.
pub fn road_inputs<'a>(machine: &Machine, terrain: &'a Terrain) -> impl Fn(f64) -> RoadInputs + 'a {
    let points = Wheel::ALL.map(|w| Terrain::wheel_point_m(machine, w, 0.0));
    let v = machine.speed_m_s;
    let tracks = match terrain {
        // On the centre line (y = 0) a profile averages its tracks: the general path below.
        Terrain::Profile(p) if points.iter().all(|&(_, y)| y != 0.0) => Some(
            points
                .map(|(_, y)| p.track_at(y).expect("off the centre line"))
                .map(|t| (&**p, t)),
        ),
        _ => None,
    };
    move |t: f64| match &tracks {
        Some(tracks) => {
            let mut heights = [0.0; 4];
            let mut rates = [0.0; 4];
            for (i, (&(profile, track), &(x, _))) in tracks.iter().zip(&points).enumerate() {
                let (h, slope) = profile.track_height_and_slope(track, x + v * t);
                heights[i] = h;
                rates[i] = v * slope;
            }
            (heights, rates)
        }
        None => {
            let heights = points.map(|(x, y)| terrain.height_m(x + v * t, y));
            let rates = points.map(|(x, y)| v * terrain.slope(x + v * t, y));
            (heights, rates)
        }
    }
}

mod actuator;
mod closed_loop;
mod hold;
mod stepper;
#[cfg(test)]
mod tests;
mod wheels;

pub use closed_loop::try_closed_loop_response_every;
pub use stepper::Stepper;
pub use wheels::{ActuatorInputs, WheeledState, WheeledStepper};
