//! The twin with wheels on an axle suspension, without the analytic model: what it refuses that only
//! wheels have (an actuator force between body and wheel, a wheel's initial state). The
//! compensation of the engine's numerical damping and the step limit of the wheel hop are tested
//! once over both machine files in `twin.rs`.

use ridecheck_machine::{InitialState, Machine, Terrain};
use ridecheck_twin::world::Twin;
use ridecheck_twin::{TwinConfig, TwinError, simulate};

use crate::axle::{AXLE, with_suspension};

#[test]
fn the_twin_with_wheels_refuses_what_it_cannot_run() {
    let m = with_suspension(AXLE);
    let key = |r: Result<_, TwinError>| match r {
        Err(TwinError::InvalidConfig { key, .. }) => key,
        other => panic!("expected a refusal, got {other:?}"),
    };
    let run = |m: &Machine, config: &TwinConfig, u: [f64; 4]| {
        Twin::with_actuator(m, &Terrain::Flat, InitialState::REST, 0.1, config, u).map(|_| ())
    };
    let config = TwinConfig::default();
    assert_eq!(key(run(&m, &config, [f64::NAN, 0.0, 0.0, 0.0])), "actuator");
    let bad_initial = InitialState {
        wheel_q_m: [f64::INFINITY, 0.0, 0.0, 0.0],
        ..InitialState::REST
    };
    assert_eq!(
        key(simulate(&m, &Terrain::Flat, bad_initial, 0.1, &config).map(|_| ())),
        "initial"
    );
}
