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

use ridecheck_machine::{Machine, show};
use ridecheck_model::{Matrices, ModelError, Variant, bounds::check_matrices, modes::try_modes};
use ridecheck_twin::check_run;

use crate::run::blame::{Culprit, culprit};
use crate::run::budget::{Budget, case_label, check_budget};
use crate::run::{RunError, RunOptions, twin_config};
use crate::scenario::{Case, Scenario};

/// Fewest periods of the slowest mode in a free response the twin's modes are identified from. The
/// matrix pencil fits an offset with the modes (`identify_twin`); under a few periods the slowest
/// oscillation and that offset are nearly collinear and the fit is a guess. The shortest scenario
/// of the paper (Fig. 3 at k = 3.5e5 N/m: heave 18.7 rad/s over 3 s) has 8.9.
pub const MIN_IDENTIFY_PERIODS: f64 = 3.0;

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

/// A refusal of the model for `case` at the run's step, naming the input at fault: the one that
/// makes `passes` true when set back to an ordinary value ([`culprit`]).
fn model_refusal(
    scenario: &Scenario,
    case: &Case,
    options: &RunOptions,
    error: &ModelError,
    passes: &dyn Fn(&Machine, f64) -> bool,
) -> RunError {
    let dt_s = twin_config(scenario, options).dt_s;
    let (file, key, value) = match culprit(&case.machine, dt_s, passes) {
        Culprit::Machine(key, value) => {
            let (file, key) = key_source(scenario, case, key);
            (file, key, value)
        }
        Culprit::Step(dt_s) if options.dt_s.is_some() => (PathBuf::new(), "--dt".to_string(), dt_s),
        Culprit::Step(dt_s) => (scenario.file.clone(), "dt_s".to_string(), dt_s),
    };
    RunError::Input {
        scenario: scenario.name.clone(),
        file,
        case: case_label(case),
        key,
        reason: format!("{} puts the model out of range: {error}", show(value)),
    }
}

/// Whether the model's matrices of both variants and the step's exponential are in range (check 1).
fn model_in_range(machine: &Machine, dt_s: f64) -> bool {
    Variant::ALL
        .iter()
        .all(|&v| check_matrices(&Matrices::new(machine, v)).is_ok())
        && ridecheck_model::response::check_machine_step(machine, Variant::Derived, dt_s).is_ok()
}

/// Whether the machine's modes can be computed (checks 3 and 4).
fn modes_computable(machine: &Machine, _dt_s: f64) -> bool {
    ridecheck_model::try_machine_modes(machine).is_ok()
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
    use ridecheck_record::QuantityGroup;
    let wants = scenario
        .outputs
        .iter()
        .any(|q| matches!(q.group(), QuantityGroup::Spectral | QuantityGroup::Road));
    if !wants {
        return Ok(());
    }
    let modes = ridecheck_model::try_machine_modes(&case.machine)
        .map_err(|e| model_refusal(scenario, case, options, &e, &modes_computable))?
        .body;
    let config = twin_config(scenario, options);
    let output_dt_s = config.dt_s * config.sample_every as f64;
    let t0 = crate::spectral::window_start_s(&case.machine, &case.terrain_spec, &modes);
    let segment_s = scenario.spectral_segment_s;
    let fits = |t0: f64| case.duration_s - t0 >= 2.0 * segment_s - output_dt_s;
    if !fits(t0) {
        // The window opens after the fade-in: a fade-in far longer than the default that alone
        // pushes the window past the run's end is the key at fault, not the duration.
        let fade_in_m = match &case.terrain_spec {
            ridecheck_machine::TerrainSpec::Random(road) => road.fade_in_m,
            _ => 0.0,
        };
        let default_fade_m = ridecheck_machine::road::iso8608::DEFAULT_FADE_IN_M.min(fade_in_m);
        let t0_default = t0 - (fade_in_m - default_fade_m) / case.machine.speed_m_s;
        let (key, fix) = if fits(t0_default) {
            (
                "terrain.fade_in_m",
                format!(
                    "the fade-in of {} m alone takes {} s at {} m/s: shorten terrain.fade_in_m",
                    show(fade_in_m),
                    show(fade_in_m / case.machine.speed_m_s),
                    show(case.machine.speed_m_s)
                ),
            )
        } else {
            ("duration_s", format!("duration_s >= {} s", show(t0 + 2.0 * segment_s)))
        };
        return Err(RunError::Input {
            scenario: scenario.name.clone(),
            file: scenario.file.clone(),
            case: case.case.clone(),
            key: key.to_string(),
            reason: format!(
                "the frequency-domain window opens at {} s (the road's lead and fade-in under the rear axle, then {} time constants of the slowest mode) and must hold two Welch segments of {} s (spectral.segment_s) within the run of {} s; {fix}",
                show(t0),
                crate::spectral::SETTLE_TIME_CONSTANTS,
                show(segment_s),
                show(case.duration_s)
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
    let refusal = |e: ModelError| model_refusal(scenario, case, options, &e, &model_in_range);
    for variant in Variant::ALL {
        check_matrices(&Matrices::new(&case.machine, variant)).map_err(refusal)?;
    }
    // The machine's own model: the 7-DOF exponential on a machine with an axle suspension.
    ridecheck_model::response::check_machine_step(&case.machine, Variant::Derived, config.dt_s).map_err(refusal)
}

/// Checks 2 and 3 of the module: the twin's own checks, and a run long enough to identify modes.
fn check_twin_and_length(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<(), RunError> {
    let config = twin_config(scenario, options);
    // A `[controller]`'s period must stay a whole number of the step the run takes (the file's was
    // checked on loading; `--dt` may change the step).
    if let Some(control) = &scenario.control
        && let Err(reason) = ridecheck_control::control_every(control.actuator.period_s, config.dt_s)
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
            reason: reason.to_string(),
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
            .map_err(|e| model_refusal(scenario, case, options, &e, &modes_computable))?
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
    let check = |m: &Machine, variant| {
        check_matrices(&Matrices::new(m, variant)).and_then(|()| try_modes(&Matrices::new(m, variant)).map(|_| ()))
    };
    for variant in Variant::ALL {
        if let Err(e) = check(machine, variant) {
            // The step plays no part here: the default one is never blamed.
            let dt_s = ridecheck_twin::TwinConfig::default().dt_s;
            let (key, value) = match culprit(machine, dt_s, &|m, _| check(m, variant).is_ok()) {
                Culprit::Machine(key, value) => (key, value),
                Culprit::Step(_) => unreachable!("the step is at its default"),
            };
            return Err(RunError::Input {
                scenario: String::new(),
                file: machine.source.clone().unwrap_or_default(),
                case: None,
                key: key.to_string(),
                reason: format!("{} puts the model out of range: {e}", show(value)),
            });
        }
    }
    Ok(())
}
