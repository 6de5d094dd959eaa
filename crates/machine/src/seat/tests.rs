use super::*;
use crate::frame::RIDE_HEIGHT_M;
use crate::machine::Machine;
use crate::scene::BodyPose;
use crate::toml_table::LoadError;

/// A machine file with the paper's values (l1 = l2 = 2 m, half track 1 m) and `extra` appended.
fn load(extra: &str) -> Result<Machine, LoadError> {
    crate::machine::load_paper_file_with(extra)
}

#[test]
fn no_seat_table_is_the_centre_of_mass() {
    let m = load("").unwrap();
    assert_eq!((m.seat, m.seat_from_file), (Seat::CENTRE_OF_MASS, false));
    assert_eq!(Machine::paper_mmt45().seat, Seat::CENTRE_OF_MASS);
    assert_eq!(Seat::default(), Seat::CENTRE_OF_MASS);
}

#[test]
fn a_seat_table_loads_and_may_be_marked_assumed() {
    let m = load(
        "[seat]\nx_m = -0.5\ny_m = 0.25\nz_m = 1.2\n[assumed]\nseat.x_m = \"cab behind the front axle\"\n\
         \"seat.z_m\" = \"quoted key\"\nhalf_track_m = \"guess\"\n",
    )
    .unwrap();
    assert_eq!(
        m.seat,
        Seat {
            x_m: -0.5,
            y_m: 0.25,
            z_m: 1.2
        }
    );
    assert!(m.seat_from_file);
    assert!(m.is_assumed("seat.x_m") && m.is_assumed("seat.z_m") && m.is_assumed("half_track_m"));
    assert!(!m.is_assumed("seat.y_m"));
    m.check().unwrap();
    // The edges of the footprint are over the machine.
    load("[seat]\nx_m = 2.0\ny_m = -1.0\nz_m = -0.99\n").unwrap();
    load("[seat]\nx_m = -2.0\ny_m = 1.0\nz_m = 0\n").unwrap();
}

#[test]
fn bad_seats_are_refused_with_file_key_and_reason() {
    for (extra, key, reason) in [
        (
            "[seat]\nx_m = 0\ny_m = 0\nz_m = 1\nh_m = 1\n",
            "seat.h_m",
            "unknown key",
        ),
        ("[seat]\nx_m = 0\ny_m = 0\n", "seat.z_m", "missing"),
        ("[seat]\nx_m = nan\ny_m = 0\nz_m = 1\n", "seat.x_m", "finite"),
        ("[seat]\nx_m = 0\ny_m = inf\nz_m = 1\n", "seat.y_m", "finite"),
        ("[seat]\nx_m = 0\ny_m = 0\nz_m = -inf\n", "seat.z_m", "finite"),
        (
            "[seat]\nx_m = 0\ny_m = 0\nz_m = \"high\"\n",
            "seat.z_m",
            "expected a number",
        ),
        ("[seat]\nx_m = 2.01\ny_m = 0\nz_m = 1\n", "seat.x_m", "front axle"),
        ("[seat]\nx_m = -2.01\ny_m = 0\nz_m = 1\n", "seat.x_m", "rear axle"),
        ("[seat]\nx_m = 0\ny_m = 1.01\nz_m = 1\n", "seat.y_m", "half track"),
        ("[seat]\nx_m = 0\ny_m = -1.01\nz_m = 1\n", "seat.y_m", "half track"),
        ("[seat]\nx_m = 0\ny_m = 0\nz_m = -1.0\n", "seat.z_m", "above the road"),
        ("[seat]\nx_m = 0\ny_m = 0\nz_m = -3\n", "seat.z_m", "above the road"),
        ("seat = 1\n", "seat", "expected a table"),
        ("[assumed]\nseat.h_m = \"x\"\n", "assumed.seat.h_m", "not a seat key"),
        (
            "[assumed]\n\"seat.h_m\" = \"x\"\n",
            "assumed.seat.h_m",
            "not a machine key",
        ),
        ("[assumed]\nseat.x_m = 1\n", "assumed.seat.x_m", "expected a string"),
    ] {
        let err = load(extra).unwrap_err();
        assert_eq!(err.key(), Some(key), "{extra}: {err}");
        let text = err.to_string();
        assert!(text.starts_with(&format!("m.toml: key `{key}`: ")), "{text}");
        assert!(text.contains(reason), "{extra}: {text}");
    }
}

#[test]
fn machine_check_checks_the_seat() {
    let mut m = Machine::paper_mmt45();
    m.check().unwrap();
    for (seat, key) in [
        ([2.5, 0.0, 1.0], "seat.x_m"),
        ([-2.5, 0.0, 1.0], "seat.x_m"),
        ([0.0, 1.5, 1.0], "seat.y_m"),
        ([0.0, 0.0, -RIDE_HEIGHT_M], "seat.z_m"),
        ([f64::NAN, 0.0, 1.0], "seat.x_m"),
        ([0.0, 0.0, f64::INFINITY], "seat.z_m"),
    ] {
        m.seat = Seat {
            x_m: seat[0],
            y_m: seat[1],
            z_m: seat[2],
        };
        assert_eq!(m.check().unwrap_err().key, key, "{seat:?}");
    }
    // A shorter machine leaves a seat that fitted the longer one outside.
    m.seat = Seat {
        x_m: 1.8,
        y_m: 0.0,
        z_m: 1.0,
    };
    m.check().unwrap();
    m.l1_m = 1.5;
    assert_eq!(m.check().unwrap_err().key, "seat.x_m");
}

/// Step of the finite differences, s: small enough that the second-order terms of the motion
/// (angles of 1e-3 rad times the arm) stay far below the checked first-order ones.
const FD_STEP_S: f64 = 1e-3;
/// Agreement of the linear formula with the finite differences of the exact pose, m/s^2, over
/// accelerations of order 1: the neglected terms are of order th th'' r ~ 1e-6 rad * 1 * 1.3 m
/// plus omega^2 r ~ 1e-6, and the central difference's own error h^2/12 q'''' ~ 1e-7.
const FD_TOL_M_S2: f64 = 2e-5;

#[test]
fn linear_accelerations_have_the_signs_of_the_exact_pose() {
    let seat = Seat {
        x_m: 1.0,
        y_m: 0.5,
        z_m: 1.2,
    };
    // A prescribed small motion q(t) = qdd t^2 / 2 from rest at q = 0: at t = 0 its exact seat
    // acceleration is the second difference of the seat's world position over +-h, and the body
    // axes are the world's.
    for qdd in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.3, -0.7, 0.4]] {
        let at = |t: f64| {
            let q = qdd.map(|a| 0.5 * a * t * t);
            BodyPose::from_q(0.0, q).transform_point(seat.position_m())
        };
        let (before, now, after) = (at(-FD_STEP_S), at(0.0), at(FD_STEP_S));
        let fd = [0, 1, 2].map(|j| (after[j] - 2.0 * now[j] + before[j]) / (FD_STEP_S * FD_STEP_S));
        let lin = seat.linear_accel_m_s2(qdd);
        for j in 0..3 {
            assert!(
                (fd[j] - lin[j]).abs() < FD_TOL_M_S2,
                "q'' {qdd:?}: fd {fd:?} vs linear {lin:?}"
            );
        }
    }
    // The signs spelled out: nose up (th1'' > 0) throws a seat above the centre of mass backward
    // and lifts one ahead of it; right side up (th2'' > 0) throws it to the left (+y) and lowers a
    // seat on the left.
    let a = seat.linear_accel_m_s2([0.0, 1.0, 0.0]);
    assert!(a[0] < 0.0 && a[2] > 0.0, "{a:?}");
    let a = seat.linear_accel_m_s2([0.0, 0.0, 1.0]);
    assert!(a[1] > 0.0 && a[2] < 0.0, "{a:?}");
    // At the centre of mass: the heave alone.
    assert_eq!(
        Seat::CENTRE_OF_MASS.linear_accel_m_s2([0.3, -0.7, 0.4]),
        [0.0, 0.0, 0.3]
    );
}

/// Round-off of two quaternion rotations of a vector of length ~2.4: a few ulp of its components.
const ROUND_TRIP_TOL: f64 = 4e-15;

#[test]
fn rotate_inverse_undoes_rotate() {
    let pose = BodyPose::from_q(1.0, [0.01, 0.2, -0.3]);
    let v = [0.3, -1.2, 2.0];
    let back = pose.rotate_inverse(pose.rotate(v));
    for j in 0..3 {
        assert!((back[j] - v[j]).abs() < ROUND_TRIP_TOL, "{back:?}");
    }
}
