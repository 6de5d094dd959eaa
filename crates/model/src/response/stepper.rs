//! The exact stepper of a machine's own plant: [`ExactStepper`] without wheel coordinates,
//! [`WheeledStepper`] with them, behind one type so that every caller (the response, the closed
//! loop, the crest finder, the step check) chooses it once, from the [`Plant`].

use ridecheck_control::{ActuatorTrace, Controller};
use ridecheck_machine::{InitialState, Machine, Trace};

use super::hold::Feedback;
use super::{ExactStepper, RoadInputs, WheeledState, WheeledStepper, check_step};
use crate::bounds::ModelError;
use crate::plant::Plant;

/// The exact discrete-time plant of one machine at one step h.
#[derive(Debug, Clone, PartialEq)]
pub enum Stepper {
    /// The plant without wheel coordinates (N = 3).
    Body(Box<ExactStepper>),
    /// The plant with wheel coordinates (N = 7).
    Wheeled(Box<WheeledStepper>),
}

impl Stepper {
    /// Discretizes `plant` (built for `machine`) at `dt_s`, after the checks of
    /// [`ExactStepper::try_new`] or [`WheeledStepper::try_new`].
    pub fn try_new(machine: &Machine, plant: &Plant, dt_s: f64) -> Result<Stepper, ModelError> {
        Ok(match plant {
            Plant::Body(m) => Stepper::Body(Box::new(ExactStepper::try_new(machine, m, dt_s)?)),
            Plant::Wheeled(m) => Stepper::Wheeled(Box::new(WheeledStepper::try_new(machine, m, dt_s)?)),
        })
    }

    /// Checks what [`Stepper::try_new`] checks; without wheel coordinates without computing the
    /// exponential ([`check_step`]), with them by discretizing (the 26x26 exponential takes
    /// ~0.05 ms).
    pub fn check(machine: &Machine, plant: &Plant, dt_s: f64) -> Result<(), ModelError> {
        match plant {
            Plant::Body(m) => check_step(m, dt_s),
            Plant::Wheeled(m) => WheeledStepper::try_new(machine, m, dt_s).map(|_| ()),
        }
    }

    /// The step h, s.
    pub fn dt_s(&self) -> f64 {
        match self {
            Stepper::Body(s) => s.hold.dt_s,
            Stepper::Wheeled(s) => s.hold.dt_s,
        }
    }

    /// `n_steps` steps from `initial` (its wheel coordinates used only with wheels:
    /// [`WheeledState::from_body`]), every `every`-th sample kept, as a [`Trace`] of `machine`
    /// (with its `wheels` when the plant has wheel coordinates); passive, no actuator force.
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
        match self {
            Stepper::Body(s) => s.run_every(machine, inputs, initial, n_steps, every),
            Stepper::Wheeled(s) => {
                s.run_trace_every(machine, inputs, None, WheeledState::from_body(initial), n_steps, every)
            }
        }
    }

    /// The closed loop: as [`Stepper::run_every`], the actuator forces `controller.force_n(sensed)`
    /// from the model's own state at the start of every `control_every`-th step (at least one
    /// step, see [`ridecheck_control::control_every`]), held until the next (zero-order hold): in
    /// parallel with each tire without wheel coordinates, between corner and wheel with them.
    /// The [`ActuatorTrace`] holds, at the same samples, the force held from each sample on and
    /// the actuator's extension rate. `corner_rows` are the rows b_i of eq. (2)
    /// ([`Machine::corner_row`]).
    ///
    /// # Panics
    /// If `every` or `control_every` is 0.
    #[allow(clippy::too_many_arguments)]
    pub fn run_closed_loop_every(
        &self,
        machine: &Machine,
        inputs: &dyn Fn(f64) -> RoadInputs,
        controller: &mut dyn Controller,
        control_every: usize,
        corner_rows: &[[f64; 3]; 4],
        initial: InitialState,
        n_steps: usize,
        every: usize,
    ) -> (Trace, ActuatorTrace) {
        assert!(every > 0, "keep every n-th sample with n >= 1, found 0");
        assert!(control_every > 0, "a control period of at least one step");
        let samples = n_steps / every + 1;
        let mut trace = Trace::with_capacity(machine, samples);
        let mut actuators = ActuatorTrace::with_capacity(samples);
        let feedback = Feedback {
            controller,
            control_every,
            corner_rows,
        };
        let (t, a) = (&mut trace, &mut actuators);
        match self {
            Stepper::Body(s) => s.closed_loop_into(t, a, inputs, feedback, initial, n_steps, every),
            Stepper::Wheeled(s) => s.closed_loop_into(
                t,
                a,
                machine,
                inputs,
                feedback,
                WheeledState::from_body(initial),
                n_steps,
                every,
            ),
        }
        (trace, actuators)
    }
}
