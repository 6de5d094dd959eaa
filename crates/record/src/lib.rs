//! `ridecheck_record`: traces and reports to Rerun `.rrd` files (the only crate that uses rerun).
//!
//! API (stub, to be implemented by the recordings work; signatures may grow).

#![deny(missing_docs)]

use std::path::Path;

use ridecheck_machine::{HeightGrid, Machine, Scene, Trace};

/// One model's run as the recorder sees it.
#[derive(Debug, Clone, Copy)]
pub struct ModelRun<'a> {
    /// Series name: `analytic`, `twin`, `unilateral`.
    pub label: &'a str,
    /// Its trace.
    pub trace: &'a Trace,
    /// Its 3-D motion, when it has one (the twins); the analytic pose is drawn from q.
    pub scene: Option<&'a Scene>,
}

/// A swept quantity against a parameter (Fig. 3, Fig. 4), one series per model.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// Entity-friendly name, e.g. `p_heave_vs_k`.
    pub name: String,
    /// Parameter name with unit, e.g. `k_n_m`.
    pub parameter: String,
    /// Quantity name with unit, e.g. `p_heave_rad_s`.
    pub quantity: String,
    /// (model label, points (parameter, value)).
    pub series: Vec<(String, Vec<(f64, f64)>)>,
}

/// Bars of one quantity per model (e.g. pulsations of analytic, twin, printed eq. 7).
#[derive(Debug, Clone)]
pub struct Bars {
    /// Entity-friendly name.
    pub name: String,
    /// (model label, values in the order of `categories`).
    pub series: Vec<(String, Vec<f64>)>,
    /// Category names (e.g. heave, pitch, roll).
    pub categories: Vec<String>,
}

/// Everything one scenario's recording holds.
#[derive(Debug, Clone)]
pub struct RecordingContent<'a> {
    /// Scenario name (also the application/recording id).
    pub scenario: &'a str,
    /// The machine.
    pub machine: &'a Machine,
    /// The scenario's report as markdown.
    pub report_markdown: String,
    /// Time-domain runs (analytic first).
    pub runs: Vec<ModelRun<'a>>,
    /// The heightfield the twin used.
    pub heightfield: Option<&'a HeightGrid>,
    /// Bar charts (eigen scenario).
    pub bars: Vec<Bars>,
    /// Sweeps.
    pub sweeps: Vec<Sweep>,
    /// The quantity of interest to put next to the 3-D view: `heave`, `pitch`, `roll`, `accel`.
    pub focus: &'a str,
}

/// Recording settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordOptions {
    /// Samples per second of simulated time written for long series.
    pub rate_hz: f64,
}

impl Default for RecordOptions {
    fn default() -> Self {
        RecordOptions { rate_hz: 1000.0 }
    }
}

/// What writing a recording cost.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RecordStats {
    /// Bytes of the finished file.
    pub bytes: u64,
    /// Wall time spent writing, s.
    pub write_secs: f64,
}

/// Why a recording could not be written.
#[derive(Debug)]
pub enum RecordError {
    /// The output folder cannot be written.
    Unwritable {
        /// The path.
        path: std::path::PathBuf,
        /// Why.
        reason: String,
    },
    /// The rerun SDK failed.
    Rerun(String),
}

impl std::fmt::Display for RecordError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RecordError::Unwritable { path, reason } => write!(f, "{}: cannot write: {reason}", path.display()),
            RecordError::Rerun(e) => write!(f, "rerun: {e}"),
        }
    }
}

impl std::error::Error for RecordError {}

/// Writes `content` to `path` (under a temporary name, renamed when the file is finished).
pub fn write_recording(
    path: &Path,
    content: &RecordingContent,
    options: &RecordOptions,
) -> Result<RecordStats, RecordError> {
    let _ = (path, content, options);
    todo!()
}

/// Checks that `dir` exists (or can be created) and accepts a new file, before any simulation runs.
pub fn check_output_dir(dir: &Path) -> Result<(), RecordError> {
    let _ = dir;
    todo!()
}
