//! Reports of a validation run: a terminal table per scenario, a markdown report and a JSON document.
//! Every number comes from the run; the only values typed in are the paper's own (`[reference]`).

use std::fmt::Write as _;

use ridecheck_machine::{Coord, Machine};
use ridecheck_model::{Matrices, Variant, modes, printed_eq7_departures};
use serde_json::{Value, json};

use ridecheck_assumptions::Assumption;

use crate::ScenarioReport;
use crate::evaluate::Row;

/// Formats a number for tables: 6 significant digits, exponent form for very small or large values.
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let a = x.abs();
    if (1e-3..1e6).contains(&a) {
        let digits = 5 - a.log10().floor() as i32;
        format!("{:.*}", digits.max(0) as usize, x)
    } else {
        format!("{x:.4e}")
    }
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(|| "-".to_string(), num)
}

/// One entry of K, C, Kr or Cr where eq. (6)-(7) as printed differs from the derivation.
#[derive(Debug, Clone, PartialEq)]
pub struct Departure {
    /// Which matrix and entry, e.g. `K[z, th1]`.
    pub entry: String,
    /// Derived from eq. (2)-(5).
    pub derived: f64,
    /// As printed in eq. (6)-(7).
    pub printed: f64,
}

/// The paper section: printed-eq.-7 pulsations beside the derived ones, and every departure of the
/// printed matrices from the derived ones. Findings, not failures.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperFindings {
    /// (mode, derived p rad/s, printed p rad/s).
    pub pulsations: Vec<(&'static str, f64, f64)>,
    /// Entries that differ.
    pub departures: Vec<Departure>,
}

/// The printed-eq.-7 pulsations beside the derived ones and the departures of the printed matrices
/// ([`ridecheck_model::printed_eq7_departures`]) for `machine`.
pub fn paper_findings(machine: &Machine) -> PaperFindings {
    let md = modes(&Matrices::new(machine, Variant::Derived));
    let mp = modes(&Matrices::new(machine, Variant::PrintedEq7));
    let pulsations = (0..3)
        .map(|i| (Coord::ALL[i].name(), md.undamped[i].p_rad_s, mp.undamped[i].p_rad_s))
        .collect();
    let departures = printed_eq7_departures(machine)
        .into_iter()
        .map(|d| Departure {
            entry: format!("{} {}", d.entry_name(), d.matrix.printed_source()),
            derived: d.derived,
            printed: d.printed,
        })
        .collect();
    PaperFindings { pulsations, departures }
}

fn ratio(printed: f64, derived: f64) -> String {
    if derived != 0.0 {
        num(printed / derived)
    } else {
        "-".to_string()
    }
}

/// The paper section as text lines (terminal and markdown share it).
pub fn paper_markdown(machine: &Machine) -> String {
    let f = paper_findings(machine);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Undamped pulsations of the printed eq. (7) beside those derived from eq. (2)-(5), machine {}:\n",
        machine.name
    );
    let _ = writeln!(
        s,
        "| mode | derived p (rad/s) | derived (Hz) | printed eq. 7 p (rad/s) | printed (Hz) | printed / derived |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for (m, d, p) in &f.pulsations {
        let tau = std::f64::consts::TAU;
        let _ = writeln!(
            s,
            "| {m} | {} | {} | {} | {} | {} |",
            num(*d),
            num(d / tau),
            num(*p),
            num(p / tau),
            ratio(*p, *d)
        );
    }
    let _ = writeln!(
        s,
        "\nEntries of eq. (6)-(7) as printed that depart from the derivation (findings, not failures):\n"
    );
    if f.departures.is_empty() {
        let _ = writeln!(s, "(none for this machine)");
    } else {
        let _ = writeln!(s, "| entry | derived | printed | printed / derived |");
        let _ = writeln!(s, "|---|---|---|---|");
        for d in &f.departures {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                d.entry,
                num(d.derived),
                num(d.printed),
                ratio(d.printed, d.derived)
            );
        }
    }
    s
}

/// The setup line of a scenario.
fn setup(r: &ScenarioReport) -> String {
    let s = &r.scenario;
    let c = &r.results[0];
    let m = &c.case.machine;
    let overrides: Vec<String> = s.machine_overrides.iter().map(|(k, v)| format!("{k} = {v}")).collect();
    let cfg = &c.twin_config;
    format!(
        "machine {} ({}){}; road: {}; {}; twin dt {} s x {} substeps, {}; output every {} s",
        m.name,
        s.machine_file.display(),
        if overrides.is_empty() {
            String::new()
        } else {
            format!(", overrides {}", overrides.join(", "))
        },
        if s.cases.len() > 1 && s.cases[0].case.is_some() {
            "per case (below)".to_string()
        } else {
            c.case.terrain.describe()
        },
        if s.cases.len() > 1 && s.cases[0].case.is_some() {
            "durations per case".to_string()
        } else {
            format!("{} s", c.case.duration_s)
        },
        cfg.dt_s,
        cfg.substeps,
        if cfg.compensate_damping {
            "damping compensated"
        } else {
            "UNCOMPENSATED joints"
        },
        c.output_dt_s
    )
}

fn row_cells(row: &Row) -> [String; 10] {
    let (err, tol, result) = match &row.verdict {
        Some(v) => (
            num(v.error),
            format!(
                "{:e} {}",
                v.tolerance,
                if v.error_kind.name() == "absolute" {
                    "abs"
                } else {
                    "rel"
                }
            ),
            if v.pass { "pass".to_string() } else { "FAIL".to_string() },
        ),
        None => (opt(row.default_error()), "-".to_string(), "info".to_string()),
    };
    let at = match row.at_s {
        Some((a, Some(b))) if a != b => format!("{} / {}", num(a), num(b)),
        Some((a, _)) => num(a),
        None => String::new(),
    };
    [
        row.quantity.clone(),
        row.qualifier(),
        row.unit.to_string(),
        num(row.analytic),
        opt(row.twin),
        err,
        tol,
        result,
        row.paper.map(num).unwrap_or_default(),
        at,
    ]
}

/// Columns of the tables; `at (s)` is the time of the peaks (analytic / twin) or of the largest error.
const HEADERS: [&str; 10] = [
    "quantity",
    "of",
    "unit",
    "analytic",
    "twin",
    "error",
    "tolerance",
    "result",
    "paper",
    "at (s)",
];

/// The modes table of a scenario that identifies modes on a single run (issue 2: undamped and
/// damped pulsations in rad/s and Hz, damping ratios, printed eq. 7 beside them).
fn modes_table(r: &ScenarioReport) -> Option<String> {
    if !r.scenario.wants_modes() || r.results.len() != 1 {
        return None;
    }
    let c = &r.results[0];
    let tau = std::f64::consts::TAU;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| mode | p (rad/s) | p (Hz) | printed eq. 7 p (rad/s) | printed (Hz) | damped w_d (rad/s) | w_d (Hz) | zeta | twin omega_n = abs(lambda) (rad/s) | twin w_d (rad/s) | twin zeta |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|");
    let ident = c.identified.as_ref().and_then(|i| i.as_ref().ok());
    for i in 0..3 {
        let u = c.modes.undamped[i];
        let d = c.modes.damped[i];
        let p = c.printed_modes.undamped[i];
        let t = ident.map(|m| m[i]);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            Coord::ALL[i].name(),
            num(u.p_rad_s),
            num(u.p_rad_s / tau),
            num(p.p_rad_s),
            num(p.p_rad_s / tau),
            num(d.omega_d_rad_s),
            num(d.omega_d_rad_s / tau),
            num(d.zeta),
            opt(t.map(|m| m.omega_n_rad_s)),
            opt(t.map(|m| m.omega_d_rad_s)),
            opt(t.map(|m| m.zeta)),
        );
    }
    if let Some(Err(e)) = &c.identified {
        let _ = writeln!(s, "\nidentification of the twin's modes failed: {e}");
    }
    Some(s)
}

fn pad_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let n = header.len();
    let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, c) in r.iter().enumerate().take(n) {
            width[i] = width[i].max(c.chars().count());
        }
    }
    let mut s = String::new();
    let line = |cells: &[String]| -> String {
        let mut l = String::from(" ");
        for (i, c) in cells.iter().enumerate() {
            let _ = write!(l, " {:<w$}", c, w = width[i]);
        }
        l.trim_end().to_string()
    };
    s.push_str(&line(&header.iter().map(|h| h.to_string()).collect::<Vec<_>>()));
    s.push('\n');
    for r in rows {
        s.push_str(&line(r));
        s.push('\n');
    }
    s
}

/// The terminal text of one scenario.
pub fn terminal(r: &ScenarioReport) -> String {
    let s = &r.scenario;
    let mut out = String::new();
    let failed = r.failed_count();
    let _ = writeln!(
        out,
        "== {} [{}]  {}  ({} checks, {} failed)",
        s.name,
        s.cites,
        if failed == 0 { "PASS" } else { "FAIL" },
        r.check_count(),
        failed
    );
    let _ = writeln!(out, "   {}", s.description);
    let _ = writeln!(out, "   {}", setup(r));
    if s.cases.len() > 1 && s.cases[0].case.is_some() {
        for c in &s.cases {
            let _ = writeln!(
                out,
                "   case {}: {}, {} s",
                c.case.as_deref().unwrap_or(""),
                c.terrain.describe(),
                c.duration_s
            );
        }
    }
    if let Some(t) = modes_table(r) {
        for l in t.lines() {
            let _ = writeln!(out, "   {l}");
        }
    }
    let rows: Vec<Vec<String>> = r.rows.iter().map(|row| row_cells(row).to_vec()).collect();
    out.push_str(&pad_table(&HEADERS, &rows));
    for a in r.results.iter().flat_map(|c| &c.assumptions) {
        let _ = writeln!(out, "{}", assumption_line(a));
    }
    for row in r.rows.iter().filter(|row| row.failed()) {
        let v = row.verdict.as_ref().expect("failed rows have a verdict");
        let _ = writeln!(
            out,
            "   FAILED {}: error {} > tolerance {:e} ({})",
            row.label(),
            num(v.error),
            v.tolerance,
            v.why
        );
    }
    out
}

/// One assumption verdict as a terminal line.
pub fn assumption_line(a: &Assumption) -> String {
    format!(
        "   assumption {:<20} {:<8} {} vs threshold {} {} ({})",
        a.assumption,
        if a.holds { "holds" } else { "VIOLATED" },
        num(a.value),
        num(a.threshold),
        a.unit(),
        a.detail
    )
}

/// The assumption verdicts of one scenario for the terminal (`validate assumptions`).
pub fn assumptions_terminal(r: &ScenarioReport) -> String {
    let s = &r.scenario;
    let list: Vec<&Assumption> = r.results.iter().flat_map(|c| &c.assumptions).collect();
    let violated = list.iter().filter(|a| !a.holds).count();
    let mut out = format!(
        "== {} [{}]  assumptions: {} checked, {} violated\n   {}\n",
        s.name,
        s.cites,
        list.len(),
        violated,
        s.description
    );
    for a in list {
        let _ = writeln!(out, "{}", assumption_line(a));
    }
    out
}

/// The markdown report of a whole run.
pub fn markdown(reports: &[ScenarioReport], machine: &Machine, header: &str) -> String {
    let mut s = String::new();
    let total: usize = reports.iter().map(ScenarioReport::check_count).sum();
    let failed: usize = reports.iter().map(ScenarioReport::failed_count).sum();
    let _ = writeln!(s, "# ridecheck validation report\n");
    let _ = writeln!(s, "{header}\n");
    let _ = writeln!(
        s,
        "**{}**: {total} checks, {failed} failed, over {} scenarios.\n",
        if failed == 0 { "PASS" } else { "FAIL" },
        reports.len()
    );
    let _ = writeln!(
        s,
        "| scenario | paper | checks | failed | verdict |\n|---|---|---|---|---|"
    );
    for r in reports {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} |",
            r.scenario.name,
            r.scenario.cites,
            r.check_count(),
            r.failed_count(),
            if r.failed_count() == 0 { "pass" } else { "**FAIL**" }
        );
    }
    let _ = writeln!(s, "\n## The paper\n");
    s.push_str(&paper_markdown(machine));
    let _ = writeln!(
        s,
        "\nDLC (eq. 9) is reported per tire in two forms: `peak_dlc` = max_t F(t) / G (peak total tire force over the static tire load) and `rms_dlc` = rms(F - G) / G (RMS dynamic force over the static load); the paper's DLC = 1.6 is shown beside them."
    );
    for r in reports {
        s.push_str(&scenario_markdown(r));
    }
    s
}

/// The markdown section of one scenario (also the text of its recording).
pub fn scenario_markdown(r: &ScenarioReport) -> String {
    let sc = &r.scenario;
    let mut s = String::new();
    let _ = writeln!(s, "\n## {} ({})\n", sc.name, sc.cites);
    let _ = writeln!(s, "{}\n", sc.description);
    let _ = writeln!(s, "{}\n", setup(r));
    if sc.cases.len() > 1 && sc.cases[0].case.is_some() {
        for c in &sc.cases {
            let _ = writeln!(
                s,
                "- case {}: {}, {} s",
                c.case.as_deref().unwrap_or(""),
                c.terrain.describe(),
                c.duration_s
            );
        }
        s.push('\n');
    }
    if let Some(t) = modes_table(r) {
        s.push_str(&t);
        s.push('\n');
    }
    let _ = writeln!(s, "| {} |", HEADERS.join(" | "));
    let _ = writeln!(s, "|{}", "---|".repeat(HEADERS.len()));
    for row in &r.rows {
        let cells = row_cells(row);
        let _ = writeln!(s, "| {} |", cells.join(" | "));
    }
    let assumptions: Vec<&Assumption> = r.results.iter().flat_map(|c| &c.assumptions).collect();
    if !assumptions.is_empty() {
        s.push_str("\nAssumptions of the linear model (findings, not failures):\n\n");
        s.push_str(&assumptions_table(&assumptions));
    }
    let mut whys: Vec<(&str, &str)> = sc
        .checks
        .iter()
        .map(|c| (c.quantity.as_str(), c.why.as_str()))
        .collect();
    whys.dedup();
    if !whys.is_empty() {
        let _ = writeln!(s, "\nTolerances:\n");
        for c in &sc.checks {
            let _ = writeln!(
                s,
                "- `{}`{}: {:e} ({}) - {}",
                c.quantity,
                if c.coordinates.is_empty() {
                    String::new()
                } else {
                    format!(
                        " [{}]",
                        c.coordinates.iter().map(|c| c.name()).collect::<Vec<_>>().join(", ")
                    )
                },
                c.tolerance,
                c.error.name(),
                c.why
            );
        }
    }
    s
}

/// A markdown table of assumption verdicts.
pub fn assumptions_table(list: &[&Assumption]) -> String {
    let mut s = String::from("| assumption | holds | value | threshold | unit | detail |\n|---|---|---|---|---|---|\n");
    for a in list {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            a.assumption,
            if a.holds { "yes" } else { "**no**" },
            num(a.value),
            num(a.threshold),
            a.unit(),
            a.detail.replace('|', "/")
        );
    }
    s
}

/// One assumption verdict as JSON: `scenario`, `assumption`, `value`, `threshold`, `unit`,
/// `holds`, `detail`.
pub fn assumption_json(a: &Assumption) -> Value {
    json!({
        "scenario": a.scenario,
        "assumption": a.assumption.name(),
        "value": a.value,
        "threshold": a.threshold,
        "unit": a.unit(),
        "holds": a.holds,
        "detail": a.detail,
    })
}

/// A machine as JSON (resolved parameters, SI).
pub fn machine_json(m: &Machine) -> Value {
    json!({
        "name": m.name,
        "mass_kg": m.mass_kg,
        "j1_pitch_kg_m2": m.j1_pitch_kg_m2,
        "j2_roll_kg_m2": m.j2_roll_kg_m2,
        "k_n_m": m.k_n_m,
        "c_n_s_m": m.c_n_s_m,
        "l1_m": m.l1_m,
        "l2_m": m.l2_m,
        "half_track_m": m.half_track_m,
        "speed_m_s": m.speed_m_s,
        "g_m_s2": m.g_m_s2,
        "assumed": m.assumed.iter().map(|(k, r)| json!({"key": k, "reason": r})).collect::<Vec<_>>(),
        "source": m.source.as_ref().map(|p| p.display().to_string()),
    })
}

fn row_json(scenario: &str, row: &Row) -> Value {
    let mut o = json!({
        "scenario": scenario,
        "quantity": row.quantity,
        "unit": row.unit,
        "analytic": row.analytic,
        "twin": row.twin,
    });
    let map = o.as_object_mut().expect("object");
    match &row.verdict {
        Some(v) => {
            map.insert("error".into(), json!(v.error));
            map.insert("error_kind".into(), json!(v.error_kind.name()));
            map.insert("tolerance".into(), json!(v.tolerance));
            map.insert("pass".into(), json!(v.pass));
            map.insert("why".into(), json!(v.why));
        }
        None => {
            map.insert("error".into(), json!(row.default_error()));
        }
    }
    if let Some(c) = row.coordinate {
        map.insert("coordinate".into(), json!(c.name()));
    }
    if let Some(w) = row.tire {
        map.insert("tire".into(), json!(w.name()));
    }
    if let Some(c) = &row.case {
        map.insert("case".into(), json!(c));
    }
    if let Some((p, v)) = &row.parameter {
        map.insert("parameter".into(), json!({ p.as_str(): v }));
    }
    if let Some(p) = row.paper {
        map.insert("paper".into(), json!(p));
    }
    if let Some((a, b)) = row.at_s {
        map.insert("t_analytic_s".into(), json!(a));
        map.insert("t_twin_s".into(), json!(b));
    }
    o
}

/// The JSON document of a run: `machine`, `paper`, `scenarios` (with their resolved parameters and
/// informational values), `checks` (every checked row), `assumptions` (filled by issue 6's checks)
/// and `summary`. No timings: two runs of the same files give the same document.
pub fn json(reports: &[ScenarioReport], machine: &Machine, assumptions: Vec<Value>) -> Value {
    let findings = paper_findings(machine);
    let mut checks = Vec::new();
    let mut scenarios = Vec::new();
    for r in reports {
        let sc = &r.scenario;
        let c0 = &r.results[0];
        let cfg = &c0.twin_config;
        let values: Vec<Value> = r
            .rows
            .iter()
            .filter(|row| row.verdict.is_none())
            .map(|row| row_json(&sc.name, row))
            .collect();
        checks.extend(
            r.rows
                .iter()
                .filter(|row| row.verdict.is_some())
                .map(|row| row_json(&sc.name, row)),
        );
        scenarios.push(json!({
            "name": sc.name,
            "file": sc.file.display().to_string(),
            "description": sc.description,
            "cites": sc.cites,
            "machine_file": sc.machine_file.display().to_string(),
            "machine": machine_json(&sc.machine),
            "machine_overrides": sc.machine_overrides.iter().map(|(k, v)| (k.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "twin": {
                "dt_s": cfg.dt_s,
                "substeps": cfg.substeps,
                "compensate_damping": cfg.compensate_damping,
                "heightfield_cell_m": cfg.heightfield_cell_m,
                "sample_every": cfg.sample_every,
            },
            "output_dt_s": c0.output_dt_s,
            "sweep": sc.sweep.as_ref().map(|s| json!({"parameter": s.parameter, "values": s.values, "twin": s.twin})),
            "cases": r.results.iter().map(|c| json!({
                "case": c.case.case,
                "parameter": c.case.parameter.as_ref().map(|(p, v)| json!({p.as_str(): v})),
                "terrain": c.case.terrain.describe(),
                "initial": {"q": c.case.initial.q, "qd": c.case.initial.qd},
                "duration_s": c.case.duration_s,
                "twin": c.twin.is_some(),
                "field_error": c.twin.as_ref().map(|t| json!({
                    "max_height_error_m": t.field_error.max_height_error_m,
                    "max_rate_error_m_s": t.field_error.max_rate_error_m_s,
                })),
                "identification_error": c.identified.as_ref().and_then(|i| i.as_ref().err()).map(|e| e.to_string()),
            })).collect::<Vec<_>>(),
            "values": values,
            "checks": r.check_count(),
            "failed": r.failed_count(),
            "pass": r.failed_count() == 0,
        }));
    }
    let failed = checks.iter().filter(|c| c["pass"] == json!(false)).count();
    json!({
        "tool": "ridecheck validate",
        "machine": machine_json(machine),
        "paper": {
            "pulsations": findings.pulsations.iter().map(|(m, d, p)| json!({"mode": m, "derived_rad_s": d, "printed_eq7_rad_s": p, "ratio": p / d})).collect::<Vec<_>>(),
            "departures": findings.departures.iter().map(|d| json!({"entry": d.entry, "derived": d.derived, "printed": d.printed})).collect::<Vec<_>>(),
        },
        "scenarios": scenarios,
        "summary": {"checks": checks.len(), "failed": failed, "pass": failed == 0},
        "checks": checks,
        "assumptions": assumptions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_six_digits() {
        assert_eq!(num(50.0), "50.0000");
        assert_eq!(num(0.016), "0.0160000");
        assert_eq!(num(2.5e6), "2.5000e6");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(1.234567e-5), "1.2346e-5");
    }
}
