//! The settings of a twin run ([`TwinConfig`], [`TireModel`]) and the one home of the substep
//! h = dt / substeps ([`TwinConfig::substep_s`]) that the motor law, the kick-drift corrections and
//! the step limit all use.

/// How the tires act.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TireModel {
    /// Linear spring-damper that can pull as well as push (the paper's model).
    #[default]
    Linear,
    /// Pushes only: a tire whose total force would be negative carries none (the wheel lifts off);
    /// see [`Twin::step`](crate::Twin::step) and `docs/twin-numerics.md` (*Unilateral tires*) for
    /// the scheme and its error.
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
    /// Heightfield cell size along x, m: an upper bound, reduced so that the kinks of the profile
    /// fall on samples. Along y the rows lie on the two wheel tracks (spacing: the half track), so
    /// the wheel paths see the exact profile sampled along x (see [`crate::RoadField`]).
    pub heightfield_cell_m: f64,
    /// Linear or unilateral tires.
    pub tires: TireModel,
    /// Keep every n-th step in the output trace (1: every step).
    pub sample_every: usize,
    /// Largest number of height samples the road's field may hold (default
    /// [`MAX_FIELD_SAMPLES`](crate::MAX_FIELD_SAMPLES)); a caller whose memory budget allows a longer
    /// road raises it.
    pub max_field_samples: usize,
}

impl TwinConfig {
    /// rapier's substep h = dt / substeps, s, computed as rapier does (`base_dt / num_substeps`):
    /// the step of each implicit motor solve (see [`motor_damping_n_s_m`](crate::motor_damping_n_s_m)).
    /// The one place it is computed.
    pub fn substep_s(&self) -> f64 {
        self.dt_s / self.substeps as f64
    }
}

/// Default heightfield cell along x, m, chosen from the measurement in `examples/convergence.rs`
/// (half-sine bumps of length 1.587 m, dt = 1e-4 s). The field's height error along a wheel path is
/// h'' dx^2 / 8 and its rate error v h'' dx / 2; on the 0.2 m bump they are 9.8e-6 m and 2.2e-2 m/s
/// at 10 mm, 3.9e-7 m and 4.3e-3 m/s (0.2 % of the peak rate) at 2 mm. The heave error over peak
/// they cause (the other coordinates are dominated by other effects) is 3.3e-5 at 10 mm, 8.2e-6 at
/// 5 mm, 1.6e-6 at 2 mm and 9e-7 at 1 mm, where the numerics take over. 2 mm keeps the field's
/// share 600 times under the 0.1 % target at 500 columns per metre of road (a 10 s run at
/// 20 km/h: 31 000 columns x 5 rows).
pub const DEFAULT_HEIGHTFIELD_CELL_M: f64 = 0.002;

impl Default for TwinConfig {
    fn default() -> Self {
        TwinConfig {
            dt_s: 1e-4,
            substeps: 4,
            compensate_damping: true,
            heightfield_cell_m: DEFAULT_HEIGHTFIELD_CELL_M,
            tires: TireModel::Linear,
            sample_every: 1,
            max_field_samples: crate::field::MAX_FIELD_SAMPLES,
        }
    }
}
