//! One closed-loop entry point for both machines: [`simulate_closed_loop`].

use ridecheck_machine::{
    ActuatorTrace, Controller, InitialState, Machine, Sensed, Terrain, Trace, Wheel, control_every,
};

use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::field::{FieldError, RoadField};
use crate::seven_dof::{SevenDofInitial, run_seven_dof_closed_loop};
use crate::simulate::{SteppedWorld, TwinRun, WheelRead, collect};
use crate::world::{Twin, TwinSample};

/// The 3-DOF world in feedback, as `collect` steps it: `controller` on the twin's own sampled state
/// every `every` steps, its forces held in between, and the [`ActuatorTrace`] of the samples kept.
struct Looped<'a> {
    twin: Twin,
    controller: &'a mut dyn Controller,
    every: usize,
    sample_every: usize,
    rows: [[f64; 3]; 4],
    held: [f64; 4],
    actuators: ActuatorTrace,
    sensor: ridecheck_machine::AccelerationSensor,
}

impl SteppedWorld for Looped<'_> {
    fn n_steps(&self) -> usize {
        self.twin.n_steps()
    }
    fn step(&mut self) {
        self.twin.step();
    }
    fn before_sample(&mut self, n: usize) -> Result<(), TwinError> {
        let control = n > 0 && n.is_multiple_of(self.every);
        let kept = n.is_multiple_of(self.sample_every);
        let sensed_accel = self.sensor.wants(n);
        if !(control || kept || sensed_accel) {
            return Ok(());
        }
        let s = self.twin.sample();
        let qdd = if sensed_accel {
            let qd = [
                s.qd[0],
                s.qd[1],
                s.qd[2],
                s.road_rate_m_s[0],
                s.road_rate_m_s[1],
                s.road_rate_m_s[2],
                s.road_rate_m_s[3],
            ];
            self.sensor.observe(n, &qd)
        } else {
            [0.0; 7]
        };
        // Step 0's forces were computed before the world was built (its trial step needs them).
        if control {
            let sensed = Sensed::from_body_state(s.t_s, &s.q, &s.qd, &s.road_m, &s.road_rate_m_s, &self.rows)
                .with_accelerations(qdd, &self.rows);
            self.held = self.controller.force_n(&sensed);
            if self.held.iter().any(|u| !u.is_finite()) {
                return Err(invalid(
                    "actuator",
                    format!("forces must be finite, found {:?} at t = {} s", self.held, s.t_s),
                ));
            }
            self.twin.set_actuator_n(self.held);
        }
        if kept {
            self.actuators.push(self.held, s.deflection_rate_m_s);
        }
        Ok(())
    }
    fn read(&self) -> (TwinSample, Option<WheelRead>) {
        (self.twin.sample(), None)
    }
    fn field(&self) -> &RoadField {
        self.twin.field()
    }
    fn field_error(&self) -> FieldError {
        self.twin.field_error()
    }
}

/// The closed loop on either machine: runs the twin of `machine` over `terrain` for `duration_s`
/// from `initial` as [`simulate`](crate::simulate) does (the same [`TwinRun`]: trace, scene,
/// heightfield, crests; linear or unilateral tires, `config.tires`), with the actuator forces
/// `controller.force_n(sensed)` computed from the twin's own sampled state (never the analytic
/// model's) at the start of every control period `control_dt_s` and held over it (zero-order hold).
/// - A machine with an axle suspension: the 7-DOF twin, the actuator between body corner i and
///   wheel i ([`crate::simulate_seven_dof_closed_loop`]; initial state
///   [`SevenDofInitial::with_wheels_at_rest`], sensed by [`Sensed::from_state`]).
/// - The paper's machine (no suspension): the 3-DOF [`Twin`], the actuator in parallel with tire i
///   between the chassis corner and the road (the limit of a massless wheel): +u_i along world z
///   at the corner where tire joint i attaches ([`Twin::set_actuator_n`]); sensed by
///   [`Sensed::from_body_state`] of the sample's q, q' and the road's heights and rates under the
///   wheels (B's rows the corner rows of eq. 2, [`Machine::corner_row`]).
///
/// The first forces drive the trial step of a compensated world's constructor, so they come from
/// `initial` and the road at t = 0 (`terrain.wheel_heights_m`, `wheel_rates_m_s`). The passive
/// controller gives exactly `simulate`'s run. The [`ActuatorTrace`] holds the samples of the trace
/// (every `config.sample_every`-th step): the force held from each on and the actuator's extension
/// rate (7-DOF: the suspension travel rate b_i . q' - z_w'; 3-DOF: the twin's tire deflection
/// rate delta_i'). A control period that is not a whole number (>= 1) of steps `config.dt_s`
/// ([`control_every`]) is refused as [`TwinError::InvalidConfig`] naming `control_dt_s`.
pub fn simulate_closed_loop(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
    controller: &mut dyn Controller,
    control_dt_s: f64,
) -> Result<(TwinRun, ActuatorTrace), TwinError> {
    let every = control_every(control_dt_s, config.dt_s).map_err(|why| invalid("control_dt_s", why.to_string()))?;
    let rows = Wheel::ALL.map(|w| machine.corner_row(w));
    if machine.suspension.is_some() {
        let initial = SevenDofInitial::with_wheels_at_rest(initial);
        let run = run_seven_dof_closed_loop(machine, terrain, initial, duration_s, config, controller, every)?;
        let actuators = seven_dof_actuators(&run.trace, &rows);
        return Ok((run, actuators));
    }
    let road0 = terrain.wheel_heights_m(machine, 0.0);
    let rate0 = terrain.wheel_rates_m_s(machine, 0.0);
    let held = controller.force_n(&Sensed::from_body_state(
        0.0,
        &initial.q,
        &initial.qd,
        &road0,
        &rate0,
        &rows,
    ));
    let twin = Twin::with_actuator(machine, terrain, initial, duration_s, config, held)?;
    let samples = twin.n_steps() / config.sample_every.max(1) + 1;
    let mut world = Looped {
        twin,
        controller,
        every,
        sample_every: config.sample_every.max(1),
        rows,
        held,
        actuators: ActuatorTrace::with_capacity(samples),
        sensor: ridecheck_machine::AccelerationSensor::new(every, config.dt_s),
    };
    let run = collect(&mut world, machine, config)?;
    Ok((run, world.actuators))
}

/// The actuator trace of a 7-DOF run: the held force of each sample and the suspension's
/// extension rate b_i . q_b' - z_w' (the rows b_i of eq. 2).
fn seven_dof_actuators(trace: &Trace, rows: &[[f64; 3]; 4]) -> ActuatorTrace {
    let mut actuators = ActuatorTrace::with_capacity(trace.len());
    for (qd, w) in trace.qd.iter().zip(&trace.wheels) {
        let rate = std::array::from_fn(|i| {
            let b = &rows[i];
            b[0] * qd[0] + b[1] * qd[1] + b[2] * qd[2] - w.zd_m_s[i]
        });
        actuators.push(w.actuator_n, rate);
    }
    actuators
}
