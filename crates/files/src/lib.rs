//! `ridecheck_files`: the files of a run, at the edge of the harness; no machine fact and no physics.
//!
//! - [`input_file`]: the one reader of input files (machine, scenario and thresholds TOML, CSV road
//!   profiles): a regular file only (a FIFO or `/dev/zero` is refused before it is opened), up to a
//!   stated size ([`MAX_TOML_BYTES`], [`MAX_PROFILE_BYTES`]).
//! - [`atomic_file`]: outputs (reports, JSON, recordings) written under a unique temporary name,
//!   synced and renamed whole ([`write_atomic`]); stale temporaries of dead processes removed
//!   ([`remove_stale_temporaries`]).
//!
//! The lock of an output folder (`flock`) is taken where the outputs of a run are planned
//! (`ridecheck_validate::output_files`), the one place that knows which folders a run writes.

#![deny(missing_docs)]

pub mod atomic_file;
pub mod input_file;

pub use atomic_file::{
    AtomicFile, WriteError, check_writable, final_target, remove_stale_temporaries, remove_temporaries_under_lock,
    special_kind, write_atomic,
};
pub use input_file::{MAX_PROFILE_BYTES, MAX_TOML_BYTES, ReadError, read_text};
