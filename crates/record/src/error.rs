//! Why a recording could not be written.

use std::path::PathBuf;

/// Why a recording could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// A path (the output folder, the temporary or the final file) cannot be written.
    #[error("{}: cannot write: {reason}", path.display())]
    Unwritable {
        /// The path.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// The rerun SDK failed.
    #[error("rerun: {stage}: {reason}")]
    Rerun {
        /// What was being written (`series`, `scene`, `blueprint`, `flush`, ...).
        stage: &'static str,
        /// The SDK's message.
        reason: String,
    },
    /// The content cannot be recorded as given (e.g. a trace whose vectors differ in length).
    #[error("cannot record: {scenario}: {reason}")]
    Invalid {
        /// The scenario whose content it is.
        scenario: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl RecordError {
    /// A rerun failure while writing `stage`.
    pub fn rerun(stage: &'static str, e: impl std::fmt::Display) -> RecordError {
        RecordError::Rerun {
            stage,
            reason: e.to_string(),
        }
    }
}
