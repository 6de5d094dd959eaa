//! A whole run: [`simulate`] builds the world of the machine ([`Twin`], with wheels on an axle
//! suspension when the machine has one), steps it for the duration and collects the samples into
//! the same [`Trace`] the analytic model produces (q'' by central differences of q' over the two
//! steps around each sample; the seat's acceleration by the same differences of its world
//! velocity, in the body's axes; the wheels' z'' the same way), with the [`Scene`] and the
//! heightfield for 3-D views, and the crests of q, q'' and the tire forces over every step
//! ([`TraceCrests`]), which the trace (every `sample_every`-th step) would miss. One loop
//! ([`collect`]) serves every run, open or closed loop, through the one [`Driver`];
//! [`simulate_driven`] holds actuator forces given as a function of time, [`simulate_closed_loop`]
//! computes them from a controller.

use ridecheck_control::{ActuatorTrace, Controller};
use ridecheck_machine::{
    BodyPose, HeightGrid, InitialState, Machine, Scene, Terrain, Trace, TraceCrestTracker, TraceCrests, WheelSample,
};

use crate::closed_loop::{Actuator, Driver};
use crate::config::TwinConfig;
use crate::error::TwinError;
use crate::field::FieldError;
use crate::world::TwinSample;

/// The result of a twin run.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinRun {
    /// The response, in the same form as the analytic model's.
    pub trace: Trace,
    /// Poses for 3-D views, sampled like `trace`.
    pub scene: Scene,
    /// The heightfield the world held.
    pub heightfield: HeightGrid,
    /// Field error along the wheel paths.
    pub field_error: FieldError,
    /// Extremes of q, q'' (the same central differences as the trace) and the tire forces over every
    /// step of the run, each refined by the parabola through its step and the two around it: off
    /// the crest of the stepped motion by about (p dt)^4 / 24 (4e-9 for p = 200 rad/s at 1e-4 s),
    /// where the output samples 1 ms apart would miss it by up to (p h)^2 / 8 = 0.5 %.
    pub crests: TraceCrests,
}

/// Runs the twin for `duration_s` from `initial` (about static equilibrium).
///
/// A machine with an axle suspension (`machine.suspension`) runs with four wheels on suspension
/// joints and gives the same trace, in the terms `Trace` defines for such a machine: q, q', q''
/// are the body's; `road_m`, `deflection_m` (z_w - road) and `tire_force_n` (the tire's total
/// force on its wheel) belong to the tire under each wheel; `trace.wheels` holds the wheels and
/// `scene.wheels_m` their centres. Its initial state is the body's and the wheels' of `initial`
/// (by default every wheel at rest in its static position), as the analytic model reads an
/// [`InitialState`].
///
/// The seat's acceleration (`Trace::seat_accel_m_s2`) is its exact rigid-body kinematics: the
/// seat point's world velocity v_c + omega x (R r) ([`TwinSample::seat_velocity_m_s`]) differenced
/// like q' for q'' (central over the two steps around the sample, forward at the first sample,
/// backward at the last), then turned into the body's axes by R^T of the pose at that sample. These
/// are kinematic accelerations: the component of gravity that a tilted accelerometer would also
/// sense (g sin th) is not included.
///
/// [`TwinSample::seat_velocity_m_s`]: crate::world::TwinSample::seat_velocity_m_s
/// [`Twin`]: crate::world::Twin
pub fn simulate(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<TwinRun, TwinError> {
    simulate_driven(machine, terrain, initial, duration_s, config, None)
}

/// As [`simulate`], with actuator forces `actuator(t)` (none: passive) held over each step at their
/// value at its start (see [`Twin::set_actuator_n`](crate::world::Twin::set_actuator_n) for where they act
/// on each machine).
pub fn simulate_driven(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
    actuator: Option<Actuator<'_>>,
) -> Result<TwinRun, TwinError> {
    let mut driver = Driver::open(machine, terrain, initial, duration_s, config, actuator)?;
    collect(&mut driver, machine, config)
}

/// The closed loop on either machine: runs the twin of `machine` over `terrain` for `duration_s`
/// from `initial` as [`simulate`] does (the same [`TwinRun`]: trace, scene, heightfield, crests;
/// linear or unilateral tires, `config.tires`), with the actuator forces
/// `controller.force_n(sensed)` computed from the twin's own sampled state (never the analytic
/// model's) at the start of every control period `control_dt_s` and held over it (zero-order hold).
/// - A machine with an axle suspension: the actuator between body corner i and wheel i, sensed by
///   [`Sensed::from_state`](ridecheck_control::Sensed::from_state) of the body and the wheels.
/// - The paper's machine (no suspension): the actuator in parallel with tire i between the chassis
///   corner and the road (the limit of a massless wheel), +u_i along world z at the corner where
///   tire joint i attaches; sensed with the road's heights and rates under the wheels standing for
///   the wheels (`Sensed::from_body_state`; B's rows the corner rows of eq. 2,
///   [`Machine::corner_row`]).
///
/// The first forces drive the trial step of a compensated world's constructor, so they come from
/// `initial` and the road at t = 0 (`terrain.wheel_heights_m`, `wheel_rates_m_s`). The passive
/// controller gives exactly `simulate`'s run. The [`ActuatorTrace`] holds the samples of the trace
/// (every `config.sample_every`-th step): the force held from each on and the actuator's extension
/// rate (with wheels the suspension travel rate b_i . q' - z_w'; without, the twin's tire
/// deflection rate delta_i'). A control period that is not a whole number (>= 1) of steps
/// `config.dt_s` ([`ridecheck_machine::control_every`]) is refused as
/// [`TwinError::InvalidConfig`] naming `control_dt_s`.
pub fn simulate_closed_loop(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
    controller: &mut dyn Controller,
    control_dt_s: f64,
) -> Result<(TwinRun, ActuatorTrace), TwinError> {
    let mut driver = Driver::closed(machine, terrain, initial, duration_s, config, controller, control_dt_s)?;
    let run = collect(&mut driver, machine, config)?;
    Ok((run, driver.into_actuators()))
}

/// The rates that are differenced for the accelerations: q' (3), the seat's world velocity (3),
/// the wheels' z' (4, zero without wheels).
const RATES: usize = 10;

/// The differenced rates of one step ([`rates`]).
type Rates = [f64; RATES];

/// A sample waiting for the next step: its index, the rates one step before it (none at the
/// first) and at it, its pose.
type Pending = (usize, Option<Rates>, Rates, BodyPose);

fn rates(s: &TwinSample) -> [f64; RATES] {
    let zd = s.wheels.map_or([0.0; 4], |w| w.zd_m_s);
    [
        s.qd[0],
        s.qd[1],
        s.qd[2],
        s.seat_velocity_m_s[0],
        s.seat_velocity_m_s[1],
        s.seat_velocity_m_s[2],
        zd[0],
        zd[1],
        zd[2],
        zd[3],
    ]
}

fn diff(a: [f64; RATES], b: [f64; RATES], span_s: f64) -> [f64; RATES] {
    std::array::from_fn(|j| (a[j] - b[j]) / span_s)
}

fn body(d: &[f64; RATES]) -> [f64; 3] {
    [d[0], d[1], d[2]]
}

/// Writes the accelerations `d` (the differences of [`rates`]) of sample `idx`, whose pose is `pose`.
fn set_accelerations(trace: &mut Trace, idx: usize, d: [f64; RATES], pose: &BodyPose) {
    trace.qdd[idx] = body(&d);
    trace.seat_accel_m_s2[idx] = pose.rotate_inverse([d[3], d[4], d[5]]);
    if let Some(w) = trace.wheels.get_mut(idx) {
        w.zdd_m_s2 = [d[6], d[7], d[8], d[9]];
    }
}

/// The sampler: steps the driver's world through its run and collects the trace, the scene, the
/// field and the crests.
fn collect(driver: &mut Driver<'_>, machine: &Machine, config: &TwinConfig) -> Result<TwinRun, TwinError> {
    let n_steps = driver.twin.n_steps();
    let every = config.sample_every;
    let dt = config.dt_s;
    let capacity = n_steps / every + 1;
    let mut trace = Trace::with_capacity(machine, capacity);
    let has_wheels = machine.suspension.is_some();
    let mut scene = Scene {
        chassis: Vec::with_capacity(capacity),
        corners_m: Vec::with_capacity(capacity),
        tire_points_m: Vec::with_capacity(capacity),
        wheels_m: Vec::with_capacity(if has_wheels { capacity } else { 0 }),
    };
    let mut crests = TraceCrestTracker::default();
    // The rates one and two steps back: the accelerations by central differences need the rates one
    // step before and after each sample (the trace's samples and every step for the crests).
    let mut prev: Option<[f64; RATES]> = None;
    let mut prev2: Option<[f64; RATES]> = None;
    let mut pending: Option<Pending> = None;
    for n in 0..=n_steps {
        if n > 0 {
            driver.twin.step();
        }
        driver.before_sample(n)?;
        let s = driver.twin.sample();
        let r = rates(&s);
        crests.push_state(s.t_s, s.q, s.tire_force_n);
        if let Some(b) = prev {
            // q'' of the step before: central, or forward at the first step.
            let d = match prev2 {
                Some(bb) => diff(r, bb, 2.0 * dt),
                None => diff(r, b, dt),
            };
            crests.push_qdd(s.t_s - dt, body(&d));
        }
        if n == n_steps {
            // The last step: backward, as the trace's last sample.
            let d = prev.map_or([0.0; RATES], |b| diff(r, b, dt));
            crests.push_qdd(s.t_s, body(&d));
        }
        if let Some((idx, before, at, pose)) = pending.take() {
            let d = match before {
                Some(b) => diff(r, b, 2.0 * dt),
                None => diff(r, at, dt),
            };
            set_accelerations(&mut trace, idx, d, &pose);
        }
        if n % every == 0 {
            let idx = trace.t_s.len();
            trace.t_s.push(s.t_s);
            trace.q.push(s.q);
            trace.qd.push(s.qd);
            trace.qdd.push([0.0; 3]);
            trace.road_m.push(s.road_m);
            trace.deflection_m.push(s.deflection_m);
            trace.tire_force_n.push(s.tire_force_n);
            trace.seat_accel_m_s2.push([0.0; 3]);
            if let Some(w) = &s.wheels {
                trace.wheels.push(WheelSample {
                    z_m: w.z_m,
                    zd_m_s: w.zd_m_s,
                    zdd_m_s2: [0.0; 4],
                    travel_m: w.travel_m,
                    suspension_force_n: w.suspension_force_n,
                    actuator_n: w.actuator_n,
                });
                scene.wheels_m.push(w.centres_m);
            }
            // Backward at the last sample, zero at the first (overwritten by the central
            // difference when the next step comes).
            if let Some(b) = prev {
                set_accelerations(&mut trace, idx, diff(r, b, dt), &s.chassis);
            }
            scene.chassis.push(s.chassis);
            scene.corners_m.push(s.corners_m);
            scene.tire_points_m.push(s.tire_points_m);
            if n < n_steps {
                pending = Some((idx, prev, r, s.chassis));
            }
            driver.keep(&s);
        }
        prev2 = prev;
        prev = Some(r);
    }
    Ok(TwinRun {
        trace,
        scene,
        heightfield: driver.twin.field().grid().clone(),
        field_error: driver.twin.field_error(),
        crests: crests.finish(),
    })
}
