//! The model's integration tests, one module per behaviour
//! (one test binary for the crate: one link, the helpers compiled once).

mod common;

mod closed_forms;
mod crests;
mod load_coefficient;
mod machines;
mod rk4;
mod spectral;
mod wheels;
