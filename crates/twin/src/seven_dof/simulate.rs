//! A whole 7-DOF run: [`run_seven_dof`] collects it into the general [`TwinRun`] by the one loop of
//! [`simulate`](crate::simulate) (`collect`), and [`simulate_seven_dof`] gives the same run as a
//! [`SevenDofTrace`].

use ridecheck_machine::{Machine, SevenDofTrace, Terrain};

use super::world::SevenDofTwin;
use super::{Actuator, SevenDofInitial};
use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::field::{FieldError, RoadField};
use crate::simulate::{SteppedWorld, TwinRun, WheelRead, collect};
use crate::world::TwinSample;

/// The 7-DOF world with its actuator law, as `collect` steps it.
struct Driven<'a> {
    twin: SevenDofTwin,
    actuator: Option<Actuator<'a>>,
}

impl Driven<'_> {
    fn force(&self, t_s: f64) -> [f64; 4] {
        self.actuator.map_or([0.0; 4], |f| f(t_s))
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
        let u = self.force(t_s);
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
    let mut world = Driven { twin, actuator };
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
    let t = run.trace;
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
    Ok(trace)
}
