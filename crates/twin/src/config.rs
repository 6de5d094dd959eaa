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
    /// see [`Twin::step`](crate::world::Twin::step) and `docs/twin-numerics.md` (*Unilateral tires*) for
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
    /// the wheel paths see the exact profile sampled along x (see [`crate::field::RoadField`]).
    pub heightfield_cell_m: f64,
    /// Linear or unilateral tires.
    pub tires: TireModel,
    /// Keep every n-th step in the output trace (1: every step).
    pub sample_every: usize,
    /// Roll added to the initial state, rad: th2(0) = initial th2 + this (default 0). On a
    /// left/right-symmetric road the symmetric motion of the unilateral twin is unstable once
    /// wheels leave the road (roll grows by e^(lambda t) from whatever breaks the symmetry); a seed
    /// far above the solver's own asymmetry (~3e-10 rad in the first 0.1 s) makes that start a
    /// known value rather than round-off: [`SYMMETRIC_ROLL_SEED_RAD`]. See `docs/paper-fidelity.md`,
    /// *Roll of the unilateral twin*.
    pub roll_seed_rad: f64,
    /// Largest number of height samples the road's field may hold (default
    /// [`MAX_FIELD_SAMPLES`](crate::field::MAX_FIELD_SAMPLES)); a caller whose memory budget allows a longer
    /// road raises it.
    pub max_field_samples: usize,
}

/// The roll seed for unilateral runs on left/right-symmetric inputs, rad: 1 urad, a corner height
/// difference l th2 = 1 um, 10^4 times the solver's own asymmetry after 0.1 s (th2 = -1.2e-10 rad,
/// deterministic) and far below any real machine's. With it the peak roll of `forced-sine`'s
/// unilateral twin is 1.0603e-2 rad; round-off-size perturbations of the start move it by < 1e-7,
/// a 3e-10 rad change of the seed by 4.3e-3 (`tests/roll_instability.rs`). The growth rate is the
/// physical finding; the saturated peak depends on the integrator (an independent RK4 of the same
/// body gives 1.8e-2 rad) and is good to a digit or two.
pub const SYMMETRIC_ROLL_SEED_RAD: f64 = 1e-6;

impl TwinConfig {
    /// rapier's substep h = dt / substeps, s, computed as rapier does (`base_dt / num_substeps`):
    /// the step of each implicit motor solve (see [`motor_damping_n_s_m`](crate::numerics::motor_damping_n_s_m)).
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
            roll_seed_rad: 0.0,
            max_field_samples: crate::field::MAX_FIELD_SAMPLES,
        }
    }
}
