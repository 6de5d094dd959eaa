//! The analytic model of the machine *file* `validation/machines/mmt45.toml` against closed forms.
//!
//! With l1 = l2 the equations of eq. (6), derived from eq. (2)-(5), decouple:
//! p_z = sqrt(4k/m), p_th1 = sqrt(2k(l1^2 + l2^2)/J1), p_th2 = sqrt(4 k l^2/J2), i.e. 50, 200 and
//! 100 rad/s for the MMT 45, and the matrices printed in eq. (7) (every entry 4x) give twice that.
//! Damping ratios of decoupled modes are (modal damping) / (2 inertia p). With the centre of mass
//! moved (l1 = 1.5 m, l2 = 2.5 m) heave and pitch couple; there the exact response is checked
//! against a plain RK4 integration of M q'' + C q' + K q = Kr z_r + Cr z_r' written here. The crate
//! `ridecheck-model` has the detailed closed-form tests (`crates/model/tests/closed_forms.rs`).

use std::path::{Path, PathBuf};

use ridecheck_machine::{Axle, Coord, InitialState, Machine, TerrainSpec, Track};
use ridecheck_model::{Matrices, Variant, modal_table, printed_eq7_departures, response};

/// Eigenpulsations of a 3x3 symmetric problem: a few ulps relative.
const P_REL_TOL: f64 = 1e-12;
/// Damping ratio from the state-matrix eigenvalues vs the closed form: rounding of the Schur form.
const ZETA_ABS_TOL: f64 = 1e-12;
/// omega_d from the Schur form of the 6x6 state matrix, relative to p (eigenvalue error ~eps |A|).
const OMEGA_REL_TOL: f64 = 1e-9;
/// Exact response (dt = 1e-4 s) vs RK4 (1e-5 s, road kinks on step boundaries) as a fraction of
/// the peak: the first-order hold's O(dt^2) interpolation of the bump, ~1e-7 measured.
const RK4_REL_TOL: f64 = 1e-6;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn mmt45() -> Machine {
    Machine::load(&repo("validation/machines/mmt45.toml")).expect("the paper's machine file loads")
}

#[test]
fn mmt45_modal_table_is_the_closed_form() {
    let m = mmt45();
    let (k, c, l1, l2, l) = (m.k_n_m, m.c_n_s_m, m.l1_m, m.l2_m, m.half_track_m);
    let p = [
        (4.0 * k / m.mass_kg).sqrt(),
        (2.0 * k * (l1 * l1 + l2 * l2) / m.j1_pitch_kg_m2).sqrt(),
        (4.0 * k * l * l / m.j2_roll_kg_m2).sqrt(),
    ];
    let zeta = [
        4.0 * c / (2.0 * m.mass_kg * p[0]),
        2.0 * c * (l1 * l1 + l2 * l2) / (2.0 * m.j1_pitch_kg_m2 * p[1]),
        4.0 * c * l * l / (2.0 * m.j2_roll_kg_m2 * p[2]),
    ];
    assert_eq!(p, [50.0, 200.0, 100.0], "closed forms for the file's values");
    for row in modal_table(&m) {
        let i = row.label.index();
        eprintln!(
            "{:<5} p = {:.9} rad/s ({:.6} Hz), omega_d = {:.9} rad/s, zeta = {:.9e}, printed eq. 7 p = {:.9} rad/s, zeta = {:.9e}",
            row.label.name(),
            row.undamped.p_rad_s,
            row.undamped.frequency_hz(),
            row.damped.omega_d_rad_s,
            row.damped.zeta,
            row.printed_undamped.p_rad_s,
            row.printed_damped.zeta,
        );
        assert!((row.undamped.p_rad_s - p[i]).abs() < P_REL_TOL * p[i], "{row:?}");
        assert!((row.printed_ratio() - 2.0).abs() < P_REL_TOL, "{row:?}");
        assert!(
            (row.damped.zeta - zeta[i]).abs() < ZETA_ABS_TOL,
            "{row:?}, expected zeta {}",
            zeta[i]
        );
        // Printed: C and K both 4x, so zeta is 4 / 2 = 2x the derived one.
        assert!(
            (row.printed_damped.zeta - 2.0 * zeta[i]).abs() < ZETA_ABS_TOL,
            "{row:?}"
        );
        let omega_d = p[i] * (1.0 - zeta[i] * zeta[i]).sqrt();
        assert!(
            (row.damped.omega_d_rad_s - omega_d).abs() < OMEGA_REL_TOL * p[i],
            "{row:?}"
        );
    }
}

#[test]
fn mmt45_printed_departures_are_the_known_ones() {
    let deps = printed_eq7_departures(&mmt45());
    for d in &deps {
        let ratio = d.ratio().expect("no printed entry where the derived one is zero");
        assert!(
            (ratio.abs() - 4.0).abs() < P_REL_TOL,
            "{}: ratio {ratio}",
            d.entry_name()
        );
    }
    let flipped: Vec<String> = deps
        .iter()
        .filter(|d| d.sign_flipped())
        .map(|d| d.entry_name())
        .collect();
    // l1 = l2: no heave-pitch coupling to flip; the roll forcing on the left wheels and the rear
    // damping forcing of the pitch row are flipped.
    assert_eq!(
        flipped,
        [
            "Kr[th2, fs]",
            "Kr[th2, ss]",
            "Cr[th1, sd]",
            "Cr[th1, ss]",
            "Cr[th2, fs]",
            "Cr[th2, ss]"
        ]
    );
}

/// RK4 of M q'' + C q' + K q = Kr z_r + Cr z_r' in (q, q'), from the model's matrices but with its
/// own road sampling; the end stages evaluate the road just inside the step (kinks on boundaries).
fn rk4(m: &Machine, terrain: &ridecheck_machine::Terrain, duration_s: f64, h: f64, every: usize) -> Vec<[f64; 6]> {
    const INSIDE_STEP: f64 = 1e-9;
    let mats = Matrices::new(m, Variant::Derived);
    let inertia = [m.mass_kg, m.j1_pitch_kg_m2, m.j2_roll_kg_m2];
    let f = |t: f64, x: &[f64; 6]| -> [f64; 6] {
        let z = terrain.wheel_heights_m(m, t);
        let zd = terrain.wheel_rates_m_s(m, t);
        let mut out = [x[3], x[4], x[5], 0.0, 0.0, 0.0];
        for i in 0..3 {
            let mut force = 0.0;
            for j in 0..3 {
                force -= mats.stiffness[(i, j)] * x[j] + mats.damping[(i, j)] * x[3 + j];
            }
            for w in 0..4 {
                force += mats.road_stiffness[(i, w)] * z[w] + mats.road_damping[(i, w)] * zd[w];
            }
            out[3 + i] = force / inertia[i];
        }
        out
    };
    let add = |x: &[f64; 6], k: &[f64; 6], s: f64| -> [f64; 6] { std::array::from_fn(|i| x[i] + s * k[i]) };
    let mut x = [0.0; 6];
    let mut out = vec![x];
    for n in 0..(duration_s / h).round() as usize {
        let t = n as f64 * h;
        let k1 = f(t + INSIDE_STEP * h, &x);
        let k2 = f(t + h / 2.0, &add(&x, &k1, h / 2.0));
        let k3 = f(t + h / 2.0, &add(&x, &k2, h / 2.0));
        let k4 = f(t + (1.0 - INSIDE_STEP) * h, &add(&x, &k3, h));
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if (n + 1) % every == 0 {
            out.push(x);
        }
    }
    out
}

#[test]
fn offset_centre_of_mass_bump_matches_rk4() {
    let m = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..mmt45()
    };
    // A bump across both tracks met by the front axle at 0.1 s, lasting 0.28 s (w = pi / 0.28):
    // at 20 km/h the rear axle (4 m behind) meets it 0.72 s later, so all kinks are on RK4 steps.
    let terrain = TerrainSpec::Bump {
        height_m: 0.2,
        omega_rad_s: std::f64::consts::PI / 0.28,
        axle: Axle::Front,
        reach_time_s: 0.1,
        track: Track::Both,
    }
    .resolve(&m)
    .unwrap();
    let (duration, dt, substeps) = (1.5, 1e-4, 10);
    let trace = response(&m, Variant::Derived, &terrain, InitialState::REST, duration, dt);
    let reference = rk4(&m, &terrain, duration, dt / substeps as f64, substeps);
    assert_eq!(trace.len(), reference.len());
    // Heave and pitch are both excited and coupled; roll stays zero on a symmetric bump.
    for c in [Coord::Heave, Coord::Pitch] {
        let i = c.index();
        let peak = reference.iter().fold(0.0f64, |a, x| a.max(x[i].abs()));
        let err = trace
            .q
            .iter()
            .zip(&reference)
            .map(|(q, x)| (q[i] - x[i]).abs())
            .fold(0.0, f64::max)
            / peak;
        eprintln!("{c:?}: |exact - rk4| / peak = {err:e} (peak {peak:e})");
        assert!(peak > 0.0 && err < RK4_REL_TOL, "{c:?}: error / peak {err:e}");
    }
    assert!(
        trace.q.iter().all(|q| q[2] == 0.0),
        "a symmetric bump must not roll the machine"
    );
}
