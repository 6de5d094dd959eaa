//! Tests of the random-road checks on synthetic traces: shares, RMS differences, the sentence.

use super::*;
use std::path::Path;

/// Round-off of sums over a few samples.
const ROUNDING: f64 = 1e-12;

fn thresholds() -> Thresholds {
    Thresholds::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/assumptions.toml")).unwrap()
}

/// A trace of `machine` sampled at `t_s`, with z'' = `accel`, th1 = `pitch`, th2 = 0, and
/// tire forces `force(k, tire)`.
fn trace(machine: &Machine, t_s: &[f64], accel: &[f64], pitch: &[f64], force: impl Fn(usize, usize) -> f64) -> Trace {
    let mut t = Trace::with_capacity(machine, t_s.len());
    for (k, &time) in t_s.iter().enumerate() {
        t.t_s.push(time);
        t.q.push([0.0, pitch[k], 0.0]);
        t.qd.push([0.0; 3]);
        t.qdd.push([accel[k], 0.0, 0.0]);
        t.road_m.push([0.0; 4]);
        t.deflection_m.push([0.0; 4]);
        t.tire_force_n.push([0, 1, 2, 3].map(|i| force(k, i)));
        t.seat_accel_m_s2.push([0.0, 0.0, accel[k]]);
    }
    t
}

#[test]
fn shares_weight_each_sample_by_its_time() {
    // Uniform samples: the ends stand for half an interval. Off the road at the 2nd and 3rd of
    // five samples (0.1 s each of a 0.4 s run): 50%.
    let w = sample_weights_s(&[0.0, 0.1, 0.2, 0.3, 0.4]);
    assert!((share(&w, |k| k == 1 || k == 2) - 0.5).abs() < ROUNDING);
    assert!((share(&w, |k| k == 0) - 0.125).abs() < ROUNDING);
    // Uneven samples: a sample between 0 and 1 s stands for 0.5 s of a 1.2 s run.
    let w = sample_weights_s(&[0.0, 0.2, 1.0, 1.2]);
    assert!((share(&w, |k| k == 1) - 0.5 / 1.2).abs() < ROUNDING);
    // One sample stands for itself.
    assert_eq!(share(&sample_weights_s(&[3.0]), |_| true), 1.0);
    assert_eq!(share(&sample_weights_s(&[]), |_| true), 0.0);
}

#[test]
fn rms_of_a_square_wave_and_dlc_of_a_tire_off_the_road() {
    let w = sample_weights_s(&[0.0, 1.0, 2.0]);
    // Trapezoid of x^2 = 4 at the ends, 1 in the middle: (0.5 * 4 + 1 + 0.5 * 4) / 2.
    assert!((rms(&w, [2.0, -1.0, 2.0].into_iter()) - 2.5f64.sqrt()).abs() < ROUNDING);
    let m = Machine::paper_mmt45();
    let g = m.static_loads_n();
    let t_s: Vec<f64> = (0..5).map(|k| 0.1 * k as f64).collect();
    // Front right: off the road (force 0) in the middle three samples, static load at the ends.
    let uni = trace(&m, &t_s, &[0.0; 5], &[0.0; 5], |k, i| {
        if i == 0 && (1..4).contains(&k) { 0.0 } else { g[i] }
    });
    let fig = tire_figures(&uni, 0, 0.0, false);
    assert!((fig[0].0 - 0.75).abs() < ROUNDING, "{fig:?}");
    // F - G = -G for 0.3 s of 0.4 s: RMS DLC sqrt(0.75).
    assert!((fig[0].1 - 0.75f64.sqrt()).abs() < ROUNDING, "{fig:?}");
    assert_eq!(fig[0].2, g[0]);
    assert_eq!((fig[1].0, fig[1].1), (0.0, 0.0));
}

#[test]
fn checks_compare_rms_and_report_each_tire() {
    let m = Machine::paper_mmt45();
    let g = m.static_loads_n();
    let th = thresholds();
    let t_s: Vec<f64> = (0..5).map(|k| 0.1 * k as f64).collect();
    let accel = [1.0, -1.0, 1.0, -1.0, 1.0];
    let pitch = [0.01, -0.01, 0.01, -0.01, 0.01];
    // The linear model: every tire +-20% of its static load, front right pulling at sample 2.
    let lin_force = |k: usize, i: usize| {
        if i == 0 && k == 2 {
            -0.1 * g[i]
        } else {
            g[i] * (1.0 + if k.is_multiple_of(2) { 0.2 } else { -0.2 })
        }
    };
    let analytic = trace(&m, &t_s, &accel, &pitch, lin_force);
    // The unilateral twin: 10% more z'' and the front right off the road at sample 2.
    let uni_accel = accel.map(|a| 1.1 * a);
    let uni_force = |k: usize, i: usize| if i == 0 && k == 2 { 0.0 } else { lin_force(k, i) };
    let unilateral = trace(&m, &t_s, &uni_accel, &pitch, uni_force);
    let (contact, rms_v, reports) = random_road_checks("s", &m, &analytic, &unilateral, 0.0, &th);
    // Sample 2 stands for 0.1 s of the 0.4 s run.
    assert!((contact.value - 0.25).abs() < ROUNDING);
    assert!(!contact.holds);
    assert_eq!(reports[0].off_road_share, contact.value);
    assert_eq!(reports[1].off_road_share, 0.0);
    assert!(
        contact
            .detail
            .contains("front_right off the road 25.0% of the window (linear model pulls 25.0%)"),
        "{}",
        contact.detail
    );
    // z'': |1 - 1.1| / 1.1; the front right's DLC: linear -1.1 G, unilateral -G at sample 2.
    let dlc_lin = ((0.5 * 0.04 + 0.04 + 1.21 + 0.04 + 0.5 * 0.04) / 4.0f64).sqrt();
    let dlc_uni = ((0.5 * 0.04 + 0.04 + 1.0 + 0.04 + 0.5 * 0.04) / 4.0f64).sqrt();
    assert!((reports[0].rms_dlc_linear - dlc_lin).abs() < ROUNDING);
    assert!((reports[0].rms_dlc_unilateral - dlc_uni).abs() < ROUNDING);
    assert!((reports[1].rms_dlc_linear - 0.2).abs() < ROUNDING);
    assert!((reports[0].peak_force_linear_n - 1.2 * g[0]).abs() < ROUNDING * g[0]);
    let accel_rel = 0.1 / 1.1;
    assert!(accel_rel > dlc_lin - dlc_uni, "the test wants z'' to be the largest");
    assert!((rms_v.value - accel_rel).abs() < ROUNDING, "{}", rms_v.detail);
    assert!(!rms_v.holds);
    assert!(rms_v.detail.starts_with("largest: z''"), "{}", rms_v.detail);
    // Roll is zero in both: not excited, not compared.
    assert!(rms_v.detail.contains("th2 not excited"), "{}", rms_v.detail);
    let p = contact_point(RoadClass::C, &m, &analytic, &unilateral, 0.0, &th);
    assert_eq!(
        (p.off_road_share, p.rms_difference, p.holds),
        (contact.value, rms_v.value, false)
    );
    assert!((p.speed_km_h - m.speed_m_s * 3.6).abs() < ROUNDING);
    // The same trace twice: nothing off the road, no difference.
    let same = contact_point(RoadClass::A, &m, &analytic, &analytic, 0.0, &th);
    assert_eq!(
        (same.off_road_share, same.rms_difference, same.holds),
        (0.25, 0.0, false)
    );
    let calm = trace(&m, &t_s, &accel, &pitch, |k, i| {
        g[i] * (1.0 + if k.is_multiple_of(2) { 0.2 } else { -0.2 })
    });
    let calm = contact_point(RoadClass::A, &m, &calm, &calm, 0.0, &th);
    assert_eq!((calm.off_road_share, calm.rms_difference, calm.holds), (0.0, 0.0, true));
    // +0, not -0: the share is printed.
    assert!(calm.off_road_share.is_sign_positive());
}

fn point(class: &str, speed_km_h: f64, off_road_share: f64, holds: bool) -> ContactPoint {
    ContactPoint {
        class: class.parse().expect("a class letter"),
        speed_km_h,
        off_road_share,
        rms_difference: 0.01,
        holds,
    }
}

#[test]
fn the_sentence_names_the_highest_class_and_speed() {
    let points = vec![
        // Given out of order: the sentence sorts classes A..H and speeds up.
        point("C", 20.0, 0.032, false),
        point("A", 40.0, 0.0, true),
        point("B", 20.0, 0.0, true),
        point("A", 20.0, 0.0, true),
        point("B", 40.0, 0.004, false),
        point("C", 40.0, 0.05, false),
        point("A", 60.0, 0.002, false),
        point("B", 60.0, 0.01, false),
        point("C", 60.0, 0.1, false),
    ];
    assert_eq!(
        holds_up_to(&points),
        "the linear model holds up to class B at 20 km/h (class C: 3.2% of the time off the road, RMS difference 1.0%), \
         up to class A at 40 km/h (class B: 0.40% of the time off the road, RMS difference 1.0%), \
         at no class at 60 km/h (class A: 0.20% of the time off the road, RMS difference 1.0%); \
         at class A up to 40 km/h (60 km/h: 0.20% of the time off the road, RMS difference 1.0%), \
         at class B up to 20 km/h (40 km/h: 0.40% of the time off the road, RMS difference 1.0%), \
         at class C at no speed (20 km/h: 3.2% of the time off the road, RMS difference 1.0%)"
    );
    // A class that holds at a speed after one that fails does not extend the range; a second
    // run (seed) of a class and speed that fails decides it.
    let points = vec![
        point("A", 10.0, 0.0, true),
        point("B", 10.0, 0.002, false),
        point("C", 10.0, 0.0, true),
    ];
    assert_eq!(
        holds_up_to(&points),
        "the linear model holds up to class A at 10 km/h (class B: 0.20% of the time off the road, RMS difference 1.0%)"
    );
    let points = vec![
        point("A", 10.0, 0.0, true),
        point("A", 10.0, 0.003, false),
        point("A", 10.0, 0.002, false),
    ];
    assert_eq!(
        holds_up_to(&points),
        "the linear model holds at no class at 10 km/h (class A: 0.30% of the time off the road, RMS difference 1.0%)"
    );
    // One class at several speeds: the part by class only; every speed holds.
    let points = vec![point("D", 5.0, 0.0, true), point("D", 12.5, 0.0, true)];
    assert_eq!(
        holds_up_to(&points),
        "the linear model holds at class D up to 12.5 km/h (every speed swept)"
    );
    // Speeds converted from m/s differ by round-off: one speed.
    let points = vec![point("A", 20.0, 0.0, true), point("B", 20.0 + 1e-9, 0.0, true)];
    assert_eq!(
        holds_up_to(&points),
        "the linear model holds up to class B at 20 km/h (every class swept)"
    );
    assert_eq!(holds_up_to(&[]), "no road class and speed was swept");
}

#[test]
fn shares_and_rms_are_taken_over_the_window_it_names() {
    let m = Machine::paper_mmt45();
    let g = m.static_loads_n();
    let th = thresholds();
    let t_s: Vec<f64> = (0..9).map(|k| 0.5 * k as f64).collect();
    // The front right off the road at 0.5 and 1 s (the lead, before the window at 2 s) and at 3 s;
    // the unilateral twin's z'' doubled before the window only.
    let force = |k: usize, i: usize| if i == 0 && [1, 2, 6].contains(&k) { 0.0 } else { g[i] };
    let accel = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0];
    let uni_accel: Vec<f64> = accel
        .iter()
        .enumerate()
        .map(|(k, a)| if k < 4 { 2.0 * a } else { *a })
        .collect();
    let pitch = [0.0; 9];
    let analytic = trace(&m, &t_s, &accel, &pitch, |_, i| g[i]);
    let unilateral = trace(&m, &t_s, &uni_accel, &pitch, force);
    let (whole, whole_rms, _) = random_road_checks("s", &m, &analytic, &unilateral, 0.0, &th);
    let (window, window_rms, reports) = random_road_checks("s", &m, &analytic, &unilateral, 2.0, &th);
    // Whole run: three samples of 0.5 s each of 4 s; window 2-4 s: sample 6, 0.5 s of 2 s.
    assert!((whole.value - 0.375).abs() < ROUNDING, "{}", whole.detail);
    assert!((window.value - 0.25).abs() < ROUNDING, "{}", window.detail);
    assert_eq!(reports[0].off_road_share, window.value);
    assert!(window.detail.contains("window 2.00-4.00 s"), "{}", window.detail);
    assert!(
        window_rms.detail.contains("window 2.00-4.00 s"),
        "{}",
        window_rms.detail
    );
    // The doubled z'' of the lead counts over the whole run only.
    let same_accel = "RMS z'' linear 1.0000e0 vs unilateral 1.0000e0 (+0.0%)";
    assert!(window_rms.detail.contains(same_accel), "{}", window_rms.detail);
    assert!(!whole_rms.detail.contains(same_accel), "{}", whole_rms.detail);
    let p = contact_point(RoadClass::C, &m, &analytic, &unilateral, 2.0, &th);
    assert_eq!((p.off_road_share, p.rms_difference), (window.value, window_rms.value));
}
