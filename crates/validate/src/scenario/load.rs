//! The loading pipeline of a scenario file: the top-level keys and the timing, the machine and its
//! overrides, the initial state and the road, then the stages of the sibling modules in the order
//! of the format. The first unusable key stops the load with a [`LoadError`] naming file and key.

use std::path::{Path, PathBuf};

use ridecheck_machine::toml_table::{self, TomlTable};
use ridecheck_machine::{InitialState, LoadError, Machine, TerrainSpec};

use super::cases::Road;
use super::{DEFAULT_OUTPUT_DT_S, MIN_SAMPLES_PER_RUN, Scenario, cases, checks, coverage, outputs, readings, sweep};

/// Every top-level key of a scenario file (the format of the module docs).
const TOP_LEVEL_KEYS: [&str; 24] = [
    "description",
    "study",
    "cites",
    "machine",
    "duration_s",
    "dt_s",
    "substeps",
    "output_dt_s",
    "outputs",
    "focus",
    "readings",
    "over",
    "machine_overrides",
    "initial",
    "terrain",
    "sweep",
    "road_sweep",
    "spectral",
    "comfort",
    "reference",
    "check",
    "controller",
    "perturbation_blind_k",
    "perturbation_blind_c",
];

/// The keys that say why a scenario's checks cannot see the twin's tire stiffness 1 % off or its
/// tire damping 10 % off (`tests/perturbed_twin.rs` reads them); a reason, not a switch: the run
/// ignores them.
const PERTURBATION_BLIND_KEYS: [&str; 2] = ["perturbation_blind_k", "perturbation_blind_c"];

/// Loads the scenario at `path`; `depth` is 1 for a scenario named in another's `over`.
/// Whether the machine file scenario `path` names itself (not `--machine`) has an axle suspension:
/// the kind of machine the scenario was written for.
pub(super) fn names_suspended_machine(path: &Path) -> Result<bool, LoadError> {
    let mut t = toml_table::read_file(path)?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let (_, machine) = read_machine(&mut t, dir, None)?;
    Ok(machine.suspension.is_some())
}

pub(super) fn load_depth(path: &Path, machine_override: Option<&Path>, depth: usize) -> Result<Scenario, LoadError> {
    let mut t = toml_table::read_file(path)?;
    t.declare(&TOP_LEVEL_KEYS);
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let dir = path.parent().unwrap_or(Path::new("."));
    let description = t.string("description")?;
    let cites = t.string("cites")?;
    let (machine_file, base_machine) = read_machine(&mut t, dir, machine_override)?;
    let timing = read_timing(&mut t)?;
    let outputs = outputs::read_outputs(&mut t)?;
    let focus = outputs::read_focus(&mut t)?;
    let (machine, machine_overrides) = read_overrides(&mut t, &base_machine)?;
    let initial = read_initial(&mut t)?;
    if machine.suspension.is_none() && initial.moves_wheels() {
        return Err(t.error(
            "initial.wheel_qd_m_s",
            format!(
                "the machine {} has no [suspension]: its tires sit at the body's corners and it has no wheel coordinates (wheel_q_m, wheel_qd_m_s)",
                machine_file.display()
            ),
        ));
    }
    let road = read_road(&mut t)?;
    let sweep = sweep::read_sweep(&mut t)?;
    let spectral_segment_s = read_spectral(&mut t, &road, timing.duration_s)?;
    let (comfort_exposure_h, comfort_window_start_s) = read_comfort(&mut t, &road)?;
    let road_sweep = cases::read_road_sweep(&mut t, &road, sweep.as_ref())?;
    let readings = readings::read_readings(&mut t, sweep.as_ref())?;
    let twin_dt_s = timing.dt_s.unwrap_or(ridecheck_twin::TwinConfig::default().dt_s);
    let control = crate::scenario::controller::read_control(&mut t, &machine, twin_dt_s)?;
    outputs::check_control_outputs(&t, &outputs, control.as_ref(), sweep.is_some())?;
    let reference = outputs::read_reference(&mut t, &outputs)?;
    let checks = checks::read_checks(&mut t, &outputs)?;
    let study = t.opt_bool("study")?.unwrap_or(false);
    if study && !checks.is_empty() {
        return Err(t.error(
            "study",
            format!(
                "a study validates nothing (its status is STUDY whatever its numbers), so its {} [[check]] \
                 table(s) would judge nothing: remove them, or remove `study = true` to validate",
                checks.len()
            ),
        ));
    }
    for key in PERTURBATION_BLIND_KEYS {
        if t.opt_string(key)?.is_some_and(|why| why.trim().is_empty()) {
            return Err(t.error(key, "must say why the checks cannot see the perturbation"));
        }
    }
    let cases = match road {
        Road::Over(names) => cases::over_cases(
            &t,
            dir,
            &names,
            &|file| load_depth(file, machine_override, depth + 1),
            depth,
            &machine_overrides,
            sweep.as_ref(),
        )?,
        Road::Own(spec) => match &road_sweep {
            Some(grid) => cases::road_sweep_cases(&t, &machine, &spec, grid, initial, timing.duration_s)?,
            None => cases::own_cases(&t, &machine, spec, sweep.as_ref(), initial, timing.duration_s)?,
        },
    };
    if let (Some(c), Some(shortest)) = (&control, cases.iter().map(|c| c.duration_s).min_by(f64::total_cmp)) {
        c.check_run_length(shortest)
            .map_err(|ridecheck_machine::KeyError { key, reason }| t.error(&format!("controller.{key}"), reason))?;
    }
    outputs::check_runs_give_outputs(&t, &outputs, sweep.as_ref(), &cases)?;
    check_output_step_of_cases(&t, &timing, &cases)?;
    coverage::check_cases_measure_something(&t, &cases, timing.output_dt_s)?;
    t.finish()?;
    Ok(Scenario {
        name,
        file: path.to_path_buf(),
        description,
        cites,
        machine_file,
        machine_overrides,
        machine,
        dt_s: timing.dt_s,
        substeps: timing.substeps,
        output_dt_s: timing.output_dt_s,
        output_dt_given: timing.output_dt_given,
        outputs,
        focus,
        sweep,
        road_sweep,
        spectral_segment_s,
        comfort_exposure_h,
        comfort_window_start_s,
        cases,
        reference,
        readings,
        checks,
        control,
        study,
    })
}

/// `machine`: the machine file (relative to the scenario's folder, or `--machine`) and the machine.
fn read_machine(
    t: &mut TomlTable,
    dir: &Path,
    machine_override: Option<&Path>,
) -> Result<(PathBuf, Machine), LoadError> {
    let machine_rel = t.string("machine")?;
    let machine_file = match machine_override {
        Some(p) => p.to_path_buf(),
        None => lexically_normal(&dir.join(&machine_rel)),
    };
    match Machine::load(&machine_file) {
        Ok(m) => Ok((machine_file, m)),
        Err(LoadError::Io { file, reason }) => {
            let key = if machine_override.is_some() {
                "machine (--machine)"
            } else {
                "machine"
            };
            Err(t.error(
                key,
                format!("cannot read the machine file {}: {reason}", file.display()),
            ))
        }
        Err(e) => Err(e),
    }
}

/// The timing keys of a scenario.
struct Timing {
    /// `duration_s`; infinite with `over`, where each case keeps the duration of its own file.
    duration_s: f64,
    /// `dt_s`, the twin's step.
    dt_s: Option<f64>,
    /// `substeps` of the twin.
    substeps: Option<usize>,
    /// `output_dt_s`, the sample step of both traces.
    output_dt_s: f64,
    /// Whether the file gives `output_dt_s`.
    output_dt_given: bool,
}

/// `duration_s`, `dt_s`, `substeps` and `output_dt_s`.
fn read_timing(t: &mut TomlTable) -> Result<Timing, LoadError> {
    // With `over`, each case keeps the duration of the scenario it comes from.
    let duration_s = if t.has("over") {
        if t.has("duration_s") {
            return Err(t.error("duration_s", "not used with `over`: each case keeps its own duration"));
        }
        f64::INFINITY
    } else {
        t.positive("duration_s")?
    };
    let dt_s = match t.opt_f64("dt_s")? {
        Some(x) if x <= 0.0 => return Err(t.error("dt_s", format!("must be > 0, found {x}"))),
        x => x,
    };
    let substeps = match t.opt_usize("substeps")? {
        Some(0) => return Err(t.error("substeps", "must be >= 1, found 0")),
        x => x,
    };
    let given = t.opt_f64("output_dt_s")?;
    let output_dt_s = match given {
        Some(x) if x <= 0.0 || x > duration_s / MIN_SAMPLES_PER_RUN => {
            return Err(t.error(
                "output_dt_s",
                format!(
                    "must be > 0 and at most duration_s / {MIN_SAMPLES_PER_RUN} = {}, found {x}",
                    duration_s / MIN_SAMPLES_PER_RUN
                ),
            ));
        }
        Some(x) => x,
        // The default obeys the same rule: a run shorter than ten default steps holds too few
        // samples to measure anything.
        None if DEFAULT_OUTPUT_DT_S > duration_s / MIN_SAMPLES_PER_RUN => {
            return Err(t.error(
                "duration_s",
                format!(
                    "{duration_s} s is shorter than {MIN_SAMPLES_PER_RUN} samples of the default output step \
                     {DEFAULT_OUTPUT_DT_S} s (output_dt_s <= duration_s / {MIN_SAMPLES_PER_RUN}): give \
                     duration_s >= {} or output_dt_s <= {}",
                    DEFAULT_OUTPUT_DT_S * MIN_SAMPLES_PER_RUN,
                    duration_s / MIN_SAMPLES_PER_RUN
                ),
            ));
        }
        None => DEFAULT_OUTPUT_DT_S,
    };
    Ok(Timing {
        duration_s,
        dt_s,
        substeps,
        output_dt_s,
        output_dt_given: given.is_some(),
    })
}

/// With `over`, each case keeps its own file's duration: the output step (given or default) must
/// leave ten samples in the shortest of them too.
fn check_output_step_of_cases(t: &TomlTable, timing: &Timing, cases: &[super::Case]) -> Result<(), LoadError> {
    let Some(shortest) = cases.iter().map(|c| c.duration_s).min_by(f64::total_cmp) else {
        return Ok(());
    };
    if timing.output_dt_s > shortest / MIN_SAMPLES_PER_RUN {
        return Err(t.error(
            "output_dt_s",
            format!(
                "{} s{} leaves fewer than {MIN_SAMPLES_PER_RUN} samples in the shortest case ({shortest} s): \
                 at most {} s",
                timing.output_dt_s,
                if timing.output_dt_given { "" } else { " (the default)" },
                shortest / MIN_SAMPLES_PER_RUN
            ),
        ));
    }
    Ok(())
}

/// `[machine_overrides]`: numeric machine keys ([`ridecheck_machine::NUMERIC_KEYS`]) set by
/// [`Machine::set_key`], which checks each value by the key's rule. Returns the machine with the
/// overrides applied and the overrides as written.
fn read_overrides(t: &mut TomlTable, base: &Machine) -> Result<(Machine, Vec<(String, f64)>), LoadError> {
    let mut machine = base.clone();
    let mut overrides = Vec::new();
    if let Some(mut o) = t.opt_table("machine_overrides")? {
        for key in o.keys() {
            let value = o.f64(&key)?;
            machine
                .set_key(&key, value)
                .map_err(|reason| o.error(&key, reason.to_string()))?;
            overrides.push((key, value));
        }
        o.finish()?;
    }
    Ok((machine, overrides))
}

/// `[initial]`: q and qd about static equilibrium (default rest).
fn read_initial(t: &mut TomlTable) -> Result<InitialState, LoadError> {
    let Some(mut i) = t.opt_table("initial")? else {
        return Ok(InitialState::REST);
    };
    let vec3 = |i: &mut TomlTable, key: &str| -> Result<[f64; 3], LoadError> {
        match i.opt_f64_list(key)? {
            None => Ok([0.0; 3]),
            Some(v) if v.len() == 3 => Ok([v[0], v[1], v[2]]),
            Some(v) => Err(i.error(key, format!("needs 3 numbers (z, th1, th2), found {}", v.len()))),
        }
    };
    let vec4 = |i: &mut TomlTable, key: &str| -> Result<[f64; 4], LoadError> {
        match i.opt_f64_list(key)? {
            None => Ok([0.0; 4]),
            Some(v) if v.len() == 4 => Ok([v[0], v[1], v[2], v[3]]),
            Some(v) => Err(i.error(
                key,
                format!("needs 4 numbers, one per wheel (fd, fs, sd, ss), found {}", v.len()),
            )),
        }
    };
    let state = InitialState {
        q: vec3(&mut i, "q")?,
        qd: vec3(&mut i, "qd")?,
        // The wheels of an axle suspension (docs/seven-dof.md): heights above their static
        // position and velocities; refused on a machine without one (`read_machine` stage).
        wheel_q_m: vec4(&mut i, "wheel_q_m")?,
        wheel_qd_m_s: vec4(&mut i, "wheel_qd_m_s")?,
    };
    i.finish()?;
    Ok(state)
}

/// `over` or `[terrain]`, exactly one of them.
fn read_road(t: &mut TomlTable) -> Result<Road, LoadError> {
    let over = t.opt_string_list("over")?;
    match (t.opt_table("terrain")?, over) {
        (Some(_), Some(_)) => Err(t.error("over", "give either `over` or a [terrain] table, not both")),
        (None, None) => Err(t.error("terrain", "missing (a [terrain] table or `over` is required)")),
        (Some(mut tt), None) => {
            let spec = TerrainSpec::from_table(&mut tt)?;
            tt.finish()?;
            Ok(Road::Own(spec))
        }
        (None, Some(names)) => Ok(Road::Over(names)),
    }
}

/// `[spectral]` (sampled roads only): `segment_s`, the Welch segment of the response estimates
/// (default [`crate::spectral::DEFAULT_SEGMENT_S`]), at most half the run.
fn read_spectral(t: &mut TomlTable, road: &Road, duration_s: f64) -> Result<f64, LoadError> {
    let default = crate::spectral::DEFAULT_SEGMENT_S;
    let Some(mut s) = t.opt_table("spectral")? else {
        return Ok(default);
    };
    if !matches!(road, Road::Own(spec) if spec.is_sampled()) {
        return Err(t.error(
            "spectral",
            "only for a sampled road ([terrain] kind = \"iso8608\" or \"profile\")",
        ));
    }
    let segment_s = s.opt_f64("segment_s")?.unwrap_or(default);
    if !(segment_s > 0.0 && segment_s <= 0.5 * duration_s) {
        return Err(s.error(
            "segment_s",
            format!("must be > 0 and at most half of duration_s ({duration_s} s), found {segment_s}"),
        ));
    }
    s.finish()?;
    Ok(segment_s)
}

/// `[comfort]` (scenarios with a road): `exposure_h`, the operator's daily exposure to this ride, h,
/// for the daily exposure A(8) and the daily VDV against Directive 2002/44/EC. Without it the
/// comfort table has no daily exposure (a bump or a test road says nothing of a working day).
/// `window_start_s`, s >= 0: where the comfort window opens (default: the road kind's, see
/// [`crate::comfort::window`]); a window that opens at or after the end of a run is refused when
/// the run is made.
fn read_comfort(t: &mut TomlTable, road: &Road) -> Result<(Option<f64>, Option<f64>), LoadError> {
    let Some(mut c) = t.opt_table("comfort")? else {
        return Ok((None, None));
    };
    if matches!(road, Road::Own(TerrainSpec::Flat)) {
        return Err(t.error(
            "comfort",
            "only for a scenario with a road (ISO 2631-1 comfort at the seat needs a road input)",
        ));
    }
    let exposure_h = c.opt_f64("exposure_h")?;
    if let Some(h) = exposure_h
        && !(h.is_finite() && h > 0.0 && h <= 24.0)
    {
        return Err(c.error(
            "exposure_h",
            format!("a daily exposure time must be above 0 and at most 24 h, found {h}"),
        ));
    }
    let window_start_s = c.opt_f64("window_start_s")?;
    if let Some(t0) = window_start_s
        && !(t0.is_finite() && t0 >= 0.0)
    {
        return Err(c.error(
            "window_start_s",
            format!(
                "the comfort window must open at a finite time >= 0 s, found {}",
                ridecheck_machine::toml_table::show(t0)
            ),
        ));
    }
    c.finish()?;
    Ok((exposure_h, window_start_s))
}

/// `a/b/../c` as `a/c` (lexically, for messages and reports; `..` at the start is kept).
pub(super) fn lexically_normal(path: &Path) -> PathBuf {
    use std::path::Component;
    let mut out: Vec<Component> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.last(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    if out.is_empty() {
        PathBuf::from(".")
    } else {
        out.iter().collect()
    }
}
