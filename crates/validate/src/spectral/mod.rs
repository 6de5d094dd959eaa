//! The frequency domain of a run over a sampled road: the analytic model's exact frequency
//! responses and output PSDs beside the twin's estimates from its own response, and the generated
//! road's statistics against its ISO 8608 spectrum.
//!
//! # Inputs and outputs of the estimates
//! The machine is left/right symmetric (one tire model, wheels at y = +-l), so the mean of the
//! tracks s = (h_L + h_R) / 2 drives heave and pitch only and their half difference
//! a = (h_L - h_R) / 2 drives roll only (the symmetric and antisymmetric track transfers of
//! [`SpectralModel::track_transfer`]). Both are measured at the front axle (the heights under the
//! front wheels); the rear axle feels them a wheelbase later, which is part of the transfer (the
//! wheelbase filter). On a road whose tracks have the same PSD and a real cross-spectrum
//! (identical, independent or isotropic tracks), s and a are uncorrelated: E[s a] = (G_LL - G_RR) / 4
//! = 0. So each single-input estimate H1 = G_xy / G_xx (Bendat & Piersol 2010, ch. 9) is unbiased
//! by the other input: z / s, th1 / s and th2 / a, with their coherences.
//!
//! # Window
//! Every statistic is taken over [t0, T]: t0 is when the rear axle has passed the level lead and the
//! fade-in of the road, plus [`SETTLE_TIME_CONSTANTS`] time constants 1 / (zeta p) of the slowest
//! decaying mode, so that what the smooth start excites has died out.

use std::f64::consts::TAU;

use crate::compare::rms;
use ridecheck_machine::{Coord, Machine, RandomRoad, Terrain, TerrainSpec, Trace, Wheel};
use ridecheck_model::{
    Modes, SpectralModel, Variant,
    spectral::{Output, RoadSpectrum, SeatAxis},
};
use ridecheck_signal::{Welch, peak_near, welch_cross, welch_psd};

mod road_check;

pub use self::road_check::RoadCheck;
pub(crate) use self::road_check::road_check;

/// Time constants 1 / (zeta p) of the slowest decaying mode waited after the road's fade-in before
/// the analysis window opens: e^-2 = 14% of a start transient that is itself small (the fade-in is
/// smooth), and well below the random response after it.
pub const SETTLE_TIME_CONSTANTS: f64 = 2.0;

/// Default length of a Welch segment of the response estimates, s: 20 s resolves 0.05 Hz, 2.5
/// bins across the half-power band 2 zeta f = 0.13 Hz of the paper's heave mode (zeta = 0.008 at
/// 8 Hz), while a 120 s window still averages 11 half-overlapping segments.
pub const DEFAULT_SEGMENT_S: f64 = 20.0;

/// Bands per octave of the road's PSD self-check: an octave holds enough bins of a few-segment
/// estimate that its power is a stable statistic (fewer, wider bands would hide a slope error).
pub const ROAD_BANDS_PER_OCTAVE: u32 = 1;

/// Lowest number of cycles of a band's lower edge within one segment of the road's PSD estimate:
/// below it the band is not resolved by the Hann window (its main lobe spans 4 bins) and its power
/// measures the window, not the road.
pub const ROAD_MIN_CYCLES_PER_SEGMENT: f64 = 4.0;

/// Points of the analytic frequency response around each resonance, for its peak: 4001 points over
/// +-[`PEAK_SEARCH_HALF_BANDS`] half-power bands resolve the paper's heave peak (0.13 Hz wide) to
/// 3e-5 Hz before the parabola refines it.
const PEAK_SEARCH_POINTS: usize = 4001;

/// Half-width of the search for a resonance peak, in half-power bandwidths 2 zeta f of the mode.
const PEAK_SEARCH_HALF_BANDS: f64 = 5.0;

/// Points per decade of the analytic PSD and FRF curves written to the recordings and reports.
const CURVE_POINTS_PER_DECADE: usize = 400;

/// The response channels of the RMS comparisons: z'' (heave acceleration), th1, th2, and each
/// tire's dynamic force over its static load (eq. 9).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// z'', m/s^2.
    Accel,
    /// th1, rad.
    Pitch,
    /// th2, rad.
    Roll,
    /// Dynamic force of a tire over its static load, 1.
    Dlc(Wheel),
    /// The acceleration of the operator's seat along an axis (unweighted), m/s^2.
    Seat(SeatAxis),
}

impl Channel {
    /// Every channel, in report order.
    pub const ALL: [Channel; 7] = [
        Channel::Accel,
        Channel::Pitch,
        Channel::Roll,
        Channel::Dlc(Wheel::FrontRight),
        Channel::Dlc(Wheel::FrontLeft),
        Channel::Dlc(Wheel::RearRight),
        Channel::Dlc(Wheel::RearLeft),
    ];

    /// The channels of `machine`'s analysis: [`Channel::ALL`], then the seat's vertical axis and,
    /// for a seat above or below the centre of mass (whose horizontal accelerations are then not
    /// zero), its fore-aft and lateral axes.
    pub fn of_machine(machine: &Machine) -> Vec<Channel> {
        let mut out = Channel::ALL.to_vec();
        if machine.seat.z_m != 0.0 {
            out.extend([Channel::Seat(SeatAxis::X), Channel::Seat(SeatAxis::Y)]);
        }
        out.push(Channel::Seat(SeatAxis::Z));
        out
    }

    /// The analytic model's output of the channel.
    pub fn output(self) -> Output {
        match self {
            Channel::Accel => Output::Qdd(Coord::Heave),
            Channel::Pitch => Output::Q(Coord::Pitch),
            Channel::Roll => Output::Q(Coord::Roll),
            Channel::Dlc(w) => Output::TireForce(w),
            Channel::Seat(a) => Output::SeatAccel(a),
        }
    }

    /// Name for entities and labels: `accel_heave`, `pitch`, `roll`, `dlc_front_right`.
    pub fn name(self) -> String {
        match self {
            Channel::Accel => "accel_heave".to_string(),
            Channel::Pitch => "pitch".to_string(),
            Channel::Roll => "roll".to_string(),
            Channel::Dlc(w) => format!("dlc_{}", w.name()),
            Channel::Seat(a) => format!("seat_{}", a.name()),
        }
    }

    /// SI unit of the channel's values.
    pub fn unit(self) -> &'static str {
        match self {
            Channel::Accel | Channel::Seat(_) => "m/s^2",
            Channel::Pitch | Channel::Roll => "rad",
            Channel::Dlc(_) => "1",
        }
    }

    /// The channel's samples of a trace.
    pub fn series(self, trace: &Trace) -> Vec<f64> {
        match self {
            Channel::Accel => trace.qdd.iter().map(|q| q[0]).collect(),
            Channel::Pitch => trace.q.iter().map(|q| q[1]).collect(),
            Channel::Roll => trace.q.iter().map(|q| q[2]).collect(),
            Channel::Dlc(w) => {
                let i = w.index();
                let g = trace.static_load_n[i];
                trace.tire_force_n.iter().map(|f| (f[i] - g) / g).collect()
            }
            Channel::Seat(a) => trace.seat_accel_m_s2.iter().map(|s| s[a.index()]).collect(),
        }
    }

    /// Scale from the analytic output's unit to the channel's (1 / static load for the tires).
    fn scale(self, machine: &Machine) -> f64 {
        match self {
            Channel::Dlc(w) => 1.0 / machine.tire_static_load_n(w),
            _ => 1.0,
        }
    }
}

/// The input of a coordinate's frequency response: the mean of the tracks for heave and pitch,
/// their half difference for roll (see the module docs).
fn input_of(c: Coord, z: &[f64; 4]) -> f64 {
    let (fl, fr) = (z[Wheel::FrontLeft.index()], z[Wheel::FrontRight.index()]);
    match c {
        Coord::Heave | Coord::Pitch => 0.5 * (fl + fr),
        Coord::Roll => 0.5 * (fl - fr),
    }
}

/// A curve over frequency: (f Hz, value).
pub type Curve = Vec<(f64, f64)>;

/// One coordinate's frequency response: the analytic model's exact |H| and the twin's estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct Frf {
    /// The coordinate (heave and pitch per unit mean track height, roll per unit half difference).
    pub coord: Coord,
    /// The analytic |H| on a log grid.
    pub analytic: Curve,
    /// The twin's |H1| on the Welch bins inside the road's band.
    pub twin: Option<Curve>,
    /// The twin's coherence on the same bins.
    pub coherence: Option<Curve>,
    /// The unilateral twin's |H1|, when it ran.
    pub unilateral: Option<Curve>,
    /// The analytic resonance (f Hz, |H|).
    pub resonance: (f64, f64),
    /// The twin's resonance from its estimate (parabola through the bins about the peak).
    pub twin_resonance: Option<(f64, f64)>,
    /// The twin's coherence at the Welch bin nearest the analytic resonance.
    pub twin_coherence_min: Option<f64>,
    /// The first wheelbase notch inside the band, analytic (f Hz), if any.
    pub notch_hz: Option<f64>,
    /// The twin's notch: the minimum of its |H1| near the analytic one.
    pub twin_notch_hz: Option<f64>,
}

/// One channel's PSD: the analytic model's exact one and the Welch estimates of the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelPsd {
    /// The channel.
    pub channel: Channel,
    /// Exact S_y = H S_in H* on a log grid.
    pub analytic: Curve,
    /// Welch estimate of the analytic model's own time response.
    pub analytic_estimate: Curve,
    /// Welch estimate of the twin's response.
    pub twin: Option<Curve>,
    /// Welch estimate of the unilateral twin's response.
    pub unilateral: Option<Curve>,
    /// RMS from the exact PSD over the band (Simpson on a graded grid).
    pub psd_rms: f64,
    /// Time-domain RMS over the window: analytic model, twin, unilateral twin.
    pub time_rms: (f64, Option<f64>, Option<f64>),
    /// For a seat channel, the expected ISO 2631-1 a_w of the analytic model: the RMS of the exact
    /// PSD weighted by the axis's weighting (Wk vertical, Wd horizontal), over the band.
    pub weighted_psd_rms: Option<f64>,
    /// The statistical bandwidth B_s = (int S df)^2 / int S^2 df of the exact PSD over the band, Hz
    /// ([`ridecheck_signal::statistical_bandwidth_hz`]): with the window's length T it gives the
    /// random error of one record's RMS about `psd_rms` ([`ChannelPsd::rms_spread`]).
    pub statistical_bandwidth_hz: Option<f64>,
    /// The same of the weighted PSD, for a seat channel.
    pub weighted_statistical_bandwidth_hz: Option<f64>,
}

impl ChannelPsd {
    /// The expected relative spread (one standard deviation) of the time RMS of one record of
    /// `duration_s` about the exact `psd_rms`: 1 / (2 sqrt(B_s T)), Gaussian data (Bendat & Piersol
    /// 2010, ch. 8; [`ridecheck_signal::random_error_rms`]). Infinite when B_s is unknown.
    pub fn rms_spread(&self, duration_s: f64) -> f64 {
        self.statistical_bandwidth_hz
            .map_or(f64::INFINITY, |b| ridecheck_signal::random_error_rms(b, duration_s))
    }

    /// The same for the weighted RMS (a_w) of a seat channel.
    pub fn weighted_rms_spread(&self, duration_s: f64) -> f64 {
        self.weighted_statistical_bandwidth_hz
            .map_or(f64::INFINITY, |b| ridecheck_signal::random_error_rms(b, duration_s))
    }
}

/// The statistical bandwidth of `psd` (one value per node of `grid`) weighted by `weight_sq`, Hz:
/// both integrals by Simpson's rule on the grid the band RMS uses (its cells resolve the poles of H,
/// so they resolve S^2 too, whose poles are the same).
fn statistical_bandwidth(
    grid: &ridecheck_model::spectral::IntegrationGrid,
    psd: &[f64],
    weight_sq: &dyn Fn(f64) -> f64,
) -> Option<f64> {
    let weighted: Vec<f64> = grid.freq_hz.iter().zip(psd).map(|(&f, s)| s * weight_sq(f)).collect();
    let squared: Vec<f64> = weighted.iter().map(|s| s * s).collect();
    ridecheck_signal::statistical_bandwidth_hz(grid.simpson(&weighted), grid.simpson(&squared))
}

/// Everything the frequency domain of a case gives.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralAnalysis {
    /// The analysis window [t0, T], s.
    pub window_s: (f64, f64),
    /// The band of the RMS integrals and the estimates, Hz (the road's band at the machine's speed,
    /// below the Nyquist frequency of the traces).
    pub band_hz: (f64, f64),
    /// Welch segment length, s, and the number of segments averaged.
    pub segment_s: f64,
    /// Segments averaged in the window.
    pub segments: usize,
    /// The number of independent segments they count as (Hann, half overlap:
    /// [`Welch::equivalent_segments`]), the n_d of the random errors.
    pub equivalent_segments: f64,
    /// Per coordinate.
    pub frf: Vec<Frf>,
    /// Per channel.
    pub psd: Vec<ChannelPsd>,
    /// The road's self-check (ISO 8608 roads only).
    pub road: Option<RoadCheck>,
}

/// A random road's spectrum for the analytic model: Gd inside its band, the coherence of its
/// tracks at the machine's track width.
struct RandomRoadSpectrum {
    road: RandomRoad,
    track_width_m: f64,
}

impl RoadSpectrum for RandomRoadSpectrum {
    fn gd_m3(&self, n: f64) -> f64 {
        self.road.gd_m3(n)
    }

    fn coherence(&self, n: f64) -> f64 {
        self.road.coherence(n, self.track_width_m)
    }

    fn band_cycles_m(&self) -> Option<(f64, f64)> {
        Some(self.road.band_cycles_m)
    }
}

/// Why the analysis could not be made: the scenario key to change and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("key `{key}`: {reason}")]
pub struct SpectralFailure {
    /// The key (`duration_s`, `spectral.segment_s`, `terrain`).
    pub key: &'static str,
    /// Why.
    pub reason: String,
}

/// The first sample index at or after `t_s`.
fn index_at(trace: &Trace, t_s: f64) -> usize {
    trace.t_s.partition_point(|&t| t < t_s)
}

/// Frequencies spaced evenly in log between `lo` and `hi`.
fn log_grid(lo: f64, hi: f64) -> Vec<f64> {
    let decades = (hi / lo).log10();
    let n = ((decades * CURVE_POINTS_PER_DECADE as f64).ceil() as usize).max(2);
    ridecheck_signal::log_spaced(lo, hi, n)
}

/// When the analysis window opens for `machine` on `spec`, s (see the module docs).
pub fn window_start_s(machine: &Machine, spec: &TerrainSpec, modes: &Modes) -> f64 {
    let v = machine.speed_m_s;
    let fade_m = match spec {
        TerrainSpec::Random(road) => road.fade_in_m,
        _ => 0.0,
    };
    let slowest = modes
        .damped
        .iter()
        .map(|m| m.zeta * m.omega_n_rad_s)
        .fold(f64::INFINITY, f64::min);
    (machine.wheelbase_m() + fade_m) / v + SETTLE_TIME_CONSTANTS / slowest
}

/// The spectral analysis of a case over the sampled road `spec` (placed as `terrain`): `analytic`,
/// `twin` and `unilateral` on the same output grid.
#[allow(clippy::too_many_arguments)]
pub fn analyse(
    machine: &Machine,
    spec: &TerrainSpec,
    terrain: &Terrain,
    modes: &Modes,
    analytic: &Trace,
    twin: Option<&Trace>,
    unilateral: Option<&Trace>,
    segment_s: f64,
) -> Result<SpectralAnalysis, SpectralFailure> {
    let fail = |reason: String| SpectralFailure { key: "terrain", reason };
    let v = machine.speed_m_s;
    let dt = analytic.t_s[1] - analytic.t_s[0];
    let t_end = *analytic.t_s.last().expect("a trace has samples");
    let t0 = window_start_s(machine, spec, modes);
    let i0 = index_at(analytic, t0);
    // Welch segments hold an even number of samples.
    let seg = (((segment_s / dt).round() as usize) & !1).max(2);
    let welch = Welch::new(seg);
    let samples = analytic.len().saturating_sub(i0);
    let segments = welch.segments(samples);
    if segments < 2 {
        return Err(SpectralFailure {
            key: "duration_s",
            reason: format!(
                "the analysis window [{t0:.1}, {t_end:.1}] s holds {samples} samples, fewer than two Welch segments of {segment_s} s: lengthen duration_s or shorten spectral.segment_s"
            ),
        });
    }
    let road_spectrum: Box<dyn RoadSpectrum> = match spec {
        TerrainSpec::Random(road) => Box::new(RandomRoadSpectrum {
            road: *road,
            track_width_m: 2.0 * machine.half_track_m,
        }),
        _ => {
            return Err(fail(
                "the analytic PSDs need a road with a spectrum (kind = \"iso8608\")".into(),
            ));
        }
    };
    let (n_lo, n_hi) = road_spectrum.band_cycles_m().expect("a random road has a band");
    let nyquist_hz = 0.5 / dt;
    let band_hz = (n_lo * v, (n_hi * v).min(0.8 * nyquist_hz));
    let model = SpectralModel::new(machine, Variant::Derived).map_err(|e| fail(e.to_string()))?;
    let band_rms = model
        .band_rms(road_spectrum.as_ref(), band_hz.0, band_hz.1)
        .map_err(|e| fail(e.to_string()))?;
    // The band's integration grid and the exact PSDs on it, for the statistical bandwidths.
    let integration = model
        .integration_grid(road_spectrum.as_ref(), band_hz.0, band_hz.1)
        .map_err(|e| fail(e.to_string()))?;
    let integration_psd = model
        .output_psd(road_spectrum.as_ref(), &integration.freq_hz)
        .map_err(|e| fail(e.to_string()))?;
    let grid = log_grid(band_hz.0, band_hz.1);
    let exact_psd = model
        .output_psd(road_spectrum.as_ref(), &grid)
        .map_err(|e| fail(e.to_string()))?;
    let window = |tr: &Trace, c: Channel| -> Vec<f64> {
        let x = c.series(tr);
        x[i0.min(x.len())..].to_vec()
    };
    let in_band = |f: f64| (band_hz.0..=band_hz.1).contains(&f) && f > 0.0;
    let estimate = |x: &[f64]| -> Option<Curve> {
        let s = welch_psd(x, dt, &welch).ok()?;
        Some(
            s.freq
                .iter()
                .zip(&s.value)
                .filter(|(f, _)| in_band(**f))
                .map(|(f, v)| (*f, *v))
                .collect(),
        )
    };
    let mut psd = Vec::new();
    for c in Channel::of_machine(machine) {
        let k = c.scale(machine);
        let xa = window(analytic, c);
        let xt = twin.map(|t| window(t, c));
        let xu = unilateral.map(|t| window(t, c));
        psd.push(ChannelPsd {
            channel: c,
            analytic: grid
                .iter()
                .zip(exact_psd.of(c.output()))
                .map(|(f, s)| (*f, s * k * k))
                .collect(),
            analytic_estimate: estimate(&xa).unwrap_or_default(),
            twin: xt.as_deref().and_then(estimate),
            unilateral: xu.as_deref().and_then(estimate),
            psd_rms: band_rms.rms(c.output()) * k,
            time_rms: (rms(&xa), xt.as_deref().map(rms), xu.as_deref().map(rms)),
            weighted_psd_rms: match c {
                Channel::Seat(axis) => {
                    let w = axis.weighting();
                    let weight_sq = |f: f64| w.magnitude(f).powi(2);
                    Some(
                        model
                            .weighted_band_rms(road_spectrum.as_ref(), band_hz.0, band_hz.1, c.output(), &weight_sq)
                            .map_err(|e| fail(e.to_string()))?,
                    )
                }
                _ => None,
            },
            // B_s is a ratio: the scale k of the tires' channels cancels.
            statistical_bandwidth_hz: statistical_bandwidth(&integration, integration_psd.of(c.output()), &|_| 1.0),
            weighted_statistical_bandwidth_hz: match c {
                Channel::Seat(axis) => {
                    let w = axis.weighting();
                    statistical_bandwidth(&integration, integration_psd.of(c.output()), &|f| {
                        w.magnitude(f).powi(2)
                    })
                }
                _ => None,
            },
        });
    }
    // Frequency responses.
    let notches = ridecheck_model::spectral::wheelbase_notches(machine, band_hz.1).map_err(|e| fail(e.to_string()))?;
    let mut frf = Vec::new();
    for c in Coord::ALL {
        let output = Output::Q(c);
        let exact = |f: f64| -> f64 {
            let t = model.track_transfer(TAU * f).expect("damped modes: H is regular");
            match c {
                Coord::Roll => t.antisymmetric_of(output).norm(),
                _ => t.symmetric_of(output).norm(),
            }
        };
        let mode = &modes.damped[c.index()];
        let f_mode = mode.omega_d_rad_s / TAU;
        let half = PEAK_SEARCH_HALF_BANDS * 2.0 * mode.zeta * mode.omega_n_rad_s / TAU;
        // Within the road's band: a heavily damped mode's search would reach below 0 Hz (the
        // axle-suspension machine's roll, zeta 0.59), an overdamped one (omega_d = 0) starts at 0.
        let (lo, hi) = ((f_mode - half).max(band_hz.0), f_mode + half);
        let fs: Vec<f64> = (0..PEAK_SEARCH_POINTS)
            .map(|i| lo + (hi - lo) * i as f64 / (PEAK_SEARCH_POINTS - 1) as f64)
            .collect();
        let hs: Vec<f64> = fs.iter().map(|&f| exact(f)).collect();
        let resonance = peak_near(&fs, &hs, f_mode, half).unwrap_or((f_mode, exact(f_mode)));
        let notch_hz = match c {
            Coord::Pitch => notches.pitch_hz.iter().copied().find(|&f| in_band(f)),
            _ => notches.heave_roll_hz.iter().copied().find(|&f| in_band(f)),
        };
        let estimate_h1 = |tr: &Trace| -> Option<(Curve, Curve)> {
            let x: Vec<f64> = tr.road_m[i0..].iter().map(|z| input_of(c, z)).collect();
            let y: Vec<f64> = tr.q[i0..].iter().map(|q| q[c.index()]).collect();
            let cs = welch_cross(&x, &y, dt, &welch).ok()?;
            let h = cs.h1();
            let g = cs.coherence();
            let pick = |vals: Vec<f64>| -> Curve {
                cs.freq
                    .iter()
                    .zip(vals)
                    .filter(|(f, _)| in_band(**f))
                    .map(|(f, v)| (*f, v))
                    .collect()
            };
            Some((pick(h.iter().map(|z| z.norm()).collect()), pick(g)))
        };
        let twin_est = twin.and_then(estimate_h1);
        let (twin_resonance, twin_coherence_min, twin_notch_hz) = match &twin_est {
            Some((h, g)) => {
                let (f, v): (Vec<f64>, Vec<f64>) = h.iter().copied().unzip();
                let bw = 2.0 * mode.zeta * mode.omega_n_rad_s / TAU;
                let res = peak_near(&f, &v, resonance.0, bw.max(2.0 * welch.resolution(dt)));
                // The coherence at the bin nearest the analytic resonance (its neighbours may hold a
                // wheelbase notch, where the output vanishes and the coherence with it).
                let gmin = g
                    .iter()
                    .min_by(|a, b| (a.0 - resonance.0).abs().total_cmp(&(b.0 - resonance.0).abs()))
                    .map_or(f64::NAN, |p| p.1);
                let notch = notch_hz.and_then(|fnotch| {
                    ridecheck_signal::notch_near(&f, &v, fnotch, 2.0 * welch.resolution(dt)).map(|p| p.0)
                });
                (res, gmin.is_finite().then_some(gmin), notch)
            }
            None => (None, None, None),
        };
        frf.push(Frf {
            coord: c,
            analytic: grid.iter().map(|&f| (f, exact(f))).collect(),
            twin: twin_est.as_ref().map(|e| e.0.clone()),
            coherence: twin_est.as_ref().map(|e| e.1.clone()),
            unilateral: unilateral.and_then(estimate_h1).map(|e| e.0),
            resonance,
            twin_resonance,
            twin_coherence_min,
            notch_hz,
            twin_notch_hz,
        });
    }
    let road = match (spec, terrain) {
        (TerrainSpec::Random(r), Terrain::Profile(p)) => Some(road_check(r, p, machine)?),
        _ => None,
    };
    Ok(SpectralAnalysis {
        window_s: (analytic.t_s[i0.min(analytic.len() - 1)], t_end),
        band_hz,
        segment_s,
        segments,
        equivalent_segments: welch.equivalent_segments(segments),
        frf,
        psd,
        road,
    })
}
