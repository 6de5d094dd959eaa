//! The runs of a scenario ([`Case`]): one on its own road, one per sweep value, or one per sibling
//! scenario named in `over` (each with this scenario's machine overrides on top of its own).

use std::path::Path;

use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{InitialState, LoadError, Machine, RoadClass, Terrain, TerrainSpec};

use super::{Case, RoadPoint, RoadSweep, Scenario, Sweep};

/// Where the runs of a scenario drive: its own `[terrain]`, or the cases of sibling scenarios.
pub(super) enum Road {
    /// `[terrain]`.
    Own(TerrainSpec),
    /// `over = [...]`: the names of sibling scenario files.
    Over(Vec<String>),
}

/// The road placed for `machine` and a run of `duration_s`; an error on `terrain.<key>` when a key of
/// the road is at fault (a sampled road too short), on `duration_s` when the run is, else on
/// `terrain` naming the machine key.
fn resolve(t: &TomlTable, machine: &Machine, spec: &TerrainSpec, duration_s: f64) -> Result<Terrain, LoadError> {
    spec.resolve_run(machine, duration_s)
        .map_err(|ridecheck_machine::KeyError { key, reason }| {
            if key == "duration_s" {
                t.error(key, reason)
            } else if ridecheck_machine::is_machine_key(key) {
                t.error(
                    "terrain",
                    format!("cannot place the road for machine {}: `{key}` {reason}", machine.name),
                )
            } else {
                t.error(&format!("terrain.{key}"), reason)
            }
        })
}

/// The cases of a scenario with its own `[terrain]`: one run, or one per sweep value.
pub(super) fn own_cases(
    t: &TomlTable,
    machine: &Machine,
    spec: TerrainSpec,
    sweep: Option<&Sweep>,
    initial: InitialState,
    duration_s: f64,
) -> Result<Vec<Case>, LoadError> {
    let Some(s) = sweep else {
        return Ok(vec![Case {
            case: None,
            source: t.file().to_path_buf(),
            parameter: None,
            machine: machine.clone(),
            terrain: resolve(t, machine, &spec, duration_s)?,
            terrain_spec: spec,
            initial,
            duration_s,
            twin: true,
            road_point: None,
        }]);
    };
    s.values
        .iter()
        .zip(&s.twin)
        .map(|(&v, &twin)| {
            let mut m = machine.clone();
            m.set_key(s.parameter.key(), v)
                .expect("sweep values are checked by the key's rule when read");
            Ok(Case {
                case: None,
                source: t.file().to_path_buf(),
                parameter: Some((s.parameter, v)),
                terrain: resolve(t, &m, &spec, duration_s)?,
                machine: m,
                terrain_spec: spec.clone(),
                initial,
                duration_s,
                twin,
                road_point: None,
            })
        })
        .collect()
}

/// The cases of `over = [names]`: the single run of each sibling scenario file (found beside this
/// one and read by `load`, the loader of a sibling file), with this scenario's machine overrides
/// applied on top of the sibling's machine.
pub(super) fn over_cases(
    t: &TomlTable,
    dir: &Path,
    names: &[String],
    load: &dyn Fn(&Path) -> Result<Scenario, LoadError>,
    depth: usize,
    machine_overrides: &[(String, f64)],
    sweep: Option<&Sweep>,
) -> Result<Vec<Case>, LoadError> {
    if depth > 0 {
        return Err(t.error("over", "a scenario named in `over` cannot itself use `over`"));
    }
    if sweep.is_some() {
        return Err(t.error("sweep", "cannot be combined with `over`"));
    }
    if names.is_empty() {
        return Err(t.error("over", "must name at least one scenario"));
    }
    if let Some((i, n)) = names.iter().enumerate().find(|(i, n)| names[..*i].contains(n)) {
        return Err(t.error(
            "over",
            format!(
                "`{n}` is named twice (entries {} and {}): its run and checks would count twice",
                names.iter().position(|m| m == n).unwrap_or(0) + 1,
                i + 1
            ),
        ));
    }
    let mut cases = Vec::new();
    for n in names {
        let file = dir.join(format!("{n}.toml"));
        if !file.exists() {
            return Err(t.error("over", format!("no scenario file {}", file.display())));
        }
        let other = load(&file)?;
        if other.cases.len() != 1 || other.sweep.is_some() {
            return Err(t.error("over", format!("`{n}` must be a single-run scenario")));
        }
        let base = &other.cases[0];
        let mut m = base.machine.clone();
        for (key, value) in machine_overrides {
            m.set_key(key, *value)
                .expect("overrides are checked by the key's rule when read");
        }
        let terrain = resolve(t, &m, &base.terrain_spec, base.duration_s)?;
        cases.push(Case {
            case: Some(n.clone()),
            source: file.clone(),
            parameter: None,
            machine: m,
            terrain_spec: base.terrain_spec.clone(),
            terrain,
            initial: base.initial,
            duration_s: base.duration_s,
            twin: true,
            road_point: None,
        });
    }
    Ok(cases)
}

/// Most points of a `[road_sweep]`: each runs the analytic model and a twin, so the grid is bounded
/// like a `[sweep]` ([`super::MAX_SWEEP_POINTS`]).
const MAX_ROAD_SWEEP_POINTS: usize = super::MAX_SWEEP_POINTS;

/// `[road_sweep]`: `classes` (ISO 8608 letters) and `speeds_km_h` (> 0), for an ISO 8608 road only
/// and not with a `[sweep]`.
pub(super) fn read_road_sweep(
    t: &mut TomlTable,
    road: &Road,
    sweep: Option<&Sweep>,
) -> Result<Option<RoadSweep>, LoadError> {
    let Some(mut s) = t.opt_table("road_sweep")? else {
        return Ok(None);
    };
    if !matches!(road, Road::Own(TerrainSpec::Random(_))) {
        return Err(t.error("road_sweep", "needs an ISO 8608 road: [terrain] kind = \"iso8608\""));
    }
    if sweep.is_some() {
        return Err(t.error("road_sweep", "cannot be combined with [sweep]"));
    }
    let letters = s.opt_string_list("classes")?.unwrap_or_default();
    if letters.is_empty() {
        return Err(s.error("classes", "must list at least one class (A to H)"));
    }
    let mut classes = Vec::new();
    for l in &letters {
        classes.push(l.parse::<RoadClass>().map_err(|e| s.error("classes", e.to_string()))?);
    }
    if let Some((i, l)) = letters.iter().enumerate().find(|(i, l)| letters[..*i].contains(l)) {
        return Err(s.error(
            "classes",
            format!(
                "class `{l}` is listed twice (entry {}): its points would run and count twice",
                i + 1
            ),
        ));
    }
    let speeds_km_h = s.opt_f64_list("speeds_km_h")?.unwrap_or_default();
    if speeds_km_h.is_empty() {
        return Err(s.error("speeds_km_h", "must list at least one speed"));
    }
    if let Some(v) = speeds_km_h.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(s.error("speeds_km_h", format!("every speed must be > 0, found {v}")));
    }
    if let Some((i, v)) = speeds_km_h
        .iter()
        .enumerate()
        .find(|(i, v)| speeds_km_h[..*i].contains(v))
    {
        return Err(s.error(
            "speeds_km_h",
            format!(
                "the speed {v} km/h is listed twice (entry {}): its points would run and count twice",
                i + 1
            ),
        ));
    }
    if classes.len() * speeds_km_h.len() > MAX_ROAD_SWEEP_POINTS {
        return Err(s.error(
            "speeds_km_h",
            format!(
                "{} classes x {} speeds = {} points, more than {MAX_ROAD_SWEEP_POINTS}",
                classes.len(),
                speeds_km_h.len(),
                classes.len() * speeds_km_h.len()
            ),
        ));
    }
    s.finish()?;
    Ok(Some(RoadSweep { classes, speeds_km_h }))
}

/// The cases of a `[road_sweep]`: one per class and speed (classes outer), each the road of the file
/// with the class's Gd(n0), the machine at the speed; the analytic model and the unilateral twin run.
pub(super) fn road_sweep_cases(
    t: &TomlTable,
    machine: &Machine,
    spec: &TerrainSpec,
    grid: &RoadSweep,
    initial: InitialState,
    duration_s: f64,
) -> Result<Vec<Case>, LoadError> {
    let TerrainSpec::Random(road) = spec else {
        unreachable!("read_road_sweep admits ISO 8608 roads only")
    };
    let mut cases = Vec::new();
    for &class in &grid.classes {
        for &speed_km_h in &grid.speeds_km_h {
            let mut m = machine.clone();
            m.set_key("speed_km_h", speed_km_h)
                .map_err(|reason| t.error("road_sweep.speeds_km_h", reason.to_string()))?;
            let spec = TerrainSpec::Random(ridecheck_machine::RandomRoad {
                class: Some(class),
                gd_n0_m3: class.gd_n0_m3(),
                ..*road
            });
            cases.push(Case {
                case: Some(format!("class_{}_{speed_km_h}km_h", class.letter())),
                source: t.file().to_path_buf(),
                parameter: None,
                terrain: resolve(t, &m, &spec, duration_s)?,
                machine: m,
                terrain_spec: spec,
                initial,
                duration_s,
                twin: false,
                road_point: Some(RoadPoint { class, speed_km_h }),
            });
        }
    }
    Ok(cases)
}
