//! The seat evaluation of ISO 2631-1:1997 ([`seat_comfort`]) against closed forms on sines, and
//! its refusals.

use crate::common::Rng;
use ridecheck_signal::{
    ComfortError, EU_ACTION_A8_M_S2, EU_LIMIT_A8_M_S2, EuVerdict, ExposureError, SeatAxis, Weighting, WeightingError,
    WeightingFilter, WeightingMethod, axis_comfort, comfort_reaction, crest_factor, running_rms, seat_comfort, vdv,
    weighted_rms,
};
use std::f64::consts::{PI, SQRT_2};

/// Sampling step, s (1 kHz: 5 times the minimum rate, 200 to 1000 samples per period below 5 Hz).
const DT_S: f64 = 1e-3;
/// Record length, s.
const RECORD_S: f64 = 60.0;
/// Start of the steady part, s: the weightings' slowest mode (the 0.4 Hz high pass) decays as
/// exp(-1.78 t), 2e-8 after 10 s.
const SETTLED_S: f64 = 10.0;
/// Relative error of a running r.m.s. in the steady part against A |H(f)| / sqrt 2: the remaining
/// transient (2e-8) and the rectangle rule over a window of whole periods (exact); measured below
/// 1e-8.
const STEADY_REL: f64 = 1e-6;
/// Relative error of a whole-record statistic (a_w, VDV, MTVV) of a switched-on sine against its
/// steady-state closed form: the start-up transient of the weighting, a decaying oscillation of
/// the order of the amplitude lasting about 1 / 1.78 s, changes a mean over 60 s by a few 1e-3
/// at most (cross term of transient and steady state over the record); measured below 2.5e-3.
const TRANSIENT_REL: f64 = 1e-2;

/// Relative error of the sampled peak of a weighted sine: the weighting shifts its phase, so the
/// peak falls up to half a step from a sample, 1 - cos(pi f dt) = 1.2e-4 at 5 Hz and 1 kHz.
const PEAK_REL: f64 = 1e-3;

fn sine(amp: f64, f_hz: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| amp * (2.0 * PI * f_hz * j as f64 * DT_S).sin())
        .collect()
}

/// |H(f)| of the weighting as the method applies it: the analogue W for the FFT, the digital
/// cascade for the IIR.
fn gain(w: Weighting, method: WeightingMethod, f_hz: f64) -> f64 {
    match method {
        WeightingMethod::Fft => w.magnitude(f_hz),
        WeightingMethod::Iir => WeightingFilter::new(w, DT_S).unwrap().response(f_hz).norm(),
    }
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

/// Sines of amplitudes A_x, A_y, A_z at f_x, f_y, f_z on the three axes: a_w = A |W(f)| / sqrt 2
/// per axis (Wd, Wd, Wk), the vibration total values their root sums of squares with k = 1, 1, 1
/// and 1.4, 1.4, 1, and the crest factor sqrt 2.
#[test]
fn sines_give_a_w_of_a_times_w_over_root_two_per_axis() {
    let n = (RECORD_S / DT_S).round() as usize;
    let settled = (SETTLED_S / DT_S).round() as usize;
    let amp = [0.8, 0.5, 1.2];
    let f_hz = [1.0, 2.0, 5.0];
    let x = sine(amp[0], f_hz[0], n);
    let y = sine(amp[1], f_hz[1], n);
    let z = sine(amp[2], f_hz[2], n);
    for method in [WeightingMethod::Fft, WeightingMethod::Iir] {
        let seat = seat_comfort([&x, &y, &z], DT_S, None, method).unwrap();
        assert!((seat.duration_s - RECORD_S).abs() < 1e-9);
        assert!(seat.exposure.is_none());
        let mut want = [0.0; 3];
        for (i, axis) in SeatAxis::ALL.into_iter().enumerate() {
            let a = &seat.axes[i];
            assert_eq!(a.weighting, axis.weighting());
            assert_eq!(a.weighted_m_s2.len(), n);
            let m = (1.0 / DT_S).round() as usize;
            assert_eq!(a.running_rms_m_s2.len(), n - m + 1);
            want[i] = amp[i] * gain(a.weighting, method, f_hz[i]) / SQRT_2;
            let steady = a.running_rms_m_s2[settled..].iter();
            let worst = steady.map(|&r| rel(r, want[i])).fold(0.0, f64::max);
            assert!(
                worst < STEADY_REL,
                "{method:?} {}: running r.m.s. {worst:e}",
                axis.name()
            );
            let e = rel(a.a_w_m_s2, want[i]);
            println!(
                "{method:?} {}: a_w {:.6} vs A|W|/sqrt 2 {:.6} ({e:.1e})",
                axis.name(),
                a.a_w_m_s2,
                want[i]
            );
            assert!(e < TRANSIENT_REL, "{method:?} {}: a_w {e:e}", axis.name());
            // The crest factor: sqrt 2 in the steady part; the start-up overshoot only raises the
            // whole record's.
            let steady_cf = crest_factor(&a.weighted_m_s2[settled..]);
            assert!(
                rel(steady_cf, SQRT_2) < PEAK_REL,
                "{method:?} {}: {steady_cf}",
                axis.name()
            );
            assert!(
                a.crest_factor >= steady_cf * (1.0 - TRANSIENT_REL),
                "{}",
                a.crest_factor
            );
            // A steady sine: VDV / (a_w T^1/4) = sqrt 2 (3/8)^(1/4) = 1.107; MTVV / a_w = 1 but for
            // the start-up overshoot in the first windows (up to 6 % here), so only MTVV >= a_w.
            let vdv_ratio = SQRT_2 * 0.375_f64.powf(0.25);
            assert!(
                rel(a.ratios.vdv_over_aw_t14, vdv_ratio) < TRANSIENT_REL,
                "{:?}",
                a.ratios
            );
            assert!(a.mtvv_m_s2 >= want[i] * (1.0 - STEADY_REL), "{:?}", a.ratios);
            assert!(a.basic_method_suffices);
            // The aggregate is the crate's metrics of its own weighted series.
            assert_eq!(a.a_w_m_s2, weighted_rms(&a.weighted_m_s2));
            assert_eq!(a.vdv_m_s175, vdv(&a.weighted_m_s2, DT_S));
            assert_eq!(a.crest_factor, crest_factor(&a.weighted_m_s2));
            assert_eq!(a.running_rms_m_s2, running_rms(&a.weighted_m_s2, DT_S, 1.0));
        }
        let aw = seat.axes.each_ref().map(|a| a.a_w_m_s2);
        let vtv = (aw[0].powi(2) + aw[1].powi(2) + aw[2].powi(2)).sqrt();
        assert!(rel(seat.vtv_comfort_m_s2, vtv) < 1e-12);
        let vtv_h = ((1.4 * aw[0]).powi(2) + (1.4 * aw[1]).powi(2) + aw[2].powi(2)).sqrt();
        assert!(rel(seat.vtv_health_m_s2, vtv_h) < 1e-12);
        assert_eq!(seat.comfort_reaction, comfort_reaction(seat.vtv_comfort_m_s2));
        let vtv_closed = (want[0].powi(2) + want[1].powi(2) + want[2].powi(2)).sqrt();
        assert!(rel(seat.vtv_comfort_m_s2, vtv_closed) < TRANSIENT_REL);
    }
}

/// A burst of N whole periods of a sine of amplitude A in silence: VDV = (3/8 (A |W|)^4 N / f)^(1/4).
#[test]
fn vdv_of_a_sine_burst() {
    let n = (RECORD_S / DT_S).round() as usize;
    let (amp, f_hz, periods) = (2.0, 4.0, 80.0);
    let start = (20.0 / DT_S).round() as usize;
    let len = (periods / f_hz / DT_S).round() as usize;
    let mut z = vec![0.0; n];
    for (j, v) in z.iter_mut().enumerate().skip(start).take(len) {
        *v = amp * (2.0 * PI * f_hz * j as f64 * DT_S).sin();
    }
    let zero = vec![0.0; n];
    for method in [WeightingMethod::Fft, WeightingMethod::Iir] {
        let seat = seat_comfort([&zero, &zero, &z], DT_S, None, method).unwrap();
        let aw = amp * gain(Weighting::Wk, method, f_hz);
        let want = (0.375 * aw.powi(4) * periods / f_hz).powf(0.25);
        let got = seat.axes[2].vdv_m_s175;
        println!("{method:?}: VDV of the burst {got:.6} vs {want:.6}");
        assert!(rel(got, want) < TRANSIENT_REL, "{method:?}: {got} vs {want}");
        // Silent axes: all zero, their crest factor undefined.
        assert_eq!(seat.axes[0].a_w_m_s2, 0.0);
        assert!(seat.axes[0].crest_factor.is_nan());
    }
}

/// A sine whose amplitude steps from A1 to A2 = 3 A1 half-way: MTVV = A2 |W| / sqrt 2, and the
/// ratio MTVV / a_w = A2 / sqrt((A1^2 + A2^2) / 2) = 1.342.
#[test]
fn mtvv_of_a_step_in_amplitude() {
    let n = (RECORD_S / DT_S).round() as usize;
    let (a1, a2, f_hz) = (0.5, 1.5, 5.0);
    let z: Vec<f64> = (0..n)
        .map(|j| {
            let t = j as f64 * DT_S;
            (if t < 0.5 * RECORD_S { a1 } else { a2 }) * (2.0 * PI * f_hz * t).sin()
        })
        .collect();
    let zero = vec![0.0; n];
    for method in [WeightingMethod::Fft, WeightingMethod::Iir] {
        let seat = seat_comfort([&zero, &zero, &z], DT_S, None, method).unwrap();
        let g = gain(Weighting::Wk, method, f_hz);
        let a = &seat.axes[2];
        let want = a2 * g / SQRT_2;
        println!("{method:?}: MTVV {:.6} vs {want:.6}", a.mtvv_m_s2);
        assert!(rel(a.mtvv_m_s2, want) < TRANSIENT_REL, "{method:?}: {}", a.mtvv_m_s2);
        let ratio = a2 / ((a1 * a1 + a2 * a2) / 2.0).sqrt();
        assert!(rel(a.ratios.mtvv_over_aw, ratio) < TRANSIENT_REL, "{:?}", a.ratios);
    }
}

/// Relative tolerance of A(8) and the daily VDV against their scaling: the same a_w or VDV
/// multiplied by a closed-form factor, so only rounding.
const SCALE_REL: f64 = 1e-12;
/// Relative step across an action or limit value: far above the rounding of A(8), far below any
/// physical resolution.
const VERDICT_STEP: f64 = 1e-6;

/// A(8) = max(1.4 a_wx, 1.4 a_wy, a_wz) (T / 8 h)^(1/2) and VDV_day = max(1.4 VDV_x, ...)
/// (T / T_meas)^(1/4), and the verdicts flip at the action and limit values.
#[test]
fn daily_exposure_scales_with_time_and_judges_against_the_directive() {
    let n = (RECORD_S / DT_S).round() as usize;
    let x = sine(0.2, 1.0, n);
    let y = sine(0.1, 2.0, n);
    let z = sine(1.0, 5.0, n);
    let method = WeightingMethod::Iir;
    let seat = seat_comfort([&x, &y, &z], DT_S, Some(8.0), method).unwrap();
    let aw = seat.axes.each_ref().map(|a| a.a_w_m_s2);
    let vd = seat.axes.each_ref().map(|a| a.vdv_m_s175);
    assert!(aw[2] > 1.4 * aw[0] && aw[2] > 1.4 * aw[1], "{aw:?}");
    let e8 = seat.exposure.unwrap();
    assert_eq!((e8.a8_axis, e8.vdv_axis), (SeatAxis::Z, SeatAxis::Z));
    assert!(rel(e8.a8_m_s2, aw[2]) < SCALE_REL);
    assert!(rel(e8.vdv_m_s175, vd[2] * (8.0 * 3600.0 / RECORD_S).powf(0.25)) < SCALE_REL);
    for t_h in [0.5, 2.0, 32.0] {
        let e = seat_comfort([&x, &y, &z], DT_S, Some(t_h), method)
            .unwrap()
            .exposure
            .unwrap();
        assert!(rel(e.a8_m_s2, e8.a8_m_s2 * (t_h / 8.0).sqrt()) < SCALE_REL, "{t_h} h");
        assert!(
            rel(e.vdv_m_s175, e8.vdv_m_s175 * (t_h / 8.0).powf(0.25)) < SCALE_REL,
            "{t_h} h"
        );
        assert_eq!(e.exposure_h, t_h);
    }
    // The exposure time that puts A(8) just below and just above each threshold.
    for (threshold, below, above) in [
        (EU_ACTION_A8_M_S2, EuVerdict::BelowAction, EuVerdict::AboveAction),
        (EU_LIMIT_A8_M_S2, EuVerdict::AboveAction, EuVerdict::AboveLimit),
    ] {
        let t_h = 8.0 * (threshold / aw[2]).powi(2);
        for (factor, verdict) in [(1.0 - VERDICT_STEP, below), (1.0 + VERDICT_STEP, above)] {
            let e = seat_comfort([&x, &y, &z], DT_S, Some(t_h * factor), method)
                .unwrap()
                .exposure
                .unwrap();
            assert_eq!(e.a8_verdict, verdict, "A(8) {} vs {threshold}", e.a8_m_s2);
        }
    }
    // A strong fore-aft axis governs with its factor 1.4.
    let x_strong = sine(1.0, 1.0, n);
    let e = seat_comfort([&x_strong, &y, &z], DT_S, Some(8.0), method).unwrap();
    let ax = e.axes[0].a_w_m_s2;
    assert!(1.4 * ax > e.axes[2].a_w_m_s2);
    let ex = e.exposure.unwrap();
    assert_eq!(ex.a8_axis, SeatAxis::X);
    assert!(rel(ex.a8_m_s2, 1.4 * ax) < SCALE_REL);
}

/// The IIR and FFT seat evaluations of broadband noise at 10 kHz agree to the IIR's
/// discretisation error (2.3e-4 over the band, NRMS 2e-4 of the weighted series; the start
/// transient is the same for both); 1e-3 leaves room for the statistics' own sensitivity.
const METHODS_REL: f64 = 1e-3;

#[test]
fn fft_and_iir_agree_on_broadband_noise() {
    let dt = 1e-4;
    let n = 200_000;
    let mut rng = Rng::new(11);
    let axes = [rng.gaussian(n), rng.gaussian(n), rng.gaussian(n)];
    let axes = [axes[0].as_slice(), axes[1].as_slice(), axes[2].as_slice()];
    let fft = seat_comfort(axes, dt, Some(4.0), WeightingMethod::Fft).unwrap();
    let iir = seat_comfort(axes, dt, Some(4.0), WeightingMethod::Iir).unwrap();
    for i in 0..3 {
        let (f, r) = (&fft.axes[i], &iir.axes[i]);
        for (name, a, b) in [
            ("a_w", f.a_w_m_s2, r.a_w_m_s2),
            ("MTVV", f.mtvv_m_s2, r.mtvv_m_s2),
            ("VDV", f.vdv_m_s175, r.vdv_m_s175),
        ] {
            assert!(rel(b, a) < METHODS_REL, "axis {i} {name}: IIR {b} vs FFT {a}");
        }
    }
    let (ef, ei) = (fft.exposure.unwrap(), iir.exposure.unwrap());
    assert!(rel(ei.a8_m_s2, ef.a8_m_s2) < METHODS_REL);
    assert_eq!(ei.a8_axis, ef.a8_axis);
}

#[test]
fn bad_arguments_are_refused() {
    let n = 2_000;
    let a = sine(1.0, 5.0, n);
    let m = WeightingMethod::Iir;
    let low_dt = 1.0 / 150.0;
    assert_eq!(
        seat_comfort([&a, &a, &a], low_dt, None, m),
        Err(ComfortError::Weighting(WeightingError::SampleRate {
            weighting: Weighting::Wd,
            rate_hz: 1.0 / low_dt,
            min_hz: 200.0
        }))
    );
    for dt in [0.0, -1e-3, f64::NAN] {
        assert!(matches!(
            seat_comfort([&a, &a, &a], dt, None, m),
            Err(ComfortError::Weighting(WeightingError::Step { .. }))
        ));
    }
    for t_h in [-1.0, 0.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            seat_comfort([&a, &a, &a], DT_S, Some(t_h), m),
            Err(ComfortError::Exposure(ExposureError::Duration { .. }))
        ));
    }
    assert_eq!(
        seat_comfort([&a[..999], &a[..999], &a[..999]], DT_S, None, m),
        Err(ComfortError::TooShort {
            samples: 999,
            needed: 1000
        })
    );
    assert!(seat_comfort([&a[..1000], &a[..1000], &a[..1000]], DT_S, None, m).is_ok());
    assert_eq!(
        seat_comfort([&a, &a[..1500], &a], DT_S, None, m),
        Err(ComfortError::LengthMismatch { samples: [n, 1500, n] })
    );
    let mut bad = a.clone();
    bad[77] = f64::NAN;
    assert_eq!(
        seat_comfort([&a, &a, &bad], DT_S, None, m),
        Err(ComfortError::NotFinite { series: "z", index: 77 })
    );
    assert_eq!(
        axis_comfort(&bad, DT_S, Weighting::Wk, m),
        Err(ComfortError::NotFinite { series: "a", index: 77 })
    );
    assert!(axis_comfort(&a, low_dt, Weighting::Wk, WeightingMethod::Fft).is_err());
    // The messages name the value.
    let msg = seat_comfort([&a, &a, &a], low_dt, None, m).unwrap_err().to_string();
    assert!(msg.contains("150") && msg.contains("200"), "{msg}");
}

/// Tolerance of a windowed evaluation against the same statistics taken by hand on the whole
/// record's weighted series: the same arithmetic on the same samples, so only rounding.
const SAME_REL: f64 = 1e-12;

/// A record from rest evaluated over a window: the weighting runs over the whole record (the
/// window's weighted samples are the whole record's), the statistics are the window's, and the
/// running r.m.s. at the window's first samples reaches back before the window.
#[test]
fn a_window_of_a_record_from_rest_has_the_window_statistics() {
    let n = (RECORD_S / DT_S).round() as usize;
    let start = (SETTLED_S / DT_S).round() as usize;
    let z = sine(1.0, 6.3, n);
    let zero = vec![0.0; n];
    let whole = Weighting::Wk.apply_fft(&z, DT_S);
    let seat =
        ridecheck_signal::seat_comfort_from_rest([&zero, &zero, &z], DT_S, start, None, WeightingMethod::Fft).unwrap();
    let a = &seat.axes[2];
    assert_eq!(a.weighted_m_s2.len(), n - start);
    assert!(rel(a.weighted_m_s2[0], whole[start]) < SAME_REL);
    assert!(rel(a.a_w_m_s2, weighted_rms(&whole[start..])) < SAME_REL);
    assert!(rel(a.vdv_m_s175, vdv(&whole[start..], DT_S)) < SAME_REL);
    assert!(rel(seat.duration_s, (n - start) as f64 * DT_S) < SAME_REL);
    // One running r.m.s. per sample of the window; the first looks back tau into the record.
    assert_eq!(a.running_rms_m_s2.len(), n - start);
    let m = (1.0 / DT_S).round() as usize;
    let back = running_rms(&whole[start + 1 - m..start + 1], DT_S, 1.0);
    assert!(rel(a.running_rms_m_s2[0], back[0]) < SAME_REL);
    // Steady state: a_w = A |W| / sqrt 2.
    assert!(rel(a.a_w_m_s2, Weighting::Wk.magnitude(6.3) / SQRT_2) < TRANSIENT_REL);
}

/// A burst shorter than the running r.m.s.'s tau (a bump) from rest: the MTVV is the running
/// r.m.s. over the burst with rest before it, sqrt(sum a_w^2 dt / tau) at its largest, where
/// [`seat_comfort`] refuses the record as shorter than one window.
#[test]
fn a_record_shorter_than_tau_from_rest_has_an_mtvv() {
    let n = (0.8 / DT_S).round() as usize;
    let z = sine(2.0, 8.0, n);
    let zero = vec![0.0; n];
    assert!(matches!(
        seat_comfort([&zero, &zero, &z], DT_S, None, WeightingMethod::Fft),
        Err(ComfortError::TooShort { .. })
    ));
    let seat =
        ridecheck_signal::seat_comfort_from_rest([&zero, &zero, &z], DT_S, 0, None, WeightingMethod::Fft).unwrap();
    let a = &seat.axes[2];
    let w = Weighting::Wk.apply_fft(&z, DT_S);
    // Rest before: the window ending at the last sample holds the whole record.
    let want = (w.iter().map(|v| v * v).sum::<f64>() / (1.0 / DT_S).round()).sqrt();
    assert!(rel(a.mtvv_m_s2, want) < SAME_REL * 1e3, "{} vs {want}", a.mtvv_m_s2);
    assert!(a.mtvv_m_s2 < a.a_w_m_s2, "a record shorter than tau: MTVV below a_w");
    assert!(matches!(
        ridecheck_signal::seat_comfort_from_rest([&zero, &zero, &z], DT_S, n - 1, None, WeightingMethod::Fft),
        Err(ComfortError::TooShort { .. })
    ));
}
