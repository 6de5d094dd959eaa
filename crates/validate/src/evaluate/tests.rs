//! The rows of scenario files from stand-in runs whose errors are known by construction.
use super::*;
use crate::ScenarioReport;
use crate::run::{CaseResult, RunOptions, identify_twin, twin_config};
use ridecheck_machine::{Crest, Extremes, HeightGrid, Scene, Trace, TraceCrests};
use ridecheck_model::{CrestFinder, Matrices, Variant, modes::modes, response, response::road_inputs};
use ridecheck_twin::TwinRun;
use ridecheck_twin::field::FieldError;
use std::path::Path;

/// The exact crests of `analytic` (the case's exact response), every value scaled by `scale`.
fn scaled_crests(c: &crate::scenario::Case, analytic: &Trace, dt: f64, scale: f64) -> TraceCrests {
    let finder = CrestFinder::new(&c.machine, Variant::Derived, dt);
    let inputs = road_inputs(&c.machine, &c.terrain);
    let ext = |signal: Signal| {
        let on = |side: Side| {
            let cr = finder.extreme(analytic, &inputs, signal, side);
            Crest {
                value: cr.value * scale,
                t_s: cr.t_s,
            }
        };
        Extremes {
            max: on(Side::Max),
            min: on(Side::Min),
        }
    };
    TraceCrests {
        q: Coord::ALL.map(|c| ext(Signal::Coordinate(c))),
        qdd: Coord::ALL.map(|c| ext(Signal::Acceleration(c))),
        // The stand-in scales q and its derivatives only; its tire forces are the exact ones.
        tire_force_n: Wheel::ALL.map(|w| {
            let e = ext(Signal::TireForce(w));
            let unscale = |c: Crest| Crest {
                value: c.value / scale,
                t_s: c.t_s,
            };
            Extremes {
                max: unscale(e.max),
                min: unscale(e.min),
            }
        }),
    }
}

/// A stand-in twin: the exact response with every signal scaled by `1 + eps` (its crests the
/// exact crests scaled), so that each relative error is eps by construction.
fn fake_results(s: &Scenario, eps: f64) -> Vec<CaseResult> {
    s.cases
        .iter()
        .map(|c| {
            let dt = 1e-3;
            let analytic = response(&c.machine, Variant::Derived, &c.terrain, c.initial, c.duration_s, dt);
            let scale = |v: &Vec<[f64; 3]>| v.iter().map(|x| x.map(|y| y * (1.0 + eps))).collect();
            let trace = Trace {
                q: scale(&analytic.q),
                qd: scale(&analytic.qd),
                qdd: scale(&analytic.qdd),
                ..analytic.clone()
            };
            let crests = scaled_crests(c, &analytic, dt, 1.0 + eps);
            let m = modes(&Matrices::new(&c.machine, Variant::Derived));
            let identified = s.wants_modes().then(|| identify_twin(&trace, dt, &m));
            CaseResult {
                control: None,
                control_runs: Vec::new(),
                case: c.clone(),
                modes: m,
                printed_modes: modes(&Matrices::new(&c.machine, Variant::PrintedEq7)),
                analytic,
                twin: Some(TwinRun {
                    trace,
                    scene: Scene::default(),
                    heightfield: HeightGrid {
                        x0_m: 0.0,
                        dx_m: 1.0,
                        nx: 0,
                        y0_m: 0.0,
                        dy_m: 1.0,
                        ny: 0,
                        heights_m: Vec::new(),
                    },
                    field_error: FieldError::default(),
                    crests,
                }),
                identified,
                wheel_modes: None,
                identified_hop: None,
                assumptions: Vec::new(),
                unilateral: None,
                spectral: None,
                comfort: None,
                contact: None,
                contact_point: None,
                twin_config: twin_config(s, &RunOptions::default()),
                output_dt_s: dt,
                wall_s: 0.0,
            }
        })
        .collect()
}

fn scenario(name: &str) -> Scenario {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/scenarios");
    crate::scenario::load(&dir.join(format!("{name}.toml")), None).unwrap()
}

/// A 1e-3 error passes the 5e-3 checks of pitch and fails the 2e-5 / 5e-5 checks of heave and
/// acceleration of `bump-front-axle.toml`; roll stays zero in both models, within its absolute
/// 1e-6.
#[test]
fn scaled_twin_gives_the_scale_as_error() {
    let s = scenario("bump-front-axle");
    let results = fake_results(&s, 1e-3);
    let rows = evaluate(&s, &results);
    let row = rows
        .iter()
        .find(|r| r.quantity == Quantity::MaxErrorOverPeak && r.coordinate == Some(Coord::Heave))
        .unwrap();
    // The largest error is taken on the samples, the peak it is divided by is the continuous one.
    let sampled_over_continuous = |c: Coord| {
        let a = &results[0].analytic;
        let sampled = a.q.iter().fold(0.0_f64, |m, q| m.max(q[c.index()].abs()));
        let row = rows
            .iter()
            .find(|r| r.quantity == Quantity::MaxErrorOverPeak && r.coordinate == Some(c))
            .unwrap();
        sampled / row.analytic
    };
    let heave_ratio = sampled_over_continuous(Coord::Heave);
    // The 1 ms samples miss the heave crest by at most (p h)^2 / 8 = 3e-4 (p = 50 rad/s).
    assert!(heave_ratio <= 1.0 && heave_ratio > 1.0 - 3.2e-4, "{heave_ratio}");
    assert!(
        (row.metric_error.unwrap() - 1e-3 * heave_ratio).abs() < 1e-12,
        "{row:?}"
    );
    let verdicts: Vec<(String, bool)> = rows
        .iter()
        .filter_map(|r| r.verdict.as_ref().map(|v| (r.label(), v.pass)))
        .collect();
    let expected = [
        ("max_error_over_peak (heave)", false),
        ("nrms_error (heave)", false),
        ("peak_z_m", false),
        ("max_error_over_peak (pitch)", true),
        ("nrms_error (pitch)", true),
        ("peak_pitch_rad", true),
        ("peak_roll_rad", true),
        ("peak_accel_m_s2", false),
        ("rms_accel_m_s2", false),
    ]
    .map(|(l, p)| (l.to_string(), p));
    assert_eq!(verdicts, expected);
    for r in rows.iter().filter(|r| r.verdict.is_some()) {
        let v = r.verdict.as_ref().unwrap();
        let want = match (r.quantity, r.coordinate) {
            (Quantity::PeakRoll, _) => 0.0,
            (Quantity::MaxErrorOverPeak, Some(c)) => 1e-3 * sampled_over_continuous(c),
            _ => 1e-3,
        };
        assert!((v.error - want).abs() < 1e-12, "{}: {v:?}", r.label());
    }
    let report = ScenarioReport {
        scenario: s,
        results,
        rows,
    };
    let text = crate::report::terminal(&report);
    println!("{text}");
    assert!(
        text.starts_with("== bump-front-axle [Fig. 5 c)]  FAIL  (9 checks, 5 failed)\n"),
        "{text}"
    );
    assert!(text.contains("\n   FAILED peak_accel_m_s2: error "), "{text}");
    assert!(!text.contains("FAILED peak_pitch_rad"), "{text}");
}

#[test]
fn a_large_error_fails_the_check() {
    let s = scenario("free-damped");
    let results = fake_results(&s, 0.1);
    let rows = evaluate(&s, &results);
    let failed: Vec<&Row> = rows.iter().filter(|r| r.failed()).collect();
    assert!(failed.iter().any(|r| r.quantity == Quantity::MaxErrorOverPeak));
    // The modes of a scaled response are the same modes: those checks pass.
    let pulsations: Vec<&Row> = rows
        .iter()
        .filter(|r| matches!(r.quantity, Quantity::Pulsation(_)))
        .collect();
    assert_eq!(pulsations.len(), 3);
    assert!(
        pulsations.iter().all(|r| r.verdict.as_ref().is_some_and(|v| v.pass)),
        "{pulsations:#?}"
    );
    let report = ScenarioReport {
        scenario: s,
        results,
        rows,
    };
    println!("{}", crate::report::terminal(&report));
    let doc = crate::report::json(&[report], &ridecheck_machine::Machine::paper_mmt45(), Vec::new());
    assert!(doc["checks"].as_array().unwrap().iter().any(|c| c["pass"] == false));
}

/// The check of a row, `tolerance` relative (or absolute).
fn check_of(quantity: Quantity, error: ErrorKind, tolerance: f64) -> CheckSpec {
    CheckSpec {
        quantity,
        coordinates: Vec::new(),
        error,
        tolerance,
        why: "test".to_string(),
    }
}

/// Road heights of 1e300 give infinite peaks in both models, and inf - inf = NaN is skipped by
/// every max: the error over the peak comes out 0. No such row passes, and the JSON says why.
#[test]
fn a_row_with_a_value_that_is_not_finite_never_passes() {
    let check = check_of(Quantity::MaxErrorOverPeak, ErrorKind::Relative, 2e-5);
    let mut row = Row::new(Quantity::MaxErrorOverPeak, f64::INFINITY, Some(f64::INFINITY));
    row.metric_error = Some(0.0);
    apply_checks(std::slice::from_ref(&check), &mut row);
    let v = row.verdict.clone().unwrap();
    assert!(!v.pass && row.failed(), "{v:?}");
    assert!(v.failure().contains("not finite"), "{}", v.failure());
    // A NaN twin, an infinite error: the same.
    for (analytic, twin) in [(1.0, f64::NAN), (0.0, f64::NEG_INFINITY)] {
        let check = check_of(Quantity::PeakZ, ErrorKind::Relative, 0.5);
        let mut row = Row::new(Quantity::PeakZ, analytic, Some(twin));
        apply_checks(&[check], &mut row);
        assert!(row.failed(), "{row:?}");
    }
    // The finite row of the same numbers passes.
    let mut row = Row::new(Quantity::MaxErrorOverPeak, 0.05, Some(0.05));
    row.metric_error = Some(0.0);
    apply_checks(&[check], &mut row);
    assert!(row.verdict.as_ref().unwrap().pass);
}

/// An absolute tolerance at least |analytic| passes a twin of 0: such a check fails, saying why; a
/// check that the twin stays at an analytic 0 (roll under a symmetric input) is judged as before.
#[test]
fn an_absolute_tolerance_a_twin_at_rest_passes_is_reported_and_fails() {
    let check = check_of(Quantity::PeakZ, ErrorKind::Absolute, 5000.0);
    let mut row = Row::new(Quantity::PeakZ, 0.0576, Some(0.0576));
    apply_checks(std::slice::from_ref(&check), &mut row);
    let v = row.verdict.clone().unwrap();
    assert!(!v.pass && v.error == 0.0, "{v:?}");
    assert!(v.failure().contains("a twin of 0 would pass"), "{}", v.failure());
    let check = check_of(Quantity::PeakRoll, ErrorKind::Absolute, 1e-6);
    let mut row = Row::new(Quantity::PeakRoll, 0.0, Some(2.5e-9));
    apply_checks(std::slice::from_ref(&check), &mut row);
    assert!(row.verdict.as_ref().unwrap().pass, "{row:?}");
    let mut row = Row::new(Quantity::PeakRoll, 0.0, Some(2e-6));
    apply_checks(&[check], &mut row);
    assert!(row.failed(), "{row:?}");
}
