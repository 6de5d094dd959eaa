//! `ridecheck_assumptions`: may the linear 3-DOF model of the paper be trusted for a given scenario?
//!
//! The twin is the instrument: its geometry is exact, its tires can be made to push only, and it can
//! be run again at a tenth of the input. This crate runs nothing: the caller runs the twin as
//! [`CheckRun`] lists (validate's scheduler does, beside its other jobs) and hands the traces over
//! in a [`ScenarioRun`]. Each check returns an [`Assumption`] of an [`AssumptionKind`] (value,
//! threshold, holds) with the numbers behind the verdict. Thresholds come from
//! `validation/assumptions.toml` ([`Thresholds::load`]), one per kind, each with its reason.
//!
//! The checks, one module per family:
//! - `lift_off`: tires never pull the ground ([`lift_off()`]: lowest total force, intervals below zero);
//! - `unilateral`: the unilateral twin ([`ridecheck_twin::TireModel::Unilateral`]) against the
//!   linear model's peaks (bumps, sine roads);
//! - `random_road`: on sampled roads (ISO 8608, measured) the unilateral twin's share of time off
//!   the road and its RMS figures against the linear model's, per tire ([`ContactReport`]) and for
//!   sweeps over road classes and speeds ([`contact_point`], [`holds_up_to`]);
//! - `small_angles`: eq. (2) takes sin th = th and cos th = 1, judged on the twin's angles;
//! - `linearity`: the twin at the scenario's amplitude against ten times its response at a tenth;
//! - `decoupling`: roll stays zero for left/right-symmetric inputs (paper, conclusion); heave-pitch
//!   coupling of the modes when l1 != l2;
//! - `numerics`: the engine's own damping k h (implicit joint motors) and the step's p_max h;
//! - `paper`: the paper's coefficients, printed eq. (7) against the derivation from eq. (2)-(5);
//! - `closed_loop`: a controller's verdict on the linear model against the twins' ([`check_closed_loop`]:
//!   `control_prediction`, `closed_loop_bounded`, `actuator_saturation`).
//!
//! Scenario-level checks are in [`check_scenario`], machine-level ones in [`check_machine`];
//! `peaks` holds the peak and corner-excursion helpers the unilateral and linearity checks share.

#![deny(missing_docs)]

mod assumption;
mod closed_loop;
mod decoupling;
mod lift_off;
mod linearity;
mod machine;
mod numerics;
mod paper;
mod peaks;
mod random_road;
mod scenario;
mod small_angles;
mod thresholds;
mod travel;
mod unilateral;

pub use assumption::{Assumption, AssumptionKind, Bound};
pub use closed_loop::{ClosedLoopLaw, check_closed_loop, prediction_error, prediction_flips_sign};
pub use lift_off::{LiftOff, lift_off};
pub use linearity::LINEARITY_SCALE;
pub use machine::check_machine;
pub use random_road::{ContactPoint, ContactReport, contact_point, holds_up_to};
pub use scenario::{CheckRun, ScenarioAssumptions, ScenarioError, ScenarioRun, TwinInput, check_scenario};
pub use thresholds::{BUILT_IN_THRESHOLDS, Threshold, Thresholds};
pub use travel::ON_STOP_SLACK_M;
