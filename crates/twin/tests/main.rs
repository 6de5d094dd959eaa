//! The twin's integration tests, one module per behaviour
//! (one test binary for the crate: one link, the helpers compiled once).

#[path = "support/axle.rs"]
mod axle;
#[path = "support/machine_files.rs"]
mod machine_files;
#[path = "support/roll.rs"]
mod roll;

mod roll_instability;
mod suspension;
mod twin;
mod unilateral;
mod wheels;
