//! From the runs of a scenario to its rows: each quantity of its `outputs`, analytic beside twin, with
//! the scenario's checks applied.

mod crests;
mod spread;
mod verdict;

use ridecheck_machine::{Coord, HopPattern, Side, Trace, Wheel, WheelSample};
use ridecheck_model::crest::Signal;
use ridecheck_record::{Model, Quantity, QuantityGroup, SweepParameter};

use self::crests::{AnalyticCrests, signed_peak, twin_extremes};
use self::spread::{peak_gain_spread, record_s, rms_spread, seat_aw_spread};
pub use self::verdict::{Spread, Verdict};
use crate::compare::{dlc, history_error, over_peak, relative_error, rms};
use crate::identify::nearest_pulsation;
use crate::run::CaseResult;
use crate::scenario::{CheckSpec, ErrorKind, Scenario};
use crate::spectral::Channel;

/// One reported quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The quantity (`p_heave_rad_s`, `max_error_over_peak`, ...).
    pub quantity: Quantity,
    /// SI unit (`rad/s`, `m`, `1` for ratios): [`Quantity::unit`].
    pub unit: &'static str,
    /// The coordinate, for per-coordinate quantities.
    pub coordinate: Option<Coord>,
    /// The tire, for per-tire quantities.
    pub tire: Option<Wheel>,
    /// The case (sibling scenario), for multi-case scenarios.
    pub case: Option<String>,
    /// The swept parameter and its value.
    pub parameter: Option<(SweepParameter, f64)>,
    /// The analytic model's value (for error metrics: the analytic peak or rms they are relative to).
    pub analytic: f64,
    /// The twin's value, when the twin ran and the quantity could be measured.
    pub twin: Option<f64>,
    /// For quantities that are errors already (max_error_over_peak, nrms_error), the error.
    pub metric_error: Option<f64>,
    /// The paper's value: printed eq. (7) for pulsations, the `[reference]` of the file otherwise.
    pub paper: Option<f64>,
    /// Times of the analytic and twin peaks, s, for peak quantities.
    pub at_s: Option<(f64, Option<f64>)>,
    /// The check, when the scenario has one for this row.
    pub verdict: Option<Verdict>,
    /// Whether the twin ran for this row (false for analytic-only sweep points).
    pub twin_ran: bool,
    /// For a quantity that compares one random record with an expectation, its expected spread
    /// (the tolerance of a statistical check).
    pub spread: Option<Spread>,
}

impl Row {
    fn new(quantity: Quantity, analytic: f64, twin: Option<f64>) -> Row {
        Row {
            quantity,
            unit: quantity.unit(),
            coordinate: None,
            tire: None,
            case: None,
            parameter: None,
            analytic,
            twin,
            metric_error: None,
            paper: None,
            at_s: None,
            verdict: None,
            twin_ran: true,
            spread: None,
        }
    }

    /// The error shown when no check says otherwise: the metric, or the relative error.
    pub fn default_error(&self) -> Option<f64> {
        self.metric_error
            .or_else(|| self.twin.map(|t| relative_error(self.analytic, t)))
    }

    /// The quantity with its qualifiers: `max_error_over_peak (heave)`, `peak_z_m`.
    pub fn label(&self) -> String {
        let q = self.qualifier();
        if q.is_empty() {
            self.quantity.name().to_string()
        } else {
            format!("{} ({q})", self.quantity)
        }
    }

    /// Whether the row failed its check.
    pub fn failed(&self) -> bool {
        self.verdict.as_ref().is_some_and(|v| !v.pass)
    }

    /// A short label of the row's qualifiers: coordinate, tire, case, parameter.
    pub fn qualifier(&self) -> String {
        let mut parts = Vec::new();
        if let Some(c) = &self.case {
            parts.push(c.clone());
        }
        if let Some(c) = self.coordinate {
            parts.push(c.name().to_string());
        }
        if let Some(w) = self.tire {
            parts.push(w.name().to_string());
        }
        if let Some((p, v)) = &self.parameter {
            parts.push(format!("{p}={v}"));
        }
        parts.join(" ")
    }
}

/// The rows of a scenario from its case results, checks applied.
pub fn evaluate(scenario: &Scenario, results: &[CaseResult]) -> Vec<Row> {
    let mut rows = Vec::new();
    for r in results {
        let before = rows.len();
        case_rows(scenario, r, &mut rows);
        for row in &mut rows[before..] {
            row.case = r.case.case.clone();
            row.parameter = r.case.parameter;
            row.twin_ran = r.twin.is_some();
        }
        control_rows(scenario, r, &mut rows);
    }
    sweep_rows(scenario, results, &mut rows);
    // The section-4 readings the scenario asks for (computed once, kept by the scenario).
    if !scenario.readings.is_empty() {
        scenario.readings.tables(&scenario.machine);
    }
    for row in &mut rows {
        if let Some((_, v)) = scenario.reference.iter().find(|(q, _)| *q == row.quantity) {
            row.paper = Some(*v);
        }
        apply_checks(&scenario.checks, row);
    }
    rows
}

/// The closed-loop rows of a `[controller]`: per law (the row's `case`), the linear model against
/// the twin with linear tires.
fn control_rows(scenario: &Scenario, r: &CaseResult, rows: &mut Vec<Row>) {
    let Some(study) = &r.control else {
        return;
    };
    let (linear, twin) = (
        ridecheck_record::Model::Analytic as usize,
        ridecheck_record::Model::Twin as usize,
    );
    for law in &study.laws {
        let mut add = |mut row: Row| {
            row.case = Some(law.name.to_string());
            rows.push(row);
        };
        if scenario.wants(Quantity::ClosedLoopErrorOverPeak) {
            let mut row = Row::new(Quantity::ClosedLoopErrorOverPeak, 0.0, Some(law.closed_loop_error));
            row.metric_error = Some(law.closed_loop_error);
            add(row);
        }
        if scenario.wants(Quantity::ClosedLoopSeatAw) {
            add(Row::new(
                Quantity::ClosedLoopSeatAw,
                law.metrics[linear].seat_aw_m_s2,
                Some(law.metrics[twin].seat_aw_m_s2),
            ));
        }
        if let (true, Some(p)) = (scenario.wants(Quantity::LqrPoleError), &law.poles) {
            let mut row = Row::new(Quantity::LqrPoleError, p.linear_error, Some(p.twin_error));
            row.metric_error = Some(p.twin_error);
            add(row);
        }
        if scenario.wants(Quantity::ClosedLoopPower) && law.name != "passive" {
            add(Row::new(
                Quantity::ClosedLoopPower,
                law.metrics[linear].power_mean_w,
                Some(law.metrics[twin].power_mean_w),
            ));
        }
    }
}

fn apply_checks(checks: &[CheckSpec], row: &mut Row) {
    let Some(check) = checks.iter().find(|c| {
        c.quantity == row.quantity
            && (c.coordinates.is_empty() || row.coordinate.is_some_and(|rc| c.coordinates.contains(&rc)))
    }) else {
        return;
    };
    let error = match (row.metric_error, row.twin, check.error) {
        // The z-score of the record: how many of its expected standard deviations the twin lies
        // from the expectation; no spread known (or a non-finite one) is no pass.
        (_, Some(t), ErrorKind::Statistical) => row.spread.as_ref().map(|s| {
            let z = ((t / row.analytic - 1.0) - s.bias).abs() / s.sigma;
            if z.is_finite() { z } else { f64::INFINITY }
        }),
        (Some(e), _, _) => Some(e),
        (None, Some(t), ErrorKind::Relative) => Some(relative_error(row.analytic, t)),
        (None, Some(t), ErrorKind::Absolute) => Some((t - row.analytic).abs()),
        (None, None, _) => None,
    };
    // A point the twin did not run at (analytic-only sweep values) is not checked; a twin value
    // that could not be measured fails.
    if row.twin.is_none() && row.metric_error.is_none() && !row.twin_ran {
        return;
    }
    let error = error.unwrap_or(f64::INFINITY);
    let values: Vec<f64> = [Some(row.analytic), row.twin, row.metric_error]
        .into_iter()
        .flatten()
        .collect();
    row.verdict = Some(Verdict::judge(
        error,
        check,
        &values,
        row.analytic,
        row.metric_error.is_some(),
        row.spread.clone(),
    ));
}

/// The peak of a coordinate: z, th1 or th2.
fn peak_of(c: Coord) -> Quantity {
    match c {
        Coord::Heave => Quantity::PeakZ,
        Coord::Pitch => Quantity::PeakPitch,
        Coord::Roll => Quantity::PeakRoll,
    }
}

fn case_rows(scenario: &Scenario, r: &CaseResult, rows: &mut Vec<Row>) {
    let twin_trace = r.twin.as_ref().map(|t| &t.trace);
    // Modes (eq. 7-8 and the damped state matrix; the twin's from its free response).
    let ident = r.identified.as_ref().and_then(|i| i.as_ref().ok());
    for c in Coord::ALL {
        let i = c.index();
        let d = r.modes.damped[i];
        let tw = ident.map(|m| m[i]);
        if scenario.wants(Quantity::Pulsation(c)) {
            // The undamped p of eq. (8) against the twin's |lambda|: equal when C is proportional to
            // K, as it is for four identical tires (C = (c/k) K). The twin's mode is the identified
            // one nearest to this p.
            let p = r.modes.undamped[i].p_rad_s;
            let twin = ident.and_then(|m| nearest_pulsation(m, p));
            let mut row = Row::new(Quantity::Pulsation(c), p, twin);
            // The printed eq. (7) is the paper's 3-DOF machine: no value for one with a suspension.
            if r.wheel_modes.is_none() {
                row.paper = Some(r.printed_modes.undamped[i].p_rad_s);
            }
            rows.push(row);
        }
        if scenario.wants(Quantity::DampedPulsation(c)) {
            rows.push(Row::new(
                Quantity::DampedPulsation(c),
                d.omega_d_rad_s,
                tw.map(|m| m.omega_d_rad_s),
            ));
        }
        if scenario.wants(Quantity::DampingRatio(c)) {
            rows.push(Row::new(Quantity::DampingRatio(c), d.zeta, tw.map(|m| m.zeta)));
        }
    }
    let a = &r.analytic;
    let t = &a.t_s;
    let crests = AnalyticCrests::new(r);
    let twin_crests = r.twin.as_ref().map(|tw| &tw.crests);
    // Time histories, per coordinate.
    let wants_max = scenario.wants(Quantity::MaxErrorOverPeak);
    let wants_nrms = scenario.wants(Quantity::NrmsError);
    for c in Coord::ALL {
        let i = c.index();
        let wants_peak = scenario.wants(peak_of(c));
        if !(wants_max || wants_nrms || wants_peak) {
            continue;
        }
        let signal = Signal::Coordinate(c);
        let xa = a.q_series(i);
        let xb = twin_trace.map(|tr| tr.q_series(i));
        let ea = crests.extremes(signal);
        let eb = twin_crests.map(|tc| twin_extremes(tc, signal));
        if (wants_max || wants_nrms)
            && let (Some(xb), Some(eb)) = (&xb, &eb)
        {
            let e = history_error(t, &xa, xb);
            if wants_max {
                // The largest sampled error over the continuous peak |q| of the analytic model.
                let mut row = Row::new(Quantity::MaxErrorOverPeak, ea.abs_peak(), Some(eb.abs_peak()));
                row.coordinate = Some(c);
                row.metric_error = Some(over_peak(e.max_abs_error, ea.abs_peak()));
                row.at_s = Some((e.t_max_error_s, Some(e.t_max_error_s)));
                rows.push(row);
            }
            if wants_nrms {
                let mut row = Row::new(Quantity::NrmsError, rms(&xa), Some(rms(xb)));
                row.coordinate = Some(c);
                row.metric_error = Some(e.nrms_error);
                rows.push(row);
            }
        }
        if wants_peak {
            let (side, pa) = signed_peak(&ea);
            let pb = eb.map(|e| e.on(side));
            let mut row = Row::new(peak_of(c), pa.value, pb.map(|p| p.value));
            row.at_s = Some((pa.t_s, pb.map(|p| p.t_s)));
            rows.push(row);
        }
    }
    // Vertical acceleration of the centre of mass (Fig. 5).
    let acc = |tr: &Trace| tr.qdd.iter().map(|q| q[0]).collect::<Vec<f64>>();
    if scenario.wants(Quantity::PeakAccel) {
        let signal = Signal::Acceleration(Coord::Heave);
        let (side, pa) = signed_peak(&crests.extremes(signal));
        let pb = twin_crests.map(|tc| twin_extremes(tc, signal).on(side));
        let mut row = Row::new(Quantity::PeakAccel, pa.value, pb.map(|p| p.value));
        row.at_s = Some((pa.t_s, pb.map(|p| p.t_s)));
        rows.push(row);
    }
    if scenario.wants(Quantity::RmsAccel) {
        rows.push(Row::new(
            Quantity::RmsAccel,
            rms(&acc(a)),
            twin_trace.map(|tr| rms(&acc(tr))),
        ));
    }
    for c in Coord::ALL {
        if scenario.wants(Quantity::RmsQ(c)) {
            let i = c.index();
            rows.push(with_coordinate(
                Row::new(
                    Quantity::RmsQ(c),
                    rms(&a.q_series(i)),
                    twin_trace.map(|tr| rms(&tr.q_series(i))),
                ),
                c,
            ));
        }
    }
    spectral_rows(scenario, r, rows);
    comfort_rows(scenario, r, rows);
    wheel_rows(scenario, r, rows);
    // Dynamic load coefficient per tire (eq. 9): the peak total force (continuous) over the static
    // load, and the RMS dynamic force over it (on the samples).
    for w in Wheel::ALL {
        let i = w.index();
        let signal = Signal::TireForce(w);
        if scenario.wants(Quantity::PeakDlc) {
            let da = crests.on(signal, Side::Max);
            let db = twin_crests.map(|tc| twin_extremes(tc, signal).max);
            let g_a = a.static_load_n[i];
            let g_b = twin_trace.map_or(g_a, |tr| tr.static_load_n[i]);
            let mut row = Row::new(Quantity::PeakDlc, da.value / g_a, db.map(|d| d.value / g_b));
            row.tire = Some(w);
            row.at_s = Some((da.t_s, db.map(|d| d.t_s)));
            rows.push(row);
        }
        if scenario.wants(Quantity::RmsDlc) {
            let f = |tr: &Trace| tr.tire_force_n.iter().map(|f| f[i]).collect::<Vec<f64>>();
            let da = dlc(t, &f(a), a.static_load_n[i]);
            let db = twin_trace.map(|tr| dlc(&tr.t_s, &f(tr), tr.static_load_n[i]));
            let mut row = Row::new(Quantity::RmsDlc, da.rms_dynamic, db.map(|d| d.rms_dynamic));
            row.tire = Some(w);
            rows.push(row);
        }
    }
}

/// The rows of the wheels of a machine with an axle suspension (`docs/seven-dof.md`): the wheel-hop
/// modes (|lambda| and damping ratio, the twin's identified with its body modes), the largest error
/// of a wheel's height over its peak, and the suspension travel per wheel (peak |s| and RMS).
fn wheel_rows(scenario: &Scenario, r: &CaseResult, rows: &mut Vec<Row>) {
    if let Some(seven) = &r.wheel_modes {
        for (k, pattern) in HopPattern::ALL.into_iter().enumerate() {
            let d = seven.damped_hop[k];
            let tw = r.identified_hop.map(|m| m[k]);
            if scenario.wants(Quantity::HopPulsation(pattern)) {
                rows.push(Row::new(
                    Quantity::HopPulsation(pattern),
                    d.omega_n_rad_s,
                    tw.map(|m| m.omega_n_rad_s),
                ));
            }
            if scenario.wants(Quantity::HopDampingRatio(pattern)) {
                rows.push(Row::new(Quantity::HopDampingRatio(pattern), d.zeta, tw.map(|m| m.zeta)));
            }
        }
    }
    let a = &r.analytic;
    if !a.has_wheels() {
        return;
    }
    let twin = r.twin.as_ref().map(|t| &t.trace).filter(|t| t.has_wheels());
    let series = |tr: &Trace, f: &dyn Fn(&WheelSample) -> f64| tr.wheels.iter().map(f).collect::<Vec<f64>>();
    if scenario.wants(Quantity::WheelErrorOverPeak)
        && let Some(tb) = twin
    {
        // The wheel whose height the twin misses most, relative to its own analytic peak.
        let mut worst: Option<Row> = None;
        for w in Wheel::ALL {
            let i = w.index();
            let za = series(a, &|s| s.z_m[i]);
            let zb = series(tb, &|s| s.z_m[i]);
            let peak = za.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            if peak == 0.0 {
                continue;
            }
            let e = history_error(&a.t_s, &za, &zb);
            let mut row = Row::new(
                Quantity::WheelErrorOverPeak,
                peak,
                Some(zb.iter().fold(0.0_f64, |m, x| m.max(x.abs()))),
            );
            row.tire = Some(w);
            row.metric_error = Some(over_peak(e.max_abs_error, peak));
            row.at_s = Some((e.t_max_error_s, Some(e.t_max_error_s)));
            if worst.as_ref().is_none_or(|b| b.metric_error < row.metric_error) {
                worst = Some(row);
            }
        }
        rows.extend(worst);
    }
    for w in Wheel::ALL {
        let i = w.index();
        let travel = |tr: &Trace| series(tr, &|s| s.travel_m[i]);
        if scenario.wants(Quantity::PeakTravel) {
            let peak = |x: Vec<f64>| x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let mut row = Row::new(Quantity::PeakTravel, peak(travel(a)), twin.map(|tb| peak(travel(tb))));
            row.tire = Some(w);
            rows.push(row);
        }
        if scenario.wants(Quantity::RmsTravel) {
            let mut row = Row::new(Quantity::RmsTravel, rms(&travel(a)), twin.map(|tb| rms(&travel(tb))));
            row.tire = Some(w);
            rows.push(row);
        }
    }
}

fn with_coordinate(mut row: Row, c: Coord) -> Row {
    row.coordinate = Some(c);
    row
}

/// The rows of the frequency domain ([`crate::spectral`]): the road's self-check, the RMS of the
/// analytic model's output PSDs against the twin's time RMS, and the twin's frequency response
/// (resonance, peak gain, notch, coherence) against the analytic one.
fn spectral_rows(scenario: &Scenario, r: &CaseResult, rows: &mut Vec<Row>) {
    let Some(s) = &r.spectral else {
        return;
    };
    let wanted: Vec<Quantity> = scenario
        .outputs
        .iter()
        .copied()
        .filter(|q| matches!(q.group(), QuantityGroup::Road | QuantityGroup::Spectral))
        .collect();
    for q in wanted {
        match q {
            Quantity::RoadPsdError | Quantity::RoadVarianceError => {
                if let Some(road) = &s.road {
                    let error = if q == Quantity::RoadPsdError {
                        road.psd_error
                    } else {
                        road.variance_error()
                    };
                    // A check of the road alone: the analytic column holds the ideal error, 0.
                    let mut row = Row::new(q, 0.0, None);
                    row.metric_error = Some(error);
                    rows.push(row);
                }
            }
            Quantity::PsdRmsAccel | Quantity::PsdRmsPitch | Quantity::PsdRmsRoll => {
                let channel = match q {
                    Quantity::PsdRmsAccel => Channel::Accel,
                    Quantity::PsdRmsPitch => Channel::Pitch,
                    _ => Channel::Roll,
                };
                if let Some(p) = s.psd.iter().find(|p| p.channel == channel) {
                    let mut row = Row::new(q, p.psd_rms, p.time_rms.1);
                    row.spread = Some(rms_spread(p.statistical_bandwidth_hz, record_s(s)));
                    rows.push(row);
                }
            }
            Quantity::PsdSeatAw => {
                let expected = crate::comfort::expected_vtv(s);
                let twin = r
                    .comfort
                    .as_ref()
                    .and_then(|c| c.of(Model::Twin))
                    .map(|t| t.vtv_comfort_m_s2);
                if let Some(e) = expected {
                    let mut row = Row::new(q, e, twin);
                    row.spread = Some(seat_aw_spread(s));
                    rows.push(row);
                }
            }
            Quantity::PsdRmsDlc => {
                for p in &s.psd {
                    if let Channel::Dlc(w) = p.channel {
                        let mut row = Row::new(q, p.psd_rms, p.time_rms.1);
                        row.tire = Some(w);
                        row.spread = Some(rms_spread(p.statistical_bandwidth_hz, record_s(s)));
                        rows.push(row);
                    }
                }
            }
            Quantity::Resonance(c) | Quantity::PeakGain(c) | Quantity::Notch(c) | Quantity::Coherence(c) => {
                let Some(f) = s.frf.iter().find(|f| f.coord == c) else {
                    continue;
                };
                let row = match q {
                    Quantity::Resonance(_) => Row::new(q, f.resonance.0, f.twin_resonance.map(|p| p.0)),
                    Quantity::PeakGain(_) => {
                        let mut row = Row::new(q, f.resonance.1, f.twin_resonance.map(|p| p.1));
                        row.spread = Some(peak_gain_spread(f, s));
                        row
                    }
                    Quantity::Notch(_) => match f.notch_hz {
                        Some(n) => Row::new(q, n, f.twin_notch_hz),
                        None => continue,
                    },
                    // A linear model's coherence is 1.
                    _ => Row::new(q, 1.0, f.twin_coherence_min),
                };
                rows.push(with_coordinate(row, c));
            }
            _ => {}
        }
    }
}

/// The rows of the comfort at the seat ([`crate::comfort`]): the twin's ISO 2631-1 figures
/// against the analytic model's.
fn comfort_rows(scenario: &Scenario, r: &CaseResult, rows: &mut Vec<Row>) {
    let Some(c) = &r.comfort else {
        return;
    };
    let Some(a) = c.of(Model::Analytic) else {
        return;
    };
    let b = c.of(Model::Twin);
    for q in [Quantity::SeatAw, Quantity::SeatVdv, Quantity::SeatMtvv] {
        if !scenario.wants(q) {
            continue;
        }
        let value = |s: &ridecheck_signal::SeatComfort| match q {
            Quantity::SeatAw => s.vtv_comfort_m_s2,
            Quantity::SeatVdv => crate::comfort::governing_vdv(s).1,
            _ => crate::comfort::largest_mtvv(s),
        };
        rows.push(Row::new(q, value(a), b.map(value)));
    }
}

/// d(ln p)/d(ln k) of each mode over a stiffness sweep (Fig. 3): the secant between the lowest and
/// highest stiffness at which the twin ran, for both models (p ~ sqrt(k) gives 1/2).
fn sweep_rows(scenario: &Scenario, results: &[CaseResult], rows: &mut Vec<Row>) {
    let twin_points: Vec<&CaseResult> = results.iter().filter(|r| r.twin.is_some()).collect();
    let (Some(lo), Some(hi)) = (twin_points.first(), twin_points.last()) else {
        return;
    };
    let k = |r: &CaseResult| r.case.machine.k_n_m;
    if lo.case.machine.k_n_m == hi.case.machine.k_n_m {
        return;
    }
    let dlnk = (k(hi) / k(lo)).ln();
    for c in Coord::ALL {
        let i = c.index();
        if !scenario.wants(Quantity::Sensitivity(c)) {
            continue;
        }
        let pa = |r: &CaseResult| r.modes.undamped[i].p_rad_s;
        // The twin's p at a sweep point: the identified mode nearest to the analytic p, as the
        // pulsation rows take it.
        let pt = |r: &CaseResult| {
            r.identified
                .as_ref()
                .and_then(|x| x.as_ref().ok())
                .and_then(|m| nearest_pulsation(m, pa(r)))
        };
        let analytic = (pa(hi) / pa(lo)).ln() / dlnk;
        let twin = match (pt(lo), pt(hi)) {
            (Some(a), Some(b)) => Some((b / a).ln() / dlnk),
            _ => None,
        };
        let mut row = Row::new(Quantity::Sensitivity(c), analytic, twin);
        // A summary of the sweep, not a point of it: named by its range rather than a parameter.
        row.case = Some(format!("{} {}..{}", SweepParameter::TireStiffness.key(), k(lo), k(hi)));
        rows.push(row);
    }
}

#[cfg(test)]
mod tests;
