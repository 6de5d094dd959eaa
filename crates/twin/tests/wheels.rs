//! The twin with wheels on an axle suspension, without the analytic model: the engine's numerical
//! damping c + k h of both joints (tire and suspension) and its compensation, seen in the energy of
//! an undamped vibration, and the refusals.

use ridecheck_machine::{AxleSuspension, InitialState, Machine, Terrain, Wheel};
use ridecheck_twin::numerics::p_max_bound_rad_s;
use ridecheck_twin::world::{Twin, TwinSample};
use ridecheck_twin::{TwinConfig, TwinError, simulate};

#[path = "support/axle.rs"]
mod axle;
use axle::{AXLE, with_suspension};

/// Heave and wheel hop, no rotation: the springs stay vertical and the energy about rest is exactly
/// the quadratic form below.
const HEAVE_HOP: InitialState = InitialState {
    q: [0.0; 3],
    qd: [0.1, 0.0, 0.0],
    wheel_q_m: [0.0; 4],
    wheel_qd_m_s: [-0.3; 4],
};

/// Kinetic energy plus the springs' energy about the static equilibrium, J (linear springs and
/// gravity: the preloads and the weights cancel in it).
fn energy_j(m: &Machine, s: &TwinSample) -> f64 {
    let susp = m.suspension.unwrap();
    let wheels = s.wheels.expect("the wheels of a machine with a suspension");
    let mut e =
        0.5 * (m.mass_kg * s.qd[0].powi(2) + m.j1_pitch_kg_m2 * s.qd[1].powi(2) + m.j2_roll_kg_m2 * s.qd[2].powi(2));
    for w in Wheel::ALL {
        let (i, a) = (w.index(), susp.of(w));
        e += 0.5 * a.m_u_kg * wheels.zd_m_s[i].powi(2);
        e += 0.5 * a.k_s_n_m * wheels.travel_m[i].powi(2);
        e += 0.5 * m.k_n_m * s.deflection_m[i].powi(2);
    }
    e
}

/// Relative change of the energy after 1 s of undamped vibration.
fn energy_change(compensate_damping: bool) -> f64 {
    let m = with_suspension(AxleSuspension { c_s_n_s_m: 0.0, ..AXLE });
    let m = Machine { c_n_s_m: 0.0, ..m };
    let config = TwinConfig {
        compensate_damping,
        ..TwinConfig::default()
    };
    let mut twin = Twin::new(&m, &Terrain::Flat, HEAVE_HOP, 1.0, &config).unwrap();
    let e0 = energy_j(&m, &twin.sample());
    for _ in 0..twin.n_steps() {
        twin.step();
    }
    (energy_j(&m, &twin.sample()) - e0) / e0
}

/// Largest relative energy change allowed of the compensated undamped run over 1 s: no numerical
/// damping is left (the floor MIN_IMPLICIT_DAMPING_N_S_M takes 1e-8 of it); measured 2.8e-6, the
/// second-order error of the sampled state.
const COMPENSATED_ENERGY_DRIFT: f64 = 1e-4;

/// Smallest energy loss of the uncompensated undamped run over 1 s: the tire's numerical damper
/// k h = 62.5 N s/m on a 250 kg wheel on 2.6e6 N/m (zeta 1.2e-3 at 102 rad/s) takes
/// 1 - exp(-2 zeta p t) = 22 % of the hop energy (measured: 16 % of the total, heave included);
/// the bound is well below that and far above the compensated drift.
const UNCOMPENSATED_ENERGY_LOSS: f64 = 0.1;

#[test]
fn compensation_removes_the_numerical_damping_of_both_joints() {
    let compensated = energy_change(true);
    let plain = energy_change(false);
    println!("energy change over 1 s: compensated {compensated:.2e}, uncompensated {plain:.2e}");
    assert!(compensated.abs() < COMPENSATED_ENERGY_DRIFT, "{compensated:e}");
    assert!(plain < -UNCOMPENSATED_ENERGY_LOSS, "{plain:e}");
}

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
    // The wheel hop (about 102 rad/s) at h = 1e-2 s: p h > MAX_P_H.
    let coarse = TwinConfig {
        dt_s: 1e-2,
        substeps: 1,
        ..config
    };
    assert!(matches!(
        run(&m, &coarse, [0.0; 4]),
        Err(TwinError::StepTooLarge { .. })
    ));
    let bound = p_max_bound_rad_s(&m, &m.suspension.unwrap());
    // sqrt((k + k_s) / m_u) = 102 rad/s is a lower bound of the largest pulsation.
    assert!(bound >= ((m.k_n_m + AXLE.k_s_n_m) / AXLE.m_u_kg).sqrt(), "{bound}");
}
