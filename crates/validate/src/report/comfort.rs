//! The comfort table of a scenario (ISO 2631-1 at the seat): one line per case and model, the
//! analytic model, the twin and the unilateral twin side by side ([`crate::comfort`]).

use ridecheck_signal::{EuVerdict, SeatComfort};
use serde_json::{Value, json};

use crate::ScenarioReport;
use crate::comfort::{ComfortAnalysis, governing_vdv, largest_mtvv};
use crate::format::num;

/// Headers of the comfort table.
pub const COMFORT_HEADERS: [&str; 13] = [
    "case",
    "model",
    "a_w x, y, z (m/s^2)",
    "a_v (m/s^2)",
    "a_v health (m/s^2)",
    "MTVV (m/s^2)",
    "VDV (m/s^1.75)",
    "crest",
    "MTVV/a_w, VDV/(a_w T^1/4)",
    "method",
    "comfort (Annex C)",
    "A(8) (m/s^2)",
    "VDV day (m/s^1.75)",
];

/// The name of a verdict against the Directive 2002/44/EC values.
pub fn verdict_name(v: EuVerdict) -> &'static str {
    match v {
        EuVerdict::BelowAction => "below action",
        EuVerdict::AboveAction => "above ACTION",
        EuVerdict::AboveLimit => "above LIMIT",
    }
}

/// The axis of the seat that the ratios and method are read on: the one with the largest a_w
/// (an axis without motion has no ratios).
fn main_axis(s: &SeatComfort) -> usize {
    (0..3)
        .max_by(|&i, &j| s.axes[i].a_w_m_s2.total_cmp(&s.axes[j].a_w_m_s2))
        .unwrap_or(2)
}

/// Share of the largest axis's a_w below which an axis does not decide the method: such an axis
/// adds less than 1% to a_v^2 (0.1^2), and its ratios measure its own noise (the tilt of a body
/// axis, the round-off of a motion that should be zero), not the ride.
pub const METHOD_AXIS_SHARE: f64 = 0.1;

/// The method ISO 2631-1 calls for: the basic (r.m.s.) method alone, or with the running r.m.s.
/// and the VDV (crest factor above 9, or a ratio above 1.5 or 1.75), on any axis whose a_w is at
/// least [`METHOD_AXIS_SHARE`] of the largest.
pub fn method(s: &SeatComfort) -> &'static str {
    let top = s.axes.iter().map(|a| a.a_w_m_s2).fold(0.0, f64::max);
    let moving = |a: &&ridecheck_signal::AxisComfort| a.a_w_m_s2 >= METHOD_AXIS_SHARE * top;
    if s.axes.iter().filter(moving).all(|a| a.basic_method_suffices) {
        "basic"
    } else {
        "basic + MTVV, VDV"
    }
}

/// The cells of one model's line.
fn cells(case: &str, model: &str, s: &SeatComfort) -> Vec<String> {
    let a = &s.axes;
    let m = &a[main_axis(s)];
    let (vdv_axis, vdv) = governing_vdv(s);
    let (a8, day) = match &s.exposure {
        Some(e) => (
            format!(
                "{} ({}, {})",
                num(e.a8_m_s2),
                e.a8_axis.name(),
                verdict_name(e.a8_verdict)
            ),
            format!(
                "{} ({}, {})",
                num(e.vdv_m_s175),
                e.vdv_axis.name(),
                verdict_name(e.vdv_verdict)
            ),
        ),
        None => ("-".to_string(), "-".to_string()),
    };
    vec![
        case.to_string(),
        model.to_string(),
        format!("{}, {}, {}", num(a[0].a_w_m_s2), num(a[1].a_w_m_s2), num(a[2].a_w_m_s2)),
        num(s.vtv_comfort_m_s2),
        num(s.vtv_health_m_s2),
        num(largest_mtvv(s)),
        format!("{} ({})", num(vdv), ["x", "y", "z"][vdv_axis]),
        num(m.crest_factor),
        format!("{:.2}, {:.2}", m.ratios.mtvv_over_aw, m.ratios.vdv_over_aw_t14),
        method(s).to_string(),
        s.comfort_reaction.to_string(),
        a8,
        day,
    ]
}

/// The lines of a scenario's comfort table, or `None` when no case has a road.
pub fn comfort_rows(r: &ScenarioReport) -> Option<Vec<Vec<String>>> {
    let mut rows = Vec::new();
    for c in &r.results {
        let Some(analysis) = &c.comfort else {
            continue;
        };
        let case = c.case.case.as_deref().unwrap_or("-");
        for m in &analysis.models {
            rows.push(cells(case, m.model.name(), &m.seat));
        }
        // On a random road, the analytic model's expectation from its weighted PSDs; on a
        // sinusoidal road its exact steady state.
        let expected = c
            .spectral
            .as_ref()
            .and_then(crate::comfort::expected_a_w)
            .map(|a| (a, "analytic (PSD)"));
        let steady =
            crate::comfort::steady_state_a_w(&c.case.machine, &c.case.terrain).map(|a| (a, "analytic (steady state)"));
        if let Some((a, label)) = expected.or(steady) {
            let av = a.iter().map(|v| v * v).sum::<f64>().sqrt();
            let h = ridecheck_signal::HEALTH_FACTORS;
            let health = ((h.kx * a[0]).powi(2) + (h.ky * a[1]).powi(2) + (h.kz * a[2]).powi(2)).sqrt();
            let mut line = vec![
                case.to_string(),
                label.to_string(),
                format!("{}, {}, {}", num(a[0]), num(a[1]), num(a[2])),
                num(av),
                num(health),
            ];
            line.extend(std::iter::repeat_n("-".to_string(), 5));
            line.push(crate::comfort::reaction(av).to_string());
            line.extend(std::iter::repeat_n("-".to_string(), 2));
            rows.push(line);
        }
    }
    (!rows.is_empty()).then_some(rows)
}

/// The comfort window of a scenario's first case with a comfort, in words: `8.85-10.00 s (rule)`.
pub fn comfort_window(r: &ScenarioReport) -> String {
    r.results
        .iter()
        .find_map(|c| c.comfort.as_ref())
        .map_or("-".to_string(), |w| {
            format!(
                "{}-{} s ({})",
                num(w.window_start_s),
                num(w.window_end_s),
                w.rule.describe()
            )
        })
}

/// The sentence under the table: the seat, the window, the factors and the exposure.
pub fn comfort_note(r: &ScenarioReport) -> String {
    let seat = &r.scenario.machine.seat;
    let exposure = match r.scenario.comfort_exposure_h {
        Some(h) => format!(
            "daily exposure {h} h (`[comfort] exposure_h`) against Directive 2002/44/EC: A(8) action 0.5, limit 1.15 m/s^2; VDV action 9.1, limit 21 m/s^1.75, on the governing axis with k = 1.4 on x and y"
        ),
        None => "no daily exposure given (`[comfort] exposure_h`)".to_string(),
    };
    format!(
        "ISO 2631-1 at the seat (x {} m, y {} m, z {} m from the centre of mass{}): Wd on x, y and Wk on z, applied exactly by FFT (on a random road, `analytic (PSD)` is the analytic model's expectation, the integral of its weighted output PSDs, free of the statistical error of one record; on a sinusoidal road, `analytic (steady state)` is its exact steady state from H(i w)); a_v with the comfort factors 1, 1, 1 and the health factors 1.4, 1.4, 1; MTVV over a running r.m.s. of 1 s; window {}; {exposure}.",
        seat.x_m,
        seat.y_m,
        seat.z_m,
        if r.scenario.machine.seat_from_file {
            ""
        } else {
            ", the default"
        },
        comfort_window(r),
    )
}

/// One model's comfort as JSON.
fn seat_json(s: &SeatComfort) -> Value {
    json!({
        "axes": s.axes.iter().zip(["x", "y", "z"]).map(|(a, name)| json!({
            "axis": name,
            "weighting": a.weighting.name(),
            "a_w_m_s2": a.a_w_m_s2,
            "mtvv_m_s2": a.mtvv_m_s2,
            "vdv_m_s175": a.vdv_m_s175,
            "crest_factor": a.crest_factor,
            "mtvv_over_a_w": a.ratios.mtvv_over_aw,
            "vdv_over_a_w_t14": a.ratios.vdv_over_aw_t14,
            "basic_method_suffices": a.basic_method_suffices,
        })).collect::<Vec<_>>(),
        "duration_s": s.duration_s,
        "vtv_comfort_m_s2": s.vtv_comfort_m_s2,
        "vtv_health_m_s2": s.vtv_health_m_s2,
        "comfort_reaction": s.comfort_reaction,
        "method": method(s),
        "exposure": s.exposure.as_ref().map(|e| json!({
            "exposure_h": e.exposure_h,
            "a8_m_s2": e.a8_m_s2,
            "a8_axis": e.a8_axis.name(),
            "a8_verdict": verdict_name(e.a8_verdict),
            "vdv_m_s175": e.vdv_m_s175,
            "vdv_axis": e.vdv_axis.name(),
            "vdv_verdict": verdict_name(e.vdv_verdict),
        })),
    })
}

/// A case's comfort as JSON: the window, one entry per model, on a random road the analytic
/// model's expected a_w per axis and vibration total value from its weighted PSDs, and on a
/// sinusoidal road its exact steady state.
pub fn comfort_json(
    c: &ComfortAnalysis,
    spectral: Option<&crate::spectral::SpectralAnalysis>,
    case: &crate::scenario::Case,
) -> Value {
    let expected = spectral.and_then(crate::comfort::expected_a_w);
    let steady = crate::comfort::steady_state_a_w(&case.machine, &case.terrain);
    json!({
        "steady_state_analytic": steady.map(|a| json!({
            "a_w_m_s2": a,
            "vtv_comfort_m_s2": a.iter().map(|v| v * v).sum::<f64>().sqrt(),
        })),
        "window_start_s": c.window_start_s,
        "window_end_s": c.window_end_s,
        "window_rule": c.rule.name(),
        "window": c.rule.describe(),
        "exposure_h": c.exposure_h,
        "expected_analytic": expected.map(|a| json!({
            "a_w_m_s2": a,
            "vtv_comfort_m_s2": a.iter().map(|v| v * v).sum::<f64>().sqrt(),
            "comfort_reaction": crate::comfort::reaction(a.iter().map(|v| v * v).sum::<f64>().sqrt()),
        })),
        "models": c.models.iter().map(|m| {
            let mut v = seat_json(&m.seat);
            v.as_object_mut().expect("object").insert("model".into(), json!(m.model.name()));
            v
        }).collect::<Vec<_>>(),
    })
}
