//! `ridecheck_twin`: the machine as a rapier3d (f64) rigid body on four spring-damper joints over a
//! parry3d heightfield. Never depends on the analytic model.
//!
//! [`simulate`] builds the world (with four wheels on suspension joints when the machine has an
//! axle suspension, `docs/seven-dof.md`) from a [`Machine`](ridecheck_machine::Machine) and a
//! [`Terrain`](ridecheck_machine::Terrain), lets rapier step it and returns the response as the same
//! [`Trace`](ridecheck_machine::Trace) the analytic model produces, plus a
//! [`Scene`](ridecheck_machine::Scene) and the [`HeightGrid`](ridecheck_machine::HeightGrid) for 3-D
//! views. [`world::Twin`] is the world itself, stepped one step at a time (for the
//! benchmark and for tests that look inside).
//!
//! ```
//! use ridecheck_machine::{Coord, InitialState, Machine, Terrain};
//! use ridecheck_twin::{TwinConfig, simulate};
//!
//! // The free vibration of Fig. 2, 0.1 s at the default step (1e-4 s), every 10th step kept.
//! let config = TwinConfig { sample_every: 10, ..TwinConfig::default() };
//! let run = simulate(&Machine::paper_mmt45(), &Terrain::Flat, InitialState::PAPER_FIG2, 0.1, &config).unwrap();
//! assert_eq!(run.trace.len(), 101);
//! // Heave starts at 0.1 m/s: z = (0.1 / p_z) sin(p_z t) e^(-zeta p_z t), p_z = 50 rad/s, zeta 0.008
//! // (to 1e-6 m: 0.05 % of the 2 mm amplitude).
//! let z = run.trace.q[10][Coord::Heave.index()];
//! assert!((z - 0.1 / 50.0 * (50.0f64 * 0.01).sin() * (-0.008f64 * 50.0 * 0.01).exp()).abs() < 1e-6);
//! ```
//!
//! # The world and its numerics in short
//! The chassis is one dynamic body (x, y and yaw locked; it travels at v by its initial velocity);
//! each tire is a kinematic body on the road under its wheel, joined to the chassis corner (with an
//! axle suspension: to a wheel body that slides along the chassis' z axis on a suspension joint
//! from the corner) by a rapier joint with one force-based motor along world z whose spring
//! measures the exact deflection (eq. 2 is its linearization). rapier solves that motor implicitly in each substep
//! h = dt / substeps ([`TwinConfig::substep_s`]), which adds a damper k h; the twin gives the motor
//! the damping c - k h ([`numerics::motor_damping_n_s_m`], [`numerics::suspension_damping_n_s_m`]), which turns the scheme into symplectic Euler
//! (kick-drift) with an implicit damper of exactly c, and repairs the half-substep lag of kick-drift
//! with three second-order corrections. The explicit spring is stable for p h < [`numerics::STABLE_P_H`];
//! runs with p_max h > [`numerics::MAX_P_H`] are refused. Unilateral tires ([`TireModel::Unilateral`]) are
//! switched off for a step when they would pull, and the step is retaken if one pulled anyway.
//!
//! The derivations (from rapier's source), the measurements behind each choice and the tests that
//! pin them are in `docs/twin-numerics.md` at the repository root.
//!
//! # The public surface
//! The entry points [`simulate`], [`simulate_driven`], [`simulate_closed_loop`] (and the planner's
//! [`check_run`]), their settings ([`TwinConfig`]) and errors ([`TwinError`]); three modules for a
//! reader who looks inside: [`world`] (the world stepped by hand), [`field`] (the road's
//! heightfield), [`numerics`] (damping, step limit).
//!
//! # Modules, one per stage
//! - `config`: the settings of a run ([`TwinConfig`], [`TireModel`]) and the substep h;
//! - `inputs`: refuses impossible inputs, overflowing stiffness, too large a step and too large a
//!   field before any world is built ([`check_run`]);
//! - `stability`: the twin's linear stiffness about rest and the step limit ([`numerics::p_max_rad_s`];
//!   with an axle suspension the wheel hop's bound, [`numerics::p_max_bound_rad_s`]);
//! - `field`: the road as a parry3d heightfield, queried by ray casts ([`field::RoadField`]);
//! - `motor`: the tire and suspension motors' compensated damping;
//! - `angles`: exact pitch and roll rates of the chassis ([`numerics::pitch_roll_rates`]);
//! - `world`: builds the rapier world of either machine ([`world::Twin::new`]: per corner, chassis corner
//!   -> [suspension joint + wheel body] -> tire joint -> road, the bracket present only with a
//!   suspension); `world::stepping` advances it one step with the kick-drift corrections and the
//!   bump stops, `world::unilateral` decides which tires act, `world::sample` reads it back in the
//!   paper's terms ([`world::TwinSample`], with the wheels' [`world::WheelState`]);
//! - `closed_loop`: the one driver of a run, its actuator forces none, a function of time or a
//!   controller on the twin's own sampled state;
//! - `simulate`: a whole run collected into a trace, a scene and the heightfield ([`simulate`],
//!   [`simulate_driven`], [`simulate_closed_loop`], [`TwinRun`]);
//! - `error`: why a run is refused ([`TwinError`]).

#![deny(missing_docs)]

mod angles;
mod closed_loop;
mod config;
mod error;
pub mod field;
mod inputs;
mod motor;
mod simulate;
mod stability;
pub mod world;

pub use closed_loop::Actuator;
pub use config::{DEFAULT_HEIGHTFIELD_CELL_M, SYMMETRIC_ROLL_SEED_RAD, TireModel, TwinConfig};
pub use error::TwinError;
pub use inputs::check_run;
pub use simulate::{TwinRun, simulate, simulate_closed_loop, simulate_driven};

/// The numerics of the world: the motors' compensated damping, the step limit and the stiffness it
/// comes from, the chassis' exact angle rates (`docs/twin-numerics.md`).
pub mod numerics {
    pub use crate::angles::pitch_roll_rates;
    pub use crate::inputs::MAX_STIFFNESS_RATE;
    pub use crate::motor::{MIN_IMPLICIT_DAMPING_N_S_M, motor_damping_n_s_m, suspension_damping_n_s_m};
    pub use crate::stability::{MAX_P_H, STABLE_P_H, p_max_bound_rad_s, p_max_rad_s, stiffness_matrix};
}
