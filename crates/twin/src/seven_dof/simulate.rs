//! A whole 7-DOF run: [`run_seven_dof`] collects it into the general [`TwinRun`] by the one loop of
//! [`simulate`](crate::simulate) (`collect`), and [`simulate_seven_dof`] gives the same run as a
//! [`SevenDofTrace`].

use ridecheck_machine::{Controller, Machine, Sensed, SevenDofTrace, Terrain, Wheel, control_every};

use super::world::SevenDofTwin;
use super::{Actuator, SevenDofInitial};
use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::field::{FieldError, RoadField};
use crate::simulate::{SteppedWorld, TwinRun, WheelRead, collect};
use crate::world::TwinSample;

/// How the actuator forces of a run are set.
enum Law<'a> {
    /// Forces as a function of time (none: passive).
    Open(Option<Actuator<'a>>),
    /// A controller on the twin's sensed state, every `every` steps, its forces held in between.
    Feedback {
        controller: &'a mut dyn Controller,
        every: usize,
        rows: [[f64; 3]; 4],
        held: [f64; 4],
        /// Boxed: the open-loop variant is small.
        sensor: Box<ridecheck_machine::AccelerationSensor>,
    },
}

/// The 7-DOF world with its actuator law, as `collect` steps it.
struct Driven<'a> {
    twin: SevenDofTwin,
    law: Law<'a>,
}

impl Driven<'_> {
    /// The forces to hold over step n (from t = n dt).
    fn force(&mut self, n: usize) -> [f64; 4] {
        let t_s = n as f64 * self.twin.config.dt_s;
        match &mut self.law {
            Law::Open(actuator) => actuator.map_or([0.0; 4], |f| f(t_s)),
            Law::Feedback {
                controller,
                every,
                rows,
                held,
                sensor,
            } => {
                if sensor.wants(n) {
                    let s = self.twin.sample();
                    let qdd = sensor.observe(n, &s.qd);
                    // Step 0's forces were computed when the world was built (its trial step).
                    if n > 0 && n.is_multiple_of(*every) {
                        let sensed =
                            Sensed::from_state(t_s, &s.q, &s.qd, &s.road_m, rows).with_accelerations(qdd, rows);
                        *held = controller.force_n(&sensed);
                    }
                }
                *held
            }
        }
    }
}

impl SteppedWorld for Driven<'_> {
    fn n_steps(&self) -> usize {
        self.twin.n_steps()
    }
    fn step(&mut self) {
        self.twin.step();
    }
    fn before_sample(&mut self, n: usize) -> Result<(), TwinError> {
        let t_s = n as f64 * self.twin.config.dt_s;
        let u = self.force(n);
        if u.iter().any(|x| !x.is_finite()) {
            return Err(invalid(
                "actuator",
                format!("forces must be finite, found {u:?} at t = {t_s} s"),
            ));
        }
        self.twin.set_actuator_n(u);
        Ok(())
    }
    fn read(&self) -> (TwinSample, Option<WheelRead>) {
        let (body, wheels) = self.twin.sample().split(&self.twin.machine);
        (body, Some(wheels))
    }
    fn field(&self) -> &RoadField {
        self.twin.field()
    }
    fn field_error(&self) -> FieldError {
        self.twin.field_error()
    }
}

/// Runs the 7-DOF twin of `machine` (which must have a suspension) over `terrain` for `duration_s`
/// from `initial`, with actuator forces `actuator(t)` (none: passive) held over each step at their
/// value at its start, and collects it as [`simulate`](crate::simulate) does.
pub(crate) fn run_seven_dof(
    machine: &Machine,
    terrain: &Terrain,
    initial: SevenDofInitial,
    duration_s: f64,
    config: &TwinConfig,
    actuator: Option<Actuator<'_>>,
) -> Result<TwinRun, TwinError> {
    let u0 = actuator.map_or([0.0; 4], |f| f(0.0));
    let twin = SevenDofTwin::new(machine, terrain, initial, duration_s, config, u0)?;
    let mut world = Driven {
        twin,
        law: Law::Open(actuator),
    };
    collect(&mut world, machine, config)
}

/// The closed loop: runs the 7-DOF twin as [`simulate_seven_dof`] does, with the actuator forces
/// `controller.force_n(sensed)` computed from the twin's own sampled state (its q, q' as
/// [`SevenDofTwin::sample`] reads them: what sensors on the machine give, never the analytic
/// model's state) at the start of every control period `control_dt_s` and held over it (zero-order
/// hold). The period must be a whole number (>= 1) of steps `config.dt_s`
/// ([`ridecheck_machine::control_every`]); else the run is refused naming `control_dt_s`.
pub fn simulate_seven_dof_closed_loop(
    machine: &Machine,
    terrain: &Terrain,
    initial: SevenDofInitial,
    duration_s: f64,
    config: &TwinConfig,
    controller: &mut dyn Controller,
    control_dt_s: f64,
) -> Result<SevenDofTrace, TwinError> {
    let every = control_every(control_dt_s, config.dt_s).map_err(|why| invalid("control_dt_s", why.to_string()))?;
    let run = run_seven_dof_closed_loop(machine, terrain, initial, duration_s, config, controller, every)?;
    Ok(seven_dof_trace(&run.trace))
}

/// The closed loop of [`simulate_seven_dof_closed_loop`] with its control period as `every` steps
/// (>= 1), collected as [`simulate`](crate::simulate) does.
pub(crate) fn run_seven_dof_closed_loop(
    machine: &Machine,
    terrain: &Terrain,
    initial: SevenDofInitial,
    duration_s: f64,
    config: &TwinConfig,
    controller: &mut dyn Controller,
    every: usize,
) -> Result<TwinRun, TwinError> {
    let rows = Wheel::ALL.map(|w| machine.corner_row(w));
    // The first forces drive the world's trial step (`SevenDofTwin::new`), so they come from the
    // initial state and the road under the wheels at t = 0, before the world exists.
    let road0 = terrain.wheel_heights_m(machine, 0.0);
    let held = controller.force_n(&Sensed::from_state(0.0, &initial.q, &initial.qd, &road0, &rows));
    let twin = SevenDofTwin::new(machine, terrain, initial, duration_s, config, held)?;
    let mut world = Driven {
        twin,
        law: Law::Feedback {
            controller,
            every,
            rows,
            held,
            sensor: Box::new(ridecheck_machine::AccelerationSensor::new(every, config.dt_s)),
        },
    };
    collect(&mut world, machine, config)
}

/// Runs the 7-DOF twin of `machine` (which must have a suspension) over `terrain` for `duration_s`
/// from `initial` (about static equilibrium), with actuator forces `actuator(t)` (none: passive)
/// held over each step at their value at its start, every `config.sample_every`-th step kept.
///
/// The same run as [`simulate`](crate::simulate) (from any initial state of the wheels), in the
/// 7-DOF model's terms: q'' is the central difference of q' over the two steps around each sample
/// ((q'_{n+1} - q'_{n-1}) / 2 dt), one-sided at the first and the last step, as the 3-DOF twin's.
pub fn simulate_seven_dof(
    machine: &Machine,
    terrain: &Terrain,
    initial: SevenDofInitial,
    duration_s: f64,
    config: &TwinConfig,
    actuator: Option<Actuator<'_>>,
) -> Result<SevenDofTrace, TwinError> {
    let run = run_seven_dof(machine, terrain, initial, duration_s, config, actuator)?;
    Ok(seven_dof_trace(&run.trace))
}

/// The general trace of a 7-DOF run as a [`SevenDofTrace`].
fn seven_dof_trace(t: &ridecheck_machine::Trace) -> SevenDofTrace {
    let seven = |body: &[f64; 3], wheel: &[f64; 4]| [body[0], body[1], body[2], wheel[0], wheel[1], wheel[2], wheel[3]];
    let mut trace = SevenDofTrace::default();
    trace.clear_and_reserve(t.len());
    for (i, w) in t.wheels.iter().enumerate() {
        trace.t_s.push(t.t_s[i]);
        trace.q.push(seven(&t.q[i], &w.z_m));
        trace.qd.push(seven(&t.qd[i], &w.zd_m_s));
        trace.qdd.push(seven(&t.qdd[i], &w.zdd_m_s2));
        trace.road_m.push(t.road_m[i]);
        trace.actuator_n.push(w.actuator_n);
        trace.tire_force_n.push(t.tire_force_n[i]);
        trace.suspension_travel_m.push(w.travel_m);
        trace.suspension_force_n.push(w.suspension_force_n);
    }
    trace
}
