//! The 7-DOF plant's response with all seven coordinates side by side (the body's q and the wheels'
//! z_w of the general `Trace`), for the tests that check the equations of motion row by row, and a
//! test machine with nothing symmetric front to rear.

// Each including test uses a part of it.
#![allow(dead_code)]

use ridecheck_machine::{AxleSuspension, Machine, Suspension, Terrain, Trace};
use ridecheck_model::{
    ModelError,
    plant::WheeledMatrices,
    response::{ActuatorInputs, RoadInputs, WheeledState, WheeledStepper, output_steps, road_inputs},
};

/// A response of the 7-DOF plant, seven coordinates per sample (q = (z, th1, th2, z_fd, .., z_ss)).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Seven {
    pub t_s: Vec<f64>,
    pub q: Vec<[f64; 7]>,
    pub qd: Vec<[f64; 7]>,
    pub qdd: Vec<[f64; 7]>,
    pub road_m: Vec<[f64; 4]>,
    pub actuator_n: Vec<[f64; 4]>,
    pub tire_force_n: Vec<[f64; 4]>,
    pub suspension_travel_m: Vec<[f64; 4]>,
    pub suspension_force_n: Vec<[f64; 4]>,
}

impl Seven {
    /// The samples of `trace` (a trace with its wheels).
    pub fn of(trace: &Trace) -> Seven {
        let join = |body: &[f64; 3], wheels: &[f64; 4]| {
            [body[0], body[1], body[2], wheels[0], wheels[1], wheels[2], wheels[3]]
        };
        let w = &trace.wheels;
        assert_eq!(w.len(), trace.len(), "a trace of the 7-DOF plant has its wheels");
        Seven {
            t_s: trace.t_s.clone(),
            q: (0..trace.len()).map(|n| join(&trace.q[n], &w[n].z_m)).collect(),
            qd: (0..trace.len()).map(|n| join(&trace.qd[n], &w[n].zd_m_s)).collect(),
            qdd: (0..trace.len()).map(|n| join(&trace.qdd[n], &w[n].zdd_m_s2)).collect(),
            road_m: trace.road_m.clone(),
            actuator_n: w.iter().map(|s| s.actuator_n).collect(),
            tire_force_n: trace.tire_force_n.clone(),
            suspension_travel_m: w.iter().map(|s| s.travel_m).collect(),
            suspension_force_n: w.iter().map(|s| s.suspension_force_n).collect(),
        }
    }

    pub fn len(&self) -> usize {
        self.t_s.len()
    }
}

/// `n_steps` of `stepper` (built for `machine`) from `state`, every sample.
pub fn run7(
    stepper: &WheeledStepper,
    machine: &Machine,
    road: &dyn Fn(f64) -> RoadInputs,
    actuator: Option<ActuatorInputs<'_>>,
    state: WheeledState,
    n_steps: usize,
) -> Seven {
    Seven::of(&stepper.run_trace_every(machine, road, actuator, state, n_steps, 1))
}

/// The exact response of `machine` on `suspension` over `terrain`, `duration_s` at `dt_s`.
pub fn response7(
    machine: &Machine,
    suspension: &Suspension,
    terrain: &Terrain,
    actuator: Option<ActuatorInputs<'_>>,
    state: WheeledState,
    duration_s: f64,
    dt_s: f64,
) -> Result<Seven, ModelError> {
    let stepper = WheeledStepper::try_new(machine, &WheeledMatrices::new(machine, suspension), dt_s)?;
    let inputs = road_inputs(machine, terrain);
    Ok(run7(
        &stepper,
        machine,
        &inputs,
        actuator,
        state,
        output_steps(duration_s, dt_s),
    ))
}

/// `machine` on two unequal axle suspensions (front m_u 150 kg, k_s 1.5e5 N/m, c_s 8e3 N s/m; rear
/// 120 kg, 2.2e5 N/m, 6e3 N s/m; no stops): with l1 != l2 nothing is symmetric front to rear.
pub fn on_unequal_axles(machine: Machine) -> Machine {
    let axle = |m_u_kg, k_s_n_m, c_s_n_s_m| AxleSuspension {
        m_u_kg,
        k_s_n_m,
        c_s_n_s_m,
        travel_m: None,
    };
    Machine {
        suspension: Some(Suspension {
            front: axle(150.0, 1.5e5, 8e3),
            rear: axle(120.0, 2.2e5, 6e3),
        }),
        ..machine
    }
}
