//! The markdown report (`report.md`): the summary of a run, the paper section, and one section per
//! scenario, which is also the text of its recording.

use std::fmt::Write as _;

use ridecheck_assumptions::Assumption;
use ridecheck_machine::Machine;

use super::comfort::{COMFORT_HEADERS, comfort_note, comfort_rows};
use super::paper::paper_markdown;
use super::readings::readings_text;
use super::table::{HEADERS, case_lines, modes_table, row_cells, setup};
use crate::ScenarioReport;
use crate::format::{count, num};

/// The markdown report of a whole run.
pub fn markdown(reports: &[ScenarioReport], machine: &Machine, header: &str) -> String {
    let mut s = String::new();
    let total: usize = reports.iter().map(ScenarioReport::check_count).sum();
    let failed: usize = reports.iter().map(ScenarioReport::failed_count).sum();
    let _ = writeln!(s, "# ridecheck validation report\n");
    let _ = writeln!(s, "{header}\n");
    let _ = writeln!(
        s,
        "**{}**: {}, {failed} failed, over {}.\n",
        crate::run_status(reports),
        count(total, "check"),
        count(reports.len(), "scenario")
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
            match r.verdict() {
                "PASS" => "pass",
                "FAIL" => "**FAIL**",
                other => other,
            }
        );
    }
    let _ = writeln!(s, "\n## The paper\n");
    s.push_str(&paper_markdown(machine));
    let _ = writeln!(
        s,
        "\nDLC (eq. 9) is reported per tire in two forms: `peak_dlc` = max_t F(t) / G (peak total tire force over the static tire load) and `rms_dlc` = rms(F - G) / G (RMS dynamic force over the static load); the paper's DLC = 1.6 is shown beside them. The `dlc` scenario computes DLC under every reading of section 4 and names the one that reproduces 1.6."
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
    let cases = case_lines(sc);
    if !cases.is_empty() {
        for l in cases {
            let _ = writeln!(s, "- {l}");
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
    if let Some(lines) = comfort_rows(r) {
        let _ = writeln!(s, "\nComfort at the seat: {}\n", comfort_note(r));
        let _ = writeln!(s, "| {} |", COMFORT_HEADERS.join(" | "));
        let _ = writeln!(s, "|{}", "---|".repeat(COMFORT_HEADERS.len()));
        for l in lines {
            let _ = writeln!(s, "| {} |", l.join(" | "));
        }
    }
    if let Some(t) = readings_text(r, true) {
        s.push('\n');
        s.push_str(&t);
    }
    for study in r.results.iter().filter_map(|c| c.control.as_ref()) {
        s.push_str("\n```text\n");
        for l in study.table() {
            s.push_str(&l);
            s.push('\n');
        }
        s.push_str("```\n");
    }
    let assumptions: Vec<&Assumption> = r.results.iter().flat_map(|c| &c.assumptions).collect();
    if !assumptions.is_empty() {
        s.push_str("\nAssumptions of the linear model (findings, not failures):\n\n");
        s.push_str(&assumptions_table(&assumptions));
        if let Some(v) = r.road_sweep_verdict() {
            s.push_str(&format!("\nRandom roads: {v}.\n"));
        }
    }
    if !sc.checks.is_empty() {
        let _ = writeln!(s, "\nTolerances:\n");
        for c in &sc.checks {
            let _ = writeln!(
                s,
                "- `{}`{}: {:e} ({}) - {}",
                c.quantity.name(),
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
    let mut s = String::from("| assumption | holds | value | holds if | unit | detail |\n|---|---|---|---|---|---|\n");
    for a in list {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} {} | {} | {} |",
            a.assumption,
            if a.holds { "yes" } else { "**no**" },
            num(a.value),
            a.assumption.holds_if().symbol(),
            num(a.threshold),
            a.unit(),
            a.detail.replace('|', "/")
        );
    }
    s
}
