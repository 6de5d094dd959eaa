//! The readings of section 4 against closed forms. For l1 = l2 heave and pitch decouple: heave is
//! m z'' + 4c z' + 4k z = k (sum of the road inputs) + c (sum of their rates) and pitch
//! J1 th1'' + 2c(l1^2 + l2^2) th1' + 2k(l1^2 + l2^2) th1 = k l1 (Z_fd + Z_fs) - k l2 (Z_sd + Z_ss) + c (...)',
//! so every steady amplitude is a one-degree-of-freedom transmissibility, and the in-phase run from
//! rest is the classical response of a base-excited oscillator started at rest.

use nalgebra::Complex;
use ridecheck_machine::{Machine, Wheel};
use ridecheck_model::{
    Variant,
    load_coefficient::{
        PAPER_DLC, PAPER_DLC_ROUNDING, PAPER_SINE_AMPLITUDE_M as A, PAPER_SINE_OMEGA_RAD_S as W, Regime, RoadReading,
        SineLoadResponse, damping_readings, sine_load_readings, sine_load_response,
    },
};

/// A 3x3 complex solve against a closed-form ratio of two complex numbers: rounding only.
const STEADY_REL_TOL: f64 = 1e-12;
/// The run from rest: its crests are refined by the exact model to ~1e-8; what is left is the
/// first-order hold on the sine road at 1e-4 s, which lowers the sine by (w h)^2 / 12 = 2.5e-8, and
/// the z'' crest of the 50 rad/s start transient by (p / w)^2 more (measured 2e-7); 5x margin.
const FROM_REST_REL_TOL: f64 = 1e-6;

fn paper() -> Machine {
    Machine::paper_mmt45()
}

/// The heave oscillator m z'' + cc z' + kk z = kk Z + cc Z' driven by Z = A sin(w t) from t = 0,
/// started at rest: z = A |T| sin(w t + phi) + e^(-s t) (a cos w_d t + b sin w_d t), with a and b
/// from z(0) = z'(0) = 0, and z'' from the equation of motion.
struct FromRest {
    p2: f64,
    s: f64,
    wd: f64,
    amp: f64,
    phi: f64,
    a: f64,
    b: f64,
}

impl FromRest {
    fn new(kk: f64, cc: f64, mm: f64) -> FromRest {
        let p2 = kk / mm;
        let s = cc / (2.0 * mm);
        let wd = (p2 - s * s).sqrt();
        let tr = transmissibility(kk, cc, mm);
        let (amp, phi) = (A * tr.norm(), tr.arg());
        let a = -amp * phi.sin();
        let b = (s * a - amp * W * phi.cos()) / wd;
        FromRest {
            p2,
            s,
            wd,
            amp,
            phi,
            a,
            b,
        }
    }

    fn z(&self, t: f64) -> f64 {
        self.amp * (W * t + self.phi).sin()
            + (-self.s * t).exp() * (self.a * (self.wd * t).cos() + self.b * (self.wd * t).sin())
    }

    fn zd(&self, t: f64) -> f64 {
        let (a, b, s, wd) = (self.a, self.b, self.s, self.wd);
        self.amp * W * (W * t + self.phi).cos()
            + (-s * t).exp() * ((b * wd - s * a) * (wd * t).cos() - (a * wd + s * b) * (wd * t).sin())
    }

    fn zdd(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        -2.0 * self.s * self.zd(t) - self.p2 * self.z(t)
            + 2.0 * self.s * A * W * (W * t).cos()
            + self.p2 * A * (W * t).sin()
    }
}

/// max |f| over the 10 s run from rest: on a 1e-5 s grid, refined by the parabola at the largest
/// sample (off by ~(p h)^4 / 43 < 1e-14 for p <= 100 rad/s).
fn peak_abs(f: &dyn Fn(f64) -> f64) -> f64 {
    let h = 1e-5;
    let n = (ridecheck_model::load_coefficient::START_RUN_S / h).round() as usize;
    let (mut best, mut at) = (0.0_f64, 0);
    for i in 0..=n {
        let v = f(i as f64 * h).abs();
        if v > best {
            (best, at) = (v, i);
        }
    }
    if at == 0 || at == n {
        return best;
    }
    let y = |i: usize| f(i as f64 * h).abs();
    ridecheck_machine::parabola_vertex(y(at - 1), y(at), y(at + 1)).1
}

/// One-degree-of-freedom transmissibility (kk + i w cc) / (kk - mm w^2 + i w cc).
fn transmissibility(kk: f64, cc: f64, mm: f64) -> Complex<f64> {
    Complex::new(kk, W * cc) / Complex::new(kk - mm * W * W, W * cc)
}

/// The per-tire dynamic force amplitude |(k + i w c)(Z_w - z - x_w th1)| of the derived model for
/// l1 = l2, with heave and pitch from their transmissibilities.
fn tire_force_amplitudes(m: &Machine, road: RoadReading) -> [f64; 4] {
    let z_w = road.phasors(m, A, W);
    let (k, c) = (m.k_n_m, m.c_n_s_m);
    let arm2 = m.l1_m * m.l1_m + m.l2_m * m.l2_m;
    // Heave: 4k, 4c, mass m, forced by (k + i w c) sum Z_w.
    let sum: Complex<f64> = z_w.iter().sum();
    let z = transmissibility(4.0 * k, 4.0 * c, m.mass_kg) * sum / 4.0;
    // Pitch: 2k arm2, 2c arm2, inertia J1, forced by (k + i w c)(l1 (Z_fd + Z_fs) - l2 (Z_sd + Z_ss)).
    let moment = (z_w[0] + z_w[1]) * m.l1_m - (z_w[2] + z_w[3]) * m.l2_m;
    let th = transmissibility(2.0 * k * arm2, 2.0 * c * arm2, m.j1_pitch_kg_m2) * moment / (2.0 * arm2);
    Wheel::ALL.map(|w| {
        let x = m.wheel_x_m(w);
        (Complex::new(k, W * c) * (z_w[w.index()] - z - th * x)).norm()
    })
}

#[test]
fn steady_states_are_one_degree_of_freedom_transmissibilities() {
    let m = paper();
    let g = m.static_loads_n();
    for road in RoadReading::ALL {
        let r = sine_load_response(&m, road, Regime::SteadyState, Variant::Derived, A, W);
        let want = tire_force_amplitudes(&m, road);
        for i in 0..4 {
            let f = want[i] / g[i];
            assert!(
                (r.dynamic_over_static[i] / f - 1.0).abs() < STEADY_REL_TOL,
                "{road:?} tire {i}: {} vs {f}",
                r.dynamic_over_static[i]
            );
            assert!((r.peak_force_over_static[i] - (1.0 + f)).abs() < STEADY_REL_TOL * (1.0 + f));
        }
    }
    // All four in phase: heave alone, |F_d| / G = w^2 A |T| / g per tire and per machine (m z'' is
    // the sum of the four dynamic forces).
    let t = transmissibility(4.0 * m.k_n_m, 4.0 * m.c_n_s_m, m.mass_kg).norm();
    let r = sine_load_response(&m, RoadReading::AllInPhase, Regime::SteadyState, Variant::Derived, A, W);
    let want = W * W * A * t / m.g_m_s2;
    assert!((r.machine_dynamic_over_weight / want - 1.0).abs() < STEADY_REL_TOL);
    assert!((r.heave_m / (A * t) - 1.0).abs() < STEADY_REL_TOL);
    // Eq. (9) as printed: k |z - delta_w| / (m g) = k A / (m g) when only heave moves (z - delta_w = Z_w).
    let eq9 = m.k_n_m * A / (m.mass_kg * m.g_m_s2);
    assert!(
        r.eq9_as_printed.iter().all(|&e| (e / eq9 - 1.0).abs() < STEADY_REL_TOL),
        "{r:?}"
    );
}

/// The printed eq. (7): heave 16k, 16c forced by 4k and 4c times the sum of the road inputs.
#[test]
fn printed_in_phase_heave_is_its_own_transmissibility() {
    let m = paper();
    let t = transmissibility(16.0 * m.k_n_m, 16.0 * m.c_n_s_m, m.mass_kg).norm();
    let r = sine_load_response(
        &m,
        RoadReading::AllInPhase,
        Regime::SteadyState,
        Variant::PrintedEq7,
        A,
        W,
    );
    assert!(
        (r.heave_m / (A * t) - 1.0).abs() < STEADY_REL_TOL,
        "{} vs {}",
        r.heave_m,
        A * t
    );
}

/// The base-excited oscillator from rest: z(0) = z'(0) = 0 with Z = A sin(w t) from t = 0:
/// z = A |T| sin(w t + phi) + e^(-s t) (a cos w_d t + b sin w_d t), a and b from the initial state;
/// z'' from the equation of motion. Per tire (in phase) F_d = m z'' / 4: every measure is max |z''|.
#[test]
fn in_phase_run_from_rest_matches_the_closed_form() {
    let m = paper();
    let osc = FromRest::new(4.0 * m.k_n_m, 4.0 * m.c_n_s_m, m.mass_kg);
    let z_max = peak_abs(&|t| osc.z(t));
    let acc = peak_abs(&|t| osc.zdd(t));
    let a_max = peak_abs(&|t| osc.zdd(t).max(0.0));
    let r = sine_load_response(&m, RoadReading::AllInPhase, Regime::FromRest, Variant::Derived, A, W);
    let g = m.g_m_s2;
    let close = |x: f64, y: f64| (x / y - 1.0).abs() < FROM_REST_REL_TOL;
    assert!(close(r.heave_m, z_max), "heave {} vs {z_max}", r.heave_m);
    assert!(close(r.accel_m_s2, acc), "accel {} vs {acc}", r.accel_m_s2);
    assert!(close(r.machine_dynamic_over_weight, acc / g));
    for i in 0..4 {
        assert!(close(r.peak_force_over_static[i], 1.0 + a_max / g), "{r:?}");
        assert!(close(r.dynamic_over_static[i], acc / g), "{r:?}");
    }
    println!(
        "in phase from rest: heave {:.6} m, accel {:.5} m/s^2, peak F/G {:.5}",
        r.heave_m, r.accel_m_s2, r.peak_force_over_static[0]
    );
}

/// The damping sentence's nearest readings, from closed forms: heave decouples from pitch
/// (l1 = l2), so with the road on both axles z'' is half the in-phase z'' plus half of it delayed by
/// (l1 + l2) / v; on the front axle alone it is half the in-phase z''. The printed eq. (7) heave is
/// the same oscillator with 16 k and 16 c.
#[test]
fn damping_readings_of_the_acceleration_match_closed_forms() {
    use ridecheck_model::load_coefficient::{Amplitude, FIG3_CENTRE_K_N_M};
    let find = |list: &[ridecheck_model::load_coefficient::DampingReading], road: RoadReading, variant: Variant| {
        *list
            .iter()
            .find(|r| {
                r.road == road
                    && r.regime == Regime::FromRest
                    && r.variant == variant
                    && r.amplitude == Amplitude::Accel
            })
            .unwrap()
    };
    // Derived, the paper's machine, both axles: A(800) / A(7000) = 126.3 %.
    let m = paper();
    let tau = (m.l1_m + m.l2_m) / m.speed_m_s;
    let both = |c: f64| {
        let osc = FromRest::new(4.0 * m.k_n_m, 4.0 * c, m.mass_kg);
        peak_abs(&|t| 0.5 * osc.zdd(t) + 0.5 * osc.zdd(t - tau))
    };
    let want = both(800.0) / both(7000.0);
    let r = find(
        &damping_readings(&m, 800.0, 7000.0),
        RoadReading::BothAxles,
        Variant::Derived,
    );
    assert!(
        (r.ratio() / want - 1.0).abs() < FROM_REST_REL_TOL,
        "{} vs {want}",
        r.ratio()
    );
    // Printed eq. (7) at the centre of Fig. 3's range, front axle: (A(800) - A(7000)) / A(7000) = 12.8 %.
    let soft = Machine {
        k_n_m: FIG3_CENTRE_K_N_M,
        ..paper()
    };
    let front = |c: f64| {
        let osc = FromRest::new(16.0 * soft.k_n_m, 16.0 * c, soft.mass_kg);
        peak_abs(&|t| 0.5 * osc.zdd(t))
    };
    let want_soft = front(800.0) / front(7000.0) - 1.0;
    let r = find(
        &damping_readings(&soft, 800.0, 7000.0),
        RoadReading::FrontAxle,
        Variant::PrintedEq7,
    );
    // A difference of two close numbers: the tolerance scales by A / (A_low - A_high) ~ 9.
    assert!(
        (r.decrease_over_high() - want_soft).abs() < 10.0 * FROM_REST_REL_TOL,
        "{} vs {want_soft}",
        r.decrease_over_high()
    );
    println!(
        "both axles, derived: A800 / A7000 = {:.4} %; front axle, printed, k = 4e5: (A800 - A7000) / A7000 = {:.4} %",
        100.0 * want,
        100.0 * want_soft
    );
    assert!((100.0 * want - 126.318).abs() < 1e-3 && (100.0 * want_soft - 12.781).abs() < 1e-3);
}

/// The paper's DLC = 1.6 (section 4, eq. 9) is reproduced by exactly one reading: the steady state
/// with all four wheels in phase, peak total tire force over the static load (derived model),
/// 1 + w^2 A |T| / g = 1.62427; the next nearest (front axle only, steady) is 0.27 away.
#[test]
fn only_the_steady_in_phase_peak_tire_force_rounds_to_the_papers_dlc() {
    let m = paper();
    let mut hits = Vec::new();
    let mut nearest_miss = f64::INFINITY;
    for r in sine_load_readings(&m) {
        let measures = [
            ("peak F / G", SineLoadResponse::worst_tire(&r.peak_force_over_static).1),
            ("|F_d| / G", SineLoadResponse::worst_tire(&r.dynamic_over_static).1),
            ("F_d / m g", r.machine_dynamic_over_weight),
            ("eq. 9 as printed", SineLoadResponse::worst_tire(&r.eq9_as_printed).1),
        ];
        for (name, v) in measures {
            if (v - PAPER_DLC).abs() < PAPER_DLC_ROUNDING {
                hits.push((r.road, r.regime, r.variant, name, v));
            } else {
                nearest_miss = nearest_miss.min((v - PAPER_DLC).abs());
            }
        }
    }
    assert_eq!(hits.len(), 1, "{hits:#?}");
    assert!(nearest_miss > 0.25, "another reading is {nearest_miss} from 1.6");
    let (road, regime, variant, name, v) = hits[0];
    assert_eq!(
        (road, regime, variant, name),
        (
            RoadReading::AllInPhase,
            Regime::SteadyState,
            Variant::Derived,
            "peak F / G"
        )
    );
    let t = transmissibility(4.0 * m.k_n_m, 4.0 * m.c_n_s_m, m.mass_kg).norm();
    let want = 1.0 + W * W * A * t / m.g_m_s2;
    assert!((v - want).abs() < STEADY_REL_TOL, "{v} vs {want}");
    assert!((want - 1.62427).abs() < 5e-6, "{want}");
}

/// Steady amplitudes barely depend on c at w = 5.5 rad/s (w / p_z = 0.11): from c = 800 to 7000 N s/m
/// the in-phase heave changes by |T(800)| / |T(7000)| - 1, a few 1e-6.
#[test]
fn steady_heave_ratio_over_the_damping_range_is_the_transmissibility_ratio() {
    let m = paper();
    let readings = damping_readings(&m, 800.0, 7000.0);
    let r = readings
        .iter()
        .find(|r| {
            r.road == RoadReading::AllInPhase
                && r.regime == Regime::SteadyState
                && r.variant == Variant::Derived
                && r.amplitude == ridecheck_model::load_coefficient::Amplitude::Heave
        })
        .unwrap();
    let t = |c: f64| transmissibility(4.0 * m.k_n_m, 4.0 * c, m.mass_kg).norm();
    let want = t(800.0) / t(7000.0);
    assert!(
        (r.ratio() / want - 1.0).abs() < STEADY_REL_TOL,
        "{} vs {want}",
        r.ratio()
    );
    assert!((want - 1.0).abs() < 1e-5, "{want}");
}
