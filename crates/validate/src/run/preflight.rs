//! Validation before numerics: every case of every scenario is checked before any job starts, cheap
//! checks first, so that no input reaches an eigen solver or a matrix exponential it would hang or
//! panic in, and no run starts that the budget would refuse ([`check_plan`]).
//!
//! In order, per case:
//! 1. the model's matrices, both variants ([`check_matrices`]: finite and within what the eigen
//!    solvers can square) and the exponential of the analytic step ([`check_step`]);
//! 2. for a case the twin runs: the twin's own checks ([`check_run`]: its stiffness, the stable
//!    step p_max h, the heightfield);
//! 3. for a scenario that identifies modes: the modes ([`try_modes`]) and a run long enough for
//!    [`MIN_IDENTIFY_PERIODS`] periods of the slowest one;
//! 4. for a scenario with frequency-domain outputs: two Welch segments in its analysis window;
//! 5. for a case with a road: a sampling rate that covers the band of the ISO 2631-1 weightings;
//!
//! with the budget of the whole plan ([`check_budget`]) between 1 and 2.

use std::path::PathBuf;

use ridecheck_machine::{Machine, NUMERIC_KEYS};
use ridecheck_model::{Matrices, ModelError, Variant, check_matrices, try_modes};
use ridecheck_twin::check_run;

use crate::run::budget::{Budget, case_label, check_budget};
use crate::run::{RunError, RunOptions, twin_config};
use crate::scenario::{Case, Scenario};

/// Fewest periods of the slowest mode in a free response the twin's modes are identified from. The
/// matrix pencil fits an offset with the modes (`identify_twin`); under a few periods the slowest
/// oscillation and that offset are nearly collinear and the fit is a guess. The shortest scenario
/// of the paper (Fig. 3 at k = 3.5e5 N/m: heave 18.7 rad/s over 3 s) has 8.9.
pub const MIN_IDENTIFY_PERIODS: f64 = 3.0;

/// The machine keys the matrices are built from (eq. 2-5): the candidates for the key a refusal of
/// the matrices names.
const MATRIX_KEYS: [&str; 8] = [
    "mass_kg",
    "j1_pitch_kg_m2",
    "j2_roll_kg_m2",
    "k_n_m",
    "c_n_s_m",
    "l1_m",
    "l2_m",
    "half_track_m",
];

/// The machine key most likely at fault when the matrices of `machine` are out of range: the one
/// furthest, in orders of magnitude, from the paper's MMT 45 (section 3). Returns the key and value.
pub fn culprit_key(machine: &Machine) -> (&'static str, f64) {
    let paper = Machine::paper_mmt45();
    NUMERIC_KEYS
        .iter()
        .filter(|k| MATRIX_KEYS.contains(&k.name))
        .map(|k| {
            let (v, p) = ((k.get)(machine), (k.get)(&paper));
            let distance = if v > 0.0 && v.is_finite() {
                (v / p).ln().abs()
            } else if v == 0.0 {
                0.0
            } else {
                f64::INFINITY
            };
            (k.name, v, distance)
        })
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .map(|(name, v, _)| (name, v))
        .expect("the matrix keys are machine keys")
}

/// Where the value of machine key `key` of `case` was set: the sweep, the scenario's overrides, or
/// the machine file. Returns the file and the key's full name.
fn key_source(scenario: &Scenario, case: &Case, key: &str) -> (PathBuf, String) {
    if let (Some((p, _)), Some(sweep)) = (case.parameter, &scenario.sweep)
        && p.key() == key
    {
        return (scenario.file.clone(), format!("sweep.{}", sweep.values_key));
    }
    if scenario.machine_overrides.iter().any(|(k, _)| k == key) {
        return (scenario.file.clone(), format!("machine_overrides.{key}"));
    }
    let file = case
        .machine
        .source
        .clone()
        .unwrap_or_else(|| scenario.machine_file.clone());
    (file, key.to_string())
}

/// A refusal of the model for `case`, naming the machine key at fault.
fn model_refusal(scenario: &Scenario, case: &Case, error: &ModelError) -> RunError {
    let (key, value) = culprit_key(&case.machine);
    let (file, key) = key_source(scenario, case, key);
    RunError::Input {
        scenario: scenario.name.clone(),
        file,
        case: case_label(case),
        key,
        reason: format!("{value:e}: {error}"),
    }
}

/// Checks every case of every scenario (see the module) and the budget of the plan; returns the
/// budget. Nothing here runs a model: the model's bounds come first, then the budget (so that a run
/// too long for memory is named by its duration before the twin looks at its road), then the
/// twin's checks and the identification's length.
pub fn check_plan(scenarios: &[Scenario], options: &RunOptions) -> Result<Budget, RunError> {
    for scenario in scenarios {
        for case in &scenario.cases {
            check_model(scenario, case, options)?;
        }
    }
    let budget = check_budget(scenarios, options)?;
    for scenario in scenarios {
        for case in &scenario.cases {
            check_twin_and_length(scenario, case, options)?;
            check_spectral_window(scenario, case, options)?;
            check_comfort_rate(scenario, case, options)?;
        }
    }
    Ok(budget)
}

/// Check 4: a scenario with frequency-domain outputs leaves two Welch segments in its analysis
/// window ([`crate::spectral::window_start_s`]): refused before any run, naming `duration_s`.
fn check_spectral_window(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<(), RunError> {
    use ridecheck_machine::QuantityGroup;
    let wants = scenario
        .outputs
        .iter()
        .any(|q| matches!(q.group(), QuantityGroup::Spectral | QuantityGroup::Road));
    if !wants {
        return Ok(());
    }
    let modes = ridecheck_model::try_machine_modes(&case.machine)
        .map_err(|e| model_refusal(scenario, case, &e))?
        .body;
    let config = twin_config(scenario, options);
    let output_dt_s = config.dt_s * config.sample_every as f64;
    let t0 = crate::spectral::window_start_s(&case.machine, &case.terrain_spec, &modes);
    let segment_s = scenario.spectral_segment_s;
    if case.duration_s - t0 < 2.0 * segment_s - output_dt_s {
        return Err(RunError::Input {
            scenario: scenario.name.clone(),
            file: scenario.file.clone(),
            case: case.case.clone(),
            key: "duration_s".to_string(),
            reason: format!(
                "the frequency-domain window opens at {t0:.1} s (the road's lead and fade-in under the rear axle, then {} time constants of the slowest mode) and must hold two Welch segments of {segment_s} s (spectral.segment_s): at least {:.1} s",
                crate::spectral::SETTLE_TIME_CONSTANTS,
                t0 + 2.0 * segment_s
            ),
        });
    }
    Ok(())
}

/// Check 5: a case with a road is judged at the seat by the ISO 2631-1 weightings
/// ([`crate::comfort`]), whose band the traces' sampling rate must cover
/// ([`crate::comfort::min_sample_rate_hz`]): refused before any run, naming `output_dt_s`.
fn check_comfort_rate(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<(), RunError> {
    if !crate::comfort::applies(&case.terrain) {
        return Ok(());
    }
    let config = twin_config(scenario, options);
    let output_dt_s = config.dt_s * config.sample_every as f64;
    let needed_hz = crate::comfort::min_sample_rate_hz();
    if 1.0 / output_dt_s <= needed_hz {
        return Err(RunError::Input {
            scenario: scenario.name.clone(),
            file: scenario.file.clone(),
            case: case.case.clone(),
            key: "output_dt_s".to_string(),
            reason: format!(
                "the traces are sampled at {:.1} Hz (output_dt_s = {output_dt_s} s), not above the {needed_hz:.0} Hz the ISO 2631-1 weightings of the seat's comfort need (the Nyquist frequency must lie above their band-limiting frequency of ISO 8041, 100 Hz); use output_dt_s < {} s",
                1.0 / output_dt_s,
                1.0 / needed_hz
            ),
        });
    }
    Ok(())
}

/// Check 1 of the module: the matrices of both variants and the analytic step's exponential.
fn check_model(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<(), RunError> {
    let config = twin_config(scenario, options);
    for variant in Variant::ALL {
        check_matrices(&Matrices::new(&case.machine, variant)).map_err(|e| model_refusal(scenario, case, &e))?;
    }
    // The machine's own model: the 7-DOF exponential on a machine with an axle suspension.
    ridecheck_model::check_machine_step(&case.machine, Variant::Derived, config.dt_s)
        .map_err(|e| model_refusal(scenario, case, &e))
}

/// Checks 2 and 3 of the module: the twin's own checks, and a run long enough to identify modes.
fn check_twin_and_length(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<(), RunError> {
    let config = twin_config(scenario, options);
    // A `[controller]`'s period must stay a whole number of the step the run takes (the file's was
    // checked on loading; `--dt` may change the step).
    if let Some(control) = &scenario.control
        && let Err(reason) = ridecheck_machine::control_every(control.control_dt_s, config.dt_s)
    {
        return Err(RunError::Input {
            scenario: scenario.name.clone(),
            file: if options.dt_s.is_some() {
                PathBuf::new()
            } else {
                scenario.file.clone()
            },
            case: case_label(case),
            key: if options.dt_s.is_some() {
                format!("--dt (against {}'s controller.control_dt_s)", scenario.file.display())
            } else {
                "controller.control_dt_s".to_string()
            },
            reason,
        });
    }
    if case.twin {
        check_run(&case.machine, &case.terrain, &case.initial, case.duration_s, &config).map_err(|error| {
            RunError::Twin {
                scenario: scenario.name.clone(),
                file: scenario.file.clone(),
                error,
            }
        })?;
    }
    if scenario.wants_modes() && case.twin {
        let modes = ridecheck_model::try_machine_modes(&case.machine)
            .map_err(|e| model_refusal(scenario, case, &e))?
            .body;
        let slowest = modes
            .undamped
            .iter()
            .min_by(|a, b| a.p_rad_s.total_cmp(&b.p_rad_s))
            .expect("three modes");
        let period_s = std::f64::consts::TAU / slowest.p_rad_s;
        let needed_s = MIN_IDENTIFY_PERIODS * period_s;
        // A NaN (a period that cannot be computed) is refused too.
        if case.duration_s.partial_cmp(&needed_s).is_none_or(|o| o.is_lt()) {
            return Err(RunError::Input {
                scenario: scenario.name.clone(),
                file: case.source.clone(),
                case: case_label(case),
                key: "duration_s".to_string(),
                reason: format!(
                    "{} s is too short to identify the modes: the slowest ({}, p = {:.4} rad/s, period {period_s:.4} s) \
                     needs at least {MIN_IDENTIFY_PERIODS} periods, duration_s >= {needed_s:.4} s",
                    case.duration_s,
                    slowest.label.name(),
                    slowest.p_rad_s
                ),
            });
        }
    }
    Ok(())
}

/// Checks the matrices of a machine that is analysed without a run (the paper section and the
/// machine's assumption checks): an error naming its file and key instead of a panic in the modes.
pub fn check_machine(machine: &Machine) -> Result<(), RunError> {
    for variant in Variant::ALL {
        if let Err(e) = check_matrices(&Matrices::new(machine, variant))
            .and_then(|()| try_modes(&Matrices::new(machine, variant)).map(|_| ()))
        {
            let (key, value) = culprit_key(machine);
            return Err(RunError::Input {
                scenario: String::new(),
                file: machine.source.clone().unwrap_or_default(),
                case: None,
                key: key.to_string(),
                reason: format!("{value:e}: {e}"),
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_culprit_is_the_key_furthest_from_the_paper() {
        let m = Machine {
            mass_kg: 1e-300,
            k_n_m: 3e6,
            ..Machine::paper_mmt45()
        };
        assert_eq!(culprit_key(&m), ("mass_kg", 1e-300));
        let m = Machine {
            c_n_s_m: 1e300,
            ..Machine::paper_mmt45()
        };
        assert_eq!(culprit_key(&m).0, "c_n_s_m");
    }
}
