//! The full-vehicle 7-DOF model (groundwork): the paper's rigid body (heave z, pitch th1, roll th2;
//! eq. 2-5) on four wheels of unsprung mass m_u, each on a suspension spring k_s and damper c_s
//! between the body corner and the wheel, with the machine's tire (k, c) between the wheel and the
//! road; q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss).
//!
//! - [`SevenDofMatrices::new`]: M, C, K, the road input matrices Kr, Cr and the actuator input
//!   matrix F (forces between each body corner and its wheel).
//! - [`seven_dof_modes`]: undamped and damped modes, three body modes and four wheel-hop modes
//!   ([`SevenDofLabel`], [`HopPattern`]).
//! - [`SevenDofStepper`]: the exact response to piecewise-linear road inputs (first-order hold) and
//!   actuator forces (zero-order hold), as a [`SevenDofTrace`] (all seven coordinates) or as the
//!   general [`crate::Trace`] ([`SevenDofStepper::run_trace_every`]: the body's q, the tires under
//!   the wheels, [`crate::Trace::wheels`]).
//! - The ordinary API dispatches to this model on a machine with `suspension`: the time response
//!   ([`crate::try_response_every`], [`crate::response`]), the modes ([`crate::try_machine_modes`])
//!   and the spectral model ([`crate::SpectralModel::new`]); `docs/seven-dof.md` says how.
//! - [`seven_dof_frequency_response`]: H(i w) from each road input and each actuator to q, q'' and
//!   the tire and suspension forces.

mod frequency;
mod matrices;
mod modes;
mod response;

pub use frequency::{SevenDofFrf, seven_dof_frequency_response};
pub use matrices::{Matrix7, Matrix7x4, SEVEN_DOF, SevenDofMatrices, Vector7, WHEEL_OFFSET, rigid_limit};
pub use modes::{
    HopPattern, Matrix14, SevenDofDampedMode, SevenDofLabel, SevenDofMode, SevenDofModes, seven_dof_damped_modes,
    seven_dof_modes, seven_dof_state_matrix, seven_dof_undamped_modes,
};
pub use response::{
    ActuatorInputs, SevenDofState, SevenDofStepper, seven_dof_closed_loop_response, seven_dof_response,
};
pub use ridecheck_machine::SevenDofTrace;
