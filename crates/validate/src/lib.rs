//! `ridecheck_validate`: scenario files, both models run side by side, comparisons and reports.
//!
//! - [`scenario`]: the files of `validation/scenarios/` ([`scenario::load`]), one per item of the paper.
//! - [`run`]: the plan of each scenario ([`run::plan`]: analytic model, twin, and the extra twin runs of
//!   the assumption checks, [`ridecheck_assumptions`]), run as jobs of a work queue of threads
//!   ([`run::run_all`]); the twin's modes identified from its own free response as a black box
//!   (`identify`, the matrix pencil).
//! - `compare` and `evaluate`: time-history errors, peaks, DLC (eq. 9), sensitivities, the checks
//!   of the scenario file (the rows of a [`ScenarioReport`]).
//! - `spectral`: the frequency domain over ISO 8608 roads: the analytic model's exact frequency
//!   responses and PSDs against the twin's Welch estimates, and the road's own PSD self-check.
//! - [`report`]: the terminal tables, `report.md` and the JSON document; the paper section (printed
//!   eq. 7 against the derivation).
//! - [`recording`]: what the recorder ([`ridecheck_record`]) writes for a scenario.
//! - `pipeline`: scenario files loaded, run and evaluated ([`validate`], [`ScenarioReport`]); the
//!   scenarios are evaluated side by side ([`parallel::par_map`]).
//! - [`output_files`]: the files a run writes ([`OutputPlan`]), checked before any run: distinct
//!   scenario names, no output that is an input or another output, one run per output folder.
//! - `outcome`: a whole run ([`Outcome`]): counts, failed checks, violated assumptions, the texts
//!   and the exit code ([`Outcome::exit_code`]) the command line returns.
//!
//! ```no_run
//! use std::path::Path;
//! use ridecheck_validate::{run::RunOptions, validate};
//! let files = ridecheck_validate::scenario::list_dir(Path::new("validation/scenarios")).unwrap();
//! let reports = validate(&files, None, &RunOptions::default(), &|_, _, _| {}).unwrap();
//! assert!(reports.iter().all(|r| r.failed_count() == 0));
//! ```
//!
//! The modules named in code above are the crate's own (`control` too: a scenario's `[controller]`);
//! what a caller needs of them is re-exported here or reached through the public modules.

#![deny(missing_docs)]

pub mod comfort;
mod compare;
mod control;
mod evaluate;
mod identify;
mod outcome;
pub mod output_files;
pub mod parallel;
mod pipeline;
pub mod recording;
pub mod report;
pub mod run;
pub mod scenario;
mod spectral;

pub use outcome::{EXIT_BAD_INPUT, EXIT_FAIL, EXIT_PASS, FailedCheck, Outcome};
pub use output_files::{OutputError, OutputPlan};
pub use pipeline::{
    NOT_VALIDATED, STUDY, ScenarioReport, ValidateError, load_all, run_scenarios, run_status, validate,
};
pub use ridecheck_assumptions;
