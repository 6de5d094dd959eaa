//! The cheapest twin step of each scenario that its tolerances allow, measured.
//!
//! `cargo run --release --example step_ladder [SCENARIO_FILE]...` (default: every file of
//! `validation/scenarios`) runs each scenario at the step its file gives (the reference) and at
//! every step of [`LADDER_S`] above it, with the scenario's own substeps, and prints, per step, the
//! largest error over tolerance of its checks and the largest growth of one check's error over
//! tolerance against the reference: the part of a tolerance the coarser step's numerics take. A
//! step is *allowed* when every check passes, no check grows by more than [`NUMERICS_SHARE`]
//! of its tolerance, and every assumption finding (`validation/assumptions.toml`) keeps its verdict
//! and grows by no more than that share of its threshold; the cheapest step is the largest one allowed together with every step below
//! it (the bold row).
//!
//! The growth is against the file's step: run it on a file at the step its tolerances were measured
//! at, not on a step it chose (from there it would allow another quarter; `docs/step-choice.md`).
//!
//! The compensated joints are second order (`docs/twin-numerics.md`): a check's numerics part grows
//! as (p dt)^2 (doubling the step quadruples it), so the growth between two steps predicts the
//! next. What the growth does not cover (geometry, statistics of a random road, the parabola of a
//! peak) does not move with the step and stays in the reference's error. `docs/step-choice.md`
//! holds the table this printed and the steps the scenario files take from it.
//!
//! Steps that a scenario refuses (a control period that is not a whole number of steps, an output
//! step that is not, a step past the stability limit) are printed as refused, with the reason.

use std::path::PathBuf;

use ridecheck_twin::TwinConfig;
use ridecheck_validate::ScenarioReport;
use ridecheck_validate::entry::{DEFAULT_SCENARIOS_DIR, THRESHOLDS_FILE};
use ridecheck_validate::run::RunOptions;

/// Steps studied, s: each a divisor of the output steps the scenario files use (1e-3, 4e-3 s).
const LADDER_S: [f64; 6] = [1e-4, 2e-4, 2.5e-4, 5e-4, 1e-3, 2e-3];

/// The part of a tolerance a coarser step's numerics may take: a quarter, so that a check keeps
/// three quarters of its tolerance for what the tolerance was written for.
const NUMERICS_SHARE: f64 = 0.25;

/// A check's label and its error over tolerance.
type CheckRatio = (String, f64);

/// A finding's name, its value over threshold and whether it holds.
type FindingRatio = (String, f64, bool);

/// Each checked row's label and error over tolerance, in report order; then each assumption
/// finding's name and value over threshold (the findings of the thresholds beside the scenario's
/// folder, as `validate` reads them), in
/// report order.
fn ratios(report: &ScenarioReport) -> (Vec<CheckRatio>, Vec<FindingRatio>) {
    let checks = report
        .rows
        .iter()
        .filter_map(|row| row.verdict.as_ref().map(|v| (row.label(), v.error / v.tolerance)))
        .collect();
    let findings = report
        .results
        .iter()
        .flat_map(|c| &c.assumptions)
        .map(|a| (format!("{:?}", a.assumption), a.value / a.threshold, a.holds))
        .collect();
    (checks, findings)
}

/// The largest growth from `base` to `now` and its label, in error (or value) over tolerance (or
/// threshold).
fn growth<'a>(pairs: impl Iterator<Item = (f64, f64, &'a str)>) -> (f64, String) {
    pairs
        .map(|(a, b, label)| {
            (
                if a.is_finite() && b.is_finite() { b - a } else { 0.0 },
                label.to_string(),
            )
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap_or((0.0, String::new()))
}

fn run(file: &PathBuf, dt_s: Option<f64>) -> Result<ScenarioReport, String> {
    let scenarios = ridecheck_validate::load_all(std::slice::from_ref(file), None).map_err(|e| e.to_string())?;
    // The thresholds beside the scenario's folder, as `validate` finds them (`<folder>/../assumptions.toml`).
    let folder = file.parent().unwrap_or(std::path::Path::new("."));
    let thresholds =
        ridecheck_assumptions::Thresholds::load(&folder.join("..").join(THRESHOLDS_FILE)).map_err(|e| e.to_string())?;
    let options = RunOptions {
        dt_s,
        assumptions: Some(std::sync::Arc::new(thresholds)),
        ..RunOptions::default()
    };
    let mut reports =
        ridecheck_validate::run_scenarios(scenarios, &options, &|_, _, _| {}).map_err(|e| e.to_string())?;
    Ok(reports.remove(0))
}

fn main() {
    let mut files: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    if files.is_empty() {
        files = ridecheck_validate::scenario::list_dir(std::path::Path::new(DEFAULT_SCENARIOS_DIR))
            .expect("the scenarios folder (run from the repository root)");
    }
    println!(
        "| scenario | file step, s | step, s | largest error / tolerance | largest growth (check) | largest growth (finding) | allowed |"
    );
    println!("|---|---|---|---|---|---|---|");
    for file in &files {
        let reference = match run(file, None) {
            Ok(r) => r,
            Err(e) => {
                println!("| {} | refused: {e} |", file.display());
                continue;
            }
        };
        let name = reference.scenario.name.clone();
        let dt0 = reference.scenario.dt_s.unwrap_or(TwinConfig::default().dt_s);
        let (base, base_findings) = ratios(&reference);
        let worst0 = base.iter().map(|r| r.1).fold(0.0, f64::max);
        println!("| {name} | {dt0:.1e} | {dt0:.1e} | {worst0:.3} | (reference) | (reference) | yes |");
        let mut cheapest = dt0;
        let mut still_allowed = true;
        for &dt in LADDER_S.iter().filter(|&&dt| dt > dt0 * (1.0 + 1e-9)) {
            let report = match run(file, Some(dt)) {
                Ok(r) => r,
                Err(e) => {
                    println!(
                        "| {name} | {dt0:.1e} | {dt:.1e} | refused: {} | | | no |",
                        e.replace('|', "/")
                    );
                    continue;
                }
            };
            let (now, findings) = ratios(&report);
            let worst = now.iter().map(|r| r.1).fold(0.0, f64::max);
            let (check_growth, label) = growth(base.iter().zip(&now).map(|(a, b)| (a.1, b.1, b.0.as_str())));
            let (finding_growth, finding) = growth(
                base_findings
                    .iter()
                    .zip(&findings)
                    .map(|(a, b)| (a.1, b.1, b.0.as_str())),
            );
            // A finding that changes its verdict with the step is the step's, not the machine's.
            let same_verdicts = findings.len() == base_findings.len()
                && findings
                    .iter()
                    .zip(&base_findings)
                    .all(|(a, b)| a.0 == b.0 && a.2 == b.2);
            let allowed = report.failed_count() == 0
                && now.len() == base.len()
                && check_growth <= NUMERICS_SHARE
                && same_verdicts
                && finding_growth <= NUMERICS_SHARE;
            // The cheapest step is the largest one that every step below it also allows: a growth
            // that cancels at one step only is luck, not a margin.
            if allowed && still_allowed {
                cheapest = dt;
            }
            still_allowed &= allowed;
            println!(
                "| {name} | {dt0:.1e} | {dt:.1e} | {worst:.3} | {check_growth:+.3} ({label}) | {finding_growth:+.3} ({finding}){} | {} |",
                if same_verdicts { "" } else { ", a verdict changes" },
                if allowed { "yes" } else { "no" }
            );
        }
        println!("| {name} | {dt0:.1e} | **{cheapest:.1e}** | | cheapest allowed | | |");
    }
}
