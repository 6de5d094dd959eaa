//! Active suspension: the controllers of a scenario's `[controller]` table, each run in the closed
//! loop on three models (the linear analytic model, the twin with linear tires, the twin whose
//! tires push only), judged against the passive machine on each model.
//!
//! # Format
//! ```toml
//! [controller]
//! compare = ["skyhook", "groundhook", "lqr"]  # the laws compared with passive (which always runs)
//! control_dt_s = 1e-3                         # optional: control period (default 1e-3 s, 1 kHz)
//! force_limit_n = 2e4                         # optional: actuator force limit (default none)
//! lag_s = 0.0                                 # optional: actuator first-order lag (default none)
//! [controller.skyhook]
//! c_sky_n_s_m = 2e4                           # sky damper per corner (>= 0)
//! [controller.groundhook]
//! c_ground_n_s_m = 5e3                        # ground damper per wheel (>= 0; needs [suspension])
//! [controller.lqr]                            # sizes of the cost's terms (Bryson's rule)
//! seat_accel_m_s2 = 0.5
//! travel_m = 0.05
//! tire_deflection_m = 0.01
//! force_n = 5e3
//! road_cutoff_cycles_m = 0.011                # optional: the road model's cut-off n0
//! ```
//! A law named in `compare` needs its table (passive needs none); a table of a law not compared is
//! refused, as is an unknown name, a negative gain, a size <= 0, a force limit <= 0, a control
//! period shorter than the twin's step (or not a whole number of steps), and an LQR whose Riccati
//! equation has no stabilising solution (the design runs when the file loads): each names the key.
//!
//! On the paper's machine (no `[suspension]`) the actuator acts in parallel with each tire, between
//! the body corner and the road: the limit of a massless wheel (`docs/control.md`).

use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{
    ActuatorPower, ActuatorTrace, Controller, Groundhook, LoadError, Machine, Passive, Skyhook, Trace,
};
use ridecheck_model::{DEFAULT_ROAD_CUTOFF_CYCLES_M, LqrWeights, design_lqr};

/// Default control period, s: 1 kHz, a rate industrial suspension controllers run at and ten
/// samples per period of the wheel hop (about 16 Hz on the axle-suspension machine) and more.
pub const DEFAULT_CONTROL_DT_S: f64 = 1e-3;

/// The travel ratio (a law's largest travel over passive's on the same model) beyond which the
/// table says the closed loop runs away instead of printing an improvement; the verdict's own
/// threshold is `closed_loop_bounded` in `validation/assumptions.toml`.
pub const RUNAWAY_TRAVEL_RATIO: f64 = 5.0;

/// The laws a `[controller]` may compare, by name.
pub const LAW_NAMES: [&str; 4] = ["passive", "skyhook", "groundhook", "lqr"];

/// One law and its parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum LawSpec {
    /// u = 0.
    Passive,
    /// Skyhook at the corners, N s/m.
    Skyhook(f64),
    /// Groundhook at the wheels, N s/m.
    Groundhook(f64),
    /// LQR with these sizes of its cost.
    Lqr(LqrWeights),
}

impl LawSpec {
    /// Its name in files and reports.
    pub fn name(&self) -> &'static str {
        match self {
            LawSpec::Passive => "passive",
            LawSpec::Skyhook(_) => "skyhook",
            LawSpec::Groundhook(_) => "groundhook",
            LawSpec::Lqr(_) => "lqr",
        }
    }

    /// The law for `machine` (the LQR designed on it), or the design's refusal.
    pub fn build(&self, machine: &Machine) -> Result<Box<dyn Controller + Send>, ridecheck_model::LqrError> {
        Ok(match self {
            LawSpec::Passive => Box::new(Passive),
            LawSpec::Skyhook(c) => Box::new(Skyhook { c_sky_n_s_m: [*c; 4] }),
            LawSpec::Groundhook(c) => Box::new(Groundhook {
                c_ground_n_s_m: [*c; 4],
            }),
            LawSpec::Lqr(w) => Box::new(design_lqr(machine, w)?.controller()),
        })
    }

    /// The gains and closed-loop modes of an LQR's design (empty for the other laws).
    pub fn design_lines(&self, machine: &Machine) -> Vec<String> {
        match self {
            LawSpec::Lqr(w) => design_lqr(machine, w).map(|d| d.describe()).unwrap_or_default(),
            _ => Vec::new(),
        }
    }
}

/// A scenario's `[controller]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlSpec {
    /// Passive first, then the laws of `compare` in their order.
    pub laws: Vec<LawSpec>,
    /// Control period, s.
    pub control_dt_s: f64,
    /// Force limit, N (infinite: none).
    pub force_limit_n: f64,
    /// First-order lag, s.
    pub lag_s: f64,
}

/// Reads `[controller]` (module docs); `dt_s` is the twin's step the scenario runs at.
pub(crate) fn read_control(t: &mut TomlTable, machine: &Machine, dt_s: f64) -> Result<Option<ControlSpec>, LoadError> {
    let Some(mut c) = t.opt_table("controller")? else {
        return Ok(None);
    };
    c.declare(&[
        "compare",
        "control_dt_s",
        "force_limit_n",
        "lag_s",
        "skyhook",
        "groundhook",
        "lqr",
    ]);
    let names = c
        .opt_string_list("compare")?
        .ok_or_else(|| c.error("compare", "missing (a list of controllers is required)"))?;
    let control_dt_s = c.opt_f64("control_dt_s")?.unwrap_or(DEFAULT_CONTROL_DT_S);
    ridecheck_machine::control_every(control_dt_s, dt_s)
        .map_err(|reason| c.error("control_dt_s", format!("{reason} (the twin's step here)")))?;
    let force_limit_n = match c.opt_f64("force_limit_n")? {
        Some(f) if f.is_nan() || f <= 0.0 => return Err(c.error("force_limit_n", format!("must be > 0 N, found {f}"))),
        Some(f) => f,
        None => f64::INFINITY,
    };
    let lag_s = match c.opt_f64("lag_s")? {
        Some(l) if !(l.is_finite() && l >= 0.0) => {
            return Err(c.error("lag_s", format!("must be a number >= 0 s, found {l}")));
        }
        Some(l) => l,
        None => 0.0,
    };
    let mut laws = vec![LawSpec::Passive];
    for name in &names {
        let law = match name.as_str() {
            "passive" => continue,
            "skyhook" => {
                let mut s = c.table("skyhook")?;
                let v = s.non_negative("c_sky_n_s_m")?;
                s.finish()?;
                LawSpec::Skyhook(v)
            }
            "groundhook" => {
                if machine.suspension.is_none() {
                    return Err(c.error(
                        "compare",
                        "groundhook damps the wheels, and the machine has no [suspension]: its actuator acts \
                         between the body and the road, whose \"wheel\" moves with the road",
                    ));
                }
                let mut s = c.table("groundhook")?;
                let v = s.non_negative("c_ground_n_s_m")?;
                s.finish()?;
                LawSpec::Groundhook(v)
            }
            "lqr" => {
                let mut s = c.table("lqr")?;
                let w = LqrWeights {
                    seat_accel_m_s2: s.f64("seat_accel_m_s2")?,
                    travel_m: s.f64("travel_m")?,
                    tire_deflection_m: s.f64("tire_deflection_m")?,
                    force_n: s.f64("force_n")?,
                    road_cutoff_cycles_m: s
                        .opt_f64("road_cutoff_cycles_m")?
                        .unwrap_or(DEFAULT_ROAD_CUTOFF_CYCLES_M),
                };
                design_lqr(machine, &w).map_err(|e| match &e {
                    ridecheck_model::LqrError::Weight { key, reason } => s.error(key, reason.clone()),
                    ridecheck_model::LqrError::Riccati(r) => s.error(
                        "road_cutoff_cycles_m",
                        format!("the LQR design has no stabilising solution of its Riccati equation: {r}"),
                    ),
                })?;
                s.finish()?;
                LawSpec::Lqr(w)
            }
            other => {
                let hint = ridecheck_machine::toml_table::suggestion(ridecheck_machine::toml_table::did_you_mean(
                    other, LAW_NAMES,
                ));
                return Err(c.error(
                    "compare",
                    format!("unknown controller `{other}`{hint}; known: {}", LAW_NAMES.join(", ")),
                ));
            }
        };
        if laws.iter().any(|l| l.name() == law.name()) {
            return Err(c.error("compare", format!("`{name}` is named twice")));
        }
        laws.push(law);
    }
    for table in ["skyhook", "groundhook", "lqr"] {
        if c.has(table) && !laws.iter().any(|l| l.name() == table) {
            return Err(c.error(table, format!("a table for `{table}`, which `compare` does not name")));
        }
    }
    c.finish()?;
    Ok(Some(ControlSpec {
        laws,
        control_dt_s,
        force_limit_n,
        lag_s,
    }))
}

/// The model a closed loop runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ControlModel {
    /// The linear analytic model.
    Linear,
    /// The twin with linear tires.
    Twin,
    /// The twin whose tires push only.
    Unilateral,
}

impl ControlModel {
    /// Every model, in the order of the reports.
    pub const ALL: [ControlModel; 3] = [ControlModel::Linear, ControlModel::Twin, ControlModel::Unilateral];

    /// Its name in reports.
    pub fn name(self) -> &'static str {
        match self {
            ControlModel::Linear => "linear",
            ControlModel::Twin => "twin",
            ControlModel::Unilateral => "unilateral",
        }
    }
}

/// Whether the twin run of `law` (its index) on `model` keeps its heightfield: only the first (the
/// passive machine on the twin), which the recording draws; the others drop theirs (a comparison
/// of four laws runs eight twins over the same road).
pub fn keeps_heightfield(law: u8, model: ControlModel) -> bool {
    law == 0 && model == ControlModel::Twin
}

/// One closed-loop run.
#[derive(Debug, Clone)]
pub struct ControlRun {
    /// The response.
    pub trace: Trace,
    /// The actuators' forces and extension rates at the trace's samples.
    pub actuator: ActuatorTrace,
    /// The share of control periods whose command exceeded the force limit.
    pub saturated_share: f64,
    /// The twin's scene (twin runs), for recordings.
    pub twin: Option<ridecheck_twin::TwinRun>,
}

/// What a closed loop gives over the analysis window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlMetrics {
    /// Vibration total value at the seat (ISO 2631-1, comfort factors), m/s^2.
    pub seat_aw_m_s2: f64,
    /// The weighted RMS a_w of each seat axis (x, y, z), m/s^2.
    pub seat_aw_axes_m_s2: [f64; 3],
    /// The governing k VDV at the seat, m/s^1.75.
    pub seat_vdv_m_s175: f64,
    /// The comfort reaction of ISO 2631-1 Annex C to `seat_aw_m_s2`.
    pub comfort_class: &'static str,
    /// Largest RMS of a suspension travel (the tire's deflection on a machine without a
    /// suspension), m.
    pub travel_rms_m: f64,
    /// Largest |travel|, m.
    pub travel_peak_m: f64,
    /// The share of samples some travel is at or beyond its stop (`travel_m`); `None` without a
    /// suspension.
    pub on_stops_share: Option<f64>,
    /// Largest RMS of a tire's dynamic force over its static load (eq. 9's coefficient minus 1).
    pub dlc_rms: f64,
    /// Largest share of samples a tire's total force is <= 0 (off the road; for linear tires, the
    /// time it would pull the ground).
    pub off_road_share: f64,
    /// Largest RMS of an actuator's force, N.
    pub force_rms_n: f64,
    /// Largest |force|, N.
    pub force_peak_n: f64,
    /// Mean power of the four actuators together, W (positive: they do work on the machine).
    pub power_mean_w: f64,
    /// Largest |power| of one actuator, W.
    pub power_peak_w: f64,
    /// The share of the energy handled that the actuators take back.
    pub regenerative_share: f64,
    /// The share of control periods at the force limit.
    pub saturated_share: f64,
}

fn rms(x: impl Iterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for v in x {
        s += v * v;
        n += 1;
    }
    if n == 0 { 0.0 } else { (s / n as f64).sqrt() }
}

impl ControlMetrics {
    /// The metrics of `run` on `machine` from sample `i0` on (the analysis window).
    pub fn of(machine: &Machine, run: &ControlRun, i0: usize, seat: &ridecheck_signal::SeatComfort) -> ControlMetrics {
        let tr = &run.trace;
        let n = tr.len();
        let travel = |i: usize, w: usize| match tr.wheels.get(i) {
            Some(s) => s.travel_m[w],
            None => tr.deflection_m[i][w],
        };
        let per_wheel_max = |f: &dyn Fn(usize) -> f64| (0..4).map(f).fold(0.0, f64::max);
        let travel_rms_m = per_wheel_max(&|w| rms((i0..n).map(|i| travel(i, w))));
        let travel_peak_m = per_wheel_max(&|w| (i0..n).map(|i| travel(i, w).abs()).fold(0.0, f64::max));
        let on_stops_share = machine.suspension.as_ref().map(|s| {
            let hits = (i0..n)
                .filter(|&i| {
                    (0..4).any(|w| {
                        s.of(ridecheck_machine::Wheel::ALL[w])
                            .travel_m
                            .is_some_and(|stop| travel(i, w).abs() >= stop)
                    })
                })
                .count();
            hits as f64 / (n - i0).max(1) as f64
        });
        let dlc_rms = per_wheel_max(&|w| {
            let g = tr.static_load_n[w];
            rms((i0..n).map(|i| (tr.tire_force_n[i][w] - g) / g))
        });
        let off_road_share = per_wheel_max(&|w| {
            (i0..n).filter(|&i| tr.tire_force_n[i][w] <= 0.0).count() as f64 / (n - i0).max(1) as f64
        });
        let a = &run.actuator;
        let force_rms_n = per_wheel_max(&|w| rms((i0..n).map(|i| a.force_n[i][w])));
        let force_peak_n = per_wheel_max(&|w| (i0..n).map(|i| a.force_n[i][w].abs()).fold(0.0, f64::max));
        let power: Vec<ActuatorPower> = (0..4)
            .map(|w| {
                ActuatorPower::of(
                    (i0..n).map(|i| a.force_n[i][w]),
                    (i0..n).map(|i| a.extension_rate_m_s[i][w]),
                )
            })
            .collect();
        let handled: f64 = (0..4)
            .map(|w| {
                (i0..n)
                    .map(|i| (a.force_n[i][w] * a.extension_rate_m_s[i][w]).abs())
                    .sum::<f64>()
            })
            .sum();
        let back: f64 = (0..4)
            .map(|w| {
                (i0..n)
                    .map(|i| (-(a.force_n[i][w] * a.extension_rate_m_s[i][w])).max(0.0))
                    .sum::<f64>()
            })
            .sum();
        ControlMetrics {
            seat_aw_m_s2: seat.vtv_comfort_m_s2,
            seat_aw_axes_m_s2: std::array::from_fn(|k| seat.axes[k].a_w_m_s2),
            seat_vdv_m_s175: crate::comfort::governing_vdv(seat).1,
            comfort_class: seat.comfort_reaction,
            travel_rms_m,
            travel_peak_m,
            on_stops_share,
            dlc_rms,
            off_road_share,
            force_rms_n,
            force_peak_n,
            power_mean_w: power.iter().map(|p| p.mean_w).sum(),
            power_peak_w: power.iter().map(|p| p.peak_w).fold(0.0, f64::max),
            regenerative_share: if handled > 0.0 { back / handled } else { 0.0 },
            saturated_share: run.saturated_share,
        }
    }
}

/// A law on the three models: its metrics, its improvement over passive on each, and the errors.
#[derive(Debug, Clone, PartialEq)]
pub struct LawResult {
    /// The law's name.
    pub name: &'static str,
    /// Metrics per model ([`ControlModel::ALL`] order).
    pub metrics: [ControlMetrics; 3],
    /// 1 - a_w(law) / a_w(passive) per model: the improvement of the seat's vibration total value.
    pub aw_improvement: [f64; 3],
    /// 1 - travel_rms(law) / travel_rms(passive) per model.
    pub travel_improvement: [f64; 3],
    /// 1 - dlc_rms(law) / dlc_rms(passive) per model.
    pub dlc_improvement: [f64; 3],
    /// Largest |twin - linear| of z, th1, th2 over the linear model's peak (linear tires in both).
    pub closed_loop_error: f64,
    /// The linear model's a_w improvement minus the unilateral twin's: the inherited error.
    pub inherited_error: f64,
    /// The largest travel over the passive machine's on the same model: a closed loop that runs
    /// away shows here (`closed_loop_bounded`).
    pub travel_ratio: [f64; 3],
    /// The design's gains and closed-loop modes (LQR), as lines.
    pub design: Vec<String>,
    /// The LQR's closed-loop poles against those identified from the free responses, when the
    /// scenario asks for `lqr_pole_error`.
    pub poles: Option<PoleCheck>,
}

/// An LQR's closed-loop poles: the design's, and the nearest ones the matrix pencil finds in the
/// free responses of the linear model and of the twin (each in the closed loop).
#[derive(Debug, Clone, PartialEq)]
pub struct PoleCheck {
    /// The design's poles of the machine (A - B K without the road's), Im >= 0, by |lambda|.
    pub design: Vec<nalgebra::Complex<f64>>,
    /// The nearest pole identified in the linear model's response, one per design pole.
    pub linear: Vec<nalgebra::Complex<f64>>,
    /// The nearest pole identified in the twin's response.
    pub twin: Vec<nalgebra::Complex<f64>>,
    /// Largest |linear - design| / |design|: what the sampled control (zero-order hold) moves.
    pub linear_error: f64,
    /// Largest |twin - design| / |design|.
    pub twin_error: f64,
}

/// The exponentials of a closed-loop free response: the matrix pencil on z, th1, th2 and (on a
/// machine with wheels) the four hop patterns, two per degree of freedom and a spare pair.
pub fn identified_poles(trace: &Trace, dt_s: f64) -> Result<Vec<nalgebra::Complex<f64>>, String> {
    let channels: Vec<Vec<f64>> = if trace.has_wheels() {
        crate::run::seven_dof_channels(trace)
    } else {
        (0..3).map(|i| trace.q_series(i)).collect()
    };
    let n_dof = if trace.has_wheels() { 7 } else { 3 };
    // At the identification's step (IDENTIFY_DT_S, as the twin's open-loop modes), with one spare
    // pair beyond the machine's n_dof to take what the twin's response holds beyond the linear
    // model's (its drift at rest). Measured on axle-control-eigen.toml (1 ms samples), the twin's
    // largest pole error: every sample 0.76 (the heave pair lost), every second sample 2.0e-3,
    // and with the spare pair 6.4e-4, the linear model's own.
    let decimate = ((crate::run::IDENTIFY_DT_S / dt_s).round() as usize).max(1);
    crate::identify::pencil_eigenvalues(&channels, dt_s, decimate, n_dof + 1, true)
        .map(|l| l.into_iter().filter(|l| l.im >= 0.0).collect())
        .map_err(|e| e.to_string())
}

/// For each design pole the nearest identified one, and the largest relative distance.
fn nearest_poles(
    design: &[nalgebra::Complex<f64>],
    found: &[nalgebra::Complex<f64>],
) -> (Vec<nalgebra::Complex<f64>>, f64) {
    let mut worst = 0.0f64;
    let nearest = design
        .iter()
        .map(|p| {
            let best = found
                .iter()
                .copied()
                .min_by(|a, b| (a - p).norm().total_cmp(&(b - p).norm()))
                .unwrap_or(nalgebra::Complex::new(f64::NAN, f64::NAN));
            let e = (best - p).norm() / p.norm();
            worst = if e.is_nan() { f64::INFINITY } else { worst.max(e) };
            best
        })
        .collect();
    (nearest, worst)
}

impl PoleCheck {
    /// The check of an LQR designed on `machine` with `weights` from the closed loops `linear` and
    /// `twin` (free responses on one grid of step `dt_s`).
    pub fn new(
        machine: &Machine,
        weights: &LqrWeights,
        linear: &Trace,
        twin: &Trace,
        dt_s: f64,
    ) -> Result<PoleCheck, String> {
        let design = design_lqr(machine, weights).map_err(|e| e.to_string())?;
        let poles: Vec<nalgebra::Complex<f64>> = design
            .closed_loop_modes
            .iter()
            .filter(|m| !m.road)
            .map(|m| m.pole)
            .collect();
        let (lin, linear_error) = nearest_poles(&poles, &identified_poles(linear, dt_s)?);
        let (tw, twin_error) = nearest_poles(&poles, &identified_poles(twin, dt_s)?);
        Ok(PoleCheck {
            design: poles,
            linear: lin,
            twin: tw,
            linear_error,
            twin_error,
        })
    }
}

/// The controllers of a case compared.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlStudy {
    /// The case (a point of a `[road_sweep]`), if the scenario has several.
    pub case: Option<String>,
    /// Start of the analysis window, s.
    pub window_start_s: f64,
    /// Control period, s.
    pub control_dt_s: f64,
    /// Force limit, N (infinite: none).
    pub force_limit_n: f64,
    /// Lag, s.
    pub lag_s: f64,
    /// Whether the actuator acts in parallel with the tire (a machine without a suspension).
    pub parallel_to_tire: bool,
    /// Passive first, then each law compared.
    pub laws: Vec<LawResult>,
}

/// The linear model's closed loop thinned to every `every`-th sample with its accelerations taken
/// as the twin takes them: `full` holds every step (`dt_s` apart), and q'' (the body's, the seat's
/// by the linearised kinematics, the wheels') becomes the central difference of q' over the two
/// steps around each sample, one-sided at the ends (`docs/twin-numerics.md`, *Output*).
///
/// Why: the held forces jump at every control instant, and so does the exact q''. A sample at that
/// instant reads the model's right-hand value (the force of the coming period) and the twin's
/// average over the two steps around it. Where a law cancels much of the seat's acceleration (the
/// LQR), that half period matters: on axle-control-road-c.toml the two conventions put the LQR's
/// seat a_w 9.6 % apart at any step while the body's motion agreed within 1e-3. With one estimator
/// on both, what remains is the models' difference.
pub fn thin_as_twin(machine: &Machine, full: ControlRun, every: usize, dt_s: f64) -> ControlRun {
    let every = every.max(1);
    let tr = &full.trace;
    let n = tr.len();
    let mut out = Trace {
        static_load_n: tr.static_load_n,
        ..Trace::default()
    };
    let mut actuator = ActuatorTrace::default();
    let diff = |i: usize, f: &dyn Fn(usize) -> f64| {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        (f(b) - f(a)) / ((b - a) as f64 * dt_s)
    };
    for i in (0..n).step_by(every) {
        out.t_s.push(tr.t_s[i]);
        out.q.push(tr.q[i]);
        out.qd.push(tr.qd[i]);
        let qdd: [f64; 3] = std::array::from_fn(|c| diff(i, &|j| tr.qd[j][c]));
        out.qdd.push(qdd);
        out.seat_accel_m_s2.push(machine.seat.linear_accel_m_s2(qdd));
        out.road_m.push(tr.road_m[i]);
        out.deflection_m.push(tr.deflection_m[i]);
        out.tire_force_n.push(tr.tire_force_n[i]);
        if let Some(w) = tr.wheels.get(i) {
            let mut w = *w;
            w.zdd_m_s2 = std::array::from_fn(|k| diff(i, &|j| tr.wheels[j].zd_m_s[k]));
            out.wheels.push(w);
        }
        actuator.force_n.push(full.actuator.force_n[i]);
        actuator.extension_rate_m_s.push(full.actuator.extension_rate_m_s[i]);
    }
    ControlRun {
        trace: out,
        actuator,
        saturated_share: full.saturated_share,
        twin: None,
    }
}

/// Largest |b - a| of the four body corners' heights (B q, eq. 2) over the largest of a's: one
/// unit for heave, pitch and roll, and no division by a coordinate the input leaves at rest (the
/// roll of a symmetric road).
pub fn body_error_over_peak(machine: &Machine, a: &Trace, b: &Trace) -> f64 {
    let rows = ridecheck_machine::Wheel::ALL.map(|w| machine.corner_row(w));
    let corner = |q: &[f64; 3], w: usize| rows[w][0] * q[0] + rows[w][1] * q[1] + rows[w][2] * q[2];
    let n = a.len().min(b.len());
    let (mut peak, mut err) = (0.0f64, 0.0f64);
    for i in 0..n {
        for w in 0..4 {
            let ca = corner(&a.q[i], w);
            peak = peak.max(ca.abs());
            err = err.max((corner(&b.q[i], w) - ca).abs());
        }
    }
    if peak > 0.0 { err / peak } else { 0.0 }
}

/// Cuts two runs to their common samples (the same grid: the analytic model samples where the twin
/// does), or says why they differ.
pub fn common_grid(a: &mut ControlRun, b: &mut ControlRun, dt_s: f64) -> Result<(), String> {
    let n = a.trace.len().min(b.trace.len());
    for i in [0, n.saturating_sub(1)] {
        if n > 0 && (a.trace.t_s[i] - b.trace.t_s[i]).abs() > 1e-3 * dt_s {
            return Err(format!(
                "closed-loop samples at {} s and {} s: not one grid",
                a.trace.t_s[i], b.trace.t_s[i]
            ));
        }
    }
    for r in [a, b] {
        truncate_run(r, n);
    }
    Ok(())
}

fn truncate_run(r: &mut ControlRun, n: usize) {
    let t = &mut r.trace;
    t.t_s.truncate(n);
    t.q.truncate(n);
    t.qd.truncate(n);
    t.qdd.truncate(n);
    t.road_m.truncate(n);
    t.deflection_m.truncate(n);
    t.tire_force_n.truncate(n);
    t.seat_accel_m_s2.truncate(n);
    t.wheels.truncate(n);
    r.actuator.force_n.truncate(n);
    r.actuator.extension_rate_m_s.truncate(n);
}

fn improvement(active: f64, passive: f64) -> f64 {
    if passive > 0.0 { 1.0 - active / passive } else { 0.0 }
}

impl ControlStudy {
    /// The study of a case from its runs: `runs[law][model]`, all on one grid, metrics from sample
    /// `i0` on; `seats[law][model]` the runs' seat comfort over the same window.
    pub fn new(
        spec: &ControlSpec,
        machine: &Machine,
        window_start_s: f64,
        runs: &[[ControlRun; 3]],
        i0: usize,
        seats: &[[ridecheck_signal::SeatComfort; 3]],
        poles: Option<(usize, PoleCheck)>,
    ) -> ControlStudy {
        let metrics: Vec<[ControlMetrics; 3]> = runs
            .iter()
            .zip(seats)
            .map(|(r, s)| std::array::from_fn(|m| ControlMetrics::of(machine, &r[m], i0, &s[m])))
            .collect();
        let passive = metrics[0];
        let laws = spec
            .laws
            .iter()
            .zip(&metrics)
            .zip(runs)
            .enumerate()
            .map(|(index, ((law, m), r))| {
                let aw: [f64; 3] = std::array::from_fn(|k| improvement(m[k].seat_aw_m_s2, passive[k].seat_aw_m_s2));
                LawResult {
                    name: law.name(),
                    metrics: *m,
                    aw_improvement: aw,
                    travel_improvement: std::array::from_fn(|k| {
                        improvement(m[k].travel_rms_m, passive[k].travel_rms_m)
                    }),
                    dlc_improvement: std::array::from_fn(|k| improvement(m[k].dlc_rms, passive[k].dlc_rms)),
                    closed_loop_error: body_error_over_peak(machine, &r[0].trace, &r[1].trace),
                    inherited_error: aw[0] - aw[2],
                    travel_ratio: std::array::from_fn(|k| {
                        m[k].travel_peak_m / passive[k].travel_peak_m.max(f64::MIN_POSITIVE)
                    }),
                    design: law.design_lines(machine),
                    poles: poles.as_ref().filter(|(i, _)| *i == index).map(|(_, p)| p.clone()),
                }
            })
            .collect();
        ControlStudy {
            case: None,
            window_start_s,
            control_dt_s: spec.control_dt_s,
            force_limit_n: spec.force_limit_n,
            lag_s: spec.lag_s,
            parallel_to_tire: machine.suspension.is_none(),
            laws,
        }
    }

    /// The comparison table, as lines of text.
    pub fn table(&self) -> Vec<String> {
        let mut out = vec![format!(
            "controllers{} ({}; control every {} ms, force limit {}, lag {} ms; window from {:.2} s): \
             seat a_w m/s^2 (improvement over passive) | VDV | travel rms/peak mm | on stops | DLC rms | off road | force rms/peak kN | power mean/peak W, regenerated | saturated",
            self.case.as_ref().map_or(String::new(), |c| format!(", {c}")),
            if self.parallel_to_tire {
                "actuator in parallel with each tire: the massless-wheel limit"
            } else {
                "actuator between each body corner and its wheel"
            },
            self.control_dt_s * 1e3,
            if self.force_limit_n.is_finite() {
                format!("{:.0} N", self.force_limit_n)
            } else {
                "none".into()
            },
            self.lag_s * 1e3,
            self.window_start_s
        )];
        for law in &self.laws {
            for (k, model) in ControlModel::ALL.iter().enumerate() {
                let m = &law.metrics[k];
                let improvement = if law.travel_ratio[k] > RUNAWAY_TRAVEL_RATIO {
                    format!("RUNS AWAY: travel x{:.0} of passive", law.travel_ratio[k])
                } else {
                    format!("{:+5.1} %", 100.0 * law.aw_improvement[k])
                };
                out.push(format!(
                    "  {:<10} {:<10} {:.4} ({}) {:<22} | {:.4} | {:6.2}/{:6.2} | {} | {:.4} | {:5.1} % | {:5.2}/{:5.2} | {:8.1}/{:8.1}, {:4.1} % | {:4.1} %",
                    law.name,
                    model.name(),
                    m.seat_aw_m_s2,
                    improvement,
                    m.comfort_class,
                    m.seat_vdv_m_s175,
                    1e3 * m.travel_rms_m,
                    1e3 * m.travel_peak_m,
                    m.on_stops_share.map_or("  - ".into(), |s| format!("{:4.1} %", 100.0 * s)),
                    m.dlc_rms,
                    100.0 * m.off_road_share,
                    1e-3 * m.force_rms_n,
                    1e-3 * m.force_peak_n,
                    m.power_mean_w,
                    m.power_peak_w,
                    100.0 * m.regenerative_share,
                    100.0 * m.saturated_share,
                ));
            }
            if law.name != "passive" {
                out.push(format!(
                    "  {:<10} twin vs linear (closed loop) {:.2e} of the peak; inherited error (linear - unilateral a_w improvement) {:+.3}",
                    law.name, law.closed_loop_error, law.inherited_error
                ));
            }
            for line in &law.design {
                out.push(format!("    {line}"));
            }
            if let Some(p) = &law.poles {
                out.push(format!(
                    "    closed-loop poles, design | identified in the linear model's free response | the twin's (largest relative distance {:.2e} | {:.2e}):",
                    p.linear_error, p.twin_error
                ));
                let show = |l: &nalgebra::Complex<f64>| format!("{:9.3} {:+9.3}i", l.re, l.im);
                for k in 0..p.design.len() {
                    out.push(format!(
                        "      {} | {} | {}",
                        show(&p.design[k]),
                        show(&p.linear[k]),
                        show(&p.twin[k])
                    ));
                }
            }
        }
        out
    }

    /// The study as JSON.
    pub fn json(&self) -> serde_json::Value {
        use serde_json::json;
        json!({
            "case": self.case,
            "window_start_s": self.window_start_s,
            "control_dt_s": self.control_dt_s,
            "force_limit_n": if self.force_limit_n.is_finite() { Some(self.force_limit_n) } else { None },
            "lag_s": self.lag_s,
            "actuator": if self.parallel_to_tire { "parallel_to_tire" } else { "corner_to_wheel" },
            "laws": self.laws.iter().map(|l| json!({
                "name": l.name,
                "closed_loop_error_over_peak": l.closed_loop_error,
                "inherited_error": l.inherited_error,
                "travel_ratio": l.travel_ratio,
                "design": l.design,
                "poles": l.poles.as_ref().map(|p| json!({
                    "design": p.design.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>(),
                    "linear": p.linear.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>(),
                    "twin": p.twin.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>(),
                    "linear_error": p.linear_error,
                    "twin_error": p.twin_error,
                })),
                "models": ControlModel::ALL.iter().enumerate().map(|(k, model)| {
                    let m = &l.metrics[k];
                    json!({
                        "model": model.name(),
                        "seat_aw_m_s2": m.seat_aw_m_s2,
                        "seat_aw_improvement": l.aw_improvement[k],
                        "seat_aw_axes_m_s2": m.seat_aw_axes_m_s2,
                        "seat_vdv_m_s175": m.seat_vdv_m_s175,
                        "comfort_class": m.comfort_class,
                        "travel_rms_m": m.travel_rms_m,
                        "travel_improvement": l.travel_improvement[k],
                        "travel_peak_m": m.travel_peak_m,
                        "on_stops_share": m.on_stops_share,
                        "dlc_rms": m.dlc_rms,
                        "dlc_improvement": l.dlc_improvement[k],
                        "off_road_share": m.off_road_share,
                        "force_rms_n": m.force_rms_n,
                        "force_peak_n": m.force_peak_n,
                        "power_mean_w": m.power_mean_w,
                        "power_peak_w": m.power_peak_w,
                        "regenerative_share": m.regenerative_share,
                        "saturated_share": m.saturated_share,
                    })
                }).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })
    }
}
