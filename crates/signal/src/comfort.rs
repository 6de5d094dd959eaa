//! What a seat evaluation of ISO 2631-1:1997 needs, in one call: the three translational
//! accelerations of the seat surface, x (fore-aft), y (lateral) and z (vertical), each weighted
//! (Wd on x and y, Wk on z: ISO 2631-1:1997 Table 1 / clauses 7 and 8, seated, health and comfort)
//! and reduced to its metrics ([`AxisComfort`]), combined into vibration total values
//! (ISO 2631-1:1997 6.5, with [`COMFORT_SEAT_FACTORS`] and [`HEALTH_FACTORS`]), a comfort reaction
//! (Annex C) and, given a daily exposure time, the daily exposures of Directive 2002/44/EC
//! ([`DailyExposure`]).
//!
//! The metrics are those of the functions of this crate ([`weighted_rms`](crate::weighted_rms),
//! [`running_rms`] with τ = [`RUNNING_RMS_TAU_S`], [`vdv`](crate::vdv),
//! [`crest_factor`](crate::crest_factor), the ratios of [`method_ratios`](crate::method_ratios),
//! [`vibration_total_value`], [`comfort_reaction`], [`a8`], [`vdv_daily`], [`eu_verdict`],
//! [`eu_verdict_vdv`], [`directive_axis_basis`]); see them for the equations and their sources.
//! The statistics are taken over the whole record: the start-up transient of the weighting
//! (a few seconds, see [`Weighting::apply_fft`]) is part of it, as it is for a measuring
//! instrument switched on with the record.

use crate::exposure::{Moments, ratios_of, window_len};
use crate::iir::{WeightingError, check_rate};
use crate::{
    COMFORT_SEAT_FACTORS, CREST_FACTOR_LIMIT, EuVerdict, ExposureError, HEALTH_FACTORS, MethodRatios,
    RUNNING_RMS_TAU_S, Weighting, WeightingFilter, a8, comfort_reaction, directive_axis_basis, eu_verdict,
    eu_verdict_vdv, running_rms, vdv_daily, vibration_total_value,
};
use std::fmt;

/// How a weighting is applied to a sampled acceleration.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WeightingMethod {
    /// Exactly, in the frequency domain ([`Weighting::apply_fft`]).
    Fft,
    /// By the recursive cascade of second-order sections ([`WeightingFilter`]); its error
    /// against the exact weighting is tabulated there (2.3e-4 over 0.5-80 Hz at 10 kHz).
    Iir,
}

/// A translational axis of the seat surface (ISO 2631-1:1997 Figure 1, basicentric axes), in the
/// machine body's axes (x fore-aft, y lateral, z vertical).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SeatAxis {
    /// x, fore-and-aft.
    X,
    /// y, lateral.
    Y,
    /// z, vertical.
    Z,
}

impl SeatAxis {
    /// The three axes in the order of [`seat_comfort`]'s arguments.
    pub const ALL: [SeatAxis; 3] = [SeatAxis::X, SeatAxis::Y, SeatAxis::Z];

    /// 0, 1, 2 for x, y, z: the row of the axis in a seat's acceleration (`[f64; 3]`).
    pub fn index(self) -> usize {
        self as usize
    }

    /// "x", "y" or "z".
    pub fn name(self) -> &'static str {
        match self {
            SeatAxis::X => "x",
            SeatAxis::Y => "y",
            SeatAxis::Z => "z",
        }
    }

    /// The weighting of ISO 2631-1:1997 for a seated person on this axis, health and comfort:
    /// Wd on x and y, Wk on z.
    pub fn weighting(self) -> Weighting {
        match self {
            SeatAxis::X | SeatAxis::Y => Weighting::Wd,
            SeatAxis::Z => Weighting::Wk,
        }
    }
}

/// Why no seat evaluation can be made from the arguments given; each names the offending value.
#[derive(Debug, Clone, PartialEq)]
pub enum ComfortError {
    /// The sampling step is not finite and positive, or its rate does not exceed the weighting's
    /// [`Weighting::min_sample_rate_hz`].
    Weighting(WeightingError),
    /// The daily exposure time is not finite and positive.
    Exposure(ExposureError),
    /// A record is shorter than one window of the running r.m.s. ([`RUNNING_RMS_TAU_S`]).
    TooShort {
        /// The number of samples.
        samples: usize,
        /// The samples of one window, round(τ / dt).
        needed: usize,
    },
    /// The three axes differ in length.
    LengthMismatch {
        /// Samples of x, y, z.
        samples: [usize; 3],
    },
    /// A sample is NaN or infinite.
    NotFinite {
        /// Which series: "x", "y", "z", or "a" for a single axis ([`axis_comfort`]).
        series: &'static str,
        /// The index of the first such sample.
        index: usize,
    },
}

impl fmt::Display for ComfortError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Weighting(e) => e.fmt(f),
            Self::Exposure(e) => e.fmt(f),
            Self::TooShort { samples, needed } => write!(
                f,
                "{samples} samples: fewer than the {needed} the evaluation needs (one window of the running r.m.s. for a whole record, two for a window of a record from rest)"
            ),
            Self::LengthMismatch { samples: [x, y, z] } => {
                write!(f, "x, y, z have {x}, {y}, {z} samples: the axes need equal lengths")
            }
            Self::NotFinite { series, index } => write!(f, "{series}[{index}] is not finite"),
        }
    }
}

impl std::error::Error for ComfortError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Weighting(e) => Some(e),
            Self::Exposure(e) => Some(e),
            _ => None,
        }
    }
}

impl From<WeightingError> for ComfortError {
    fn from(e: WeightingError) -> Self {
        Self::Weighting(e)
    }
}

impl From<ExposureError> for ComfortError {
    fn from(e: ExposureError) -> Self {
        Self::Exposure(e)
    }
}

/// The evaluation of one axis: its weighted acceleration and the metrics of ISO 2631-1:1997.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisComfort {
    /// The weighting applied.
    pub weighting: Weighting,
    /// The weighted acceleration a_w(t), m/s², one value per input sample.
    pub weighted_m_s2: Vec<f64>,
    /// The running r.m.s. of a_w with τ = [`RUNNING_RMS_TAU_S`] (6.3.1 eq. (2)), m/s², one
    /// value per full window ([`running_rms`]).
    pub running_rms_m_s2: Vec<f64>,
    /// The weighted r.m.s. acceleration a_w (6.1 eq. (1)), m/s².
    pub a_w_m_s2: f64,
    /// The maximum transient vibration value MTVV (6.3.1 eq. (4)), m/s².
    pub mtvv_m_s2: f64,
    /// The vibration dose value VDV over the record (6.3.2 eq. (5)), m/s^1.75.
    pub vdv_m_s175: f64,
    /// The crest factor, peak |a_w| / a_w (6.2.1).
    pub crest_factor: f64,
    /// MTVV / a_w and VDV / (a_w T^(1/4)) against their limits (6.3.3).
    pub ratios: MethodRatios,
    /// Whether the basic (r.m.s.) method suffices: crest factor at most [`CREST_FACTOR_LIMIT`]
    /// (6.2.2) and neither ratio above its limit (6.3.3); otherwise ISO 2631-1 calls for MTVV or
    /// VDV to be reported as well.
    pub basic_method_suffices: bool,
}

/// The daily exposure of Directive 2002/44/EC Annex B from the seat's three axes, the measured
/// record taken as typical of an exposure of `exposure_h` hours.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DailyExposure {
    /// The daily exposure time, h.
    pub exposure_h: f64,
    /// A(8) = max(1.4 a_wx, 1.4 a_wy, a_wz) (T / 8 h)^(1/2) ([`directive_axis_basis`], [`a8`]),
    /// m/s².
    pub a8_m_s2: f64,
    /// The axis whose weighted value (with k = 1.4 on x and y) gives A(8).
    pub a8_axis: SeatAxis,
    /// A(8) against the action and limit values ([`eu_verdict`]).
    pub a8_verdict: EuVerdict,
    /// The daily VDV: max(1.4 VDV_x, 1.4 VDV_y, VDV_z) extrapolated from the record's duration to
    /// the exposure time by the fourth-power rule ([`vdv_daily`]), m/s^1.75.
    pub vdv_m_s175: f64,
    /// The axis whose VDV (with k = 1.4 on x and y) gives the daily VDV.
    pub vdv_axis: SeatAxis,
    /// The daily VDV against the action and limit values ([`eu_verdict_vdv`]).
    pub vdv_verdict: EuVerdict,
}

/// The evaluation of a seat: the three axes, their vibration total values and the comfort
/// reaction, and the daily exposure if an exposure time was given.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatComfort {
    /// The axes x, y, z (in the order of [`SeatAxis::ALL`]).
    pub axes: [AxisComfort; 3],
    /// The duration of the record, n dt, s.
    pub duration_s: f64,
    /// The vibration total value with the comfort factors k = 1, 1, 1 ([`COMFORT_SEAT_FACTORS`],
    /// 6.5 eq. (10)), m/s².
    pub vtv_comfort_m_s2: f64,
    /// The vibration total value with the health factors k = 1.4, 1.4, 1 ([`HEALTH_FACTORS`]),
    /// m/s².
    pub vtv_health_m_s2: f64,
    /// The comfort reaction of Annex C.2.3 to [`SeatComfort::vtv_comfort_m_s2`]
    /// ([`comfort_reaction`]; two bands joined by " / " where they overlap).
    pub comfort_reaction: &'static str,
    /// The daily exposure, if an exposure time was given.
    pub exposure: Option<DailyExposure>,
}

fn first_non_finite(series: &'static str, a: &[f64]) -> Result<(), ComfortError> {
    match a.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(ComfortError::NotFinite { series, index }),
        None => Ok(()),
    }
}

/// The evaluation of one axis with a given weighting; the checks of [`seat_comfort`] on one
/// series (named "a" in [`ComfortError::NotFinite`]).
///
/// # Errors
/// [`ComfortError::Weighting`] for a step not finite and positive or a rate not above
/// [`Weighting::min_sample_rate_hz`], [`ComfortError::TooShort`] for fewer samples than one
/// running r.m.s. window, [`ComfortError::NotFinite`] for a NaN or infinite sample.
pub fn axis_comfort(
    a_m_s2: &[f64],
    dt_s: f64,
    weighting: Weighting,
    method: WeightingMethod,
) -> Result<AxisComfort, ComfortError> {
    check_rate(weighting, dt_s)?;
    check_length(a_m_s2.len(), dt_s)?;
    first_non_finite("a", a_m_s2)?;
    Ok(evaluate(a_m_s2, dt_s, weighting, method, 0, Before::Unknown))
}

fn check_length(samples: usize, dt_s: f64) -> Result<(), ComfortError> {
    let needed = window_len(dt_s, RUNNING_RMS_TAU_S);
    if samples < needed {
        Err(ComfortError::TooShort { samples, needed })
    } else {
        Ok(())
    }
}

/// What came before a record, for the running r.m.s. of its first second.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Before {
    /// Nothing known: only full windows of the record ([`running_rms`]).
    Unknown,
    /// Rest (a_w = 0): the windows that reach back before the record hold zeros there, as ISO
    /// 2631-1:1997 eq. (2) integrates a record that starts from rest.
    Rest,
}

/// One axis, arguments checked: the weighting over the whole record, the metrics over
/// `a_m_s2[start..]` (whose running r.m.s. looks back into the record before `start`).
fn evaluate(
    a_m_s2: &[f64],
    dt_s: f64,
    weighting: Weighting,
    method: WeightingMethod,
    start: usize,
    before: Before,
) -> AxisComfort {
    let whole = match method {
        WeightingMethod::Fft => weighting.apply_fft(a_m_s2, dt_s),
        WeightingMethod::Iir => WeightingFilter::new(weighting, dt_s)
            .expect("the rate was checked")
            .filter(a_m_s2),
    };
    let running_rms_m_s2 = match before {
        Before::Unknown => running_rms(&whole[start..], dt_s, RUNNING_RMS_TAU_S),
        Before::Rest => {
            // m - 1 samples of rest before the record; the window ending at sample k of the record
            // is value k of the padded series' running r.m.s.
            let m = window_len(dt_s, RUNNING_RMS_TAU_S);
            let mut padded = vec![0.0; m - 1];
            padded.extend_from_slice(&whole);
            let mut r = running_rms(&padded, dt_s, RUNNING_RMS_TAU_S);
            r.drain(..start);
            r
        }
    };
    let weighted_m_s2 = whole[start..].to_vec();
    // a_w, VDV and the crest factor from one pass (the arithmetic of `weighted_rms`, `vdv` and
    // `crest_factor`).
    let moments = Moments::of(&weighted_m_s2);
    let a_w_m_s2 = moments.rms();
    let mtvv_m_s2 = running_rms_m_s2.iter().copied().fold(f64::NAN, f64::max);
    let vdv_m_s175 = moments.vdv(dt_s);
    let crest_factor = moments.crest_factor();
    let ratios = ratios_of(a_w_m_s2, mtvv_m_s2, vdv_m_s175, weighted_m_s2.len() as f64 * dt_s);
    // A NaN crest factor (an all-zero record) does not call for another method.
    let crest_ok = crest_factor.is_nan() || crest_factor <= CREST_FACTOR_LIMIT;
    let basic_method_suffices = crest_ok && !ratios.needs_additional_method;
    AxisComfort {
        weighting,
        weighted_m_s2,
        running_rms_m_s2,
        a_w_m_s2,
        mtvv_m_s2,
        vdv_m_s175,
        crest_factor,
        ratios,
        basic_method_suffices,
    }
}

/// The axis of the largest of k_x v_x, k_y v_y, k_z v_z with the [`HEALTH_FACTORS`] (the first
/// one on a tie), and that value ([`directive_axis_basis`]).
fn governing_axis(v: [f64; 3]) -> (SeatAxis, f64) {
    let basis = directive_axis_basis(v[0], v[1], v[2]);
    let h = HEALTH_FACTORS;
    let scaled = [h.kx * v[0], h.ky * v[1], h.kz * v[2]];
    let i = scaled.iter().position(|&s| s == basis).unwrap_or(2);
    (SeatAxis::ALL[i], basis)
}

/// Evaluates a seat from its three translational accelerations `axes` = [x, y, z] (m/s², equal
/// lengths, step `dt_s` s), each weighted by [`SeatAxis::weighting`] with `method`; with an
/// exposure time `exposure_h` (hours) the daily exposure too.
///
/// # Errors
/// - [`ComfortError::Weighting`]: `dt_s` not finite and positive, or 1 / `dt_s` not above the
///   weightings' [`Weighting::min_sample_rate_hz`] (200 Hz);
/// - [`ComfortError::Exposure`]: `exposure_h` given but zero, negative or not finite;
/// - [`ComfortError::LengthMismatch`]: the axes differ in length;
/// - [`ComfortError::TooShort`]: fewer samples than one window of the 1 s running r.m.s.;
/// - [`ComfortError::NotFinite`]: a NaN or infinite sample.
pub fn seat_comfort(
    axes: [&[f64]; 3],
    dt_s: f64,
    exposure_h: Option<f64>,
    method: WeightingMethod,
) -> Result<SeatComfort, ComfortError> {
    seat(axes, dt_s, 0, Before::Unknown, exposure_h, method)
}

/// Evaluates a seat as [`seat_comfort`] does, for a record that starts from rest, over the window
/// `axes[..][start..]`: the weighting runs over the whole record (so the window opens on the
/// weighted signal's steady state, not on the weighting's start), and the running r.m.s. at the
/// window's first samples reaches back into the record before `start`, and before the record into
/// rest (a_w = 0). So a record shorter than the running r.m.s.'s τ (a bump) has an MTVV too. Every
/// statistic (a_w, VDV, MTVV, the ratios, the daily exposure) is that of the window.
///
/// # Errors
/// Those of [`seat_comfort`], but [`ComfortError::TooShort`] for a window of fewer than two samples.
pub fn seat_comfort_from_rest(
    axes: [&[f64]; 3],
    dt_s: f64,
    start: usize,
    exposure_h: Option<f64>,
    method: WeightingMethod,
) -> Result<SeatComfort, ComfortError> {
    seat(axes, dt_s, start, Before::Rest, exposure_h, method)
}

fn seat(
    axes: [&[f64]; 3],
    dt_s: f64,
    start: usize,
    before: Before,
    exposure_h: Option<f64>,
    method: WeightingMethod,
) -> Result<SeatComfort, ComfortError> {
    for axis in SeatAxis::ALL {
        check_rate(axis.weighting(), dt_s)?;
    }
    if let Some(t_h) = exposure_h {
        // The check of `a8`, before the work.
        a8(1.0, t_h)?;
    }
    let samples = axes.map(<[f64]>::len);
    if samples.iter().any(|&n| n != samples[0]) {
        return Err(ComfortError::LengthMismatch { samples });
    }
    match before {
        Before::Unknown => check_length(samples[0], dt_s)?,
        Before::Rest => {
            let window = samples[0].saturating_sub(start);
            if window < 2 {
                return Err(ComfortError::TooShort {
                    samples: window,
                    needed: 2,
                });
            }
        }
    }
    for (axis, a) in SeatAxis::ALL.iter().zip(axes) {
        first_non_finite(axis.name(), a)?;
    }
    let duration_s = (samples[0] - start) as f64 * dt_s;
    let axes = [0, 1, 2].map(|i| evaluate(axes[i], dt_s, SeatAxis::ALL[i].weighting(), method, start, before));
    let aw = axes.each_ref().map(|a| a.a_w_m_s2);
    let c = COMFORT_SEAT_FACTORS;
    let vtv_comfort_m_s2 = vibration_total_value(aw[0], aw[1], aw[2], c.kx, c.ky, c.kz);
    let h = HEALTH_FACTORS;
    let vtv_health_m_s2 = vibration_total_value(aw[0], aw[1], aw[2], h.kx, h.ky, h.kz);
    let exposure = match exposure_h {
        None => None,
        Some(t_h) => {
            let (a8_axis, basis) = governing_axis(aw);
            let a8_m_s2 = a8(basis, t_h)?;
            let (vdv_axis, vdv_basis) = governing_axis(axes.each_ref().map(|a| a.vdv_m_s175));
            let vdv_m_s175 = vdv_daily(vdv_basis, duration_s, t_h * 3600.0)?;
            Some(DailyExposure {
                exposure_h: t_h,
                a8_m_s2,
                a8_axis,
                a8_verdict: eu_verdict(a8_m_s2),
                vdv_m_s175,
                vdv_axis,
                vdv_verdict: eu_verdict_vdv(vdv_m_s175),
            })
        }
    };
    Ok(SeatComfort {
        axes,
        duration_s,
        vtv_comfort_m_s2,
        vtv_health_m_s2,
        comfort_reaction: comfort_reaction(vtv_comfort_m_s2),
        exposure,
    })
}
