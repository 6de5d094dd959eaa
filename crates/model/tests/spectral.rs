//! The frequency-domain model of a travelling machine on a random two-track road: its transfer
//! functions against the steady state and the exact time-domain response, its limits and symmetries,
//! the wheelbase notches, and the band RMS against closed forms and a long time-domain run.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use nalgebra::Complex;
use ridecheck_machine::{Coord, InitialState, Machine, RoadProfile, Suspension, Terrain, Trace, Wheel};
use ridecheck_model::{
    Matrices, SpectralModel, Variant,
    frequency::{steady_state, wheeled_frequency_response},
    plant::{WHEEL_OFFSET, WheeledMatrices},
    response,
    response::{RoadInputs, WheeledState, WheeledStepper},
    spectral::{
        OUTPUT_COUNT, Output, PowerLawRoad, RoadSpectrum, SpectralError, TrackTransfer, wheel_transfer,
        wheelbase_notches,
    },
    try_response_every,
};

/// The same products and sums as `steady_state`, possibly in another order: rounding only.
const SAME_ARITHMETIC_REL_TOL: f64 = 1e-12;
/// Quantities that vanish in exact arithmetic (a decoupled coordinate, a notch), relative to the
/// size of the transfer functions they are built from: rounding of a 3x3 (or, with wheels, 7x7)
/// complex inverse.
const ZERO_REL_TOL: f64 = 1e-12;

fn paper() -> Machine {
    Machine::paper_mmt45()
}

/// l1 != l2: heave and pitch couple (K[z, th1] = 2 k (l1 - l2)); the same wheelbase and speed.
/// Front-heavy (l1 != l2 couples heave and pitch, eq. 7), with a seat off the centre of mass on
/// every axis so that the seat outputs carry pitch and roll.
fn coupled() -> Machine {
    Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        seat: ridecheck_machine::Seat {
            x_m: 0.8,
            y_m: 0.4,
            z_m: 1.2,
        },
        ..paper()
    }
}

/// Every machine file of `validation/machines` (with and without `[suspension]`).
fn machine_files() -> Vec<Machine> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/machines");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("the machine files")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    paths.sort();
    let machines: Vec<Machine> = paths
        .iter()
        .map(|p| Machine::load(p).expect("a valid machine file"))
        .collect();
    assert!(machines.iter().any(|m| m.suspension.is_some()) && machines.iter().any(|m| m.suspension.is_none()));
    machines
}

fn model(machine: &Machine) -> SpectralModel {
    SpectralModel::new(machine, Variant::Derived).expect("the machine moves and its modes exist")
}

fn cplx(re: f64, im: f64) -> Complex<f64> {
    Complex::new(re, im)
}

/// Largest |a - b| over the outputs, relative to the largest |b|.
fn rel_diff(a: &[Complex<f64>], b: &[Complex<f64>]) -> f64 {
    let scale = b.iter().map(|x| x.norm()).fold(0.0, f64::max);
    a.iter().zip(b).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max) / scale
}

/// The outputs of a steady state, in the order of `Output::ALL` (the seat's by its kinematics
/// matrix applied to q'').
fn steady_outputs(
    machine: &Machine,
    matrices: &Matrices,
    omega: f64,
    road: [Complex<f64>; 4],
) -> [Complex<f64>; OUTPUT_COUNT] {
    let s = steady_state(machine, matrices, omega, road);
    let l = machine.seat.kinematics();
    Output::ALL.map(|y| match y {
        Output::Q(c) => s.q[c.index()],
        Output::Qdd(c) => s.qdd[c.index()],
        Output::TireForce(w) => s.dynamic_force_n[w.index()],
        Output::SeatAccel(a) => (0..3).map(|c| s.qdd[c] * l[a.index()][c]).sum(),
    })
}

#[test]
fn per_wheel_transfer_is_the_steady_state_per_unit_road() {
    for machine in [paper(), coupled()] {
        for variant in Variant::ALL {
            let matrices = Matrices::new(&machine, variant);
            for omega in [0.0, 3.0, 50.0, 120.0, 400.0] {
                let h = wheel_transfer(&machine, &matrices, omega).unwrap();
                for wheel in Wheel::ALL {
                    let mut road = [cplx(0.0, 0.0); 4];
                    road[wheel.index()] = cplx(1.0, 0.0);
                    let expect = steady_outputs(&machine, &matrices, omega, road);
                    let got = Output::ALL.map(|y| h.get(y, wheel));
                    let err = rel_diff(&got, &expect);
                    assert!(
                        err < SAME_ARITHMETIC_REL_TOL,
                        "{variant:?} w = {omega} {wheel:?}: {err:e}"
                    );
                }
            }
        }
    }
}

#[test]
fn track_transfer_is_the_steady_state_with_the_rear_delayed() {
    for machine in [paper(), coupled()] {
        let m = model(&machine);
        let tau = machine.wheelbase_m() / machine.speed_m_s;
        for omega in [0.7, 4.4, 50.0, 99.0] {
            let t = m.track_transfer(omega).unwrap();
            let (zl, zr) = (cplx(0.3, -0.2), cplx(-0.1, 0.5));
            let delay = Complex::from_polar(1.0, -omega * tau);
            // Wheel order fd, fs, sd, ss: right, left, right delayed, left delayed.
            let road = [zr, zl, zr * delay, zl * delay];
            let expect = steady_outputs(&machine, &m.matrices, omega, road);
            let got = Output::ALL.map(|y| t.left_of(y) * zl + t.right_of(y) * zr);
            let err = rel_diff(&got, &expect);
            assert!(err < SAME_ARITHMETIC_REL_TOL, "w = {omega}: {err:e}");
            // h_L = s + a, h_R = s - a.
            let (s, a) = ((zl + zr) * 0.5, (zl - zr) * 0.5);
            let split = Output::ALL.map(|y| t.symmetric_of(y) * s + t.antisymmetric_of(y) * a);
            let err = rel_diff(&split, &expect);
            assert!(err < SAME_ARITHMETIC_REL_TOL, "w = {omega}, s/a: {err:e}");
        }
    }
}

/// The one output of a trace sample that `y` names (tire forces without the static load).
fn trace_output(trace: &Trace, i: usize, y: Output) -> f64 {
    match y {
        Output::Q(c) => trace.q[i][c.index()],
        Output::Qdd(c) => trace.qdd[i][c.index()],
        Output::TireForce(w) => trace.dynamic_force_n(i)[w.index()],
        Output::SeatAccel(a) => trace.seat_accel_m_s2[i][a.index()],
    }
}

/// Exact time response on a sine road with a crest angle (left and right out of phase) vs the track
/// transfers, on every machine file (the 3-DOF and the 7-DOF plant) and a coupled machine: this
/// fixes the sign of the delay and which track is which.
#[test]
fn track_transfer_is_the_time_domain_steady_state() {
    /// Sine amplitude, m.
    const A_M: f64 = 0.01;
    /// Wavelength, m: f = v / lambda = 1.85 Hz, off every notch.
    const LAMBDA_M: f64 = 3.0;
    /// Crest angle, rad: the left track (y = +l) lags by 2 pi l tan(alpha) / lambda = 0.65 rad.
    const CREST_RAD: f64 = 0.3;
    /// Run, s, and the output step, s.
    const RUN_S: f64 = 60.0;
    const DT_S: f64 = 1e-4;
    /// The first-order hold on a sine errs by ~(w h)^2 / 12 = 1.1e-7 of q at w = 11.6 rad/s,
    /// h = 1e-4 s (measured 1.13e-7). q'' = M^-1 (Kr z + Cr z' - K q - C q') subtracts terms up to
    /// (p / w)^2 larger than itself, which turns that into (p h)^2 / 12 = 3.3e-5 on the pitch
    /// acceleration (p = 200 rad/s; measured 3.3e-5, 4x less at h / 2). The transient left after
    /// 59 s is below exp(-0.4 s^-1 x 59 s) = 6e-11 (the slowest: heave, zeta w_n = 0.4 s^-1).
    /// The 7-DOF plant's wheel hop (p = 133 rad/s) stays below the pitch mode's (p h)^2 / 12.
    const STEADY_REL_TOL: f64 = 1e-4;
    for machine in machine_files().into_iter().chain([coupled()]) {
        let m = model(&machine);
        let zeta_w = m
            .damped
            .iter()
            .map(|d| d.zeta * d.omega_n_rad_s)
            .fold(f64::INFINITY, f64::min);
        assert!((-zeta_w * (RUN_S - 1.0)).exp() < 1e-9, "transient decays: {zeta_w}");
        // Start well behind the rear axle, so that every wheel is on the sine from t = 0.
        let start_x = -10.0;
        let terrain = Terrain::Sinusoid {
            amplitude_m: A_M,
            wavelength_m: LAMBDA_M,
            start_x_m: start_x,
            crest_angle_rad: CREST_RAD,
        };
        let omega = TAU * machine.speed_m_s / LAMBDA_M;
        // Front axle height of the track at y: A sin(w t + phi_y), phi_y = 2 pi (l1 - x_s - y tan a) / lambda.
        let phase = |y: f64| TAU * (machine.l1_m - start_x - y * CREST_RAD.tan()) / LAMBDA_M;
        let l = machine.half_track_m;
        // sin(w t + phi) = Im(e^(i phi) e^(i w t)): the complex amplitude is A e^(i phi), read with Im.
        let (zl, zr) = (Complex::from_polar(A_M, phase(l)), Complex::from_polar(A_M, phase(-l)));
        let t = m.track_transfer(omega).unwrap();
        let trace = response(&machine, Variant::Derived, &terrain, InitialState::REST, RUN_S, DT_S);
        let last_second = trace.len() - (1.0 / DT_S) as usize..trace.len();
        for y in Output::ALL {
            let amp = t.left_of(y) * zl + t.right_of(y) * zr;
            let worst = last_second
                .clone()
                .map(|i| (trace_output(&trace, i, y) - (amp * Complex::from_polar(1.0, omega * trace.t_s[i])).im).abs())
                .fold(0.0, f64::max);
            assert!(
                worst <= STEADY_REL_TOL * amp.norm(),
                "{} {}: error {worst:e} of amplitude {:e}",
                machine.l1_m,
                y.name(),
                amp.norm()
            );
        }
    }
}

/// At w = 0 every machine follows the road: the paper's, the coupled one, every machine file and the
/// coupled one on unequal axles. The track transfers (with the wheelbase delay) of a raised road s
/// and a tilted one a: the body rises or rolls with it, no pitch, no tire force, no acceleration, and
/// the limit is continuous; with wheels, also the per-wheel and actuator columns of the frequency
/// response ([`wheeled_static_limit`]).
#[test]
fn static_limit_follows_the_road() {
    let machines = [paper(), coupled()]
        .into_iter()
        .chain(machine_files())
        .chain([crate::common::on_unequal_axles(coupled())]);
    for machine in machines {
        let m = model(&machine);
        let t = m.track_transfer(0.0).unwrap();
        let one = |x: Complex<f64>, expect: f64, what: &str| {
            assert!((x - expect).norm() < ZERO_REL_TOL, "{what}: {x} vs {expect}");
        };
        // s lifts all four wheels: the machine rises with the road, no pitch, roll or tire force.
        one(t.symmetric_of(Output::Q(Coord::Heave)), 1.0, "z per s");
        one(t.symmetric_of(Output::Q(Coord::Pitch)), 0.0, "th1 per s");
        one(t.symmetric_of(Output::Q(Coord::Roll)), 0.0, "th2 per s");
        // a raises the left track and lowers the right: corner rise s_w l th2 = -a on the right.
        one(
            t.antisymmetric_of(Output::Q(Coord::Roll)),
            -1.0 / machine.half_track_m,
            "th2 per a",
        );
        one(t.antisymmetric_of(Output::Q(Coord::Heave)), 0.0, "z per a");
        let force_scale = machine.k_n_m;
        for w in Wheel::ALL {
            for h in [
                t.symmetric_of(Output::TireForce(w)),
                t.antisymmetric_of(Output::TireForce(w)),
            ] {
                assert!(h.norm() < ZERO_REL_TOL * force_scale, "{w:?}: {h}");
            }
        }
        for c in Coord::ALL {
            one(t.symmetric_of(Output::Qdd(c)), 0.0, "q'' per s");
        }
        // And the limit is continuous: at w = 1e-4 rad/s the machine follows the road quasi-statically,
        // its centre of mass at (l2 h_front + l1 h_rear) / (l1 + l2) with h_rear = h_front e^(-i w tau),
        // to within (w / p)^2 ~ 4e-12 (p >= 50 rad/s).
        let omega = 1e-4;
        let tau = machine.wheelbase_m() / machine.speed_m_s;
        let quasi_static = (Complex::from_polar(machine.l1_m, -omega * tau) + machine.l2_m) / machine.wheelbase_m();
        let near = m.track_transfer(omega).unwrap().symmetric_of(Output::Q(Coord::Heave));
        assert!((near - quasi_static).norm() < 1e-9, "{near} vs {quasi_static}");
        if let Some(suspension) = machine.suspension {
            wheeled_static_limit(&machine, &suspension);
        }
    }
}

/// The static solve and a step held for 20 s (the slowest mode decays as e^-3.6 t): rounding, and
/// the transient at e^-70.
const STATIC_REL_TOL: f64 = 1e-9;

/// The frequency response of a machine with wheels at w = 0 (`wheeled_frequency_response`): a
/// raised or tilted road moves body and wheels rigidly with it and no tire force; actuator forces are
/// internal and each column is the static solve K^-1 F, on which a held force settles.
fn wheeled_static_limit(machine: &Machine, suspension: &Suspension) {
    let m = WheeledMatrices::new(machine, suspension);
    let frf = wheeled_frequency_response(&m, 0.0).unwrap();
    let near = |a: f64, b: f64| (a - b).abs() < STATIC_REL_TOL;
    // A road raised everywhere by 1 m: body and wheels rise by 1 m, no pitch, no roll, no force.
    // A road tilted (h_w = x_w, pitch 1 rad; h_w = s_w l, roll 1 rad): the body follows rigidly.
    for (body, pattern) in [
        ([1.0, 0.0, 0.0], Wheel::ALL.map(|_| 1.0)),
        ([0.0, 1.0, 0.0], Wheel::ALL.map(|w| machine.wheel_x_m(w))),
        ([0.0, 0.0, 1.0], Wheel::ALL.map(|w| machine.corner_row(w)[2])),
    ] {
        let q: [f64; 7] = std::array::from_fn(|i| (0..4).map(|j| frf.q[(i, j)].re * pattern[j]).sum());
        for c in 0..3 {
            assert!(near(q[c], body[c]), "{pattern:?}: {q:?}");
        }
        for w in 0..4 {
            assert!(near(q[WHEEL_OFFSET + w], pattern[w]), "{pattern:?}: {q:?}");
            let tire: f64 = (0..4).map(|j| frf.tire_force_n[(w, j)].re * pattern[j]).sum();
            assert!(tire.abs() < STATIC_REL_TOL * machine.k_n_m, "tire {w}: {tire}");
        }
    }
    for x in frf.q.iter().chain(frf.tire_force_n.iter()) {
        assert_eq!(x.im, 0.0);
    }
    // Actuator forces are internal: the tire forces balance them to zero in sum; and each column is
    // the static solve K^-1 F.
    for j in 0..4 {
        let sum: f64 = (0..4).map(|w| frf.tire_force_n[(w, 4 + j)].re).sum();
        assert!(sum.abs() < STATIC_REL_TOL, "actuator {j}: net tire force {sum}");
        let mut u = [0.0; 4];
        u[j] = 1.0;
        let q = m.static_response([0.0; 4], u);
        let scale = q.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        for (i, &qi) in q.iter().enumerate() {
            assert!(
                (frf.q[(i, 4 + j)].re - qi).abs() <= STATIC_REL_TOL * scale,
                "actuator {j}, q[{i}]"
            );
        }
    }
    // A constant actuator force held (zero-order hold is exact for it): the response settles on the
    // static solve.
    let u = [1000.0, -400.0, 250.0, 0.0];
    let stepper = WheeledStepper::try_new(machine, &m, 1e-3).unwrap();
    let flat = |_t: f64| -> RoadInputs { ([0.0; 4], [0.0; 4]) };
    let trace = crate::common::run7(&stepper, machine, &flat, Some(&|_t| u), WheeledState::REST, 20_000);
    let expect = m.static_response([0.0; 4], u);
    let last = trace.q.last().unwrap();
    let scale = expect.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    for i in 0..7 {
        assert!(
            (last[i] - expect[i]).abs() < STATIC_REL_TOL * scale,
            "q[{i}] {} vs {}",
            last[i],
            expect[i]
        );
    }
    let tires: f64 = trace.tire_force_n.last().unwrap().iter().sum();
    let weight = (machine.mass_kg + 2.0 * (suspension.front.m_u_kg + suspension.rear.m_u_kg)) * machine.g_m_s2;
    assert!((tires - weight).abs() < STATIC_REL_TOL * weight, "{tires} vs {weight}");
}

#[test]
fn left_right_symmetry_separates_s_and_a() {
    // Every machine is symmetric about its longitudinal axis, whatever l1 and l2.
    for machine in [paper(), coupled()] {
        let m = model(&machine);
        for f in [0.3, 1.0, 5.0, 7.96, 15.9, 31.8, 80.0] {
            let t = m.track_transfer(TAU * f).unwrap();
            let size = |x: Complex<f64>, scale: Complex<f64>| x.norm() / scale.norm();
            for kind in [Output::Q as fn(Coord) -> Output, Output::Qdd] {
                let roll = kind(Coord::Roll);
                assert!(
                    size(t.symmetric_of(roll), t.antisymmetric_of(roll)) < ZERO_REL_TOL,
                    "{f} Hz: roll by s"
                );
                for c in [Coord::Heave, Coord::Pitch] {
                    let y = kind(c);
                    assert!(
                        size(t.antisymmetric_of(y), t.symmetric_of(y)) < ZERO_REL_TOL,
                        "{f} Hz: {} by a",
                        y.name()
                    );
                }
            }
            // s loads the left and right tires alike, a oppositely.
            let pairs = [
                (Wheel::FrontRight, Wheel::FrontLeft),
                (Wheel::RearRight, Wheel::RearLeft),
            ];
            for (r, l) in pairs {
                let (fr, fl) = (Output::TireForce(r), Output::TireForce(l));
                assert!(size(t.symmetric_of(fr) - t.symmetric_of(fl), t.symmetric_of(fr)) < ZERO_REL_TOL);
                assert!(size(t.antisymmetric_of(fr) + t.antisymmetric_of(fl), t.antisymmetric_of(fr)) < ZERO_REL_TOL);
            }
        }
    }
}

#[test]
fn wheelbase_notches_of_the_paper_machine() {
    let machine = paper();
    let tau = machine.wheelbase_m() / machine.speed_m_s;
    // l1 = l2 = 2 m at 20 km/h: tau = 4 m / 5.556 m/s = 0.72 s.
    assert!((tau - 0.72).abs() < 1e-12, "{tau}");
    let notches = wheelbase_notches(&machine, 5.0).unwrap();
    let expect_heave: Vec<f64> = [1.0, 3.0, 5.0, 7.0].iter().map(|k| k / (2.0 * tau)).collect();
    let expect_pitch: Vec<f64> = [1.0, 2.0, 3.0].iter().map(|k| k / tau).collect();
    assert_eq!(notches.heave_roll_hz, expect_heave);
    assert_eq!(notches.pitch_hz, expect_pitch);
    assert!(wheelbase_notches(&coupled(), 5.0).unwrap().pitch_hz.is_empty());

    let m = model(&machine);
    let gain = |f: f64, y: Output, antisymmetric: bool| {
        let t = m.track_transfer(TAU * f).unwrap();
        if antisymmetric {
            t.antisymmetric_of(y)
        } else {
            t.symmetric_of(y)
        }
        .norm()
    };
    // The per-wheel gain the notch cancels: |H_z,w| for one wheel at that frequency.
    let wheel_gain = |f: f64, y: Output| m.wheel_transfer(TAU * f).unwrap().get(y, Wheel::FrontRight).norm();
    /// Relative step either side of a notch at which the gain must be higher.
    const SIDE_STEP: f64 = 0.02;
    let cases = [
        (notches.heave_roll_hz[0], Output::Q(Coord::Heave), false),
        (notches.heave_roll_hz[1], Output::Q(Coord::Heave), false),
        (notches.heave_roll_hz[0], Output::Q(Coord::Roll), true),
        (notches.pitch_hz[0], Output::Q(Coord::Pitch), false),
        (notches.pitch_hz[1], Output::Q(Coord::Pitch), false),
    ];
    for (f, y, anti) in cases {
        let at = gain(f, y, anti);
        assert!(at < ZERO_REL_TOL * wheel_gain(f, y), "{} at {f} Hz: {at:e}", y.name());
        for side in [f * (1.0 - SIDE_STEP), f * (1.0 + SIDE_STEP)] {
            assert!(gain(side, y, anti) > at, "{} at {f} Hz is not a minimum", y.name());
        }
    }
    // l1 != l2: the heave forcing still vanishes at 1 / (2 tau), but pitch, which it still drives,
    // couples into heave: a minimum, not a zero.
    let cm = model(&coupled());
    let f = notches.heave_roll_hz[0];
    let h = cm
        .track_transfer(TAU * f)
        .unwrap()
        .symmetric_of(Output::Q(Coord::Heave))
        .norm();
    let one_wheel = cm
        .wheel_transfer(TAU * f)
        .unwrap()
        .get(Output::Q(Coord::Heave), Wheel::FrontRight)
        .norm();
    assert!(
        h > 1e-3 * one_wheel,
        "coupled heave at the notch: {h:e} vs {one_wheel:e}"
    );
}

/// The residue integral I(tau) = int_-inf^inf |P(i w) / Q(i w)|^2 e^(i w tau) dw for tau >= 0, with
/// P(s) = b0 + b1 s and Q(s) = a2 s^2 + a1 s + a0 (roots s_1, s_2 with Re < 0): closing the contour in
/// the upper half plane, where |H|^2 = H(w) H(-w) has the poles w_k = -i s_k of H(w),
/// ```text
/// I(tau) = 2 pi sum_k P(s_k) P(-s_k) e^(s_k tau) / (a2 (s_k - s_j) Q(-s_k))
/// ```
/// At tau = 0 this is the classical integral pi (a0 b1^2 + a2 b0^2) / (a0 a1 a2) of the mean square of
/// a second-order system under white noise (as tabulated in Newland (1993), "An Introduction to
/// Random Vibrations, Spectral and Wavelet Analysis", 3rd ed., Longman; the equality is checked below,
/// so the test does not rest on the citation).
fn residue_integral(a: [f64; 3], b: [f64; 2], tau: f64) -> Complex<f64> {
    let [a0, a1, a2] = a;
    let [b0, b1] = b;
    let disc = cplx(a1 * a1 - 4.0 * a0 * a2, 0.0).sqrt();
    let s = [(-a1 + disc) / (2.0 * a2), (-a1 - disc) / (2.0 * a2)];
    let p = |x: Complex<f64>| x * b1 + b0;
    let q = |x: Complex<f64>| x * x * a2 + x * a1 + a0;
    (0..2)
        .map(|k| {
            let (sk, sj) = (s[k], s[1 - k]);
            p(sk) * p(-sk) * (sk * tau).exp() / ((sk - sj) * a2 * q(-sk))
        })
        .sum::<Complex<f64>>()
        * TAU
}

/// The heave of the paper's machine (l1 = l2) as a single-degree-of-freedom system under delayed
/// inputs, and its mean square over all frequencies.
///
/// Heave decouples (K[z, th1] = K[z, th2] = 0) and m z'' + 4 c z' + 4 k z = sum_w (k z_w + c z_w'), so
/// z = H1 / 4 sum_w Z_w with H1 = (4k + 4 i w c) / (4k - w^2 m + 4 i w c). On tracks of PSD S and
/// coherence g, with the rear delayed by tau: H_z,L = H_z,R = H1 (1 + e^(-i w tau)) / 4 and
/// ```text
/// S_z = S (|H_L|^2 + |H_R|^2 + 2 g Re(H_L H_R*)) = S |H1|^2 (1 + cos w tau) (1 + g) / 4
/// int_0^inf S_z df = (1/4 pi) int_-inf^inf S_z dw = S (1 + g) / (16 pi) (I(0) + Re I(tau))
/// ```
/// for a white S (constant in f), I as in [`residue_integral`] with a = (4k, 4c, m), b = (4k, 4c).
fn heave_mean_square_white(machine: &Machine, s_m2_hz: f64, g: f64) -> f64 {
    let (k, c, m) = (machine.k_n_m, machine.c_n_s_m, machine.mass_kg);
    let (a, b) = ([4.0 * k, 4.0 * c, m], [4.0 * k, 4.0 * c]);
    let tau = machine.wheelbase_m() / machine.speed_m_s;
    s_m2_hz * (1.0 + g) / (16.0 * PI) * (residue_integral(a, b, 0.0).re + residue_integral(a, b, tau).re)
}

/// The parts of the closed form outside a band [lo, hi], for a white S: below lo S_z -> S (1 + g) / 2
/// (|H1(0)| = 1, cos 0 = 1), above hi |H1|^2 -> (4c / (m w))^2 and (1 + cos) averages to 1 (the bound
/// takes 2).
fn heave_tails_white(machine: &Machine, s_m2_hz: f64, g: f64, lo: f64, hi: f64) -> (f64, f64) {
    let (c, m) = (machine.c_n_s_m, machine.mass_kg);
    let low = s_m2_hz * (1.0 + g) / 2.0 * lo;
    let high_bound = s_m2_hz * (1.0 + g) / 2.0 * (4.0 * c / m).powi(2) / (TAU * TAU * hi);
    (low, high_bound)
}

/// Simpson on the grid of cells at a tenth of the distance to the nearest pole: (0.1)^4 / 180 =
/// 5.6e-7 relative at the heave peak, which dominates (measured 5.7e-7); 2e-6 leaves room for the
/// low tail's O(lo^3) remainder.
const BAND_SIMPSON_REL_TOL: f64 = 2e-6;

#[test]
fn residue_integral_is_the_table_integral_at_zero_delay() {
    let machine = paper();
    let (k, c, m) = (machine.k_n_m, machine.c_n_s_m, machine.mass_kg);
    let (a0, a1, a2, b0, b1) = (4.0 * k, 4.0 * c, m, 4.0 * k, 4.0 * c);
    let table = PI * (a0 * b1 * b1 + a2 * b0 * b0) / (a0 * a1 * a2);
    // = pi (k / c + 4 c / m) for this H1.
    assert!((table - PI * (k / c + 4.0 * c / m)).abs() < 1e-12 * table);
    let residue = residue_integral([a0, a1, a2], [b0, b1], 0.0);
    assert!(
        (residue.re - table).abs() < 1e-12 * table && residue.im.abs() < 1e-12 * table,
        "{residue}"
    );
}

/// White road displacement (waviness 0, Gd constant, so S = Gd / v is white): the heave RMS of the
/// band against the closed form of the delayed single-degree-of-freedom heave.
#[test]
fn heave_rms_on_white_displacement_matches_the_closed_form() {
    let machine = paper();
    let m = model(&machine);
    const GD_M3: f64 = 1e-5;
    let (lo, hi) = (1e-3, 1e3);
    for g in [1.0, 0.0, -0.5] {
        let road = PowerLawRoad {
            gd_n0_m3: GD_M3,
            waviness: 0.0,
            band_cycles_m: None,
            coherence: g,
        };
        let s = GD_M3 / machine.speed_m_s;
        let total = heave_mean_square_white(&machine, s, g);
        let (low, high) = heave_tails_white(&machine, s, g, lo, hi);
        assert!(high < 1e-7 * total, "the band holds all but {:e} above", high / total);
        let band = m.band_rms(&road, lo, hi).unwrap();
        let got = band.mean_square_of(Output::Q(Coord::Heave));
        let err = (got - (total - low)).abs();
        assert!(
            err < BAND_SIMPSON_REL_TOL * total + high,
            "g = {g}: {got:e} vs {:e} (relative {:e}, {} nodes)",
            total - low,
            err / total,
            band.nodes
        );
        // The trapezoid's error on the same points is far larger: the estimate is conservative.
        assert!(band.error_estimate(Output::Q(Coord::Heave)) > err);
    }
}

/// White road velocity (waviness 2: Gd = Gd(n0) (n0 / n)^2, so the road rate has the constant PSD
/// S_zdot = (2 pi n0)^2 Gd(n0) v): the heave VELOCITY per road velocity is the heave per road
/// displacement, so its mean square is the same closed form with S_zdot for S. The heave
/// displacement itself has no finite mean square here (S_z ~ f^-2 at f -> 0).
#[test]
fn heave_velocity_rms_on_white_road_velocity_matches_the_closed_form() {
    let machine = paper();
    let m = model(&machine);
    const GD_N0_M3: f64 = 1e-5;
    let n0 = 0.1;
    let (lo, hi) = (1e-3, 1e3);
    let s_zdot = (TAU * n0).powi(2) * GD_N0_M3 * machine.speed_m_s;
    for g in [1.0, 0.0] {
        let road = PowerLawRoad {
            gd_n0_m3: GD_N0_M3,
            waviness: 2.0,
            band_cycles_m: None,
            coherence: g,
        };
        // The road velocity is white: (2 pi f)^2 S(f) = S_zdot at every f.
        for f in [0.01, 1.0, 100.0] {
            let input = m.input_spectrum(&road, f).unwrap();
            let white = (TAU * f).powi(2) * input.track_m2_hz;
            assert!((white - s_zdot).abs() < 1e-12 * s_zdot, "{f} Hz: {white} vs {s_zdot}");
        }
        let grid = m.integration_grid(&road, lo, hi).unwrap();
        let psd = m.output_psd(&road, &grid.freq_hz).unwrap();
        let velocity: Vec<f64> = grid
            .freq_hz
            .iter()
            .zip(psd.of(Output::Q(Coord::Heave)))
            .map(|(f, s)| (TAU * f).powi(2) * s)
            .collect();
        let total = heave_mean_square_white(&machine, s_zdot, g);
        let (low, high) = heave_tails_white(&machine, s_zdot, g, lo, hi);
        let got = grid.simpson(&velocity);
        let err = (got - (total - low)).abs();
        assert!(
            err < BAND_SIMPSON_REL_TOL * total + high,
            "g = {g}: {got:e} vs {:e} (relative {:e})",
            total - low,
            err / total
        );
    }
}

#[test]
fn refusals() {
    let standing = Machine {
        speed_m_s: 0.0,
        ..paper()
    };
    assert!(matches!(
        SpectralModel::new(&standing, Variant::Derived),
        Err(SpectralError::Speed { .. })
    ));
    let m = model(&paper());
    let road = PowerLawRoad {
        gd_n0_m3: 1e-5,
        waviness: 2.0,
        band_cycles_m: None,
        coherence: 1.5,
    };
    assert!(matches!(
        m.output_psd(&road, &[1.0]),
        Err(SpectralError::Coherence { .. })
    ));
    let road = PowerLawRoad { coherence: 0.0, ..road };
    assert!(matches!(m.band_rms(&road, 0.0, 10.0), Err(SpectralError::Band { .. })));
    assert!(matches!(m.band_rms(&road, 10.0, 1.0), Err(SpectralError::Band { .. })));
    assert!(matches!(
        m.output_psd(&road, &[0.0]),
        Err(SpectralError::RoadPsd { .. })
    ));
    assert!(matches!(
        m.output_psd(&road, &[-1.0]),
        Err(SpectralError::Frequency { .. })
    ));
    let undamped = model(&Machine {
        c_n_s_m: 0.0,
        ..paper()
    });
    assert!(matches!(
        undamped.band_rms(&road, 1.0, 10.0),
        Err(SpectralError::Undamped { mode: "heave", .. })
    ));
    // Off the natural pulsations an undamped machine has a finite response.
    assert!(undamped.band_rms(&road, 1.0, 5.0).is_ok());
    assert!(matches!(
        undamped.track_transfer(50.0),
        Err(SpectralError::Singular { .. })
    ));
}

// ---------------------------------------------------------------------------------------------
// The band RMS against a long exact time-domain run on a random two-track road.
// ---------------------------------------------------------------------------------------------

/// SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators", OOPSLA):
/// a portable seeded generator for the phases.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Period of the road, m: its lines are at n_k = k / L, so every response is periodic with L / v.
const PERIOD_M: f64 = 300.0;
/// Lines k = K_LO..=K_HI: 0.1 to 3 cycles/m (0.56 to 16.7 Hz at 20 km/h, below the pitch mode).
const K_LO: usize = 30;
const K_HI: usize = 900;
/// Gd(n0), m^3, waviness 2 (a rough site road; the model is linear, so only the ratios matter).
const RANDOM_GD_N0_M3: f64 = 3e-5;
/// Profile spacing, m: 8.05 mm, L / 37,246. Linear interpolation between samples adds image lines at
/// m / dx +- n_k, and the output's samples (N = 54,000 per period) fold an image onto a line of the
/// road when 37,246 m is within the band's 1,800 lines of a multiple of N; the first such order is
/// m = 29, where an image is (n dx / 29) of its line in the slope (its jumps enter q'' and the tire
/// forces through Cr z'). At dx = 1 cm = L / 30,000 the order is m = 9: measured 1.4e-3 of the pitch
/// acceleration's mean square, against 3e-5 here.
const PROFILE_DX_M: f64 = PERIOD_M / 37_246.0;
/// The exact model's step, s, and the samples kept (every 10th: 1 ms apart). At this step the first-
/// order hold moves q'' by (p h)^2 / 12 = 3.3e-5 (see the sine test); at 1e-3 s it would be 3.3e-3.
const RANDOM_DT_S: f64 = 1e-4;
const RANDOM_EVERY: usize = 10;
/// Warm-up before the averaging window, s: the slowest transient (heave, zeta w_n = 0.4 s^-1 on
/// both machines) has decayed to exp(-12) = 6e-6 of its start.
const WARM_UP_S: f64 = 30.0;

/// The spectrum the lines stand for: waviness 2 on the bins [n_k - 1/2L, n_k + 1/2L], coherence g.
fn random_road(g: f64) -> PowerLawRoad {
    PowerLawRoad {
        gd_n0_m3: RANDOM_GD_N0_M3,
        waviness: 2.0,
        band_cycles_m: Some(((K_LO as f64 - 0.5) / PERIOD_M, (K_HI as f64 + 0.5) / PERIOD_M)),
        coherence: g,
    }
}

/// Line k: (n_k, amplitude a_k = sqrt(2 Gd(n_k) dn)), so that a_k^2 / 2 = Gd(n_k) dn.
fn lines() -> Vec<(f64, f64)> {
    let road = random_road(0.0);
    (K_LO..=K_HI)
        .map(|k| {
            let n = k as f64 / PERIOD_M;
            (n, (2.0 * road.gd_m3(n) / PERIOD_M).sqrt())
        })
        .collect()
}

/// One track: sum_k a_k cos(2 pi n_k x + phi_k), sampled every dx from x0.
fn track(lines: &[(f64, f64)], phases: &[f64], x0: f64, samples: usize) -> Vec<f64> {
    (0..samples)
        .map(|i| {
            let x = x0 + i as f64 * PROFILE_DX_M;
            lines
                .iter()
                .zip(phases)
                .map(|(&(n, a), &p)| a * (TAU * n * x + p).cos())
                .sum()
        })
        .collect()
}

/// Mean square of every output over the samples [from, from + count).
fn trace_mean_squares(trace: &Trace, from: usize, count: usize) -> [f64; OUTPUT_COUNT] {
    Output::ALL.map(|y| {
        (from..from + count)
            .map(|i| trace_output(trace, i, y).powi(2))
            .sum::<f64>()
            / count as f64
    })
}

/// sinc(x) = sin(pi x) / (pi x).
fn sinc(x: f64) -> f64 {
    if x == 0.0 { 1.0 } else { (PI * x).sin() / (PI * x) }
}

/// The line sums sum_k a_k^2 / 2 (|H_L|^2 + |H_R|^2 + 2 g Re(H_L H_R*)) at f_k = v n_k, with each
/// amplitude scaled by `attenuation(n_k)`.
fn line_sums(m: &SpectralModel, lines: &[(f64, f64)], g: f64, attenuation: &dyn Fn(f64) -> f64) -> [f64; OUTPUT_COUNT] {
    let transfers: Vec<(TrackTransfer, f64)> = lines
        .iter()
        .map(|&(n, a)| {
            let t = m.track_transfer(TAU * n * m.machine.speed_m_s).unwrap();
            (t, (a * attenuation(n)).powi(2) / 2.0)
        })
        .collect();
    Output::ALL.map(|y| transfers.iter().map(|(t, p)| t.psd(y, *p, g * p)).sum())
}

/// The RMS of every output from the PSD (band RMS of the continuous spectrum) against the exact
/// response to a sampled random road, on two independent tracks and on identical ones.
///
/// The road: lines n_k = k / L (L = 300 m) with amplitudes a_k^2 / 2 = Gd(n_k) / L and random phases,
/// each track from its own phases; sampled every 8 mm into a `RoadProfile` (linear between samples).
/// Every response is then periodic with T = L / v = 54 s, and over exactly one period (after the
/// warm-up) the discrete mean square of a sum of lines is the sum of their powers (the samples of
/// cos((w_j - w_k) t) over a whole period sum to zero): the phases drop out, except in the cross term
/// between the tracks at the same line, sum_k a_k^2 |H_L H_R| cos(phi_k - psi_k). That term has mean 0
/// and is removed exactly by averaging the run on (h_L, h_R) with the run on (h_L, -h_R) (antithetic
/// tracks): their mean is the coherence-0 prediction. A single run on (h_L, h_R) is compared with it
/// at the cross term's standard deviation, sqrt(sum_k (a_k^2 |H_L H_R|)^2 / 2): there the tolerance is
/// statistical (4 sigma). The identical tracks (h_L, h_L) give the coherence-1 prediction.
///
/// What remains is deterministic, and each part is bounded below:
/// 1. the sampled road: linear interpolation of the 1-cm samples, then the stepper's first-order hold
///    at v dt = 0.56 mm, scale line n by sinc^2(n dx) sinc^2(n v dt) (0.998 at the top line);
/// 2. the line sum vs the integral of the continuous PSD (the midpoint rule on bins 1/L wide);
/// 3. the transient (exp(-12)) and the interpolation's images folded onto lines (see
///    [`PROFILE_DX_M`]).
#[test]
fn band_rms_matches_a_long_time_domain_run_on_a_random_road() {
    /// 1. Time domain vs the line sums with the interpolation's attenuation: the hold's (p h)^2 / 12
    ///    on q'' (6.7e-5 of a mean square), the transient (1e-5) and the folded images (see
    ///    [`PROFILE_DX_M`]); measured at most 3e-5 (pitch acceleration), 1e-7 elsewhere.
    const TIME_VS_LINES_REL_TOL: f64 = 2e-4;
    /// 2. Line sums vs the band integral: the midpoint rule with bins of 1/L = 0.0033 cycles/m on
    ///    the delay factor cos(2 pi n (l1 + l2)) (period 0.25 cycles/m) errs by at most
    ///    ~(2 pi 4 m / 300 m)^2 / 24 = 3e-4; the heave peak (half-width 0.0115 cycles/m) by
    ///    2 exp(-2 pi 0.0115 x 300) ~ 1e-9; measured at most 7.6e-5.
    const LINES_VS_BAND_REL_TOL: f64 = 5e-4;
    /// Standard deviations of the cross term allowed for a single run (a fixed seed: a 4-sigma
    /// excursion of a near-Gaussian sum happens with probability 6e-5).
    const CROSS_SIGMAS: f64 = 4.0;

    let lines = lines();
    let mut rng = SplitMix64(20240601);
    let phases_l: Vec<f64> = lines.iter().map(|_| TAU * rng.next_f64()).collect();
    let phases_r: Vec<f64> = lines.iter().map(|_| TAU * rng.next_f64()).collect();
    let base = paper();
    let v = base.speed_m_s;
    let period_s = PERIOD_M / v;
    let run_s = WARM_UP_S + period_s;
    // From behind the rear axle to past the front axle's last position.
    let x0 = -base.l2_m.max(coupled().l2_m) - 1.0;
    let samples = ((base.l1_m + v * run_s + 1.0 - x0) / PROFILE_DX_M).ceil() as usize;
    let left = track(&lines, &phases_l, x0, samples);
    let right = track(&lines, &phases_r, x0, samples);
    let minus_right: Vec<f64> = right.iter().map(|h| -h).collect();
    let profile = |l: &[f64], r: &[f64]| {
        Terrain::Profile(Arc::new(
            RoadProfile::new(x0, PROFILE_DX_M, l.to_vec(), r.to_vec()).unwrap(),
        ))
    };
    let roads = [
        profile(&left, &right),
        profile(&left, &minus_right),
        profile(&left, &left),
    ];
    let sample_s = RANDOM_DT_S * RANDOM_EVERY as f64;
    let from = (WARM_UP_S / sample_s).round() as usize;
    let count = (period_s / sample_s).round() as usize;
    assert!(
        (count as f64 * sample_s - period_s).abs() < 1e-9,
        "a whole period of samples"
    );
    let attenuation = |n: f64| sinc(n * PROFILE_DX_M).powi(2) * sinc(n * v * RANDOM_DT_S).powi(2);
    let band = (v * (K_LO as f64 - 0.5) / PERIOD_M, v * (K_HI as f64 + 0.5) / PERIOD_M);

    for machine in [paper(), coupled()] {
        let m = model(&machine);
        let runs: Vec<[f64; OUTPUT_COUNT]> = roads
            .iter()
            .map(|terrain| {
                let trace = try_response_every(
                    &machine,
                    Variant::Derived,
                    terrain,
                    InitialState::REST,
                    run_s,
                    RANDOM_DT_S,
                    RANDOM_EVERY,
                )
                .unwrap();
                trace_mean_squares(&trace, from, count)
            })
            .collect();
        let independent = Output::ALL.map(|y| 0.5 * (runs[0][y.index()] + runs[1][y.index()]));
        let identical = runs[2];
        for (g, measured) in [(0.0, independent), (1.0, identical)] {
            let attenuated = line_sums(&m, &lines, g, &attenuation);
            let plain = line_sums(&m, &lines, g, &|_| 1.0);
            let rms = m.band_rms(&random_road(g), band.0, band.1).unwrap();
            for y in Output::ALL {
                let i = y.index();
                use ridecheck_model::spectral::SeatAxis;
                // Identical tracks do not roll the machine (nor sway a seat above the centre of
                // mass), and a seat at the centre of mass has no horizontal acceleration: both
                // sides ~0.
                let no_roll = g == 1.0
                    && matches!(
                        y,
                        Output::Q(Coord::Roll) | Output::Qdd(Coord::Roll) | Output::SeatAccel(SeatAxis::Y)
                    );
                let no_sway = machine.seat.z_m == 0.0 && matches!(y, Output::SeatAccel(SeatAxis::X | SeatAxis::Y));
                if no_roll || no_sway {
                    assert!(measured[i] < 1e-20 && rms.mean_square[i] < 1e-20, "{}", y.name());
                    continue;
                }
                let what = format!("l1 = {}, g = {g}, {}", machine.l1_m, y.name());
                let time_vs_lines = (measured[i] / attenuated[i] - 1.0).abs();
                assert!(
                    time_vs_lines < TIME_VS_LINES_REL_TOL,
                    "{what}: time vs lines {time_vs_lines:e}"
                );
                let lines_vs_band = (plain[i] / rms.mean_square[i] - 1.0).abs();
                assert!(
                    lines_vs_band < LINES_VS_BAND_REL_TOL,
                    "{what}: lines vs band {lines_vs_band:e}"
                );
                // The RMS from the PSD against the time domain, within the sum of the parts.
                let attenuation_bound = 1.0 - attenuation(K_HI as f64 / PERIOD_M).powi(2);
                let rms_err = (measured[i].sqrt() / rms.rms(y) - 1.0).abs();
                let rms_tol = 0.5 * (attenuation_bound + TIME_VS_LINES_REL_TOL + LINES_VS_BAND_REL_TOL);
                assert!(
                    rms_err < rms_tol,
                    "{what}: RMS {:e} vs {:e} ({rms_err:e})",
                    measured[i].sqrt(),
                    rms.rms(y)
                );
            }
        }
        // One run alone: the cross term between the tracks is random, of known spread.
        let per_line: Vec<(TrackTransfer, f64)> = lines
            .iter()
            .map(|&(n, a)| {
                let t = m.track_transfer(TAU * n * v).unwrap();
                (t, (a * attenuation(n)).powi(2))
            })
            .collect();
        let prediction = line_sums(&m, &lines, 0.0, &attenuation);
        for y in Output::ALL {
            let i = y.index();
            let sigma = per_line
                .iter()
                .map(|(t, a2)| (a2 * t.left_of(y).norm() * t.right_of(y).norm()).powi(2) / 2.0)
                .sum::<f64>()
                .sqrt();
            let dev = (runs[0][i] - prediction[i]).abs();
            assert!(
                dev <= CROSS_SIGMAS * sigma + TIME_VS_LINES_REL_TOL * prediction[i],
                "l1 = {}, {}: single run off by {dev:e}, sigma {sigma:e} ({:.3} of the mean square)",
                machine.l1_m,
                y.name(),
                sigma / prediction[i]
            );
        }
    }
}
