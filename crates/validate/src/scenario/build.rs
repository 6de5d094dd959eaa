//! A scenario built in Rust ([`ScenarioBuilder`]): a machine, a road, an initial state, a run
//! length, the quantities and their checks, held to the rules a scenario file is held to (the same
//! stages check the runs, the output step and what the runs measure), without a file.

use std::path::{Path, PathBuf};

use ridecheck_machine::toml_table;
use ridecheck_machine::{InitialState, LoadError, Machine, TerrainSpec};
use ridecheck_record::{Focus, Quantity};

use super::checks::{MAX_RELATIVE_TOLERANCE, is_error_metric};
use super::{
    CheckSpec, DEFAULT_OUTPUT_DT_S, ErrorKind, MIN_SAMPLES_PER_RUN, Readings, STATISTICAL_Z_LIMIT, Scenario, cases,
    coverage, is_statistical, outputs,
};

/// A scenario of one run, built in Rust and handed to the entry point
/// ([`Scenarios::Built`](crate::entry::Scenarios::Built)); [`build`](ScenarioBuilder::build) checks
/// it as the loader checks a file (a [`LoadError`] names the scenario and the field).
///
/// The scenario's file, in reports and messages, is `<name> (built in Rust)`; its machine file is
/// the machine's name unless [`machine_file`](ScenarioBuilder::machine_file) names it.
#[derive(Debug, Clone)]
pub struct ScenarioBuilder {
    name: String,
    machine: Machine,
    machine_file: Option<PathBuf>,
    description: String,
    cites: String,
    road: TerrainSpec,
    initial: InitialState,
    duration_s: f64,
    output_dt_s: Option<f64>,
    dt_s: Option<f64>,
    outputs: Vec<Quantity>,
    focus: Focus,
    checks: Vec<CheckSpec>,
    study: bool,
}

impl ScenarioBuilder {
    /// A scenario `name` on `machine`: a flat road, from rest, 1 s, no outputs yet.
    pub fn new(name: &str, machine: Machine) -> ScenarioBuilder {
        ScenarioBuilder {
            name: name.to_string(),
            machine,
            machine_file: None,
            description: String::new(),
            cites: String::new(),
            road: TerrainSpec::Flat,
            initial: InitialState::REST,
            duration_s: 1.0,
            output_dt_s: None,
            dt_s: None,
            outputs: Vec::new(),
            focus: Focus::default(),
            checks: Vec::new(),
            study: false,
        }
    }

    /// What it is (`description`) and the paper's equation or figure (`cites`).
    pub fn describe(mut self, description: &str, cites: &str) -> Self {
        self.description = description.to_string();
        self.cites = cites.to_string();
        self
    }

    /// The file the machine came from, for the reports (and kept from being overwritten).
    pub fn machine_file(mut self, path: &Path) -> Self {
        self.machine_file = Some(path.to_path_buf());
        self
    }

    /// The road (`[terrain]`).
    pub fn road(mut self, road: TerrainSpec) -> Self {
        self.road = road;
        self
    }

    /// The initial state about static equilibrium (`[initial]`).
    pub fn initial(mut self, initial: InitialState) -> Self {
        self.initial = initial;
        self
    }

    /// The simulated time, s (`duration_s`).
    pub fn duration_s(mut self, duration_s: f64) -> Self {
        self.duration_s = duration_s;
        self
    }

    /// The sample step of the compared traces, s (`output_dt_s`; default [`DEFAULT_OUTPUT_DT_S`]).
    pub fn output_dt_s(mut self, output_dt_s: f64) -> Self {
        self.output_dt_s = Some(output_dt_s);
        self
    }

    /// The twin's step, s (`dt_s`; default the twin's).
    pub fn dt_s(mut self, dt_s: f64) -> Self {
        self.dt_s = Some(dt_s);
        self
    }

    /// Quantities computed and reported (`outputs`; a checked quantity is added by its check).
    pub fn outputs(mut self, quantities: impl IntoIterator<Item = Quantity>) -> Self {
        for q in quantities {
            if !self.outputs.contains(&q) {
                self.outputs.push(q);
            }
        }
        self
    }

    /// The quantity shown beside the 3-D view (`focus`).
    pub fn focus(mut self, focus: Focus) -> Self {
        self.focus = focus;
        self
    }

    /// A check (`[[check]]`); its quantity is added to the outputs.
    pub fn check(mut self, check: CheckSpec) -> Self {
        self = self.outputs([check.quantity]);
        self.checks.push(check);
        self
    }

    /// A check of `quantity` to a relative `tolerance` (or, for a statistic of one random record,
    /// [`ErrorKind::Statistical`] at [`STATISTICAL_Z_LIMIT`], whatever `tolerance`), for `why`.
    pub fn relative(self, quantity: Quantity, tolerance: f64, why: &str) -> Self {
        let statistical = is_statistical(quantity);
        self.check(CheckSpec {
            quantity,
            coordinates: Vec::new(),
            error: if statistical {
                ErrorKind::Statistical
            } else {
                ErrorKind::Relative
            },
            tolerance: if statistical { STATISTICAL_Z_LIMIT } else { tolerance },
            why: why.to_string(),
        })
    }

    /// A study (`study = true`): run for its numbers, with no check.
    pub fn study(mut self) -> Self {
        self.study = true;
        self
    }

    /// The scenario, checked as a file is: the machine's kind against the initial state and the
    /// outputs, the road placed for the run, ten samples at least, a run that measures something,
    /// and every check by the rules of `[[check]]`.
    pub fn build(self) -> Result<Scenario, LoadError> {
        let file = PathBuf::from(format!("{} (built in Rust)", self.name));
        // The messages of the loader's stages name the scenario as they name a file.
        let t = toml_table::parse(&file, "").expect("an empty table parses");
        let duration_s = self.duration_s;
        if !(duration_s.is_finite() && duration_s > 0.0) {
            return Err(t.error("duration_s", format!("must be a finite number > 0, found {duration_s}")));
        }
        if let Some(dt) = self.dt_s
            && !(dt.is_finite() && dt > 0.0)
        {
            return Err(t.error("dt_s", format!("must be > 0, found {dt}")));
        }
        let output_dt_s = self.output_dt_s.unwrap_or(DEFAULT_OUTPUT_DT_S);
        if !(output_dt_s > 0.0 && output_dt_s <= duration_s / MIN_SAMPLES_PER_RUN) {
            return Err(t.error(
                "output_dt_s",
                format!(
                    "must be > 0 and at most duration_s / {MIN_SAMPLES_PER_RUN} = {}, found {output_dt_s}",
                    duration_s / MIN_SAMPLES_PER_RUN
                ),
            ));
        }
        if self.outputs.is_empty() {
            return Err(t.error("outputs", "must name at least one quantity"));
        }
        if self.machine.suspension.is_none() && self.initial.moves_wheels() {
            return Err(t.error(
                "initial.wheel_qd_m_s",
                "the machine has no [suspension]: its tires sit at the body's corners and it has no wheel coordinates",
            ));
        }
        // A random road written in Rust is held to the rules of its `[terrain]` keys.
        if let TerrainSpec::Random(road) = &self.road {
            road.check()
                .map_err(|ridecheck_machine::KeyError { key, reason }| t.error(&format!("terrain.{key}"), reason))?;
        }
        for c in &self.checks {
            check_rule(&t, c)?;
        }
        if self.study && !self.checks.is_empty() {
            return Err(t.error("study", "a study validates nothing: it takes no check"));
        }
        let cases = cases::own_cases(&t, &self.machine, self.road, None, self.initial, duration_s)?;
        outputs::check_runs_give_outputs(&t, &self.outputs, None, &cases)?;
        coverage::check_cases_measure_something(&t, &cases, output_dt_s)?;
        let machine_file = self
            .machine_file
            .unwrap_or_else(|| PathBuf::from(self.machine.name.clone()));
        Ok(Scenario {
            name: self.name,
            file,
            description: self.description,
            cites: self.cites,
            machine_file,
            machine_overrides: Vec::new(),
            machine: self.machine,
            dt_s: self.dt_s,
            substeps: None,
            output_dt_s,
            output_dt_given: self.output_dt_s.is_some(),
            outputs: self.outputs,
            focus: self.focus,
            sweep: None,
            road_sweep: None,
            spectral_segment_s: crate::spectral::DEFAULT_SEGMENT_S,
            comfort_exposure_h: None,
            comfort_window_start_s: None,
            cases,
            reference: Vec::new(),
            readings: Readings::default(),
            checks: self.checks,
            control: None,
            study: self.study,
        })
    }
}

/// The rules of a `[[check]]` table (`checks::read_check`) on a check built in Rust: the error kind
/// of its quantity, a tolerance > 0 that a twin of 0 cannot pass, a reason.
fn check_rule(t: &toml_table::TomlTable, c: &CheckSpec) -> Result<(), LoadError> {
    let q = c.quantity;
    if is_statistical(q) != (c.error == ErrorKind::Statistical) {
        return Err(t.error(
            "check.error",
            format!("`{q}`: a statistic of one random record is checked as statistical, any other quantity relative or absolute"),
        ));
    }
    if !(c.tolerance.is_finite() && c.tolerance > 0.0) {
        return Err(t.error("check.tolerance", format!("`{q}`: must be > 0, found {}", c.tolerance)));
    }
    if c.error != ErrorKind::Statistical
        && (c.error == ErrorKind::Relative || is_error_metric(q))
        && c.tolerance >= MAX_RELATIVE_TOLERANCE
    {
        return Err(t.error(
            "check.tolerance",
            format!("`{q}`: a tolerance of {MAX_RELATIVE_TOLERANCE} or more passes a twin of 0: give one below it"),
        ));
    }
    if c.why.trim().is_empty() {
        return Err(t.error("check.why", format!("`{q}`: must give the reason for the tolerance")));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The repository's file of `name`.
    fn repo_file(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../validation")
            .join(name)
    }

    #[test]
    fn a_built_scenario_runs_what_its_file_runs() {
        let file = super::super::load(&repo_file("scenarios/free-damped.toml"), None).expect("the file loads");
        let mut machine = Machine::load(&file.machine_file).expect("its machine file");
        machine.set_key("c_n_s_m", 800.0).expect("a damping");
        let built = ScenarioBuilder::new("free-damped", machine)
            .initial(InitialState {
                qd: [0.1; 3],
                ..InitialState::REST
            })
            .duration_s(2.0)
            .outputs(file.outputs.iter().copied())
            .build()
            .expect("a scenario the loader's rules accept");
        assert_eq!(built.outputs, file.outputs);
        assert_eq!(built.output_dt_s, file.output_dt_s);
        assert_eq!(built.cases.len(), 1);
        let (b, f) = (&built.cases[0], &file.cases[0]);
        assert_eq!(
            (&b.machine, &b.terrain, &b.initial, b.duration_s, b.twin),
            (&f.machine, &f.terrain, &f.initial, f.duration_s, f.twin)
        );
    }

    #[test]
    fn a_built_scenario_is_held_to_the_rules_of_a_file() {
        let free = || {
            ScenarioBuilder::new("free", Machine::paper_mmt45())
                .initial(InitialState {
                    qd: [0.1; 3],
                    ..InitialState::REST
                })
                .duration_s(1.0)
        };
        let refused = |b: ScenarioBuilder, key: &str| {
            let e = b.build().expect_err("refused");
            assert_eq!(e.key(), Some(key), "{e}");
            assert!(e.to_string().contains("free (built in Rust)"), "{e}");
        };
        free()
            .relative(Quantity::PeakZ, 2e-4, "why")
            .build()
            .expect("a valid scenario");
        refused(free(), "outputs");
        refused(free().relative(Quantity::PeakZ, 1.0, "why"), "check.tolerance");
        refused(free().relative(Quantity::PeakZ, 2e-4, " "), "check.why");
        refused(
            free().relative(Quantity::PeakZ, 2e-4, "why").output_dt_s(0.2),
            "output_dt_s",
        );
        refused(
            free()
                .relative(Quantity::PeakZ, 2e-4, "why")
                .initial(InitialState::REST),
            "initial",
        );
        refused(free().relative(Quantity::PeakTravel, 0.1, "why"), "outputs");
    }
}
