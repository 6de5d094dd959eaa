//! The error of a value refused by its key's rule: the key and the reason, which the reader of a
//! file turns into a [`LoadError`](crate::LoadError) naming the file.

/// A value refused, naming the key to change (as its file writes it, with its table:
/// `suspension.front.travel_m`, `seat.x_m`) and why. The reader of the file adds the file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("key `{key}`: {reason}")]
pub struct KeyError {
    /// The key.
    pub key: &'static str,
    /// Why its value is refused.
    pub reason: String,
}

impl KeyError {
    /// `key` refused for `reason`.
    pub fn new(key: &'static str, reason: impl Into<String>) -> KeyError {
        KeyError {
            key,
            reason: reason.into(),
        }
    }
}
