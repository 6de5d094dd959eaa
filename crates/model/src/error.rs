//! Why the analytic model cannot be computed: the one error type of the model, below every module
//! that returns it (the checks that raise it are in [`crate::bounds`]).

use ridecheck_machine::show;

/// Why the analytic model cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// An entry of the matrices is not finite or too large for the eigen solvers.
    #[error(
        "the model's matrices overflow: {matrix} has an entry {value:.3e}, beyond the {limit:e} that the eigen solvers can square ({} variant)",
        variant
    )]
    Overflow {
        /// Which product, e.g. `M^-1 K`.
        matrix: &'static str,
        /// The largest entry in magnitude (or the first one that is not finite).
        value: f64,
        /// [`MAX_RATE_MATRIX_ENTRY`](crate::bounds::MAX_RATE_MATRIX_ENTRY).
        limit: f64,
        /// The variant of the matrices (`derived` or `printed_eq7`).
        variant: &'static str,
    },
    /// The argument of the step's exponential is too large.
    #[error(
        "the step's matrix exponential is out of range: |A h|_1 = {norm_1:.3e} at h = {} s, beyond {limit:e} (the model is too stiff or too damped for this step)",
        show(*dt_s)
    )]
    Exponential {
        /// The step, s.
        dt_s: f64,
        /// 1-norm of the augmented matrix.
        norm_1: f64,
        /// [`MAX_EXPONENTIAL_NORM_1`](crate::bounds::MAX_EXPONENTIAL_NORM_1).
        limit: f64,
    },
    /// The step is not a finite number > 0.
    #[error("the step must be a finite number > 0, found {} s", show(*dt_s))]
    Step {
        /// The step, s.
        dt_s: f64,
    },
    /// [`Variant::PrintedEq7`](crate::Variant::PrintedEq7) was asked of a machine with an axle
    /// suspension: the paper prints only its 3-DOF system (eq. 6-7), and the 7-DOF model has no
    /// printed variant.
    #[error(
        "the printed matrices of eq. (7) are the paper's 3-DOF system: a machine with an axle suspension (7-DOF) has no printed variant"
    )]
    PrintedWheeled,
    /// A run's setting is impossible (e.g. a control period that is not a whole number of steps).
    #[error("key `{key}`: {reason}")]
    Invalid {
        /// The setting, as a scenario file names it.
        key: &'static str,
        /// Why.
        reason: String,
    },
    /// The eigen decomposition did not give three modes.
    #[error("the modes cannot be computed: {reason}")]
    Modes {
        /// What went wrong.
        reason: String,
    },
}
