//! The analytic model against closed forms, and against Newton-Euler on its own trace.
//!
//! For l1 = l2 the three coordinates of eq. (6) decouple into single-degree-of-freedom oscillators
//! m z'' + 4c z' + 4k z = ..., J1 th1'' + 2c(l1^2 + l2^2) th1' + 2k(l1^2 + l2^2) th1 = ..., and
//! J2 th2'' + 4c l^2 th2' + 4k l^2 th2 = ..., whose free and ramp responses are known in closed form.
//! The exact discretization (matrix exponential, first-order hold) must reproduce them to rounding.
//! For l1 != l2 heave and pitch couple; there the reference is a classical RK4 integration of the
//! equations of motion written out by hand (`tests/rk4.rs`).

use nalgebra::{SMatrix, Vector3, Vector4};
use ridecheck_machine::{Coord, InitialState, Machine, Terrain, Trace, Track, Wheel};
use ridecheck_model::{
    Matrices, Variant,
    modes::{assign_labels, modes},
    plant::printed_eq7_departures,
    response,
    response::response_with_inputs,
};

/// Eigenvalues of a 3x3 symmetric problem with entries ~1e4..1e7: a few ulps relative.
const P_REL_TOL: f64 = 1e-12;
/// K phi - p^2 M phi relative to |K phi|: rounding of the 3x3 eigen solver.
const RECOMPOSE_REL_TOL: f64 = 1e-12;
/// Exact discretization vs closed form, as a fraction of the amplitude: 1e4-1e5 products with the
/// one-step matrix accumulate rounding roughly linearly, ~1e5 * 1e-16.
const EXACT_REL_TOL: f64 = 1e-9;
/// Energy drift for c = 0 over the run, relative to the initial energy: rounding only (as above).
const ENERGY_REL_TOL: f64 = 1e-9;
/// Closed-form damping ratio of a decoupled mode vs the state-matrix eigenvalues.
const ZETA_ABS_TOL: f64 = 1e-12;
/// omega_n, omega_d from the Schur form of the 6x6 state matrix, relative to p: its eigenvalues are
/// accurate to ~eps |A| ~ eps p_max^2 / p, far above eps for the slow modes; 1e-9 covers that.
const OMEGA_REL_TOL: f64 = 1e-9;
/// A dominant coordinate holds more than half of the mode's kinetic energy for this machine.
const DOMINANT_SHARE: f64 = 0.5;
/// For light damping (zeta < 0.1) omega_n moves from p by ~zeta^2 / 2 at most: 1e-3 relative at
/// the paper's c, far below the mode spacing, so the damped-undamped pairing is unambiguous.
const LIGHT_DAMPING_SHIFT_REL: f64 = 1e-3;
/// The paper's tires are lightly damped: every zeta below this.
const LIGHT_ZETA: f64 = 0.1;

fn paper() -> Machine {
    Machine::paper_mmt45()
}

fn undamped(m: Machine) -> Machine {
    Machine { c_n_s_m: 0.0, ..m }
}

fn coupled() -> Machine {
    Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..paper()
    }
}

/// (p_z, p_th1, p_th2) of the decoupled machine (l1 = l2), rad/s.
fn decoupled_p(m: &Machine) -> [f64; 3] {
    let (k, l1, l2, l) = (m.k_n_m, m.l1_m, m.l2_m, m.half_track_m);
    [
        (4.0 * k / m.mass_kg).sqrt(),
        (2.0 * k * (l1 * l1 + l2 * l2) / m.j1_pitch_kg_m2).sqrt(),
        (4.0 * k * l * l / m.j2_roll_kg_m2).sqrt(),
    ]
}

/// Damping ratios of the decoupled machine: (modal damping) / (2 inertia p).
fn decoupled_zeta(m: &Machine) -> [f64; 3] {
    let (c, l1, l2, l) = (m.c_n_s_m, m.l1_m, m.l2_m, m.half_track_m);
    let p = decoupled_p(m);
    [
        4.0 * c / (2.0 * m.mass_kg * p[0]),
        2.0 * c * (l1 * l1 + l2 * l2) / (2.0 * m.j1_pitch_kg_m2 * p[1]),
        4.0 * c * l * l / (2.0 * m.j2_roll_kg_m2 * p[2]),
    ]
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

fn flat(_t: f64) -> ([f64; 4], [f64; 4]) {
    ([0.0; 4], [0.0; 4])
}

#[test]
fn decoupled_eigenpulsations_match_closed_form() {
    let m = paper();
    let expect = decoupled_p(&m);
    assert_eq!(expect.map(|p| p.round()), [50.0, 200.0, 100.0], "{expect:?}");
    let derived = modes(&Matrices::new(&m, Variant::Derived));
    let printed = modes(&Matrices::new(&m, Variant::PrintedEq7));
    for c in Coord::ALL {
        let i = c.index();
        let p = derived.undamped_of(c).p_rad_s;
        assert!(
            (p - expect[i]).abs() < P_REL_TOL * expect[i],
            "{c:?}: p = {p}, expected {}",
            expect[i]
        );
        let pp = printed.undamped_of(c).p_rad_s;
        assert!(
            (pp - 2.0 * expect[i]).abs() < P_REL_TOL * expect[i],
            "{c:?}: printed p = {pp}"
        );
        // Decoupled: the shape is the coordinate alone, mass-normalized.
        let shape = derived.undamped_of(c).shape;
        let mi = Matrices::new(&m, Variant::Derived).mass_diagonal()[i];
        assert!(
            (shape[i] - 1.0 / mi.sqrt()).abs() < P_REL_TOL / mi.sqrt(),
            "{c:?}: {shape:?}"
        );
    }
}

#[test]
fn modes_recompose_eigenproblem() {
    for m in [paper(), coupled()] {
        for variant in Variant::ALL {
            let mats = Matrices::new(&m, variant);
            let modes = modes(&mats);
            let labels: Vec<Coord> = modes.undamped.iter().map(|m| m.label).collect();
            assert_eq!(labels, Coord::ALL.to_vec());
            for (a, mode) in modes.undamped.iter().enumerate() {
                let phi = Vector3::from(mode.shape);
                let k_phi = mats.stiffness * phi;
                let residual = (k_phi - mats.mass * phi * mode.p_rad_s.powi(2)).norm() / k_phi.norm();
                assert!(
                    residual < RECOMPOSE_REL_TOL,
                    "{variant:?} {:?}: residual {residual:e}",
                    mode.label
                );
                for (b, other) in modes.undamped.iter().enumerate() {
                    let orth = (phi.transpose() * mats.mass * Vector3::from(other.shape))[0];
                    let expect = if a == b { 1.0 } else { 0.0 };
                    assert!(
                        (orth - expect).abs() < RECOMPOSE_REL_TOL,
                        "phi{a}^T M phi{b} = {orth:e}"
                    );
                }
            }
        }
    }
}

#[test]
fn coupled_modes_are_labelled_and_coupled() {
    let m = coupled();
    let mats = Matrices::new(&m, Variant::Derived);
    let modes = modes(&mats);
    let md = mats.mass_diagonal();
    // Heave and pitch mix; roll is still alone (K[th1, th2] = K[z, th2] = 0 for any l1, l2).
    let heave = modes.undamped_of(Coord::Heave).shape;
    assert!(heave[1].abs() > 0.0 && heave[2] == 0.0, "{heave:?}");
    for mode in &modes.undamped {
        let shares: Vec<f64> = (0..3).map(|i| md[i] * mode.shape[i].powi(2)).collect();
        assert!(
            shares[mode.label.index()] > DOMINANT_SHARE,
            "{:?} shares {shares:?}",
            mode.label
        );
    }
    // Damped modes pair with the undamped ones: small damping moves omega_n by << the mode spacing.
    for c in Coord::ALL {
        let (p, d) = (modes.undamped_of(c).p_rad_s, modes.damped_of(c));
        assert!(
            (d.omega_n_rad_s - p).abs() < LIGHT_DAMPING_SHIFT_REL * p,
            "{c:?}: p {p}, damped {d:?}"
        );
        assert!(d.zeta > 0.0 && d.zeta < LIGHT_ZETA, "{d:?}");
    }
}

#[test]
fn label_conflicts_resolve_by_total_share() {
    // Modes 0 and 1 both lean heave; the assignment giving the larger total share wins.
    let shares = [[0.6, 0.4, 0.0], [0.55, 0.45, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(assign_labels(&shares), [0, 1, 2]);
    let shares = [[0.5, 0.5, 0.0], [0.9, 0.1, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(assign_labels(&shares), [1, 0, 2]);
}

#[test]
fn damped_modes_match_decoupled_closed_form() {
    for c_n_s_m in [0.0, 800.0, 7000.0, 1e6] {
        let m = Machine { c_n_s_m, ..paper() };
        let modes = modes(&Matrices::new(&m, Variant::Derived));
        let (p, zeta) = (decoupled_p(&m), decoupled_zeta(&m));
        for c in Coord::ALL {
            let (i, d) = (c.index(), modes.damped_of(c));
            let omega_d = if zeta[i] < 1.0 {
                p[i] * (1.0 - zeta[i].powi(2)).sqrt()
            } else {
                0.0
            };
            assert!(
                (d.zeta - zeta[i]).abs() < ZETA_ABS_TOL * zeta[i].max(1.0)
                    && (d.omega_n_rad_s - p[i]).abs() < OMEGA_REL_TOL * p[i]
                    && (d.omega_d_rad_s - omega_d).abs() < OMEGA_REL_TOL * p[i],
                "c = {c_n_s_m}, {c:?}: {d:?}, expected zeta {}, omega_n {}, omega_d {omega_d}",
                zeta[i],
                p[i]
            );
        }
        if c_n_s_m == 0.0 {
            assert!(modes.damped.iter().all(|d| d.zeta == 0.0), "{:?}", modes.damped);
        }
    }
}

#[test]
fn printed_variant_is_four_times_with_flipped_coupling() {
    let m = coupled();
    let d = Matrices::new(&m, Variant::Derived);
    let p = Matrices::new(&m, Variant::PrintedEq7);
    for (i, j) in [(0, 0), (1, 1), (2, 2)] {
        let r = p.stiffness[(i, j)] / d.stiffness[(i, j)];
        assert!((r - 4.0).abs() < P_REL_TOL, "K[{i},{j}] ratio {r}");
        let r = p.damping[(i, j)] / d.damping[(i, j)];
        assert!((r - 4.0).abs() < P_REL_TOL, "C[{i},{j}] ratio {r}");
    }
    let r = p.stiffness[(0, 1)] / d.stiffness[(0, 1)];
    assert!((r + 4.0).abs() < P_REL_TOL, "coupling ratio {r}");
    let deps = printed_eq7_departures(&m);
    assert!(
        deps.iter().any(|x| x.entry_name() == "K[z, th1]" && x.sign_flipped()),
        "{deps:#?}"
    );
    assert!(
        deps.iter().any(|x| x.entry_name() == "Cr[th1, sd]" && x.sign_flipped()),
        "{deps:#?}"
    );
    assert!(
        deps.iter().any(|x| x.entry_name() == "Kr[th2, fs]" && x.sign_flipped()),
        "{deps:#?}"
    );
    // The paper's machine (l1 = l2): no coupling entry to flip, the rest still departs.
    let deps = printed_eq7_departures(&paper());
    assert!(deps.iter().all(|x| x.entry_name() != "K[z, th1]"), "{deps:#?}");
    assert_eq!(deps.len(), 3 + 3 + 12 + 12, "{deps:#?}");
}

#[test]
fn undamped_free_response_is_a_sine() {
    let m = undamped(paper());
    let v0 = InitialState::PAPER_FIG2.qd;
    for variant in Variant::ALL {
        let scale = if variant == Variant::Derived { 1.0 } else { 2.0 };
        let p = decoupled_p(&m).map(|p| p * scale);
        let trace = response(&m, variant, &Terrain::Flat, InitialState::PAPER_FIG2, 2.0, 1e-4);
        assert_eq!(trace.len(), 20_001);
        for i in 0..3 {
            let amp = v0[i] / p[i];
            let expect: Vec<f64> = trace.t_s.iter().map(|&t| amp * (p[i] * t).sin()).collect();
            let err = max_abs_diff(&trace.q_series(i), &expect) / amp;
            assert!(
                err < EXACT_REL_TOL,
                "{variant:?} coord {i}: max error / amplitude {err:e}"
            );
            let expect_v: Vec<f64> = trace.t_s.iter().map(|&t| v0[i] * (p[i] * t).cos()).collect();
            let qd: Vec<f64> = trace.qd.iter().map(|q| q[i]).collect();
            let err = max_abs_diff(&qd, &expect_v) / v0[i];
            assert!(err < EXACT_REL_TOL, "{variant:?} coord {i}: velocity error {err:e}");
            let expect_a: Vec<f64> = trace.t_s.iter().map(|&t| -v0[i] * p[i] * (p[i] * t).sin()).collect();
            let qdd: Vec<f64> = trace.qdd.iter().map(|q| q[i]).collect();
            let err = max_abs_diff(&qdd, &expect_a) / (v0[i] * p[i]);
            assert!(err < EXACT_REL_TOL, "{variant:?} coord {i}: acceleration error {err:e}");
        }
    }
}

/// Eq. (3) + (4) on the trace: kinetic energy from q', potential from the tire deflections.
fn energy_j(m: &Machine, trace: &Trace, n: usize) -> f64 {
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let kinetic: f64 = (0..3).map(|i| 0.5 * inertia[i] * trace.qd[n][i].powi(2)).sum();
    let potential: f64 = trace.deflection_m[n].iter().map(|d| 0.5 * m.k_n_m * d * d).sum();
    kinetic + potential
}

#[test]
fn energy_is_conserved_without_damping() {
    for m in [undamped(paper()), undamped(coupled())] {
        let trace = response(
            &m,
            Variant::Derived,
            &Terrain::Flat,
            InitialState::PAPER_FIG2,
            5.0,
            1e-4,
        );
        let e0 = energy_j(&m, &trace, 0);
        let drift = (0..trace.len())
            .map(|n| (energy_j(&m, &trace, n) - e0).abs())
            .fold(0.0, f64::max)
            / e0;
        assert!(
            drift < ENERGY_REL_TOL,
            "l1 = {}: energy drift {drift:e} of {e0} J",
            m.l1_m
        );
    }
}

#[test]
fn damped_free_decay_matches_closed_form() {
    // Roll is decoupled for any l1, l2: th2 = (v0 / omega_d) exp(-zeta p t) sin(omega_d t).
    let m = Machine {
        c_n_s_m: 7000.0,
        ..coupled()
    };
    let p = decoupled_p(&m)[2];
    let zeta = decoupled_zeta(&m)[2];
    let omega_d = p * (1.0 - zeta * zeta).sqrt();
    let initial = InitialState {
        q: [0.0; 3],
        qd: [0.0, 0.0, 0.1],
        ..InitialState::REST
    };
    let trace = response_with_inputs(&m, Variant::Derived, &flat, initial, 1.0, 1e-4);
    let amp = 0.1 / omega_d;
    let expect: Vec<f64> = trace
        .t_s
        .iter()
        .map(|&t| amp * (-zeta * p * t).exp() * (omega_d * t).sin())
        .collect();
    let err = max_abs_diff(&trace.q_series(2), &expect) / amp;
    assert!(
        err < EXACT_REL_TOL,
        "roll decay error / amplitude {err:e} (zeta {zeta})"
    );
    assert!(
        trace.q.iter().all(|q| q[0] == 0.0 && q[1] == 0.0),
        "roll excited heave or pitch"
    );
}

#[test]
fn linear_road_ramp_is_exact() {
    // All wheels on z_r = r t: m z'' + 4c z' + 4k z = 4k r t + 4c r, z(0) = z'(0) = 0, whose solution
    // is z = r t - (r / omega_d) exp(-zeta p t) sin(omega_d t). FOH is exact for a linear input.
    let m = paper();
    let rate = 0.05;
    let inputs = |t: f64| ([rate * t; 4], [rate; 4]);
    let trace = response_with_inputs(&m, Variant::Derived, &inputs, InitialState::REST, 1.0, 1e-3);
    let (p, zeta) = (decoupled_p(&m)[0], decoupled_zeta(&m)[0]);
    let omega_d = p * (1.0 - zeta * zeta).sqrt();
    let expect: Vec<f64> = trace
        .t_s
        .iter()
        .map(|&t| rate * t - rate / omega_d * (-zeta * p * t).exp() * (omega_d * t).sin())
        .collect();
    let err = max_abs_diff(&trace.q_series(0), &expect) / (rate / omega_d);
    assert!(err < EXACT_REL_TOL, "ramp heave error / transient amplitude {err:e}");
}

/// Static equilibrium on constant road heights: the least-squares plane through the four contact
/// heights (K = k B^T B, Kr = k B^T), solved here by SVD, independent of the model's solver.
fn least_squares_plane(m: &Machine, road: [f64; 4]) -> Vector3<f64> {
    let b = SMatrix::<f64, 4, 3>::from_fn(|i, j| m.corner_row(Wheel::ALL[i])[j]);
    b.svd(true, true)
        .solve(&Vector4::from(road), 1e-14)
        .expect("B has full rank")
}

#[test]
fn constant_road_offset_gives_static_answer() {
    let road = [0.05, 0.03, -0.02, 0.01];
    let inputs = move |_t: f64| (road, [0.0; 4]);
    for base in [paper(), coupled()] {
        let q_static = least_squares_plane(&base, road);
        let scale = q_static.norm();
        // Started at the static answer it stays there.
        let m = base.clone();
        let start = InitialState {
            q: q_static.into(),
            qd: [0.0; 3],
            ..InitialState::REST
        };
        let trace = response_with_inputs(&m, Variant::Derived, &inputs, start, 1.0, 1e-3);
        let drift = trace
            .q
            .iter()
            .map(|q| (Vector3::from(*q) - q_static).norm())
            .fold(0.0, f64::max)
            / scale;
        assert!(drift < EXACT_REL_TOL, "l1 = {}: drift from static {drift:e}", m.l1_m);
        // From rest, heavily damped (zeta ~ 0.2-1.0), it settles there.
        let m = Machine {
            c_n_s_m: 2e4,
            ..base.clone()
        };
        let trace = response_with_inputs(&m, Variant::Derived, &inputs, InitialState::REST, 5.0, 1e-3);
        let last = Vector3::from(*trace.q.last().unwrap());
        let err = (last - q_static).norm() / scale;
        assert!(
            err < EXACT_REL_TOL,
            "l1 = {}: settled at {last:?}, static {q_static:?}, error {err:e}",
            m.l1_m
        );
        let forces = trace.dynamic_force_n(trace.len() - 1);
        let total: f64 = forces.iter().sum();
        assert!(
            total.abs() < EXACT_REL_TOL * m.k_n_m * scale,
            "settled tire forces {forces:?}"
        );
    }
}

#[test]
fn sample_times_round_the_duration() {
    let m = paper();
    for (duration, steps) in [(0.00026, 3), (0.00034, 3), (0.0, 0), (1.0, 10_000)] {
        let trace = response(
            &m,
            Variant::Derived,
            &Terrain::Flat,
            InitialState::PAPER_FIG2,
            duration,
            1e-4,
        );
        assert_eq!(trace.len(), steps + 1, "duration {duration}");
        assert!(trace.is_consistent());
        assert_eq!(trace.t_s[steps], steps as f64 * 1e-4);
        assert_eq!(trace.static_load_n, m.static_loads_n());
    }
}

#[test]
fn tire_forces_balance_the_motion() {
    // Newton-Euler on the trace: the dynamic tire forces give m z'', J1 th1'' and J2 th2''
    // (sum F, sum x_w F, sum s_w l F), for a coupled machine on a one-sided bump.
    let m = coupled();
    let terrain = Terrain::Bump {
        height_m: 0.2,
        length_m: m.speed_m_s * std::f64::consts::PI / 11.0,
        start_x_m: m.l1_m + 0.3,
        track: Track::Right,
    };
    let trace = response(&m, Variant::Derived, &terrain, InitialState::REST, 2.0, 1e-3);
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let mut worst = 0.0f64;
    let mut peak = 0.0f64;
    for n in 0..trace.len() {
        let f = trace.dynamic_force_n(n);
        let generalized: [f64; 3] =
            std::array::from_fn(|i| Wheel::ALL.iter().map(|&w| m.corner_row(w)[i] * f[w.index()]).sum());
        for i in 0..3 {
            let lhs = inertia[i] * trace.qdd[n][i];
            worst = worst.max((generalized[i] - lhs).abs());
            peak = peak.max(lhs.abs());
        }
    }
    assert!(peak > 0.0);
    assert!(
        worst < EXACT_REL_TOL * peak,
        "force balance error {worst:e} N of peak {peak:e}"
    );
}
