//! `ridecheck_validate`: scenarios, both models run side by side, comparisons and reports.
//!
//! # The entry point
//! [`entry::run`] does a whole validation in one call: it loads the scenarios (the files of a folder,
//! files named one by one, or scenarios built in Rust with [`scenario::ScenarioBuilder`]), plans and
//! checks every output, runs and evaluates both models, writes `report.md`, the JSON document and
//! the recordings, and returns the [`Outcome`] with the terminal report and the exit code. The
//! `validate` command line is a parser in front of it.
//!
//! ```
//! use ridecheck_machine::{InitialState, Machine, TerrainSpec};
//! use ridecheck_record::Quantity;
//! use ridecheck_validate::entry::{self, Assumptions, Request, Scenarios};
//! use ridecheck_validate::scenario::ScenarioBuilder;
//!
//! // Fig. 2 of the paper in Rust: the machine let go with a velocity on a flat road.
//! let free = ScenarioBuilder::new("free-in-rust", Machine::paper_mmt45())
//!     .describe("free vibration from q'(0) = 0.1 per coordinate", "Fig. 2")
//!     .road(TerrainSpec::Flat)
//!     .initial(InitialState { qd: [0.1; 3], ..InitialState::REST })
//!     .duration_s(1.0)
//!     .relative(Quantity::PeakZ, 2e-4, "the first peaks come before any phase drift of the twin")
//!     .build()?;
//! let out = std::env::temp_dir().join(format!("ridecheck-doc-{}", std::process::id()));
//! let request = Request {
//!     assumptions: Assumptions::Skip,
//!     out_dir: out.clone(),
//!     record: false,
//!     ..Request::new(Scenarios::Built(vec![free]))
//! };
//! let finished = entry::run(&request, &|_, _, _| {}, &|note| eprintln!("{note}"))?;
//! assert_eq!(finished.exit_code, ridecheck_validate::EXIT_PASS, "{}", finished.text);
//! assert!(finished.report.is_file());
//! # std::fs::remove_dir_all(&out)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Stages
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
//! - `pipeline`: scenario files loaded, run and evaluated into reports ([`validate`],
//!   [`ScenarioReport`]; no machine-level checks and no outputs: [`entry::run`] adds them); the
//!   scenarios are evaluated side by side ([`parallel::par_map`]).
//! - [`output_files`]: the files a run writes ([`OutputPlan`]), checked before any run: distinct
//!   scenario names, no output that is an input or another output, one run per output folder.
//! - `outcome`: a whole run ([`Outcome`]): counts, failed checks, violated assumptions, the texts
//!   and the exit code ([`Outcome::exit_code`]) the command line returns.
//! - [`entry`]: the one call above ([`entry::run`], [`entry::list`]).

#![deny(missing_docs)]

pub mod comfort;
mod compare;
mod control;
pub mod entry;
mod evaluate;
mod format;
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

pub use entry::{EntryError, Finished, Request};
pub use outcome::{EXIT_BAD_INPUT, EXIT_FAIL, EXIT_PASS, FailedCheck, Outcome};
pub use output_files::{OutputError, OutputPlan};
pub use pipeline::{NOT_VALIDATED, STUDY, ScenarioReport, load_all, run_scenarios, run_status};
pub use ridecheck_assumptions;
