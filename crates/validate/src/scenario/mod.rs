//! Scenario files (`validation/scenarios/*.toml`): one per item of the paper.
//!
//! # Format
//! Every key is required unless marked optional; unknown keys, missing keys and impossible values are
//! rejected with a [`LoadError`] naming the file and the key.
//! ```toml
//! description = "free vibration of Fig. 2 with c = 0"  # for the report
//! study = true                                        # optional: a study, run for its numbers (no
//!                                                     # [[check]]): status STUDY, exit 0
//! cites = "Fig. 2, eq. (7)"                           # the paper's equation or figure
//! machine = "../machines/mmt45.toml"                  # relative to THIS file (--machine overrides)
//! duration_s = 2.0                                    # simulated time per run (not with `over`)
//! dt_s = 1e-4                                         # optional: twin step (default the twin's; --dt overrides)
//! substeps = 4                                        # optional: twin substeps (default the twin's)
//! output_dt_s = 1e-3                                  # optional: sample step of both traces (default 1e-3)
//! outputs = ["max_error_over_peak", "peak_z_m"]       # quantities computed and reported
//! focus = "heave"                                     # optional: heave, pitch, roll or accel (recording)
//! over = ["forced-sine"]                              # optional: run these sibling scenarios' cases
//!                                                     # instead of an own terrain (e.g. the DLC)
//! [machine_overrides]                                 # optional: machine keys replaced here
//! c_n_s_m = 0.0
//! [initial]                                           # optional (default rest): about equilibrium
//! q = [0.0, 0.0, 0.0]                                 # (z m, th1 rad, th2 rad)
//! qd = [0.1, 0.1, 0.1]                                # (m/s, rad/s, rad/s)
//! [terrain]                                           # ridecheck_machine::TerrainSpec (not with `over`)
//! kind = "flat"
//! [sweep]                                             # optional: one run per parameter value
//! parameter = "k_n_m"                                 # k_n_m or c_n_s_m
//! values = [3.5e5, 4.0e5]                             # or from / to / step
//! twin_at = [3.5e5]                                   # optional: values where the twin runs too (default all)
//! readings = ["dlc"]                                  # optional: section-4 sentences computed under every
//!                                                     # reading of the text (dlc, damping_amplitude)
//! [spectral]                                          # optional, sampled roads: the response estimates
//! segment_s = 20.0                                    # Welch segment, s (default 20, at most duration / 2)
//! [comfort]                                           # optional, scenarios with a road: ISO 2631-1 at the seat
//! exposure_h = 8.0                                    # daily exposure, h: A(8) and daily VDV (default none)
//! window_start_s = 6.0                                # optional: comfort window from here, s (default
//!                                                     # per road kind: crate::comfort::window)
//! [road_sweep]                                        # optional, ISO 8608 roads: every class x speed
//! classes = ["A", "B", "C"]                           # replaces the road's class
//! speeds_km_h = [10.0, 20.0]                          # replaces the machine's speed
//! [controller]                                        # optional: active suspension laws against passive
//! compare = ["skyhook", "lqr"]                        # (crate::control: its keys and tables)
//! [reference]                                         # optional: the paper's printed values, per quantity
//! peak_dlc = 1.6
//! [[check]]                                           # any number
//! quantity = "max_error_over_peak"                    # one of `outputs`
//! coordinates = ["heave"]                             # optional filter (heave, pitch, roll)
//! error = "relative"                                  # optional: relative (default) or absolute
//! tolerance = 1e-3                                    # > 0; below 1 for a relative error (at 1 a twin of 0 passes)
//! why = "reason for this tolerance"
//! ```
//! `machine` paths are relative to the scenario file so that the folder can be run from anywhere.
//! Names (`outputs`, `focus`, `[[check]] quantity`, `[reference]` keys, `sweep.parameter`) are read
//! into [`Quantity`], [`Focus`] and [`SweepParameter`] at once: a misspelled name is a [`LoadError`]
//! listing the known names, never a silent default.
//!
//! Loading runs in stages, one module each: `load` reads the top-level keys, the timing, the
//! machine and its overrides, the initial state and the road, and calls the others in the order of
//! the format; `outputs` reads the quantities, the focus and the `[reference]` values and checks that
//! the runs can produce them; `sweep` reads the `[sweep]` table; `readings` the `readings` list (and
//! keeps its tables, computed on first use); `checks` the `[[check]]` tables; `cases` turns all of
//! it into the runs ([`Case`]); [`coverage`] refuses runs that would measure nothing (no sample
//! after the road input begins, a free run from rest).
//!
//! A scenario built in Rust ([`ScenarioBuilder`], `build`) goes through the same stages that check
//! the runs (`cases`, `outputs`, [`coverage`]), without a file.
//!
//! Every output step obeys `output_dt_s <= duration_s / 10`, the default one
//! ([`DEFAULT_OUTPUT_DT_S`]) as well as one written in the file: ten samples at least.

mod build;
mod cases;
mod checks;
pub(crate) mod controller;
pub mod coverage;
mod load;
mod outputs;
mod readings;
mod sweep;
pub use build::ScenarioBuilder;
pub use sweep::MAX_SWEEP_POINTS;
#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

pub use self::readings::{PaperReading, ReadingTables, Readings};

use ridecheck_machine::{Coord, InitialState, LoadError, Machine, RoadClass, Terrain, TerrainSpec};
use ridecheck_record::{Focus, Quantity, QuantityGroup, SweepParameter};

/// Default sample step of the traces that are compared, s: fine enough for the 200 rad/s pitch mode
/// (31 samples per period), coarse enough to keep 10 s runs small. Held to the same rule as one
/// written in the file: at most `duration_s / 10`.
pub const DEFAULT_OUTPUT_DT_S: f64 = 1e-3;

/// Fewest samples a run's traces hold: `output_dt_s <= duration_s / MIN_SAMPLES_PER_RUN`, for the
/// default output step as for a given one. Peaks, rms values and errors over fewer samples would
/// measure the sampling, not the response.
pub const MIN_SAMPLES_PER_RUN: f64 = 10.0;

/// How a check measures the error of a quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// |twin - analytic| / |analytic| (metrics that are errors already are used as they are).
    Relative,
    /// |twin - analytic|.
    Absolute,
    /// A z-score: |twin / analytic - 1 - bias| / sigma, where sigma is the relative spread expected
    /// of one random record about the analytic expectation, computed from the record itself
    /// ([`crate::evaluate::Spread`]); the tolerance is [`STATISTICAL_Z_LIMIT`]. The only kind of the
    /// quantities that compare one random record with an expectation ([`is_statistical`]).
    Statistical,
}

impl ErrorKind {
    /// `relative`, `absolute` or `statistical`.
    pub fn name(self) -> &'static str {
        match self {
            ErrorKind::Relative => "relative",
            ErrorKind::Absolute => "absolute",
            ErrorKind::Statistical => "statistical",
        }
    }
}

/// Largest z-score a statistical check passes: 3 standard deviations of the record's expected
/// spread, which a Gaussian estimate exceeds with probability 0.27 % (two-sided), so that a correct
/// twin fails one of the suite's few dozen statistical checks by chance rarely, while a twin whose
/// error is several times the record's own scatter fails.
pub const STATISTICAL_Z_LIMIT: f64 = 3.0;

/// Whether the quantity compares one random record of the twin with the analytic model's
/// expectation (an RMS from the integral of the exact PSD, a peak of the exact |H|): its check is
/// [`ErrorKind::Statistical`], its tolerance computed from the record, never typed into the file.
pub fn is_statistical(q: Quantity) -> bool {
    matches!(
        q,
        Quantity::PsdRmsAccel
            | Quantity::PsdRmsPitch
            | Quantity::PsdRmsRoll
            | Quantity::PsdRmsDlc
            | Quantity::PsdSeatAw
            | Quantity::PeakGain(_)
    )
}

/// One check of a scenario file.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckSpec {
    /// The quantity checked.
    pub quantity: Quantity,
    /// Only these coordinates (empty: all).
    pub coordinates: Vec<Coord>,
    /// How the error is measured.
    pub error: ErrorKind,
    /// Largest error that passes ([`STATISTICAL_Z_LIMIT`] for a statistical check).
    pub tolerance: f64,
    /// Why this tolerance.
    pub why: String,
}

/// The swept machine parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// Tire stiffness `k_n_m` or tire damping `c_n_s_m`.
    pub parameter: SweepParameter,
    /// Values, in order.
    pub values: Vec<f64>,
    /// The key that gave the values: `values`, or `step` for from / to / step (for messages).
    pub values_key: &'static str,
    /// Whether the twin runs at each value.
    pub twin: Vec<bool>,
}

/// One run of both models: a machine, a road, an initial state and a duration.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The case name for multi-case scenarios (the sibling scenario it came from), else `None`.
    pub case: Option<String>,
    /// The scenario file that gives this case's duration, road and initial state (the sibling's
    /// for the cases of `over`).
    pub source: PathBuf,
    /// The swept parameter and its value, for sweep points.
    pub parameter: Option<(SweepParameter, f64)>,
    /// The machine with the scenario's overrides (and the sweep value) applied.
    pub machine: Machine,
    /// The road as written.
    pub terrain_spec: TerrainSpec,
    /// The road placed for this machine.
    pub terrain: Terrain,
    /// Initial state about static equilibrium.
    pub initial: InitialState,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Whether the twin runs (false for analytic-only sweep points).
    pub twin: bool,
    /// The road class and speed of a point of a `[road_sweep]` (its runs: the analytic model and
    /// the unilateral twin).
    pub road_point: Option<RoadPoint>,
}

/// A point of a `[road_sweep]`: an ISO 8608 class at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadPoint {
    /// The class.
    pub class: RoadClass,
    /// The speed, km/h.
    pub speed_km_h: f64,
}

/// `[road_sweep]`: the classes and speeds whose every combination runs (analytic model against the
/// unilateral twin: where does the linear model stop holding?).
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSweep {
    /// Classes, in the order written.
    pub classes: Vec<RoadClass>,
    /// Speeds, km/h.
    pub speeds_km_h: Vec<f64>,
}

/// A loaded scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// File stem, e.g. `free-damped`.
    pub name: String,
    /// The file.
    pub file: PathBuf,
    /// What it is.
    pub description: String,
    /// The paper's equation or figure.
    pub cites: String,
    /// The machine file used (after `--machine`).
    pub machine_file: PathBuf,
    /// The machine overrides of the file, (key, value as written).
    pub machine_overrides: Vec<(String, f64)>,
    /// The machine with the overrides applied (before any sweep value).
    pub machine: Machine,
    /// Twin step from the file, s.
    pub dt_s: Option<f64>,
    /// Twin substeps from the file.
    pub substeps: Option<usize>,
    /// Sample step of the compared traces, s.
    pub output_dt_s: f64,
    /// Whether the file gives `output_dt_s` (else it is [`DEFAULT_OUTPUT_DT_S`]).
    pub output_dt_given: bool,
    /// Quantities computed.
    pub outputs: Vec<Quantity>,
    /// Quantity to show beside the 3-D view.
    pub focus: Focus,
    /// The sweep, if any.
    pub sweep: Option<Sweep>,
    /// The road-class and speed sweep, if any.
    pub road_sweep: Option<RoadSweep>,
    /// Welch segment of the response estimates on a sampled road, s (`[spectral] segment_s`).
    pub spectral_segment_s: f64,
    /// The operator's daily exposure to the ride, h (`[comfort] exposure_h`), for A(8) and the
    /// daily VDV; `None`: no daily exposure is evaluated.
    pub comfort_exposure_h: Option<f64>,
    /// Where the comfort window opens, s (`[comfort] window_start_s`); `None`: the road kind's
    /// default ([`crate::comfort::window`]).
    pub comfort_window_start_s: Option<f64>,
    /// The runs.
    pub cases: Vec<Case>,
    /// The paper's printed values, (quantity, value).
    pub reference: Vec<(Quantity, f64)>,
    /// The section-4 sentences reported under every reading of the text.
    pub readings: Readings,
    /// Checks.
    pub checks: Vec<CheckSpec>,
    /// The controllers compared in the closed loop (`[controller]`, [`crate::control`]).
    pub control: Option<crate::control::ControlSpec>,
    /// `study = true`: a run for its numbers, with no `[[check]]` (status STUDY, exit 0), not a
    /// validation that forgot its checks (NOT VALIDATED, exit 2).
    pub study: bool,
}

impl Scenario {
    /// Whether the scenario identifies modes (and so needs free responses).
    pub fn wants_modes(&self) -> bool {
        wants_group(&self.outputs, QuantityGroup::Mode)
    }

    /// Whether `quantity` is one of the outputs.
    pub fn wants(&self, quantity: Quantity) -> bool {
        self.outputs.contains(&quantity)
    }
}

/// Whether `outputs` hold a quantity of `group`.
fn wants_group(outputs: &[Quantity], group: QuantityGroup) -> bool {
    outputs.iter().any(|q| q.group() == group)
}

/// The scenario files of a folder (`*.toml`), sorted by name.
pub fn list_dir(dir: &Path) -> Result<Vec<PathBuf>, LoadError> {
    let entries = std::fs::read_dir(dir).map_err(|e| LoadError::Io {
        file: dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

/// Of the scenario files `files`, those written for a machine of the same kind as `machine` (with
/// or without an axle suspension, `[suspension]`), and the others: `--all --machine FILE` runs the
/// first on FILE and skips the second (the axle-suspension scenarios start the wheels or report
/// their quantities, which a machine without wheels cannot; the paper's scenarios are validated on
/// machines without a suspension).
pub fn split_by_machine_kind(files: &[PathBuf], machine: &Machine) -> Result<(Vec<PathBuf>, Vec<PathBuf>), LoadError> {
    let mut same = Vec::new();
    let mut other = Vec::new();
    for f in files {
        if load::names_suspended_machine(f)? == machine.suspension.is_some() {
            same.push(f.clone());
        } else {
            other.push(f.clone());
        }
    }
    Ok((same, other))
}

/// Loads a scenario file. `machine_override` replaces the machine file the scenario names.
pub fn load(path: &Path, machine_override: Option<&Path>) -> Result<Scenario, LoadError> {
    load::load_depth(path, machine_override, 0)
}
