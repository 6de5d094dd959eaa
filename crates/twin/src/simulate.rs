//! A whole run: [`simulate`] builds the [`Twin`], steps it for the duration and collects the
//! samples into the same [`Trace`] the analytic model produces (q'' by central differences of q'
//! over the two steps around each sample; the seat's acceleration by the same differences of its
//! world velocity, in the body's axes), with the [`Scene`] and the heightfield for 3-D views,
//! and the crests of q, q'' and the tire forces over every step ([`TraceCrests`]), which the trace
//! (every `sample_every`-th step) would miss.

use ridecheck_machine::{
    BodyPose, HeightGrid, InitialState, Machine, Scene, Terrain, Trace, TraceCrestTracker, TraceCrests,
};

use crate::config::TwinConfig;
use crate::error::TwinError;
use crate::field::FieldError;
use crate::world::Twin;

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
/// The seat's acceleration (`Trace::seat_accel_m_s2`) is its exact rigid-body kinematics: the
/// seat point's world velocity v_c + omega x (R r) ([`TwinSample::seat_velocity_m_s`]) differenced
/// like q' for q'' (central over the two steps around the sample, forward at the first sample,
/// backward at the last), then turned into the body's axes by R^T of the pose at that sample. These
/// are kinematic accelerations: the component of gravity that a tilted accelerometer would also
/// sense (g sin th) is not included.
///
/// [`TwinSample::seat_velocity_m_s`]: crate::TwinSample::seat_velocity_m_s
pub fn simulate(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<TwinRun, TwinError> {
    let mut twin = Twin::new(machine, terrain, initial, duration_s, config)?;
    let n_steps = twin.n_steps();
    let every = config.sample_every;
    let dt = config.dt_s;
    let capacity = n_steps / every + 1;
    let mut trace = Trace::with_capacity(machine, capacity);
    let mut scene = Scene {
        chassis: Vec::with_capacity(capacity),
        corners_m: Vec::with_capacity(capacity),
        tire_points_m: Vec::with_capacity(capacity),
        wheels_m: Vec::new(),
    };
    // q'' by central differences needs q' one step before and after each sample.
    let mut qd_prev: Option<[f64; 3]> = None;
    let mut pending: Option<(usize, Option<[f64; 3]>, [f64; 3])> = None;
    // The same for the seat's world velocity, with the pose of the pending sample.
    let mut seat_v_prev: Option<[f64; 3]> = None;
    let mut seat_pending: Option<(Option<[f64; 3]>, [f64; 3], BodyPose)> = None;
    let diff = |a: [f64; 3], b: [f64; 3], span_s: f64| [0, 1, 2].map(|j| (a[j] - b[j]) / span_s);
    let mut crests = TraceCrestTracker::default();
    // q' two steps back, for q'' by central differences at every step (as the trace's samples).
    let mut qd_prev2: Option<[f64; 3]> = None;
    for n in 0..=n_steps {
        if n > 0 {
            twin.step();
        }
        let s = twin.sample();
        crests.push_state(s.t_s, s.q, s.tire_force_n);
        if let Some(b) = qd_prev {
            // q'' of the step before: central, or forward at the first step.
            let qdd = match qd_prev2 {
                Some(bb) => diff(s.qd, bb, 2.0 * dt),
                None => diff(s.qd, b, dt),
            };
            crests.push_qdd(s.t_s - dt, qdd);
        }
        if n == n_steps {
            // The last step: backward, as the trace's last sample.
            let qdd = qd_prev.map_or([0.0; 3], |b| diff(s.qd, b, dt));
            crests.push_qdd(s.t_s, qdd);
        }
        if let Some((idx, before, at)) = pending.take() {
            trace.qdd[idx] = match before {
                Some(b) => diff(s.qd, b, 2.0 * dt),
                None => diff(s.qd, at, dt),
            };
            if let Some((before, at, pose)) = seat_pending.take() {
                let world = match before {
                    Some(b) => diff(s.seat_velocity_m_s, b, 2.0 * dt),
                    None => diff(s.seat_velocity_m_s, at, dt),
                };
                trace.seat_accel_m_s2[idx] = pose.rotate_inverse(world);
            }
        }
        if n % every == 0 {
            let idx = trace.t_s.len();
            trace.t_s.push(s.t_s);
            trace.q.push(s.q);
            trace.qd.push(s.qd);
            trace.qdd.push(match qd_prev {
                Some(b) => diff(s.qd, b, dt),
                None => [0.0; 3],
            });
            trace.road_m.push(s.road_m);
            trace.deflection_m.push(s.deflection_m);
            trace.tire_force_n.push(s.tire_force_n);
            trace.seat_accel_m_s2.push(match seat_v_prev {
                Some(b) => s.chassis.rotate_inverse(diff(s.seat_velocity_m_s, b, dt)),
                None => [0.0; 3],
            });
            scene.chassis.push(s.chassis);
            scene.corners_m.push(s.corners_m);
            scene.tire_points_m.push(s.tire_points_m);
            if n < n_steps {
                pending = Some((idx, qd_prev, s.qd));
                seat_pending = Some((seat_v_prev, s.seat_velocity_m_s, s.chassis));
            }
        }
        qd_prev2 = qd_prev;
        qd_prev = Some(s.qd);
        seat_v_prev = Some(s.seat_velocity_m_s);
    }
    Ok(TwinRun {
        trace,
        scene,
        heightfield: twin.field().grid().clone(),
        field_error: twin.field_error(),
        crests: crests.finish(),
    })
}
