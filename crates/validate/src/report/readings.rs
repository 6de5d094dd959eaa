//! The section-4 sentences under every reading of the text (a scenario's `readings`): the tables of
//! DLC = 1.6 (eq. 9) and of "the amplitude of motion decreases by only 128 %" (Fig. 4), which
//! reading reproduces the paper's number, and their JSON. The numbers are the analytic model's
//! ([`ridecheck_model::load_coefficient::sine_load_readings`], [`ridecheck_model::load_coefficient::damping_readings`]).

use std::fmt::Write as _;

use ridecheck_machine::{C_N_S_M, K_N_M, Machine};
use ridecheck_model::load_coefficient::{
    DampingReading, PAPER_DAMPING_DECREASE, PAPER_DLC, PAPER_DLC_ROUNDING, PAPER_SINE_AMPLITUDE_M,
    PAPER_SINE_OMEGA_RAD_S, SineLoadResponse,
};
use serde_json::{Value, json};

use crate::ScenarioReport;
use crate::format::num;
use crate::scenario::ReadingTables;

/// The four measures of eq. (9) of a reading, (name, value, tire for per-tire measures).
fn dlc_measures(r: &SineLoadResponse) -> [(&'static str, f64, Option<&'static str>); 4] {
    let tire = |v: &[f64; 4]| {
        let (w, x) = SineLoadResponse::worst_tire(v);
        (x, Some(w.name()))
    };
    let (peak, peak_w) = tire(&r.peak_force_over_static);
    let (dynamic, dynamic_w) = tire(&r.dynamic_over_static);
    let (eq9, eq9_w) = tire(&r.eq9_as_printed);
    [
        ("peak F / G (tire)", peak, peak_w),
        ("abs(F_d) / G (tire)", dynamic, dynamic_w),
        ("abs(F_d) / (m g) (machine)", r.machine_dynamic_over_weight, None),
        ("k abs(z - delta) / (m g) (eq. 9 as printed)", eq9, eq9_w),
    ]
}

/// `road regime model` of a reading.
fn reading_name(r: &SineLoadResponse) -> String {
    format!("{} {} {}", r.road.name(), r.regime.name(), r.variant.name())
}

/// The DLC table (markdown) and the line naming the readings that reproduce 1.6.
fn dlc_text(machine: &Machine, list: &[SineLoadResponse]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "DLC (eq. 9) under every reading of section 4 (road z_i = {} sin({} t), c = {} N s/m; analytic model; the paper: DLC = {}). Road: front wheels only; both axles, rear (l1 + l2) / v = {:.4} s later; all four in phase. Regime: steady state (frequency response, exact) or from rest over 10 s (start transient included). Model: derived from eq. (2)-(5) or the printed eq. (6)-(7). Per tire: the worst tire.\n",
        PAPER_SINE_AMPLITUDE_M,
        PAPER_SINE_OMEGA_RAD_S,
        machine.c_n_s_m,
        PAPER_DLC,
        (machine.l1_m + machine.l2_m) / machine.speed_m_s
    );
    let names = dlc_measures(&list[0]).map(|m| m.0);
    let _ = writeln!(s, "| road | regime | model | {} |", names.join(" | "));
    let _ = writeln!(s, "|---|---|---|---|---|---|---|");
    for r in list {
        let cells: Vec<String> = dlc_measures(r)
            .iter()
            .map(|(_, v, w)| match w {
                Some(w) => format!("{} ({w})", num(*v)),
                None => num(*v),
            })
            .collect();
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            r.road.name(),
            r.regime.name(),
            r.variant.name(),
            cells.join(" | ")
        );
    }
    let (hits, nearest) = dlc_hits(list);
    let _ = writeln!(
        s,
        "\nReproduces DLC = {PAPER_DLC} (rounds to it, within {PAPER_DLC_ROUNDING}): {}; the nearest other: {}.",
        if hits.is_empty() {
            "none".to_string()
        } else {
            hits.join("; ")
        },
        nearest
    );
    s
}

/// The readings whose measure rounds to the paper's DLC, and the nearest one that does not.
fn dlc_hits(list: &[SineLoadResponse]) -> (Vec<String>, String) {
    let mut hits = Vec::new();
    let mut nearest = (f64::INFINITY, String::from("-"));
    for r in list {
        for (name, v, _) in dlc_measures(r) {
            let d = (v - PAPER_DLC).abs();
            let label = format!("{} {name} = {}", reading_name(r), num(v));
            if d < PAPER_DLC_ROUNDING {
                hits.push(label);
            } else if d < nearest.0 {
                nearest = (d, label);
            }
        }
    }
    (hits, nearest.1)
}

/// The damping readings nearest to `target` (a fraction: 1.28 for 128 %) over every form.
fn nearest_form(list: &[DampingReading], target: f64) -> Option<(DampingReading, &'static str, f64)> {
    list.iter()
        .flat_map(|r| r.forms().map(|(name, v)| (*r, name, v)))
        .min_by(|a, b| (a.2 - target).abs().total_cmp(&(b.2 - target).abs()))
}

fn damping_label(r: &DampingReading) -> String {
    format!(
        "k = {} N/m {} {} {} {}",
        num(r.k_n_m),
        r.road.name(),
        r.regime.name(),
        r.variant.name(),
        r.amplitude.name()
    )
}

fn percent(x: f64) -> String {
    format!("{} %", num(100.0 * x))
}

/// The damping table (markdown; only the scenario machine's rows unless `full`) and the lines
/// naming the readings nearest to 128 % and to 12.8 %.
fn damping_text(list: &[DampingReading], full: bool) -> String {
    let mut s = String::new();
    let Some(first) = list.first() else {
        return s;
    };
    let (lo, hi) = (first.low.0, first.high.0);
    let _ = writeln!(
        s,
        "Section 4: \"if the damping increases by more than eight times, the amplitude of motion decreases by only 128 %\": c = {} -> {} N s/m (x {}) on the road z_i = {} sin({} t), every reading (analytic model); A = peak |z| (heave) or peak |z''|.\n",
        num(lo),
        num(hi),
        num(hi / lo),
        PAPER_SINE_AMPLITUDE_M,
        PAPER_SINE_OMEGA_RAD_S
    );
    let _ = writeln!(
        s,
        "| k (N/m) | road | regime | model | A | A(c = {lo}) | A(c = {hi}) | A_low / A_high | (A_low - A_high) / A_high | (A_low - A_high) / A_low |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    let shown = list.iter().filter(|r| full || r.k_n_m == first.k_n_m);
    for r in shown {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            num(r.k_n_m),
            r.road.name(),
            r.regime.name(),
            r.variant.name(),
            r.amplitude.name(),
            num(r.low.1),
            num(r.high.1),
            percent(r.ratio()),
            percent(r.decrease_over_high()),
            percent(r.decrease_over_low())
        );
    }
    if !full && list.iter().any(|r| r.k_n_m != first.k_n_m) {
        let _ = writeln!(
            s,
            "\n(report.md and the JSON hold the same at k = 4e5 N/m, Fig. 3's range.)"
        );
    }
    let heave_most = list
        .iter()
        .filter(|r| r.amplitude == ridecheck_model::load_coefficient::Amplitude::Heave)
        .max_by(|a, b| a.decrease_over_high().total_cmp(&b.decrease_over_high()));
    let line = |target: f64| match nearest_form(list, target) {
        Some((r, form, v)) => format!("{} {form} = {}", damping_label(&r), percent(v)),
        None => "-".to_string(),
    };
    let _ = writeln!(
        s,
        "\nNearest to {}: {}. Nearest to {} (128 with a slipped decimal point): {}. The peak heave (Fig. 4's vertical oscillation) decreases by at most {} ((A_low - A_high) / A_high, {}): no reading of \"the amplitude of motion\" as the heave gives 128 %.",
        percent(PAPER_DAMPING_DECREASE),
        line(PAPER_DAMPING_DECREASE),
        percent(PAPER_DAMPING_DECREASE / 10.0),
        line(PAPER_DAMPING_DECREASE / 10.0),
        heave_most.map_or("-".to_string(), |r| percent(r.decrease_over_high())),
        heave_most.map_or("-".to_string(), damping_label)
    );
    s
}

/// The readings of a scenario as markdown (terminal and report.md share it); `full`: every machine
/// of the damping table (report.md), else the scenario's own (terminal). `None` when it asks none.
pub(super) fn readings_text(r: &ScenarioReport, full: bool) -> Option<String> {
    let sc = &r.scenario;
    if sc.readings.is_empty() {
        return None;
    }
    let ReadingTables { dlc, damping } = sc.readings.tables(&sc.machine);
    let mut s = String::new();
    if !dlc.is_empty() {
        s.push_str(&dlc_text(&sc.machine, dlc));
    }
    if !damping.is_empty() {
        if !s.is_empty() {
            s.push('\n');
        }
        s.push_str(&damping_text(damping, full));
    }
    Some(s)
}

fn tires_json(v: &[f64; 4]) -> Value {
    let mut m = serde_json::Map::new();
    for w in ridecheck_machine::Wheel::ALL {
        m.insert(w.name().into(), json!(v[w.index()]));
    }
    Value::Object(m)
}

/// The readings of a scenario as JSON (`paper_readings` of its scenario object), `None` when it
/// asks none.
pub(super) fn readings_json(r: &ScenarioReport) -> Option<Value> {
    let sc = &r.scenario;
    if sc.readings.is_empty() {
        return None;
    }
    let t = sc.readings.tables(&sc.machine);
    let mut out = serde_json::Map::new();
    if !t.dlc.is_empty() {
        let (hits, nearest) = dlc_hits(&t.dlc);
        out.insert(
            "dlc".into(),
            json!({
                "paper": PAPER_DLC,
                "rounding": PAPER_DLC_ROUNDING,
                "road_amplitude_m": PAPER_SINE_AMPLITUDE_M,
                "omega_rad_s": PAPER_SINE_OMEGA_RAD_S,
                C_N_S_M: sc.machine.c_n_s_m,
                "readings": t.dlc.iter().map(|x| json!({
                    "road": x.road.name(),
                    "regime": x.regime.name(),
                    "model": x.variant.name(),
                    "peak_force_over_static": tires_json(&x.peak_force_over_static),
                    "dynamic_over_static": tires_json(&x.dynamic_over_static),
                    "machine_dynamic_over_weight": x.machine_dynamic_over_weight,
                    "eq9_as_printed": tires_json(&x.eq9_as_printed),
                    "heave_m": x.heave_m,
                    "accel_m_s2": x.accel_m_s2,
                })).collect::<Vec<_>>(),
                "reproduces": hits,
                "nearest_other": nearest,
            }),
        );
    }
    if !t.damping.is_empty() {
        let nearest = |target: f64| {
            nearest_form(&t.damping, target)
                .map(|(r, form, v)| json!({"reading": damping_label(&r), "form": form, "value": v}))
        };
        out.insert(
            "damping_amplitude".into(),
            json!({
                "paper_decrease": PAPER_DAMPING_DECREASE,
                "readings": t.damping.iter().map(|x| json!({
                    K_N_M: x.k_n_m,
                    "road": x.road.name(),
                    "regime": x.regime.name(),
                    "model": x.variant.name(),
                    "amplitude": x.amplitude.name(),
                    "c_low_n_s_m": x.low.0,
                    "low": x.low.1,
                    "c_high_n_s_m": x.high.0,
                    "high": x.high.1,
                    "ratio": x.ratio(),
                    "decrease_over_high": x.decrease_over_high(),
                    "decrease_over_low": x.decrease_over_low(),
                })).collect::<Vec<_>>(),
                "nearest_to_paper": nearest(PAPER_DAMPING_DECREASE),
                "nearest_to_paper_over_10": nearest(PAPER_DAMPING_DECREASE / 10.0),
            }),
        );
    }
    Some(Value::Object(out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn scenario(name: &str) -> crate::scenario::Scenario {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../validation/scenarios");
        crate::scenario::load(&dir.join(format!("{name}.toml")), None).unwrap()
    }

    /// The `dlc` scenario's table names the one reading that gives the paper's 1.6 (pinned to its
    /// closed form in the model's tests) and the nearest miss.
    #[test]
    fn the_dlc_scenario_names_the_reading_of_1_6() {
        let s = scenario("dlc");
        let t = s.readings.tables(&s.machine);
        assert_eq!(t.dlc.len(), 12);
        let text = dlc_text(&s.machine, &t.dlc);
        println!("{text}");
        assert!(
            text.contains("Reproduces DLC = 1.6 (rounds to it, within 0.05): all_in_phase steady_state derived peak F / G (tire) = 1.62427; the nearest other: front_axle steady_state derived peak F / G (tire) = 1.33142."),
            "{text}"
        );
    }

    /// The damping table of `sensitivity-damping`: 24 readings on the machine and 24 at k = 4e5 N/m,
    /// and the two nearest to 128 % and 12.8 % (pinned to closed forms in the model's tests).
    #[test]
    fn the_damping_scenario_names_the_nearest_readings() {
        let s = scenario("sensitivity-damping");
        let t = s.readings.tables(&s.machine);
        assert_eq!(t.damping.len(), 48);
        let text = damping_text(&t.damping, true);
        println!("{text}");
        assert!(
            text.contains("Nearest to 128.000 %: k = 2.5000e6 N/m both_axles from_rest derived accel_m_s2 A_low / A_high = 126.318 %."),
            "{text}"
        );
        assert!(
            text.contains(
                "k = 400000 N/m front_axle from_rest printed_eq7 accel_m_s2 (A_low - A_high) / A_high = 12.7812 %."
            ),
            "{text}"
        );
        let short = damping_text(&t.damping, false);
        assert_eq!(short.matches("| 400000 |").count(), 0, "{short}");
        assert_eq!(text.matches("| 400000 |").count(), 24, "{text}");
    }
}
