//! One closed-loop entry point for both machines: [`try_closed_loop_response_every`].

use ridecheck_control::{ActuatorTrace, Controller, control_every};
use ridecheck_machine::{InitialState, Machine, Terrain, Trace, Wheel};

use crate::bounds::ModelError;
use crate::plant::{Plant, Variant};
use crate::response::{Stepper, output_steps, road_inputs};

/// The exact closed-loop response of `machine` on `terrain` from `initial`, stepped at `dt_s` for
/// round(duration / dt) steps and kept every `every`-th sample (0 is taken as 1), with the actuator
/// forces `controller.force_n(sensed)` computed from the model's own state at the start of every
/// control period `control_dt_s` (a whole number >= 1 of steps, [`control_every`]) and held until
/// the next (zero-order hold), for either kind of machine:
/// - a machine with an axle suspension (`machine.suspension`): the 7-DOF model, the actuator
///   between body corner i and wheel i ([`Stepper::run_closed_loop_every`]; initial
///   state [`WheeledState::from_body`](crate::response::WheeledState::from_body), sensed by [`ridecheck_control::Sensed::from_state`]); the
///   trace as [`WheeledStepper::run_trace_every`](crate::response::WheeledStepper::run_trace_every) writes it;
/// - the paper's machine (no suspension): the derived 3-DOF model, the actuator in parallel with
///   tire i between the body corner and the road (the limit of a massless wheel; generalized force
///   B^T u with B's rows the corner rows of eq. 2, [`Hold::gamma_u`](crate::response::Hold::gamma_u); sensed
///   by [`ridecheck_control::Sensed::from_body_state`]); the trace as [`crate::try_response_every`]
///   writes it.
///
/// The passive controller gives exactly [`crate::try_response_every`]'s trace of
/// [`Variant::Derived`]. The [`ActuatorTrace`] holds the same samples: the force held from each on
/// and the actuator's extension rate (the suspension travel rate, or the tire deflection rate).
/// A control period that is not a whole number (>= 1) of steps is refused as
/// [`ModelError::Invalid`] naming `control_dt_s`.
#[allow(clippy::too_many_arguments)]
pub fn try_closed_loop_response_every(
    machine: &Machine,
    terrain: &Terrain,
    controller: &mut dyn Controller,
    control_dt_s: f64,
    initial: InitialState,
    duration_s: f64,
    dt_s: f64,
    every: usize,
) -> Result<(Trace, ActuatorTrace), ModelError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(ModelError::Step { dt_s });
    }
    let control = control_every(control_dt_s, dt_s).map_err(|reason| ModelError::Invalid {
        key: "control_dt_s",
        reason: reason.to_string(),
    })?;
    let every = every.max(1);
    let steps = output_steps(duration_s, dt_s);
    let inputs = road_inputs(machine, terrain);
    let rows = Wheel::ALL.map(|w| machine.corner_row(w));
    let stepper = Stepper::try_new(machine, &Plant::new(machine, Variant::Derived)?, dt_s)?;
    Ok(stepper.run_closed_loop_every(machine, &inputs, controller, control, &rows, initial, steps, every))
}
