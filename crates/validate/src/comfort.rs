//! Ride comfort at the operator's seat (ISO 2631-1): every case with a road is judged by the
//! frequency-weighted accelerations of the seat point of each model (the analytic model's
//! linearised kinematics, the twin's exact kinematics, the unilateral twin's), with the metrics of
//! ISO 2631-1 (a_w, the vibration total value, MTVV, VDV, crest factor, the method ratios, the
//! comfort reaction of Annex C) and, for an exposure time given in the scenario, the daily
//! exposure against Directive 2002/44/EC ([`ridecheck_signal::seat_comfort_from_rest`]: every run
//! starts at rest, so the 1 s running r.m.s. of the first second, and of a bump shorter than that,
//! looks back into rest).
//!
//! # Window
//! The statistics are taken over [t0, T]: t0 is `[comfort] window_start_s` when the scenario gives
//! it, else a default per road kind ([`window`], [`WindowRule`]), printed under the comfort table
//! and in the JSON:
//! - a bump, or a measured profile (`kind = "profile"`): the whole run from rest, t0 = 0: a
//!   transient's dose is the whole event, and a profile is judged as the road it is (a bump given
//!   as a CSV profile is judged as the bump);
//! - a random road (ISO 8608, or a profile written with `random_road = true`): the window of the
//!   frequency domain ([`crate::spectral::window_start_s`]: after the road's lead, its fade-in and
//!   the settling of the slowest mode), so that a_w describes the stationary ride;
//! - a sinusoidal road (periodic): the steady state, whole periods of the road up to the end of the
//!   run after the rear axle has met the road and [`PERIODIC_SETTLE_TIME_CONSTANTS`] time constants
//!   of the slowest mode have passed.
//!
//! The weighting is applied to the whole run in every case, so that the window opens on the
//! weighted signal rather than on a filter's start.
//!
//! The weighting is applied exactly, in the frequency domain ([`WeightingMethod::Fft`]): the
//! traces are sampled at a few hundred hertz, where a recursive filter's discretisation would
//! distort the upper band edge.

use ridecheck_assumptions::{Assumption, AssumptionKind, ContactPoint, Thresholds};
use ridecheck_machine::{Terrain, TerrainSpec, Trace};
use ridecheck_model::Modes;
use ridecheck_record::Model;
use ridecheck_signal::{SeatComfort, Weighting, WeightingMethod, seat_comfort_from_rest};

use crate::scenario::Case;

/// Whether a case on `terrain` is judged for comfort: every terrain with a road input (a flat
/// road gives the seat no acceleration beyond a free vibration's, which is no ride).
pub fn applies(terrain: &Terrain) -> bool {
    !matches!(terrain, Terrain::Flat)
}

/// The lowest sampling rate of the traces the comfort evaluation accepts, Hz: that of the widest
/// weighting used at the seat (Wk vertical, Wd horizontal).
pub fn min_sample_rate_hz() -> f64 {
    Weighting::Wk
        .min_sample_rate_hz()
        .max(Weighting::Wd.min_sample_rate_hz())
}

/// One model's comfort at the seat.
#[derive(Debug, Clone)]
pub struct ModelComfort {
    /// The model.
    pub model: Model,
    /// Its ISO 2631-1 evaluation over the window.
    pub seat: SeatComfort,
}

/// The comfort of a case: every model that ran, over one window.
#[derive(Debug, Clone)]
pub struct ComfortAnalysis {
    /// Start of the window, s.
    pub window_start_s: f64,
    /// How the window was chosen.
    pub rule: WindowRule,
    /// End of the window, s.
    pub window_end_s: f64,
    /// Times of the samples of the weighted series (the window's), s.
    pub t_s: Vec<f64>,
    /// The operator's daily exposure, h, when the scenario gives one.
    pub exposure_h: Option<f64>,
    /// Analytic first, then the twin and the unilateral twin when they ran.
    pub models: Vec<ModelComfort>,
}

impl ComfortAnalysis {
    /// The evaluation of `model`, if it ran.
    pub fn of(&self, model: Model) -> Option<&SeatComfort> {
        self.models.iter().find(|m| m.model == model).map(|m| &m.seat)
    }
}

/// Why a case's comfort could not be evaluated: the scenario key to blame and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct ComfortFailure {
    /// The scenario key.
    pub key: &'static str,
    /// The reason.
    pub reason: String,
}

/// Time constants 1 / (zeta p) of the slowest decaying mode waited, on a sinusoidal road, after
/// the last wheel has met the road before the steady-state window opens: e^-3 = 5 % of the start
/// transient is left (the start of a sine road from zero height with its full slope excites every
/// mode; [`crate::spectral::SETTLE_TIME_CONSTANTS`] waits 2 after a random road's smooth fade-in,
/// whose start excites little).
pub const PERIODIC_SETTLE_TIME_CONSTANTS: f64 = 3.0;

/// How the window of a case's comfort was chosen (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WindowRule {
    /// `[comfort] window_start_s` of the scenario.
    Given,
    /// A bump or a measured profile: the whole run from rest.
    WholeRun,
    /// A random road: after its lead, fade-in and settling (the frequency domain's window).
    RandomRoad,
    /// A sinusoidal road: `periods` whole periods of `period_s` after the start transient, whose
    /// share e^(-zeta p (t0 - t_in)) is `transient_left` at t0.
    SteadyState {
        /// The road's period at the machine's speed, s.
        period_s: f64,
        /// Whole periods in the window.
        periods: usize,
        /// What is left of the start transient of the slowest mode at t0, e^(-zeta p (t0 - t_in)).
        transient_left: f64,
    },
}

impl WindowRule {
    /// The rule in words, for the note under the comfort table.
    pub fn describe(&self) -> String {
        match *self {
            WindowRule::Given => "`[comfort] window_start_s`".to_string(),
            WindowRule::WholeRun => {
                "the whole run from rest, the default on a bump or a measured profile; `[comfort] window_start_s`"
                    .to_string()
            }
            WindowRule::RandomRoad => format!(
                "the default on a random road: after the level lead and the fade-in under the rear axle and {} time constants of the slowest mode; `[comfort] window_start_s`",
                crate::spectral::SETTLE_TIME_CONSTANTS
            ),
            WindowRule::SteadyState {
                period_s,
                periods,
                transient_left,
            } => format!(
                "the steady state, the default on a sinusoidal road: {periods} whole period{} of {period_s:.4} s after the last wheel met the road and {PERIODIC_SETTLE_TIME_CONSTANTS} time constants of the slowest mode ({:.1} % of its start transient left; `[comfort] window_start_s`)",
                if periods == 1 { "" } else { "s" },
                100.0 * transient_left
            ),
        }
    }

    /// A short name for the JSON: `given`, `whole_run`, `random_road` or `steady_state`.
    pub fn name(&self) -> &'static str {
        match self {
            WindowRule::Given => "given",
            WindowRule::WholeRun => "whole_run",
            WindowRule::RandomRoad => "random_road",
            WindowRule::SteadyState { .. } => "steady_state",
        }
    }
}

/// The start of a case's comfort window, s, and its rule: `given` (`[comfort] window_start_s`)
/// when the scenario gives one, else the default of the road kind (see the module docs) for a run
/// of `duration_s`. `None` on a sinusoidal road whose run ends before one whole period of steady
/// state (the caller refuses it, naming `duration_s`).
pub fn window(
    machine: &ridecheck_machine::Machine,
    spec: &TerrainSpec,
    modes: &Modes,
    given: Option<f64>,
    duration_s: f64,
) -> Option<(f64, WindowRule)> {
    if let Some(t0) = given {
        return Some((t0, WindowRule::Given));
    }
    match *spec {
        TerrainSpec::Random(_) | TerrainSpec::Measured { random: true, .. } => Some((
            crate::spectral::window_start_s(machine, spec, modes),
            WindowRule::RandomRoad,
        )),
        TerrainSpec::Sinusoid {
            omega_rad_s,
            axle,
            reach_time_s,
            crest_angle_rad,
            ..
        } => {
            let v = machine.speed_m_s;
            // The last wheel meets the road's start: the rear axle a wheelbase after the front
            // one, the later track (y tan(crest angle) / v) on a crest angle.
            let behind_s = match axle {
                ridecheck_machine::Axle::Front => machine.wheelbase_m() / v,
                ridecheck_machine::Axle::Rear => 0.0,
            };
            let t_in = reach_time_s + behind_s + machine.half_track_m * crest_angle_rad.tan().abs() / v;
            let sigma = slowest_decay_rate(modes);
            let settled = t_in + PERIODIC_SETTLE_TIME_CONSTANTS / sigma;
            let period_s = std::f64::consts::TAU / omega_rad_s;
            // Whole periods ending at the end of the run (the rounding of a period count that is
            // whole up to round-off counts it whole).
            const PERIOD_COUNT_ROUNDING: f64 = 1e-9;
            let periods = ((duration_s - settled) / period_s + PERIOD_COUNT_ROUNDING).floor();
            if periods.is_nan() || periods < 1.0 {
                return None;
            }
            let t0 = duration_s - periods * period_s;
            Some((
                t0,
                WindowRule::SteadyState {
                    period_s,
                    periods: periods as usize,
                    transient_left: (-sigma * (t0 - t_in)).exp(),
                },
            ))
        }
        TerrainSpec::Flat | TerrainSpec::Bump { .. } | TerrainSpec::Measured { random: false, .. } => {
            Some((0.0, WindowRule::WholeRun))
        }
    }
}

/// The decay rate zeta p of the slowest decaying mode, 1/s.
fn slowest_decay_rate(modes: &Modes) -> f64 {
    modes
        .damped
        .iter()
        .map(|m| m.zeta * m.omega_n_rad_s)
        .fold(f64::INFINITY, f64::min)
}

/// The comfort of a case from the traces of its models (all on one output grid).
pub fn analyse(
    (window_start_s, rule): (f64, WindowRule),
    exposure_h: Option<f64>,
    runs: &[(Model, &Trace)],
) -> Result<ComfortAnalysis, ComfortFailure> {
    let (_, first) = runs.first().expect("a case has an analytic run");
    let t = &first.t_s;
    let dt_s = t[1] - t[0];
    let i0 = t.partition_point(|&x| x < window_start_s - 0.5 * dt_s);
    if t.len() - i0 < 2 {
        return Err(ComfortFailure {
            key: if rule == WindowRule::Given {
                "comfort.window_start_s"
            } else {
                "duration_s"
            },
            reason: format!(
                "the comfort window opens at {} s ({}), at or after the end of the run ({} s)",
                crate::format::num(window_start_s),
                rule.describe(),
                crate::format::num(t[t.len() - 1])
            ),
        });
    }
    let mut models = Vec::with_capacity(runs.len());
    for &(model, trace) in runs {
        let axis = |k: usize| trace.seat_accel_m_s2.iter().map(|a| a[k]).collect::<Vec<f64>>();
        let (x, y, z) = (axis(0), axis(1), axis(2));
        let seat = seat_comfort_from_rest([&x, &y, &z], dt_s, i0, exposure_h, WeightingMethod::Fft).map_err(|e| {
            ComfortFailure {
                key: "output_dt_s",
                reason: e.to_string(),
            }
        })?;
        models.push(ModelComfort { model, seat });
    }
    Ok(ComfortAnalysis {
        window_start_s: t[i0],
        rule,
        window_end_s: t[t.len() - 1],
        t_s: t[i0..].to_vec(),
        exposure_h,
        models,
    })
}

/// The axis whose VDV governs the Directive's daily value, and that value k VDV, m/s^1.75: the
/// largest of the axes' VDVs each times its health factor (ISO 2631-1: k = 1.4 on x and y, 1 on z).
pub fn governing_vdv(s: &SeatComfort) -> (usize, f64) {
    let k = ridecheck_signal::HEALTH_FACTORS;
    [k.kx, k.ky, k.kz]
        .iter()
        .zip(&s.axes)
        .map(|(k, a)| k * a.vdv_m_s175)
        .enumerate()
        .fold(
            (2, f64::NEG_INFINITY),
            |best, (i, v)| if v > best.1 { (i, v) } else { best },
        )
}

/// The largest MTVV of the three axes, m/s^2.
pub fn largest_mtvv(s: &SeatComfort) -> f64 {
    s.axes.iter().map(|a| a.mtvv_m_s2).fold(0.0, f64::max)
}

/// The `comfort_prediction` verdict of a case that ran the unilateral twin: the linear model's
/// vibration total value at the seat against the unilateral twin's, relative to the twin's. A
/// point of a road sweep is named by its class and speed.
pub fn prediction(
    analysis: &ComfortAnalysis,
    thresholds: &Thresholds,
    scenario: &str,
    case: &Case,
    point: Option<&ContactPoint>,
) -> Option<Assumption> {
    let linear = analysis.of(Model::Analytic)?.vtv_comfort_m_s2;
    let unilateral = analysis.of(Model::Unilateral)?.vtv_comfort_m_s2;
    let kind = AssumptionKind::ComfortPrediction;
    let value = (linear - unilateral).abs() / unilateral.max(f64::MIN_POSITIVE);
    let threshold = thresholds.limit(kind);
    let label = match &case.case {
        Some(c) => format!("{scenario} {c}"),
        None => scenario.to_string(),
    };
    let at = point.map_or(String::new(), |p| {
        format!("class {} at {:.1} km/h: ", p.class, p.speed_km_h)
    });
    Some(Assumption::judge(
        label,
        kind,
        value,
        threshold,
        format!(
            "{at}vibration total value at the seat {linear:.4} m/s^2 linear ({}), {unilateral:.4} m/s^2 unilateral ({})",
            reaction(linear),
            reaction(unilateral)
        ),
    ))
}

/// The comfort reaction of ISO 2631-1 Annex C for a vibration total value, m/s^2.
pub fn reaction(vtv_m_s2: f64) -> &'static str {
    ridecheck_signal::comfort_reaction(vtv_m_s2)
}

/// The analytic model's expected a_w per seat axis (x, y, z; zero for an axis the analysis leaves
/// out, whose motion is zero) on a random road: the exact output PSDs weighted by ISO 2631-1 and
/// integrated over the band ([`crate::spectral::ChannelPsd::weighted_psd_rms`]).
pub fn expected_a_w(s: &crate::spectral::SpectralAnalysis) -> Option<[f64; 3]> {
    let mut out = [0.0; 3];
    let mut any = false;
    for p in &s.psd {
        if let (crate::spectral::Channel::Seat(axis), Some(v)) = (p.channel, p.weighted_psd_rms) {
            out[axis.index()] = v;
            any = true;
        }
    }
    any.then_some(out)
}

/// The analytic model's exact steady-state a_w per seat axis (x, y, z) on a sinusoidal road,
/// m/s^2: the seat's acceleration amplitude from the frequency response H(i w) (eq. 6 in the
/// frequency domain, [`ridecheck_model::frequency::steady_state`]) with each wheel's phase on the road,
/// through the seat's linearised kinematics, times the weighting's gain at f = w / 2 pi, over
/// sqrt 2 (the r.m.s. of a sine). `None` off a sinusoidal road, for a machine with an axle
/// suspension (its 7-DOF response has no such closed form here) and where H is singular.
pub fn steady_state_a_w(machine: &ridecheck_machine::Machine, terrain: &Terrain) -> Option<[f64; 3]> {
    use nalgebra::Complex;
    let Terrain::Sinusoid {
        amplitude_m,
        wavelength_m,
        start_x_m,
        crest_angle_rad,
    } = *terrain
    else {
        return None;
    };
    if machine.suspension.is_some() || machine.speed_m_s <= 0.0 {
        return None;
    }
    let kappa = std::f64::consts::TAU / wavelength_m;
    let omega = kappa * machine.speed_m_s;
    let matrices = ridecheck_model::Matrices::new(machine, ridecheck_model::Variant::Derived);
    ridecheck_model::frequency::try_frequency_response(&matrices, omega)?;
    // Wheel w meets h = A sin(kappa s), s = x_w + v t - start_x - y_w tan(crest angle): in the
    // steady state h = Re(-i A e^(i kappa (x_w - start_x - y_w tan)) e^(i w t)).
    let road = ridecheck_machine::Wheel::ALL.map(|w| {
        let phase = kappa * (machine.wheel_x_m(w) - start_x_m - machine.wheel_y_m(w) * crest_angle_rad.tan());
        Complex::new(0.0, -amplitude_m) * Complex::from_polar(1.0, phase)
    });
    let steady = ridecheck_model::frequency::steady_state(machine, &matrices, omega, road);
    let l = machine.seat.kinematics();
    let f_hz = omega / std::f64::consts::TAU;
    let weightings = [Weighting::Wd, Weighting::Wd, Weighting::Wk];
    Some(std::array::from_fn(|axis| {
        let a = steady.qdd[0] * l[axis][0] + steady.qdd[1] * l[axis][1] + steady.qdd[2] * l[axis][2];
        weightings[axis].magnitude(f_hz) * a.norm() / std::f64::consts::SQRT_2
    }))
}

/// The vibration total value (comfort factors 1, 1, 1) of [`expected_a_w`], m/s^2.
pub fn expected_vtv(s: &crate::spectral::SpectralAnalysis) -> Option<f64> {
    expected_a_w(s).map(|a| a.iter().map(|v| v * v).sum::<f64>().sqrt())
}
