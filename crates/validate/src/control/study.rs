//! A comparison of controllers from its runs: the metrics of each run over the analysis window,
//! each law's improvements over passive and its errors, the comparison table and its JSON.

use ridecheck_control::{ActuatorPower, ActuatorSettings};
use ridecheck_machine::Machine;

use super::{CLOSED_LOOP_MODELS, ControlRun, ControlSpec, PoleCheck, RUNAWAY_TRAVEL_RATIO, body_error_over_peak};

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
    /// Metrics per model ([`CLOSED_LOOP_MODELS`] order).
    pub metrics: [ControlMetrics; 3],
    /// 1 - a_w(law) / a_w(passive) per model: the improvement of the seat's vibration total value.
    pub aw_improvement: [f64; 3],
    /// 1 - travel_rms(law) / travel_rms(passive) per model.
    pub travel_improvement: [f64; 3],
    /// 1 - dlc_rms(law) / dlc_rms(passive) per model.
    pub dlc_improvement: [f64; 3],
    /// Largest |twin - linear| of the body corners' heights over the linear model's peak (linear
    /// tires in both, [`body_error_over_peak`]).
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

/// The controllers of a case compared.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlStudy {
    /// The case (a point of a `[road_sweep]`), if the scenario has several.
    pub case: Option<String>,
    /// Start of the analysis window, s.
    pub window_start_s: f64,
    /// The actuator's limit, lag and control period (the `[controller]`'s).
    pub actuator: ActuatorSettings,
    /// Whether the actuator acts in parallel with the tire (a machine without a suspension).
    pub parallel_to_tire: bool,
    /// Passive first, then each law compared.
    pub laws: Vec<LawResult>,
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
            actuator: spec.actuator,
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
            self.actuator.period_s * 1e3,
            if self.actuator.force_limit_n.is_finite() {
                format!("{:.0} N", self.actuator.force_limit_n)
            } else {
                "none".into()
            },
            self.actuator.lag_s * 1e3,
            self.window_start_s
        )];
        for law in &self.laws {
            for (k, model) in CLOSED_LOOP_MODELS.iter().enumerate() {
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
            "control_dt_s": self.actuator.period_s,
            "force_limit_n": if self.actuator.force_limit_n.is_finite() { Some(self.actuator.force_limit_n) } else { None },
            "lag_s": self.actuator.lag_s,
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
                "models": CLOSED_LOOP_MODELS.iter().enumerate().map(|(k, model)| {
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
