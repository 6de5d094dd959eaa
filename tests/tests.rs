//! End-to-end tests of ridecheck: one binary (`autotests = false`), one module per behaviour.

mod machine_files;
mod model_vs_closed_forms;
mod twin_vs_model;
mod scenarios;
mod cli;
mod recordings;
mod assumptions;
