//! The machine-level checks ([`check_machine`]): they depend on the machine only, not on a run.

use ridecheck_machine::Machine;
use ridecheck_model::{Matrices, Variant, modes::modes, try_machine_modes};

use crate::decoupling::heave_pitch_coupling;
use crate::paper::paper_coefficients;
use crate::{Assumption, Thresholds};

/// The machine-level checks: heave-pitch coupling of the modes and the paper's printed coefficients.
///
/// The coupling is judged on the machine's own body modes (the 7-DOF model's on a machine with an
/// axle suspension); the printed coefficients of eq. (7) are a matter of the paper's 3-DOF body on
/// its tires, so that check compares the 3-DOF matrices on any machine.
pub fn check_machine(scenario: &str, machine: &Machine, th: &Thresholds) -> Vec<Assumption> {
    let derived = modes(&Matrices::new(machine, Variant::Derived));
    let printed = modes(&Matrices::new(machine, Variant::PrintedEq7));
    let own = try_machine_modes(machine).map_or_else(|_| derived.clone(), |m| m.body);
    vec![
        heave_pitch_coupling(scenario, machine, &own, th),
        paper_coefficients(scenario, &derived, &printed, th),
    ]
}
