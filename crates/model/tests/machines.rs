//! The ordinary API of the model on a machine with an axle suspension: the time response, the modes
//! and the spectral model dispatch to the 7-DOF model (and the paper's machine keeps its 3-DOF path,
//! to the bit).

use std::f64::consts::TAU;

use nalgebra::Complex;
use ridecheck_machine::{AxleSuspension, Coord, InitialState, Machine, Seat, Suspension, Terrain, Track, Wheel};
use ridecheck_model::{
    Matrices, ModelError, Modes, SpectralModel, Variant,
    frequency::wheeled_frequency_response,
    modes::{try_modes, wheeled_modes},
    plant::WheeledMatrices,
    response::{ExactStepper, RoadInputs, WheeledState, check_machine_step, response_with_inputs, road_inputs},
    spectral::{Output, PowerLawRoad, SpectralError, wheelbase_notches},
    try_machine_modes, try_response_every,
};

fn axle(m_u_kg: f64, k_s_n_m: f64, c_s_n_s_m: f64) -> AxleSuspension {
    AxleSuspension {
        m_u_kg,
        k_s_n_m,
        c_s_n_s_m,
        travel_m: None,
    }
}

/// The paper's machine on a test suspension, the same on both axles.
fn suspended() -> Machine {
    Machine {
        suspension: Some(Suspension {
            front: axle(150.0, 1.5e5, 8e3),
            rear: axle(150.0, 1.5e5, 8e3),
        }),
        ..Machine::paper_mmt45()
    }
}

/// Nothing symmetric front to rear (l1 != l2, unequal axles) and a seat off the centre of mass on
/// every axis, so that every output carries heave, pitch and roll.
fn uneven() -> Machine {
    Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        seat: Seat {
            x_m: 0.8,
            y_m: 0.4,
            z_m: 1.2,
        },
        suspension: Some(Suspension {
            front: axle(150.0, 1.5e5, 8e3),
            rear: axle(120.0, 2.2e5, 6e3),
        }),
        ..Machine::paper_mmt45()
    }
}

fn bump() -> Terrain {
    Terrain::Bump {
        height_m: 0.05,
        length_m: 1.3,
        start_x_m: 2.5,
        track: Track::Left,
    }
}

#[test]
fn ordinary_response_of_a_suspended_machine_is_the_wheeled_response() {
    let machine = uneven();
    let suspension = machine.suspension.unwrap();
    let initial = InitialState::PAPER_FIG2;
    let (duration, dt) = (2.0, 1e-4);
    let trace = try_response_every(&machine, Variant::Derived, &bump(), initial, duration, dt, 1).unwrap();
    let state = WheeledState::from_body(initial);
    assert_eq!(state.q, [0.0; 7]);
    assert_eq!(state.qd, [0.1, 0.1, 0.1, 0.0, 0.0, 0.0, 0.0]);
    let seven = crate::common::response7(&machine, &suspension, &bump(), None, state, duration, dt).unwrap();
    assert!(trace.is_consistent());
    assert_eq!(trace.len(), seven.len());
    assert_eq!(trace.wheels.len(), seven.len());
    assert_eq!(trace.static_load_n, machine.tire_static_loads_n());
    let body = |v: &[f64; 7]| [v[0], v[1], v[2]];
    let wheels = |v: &[f64; 7]| [v[3], v[4], v[5], v[6]];
    for n in 0..trace.len() {
        assert_eq!(trace.t_s[n], seven.t_s[n]);
        assert_eq!(trace.q[n], body(&seven.q[n]), "q at sample {n}");
        assert_eq!(trace.qd[n], body(&seven.qd[n]), "q' at sample {n}");
        assert_eq!(trace.qdd[n], body(&seven.qdd[n]), "q'' at sample {n}");
        assert_eq!(trace.road_m[n], seven.road_m[n]);
        let z_w = wheels(&seven.q[n]);
        assert_eq!(trace.deflection_m[n], [0, 1, 2, 3].map(|i| z_w[i] - seven.road_m[n][i]));
        assert_eq!(trace.tire_force_n[n], seven.tire_force_n[n]);
        assert_eq!(trace.seat_accel_m_s2[n], machine.seat.linear_accel_m_s2(trace.qdd[n]));
        let w = &trace.wheels[n];
        assert_eq!(w.z_m, z_w);
        assert_eq!(w.zd_m_s, wheels(&seven.qd[n]));
        assert_eq!(w.zdd_m_s2, wheels(&seven.qdd[n]));
        assert_eq!(w.travel_m, seven.suspension_travel_m[n]);
        assert_eq!(w.suspension_force_n, seven.suspension_force_n[n]);
        assert_eq!(w.actuator_n, [0.0; 4]);
    }
    // At rest at t = 0 on a flat start: every tire carries its static load.
    assert_eq!(trace.tire_force_n[0], trace.static_load_n);
    // Thinned while stepping: the same samples.
    let every = try_response_every(&machine, Variant::Derived, &bump(), initial, duration, dt, 10).unwrap();
    assert!(every.is_consistent());
    assert_eq!(every.len(), trace.len() / 10 + 1);
    for (k, w) in every.wheels.iter().enumerate() {
        assert_eq!(every.q[k], trace.q[10 * k]);
        assert_eq!(every.tire_force_n[k], trace.tire_force_n[10 * k]);
        assert_eq!(*w, trace.wheels[10 * k]);
    }
    // The panicking form dispatches too.
    let terrain = bump();
    let inputs = road_inputs(&machine, &terrain);
    assert_eq!(
        response_with_inputs(&machine, Variant::Derived, &inputs, initial, duration, dt),
        trace
    );
}

#[test]
fn the_wheeled_plant_has_no_printed_variant() {
    let machine = suspended();
    assert_eq!(
        check_machine_step(&machine, Variant::PrintedEq7, 1e-3),
        Err(ModelError::PrintedWheeled)
    );
    assert_eq!(check_machine_step(&machine, Variant::Derived, 1e-3), Ok(()));
    // A step too long for the wheel hop's exponential: refused before any run.
    assert!(matches!(
        check_machine_step(&machine, Variant::Derived, 1e5),
        Err(ModelError::Exponential { .. })
    ));
    let run = try_response_every(&machine, Variant::PrintedEq7, &bump(), InitialState::REST, 0.1, 1e-3, 1);
    assert_eq!(run, Err(ModelError::PrintedWheeled));
    assert_eq!(
        SpectralModel::new(&machine, Variant::PrintedEq7),
        Err(SpectralError::from(ModelError::PrintedWheeled))
    );
}

#[test]
fn the_paper_machine_keeps_its_three_dof_path_to_the_bit() {
    let machine = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let terrain = bump();
    let inputs = road_inputs(&machine, &terrain);
    for variant in [Variant::Derived, Variant::PrintedEq7] {
        let stepper = ExactStepper::try_new(&machine, &Matrices::new(&machine, variant), 1e-4).unwrap();
        for every in [1, 10] {
            let trace =
                try_response_every(&machine, variant, &bump(), InitialState::PAPER_FIG2, 1.0, 1e-4, every).unwrap();
            let direct = stepper.run_every(&machine, &inputs, InitialState::PAPER_FIG2, 10_000, every);
            assert_eq!(trace, direct, "{variant:?}, every {every}");
            assert!(trace.wheels.is_empty());
        }
    }
}

/// phi_b^T M_b phi_b of a renormalised body shape: rounding of three products.
const NORM_TOL: f64 = 1e-12;

#[test]
fn machine_modes_dispatch_and_carry_the_body_modes_in_the_three_dof_type() {
    let paper = Machine::paper_mmt45();
    let modes = try_machine_modes(&paper).unwrap();
    assert_eq!(modes.body, try_modes(&Matrices::new(&paper, Variant::Derived)).unwrap());
    assert!(modes.wheeled.is_none());

    let machine = uneven();
    let matrices = WheeledMatrices::new(&machine, machine.suspension.as_ref().unwrap());
    let seven = wheeled_modes(&matrices).unwrap();
    let modes = try_machine_modes(&machine).unwrap();
    assert_eq!(modes.wheeled.as_ref(), Some(&seven));
    assert_eq!(modes.body, Modes::from_wheeled(&seven));
    let md = matrices.mass_diagonal();
    for c in Coord::ALL {
        let (mode, source) = (modes.body.undamped_of(c), &seven.body[c.index()]);
        assert_eq!(mode.label, c);
        assert_eq!(mode.p_rad_s, source.p_rad_s);
        let norm: f64 = (0..3).map(|i| md[i] * mode.shape[i] * mode.shape[i]).sum();
        assert!((norm - 1.0).abs() < NORM_TOL, "{c:?}: phi^T M phi = {norm}");
        assert!(mode.shape[c.index()] > 0.0);
        // The body part of the 7-DOF shape, scaled.
        let ratio = mode.shape[c.index()] / source.shape[c.index()];
        for i in 0..3 {
            assert!((mode.shape[i] - ratio * source.shape[i]).abs() < NORM_TOL * mode.shape[c.index()].abs());
        }
        let (damped, source) = (modes.body.damped_of(c), &seven.damped_body[c.index()]);
        assert_eq!(
            (damped.label, damped.omega_n_rad_s, damped.omega_d_rad_s, damped.zeta),
            (c, source.omega_n_rad_s, source.omega_d_rad_s, source.zeta)
        );
    }
    assert_eq!(modes.wheeled.unwrap().damped_hop.len(), 4);
}

/// The outputs of `Output::ALL` of a trace at sample n: q, q'', dynamic tire forces, seat.
fn outputs_of(trace: &ridecheck_machine::Trace, n: usize) -> [f64; 13] {
    let f = trace.dynamic_force_n(n);
    let (q, qdd, a) = (trace.q[n], trace.qdd[n], trace.seat_accel_m_s2[n]);
    [
        q[0], q[1], q[2], qdd[0], qdd[1], qdd[2], f[0], f[1], f[2], f[3], a[0], a[1], a[2],
    ]
}

/// Steady state of the exact response under a sinusoid against the spectral transfer, relative to
/// each output's amplitude: the first-order hold errs by ~(w h)^2 / 12 = 1.3e-7 of the amplitude at
/// w h = 1.26e-3 (the step is chosen so at every frequency), amplified up to ~100x in the small
/// differences that make the tire forces and accelerations (measured 1.7e-5 at 2 Hz in the 7-DOF
/// tests); the transient has decayed by e^-40 after 12 s (slowest mode e^-3.6 t).
const STEADY_REL_TOL: f64 = 5e-5;
/// w h of every run of the steady-state test, rad.
const OMEGA_STEP_RAD: f64 = TAU * 2.0 * 1e-4;
/// The same complex products as the FRF: rounding only.
const SAME_ARITHMETIC_REL_TOL: f64 = 1e-12;

#[test]
fn wheeled_spectral_transfer_is_the_steady_state_of_the_ordinary_response() {
    let machine = uneven();
    let model = SpectralModel::new(&machine, Variant::Derived).unwrap();
    let matrices = WheeledMatrices::new(&machine, machine.suspension.as_ref().unwrap());
    // The body's heave, near the pitch-hop region, and at the wheel hop.
    for freq_hz in [1.5, 6.0, 20.0] {
        let omega = TAU * freq_hz;
        let h = model.wheel_transfer(omega).unwrap();
        let frf = wheeled_frequency_response(&matrices, omega).unwrap();
        for j in 0..4 {
            for c in 0..3 {
                assert_eq!(h.h[(c, j)], frf.q[(c, j)]);
                assert_eq!(h.h[(3 + c, j)], frf.qdd[(c, j)]);
            }
            for w in 0..4 {
                assert_eq!(h.h[(6 + w, j)], frf.tire_force_n[(w, j)]);
            }
        }
        // A unit-amplitude sinusoid under the left front wheel only.
        let wheel = Wheel::FrontLeft.index();
        let amplitude = 0.01;
        let road = move |t: f64| -> RoadInputs {
            let mut z = ([0.0; 4], [0.0; 4]);
            z.0[wheel] = amplitude * (omega * t).sin();
            z.1[wheel] = amplitude * omega * (omega * t).cos();
            z
        };
        let dt = OMEGA_STEP_RAD / omega;
        let duration = 13.0;
        let trace = response_with_inputs(&machine, Variant::Derived, &road, InitialState::REST, duration, dt);
        let start = (12.0 / dt) as usize;
        let mut worst = 0.0f64;
        for y in Output::ALL {
            // sin(w t) = Re(-i e^(i w t)).
            let amp = h.get(y, Wheel::FrontLeft) * Complex::new(0.0, -amplitude);
            for n in (start..trace.len()).step_by(97) {
                let expect = (amp * Complex::from_polar(1.0, omega * trace.t_s[n])).re;
                let err = (outputs_of(&trace, n)[y.index()] - expect).abs() / amp.norm();
                worst = worst.max(err);
                assert!(err < STEADY_REL_TOL, "{freq_hz} Hz, {}: {err:e}", y.name());
            }
        }
        println!("{freq_hz} Hz: worst relative error {worst:e}");
        // The seat rows are L q''.
        let l = machine.seat.kinematics();
        for (r, row) in l.iter().enumerate() {
            let expect: Complex<f64> = (0..3).map(|c| h.h[(3 + c, 0)] * row[c]).sum();
            let got = h.h[(10 + r, 0)];
            assert!((got - expect).norm() <= SAME_ARITHMETIC_REL_TOL * expect.norm().max(1e-300));
        }
    }
}

/// Largest |a - b| over the outputs of one row, relative to its largest |b|.
fn row_diff(model: &SpectralModel, reference: &SpectralModel, omega: f64) -> f64 {
    let (a, b) = (
        model.wheel_transfer(omega).unwrap(),
        reference.wheel_transfer(omega).unwrap(),
    );
    let mut worst = 0.0f64;
    for y in Output::ALL {
        let scale = Wheel::ALL.map(|w| b.get(y, w).norm()).into_iter().fold(0.0, f64::max);
        for w in Wheel::ALL {
            worst = worst.max((a.get(y, w) - b.get(y, w)).norm() / scale);
        }
    }
    worst
}

/// The 3-DOF transfer against the stiffest, lightest suspension: its error goes as k / k_s (the
/// tire and the suspension spring in series) and m_u / m, measured 2.9e-1 at
/// k_s = 1e8 N/m and 10x less per step: 3.8e-4 at k_s = 1e11 N/m, m_u = 1e-4 kg.
const RIGID_LIMIT_REL_TOL: f64 = 1e-3;
/// Each step of the limit (k_s x 10, m_u / 10) must shrink the error at least this much (it goes as
/// 1 / k_s and m_u: 10x in exact arithmetic).
const RIGID_LIMIT_STEP_RATIO: f64 = 5.0;

#[test]
fn wheeled_spectral_transfer_tends_to_the_one_without_wheels() {
    let base = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        seat: Seat {
            x_m: 0.8,
            y_m: 0.4,
            z_m: 1.2,
        },
        ..Machine::paper_mmt45()
    };
    let three = SpectralModel::new(&base, Variant::Derived).unwrap();
    let freqs = [0.7, 3.0, 8.0, 15.0];
    let mut previous = f64::INFINITY;
    for (k_s, m_u) in [(1e8, 1e-1), (1e9, 1e-2), (1e10, 1e-3), (1e11, 1e-4)] {
        let machine = Machine {
            suspension: Some(Suspension {
                front: axle(m_u, k_s, 8e3),
                rear: axle(m_u, k_s, 8e3),
            }),
            ..base.clone()
        };
        let seven = SpectralModel::new(&machine, Variant::Derived).unwrap();
        assert_eq!(seven.damped_hop.len(), 4);
        let err = freqs
            .iter()
            .map(|f| row_diff(&seven, &three, TAU * f))
            .fold(0.0, f64::max);
        println!("k_s {k_s:e} N/m, m_u {m_u:e} kg: {err:e}");
        assert!(
            err * RIGID_LIMIT_STEP_RATIO < previous,
            "k_s {k_s:e}: {err:e} after {previous:e}"
        );
        previous = err;
    }
    assert!(previous < RIGID_LIMIT_REL_TOL, "{previous:e}");
}

#[test]
fn integration_grid_resolves_the_wheel_hop() {
    let machine = uneven();
    let model = SpectralModel::new(&machine, Variant::Derived).unwrap();
    let road = PowerLawRoad {
        gd_n0_m3: 16e-6,
        waviness: 2.0,
        band_cycles_m: None,
        coherence: 0.0,
    };
    let grid = model.integration_grid(&road, 0.5, 50.0).unwrap();
    for hop in &model.damped_hop {
        let f_d = hop.omega_d_rad_s / TAU;
        assert!(grid.freq_hz.contains(&f_d), "a node at the hop peak {f_d} Hz");
        // Cells near the peak are a tenth of the pole's distance from the axis.
        let i = grid.freq_hz.iter().position(|&f| f == f_d).unwrap();
        let cell = grid.freq_hz[i + 1] - f_d;
        assert!(
            cell <= 0.1 * hop.zeta * hop.omega_n_rad_s / TAU * (1.0 + 1e-9),
            "{cell} Hz at {f_d} Hz"
        );
    }
}

/// A transfer that vanishes in exact arithmetic relative to the transfers it is built from: rounding
/// of a 7x7 complex solve.
const NOTCH_REL_TOL: f64 = 1e-10;
/// A transfer that does not vanish, relative to the same scale: the unequal axles leave the front
/// and rear transfers different by several percent.
const NO_NOTCH_REL: f64 = 1e-3;

#[test]
fn wheelbase_notches_are_zeros_of_a_fore_aft_symmetric_suspended_machine_only() {
    let symmetric = suspended();
    let notches = wheelbase_notches(&symmetric, 5.0).unwrap();
    let model = SpectralModel::new(&symmetric, Variant::Derived).unwrap();
    let size = |f: f64, y: Output| {
        let h = model.wheel_transfer(TAU * f).unwrap();
        Wheel::ALL.map(|w| h.get(y, w).norm()).into_iter().fold(0.0, f64::max)
    };
    for &f in &notches.heave_roll_hz {
        let t = model.track_transfer(TAU * f).unwrap();
        let heave = Output::Q(Coord::Heave);
        let roll = Output::Q(Coord::Roll);
        assert!(
            t.symmetric_of(heave).norm() < NOTCH_REL_TOL * size(f, heave),
            "heave at {f} Hz"
        );
        assert!(
            t.antisymmetric_of(roll).norm() < NOTCH_REL_TOL * size(f, roll),
            "roll at {f} Hz"
        );
    }
    for &f in &notches.pitch_hz {
        let t = model.track_transfer(TAU * f).unwrap();
        let pitch = Output::Q(Coord::Pitch);
        assert!(
            t.symmetric_of(pitch).norm() < NOTCH_REL_TOL * size(f, pitch),
            "pitch at {f} Hz"
        );
    }
    // Unequal axles on the same l1 = l2: the front and rear wheels pass different forces, no zero.
    let unequal = Machine {
        suspension: Some(Suspension {
            front: axle(150.0, 1.5e5, 8e3),
            rear: axle(120.0, 2.2e5, 6e3),
        }),
        ..Machine::paper_mmt45()
    };
    let model = SpectralModel::new(&unequal, Variant::Derived).unwrap();
    let f = notches.heave_roll_hz[1];
    let t = model.track_transfer(TAU * f).unwrap();
    let h = model.wheel_transfer(TAU * f).unwrap();
    let heave = Output::Q(Coord::Heave);
    let scale = Wheel::ALL
        .map(|w| h.get(heave, w).norm())
        .into_iter()
        .fold(0.0, f64::max);
    assert!(
        t.symmetric_of(heave).norm() > NO_NOTCH_REL * scale,
        "no heave zero at {f} Hz"
    );
}

/// A crest found by re-running the 7-DOF model between samples against the vertex of the parabola
/// through the top of a 1e-5 s response, relative to the signal's range: the finder's dense grid
/// (1e-4 s) errs by ~(p h)^4 / 24 = 1e-8 at the 130 rad/s wheel hop, and the road's first-order
/// hold at 1e-4 s against 1e-5 s by up to h |jump of z_r'| / 4 after the bump's edges (measured
/// 1e-7 in all).
const CREST_REL_TOL: f64 = 1e-6;

#[test]
fn crests_of_a_suspended_machine_are_found_on_its_wheeled_plant() {
    use ridecheck_machine::{Side, parabola_vertex};
    use ridecheck_model::{CrestFinder, crest::Signal};
    let machine = uneven();
    let terrain = bump();
    let inputs = road_inputs(&machine, &terrain);
    let (duration, dt, every) = (2.5, 1e-4, 10);
    let trace = try_response_every(
        &machine,
        Variant::Derived,
        &terrain,
        InitialState::REST,
        duration,
        dt,
        every,
    )
    .unwrap();
    let finder = CrestFinder::new(&machine, Variant::Derived, dt * every as f64);
    let fine = try_response_every(
        &machine,
        Variant::Derived,
        &terrain,
        InitialState::REST,
        duration,
        1e-5,
        1,
    )
    .unwrap();
    for signal in [
        Signal::TireForce(Wheel::FrontLeft),
        Signal::TireForce(Wheel::RearLeft),
        Signal::Acceleration(Coord::Heave),
        Signal::Coordinate(Coord::Roll),
    ] {
        let crest = finder.extreme(&trace, &inputs, signal, Side::Max);
        let series = signal.series(&fine);
        let (j, _) = series.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap();
        let (_, reference) = parabola_vertex(series[j - 1], series[j], series[j + 1]);
        let sampled = signal.series(&trace).into_iter().fold(f64::NEG_INFINITY, f64::max);
        let range = reference - series.iter().copied().fold(f64::INFINITY, f64::min);
        let err = (crest.value - reference).abs() / range;
        println!(
            "{signal:?}: crest {} vs {reference} (sampled {sampled}): {err:e}",
            crest.value
        );
        assert!(err < CREST_REL_TOL, "{signal:?}: {err:e}");
        assert!(crest.value >= sampled);
    }
    assert!(CrestFinder::try_new(&machine, Variant::PrintedEq7, 1e-3).is_err());
}
