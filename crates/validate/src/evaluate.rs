//! From the runs of a scenario to its rows: each quantity of its `outputs`, analytic beside twin, with
//! the scenario's checks applied.

use ridecheck_machine::{Coord, Wheel};

use crate::compare::{dlc, history_error, peak, peak_like, relative_error, rms};
use crate::run::CaseResult;
use crate::scenario::{CheckSpec, ErrorKind, Scenario};

/// A check applied to a row.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// The error as the check measures it.
    pub error: f64,
    /// Relative or absolute.
    pub error_kind: ErrorKind,
    /// Largest error that passes.
    pub tolerance: f64,
    /// Why this tolerance.
    pub why: String,
    /// error <= tolerance.
    pub pass: bool,
}

/// One reported quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Quantity name (`p_heave_rad_s`, `max_error_over_peak`, ...).
    pub quantity: String,
    /// SI unit (`rad/s`, `m`, `1` for ratios).
    pub unit: &'static str,
    /// The coordinate, for per-coordinate quantities.
    pub coordinate: Option<Coord>,
    /// The tire, for per-tire quantities.
    pub tire: Option<Wheel>,
    /// The case (sibling scenario), for multi-case scenarios.
    pub case: Option<String>,
    /// The swept parameter and its value.
    pub parameter: Option<(String, f64)>,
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
}

impl Row {
    fn new(quantity: &str, unit: &'static str, analytic: f64, twin: Option<f64>) -> Row {
        Row {
            quantity: quantity.to_string(),
            unit,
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
            self.quantity.clone()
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

fn mode_label(i: usize) -> &'static str {
    Coord::ALL[i].name()
}

/// The rows of a scenario from its case results, checks applied.
pub fn evaluate(scenario: &Scenario, results: &[CaseResult]) -> Vec<Row> {
    let mut rows = Vec::new();
    for r in results {
        let before = rows.len();
        case_rows(scenario, r, &mut rows);
        for row in &mut rows[before..] {
            row.case = r.case.case.clone();
            row.parameter = r.case.parameter.clone();
            row.twin_ran = r.twin.is_some();
        }
    }
    sweep_rows(scenario, results, &mut rows);
    for row in &mut rows {
        if let Some((_, v)) = scenario.reference.iter().find(|(q, _)| *q == row.quantity) {
            row.paper = Some(*v);
        }
        apply_checks(&scenario.checks, row);
    }
    rows
}

fn apply_checks(checks: &[CheckSpec], row: &mut Row) {
    let Some(check) = checks.iter().find(|c| {
        c.quantity == row.quantity
            && (c.coordinates.is_empty() || row.coordinate.is_some_and(|rc| c.coordinates.contains(&rc)))
    }) else {
        return;
    };
    let error = match (row.metric_error, row.twin, check.error) {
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
    row.verdict = Some(Verdict {
        error,
        error_kind: check.error,
        tolerance: check.tolerance,
        why: check.why.clone(),
        pass: error <= check.tolerance,
    });
}

fn case_rows(scenario: &Scenario, r: &CaseResult, rows: &mut Vec<Row>) {
    let twin_trace = r.twin.as_ref().map(|t| &t.trace);
    // Modes (eq. 7-8 and the damped state matrix; the twin's from its free response).
    let ident = r.identified.as_ref().and_then(|i| i.as_ref().ok());
    for i in 0..3 {
        let name = mode_label(i);
        let d = r.modes.damped[i];
        let tw = ident.map(|m| m[i]);
        let q = format!("p_{name}_rad_s");
        if scenario.wants(&q) {
            // The undamped p of eq. (8) against the twin's |lambda|: equal when C is proportional to
            // K, as it is for four identical tires (C = (c/k) K). The twin's mode is the identified
            // one nearest to this p (the labels of the undamped and damped modes may differ when
            // l1 != l2 mixes heave and pitch).
            let p = r.modes.undamped[i].p_rad_s;
            let twin = ident.and_then(|m| {
                m.iter()
                    .map(|x| x.omega_n_rad_s)
                    .min_by(|a, b| (a / p).ln().abs().total_cmp(&(b / p).ln().abs()))
            });
            let mut row = Row::new(&q, "rad/s", p, twin);
            row.paper = Some(r.printed_modes.undamped[i].p_rad_s);
            rows.push(row);
        }
        let q = format!("pd_{name}_rad_s");
        if scenario.wants(&q) {
            rows.push(Row::new(&q, "rad/s", d.omega_d_rad_s, tw.map(|m| m.omega_d_rad_s)));
        }
        let q = format!("zeta_{name}");
        if scenario.wants(&q) {
            rows.push(Row::new(&q, "1", d.zeta, tw.map(|m| m.zeta)));
        }
    }
    let a = &r.analytic;
    let t = &a.t_s;
    // Time histories, per coordinate.
    for c in Coord::ALL {
        let i = c.index();
        let xa = a.q_series(i);
        let xb = twin_trace.map(|tr| tr.q_series(i));
        if (scenario.wants("max_error_over_peak") || scenario.wants("nrms_error"))
            && let Some(xb) = &xb
        {
            {
                let e = history_error(t, &xa, xb);
                if scenario.wants("max_error_over_peak") {
                    let mut row = Row::new("max_error_over_peak", "1", e.reference_peak, Some(e.other_peak));
                    row.coordinate = Some(c);
                    row.metric_error = Some(e.max_error_over_peak);
                    row.at_s = Some((e.t_max_error_s, Some(e.t_max_error_s)));
                    rows.push(row);
                }
                if scenario.wants("nrms_error") {
                    let mut row = Row::new("nrms_error", "1", rms(&xa), Some(rms(xb)));
                    row.coordinate = Some(c);
                    row.metric_error = Some(e.nrms_error);
                    rows.push(row);
                }
            }
        }
        let q = match c {
            Coord::Heave => "peak_z_m",
            Coord::Pitch => "peak_pitch_rad",
            Coord::Roll => "peak_roll_rad",
        };
        if scenario.wants(q) {
            let pa = peak(t, &xa);
            let pb = xb.as_ref().map(|xb| peak_like(pa, &twin_trace.expect("twin").t_s, xb));
            let mut row = Row::new(q, c.unit(), pa.value, pb.map(|p| p.value));
            row.at_s = Some((pa.t_s, pb.map(|p| p.t_s)));
            rows.push(row);
        }
    }
    // Vertical acceleration of the centre of mass (Fig. 5).
    let acc = |tr: &ridecheck_machine::Trace| tr.qdd.iter().map(|q| q[0]).collect::<Vec<f64>>();
    if scenario.wants("peak_accel_m_s2") {
        let pa = peak(t, &acc(a));
        let pb = twin_trace.map(|tr| peak_like(pa, &tr.t_s, &acc(tr)));
        let mut row = Row::new("peak_accel_m_s2", "m/s^2", pa.value, pb.map(|p| p.value));
        row.at_s = Some((pa.t_s, pb.map(|p| p.t_s)));
        rows.push(row);
    }
    if scenario.wants("rms_accel_m_s2") {
        rows.push(Row::new(
            "rms_accel_m_s2",
            "m/s^2",
            rms(&acc(a)),
            twin_trace.map(|tr| rms(&acc(tr))),
        ));
    }
    // Dynamic load coefficient per tire (eq. 9).
    for w in Wheel::ALL {
        let i = w.index();
        let f = |tr: &ridecheck_machine::Trace| tr.tire_force_n.iter().map(|f| f[i]).collect::<Vec<f64>>();
        let da = dlc(t, &f(a), a.static_load_n[i]);
        let db = twin_trace.map(|tr| dlc(&tr.t_s, &f(tr), tr.static_load_n[i]));
        if scenario.wants("peak_dlc") {
            let mut row = Row::new("peak_dlc", "1", da.peak, db.map(|d| d.peak));
            row.tire = Some(w);
            row.at_s = Some((da.t_peak_s, db.map(|d| d.t_peak_s)));
            rows.push(row);
        }
        if scenario.wants("rms_dlc") {
            let mut row = Row::new("rms_dlc", "1", da.rms_dynamic, db.map(|d| d.rms_dynamic));
            row.tire = Some(w);
            rows.push(row);
        }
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
    for i in 0..3 {
        let q = format!("dlnp_dlnk_{}", mode_label(i));
        if !scenario.wants(&q) {
            continue;
        }
        let pa = |r: &CaseResult| r.modes.undamped[i].p_rad_s;
        let pt = |r: &CaseResult| {
            let p = pa(r);
            r.identified.as_ref().and_then(|x| x.as_ref().ok()).and_then(|m| {
                m.iter()
                    .map(|x| x.omega_n_rad_s)
                    .min_by(|a, b| (a / p).ln().abs().total_cmp(&(b / p).ln().abs()))
            })
        };
        let analytic = (pa(hi) / pa(lo)).ln() / dlnk;
        let twin = match (pt(lo), pt(hi)) {
            (Some(a), Some(b)) => Some((b / a).ln() / dlnk),
            _ => None,
        };
        let mut row = Row::new(&q, "1", analytic, twin);
        // A summary of the sweep, not a point of it: named by its range rather than a parameter.
        row.case = Some(format!("k_n_m {}..{}", k(lo), k(hi)));
        rows.push(row);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ScenarioReport;
    use crate::run::{CaseResult, RunOptions, identify_twin, twin_config};
    use ridecheck_machine::{HeightGrid, Scene, Trace};
    use ridecheck_model::{Matrices, Variant, modes, response};
    use ridecheck_twin::{FieldError, TwinRun};
    use std::path::Path;

    /// A stand-in twin: the exact response with every signal scaled by `1 + eps`, so that each
    /// relative error is eps by construction.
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
                let m = modes(&Matrices::new(&c.machine, Variant::Derived));
                let identified = s.wants_modes().then(|| identify_twin(&trace, dt, &m));
                CaseResult {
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
                    }),
                    identified,
                    assumptions: Vec::new(),
                    unilateral: None,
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

    #[test]
    fn scaled_twin_gives_the_scale_as_error() {
        let s = scenario("bump-front-axle");
        let results = fake_results(&s, 1e-3);
        let rows = evaluate(&s, &results);
        let row = rows
            .iter()
            .find(|r| r.quantity == "max_error_over_peak" && r.coordinate == Some(Coord::Heave))
            .unwrap();
        assert!((row.metric_error.unwrap() - 1e-3).abs() < 1e-12, "{row:?}");
        let accel = rows.iter().find(|r| r.quantity == "peak_accel_m_s2").unwrap();
        let v = accel.verdict.as_ref().unwrap();
        assert!((v.error - 1e-3).abs() < 1e-12);
        assert_eq!(v.pass, v.tolerance >= 1e-3);
        let report = ScenarioReport {
            scenario: s,
            results,
            rows,
        };
        let text = crate::report::terminal(&report);
        println!("{text}");
        assert!(text.contains("peak_accel_m_s2"));
    }

    #[test]
    fn a_large_error_fails_the_check() {
        let s = scenario("free-damped");
        let results = fake_results(&s, 0.1);
        let rows = evaluate(&s, &results);
        let failed: Vec<&Row> = rows.iter().filter(|r| r.failed()).collect();
        assert!(failed.iter().any(|r| r.quantity == "max_error_over_peak"));
        // The modes of a scaled response are the same modes: those checks pass.
        assert!(
            rows.iter()
                .filter(|r| r.quantity.starts_with("p_"))
                .all(|r| !r.failed())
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
}
