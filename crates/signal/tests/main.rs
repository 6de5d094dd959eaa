//! The signal crate's integration tests, one module per behaviour
//! (one test binary for the crate: one link, the helpers compiled once).

mod common;

mod bands;
mod comfort;
mod cross;
mod exposure;
mod iir;
mod weighting;
mod welch;
