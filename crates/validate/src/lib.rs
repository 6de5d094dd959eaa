//! `ridecheck_validate`: scenario files, both models run side by side, comparisons and reports.
//!
//! - [`scenario`]: the files of `validation/scenarios/` ([`scenario::load`]), one per item of the paper.
//! - [`run`]: the analytic model ([`ridecheck_model`]) and the twin ([`ridecheck_twin`]) on every case,
//!   on a work queue of threads ([`run::run_all`]); the twin's modes identified from its own free
//!   response as a black box ([`identify`], the matrix pencil).
//! - [`compare`] and [`mod@evaluate`]: time-history errors, peaks, DLC (eq. 9), sensitivities, the checks
//!   of the scenario file ([`evaluate::Row`]).
//! - [`report`]: the terminal tables, `report.md` and the JSON document; the paper section (printed
//!   eq. 7 against the derivation).
//! - [`recording`]: what the recorder ([`ridecheck_record`]) writes for a scenario.
//!
//! ```no_run
//! use std::path::Path;
//! use ridecheck_validate::{run::RunOptions, validate};
//! let files = ridecheck_validate::scenario::list_dir(Path::new("validation/scenarios")).unwrap();
//! let reports = validate(&files, None, &RunOptions::default(), &|_, _, _| {}).unwrap();
//! assert!(reports.iter().all(|r| r.failed_count() == 0));
//! ```

#![deny(missing_docs)]

pub mod compare;
pub mod evaluate;
pub mod identify;
pub mod recording;
pub mod report;
pub mod run;
pub mod scenario;

use std::path::{Path, PathBuf};

pub use ridecheck_assumptions;

use ridecheck_machine::LoadError;

use crate::evaluate::{Row, evaluate};
use crate::run::{CaseResult, Progress, RunError, RunOptions, run_all};
use crate::scenario::Scenario;

/// One scenario after its runs: the cases' results and the rows with their checks.
#[derive(Debug, Clone)]
pub struct ScenarioReport {
    /// The scenario.
    pub scenario: Scenario,
    /// One result per case, in case order.
    pub results: Vec<CaseResult>,
    /// The reported quantities.
    pub rows: Vec<Row>,
}

impl ScenarioReport {
    /// Number of checked rows.
    pub fn check_count(&self) -> usize {
        self.rows.iter().filter(|r| r.verdict.is_some()).count()
    }

    /// Number of failed checks.
    pub fn failed_count(&self) -> usize {
        self.rows.iter().filter(|r| r.failed()).count()
    }

    /// Wall time of the scenario's runs, s (summed over cases).
    pub fn wall_s(&self) -> f64 {
        self.results.iter().map(|c| c.wall_s).sum()
    }
}

/// Why a validation could not be carried out (exit code 2), as opposed to a failed check.
#[derive(Debug)]
pub enum ValidateError {
    /// A scenario or machine file is unusable.
    Load(LoadError),
    /// A run was refused (e.g. the twin's step is too large).
    Run(RunError),
}

impl std::fmt::Display for ValidateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ValidateError::Load(e) => e.fmt(f),
            ValidateError::Run(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ValidateError {}

impl From<LoadError> for ValidateError {
    fn from(e: LoadError) -> Self {
        ValidateError::Load(e)
    }
}

impl From<RunError> for ValidateError {
    fn from(e: RunError) -> Self {
        ValidateError::Run(e)
    }
}

/// Loads every file (all before any run, so that a bad file stops the run at once).
pub fn load_all(files: &[PathBuf], machine: Option<&Path>) -> Result<Vec<Scenario>, LoadError> {
    files.iter().map(|f| scenario::load(f, machine)).collect()
}

/// Runs and evaluates loaded scenarios.
pub fn run_scenarios(
    scenarios: Vec<Scenario>,
    options: &RunOptions,
    progress: Progress,
) -> Result<Vec<ScenarioReport>, RunError> {
    let results = run_all(&scenarios, options, progress)?;
    Ok(scenarios
        .into_iter()
        .zip(results)
        .map(|(scenario, results)| {
            let rows = evaluate(&scenario, &results);
            ScenarioReport {
                scenario,
                results,
                rows,
            }
        })
        .collect())
}

/// Loads, runs and evaluates the scenario files.
pub fn validate(
    files: &[PathBuf],
    machine: Option<&Path>,
    options: &RunOptions,
    progress: Progress,
) -> Result<Vec<ScenarioReport>, ValidateError> {
    let scenarios = load_all(files, machine)?;
    Ok(run_scenarios(scenarios, options, progress)?)
}
