//! `ridecheck_record`: traces and reports to Rerun `.rrd` files (the only crate that uses rerun).
//!
//! [`write_recording`] turns one scenario's [`RecordingContent`] (both models' [`Trace`]s, the
//! twin's [`Scene`] and [`HeightGrid`], the report, bars and sweeps) into a file that opens in the
//! Rerun viewer (`rerun recordings/<scenario>.rrd`) on a layout of its own (see [`layout`]):
//!
//! - timeline `sim_time` (s): `heave/<model>`, `pitch/<model>`, `roll/<model>`, `accel/<model>`,
//!   `error/<q>/<model>` (model minus the first run, the reference), `tires/<wheel>/{road,deflection,
//!   force}/<model>`, all sent as columns at [`RecordOptions::rate_hz`] ([`resample`]);
//! - `world/` in the paper's frame (z up): `world/terrain` (the twin's heightfield as a mesh),
//!   `world/<model>/chassis` (a box moving with the pose), `world/<model>/tires`, `contacts` and
//!   `pulls_ground` (tires whose total force is below zero);
//! - static: `report`, `machine`, `legend` (how to read the file), `bars/<name>/<model>`,
//!   `sweeps/<name>/<model>` (on a timeline named after the parameter), `tables/<name>`.
//!
//! A file is written under a temporary name and renamed once finished, so an interrupted run never
//! leaves a truncated file under the final name. [`readback`] decodes a file with rerun's own
//! decoder, for the tests.

#![deny(missing_docs)]

pub mod layout;
pub mod readback;
pub mod resample;
pub mod style;
pub mod write;

use std::path::{Path, PathBuf};
use std::time::Instant;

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
    /// Samples per second of simulated time written for long series (the time series; the 3-D scene
    /// is capped at [`write::MAX_SCENE_RATE_HZ`]). Default [`DEFAULT_RATE_HZ`].
    pub rate_hz: f64,
}

/// Default recording rate of the time series, Hz: 12 samples per period of the fastest mode of the
/// paper's machine (pitch, p = 200 rad/s, ~32 Hz), and about 4 MB for a 10 s run of two models.
pub const DEFAULT_RATE_HZ: f64 = 400.0;

impl Default for RecordOptions {
    fn default() -> Self {
        RecordOptions {
            rate_hz: DEFAULT_RATE_HZ,
        }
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
    /// The content cannot be recorded as given (e.g. a trace whose vectors differ in length).
    Invalid(String),
}

impl std::fmt::Display for RecordError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RecordError::Unwritable { path, reason } => write!(f, "{}: cannot write: {reason}", path.display()),
            RecordError::Rerun(e) => write!(f, "rerun: {e}"),
            RecordError::Invalid(e) => write!(f, "cannot record: {e}"),
        }
    }
}

impl std::error::Error for RecordError {}

/// Writes `content` to `path` (under a temporary name, renamed when the file is finished).
///
/// The stream is created with `.enabled(true)`, so `RERUN=off` in the environment cannot turn it
/// into a no-op that leaves an empty file. The temporary file `.<pid>-<name>.partial` (e.g.
/// `.4242-bump.rrd.partial`, which `.gitignore` matches) lives in the same folder (so the rename is
/// atomic) and is removed if anything fails; it is renamed only after the stream was flushed and
/// dropped, which is when rerun writes the file's footer.
pub fn write_recording(
    path: &Path,
    content: &RecordingContent,
    options: &RecordOptions,
) -> Result<RecordStats, RecordError> {
    let start = Instant::now();
    check_content(content, options)?;
    let file_name = path
        .file_name()
        .ok_or_else(|| RecordError::Unwritable {
            path: path.to_path_buf(),
            reason: "not a file name".to_string(),
        })?
        .to_string_lossy()
        .into_owned();
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let tmp = dir.join(format!(".{}-{file_name}.partial", std::process::id()));
    let written = write_stream(&tmp, content, options);
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    let bytes = match std::fs::metadata(&tmp) {
        Ok(m) if m.len() > 0 => m.len(),
        Ok(_) => {
            let _ = std::fs::remove_file(&tmp);
            return Err(RecordError::Rerun(format!(
                "{}: the stream wrote an empty file",
                tmp.display()
            )));
        }
        Err(e) => {
            return Err(RecordError::Unwritable {
                path: tmp,
                reason: e.to_string(),
            });
        }
    };
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        RecordError::Unwritable {
            path: path.to_path_buf(),
            reason: format!("cannot rename the finished temporary file: {e}"),
        }
    })?;
    Ok(RecordStats {
        bytes,
        write_secs: start.elapsed().as_secs_f64(),
    })
}

/// Longest a flush of the file writer may take before writing counts as failed, s.
const FLUSH_TIMEOUT_S: f64 = 60.0;

fn write_stream(tmp: &Path, content: &RecordingContent, options: &RecordOptions) -> Result<(), RecordError> {
    let app_id = rerun::external::re_log_types::ApplicationId::try_new(content.scenario.to_string())
        .map_err(|e| RecordError::Invalid(format!("scenario name `{}`: {e}", content.scenario)))?;
    let rec = rerun::RecordingStreamBuilder::new(app_id)
        .enabled(true)
        .recording_name(content.scenario.to_string())
        .save(tmp)
        .map_err(|e| RecordError::Unwritable {
            path: tmp.to_path_buf(),
            reason: e.to_string(),
        })?;
    if !rec.is_enabled() {
        return Err(RecordError::Rerun("the recording stream is disabled".to_string()));
    }
    layout::send_blueprint(&rec, content)?;
    write::log_content(&rec, content, options)?;
    rec.flush_with_timeout(std::time::Duration::from_secs_f64(FLUSH_TIMEOUT_S))
        .map_err(|e| RecordError::Rerun(format!("flushing {}: {e}", tmp.display())))?;
    // Dropping the last handle joins the writer thread, which writes the footer.
    drop(rec);
    Ok(())
}

fn check_content(content: &RecordingContent, options: &RecordOptions) -> Result<(), RecordError> {
    if !(options.rate_hz.is_finite() && options.rate_hz > 0.0) {
        return Err(RecordError::Invalid(format!(
            "recording rate must be a positive number of samples per second, found {}",
            options.rate_hz
        )));
    }
    for run in &content.runs {
        if !run.trace.is_consistent() {
            return Err(RecordError::Invalid(format!(
                "{}: run `{}`: its trace vectors differ in length",
                content.scenario, run.label
            )));
        }
        if run
            .trace
            .t_s
            .windows(2)
            .any(|w| w[1].partial_cmp(&w[0]).is_none_or(|o| o.is_lt()))
        {
            return Err(RecordError::Invalid(format!(
                "{}: run `{}`: sample times are not increasing",
                content.scenario, run.label
            )));
        }
        if run.label.is_empty() || run.label.contains(['/', ' ']) {
            return Err(RecordError::Invalid(format!(
                "{}: run label `{}` cannot be an entity name (empty, or has '/' or ' ')",
                content.scenario, run.label
            )));
        }
        if let Some(scene) = run.scene {
            let n = run.trace.len();
            if scene.chassis.len() != n || scene.corners_m.len() != n || scene.tire_points_m.len() != n {
                return Err(RecordError::Invalid(format!(
                    "{}: run `{}`: its scene has {} poses for {n} trace samples",
                    content.scenario,
                    run.label,
                    scene.chassis.len()
                )));
            }
        }
    }
    if let Some(g) = content.heightfield
        && (g.nx < 2 || g.ny < 2 || g.heights_m.len() != g.nx * g.ny)
    {
        return Err(RecordError::Invalid(format!(
            "{}: heightfield of {} x {} points holds {} heights",
            content.scenario,
            g.nx,
            g.ny,
            g.heights_m.len()
        )));
    }
    Ok(())
}

/// Checks that `dir` exists (or can be created) and accepts a new file, before any simulation runs.
///
/// Creates the folder if needed, then creates and removes a probe file in it.
pub fn check_output_dir(dir: &Path) -> Result<(), RecordError> {
    let unwritable = |reason: String| RecordError::Unwritable {
        path: dir.to_path_buf(),
        reason,
    };
    if dir.exists() && !dir.is_dir() {
        return Err(unwritable("exists and is not a folder".to_string()));
    }
    std::fs::create_dir_all(dir).map_err(|e| unwritable(format!("cannot create the folder: {e}")))?;
    let probe = dir.join(format!(".ridecheck-write-probe-{}", std::process::id()));
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
        .and_then(|mut f| std::io::Write::write_all(&mut f, b"probe"))
        .map_err(|e| unwritable(format!("cannot create a file in it: {e}")))?;
    std::fs::remove_file(&probe).map_err(|e| unwritable(format!("cannot remove the probe file: {e}")))?;
    Ok(())
}
