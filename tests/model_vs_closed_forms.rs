//! The analytic model of the machine *file* `validation/machines/mmt45.toml` against closed forms.
//!
//! With l1 = l2 the equations of eq. (6), derived from eq. (2)-(5), decouple:
//! p_z = sqrt(4k/m), p_th1 = sqrt(2k(l1^2 + l2^2)/J1), p_th2 = sqrt(4 k l^2/J2), i.e. 50, 200 and
//! 100 rad/s for the MMT 45, and the matrices printed in eq. (7) (every entry 4x) give twice that.
//! Damping ratios of decoupled modes are (modal damping) / (2 inertia p). The crate
//! `ridecheck-model` has the detailed closed-form tests (`crates/model/tests/closed_forms.rs`) and,
//! for a machine whose heave and pitch couple, the check against an RK4 integration of the
//! equations of motion written out by hand (`crates/model/tests/rk4.rs`).

use ridecheck_machine::Machine;
use ridecheck_model::{modes::modal_table, plant::printed_eq7_departures};

use crate::util::root;

/// Eigenpulsations of a 3x3 symmetric problem: a few ulps relative.
const P_REL_TOL: f64 = 1e-12;
/// Damping ratio from the state-matrix eigenvalues vs the closed form: rounding of the Schur form.
const ZETA_ABS_TOL: f64 = 1e-12;
/// omega_d from the Schur form of the 6x6 state matrix, relative to p (eigenvalue error ~eps |A|).
const OMEGA_REL_TOL: f64 = 1e-9;

fn mmt45() -> Machine {
    Machine::load(&root().join("validation/machines/mmt45.toml")).expect("the paper's machine file loads")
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
