//! Crests of the continuous response against closed forms: the sampled crest of a fast mode is low
//! by up to 1 - cos(p h / 2) (0.5 % for the 200 rad/s pitch mode on a 1 ms grid);
//! [`CrestFinder`] re-runs the exact model between samples and must find the continuous crest.

use ridecheck_machine::{Coord, InitialState, Machine, Side, Terrain};
use ridecheck_model::{CrestFinder, Variant, crest::Signal, response, response::road_inputs};

/// The crest found on the 0.1 ms dense grid by the parabola: off by ~(p h')^4 / 43 = 3.7e-9 for
/// p h' = 0.02 (pitch), plus the exact discretization's rounding (~1e-12).
const CREST_REL_TOL: f64 = 1e-8;
/// The crest time: the vertex of a parabola fitted to a cosine is off by ~(p h')^2 / 24 h'.
const CREST_TIME_TOL_S: f64 = 1e-7;

/// Fig. 2 with c = 800 N s/m: pitch decouples (l1 = l2), th1 = (th1'(0) / w_d) e^(-s t) sin(w_d t)
/// with p^2 = 2 k (l1^2 + l2^2) / J1, s = zeta p = c (l1^2 + l2^2) / J1. Its first crest, where
/// th1' = 0, is at tan(w_d t) = w_d / s: the free-damped pitch peak that the 1 ms samples give as
/// 4.7510e-4 rad.
#[test]
fn free_damped_pitch_crest_matches_the_closed_form() {
    let m = Machine::paper_mmt45();
    assert_eq!(m.c_n_s_m, 800.0);
    let dt = 1e-3;
    let trace = response(&m, Variant::Derived, &Terrain::Flat, InitialState::PAPER_FIG2, 2.0, dt);
    let arm2 = m.l1_m * m.l1_m + m.l2_m * m.l2_m;
    let p = (2.0 * m.k_n_m * arm2 / m.j1_pitch_kg_m2).sqrt();
    let s = m.c_n_s_m * arm2 / m.j1_pitch_kg_m2;
    let wd = (p * p - s * s).sqrt();
    let v0 = InitialState::PAPER_FIG2.qd[Coord::Pitch.index()];
    let t_star = wd.atan2(s) / wd;
    let crest = v0 / wd * (-s * t_star).exp() * (wd * t_star).sin();

    let finder = CrestFinder::new(&m, Variant::Derived, dt);
    let inputs = road_inputs(&m, &Terrain::Flat);
    let found = finder.extreme(&trace, &inputs, Signal::Coordinate(Coord::Pitch), Side::Max);
    let sampled = trace.q.iter().map(|q| q[1]).fold(f64::NEG_INFINITY, f64::max);
    println!(
        "pitch crest: closed form {crest:.10e} rad at {t_star:.7} s; found {:.10e} at {:.7} s; sampled {sampled:.6e} ({:.3} % low)",
        found.value,
        found.t_s,
        100.0 * (1.0 - sampled / crest)
    );
    assert!(
        (found.value / crest - 1.0).abs() < CREST_REL_TOL,
        "found {} vs {crest}",
        found.value
    );
    assert!(
        (found.t_s - t_star).abs() < CREST_TIME_TOL_S,
        "{} vs {t_star}",
        found.t_s
    );
    // The samples alone are 0.18 % low: the test would see a finder that only read them.
    assert!(1.0 - sampled / crest > 1e-3, "sampled {sampled} vs {crest}");
}

/// The trough of heave, and an accelerated signal: z'' = -(2 s z' + p^2 z) for the free heave
/// z = (z'(0) / w_d) e^(-s t) sin(w_d t); the finder's minimum of z'' against a dense evaluation of
/// the closed form (1e-7 s grid, off the crest by (p h)^2 / 8 ~ 3e-11).
#[test]
fn heave_trough_and_acceleration_crest_match_the_closed_form() {
    let m = Machine::paper_mmt45();
    let dt = 1e-3;
    let trace = response(&m, Variant::Derived, &Terrain::Flat, InitialState::PAPER_FIG2, 1.0, dt);
    let p = (4.0 * m.k_n_m / m.mass_kg).sqrt();
    let s = 2.0 * m.c_n_s_m / m.mass_kg;
    let wd = (p * p - s * s).sqrt();
    let v0 = InitialState::PAPER_FIG2.qd[Coord::Heave.index()];
    let z = |t: f64| v0 / wd * (-s * t).exp() * (wd * t).sin();
    let zd = |t: f64| v0 / wd * (-s * t).exp() * (wd * (wd * t).cos() - s * (wd * t).sin());
    let zdd = |t: f64| -(2.0 * s * zd(t) + p * p * z(t));
    let dense_min = |f: &dyn Fn(f64) -> f64| {
        (0..=10_000_000)
            .map(|i| f(i as f64 * 1e-7))
            .fold(f64::INFINITY, f64::min)
    };
    let finder = CrestFinder::new(&m, Variant::Derived, dt);
    let inputs = road_inputs(&m, &Terrain::Flat);
    for (name, signal, f) in [
        ("z", Signal::Coordinate(Coord::Heave), &z as &dyn Fn(f64) -> f64),
        ("z''", Signal::Acceleration(Coord::Heave), &zdd),
    ] {
        let want = dense_min(f);
        let found = finder.extreme(&trace, &inputs, signal, Side::Min);
        println!(
            "{name}: trough {want:.10e}, found {:.10e} at {:.6} s",
            found.value, found.t_s
        );
        assert!(
            (found.value / want - 1.0).abs() < CREST_REL_TOL,
            "{name}: {} vs {want}",
            found.value
        );
    }
}
