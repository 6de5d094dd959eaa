use super::*;
use crate::plant::Matrices;
use ridecheck_machine::Track;

/// exp of the 14x14 augmented matrix vs the closed form of a damped oscillator: the Padé
/// approximant with scaling and squaring is accurate to ~1e-15 per entry (Al-Mohy & Higham
/// 2009); 1e-12 allows for the squarings at the largest step.
const EXP_ABS_TOL: f64 = 1e-12;

#[test]
fn transition_matrix_matches_closed_form_at_any_step() {
    let machine = Machine::paper_mmt45();
    let mats = Matrices::new(&machine, Variant::Derived);
    // Heave alone (l1 = l2): z'' + 2 zeta p z' + p^2 z = 0 with p^2 = 4k/m, 2 zeta p = 4c/m.
    let p = (4.0 * machine.k_n_m / machine.mass_kg).sqrt();
    let zeta = 4.0 * machine.c_n_s_m / machine.mass_kg / (2.0 * p);
    let omega_d = p * (1.0 - zeta * zeta).sqrt();
    // From 1e-4 s (no squaring) to 0.5 s (p h = 25 rad: several squarings).
    for h in [1e-4, 1e-2, 0.1, 0.5] {
        let st = ExactStepper::new(&machine, &mats, h);
        let (e, s, c) = ((-zeta * p * h).exp(), (omega_d * h).sin(), (omega_d * h).cos());
        let expect = [
            [e * (c + zeta * p / omega_d * s), e * s / omega_d],
            [-e * p * p / omega_d * s, e * (c - zeta * p / omega_d * s)],
        ];
        // Heave rows/columns of Phi in x = (q, w): z at 0, w_z at 3 (w = q' on a flat road).
        let got = [
            [st.hold.phi[(0, 0)], st.hold.phi[(0, 3)]],
            [st.hold.phi[(3, 0)], st.hold.phi[(3, 3)]],
        ];
        let scale = [[1.0, 1.0 / p], [p, 1.0]];
        for i in 0..2 {
            for j in 0..2 {
                let err = (got[i][j] - expect[i][j]).abs() / scale[i][j];
                assert!(
                    err < EXP_ABS_TOL,
                    "h = {h}: Phi[{i}][{j}] = {} vs {}, error {err:e}",
                    got[i][j],
                    expect[i][j]
                );
            }
        }
    }
}

#[test]
fn the_actuator_input_matrix_is_the_held_force_response_of_the_closed_form() {
    // Heave alone (l1 = l2), a unit force held at each corner: the generalized force B^T u
    // has heave 4 N and no pitch or roll, so z'' + 2 zeta p z' + p^2 z = 4 / m from rest.
    let machine = Machine::paper_mmt45();
    let mats = Matrices::new(&machine, Variant::Derived);
    let p = (4.0 * machine.k_n_m / machine.mass_kg).sqrt();
    let zeta = 4.0 * machine.c_n_s_m / machine.mass_kg / (2.0 * p);
    let omega_d = p * (1.0 - zeta * zeta).sqrt();
    let force = 4.0 / machine.mass_kg;
    for h in [1e-4, 1e-2, 0.1, 0.5] {
        let st = ExactStepper::new(&machine, &mats, h);
        let x = st.hold.gamma_u * Vector4::from([1.0; 4]);
        let (e, s, c) = ((-zeta * p * h).exp(), (omega_d * h).sin(), (omega_d * h).cos());
        let z = force / (p * p) * (1.0 - e * (c + zeta * p / omega_d * s));
        let zd = force / omega_d * e * s;
        let scale = force / (p * p);
        assert!((x[0] - z).abs() / scale < EXP_ABS_TOL, "h = {h}: z {} vs {z}", x[0]);
        assert!(
            (x[3] - zd).abs() / (scale * p) < EXP_ABS_TOL,
            "h = {h}: z' {} vs {zd}",
            x[3]
        );
        assert!(x[1].abs() < 1e-15 && x[2].abs() < 1e-15 && x[4].abs() < 1e-15 && x[5].abs() < 1e-15);
    }
    // A positive force at one corner lifts it, as a compressed tire does: B^T's column of the
    // front-right corner is its corner row (1, l1, l).
    let st = ExactStepper::new(&machine, &mats, 1e-3);
    let x = st.hold.gamma_u * Vector4::new(1.0, 0.0, 0.0, 0.0);
    let corner = Vector3::from(machine.corner_row(Wheel::FrontRight));
    assert!(corner.dot(&Vector3::new(x[0], x[1], x[2])) > 0.0);
    assert!(corner.dot(&Vector3::new(x[3], x[4], x[5])) > 0.0);
}

#[test]
fn road_inputs_equal_the_terrain_wheel_inputs() {
    let machine = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let bump = Terrain::Bump {
        height_m: 0.2,
        length_m: 1.3,
        start_x_m: 2.0,
        track: Track::Left,
    };
    let wave = Terrain::Sinusoid {
        amplitude_m: 0.1,
        wavelength_m: 3.0,
        start_x_m: 0.5,
        crest_angle_rad: 0.3,
    };
    // A profile with its ends inside the run: before, on and after the samples.
    let left: Vec<f64> = (0..400).map(|i| (i as f64 * 0.37).sin() * 0.05).collect();
    let right: Vec<f64> = (0..400).map(|i| (i as f64 * 0.23).cos() * 0.04).collect();
    let profile = Terrain::Profile(std::sync::Arc::new(
        ridecheck_machine::RoadProfile::new(-1.0, 0.013, left, right).unwrap(),
    ));
    for terrain in [Terrain::Flat, bump, wave, profile] {
        let inputs = road_inputs(&machine, &terrain);
        for n in 0..2000 {
            let t = n as f64 * 1e-3;
            let expect = (
                terrain.wheel_heights_m(&machine, t),
                terrain.wheel_rates_m_s(&machine, t),
            );
            assert_eq!(inputs(t), expect, "{terrain:?} at t = {t}");
        }
    }
}

#[test]
fn seat_accelerations_are_the_linearised_kinematics_of_each_sample() {
    let bump = Terrain::Bump {
        height_m: 0.05,
        length_m: 1.3,
        start_x_m: 2.5,
        track: Track::Right,
    };
    // At the centre of mass (the default): the heave acceleration, to the bit, and nothing else.
    let machine = Machine::paper_mmt45();
    let trace = response(&machine, Variant::Derived, &bump, InitialState::REST, 1.0, 1e-3);
    assert!(trace.is_consistent());
    let mut rolled = false;
    for (a, qdd) in trace.seat_accel_m_s2.iter().zip(&trace.qdd) {
        assert_eq!(*a, [0.0, 0.0, qdd[0]]);
        rolled |= qdd[2] != 0.0;
    }
    assert!(rolled, "the bump under one track rolls the machine");
    // Ahead, left and above: the formula of eq. (2) on every sample, including `run_every`.
    let machine = Machine {
        seat: ridecheck_machine::Seat {
            x_m: 1.0,
            y_m: 0.5,
            z_m: 1.2,
        },
        ..Machine::paper_mmt45()
    };
    let trace = response(&machine, Variant::Derived, &bump, InitialState::REST, 1.0, 1e-3);
    for (a, qdd) in trace.seat_accel_m_s2.iter().zip(&trace.qdd) {
        assert_eq!(*a, [-1.2 * qdd[1], 1.2 * qdd[2], qdd[0] + qdd[1] - 0.5 * qdd[2]]);
    }
    let every = try_response_every(&machine, Variant::Derived, &bump, InitialState::REST, 1.0, 1e-3, 10).unwrap();
    assert!(every.is_consistent());
    for (k, a) in every.seat_accel_m_s2.iter().enumerate() {
        assert_eq!(*a, trace.seat_accel_m_s2[10 * k]);
    }
}
