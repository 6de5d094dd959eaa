//! `ridecheck_twin`: the machine as a rapier3d (f64) rigid body on four spring-damper joints over a
//! parry3d heightfield. Never depends on the analytic model.
//!
//! API (stub, to be implemented; signatures are the contract other crates code against).

#![deny(missing_docs)]

use ridecheck_machine::{HeightGrid, InitialState, Machine, Scene, Terrain, Trace};

/// How the tires act.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireModel {
    /// Linear spring-damper that can pull as well as push (the paper's model).
    #[default]
    Linear,
    /// Pushes only: a tire whose total force would be negative carries none (the wheel lifts off).
    Unilateral,
}

/// Settings of a twin run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwinConfig {
    /// Step of the physics pipeline, s.
    pub dt_s: f64,
    /// rapier solver substeps (`num_solver_iterations`) per step.
    pub substeps: usize,
    /// Compensate the implicit motor's extra damping k h (motor damping c - k h).
    pub compensate_damping: bool,
    /// Heightfield cell size along x and y, m.
    pub heightfield_cell_m: f64,
    /// Linear or unilateral tires.
    pub tires: TireModel,
    /// Keep every n-th step in the output trace (1: every step).
    pub sample_every: usize,
}

impl Default for TwinConfig {
    fn default() -> Self {
        TwinConfig {
            dt_s: 1e-4,
            substeps: 4,
            compensate_damping: true,
            heightfield_cell_m: 0.01,
            tires: TireModel::Linear,
            sample_every: 1,
        }
    }
}

/// Error of the heightfield against the exact terrain along the four wheel paths.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FieldError {
    /// Largest |h_field - h_exact|, m.
    pub max_height_error_m: f64,
    /// Largest |v dh/dx_field - v dh/dx_exact|, m/s.
    pub max_rate_error_m_s: f64,
}

/// The result of a twin run.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinRun {
    /// The response, in the same form as the analytic model's.
    pub trace: Trace,
    /// Poses for 3-D views, sampled like `trace`.
    pub scene: Scene,
    /// The heightfield the world held.
    pub heightfield: HeightGrid,
    /// Field error along the wheel paths.
    pub field_error: FieldError,
}

/// Why a twin run was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum TwinError {
    /// The time step is too large for the stiffest mode.
    StepTooLarge {
        /// Requested step, s.
        dt_s: f64,
        /// Substeps.
        substeps: usize,
        /// Stiffest undamped pulsation, rad/s.
        p_max_rad_s: f64,
        /// p_max h with h = dt / substeps.
        p_h: f64,
        /// The largest p_max h allowed.
        limit: f64,
    },
    /// A setting is impossible.
    InvalidConfig {
        /// The setting.
        key: &'static str,
        /// Why.
        reason: String,
    },
}

impl std::fmt::Display for TwinError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TwinError::StepTooLarge {
                dt_s,
                substeps,
                p_max_rad_s,
                p_h,
                limit,
            } => write!(
                f,
                "time step dt = {dt_s} s ({substeps} substeps) is too large: p_max h = {p_h:.3} for p_max = {p_max_rad_s:.1} rad/s, the stable limit used is {limit}"
            ),
            TwinError::InvalidConfig { key, reason } => write!(f, "twin setting `{key}`: {reason}"),
        }
    }
}

impl std::error::Error for TwinError {}

/// Runs the twin for `duration_s` from `initial` (about static equilibrium).
pub fn simulate(
    machine: &Machine,
    terrain: &Terrain,
    initial: InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<TwinRun, TwinError> {
    let _ = (machine, terrain, initial, duration_s, config);
    todo!()
}
