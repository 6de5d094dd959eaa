//! The machine files of `validation/machines` that the twin's tests of one behaviour run over: the
//! paper's machine and the one with an axle suspension.

use ridecheck_machine::Machine;

/// The paper's machine (3-DOF) and the axle-suspension machine (7-DOF), by file name.
pub const MACHINE_FILES: [&str; 2] = ["mmt45.toml", "mmt45-axle-suspension.toml"];

/// A machine file of `validation/machines`.
pub fn machine_file(name: &str) -> Machine {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines");
    Machine::load(&dir.join(name)).expect("the machine file loads")
}
