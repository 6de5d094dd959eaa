//! The one driver of a run ([`Driver`]): the world and how its actuator forces are set, none, as a
//! function of time, or by a controller on the twin's own sampled state (the closed loop), for
//! either machine; and the [`ActuatorTrace`] of a closed loop's kept samples.

use ridecheck_control::{AccelerationSensor, ActuatorTrace, Controller, Sensed, control_every};
use ridecheck_machine::{InitialState, Machine, Terrain, Wheel};

use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::world::{Twin, TwinSample};

/// Actuator forces u_i (N, wheel order) as a function of time: each is held over a step at its
/// value at the step's start.
pub type Actuator<'a> = &'a dyn Fn(f64) -> [f64; 4];

/// How the actuator forces of a run are set.
// One `Law` per run, held by its driver for the whole run: the size of the feedback variant costs
// nothing, boxing it would add an allocation and an indirection to every step.
#[allow(clippy::large_enum_variant)]
enum Law<'a> {
    /// Forces as a function of time (none: passive).
    Open(Option<Actuator<'a>>),
    /// A controller on the twin's sensed state, every `every` steps, its forces held in between.
    Feedback {
        controller: &'a mut dyn Controller,
        every: usize,
        rows: [[f64; 3]; 4],
        held: [f64; 4],
        sensor: AccelerationSensor,
        /// The force held from each kept sample on and the actuator's extension rate.
        actuators: ActuatorTrace,
    },
}

/// The world with its actuator law, as the sampler (`simulate::collect`) steps it.
pub(crate) struct Driver<'a> {
    pub(crate) twin: Twin,
    law: Law<'a>,
}

impl<'a> Driver<'a> {
    /// The world of a run with the forces `actuator(t)` (none: passive); the first forces drive the
    /// trial step of a compensated world's constructor.
    pub(crate) fn open(
        machine: &Machine,
        terrain: &Terrain,
        initial: InitialState,
        duration_s: f64,
        config: &TwinConfig,
        actuator: Option<Actuator<'a>>,
    ) -> Result<Driver<'a>, TwinError> {
        let u0 = actuator.map_or([0.0; 4], |f| f(0.0));
        let twin = Twin::with_actuator(machine, terrain, initial, duration_s, config, u0)?;
        Ok(Driver {
            twin,
            law: Law::Open(actuator),
        })
    }

    /// The world of a closed loop: `controller.force_n(sensed)` at the start of every control period
    /// `control_dt_s` (a whole number >= 1 of steps, [`control_every`]), held over it. The first
    /// forces drive the trial step of a compensated world's constructor, so they come from
    /// `initial` and the road at t = 0 (its heights and rates standing for the wheels of the
    /// paper's machine), before the world exists.
    pub(crate) fn closed(
        machine: &Machine,
        terrain: &Terrain,
        initial: InitialState,
        duration_s: f64,
        config: &TwinConfig,
        controller: &'a mut dyn Controller,
        control_dt_s: f64,
    ) -> Result<Driver<'a>, TwinError> {
        let every = control_every(control_dt_s, config.dt_s).map_err(|why| invalid("control_dt_s", why.to_string()))?;
        let rows = Wheel::ALL.map(|w| machine.corner_row(w));
        let road0 = terrain.wheel_heights_m(machine, 0.0);
        let (wheel_q, wheel_qd) = if machine.suspension.is_some() {
            (initial.wheel_q_m, initial.wheel_qd_m_s)
        } else {
            (road0, terrain.wheel_rates_m_s(machine, 0.0))
        };
        let seven = |b: &[f64; 3], w: &[f64; 4]| [b[0], b[1], b[2], w[0], w[1], w[2], w[3]];
        let sensed = Sensed::from_state(
            0.0,
            &seven(&initial.q, &wheel_q),
            &seven(&initial.qd, &wheel_qd),
            &road0,
            &rows,
        );
        let held = controller.force_n(&sensed);
        let twin = Twin::with_actuator(machine, terrain, initial, duration_s, config, held)?;
        let samples = twin.n_steps() / config.sample_every.max(1) + 1;
        Ok(Driver {
            twin,
            law: Law::Feedback {
                controller,
                every,
                rows,
                held,
                sensor: AccelerationSensor::new(every, config.dt_s),
                actuators: ActuatorTrace::with_capacity(samples),
            },
        })
    }

    /// Called at step `n` (after it was taken) before the state is read: sets the forces held from
    /// now on. The controller sees q, q' as [`Twin::sample`] reads them (what sensors on the
    /// machine give, never the analytic model's state), through [`Sensed::from_state`] of
    /// [`TwinSample::q7`] and [`TwinSample::qd7`], and the accelerations over the last step.
    pub(crate) fn before_sample(&mut self, n: usize) -> Result<(), TwinError> {
        let t_s = n as f64 * self.twin.config().dt_s;
        let u = match &mut self.law {
            Law::Open(None) => return Ok(()),
            Law::Open(Some(f)) => (*f)(t_s),
            Law::Feedback {
                controller,
                every,
                rows,
                held,
                sensor,
                ..
            } => {
                if sensor.wants(n) {
                    let s = self.twin.sample();
                    let qdd = sensor.observe(n, &s.qd7());
                    // Step 0's forces were computed before the world was built (its trial step).
                    if n > 0 && n.is_multiple_of(*every) {
                        let sensed =
                            Sensed::from_state(t_s, &s.q7(), &s.qd7(), &s.road_m, rows).with_accelerations(qdd, rows);
                        *held = controller.force_n(&sensed);
                    }
                }
                *held
            }
        };
        if u.iter().any(|x| !x.is_finite()) {
            return Err(invalid(
                "actuator",
                format!("forces must be finite, found {u:?} at t = {t_s} s"),
            ));
        }
        self.twin.set_actuator_n(u);
        Ok(())
    }

    /// A kept sample `s` of a closed loop: the force held from it on and the actuator's extension
    /// rate (with wheels the suspension travel rate b_i . q' - z_w', b_i the rows of eq. 2; without,
    /// the twin's tire deflection rate delta_i').
    pub(crate) fn keep(&mut self, s: &TwinSample) {
        let Law::Feedback { rows, actuators, .. } = &mut self.law else {
            return;
        };
        let rate = match &s.wheels {
            Some(w) => std::array::from_fn(|i| {
                let b = &rows[i];
                b[0] * s.qd[0] + b[1] * s.qd[1] + b[2] * s.qd[2] - w.zd_m_s[i]
            }),
            None => s.deflection_rate_m_s,
        };
        actuators.push(self.twin.actuator_n(), rate);
    }

    /// The actuator trace of a closed loop (empty for an open one).
    pub(crate) fn into_actuators(self) -> ActuatorTrace {
        match self.law {
            Law::Feedback { actuators, .. } => actuators,
            Law::Open(_) => ActuatorTrace::default(),
        }
    }
}
