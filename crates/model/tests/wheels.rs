//! The 7-DOF full-vehicle model (groundwork): its reduction to the paper's 3-DOF model, symmetry and
//! static equilibrium, and the exact response against the frequency response's steady state. (The
//! frequency response at w = 0 is tested with the paper's machine's static limit in `spectral.rs`.)

use std::f64::consts::TAU;

use nalgebra::Complex;
use ridecheck_machine::{AxleSuspension, Coord, Machine, Suspension, Terrain, Track, Wheel};
use ridecheck_model::{
    Variant,
    frequency::wheeled_frequency_response,
    modes::{HopPattern, ModeLabel, modes, wheeled_modes, wheeled_undamped_modes},
    plant::{WHEEL_OFFSET, WheeledMatrices, rigid_limit},
    response::{RoadInputs, WheeledState, WheeledStepper},
};

/// A plausible test suspension: m_u 150 kg, k_s 1.5e5 N/m, c_s 8e3 N s/m per wheel.
fn test_axle() -> AxleSuspension {
    AxleSuspension {
        m_u_kg: 150.0,
        k_s_n_m: 1.5e5,
        c_s_n_s_m: 8e3,
        travel_m: None,
    }
}

fn both(axle: AxleSuspension) -> Suspension {
    Suspension {
        front: axle,
        rear: axle,
    }
}

/// Unequal axles and l1 != l2: nothing symmetric front to rear.
fn uneven() -> (Machine, Suspension) {
    let machine = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let suspension = Suspension {
        front: test_axle(),
        rear: AxleSuspension {
            m_u_kg: 120.0,
            k_s_n_m: 2.2e5,
            c_s_n_s_m: 6e3,
            travel_m: None,
        },
    };
    (machine, suspension)
}

/// Relative error of each body mode's undamped pulsation against the 3-DOF mode of the same label.
fn body_errors(seven: &WheeledMatrices, three: &ridecheck_model::Matrices) -> [f64; 3] {
    let (body, _) = wheeled_undamped_modes(seven);
    let reference = modes(three);
    Coord::ALL.map(|c| {
        let p3 = reference.undamped_of(c).p_rad_s;
        (body[c.index()].p_rad_s - p3).abs() / p3
    })
}

/// Width allowed around the asymptotic log-log slope of an error (1 for 1/k_s and for m_u): the
/// next term of the expansion shifts the slope between the last two points by ~1e-2 (k/k_s = 2.5e-2
/// at k_s = 1e8) and the other limit's floor by ~1e-3.
const SLOPE_TOL: f64 = 0.05;

/// The coefficient of the 1/k_s error, err k_s / k -> 1/2 (p ~ sqrt of the series stiffness
/// k k_s / (k + k_s)): at k_s = 1e9 the second-order term is 3/4 (k/k_s) relative = 1.9e-3, the
/// m_u floor (m_u = 1e-8 m: 2 m_u l1^2 / J1 = 3e-7 in pitch) 2.6e-4 relative.
const COEFF_REL_TOL: f64 = 5e-3;

#[test]
fn body_modes_tend_to_the_3dof_modes_like_1_over_k_s() {
    let machine = Machine::paper_mmt45();
    let three = rigid_limit(&machine);
    let m_u = machine.mass_kg * 1e-8;
    let k_s_values = [1e6, 1e7, 1e8, 1e9];
    let errors: Vec<[f64; 3]> = k_s_values
        .iter()
        .map(|&k_s| {
            let axle = AxleSuspension {
                m_u_kg: m_u,
                k_s_n_m: k_s,
                c_s_n_s_m: 0.0,
                travel_m: None,
            };
            body_errors(&WheeledMatrices::new(&machine, &both(axle)), &three)
        })
        .collect();
    for (k_s, e) in k_s_values.iter().zip(&errors) {
        let e = e.map(|x| format!("{x:.4e}"));
        println!("k_s = {k_s:e} N/m: relative error of p (heave, pitch, roll) = {e:?}");
    }
    for c in 0..3 {
        for pair in errors.windows(2) {
            assert!(pair[1][c] < pair[0][c], "mode {c}: not decreasing {errors:?}");
        }
        let slope = (errors[3][c] / errors[2][c]).log10();
        println!("mode {c}: log-log slope over the last decade {slope:.4}");
        assert!((slope + 1.0).abs() < SLOPE_TOL, "mode {c}: slope {slope}");
        let coeff = errors[3][c] * k_s_values[3] / machine.k_n_m;
        println!("mode {c}: err k_s / k at k_s = 1e9: {coeff:.5}");
        assert!(
            (coeff - 0.5).abs() < 0.5 * COEFF_REL_TOL,
            "mode {c}: err k_s / k = {coeff}"
        );
    }
}

#[test]
fn body_modes_tend_to_the_3dof_modes_like_m_u() {
    // The spring error removed: the 3-DOF reference has the series stiffness k k_s / (k + k_s).
    let machine = Machine::paper_mmt45();
    let k_s = 1e9;
    let series = Machine {
        k_n_m: machine.k_n_m * k_s / (machine.k_n_m + k_s),
        ..machine.clone()
    };
    let three = ridecheck_model::Matrices::new(&series, Variant::Derived);
    let ratios = [1e-5, 1e-4, 1e-3];
    let errors: Vec<[f64; 3]> = ratios
        .iter()
        .map(|&r| {
            let axle = AxleSuspension {
                m_u_kg: machine.mass_kg * r,
                k_s_n_m: k_s,
                c_s_n_s_m: 0.0,
                travel_m: None,
            };
            body_errors(&WheeledMatrices::new(&machine, &both(axle)), &three)
        })
        .collect();
    for (r, e) in ratios.iter().zip(&errors) {
        let e = e.map(|x| format!("{x:.4e}"));
        println!("m_u = {r:e} m: relative error of p (heave, pitch, roll) = {e:?}");
    }
    for c in 0..3 {
        for pair in errors.windows(2) {
            let slope = (pair[1][c] / pair[0][c]).log10();
            println!("mode {c}: log-log slope {slope:.4}");
            assert!((slope - 1.0).abs() < SLOPE_TOL, "mode {c}: slope {slope} in {errors:?}");
        }
    }
}

/// Eigenvalues of a 7x7 symmetric matrix with entries up to ~2e4 s^-2: rounding only.
const P_REL_TOL: f64 = 1e-10;
/// Share of kinetic energy that tells a body mode from a wheel-hop mode on the test suspension: the
/// body and wheel masses differ by 27x and their pulsations by 3x or more.
const SHARE_SPLIT: f64 = 0.9;

#[test]
fn test_suspension_has_three_body_and_four_hop_modes() {
    let machine = Machine::paper_mmt45();
    let axle = test_axle();
    let m = WheeledMatrices::new(&machine, &both(axle));
    let modes = wheeled_modes(&m).unwrap();
    for (c, mode) in Coord::ALL.iter().zip(&modes.body) {
        assert_eq!(mode.label, ModeLabel::Body(*c));
        assert!(mode.body_share > SHARE_SPLIT, "{mode:?}");
        assert!(mode.shape[c.index()] > 0.0);
    }
    for (p, mode) in HopPattern::ALL.iter().zip(&modes.hop) {
        assert_eq!(mode.label, ModeLabel::Hop(*p));
        assert!(mode.body_share < 1.0 - SHARE_SPLIT, "{mode:?}");
        // The wheel part follows its pattern.
        let signs = p.signs();
        let lead = mode.shape[WHEEL_OFFSET];
        for (w, sign) in signs.iter().enumerate() {
            assert!(mode.shape[WHEEL_OFFSET + w] * lead * sign > 0.0, "{p:?}: {mode:?}");
        }
    }
    // Warp moves no body coordinate (equal axles, l1 = l2): p^2 = (k_s + k) / m_u, and its damped
    // mode zeta = (c_s + c) / (2 sqrt((k_s + k) m_u)), in closed form.
    let warp = &modes.hop[3];
    let p = ((axle.k_s_n_m + machine.k_n_m) / axle.m_u_kg).sqrt();
    assert!((warp.p_rad_s - p).abs() / p < P_REL_TOL, "{warp:?} vs {p}");
    let zeta = (axle.c_s_n_s_m + machine.c_n_s_m) / (2.0 * ((axle.k_s_n_m + machine.k_n_m) * axle.m_u_kg).sqrt());
    let damped = &modes.damped_hop[3];
    assert!((damped.omega_n_rad_s - p).abs() / p < P_REL_TOL, "{damped:?}");
    assert!((damped.zeta - zeta).abs() < P_REL_TOL, "{damped:?} vs {zeta}");
    for d in modes.damped_body.iter().chain(&modes.damped_hop) {
        assert!(d.zeta > 0.0 && d.omega_n_rad_s > 0.0, "{d:?}");
    }
}

/// Roll left by rounding under a left-right symmetric road, relative to the pitch and heave motion
/// (rad per rad, m per m): the exponential's rounding, ~1e-16 per entry, summed over 2,000 steps.
const SYMMETRY_TOL: f64 = 1e-10;

#[test]
fn symmetric_road_gives_no_roll_and_the_rest_state_stays() {
    let (machine, suspension) = uneven();
    let bump = |track| Terrain::Bump {
        height_m: 0.05,
        length_m: 1.3,
        start_x_m: 3.0,
        track,
    };
    let trace = crate::common::response7(
        &machine,
        &suspension,
        &bump(Track::Both),
        None,
        WheeledState::REST,
        2.0,
        1e-3,
    )
    .unwrap();
    let max = |f: &dyn Fn(usize) -> f64| (0..trace.len()).map(f).fold(0.0f64, |a, x| a.max(x.abs()));
    let pitch = max(&|n| trace.q[n][1]);
    let heave = max(&|n| trace.q[n][0]);
    assert!(pitch > 0.0 && heave > 0.0);
    assert!(
        max(&|n| trace.q[n][2]) < SYMMETRY_TOL * pitch,
        "roll under a symmetric road"
    );
    for (r, l) in [
        (Wheel::FrontRight, Wheel::FrontLeft),
        (Wheel::RearRight, Wheel::RearLeft),
    ] {
        let (r, l) = (WHEEL_OFFSET + r.index(), WHEEL_OFFSET + l.index());
        assert!(max(&|n| trace.q[n][r] - trace.q[n][l]) < SYMMETRY_TOL * heave);
    }
    // The same bump under one track rolls the body.
    let one = crate::common::response7(
        &machine,
        &suspension,
        &bump(Track::Left),
        None,
        WheeledState::REST,
        2.0,
        1e-3,
    )
    .unwrap();
    let roll = (0..one.len()).map(|n| one.q[n][2].abs()).fold(0.0, f64::max);
    assert!(roll > 1e3 * SYMMETRY_TOL * pitch, "roll {roll}");
    // At rest on a flat road: nothing moves, the forces are the static loads, exactly.
    let rest = crate::common::response7(
        &machine,
        &suspension,
        &Terrain::Flat,
        None,
        WheeledState::REST,
        1.0,
        1e-3,
    )
    .unwrap();
    let body = machine.static_loads_n();
    for n in 0..rest.len() {
        assert_eq!(rest.q[n], [0.0; 7]);
        assert_eq!(rest.qdd[n], [0.0; 7]);
        assert_eq!(rest.suspension_force_n[n], body);
        for w in Wheel::ALL {
            let m_u = suspension.of(w).m_u_kg;
            assert_eq!(rest.tire_force_n[n][w.index()], body[w.index()] + m_u * machine.g_m_s2);
        }
    }
}

/// Exact response (FOH at h = 1e-4 s) against the steady state of the frequency response on a 2 Hz
/// sinusoid, q as a fraction of its amplitude: the linear interpolation of a sinusoidal road errs by
/// h^2 w^2 / 12 = 1.3e-7 of its amplitude on average over a step (measured 1.3e-7 on q); the
/// transient has decayed by e^-40 after 12 s.
const STEADY_Q_REL_TOL: f64 = 1e-6;

/// The same for q'', the tire and suspension forces and the travel, as fractions of their
/// amplitudes: they are small differences (the tire deflection is ~1e-2 of the road), which
/// amplify the error of q by up to ~100 (measured worst 1.7e-5, on a wheel's acceleration; 1.3e-3
/// at h = 1e-3 s, so O(h^2)).
const STEADY_REL_TOL: f64 = 5e-5;

#[test]
fn exact_response_matches_the_steady_state_of_the_frequency_response() {
    let (machine, suspension) = uneven();
    let m = WheeledMatrices::new(&machine, &suspension);
    let omega = TAU * 2.0;
    // One complex amplitude per wheel: two tracks of different phase, the rear delayed.
    let amplitude = [0.02, 0.015, 0.02, 0.015];
    let phase = [0.0, 1.1, -0.9, 0.2];
    let road = move |t: f64| -> RoadInputs {
        (
            std::array::from_fn(|w| amplitude[w] * (omega * t + phase[w]).cos()),
            std::array::from_fn(|w| -amplitude[w] * omega * (omega * t + phase[w]).sin()),
        )
    };
    let dt = 1e-4;
    let stepper = WheeledStepper::try_new(&machine, &m, dt).unwrap();
    let trace = crate::common::run7(&stepper, &machine, &road, None, WheeledState::REST, 130_000);
    let frf = wheeled_frequency_response(&m, omega).unwrap();
    let z: [Complex<f64>; 4] = std::array::from_fn(|w| Complex::from_polar(amplitude[w], phase[w]));
    let steady = |h: &dyn Fn(usize) -> Complex<f64>| (0..4).map(|j| h(j) * z[j]).sum::<Complex<f64>>();
    let body = machine.static_loads_n();
    let mut worst = 0.0f64;
    let mut worst_q = 0.0f64;
    for i in 0..7 {
        let q_amp = steady(&|j| frf.q[(i, j)]);
        let qdd_amp = steady(&|j| frf.qdd[(i, j)]);
        for n in (120_000..=130_000).step_by(7) {
            let e = Complex::from_polar(1.0, omega * trace.t_s[n]);
            let err = (trace.q[n][i] - (q_amp * e).re).abs() / q_amp.norm();
            worst = worst.max(err);
            assert!(err < STEADY_Q_REL_TOL, "q[{i}] at {}: {err:e}", trace.t_s[n]);
            worst_q = worst_q.max(err);
            let err = (trace.qdd[n][i] - (qdd_amp * e).re).abs() / qdd_amp.norm();
            worst = worst.max(err);
            assert!(err < STEADY_REL_TOL, "qdd[{i}] at {}: {err:e}", trace.t_s[n]);
        }
    }
    for (w, &load) in body.iter().enumerate() {
        let tire = steady(&|j| frf.tire_force_n[(w, j)]);
        let susp = steady(&|j| frf.suspension_force_n[(w, j)]);
        let travel = steady(&|j| frf.suspension_travel_m[(w, j)]);
        let m_u = m.mass_diagonal()[WHEEL_OFFSET + w];
        for n in (120_000..=130_000).step_by(7) {
            let e = Complex::from_polar(1.0, omega * trace.t_s[n]);
            let dyn_tire = trace.tire_force_n[n][w] - load - m_u * machine.g_m_s2;
            let err = (dyn_tire - (tire * e).re).abs() / tire.norm();
            worst = worst.max(err);
            assert!(err < STEADY_REL_TOL, "tire {w}: {err:e}");
            let err = (trace.suspension_force_n[n][w] - load - (susp * e).re).abs() / susp.norm();
            worst = worst.max(err);
            assert!(err < STEADY_REL_TOL, "suspension force {w}: {err:e}");
            let err = (trace.suspension_travel_m[n][w] - (travel * e).re).abs() / travel.norm();
            worst = worst.max(err);
            assert!(err < STEADY_REL_TOL, "travel {w}: {err:e}");
        }
    }
    println!("worst relative error against the steady state: {worst:e} (q alone: {worst_q:e})");
}

/// The exact response to sampled-and-held sinusoidal actuator forces (h = 1e-4 s) against the
/// actuator columns of the frequency response, q as a fraction of its amplitude: a zero-order hold
/// passes the sinusoid delayed by h/2 and scaled by sinc(w h / 2) (corrected for here) plus images
/// at w +- 2 pi / h, which the body and wheels attenuate by at least (w h / 2 pi)^2 ~ 1e-7 (a crude
/// bound: measured 5.8e-12 in all); the transient has decayed by e^-40.
const ZOH_REL_TOL: f64 = 1e-6;

#[test]
fn held_actuator_forces_match_the_frequency_response() {
    let (machine, suspension) = uneven();
    let m = WheeledMatrices::new(&machine, &suspension);
    let omega = TAU * 3.0;
    let amplitude = [900.0, -400.0, 0.0, 650.0];
    let phase = [0.0, 0.7, 0.0, -1.3];
    let actuator = move |t: f64| std::array::from_fn(|w| amplitude[w] * (omega * t + phase[w]).cos());
    let dt = 1e-4;
    let flat = |_t: f64| -> RoadInputs { ([0.0; 4], [0.0; 4]) };
    let stepper = WheeledStepper::try_new(&machine, &m, dt).unwrap();
    let trace = crate::common::run7(&stepper, &machine, &flat, Some(&actuator), WheeledState::REST, 130_000);
    let frf = wheeled_frequency_response(&m, omega).unwrap();
    let hold = (0.5 * omega * dt).sin() / (0.5 * omega * dt) * Complex::from_polar(1.0, -0.5 * omega * dt);
    let mut worst = 0.0f64;
    for i in 0..7 {
        let amp = (0..4)
            .map(|j| frf.q[(i, 4 + j)] * Complex::from_polar(amplitude[j], phase[j]))
            .sum::<Complex<f64>>()
            * hold;
        for n in (120_000..=130_000).step_by(7) {
            let expect = (amp * Complex::from_polar(1.0, omega * trace.t_s[n])).re;
            let err = (trace.q[n][i] - expect).abs() / amp.norm();
            worst = worst.max(err);
            assert!(err < ZOH_REL_TOL, "q[{i}] at {}: {err:e}", trace.t_s[n]);
        }
    }
    println!("worst relative error against the held frequency response: {worst:e}");
}
