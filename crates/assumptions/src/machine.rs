//! The machine-level checks ([`check_machine`]): they depend on the machine only, not on a run.

use ridecheck_machine::Machine;
use ridecheck_model::{Matrices, Variant, modes};

use crate::decoupling::heave_pitch_coupling;
use crate::paper::paper_coefficients;
use crate::{Assumption, Thresholds};

/// The machine-level checks: heave-pitch coupling of the modes and the paper's printed coefficients.
pub fn check_machine(scenario: &str, machine: &Machine, th: &Thresholds) -> Vec<Assumption> {
    let derived = modes(&Matrices::new(machine, Variant::Derived));
    let printed = modes(&Matrices::new(machine, Variant::PrintedEq7));
    vec![
        heave_pitch_coupling(scenario, machine, &derived, th),
        paper_coefficients(scenario, &derived, &printed, th),
    ]
}
