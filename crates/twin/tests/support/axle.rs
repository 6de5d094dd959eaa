//! The axle suspension of `validation/machines/mmt45-axle-suspension.toml` under the paper's body,
//! shared by the tests of the twin with wheels.

use ridecheck_machine::{AxleSuspension, Machine, Suspension};

/// The axle suspension of `validation/machines/mmt45-axle-suspension.toml`.
pub const AXLE: AxleSuspension = AxleSuspension {
    m_u_kg: 250.0,
    k_s_n_m: 9.2e4,
    c_s_n_s_m: 5.8e3,
    travel_m: Some(0.15),
};

/// The paper's machine on `axle` front and rear.
pub fn with_suspension(axle: AxleSuspension) -> Machine {
    Machine {
        suspension: Some(Suspension {
            front: axle,
            rear: axle,
        }),
        ..Machine::paper_mmt45()
    }
}
