//! The tire motor: rapier's implicit spring-damper and the damping that compensates it.
//!
//! rapier solves a `ForceBased` motor implicitly in each substep h = dt / substeps, so the damper
//! the body feels is c_m + k h (backward Euler's numerical damping). With the motor damping set to
//! c_m = c - k h ([`motor_damping_n_s_m`], the default) the scheme becomes symplectic Euler
//! (kick-drift) with an implicit damper of exactly c: no numerical damping, stable for
//! p h < [`STABLE_P_H`](crate::numerics::STABLE_P_H). The derivation from rapier's `joint/motor_model.rs` and
//! `joint_velocity_constraint.rs`, and the three second-order corrections that kick-drift needs, are
//! in `docs/twin-numerics.md` (*Numerical damping of the joints, and its compensation*).

use ridecheck_machine::Machine;

use crate::config::TwinConfig;

/// Smallest implicit damping c_m + k h a motor is given, N s/m. rapier divides by it (see
/// `docs/twin-numerics.md`); 1e-3 N s/m is a damping ratio of about 2e-8 for the paper's machine, so
/// a free vibration with c = 0 loses 1e-5 of its amplitude in 2 s, 100 times below the 0.1 % target.
pub const MIN_IMPLICIT_DAMPING_N_S_M: f64 = 1e-3;

/// Sign that turns the motor's impulse into the force on the chassis, up positive: rapier applies
/// a row's impulse +J to body 1 and -J to body 2 (`joint_velocity_constraint.rs`, `solve`).
pub(crate) const JOINT_IMPULSE_SIGN: f64 = -1.0;

/// Damping given to each tire motor, N s/m: c - k h when compensating (so that the implicit damper
/// c_m + k h equals c), c otherwise; in both cases the implicit damping c_m + k h is kept at or
/// above [`MIN_IMPLICIT_DAMPING_N_S_M`].
pub fn motor_damping_n_s_m(machine: &Machine, config: &TwinConfig) -> f64 {
    let kh = machine.k_n_m * config.substep_s();
    let c = if config.compensate_damping {
        machine.c_n_s_m - kh
    } else {
        machine.c_n_s_m
    };
    c.max(MIN_IMPLICIT_DAMPING_N_S_M - kh)
}

/// The suspension motor's damping, N s/m: c_s - k_s h when compensating, c_s otherwise, with the
/// implicit damping kept at or above [`MIN_IMPLICIT_DAMPING_N_S_M`] (as the tire's,
/// [`motor_damping_n_s_m`]).
pub fn suspension_damping_n_s_m(k_s: f64, c_s: f64, config: &TwinConfig) -> f64 {
    let kh = k_s * config.substep_s();
    let c = if config.compensate_damping { c_s - kh } else { c_s };
    c.max(MIN_IMPLICIT_DAMPING_N_S_M - kh)
}
