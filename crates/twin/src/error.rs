//! Why a twin run is refused: [`TwinError`].

use ridecheck_machine::show;
use thiserror::Error;

/// Why a twin run was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TwinError {
    /// The time step (`dt_s`, with `substeps`) is too large for the stiffest mode (see
    /// [`MAX_P_H`](crate::numerics::MAX_P_H)).
    #[error(
        "time step `dt_s` = {} s ({substeps} substeps) is too large for {mode}: p_max h = {} for p_max = {} rad/s, the stable limit used is {limit}",
        show(*dt_s),
        show(*p_h),
        show(*p_max_rad_s)
    )]
    StepTooLarge {
        /// Requested step, s.
        dt_s: f64,
        /// The mode whose pulsation bounds the step, in words.
        mode: &'static str,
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
    #[error("twin setting `{key}`: {reason}")]
    InvalidConfig {
        /// The setting.
        key: &'static str,
        /// Why.
        reason: String,
    },
}

/// A [`TwinError::InvalidConfig`] for `key`.
pub(crate) fn invalid(key: &'static str, reason: impl Into<String>) -> TwinError {
    TwinError::InvalidConfig {
        key,
        reason: reason.into(),
    }
}
