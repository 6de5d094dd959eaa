//! Scenario files (`validation/scenarios/*.toml`): one per item of the paper.
//!
//! # Format
//! Every key is required unless marked optional; unknown keys, missing keys and impossible values are
//! rejected with a [`LoadError`] naming the file and the key.
//! ```toml
//! description = "free vibration of Fig. 2 with c = 0"  # for the report
//! cites = "Fig. 2, eq. (7)"                           # the paper's equation or figure
//! machine = "../machines/mmt45.toml"                  # relative to THIS file (--machine overrides)
//! duration_s = 2.0                                    # simulated time per run (not with `over`)
//! dt_s = 1e-4                                         # optional: twin step (default the twin's; --dt overrides)
//! substeps = 4                                        # optional: twin substeps (default the twin's)
//! output_dt_s = 1e-3                                  # optional: sample step of both traces (default 1e-3)
//! outputs = ["max_error_over_peak", "peak_z_m"]       # quantities computed and reported
//! focus = "heave"                                     # optional: heave, pitch, roll, accel or tire_load (recording)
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
//! [reference]                                         # optional: the paper's printed values, per quantity
//! peak_dlc = 1.6
//! [[check]]                                           # any number
//! quantity = "max_error_over_peak"                    # one of `outputs`
//! coordinates = ["heave"]                             # optional filter (heave, pitch, roll)
//! error = "relative"                                  # optional: relative (default) or absolute
//! tolerance = 1e-3
//! why = "reason for this tolerance"
//! ```
//! `machine` paths are relative to the scenario file so that the folder can be run from anywhere.

use std::path::{Path, PathBuf};

use ridecheck_machine::toml_table::{self, TomlTable};
use ridecheck_machine::{Coord, Focus, InitialState, LoadError, Machine, Terrain, TerrainSpec};

/// Default sample step of the traces that are compared, s: fine enough for the 200 rad/s pitch mode
/// (31 samples per period), coarse enough to keep 10 s runs small.
pub const DEFAULT_OUTPUT_DT_S: f64 = 1e-3;

/// Quantities of the modes identified from a free response.
pub const MODE_QUANTITIES: [&str; 9] = [
    "p_heave_rad_s",
    "p_pitch_rad_s",
    "p_roll_rad_s",
    "pd_heave_rad_s",
    "pd_pitch_rad_s",
    "pd_roll_rad_s",
    "zeta_heave",
    "zeta_pitch",
    "zeta_roll",
];

/// Quantities of a time history.
pub const TIME_QUANTITIES: [&str; 7] = [
    "max_error_over_peak",
    "nrms_error",
    "peak_z_m",
    "peak_pitch_rad",
    "peak_roll_rad",
    "peak_accel_m_s2",
    "rms_accel_m_s2",
];

/// Dynamic load coefficients per tire (eq. 9).
pub const DLC_QUANTITIES: [&str; 2] = ["peak_dlc", "rms_dlc"];

/// Sensitivities over a stiffness sweep (Fig. 3).
pub const SWEEP_QUANTITIES: [&str; 3] = ["dlnp_dlnk_heave", "dlnp_dlnk_pitch", "dlnp_dlnk_roll"];

/// Machine keys a scenario may override (all numeric keys of a machine file).
pub const OVERRIDABLE_KEYS: [&str; 10] = [
    "mass_kg",
    "j1_pitch_kg_m2",
    "j2_roll_kg_m2",
    "k_n_m",
    "c_n_s_m",
    "l1_m",
    "l2_m",
    "half_track_m",
    "speed_km_h",
    "g_m_s2",
];

/// How a check measures the error of a quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// |twin - analytic| / |analytic| (metrics that are errors already are used as they are).
    Relative,
    /// |twin - analytic|.
    Absolute,
}

impl ErrorKind {
    /// `relative` or `absolute`.
    pub fn name(self) -> &'static str {
        match self {
            ErrorKind::Relative => "relative",
            ErrorKind::Absolute => "absolute",
        }
    }
}

/// One check of a scenario file.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckSpec {
    /// The quantity checked.
    pub quantity: String,
    /// Only these coordinates (empty: all).
    pub coordinates: Vec<Coord>,
    /// How the error is measured.
    pub error: ErrorKind,
    /// Largest error that passes.
    pub tolerance: f64,
    /// Why this tolerance.
    pub why: String,
}

/// The swept machine parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// `k_n_m` or `c_n_s_m`.
    pub parameter: String,
    /// Values, in order.
    pub values: Vec<f64>,
    /// Whether the twin runs at each value.
    pub twin: Vec<bool>,
}

/// One run of both models: a machine, a road, an initial state and a duration.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The case name for multi-case scenarios (the sibling scenario it came from), else `None`.
    pub case: Option<String>,
    /// The swept parameter and its value, for sweep points.
    pub parameter: Option<(String, f64)>,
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
    /// Quantities computed.
    pub outputs: Vec<String>,
    /// Quantity to show beside the 3-D view.
    pub focus: String,
    /// The sweep, if any.
    pub sweep: Option<Sweep>,
    /// The runs.
    pub cases: Vec<Case>,
    /// The paper's printed values, (quantity, value).
    pub reference: Vec<(String, f64)>,
    /// Checks.
    pub checks: Vec<CheckSpec>,
}

impl Scenario {
    /// Whether the scenario identifies modes (and so needs free responses).
    pub fn wants_modes(&self) -> bool {
        self.outputs.iter().any(|o| MODE_QUANTITIES.contains(&o.as_str()))
    }

    /// Whether `quantity` is one of the outputs.
    pub fn wants(&self, quantity: &str) -> bool {
        self.outputs.iter().any(|o| o == quantity)
    }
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

/// Loads a scenario file. `machine_override` replaces the machine file the scenario names.
pub fn load(path: &Path, machine_override: Option<&Path>) -> Result<Scenario, LoadError> {
    load_depth(path, machine_override, 0)
}

fn coord_by_name(name: &str) -> Option<Coord> {
    Coord::ALL.into_iter().find(|c| c.name() == name)
}

fn load_depth(path: &Path, machine_override: Option<&Path>, depth: usize) -> Result<Scenario, LoadError> {
    let mut t = toml_table::read_file(path)?;
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let description = t.string("description")?;
    let cites = t.string("cites")?;
    let machine_rel = t.string("machine")?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let machine_file = match machine_override {
        Some(p) => p.to_path_buf(),
        None => lexically_normal(&dir.join(&machine_rel)),
    };
    let base_machine = match Machine::load(&machine_file) {
        Ok(m) => m,
        Err(LoadError::Io { file, reason }) => {
            let key = if machine_override.is_some() {
                "machine (--machine)"
            } else {
                "machine"
            };
            return Err(t.error(
                key,
                format!("cannot read the machine file {}: {reason}", file.display()),
            ));
        }
        Err(e) => return Err(e),
    };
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
    let output_dt_s = match t.opt_f64("output_dt_s")? {
        Some(x) if x <= 0.0 || x > duration_s / 10.0 => {
            return Err(t.error(
                "output_dt_s",
                format!(
                    "must be > 0 and at most duration_s / 10 = {}, found {x}",
                    duration_s / 10.0
                ),
            ));
        }
        Some(x) => x,
        None => DEFAULT_OUTPUT_DT_S,
    };
    let outputs = t
        .opt_string_list("outputs")?
        .ok_or_else(|| t.error("outputs", "missing (a list of quantity names is required)"))?;
    let known: Vec<&str> = MODE_QUANTITIES
        .iter()
        .chain(&TIME_QUANTITIES)
        .chain(&DLC_QUANTITIES)
        .chain(&SWEEP_QUANTITIES)
        .copied()
        .collect();
    for o in &outputs {
        if !known.contains(&o.as_str()) {
            return Err(t.error(
                "outputs",
                format!("unknown quantity `{o}` (known: {})", known.join(", ")),
            ));
        }
    }
    if outputs.is_empty() {
        return Err(t.error("outputs", "must name at least one quantity"));
    }
    let focus = match t.opt_string("focus")? {
        None => Focus::default().name().to_string(),
        Some(f) if Focus::from_name(&f).is_some() => f,
        Some(f) => {
            let names: Vec<&str> = Focus::ALL.iter().map(|f| f.name()).collect();
            return Err(t.error("focus", format!("`{f}` is not one of {}", names.join(", "))));
        }
    };

    // Machine overrides.
    let mut machine_overrides = Vec::new();
    let mut machine = base_machine.clone();
    if let Some(mut o) = t.opt_table("machine_overrides")? {
        for key in o.keys() {
            if !OVERRIDABLE_KEYS.contains(&key.as_str()) {
                return Err(o.error(
                    &key,
                    format!("not a numeric machine key (known: {})", OVERRIDABLE_KEYS.join(", ")),
                ));
            }
            let value = o.f64(&key)?;
            set_machine_key(&mut machine, &key, value);
            if let Err((_, reason)) = machine.check() {
                return Err(o.error(&key, reason));
            }
            machine_overrides.push((key, value));
        }
        o.finish()?;
    }

    let initial = match t.opt_table("initial")? {
        None => InitialState::REST,
        Some(mut i) => {
            let vec3 = |i: &mut TomlTable, key: &str| -> Result<[f64; 3], LoadError> {
                match i.opt_f64_list(key)? {
                    None => Ok([0.0; 3]),
                    Some(v) if v.len() == 3 => Ok([v[0], v[1], v[2]]),
                    Some(v) => Err(i.error(key, format!("needs 3 numbers (z, th1, th2), found {}", v.len()))),
                }
            };
            let state = InitialState {
                q: vec3(&mut i, "q")?,
                qd: vec3(&mut i, "qd")?,
            };
            i.finish()?;
            state
        }
    };

    let over = t.opt_string_list("over")?;
    let terrain_spec = match (t.opt_table("terrain")?, &over) {
        (Some(_), Some(_)) => return Err(t.error("over", "give either `over` or a [terrain] table, not both")),
        (None, None) => return Err(t.error("terrain", "missing (a [terrain] table or `over` is required)")),
        (Some(mut tt), None) => {
            let spec = TerrainSpec::from_table(&mut tt)?;
            tt.finish()?;
            Some(spec)
        }
        (None, Some(_)) => None,
    };

    let sweep = match t.opt_table("sweep")? {
        None => None,
        Some(mut s) => {
            let parameter = s.choice("parameter", &["k_n_m", "c_n_s_m"])?;
            let values = match s.opt_f64_list("values")? {
                Some(v) => {
                    if s.has("from") || s.has("to") || s.has("step") {
                        return Err(s.error("values", "give either `values` or from / to / step, not both"));
                    }
                    v
                }
                None => {
                    let from = s.positive("from")?;
                    let to = s.positive("to")?;
                    let step = s.positive("step")?;
                    if to < from {
                        return Err(s.error("to", format!("must be >= from = {from}, found {to}")));
                    }
                    let n = ((to - from) / step + 1e-9).floor() as usize;
                    (0..=n).map(|i| from + i as f64 * step).collect()
                }
            };
            if values.is_empty() {
                return Err(s.error("values", "must hold at least one value"));
            }
            for &v in &values {
                let ok = if parameter == "k_n_m" { v > 0.0 } else { v >= 0.0 };
                if !ok {
                    return Err(s.error("values", format!("impossible {parameter} = {v}")));
                }
            }
            let twin = match s.opt_f64_list("twin_at")? {
                None => vec![true; values.len()],
                Some(at) => {
                    let mut flags = vec![false; values.len()];
                    for a in at {
                        // Sweep values are built by addition; match within a part per billion.
                        match values.iter().position(|v| (v - a).abs() <= 1e-9 * v.abs().max(1.0)) {
                            Some(i) => flags[i] = true,
                            None => return Err(s.error("twin_at", format!("{a} is not one of the sweep values"))),
                        }
                    }
                    flags
                }
            };
            s.finish()?;
            Some(Sweep {
                parameter,
                values,
                twin,
            })
        }
    };

    let mut reference = Vec::new();
    if let Some(mut r) = t.opt_table("reference")? {
        for key in r.keys() {
            if !outputs.contains(&key) {
                return Err(r.error(&key, "a reference value must be for one of `outputs`"));
            }
            let v = r.f64(&key)?;
            reference.push((key, v));
        }
        r.finish()?;
    }

    let mut checks = Vec::new();
    for mut c in t.opt_table_list("check")? {
        let quantity = c.string("quantity")?;
        if !outputs.contains(&quantity) {
            return Err(c.error(
                "quantity",
                format!("`{quantity}` is not one of `outputs` ({})", outputs.join(", ")),
            ));
        }
        let coordinates = match c.opt_string_list("coordinates")? {
            None => Vec::new(),
            Some(names) => names
                .iter()
                .map(|n| {
                    coord_by_name(n).ok_or_else(|| c.error("coordinates", format!("`{n}` is not heave, pitch or roll")))
                })
                .collect::<Result<Vec<_>, _>>()?,
        };
        let error = match c.opt_string("error")?.as_deref() {
            None | Some("relative") => ErrorKind::Relative,
            Some("absolute") => ErrorKind::Absolute,
            Some(other) => return Err(c.error("error", format!("`{other}` is not relative or absolute"))),
        };
        let tolerance = c.positive("tolerance")?;
        let why = c.string("why")?;
        if why.trim().is_empty() {
            return Err(c.error("why", "must give the reason for the tolerance"));
        }
        c.finish()?;
        checks.push(CheckSpec {
            quantity,
            coordinates,
            error,
            tolerance,
            why,
        });
    }

    // Cases.
    let resolve = |t: &TomlTable, machine: &Machine, spec: &TerrainSpec| -> Result<Terrain, LoadError> {
        spec.resolve(machine).map_err(|(key, reason)| {
            t.error(
                "terrain",
                format!("cannot place the road for machine {}: `{key}` {reason}", machine.name),
            )
        })
    };
    let mut cases = Vec::new();
    if let Some(names) = &over {
        if depth > 0 {
            return Err(t.error("over", "a scenario named in `over` cannot itself use `over`"));
        }
        if sweep.is_some() {
            return Err(t.error("sweep", "cannot be combined with `over`"));
        }
        if names.is_empty() {
            return Err(t.error("over", "must name at least one scenario"));
        }
        for n in names {
            let file = dir.join(format!("{n}.toml"));
            if !file.exists() {
                return Err(t.error("over", format!("no scenario file {}", file.display())));
            }
            let other = load_depth(&file, machine_override, depth + 1)?;
            if other.cases.len() != 1 || other.sweep.is_some() {
                return Err(t.error("over", format!("`{n}` must be a single-run scenario")));
            }
            let base = &other.cases[0];
            let mut m = base.machine.clone();
            for (key, value) in &machine_overrides {
                set_machine_key(&mut m, key, *value);
            }
            let terrain = resolve(&t, &m, &base.terrain_spec)?;
            cases.push(Case {
                case: Some(n.clone()),
                parameter: None,
                machine: m,
                terrain_spec: base.terrain_spec,
                terrain,
                initial: base.initial,
                duration_s: base.duration_s,
                twin: true,
            });
        }
    } else {
        let spec = terrain_spec.expect("checked above");
        match &sweep {
            None => {
                let terrain = resolve(&t, &machine, &spec)?;
                cases.push(Case {
                    case: None,
                    parameter: None,
                    machine: machine.clone(),
                    terrain_spec: spec,
                    terrain,
                    initial,
                    duration_s,
                    twin: true,
                });
            }
            Some(s) => {
                for (&v, &twin) in s.values.iter().zip(&s.twin) {
                    let mut m = machine.clone();
                    set_machine_key(&mut m, &s.parameter, v);
                    let terrain = resolve(&t, &m, &spec)?;
                    cases.push(Case {
                        case: None,
                        parameter: Some((s.parameter.clone(), v)),
                        machine: m,
                        terrain_spec: spec,
                        terrain,
                        initial,
                        duration_s,
                        twin,
                    });
                }
            }
        }
    }

    // Consistency of outputs with the runs.
    let wants_modes = outputs.iter().any(|o| MODE_QUANTITIES.contains(&o.as_str()));
    if wants_modes {
        for c in &cases {
            if !matches!(c.terrain, Terrain::Flat) {
                return Err(t.error(
                    "outputs",
                    "mode quantities need a free response: [terrain] kind = \"flat\"",
                ));
            }
            if (0..3).any(|i| c.initial.q[i] == 0.0 && c.initial.qd[i] == 0.0) {
                return Err(t.error(
                    "initial",
                    "mode quantities need every coordinate excited (a nonzero q or qd for each)",
                ));
            }
        }
    }
    let wants_sens = outputs.iter().any(|o| SWEEP_QUANTITIES.contains(&o.as_str()));
    if wants_sens {
        match &sweep {
            Some(s) if s.parameter == "k_n_m" && s.values.len() >= 2 => {}
            _ => {
                return Err(t.error(
                    "outputs",
                    "dlnp_dlnk_* need a [sweep] over k_n_m with at least 2 values",
                ));
            }
        }
        if !wants_modes {
            return Err(t.error("outputs", "dlnp_dlnk_* need the pulsations p_*_rad_s among the outputs"));
        }
    }
    t.finish()?;
    Ok(Scenario {
        name,
        file: path.to_path_buf(),
        description,
        cites,
        machine_file,
        machine_overrides,
        machine,
        dt_s,
        substeps,
        output_dt_s,
        outputs,
        focus,
        sweep,
        cases,
        reference,
        checks,
    })
}

/// `a/b/../c` as `a/c` (lexically, for messages and reports; `..` at the start is kept).
fn lexically_normal(path: &Path) -> PathBuf {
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

/// Sets a numeric machine key (the names of a machine file; `speed_km_h` is converted to m/s).
fn set_machine_key(m: &mut Machine, key: &str, value: f64) {
    match key {
        "mass_kg" => m.mass_kg = value,
        "j1_pitch_kg_m2" => m.j1_pitch_kg_m2 = value,
        "j2_roll_kg_m2" => m.j2_roll_kg_m2 = value,
        "k_n_m" => m.k_n_m = value,
        "c_n_s_m" => m.c_n_s_m = value,
        "l1_m" => m.l1_m = value,
        "l2_m" => m.l2_m = value,
        "half_track_m" => m.half_track_m = value,
        "speed_km_h" => m.speed_m_s = value / 3.6,
        "g_m_s2" => m.g_m_s2 = value,
        _ => unreachable!("key checked against OVERRIDABLE_KEYS"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MACHINE: &str = r#"
name = "t"
mass_kg = 4000
j1_pitch_kg_m2 = 1000.0
j2_roll_kg_m2 = 1000.0
k_n_m = 2.5e6
c_n_s_m = 800.0
l1_m = 2.0
l2_m = 2.0
half_track_m = 1.0
speed_km_h = 20.0
g_m_s2 = 9.81
"#;

    const GOOD: &str = r#"
description = "free"
cites = "Fig. 2"
machine = "m.toml"
duration_s = 2.0
outputs = ["p_heave_rad_s", "max_error_over_peak"]
[machine_overrides]
c_n_s_m = 0.0
[initial]
qd = [0.1, 0.1, 0.1]
[terrain]
kind = "flat"
[[check]]
quantity = "p_heave_rad_s"
tolerance = 1e-3
why = "reason"
"#;

    fn dir_with(files: &[(&str, &str)]) -> PathBuf {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static N: AtomicUsize = AtomicUsize::new(0);
        let dir = std::env::temp_dir().join(format!(
            "ridecheck-scenario-test-{}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::SeqCst)
        ));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("m.toml"), MACHINE).unwrap();
        for (name, text) in files {
            std::fs::write(dir.join(name), text).unwrap();
        }
        dir
    }

    #[test]
    fn machine_paths_are_shown_without_dot_dot() {
        assert_eq!(
            lexically_normal(Path::new("validation/scenarios/../machines/m.toml")),
            PathBuf::from("validation/machines/m.toml")
        );
        assert_eq!(lexically_normal(Path::new("../m.toml")), PathBuf::from("../m.toml"));
        assert_eq!(lexically_normal(Path::new("./s/../m.toml")), PathBuf::from("m.toml"));
    }

    #[test]
    fn good_file_loads_with_overrides() {
        let dir = dir_with(&[("s.toml", GOOD)]);
        let s = load(&dir.join("s.toml"), None).unwrap();
        assert_eq!(s.name, "s");
        assert_eq!(s.cases.len(), 1);
        assert_eq!(s.cases[0].machine.c_n_s_m, 0.0);
        assert_eq!(s.cases[0].initial.qd, [0.1; 3]);
        assert!(s.wants_modes());
    }

    #[test]
    fn errors_name_file_and_key() {
        let cases = [
            (GOOD.replace("cites", "citez"), "cites"),
            (GOOD.replace("duration_s = 2.0", "duration_s = -2.0"), "duration_s"),
            (GOOD.replace("\"m.toml\"", "\"nope.toml\""), "machine"),
            (
                GOOD.replace("c_n_s_m = 0.0", "c_n_s_m = -1.0"),
                "machine_overrides.c_n_s_m",
            ),
            (GOOD.replace("c_n_s_m = 0.0", "color = 1.0"), "machine_overrides.color"),
            (GOOD.replace("tolerance = 1e-3", "tolerance = 0"), "check[0].tolerance"),
            (
                GOOD.replace("quantity = \"p_heave_rad_s\"", "quantity = \"peak_z_m\""),
                "check[0].quantity",
            ),
            (
                GOOD.replace("kind = \"flat\"", "kind = \"flat\"\nheight_m = 1"),
                "terrain.height_m",
            ),
            (GOOD.replace("qd = [0.1, 0.1, 0.1]", "qd = [0.1, 0.0, 0.1]"), "initial"),
        ];
        for (text, key) in cases {
            let dir = dir_with(&[("s.toml", &text)]);
            let err = load(&dir.join("s.toml"), None).unwrap_err();
            assert_eq!(err.key(), Some(key), "{err}");
            assert!(err.to_string().contains("s.toml: key"), "{err}");
        }
    }

    #[test]
    fn sweep_and_over() {
        let sweep = GOOD.replace(
            "[[check]]",
            "[sweep]\nparameter = \"k_n_m\"\nfrom = 3.5e5\nto = 4.5e5\nstep = 1e4\ntwin_at = [3.5e5, 4.0e5, 4.5e5]\n[[check]]",
        );
        let over = r#"
description = "dlc"
cites = "eq. (9)"
machine = "m.toml"
outputs = ["peak_dlc"]
over = ["s"]
[machine_overrides]
c_n_s_m = 800.0
[reference]
peak_dlc = 1.6
"#;
        let dir = dir_with(&[("s.toml", &sweep), ("d.toml", over)]);
        let s = load(&dir.join("s.toml"), None).unwrap();
        assert_eq!(s.cases.len(), 11);
        assert_eq!(s.cases.iter().filter(|c| c.twin).count(), 3);
        assert_eq!(s.cases[10].machine.k_n_m, 4.5e5);
        // A sweep is not a single run: `over` refuses it.
        let err = load(&dir.join("d.toml"), None).unwrap_err();
        assert_eq!(err.key(), Some("over"));
        std::fs::write(dir.join("s.toml"), GOOD).unwrap();
        let d = load(&dir.join("d.toml"), None).unwrap();
        assert_eq!(d.cases.len(), 1);
        assert_eq!(d.cases[0].machine.c_n_s_m, 800.0);
        assert_eq!(d.reference, vec![("peak_dlc".to_string(), 1.6)]);
    }
}
