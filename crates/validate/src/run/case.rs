//! One job's run ([`run_job`]) and a case put together from its jobs' outputs ([`assemble`]): the
//! analytic trace aligned with the twin's, the twin's modes identified, the assumption checks.

use ridecheck_assumptions::{CheckRun, ScenarioRun, check_scenario};
use ridecheck_machine::Trace;
use ridecheck_model::{
    Matrices, ModelError, Modes, Variant,
    modes::{WheeledModes, try_modes},
    try_machine_modes, try_response_every,
};
use ridecheck_record::{Model, QuantityGroup};
use ridecheck_twin::{TwinRun, simulate};

use crate::control::{ControlRun, ControlSpec, ControlStudy};
use crate::run::grid::{align, pick};
use crate::run::plan::{JobKind, checks_assumptions};
use crate::run::{CaseResult, RunError, RunOptions, identify_twin, identify_twin_wheeled, twin_config};
use crate::scenario::{Case, Scenario};

/// The analytic model on one case: the modes of both matrix variants and the response.
#[derive(Debug, Clone)]
pub(crate) struct AnalyticRun {
    /// Modes of the derived matrices (eq. 2-5).
    modes: Modes,
    /// Modes of the matrices as printed in eq. (7).
    printed_modes: Modes,
    /// The body and wheel-hop modes of a machine with an axle suspension (`modes` holds its body
    /// modes).
    wheel_modes: Option<WheeledModes>,
    /// The response on the twin's output grid (before alignment).
    trace: Trace,
}

/// What one job produced (boxed: the outputs differ much in size and move between threads).
#[derive(Debug, Clone)]
pub(crate) enum JobOutput {
    /// [`JobKind::Analytic`].
    Analytic(Box<AnalyticRun>),
    /// A twin run: [`JobKind::Twin`] or [`JobKind::Check`].
    Twin(Box<TwinRun>),
    /// A closed loop: [`JobKind::Control`].
    Control(Box<ControlRun>),
}

/// Runs one job of a case.
pub(crate) fn run_job(
    scenario: &Scenario,
    case: &Case,
    kind: JobKind,
    options: &RunOptions,
) -> Result<JobOutput, RunError> {
    let config = twin_config(scenario, options);
    let m = &case.machine;
    // The twin's machine: the file's, or its tires scaled when the run perturbs the twin on purpose.
    let twin_m = options.twin_perturbation.twin_machine(m);
    let twin_error = |error| RunError::Twin {
        scenario: scenario.name.clone(),
        file: scenario.file.clone(),
        error,
    };
    match kind {
        JobKind::Analytic => {
            // The exact response is computed at the twin's own step and thinned to the output
            // grid while it steps: its first-order hold then interpolates the road every dt (as the
            // twin feels it), not every output step, whose interpolation of the 0.2 m bump would
            // alone differ by 2.5e-4 of the pitch peak; memory holds the output samples only.
            let model_error = |e: ModelError| RunError::Model {
                scenario: scenario.name.clone(),
                file: scenario.file.clone(),
                error: e,
            };
            let trace = try_response_every(
                m,
                Variant::Derived,
                &case.terrain,
                case.initial,
                case.duration_s,
                config.dt_s,
                config.sample_every,
            )
            .map_err(model_error)?;
            let modes = try_machine_modes(m).map_err(model_error)?;
            Ok(JobOutput::Analytic(Box::new(AnalyticRun {
                modes: modes.body,
                // The paper's printed eq. (7) concerns the body on its tires (the rigid limit of a
                // machine with an axle suspension: `docs/seven-dof.md`).
                printed_modes: try_modes(&Matrices::new(m, Variant::PrintedEq7)).map_err(model_error)?,
                wheel_modes: modes.wheeled,
                trace,
            })))
        }
        JobKind::Twin => simulate(&twin_m, &case.terrain, case.initial, case.duration_s, &config)
            .map(|run| JobOutput::Twin(Box::new(run)))
            .map_err(twin_error),
        JobKind::Check(run) => {
            let input = run.input(&case.terrain, case.initial, &config);
            simulate(&twin_m, &input.terrain, input.initial, case.duration_s, &input.config)
                .map(|run| JobOutput::Twin(Box::new(run)))
                .map_err(twin_error)
        }
        JobKind::Control(law, model) => {
            let spec = scenario
                .control
                .as_ref()
                .expect("control jobs come from a [controller]");
            run_closed_loop(scenario, case, spec, law as usize, model, &config, &twin_m)
                .map(|r| JobOutput::Control(Box::new(r)))
        }
    }
}

/// A refusal of `key` of the scenario's file for `case`.
fn input_error(scenario: &Scenario, case: &Case, key: &str, reason: String) -> RunError {
    RunError::Input {
        scenario: scenario.name.clone(),
        file: scenario.file.clone(),
        case: case.case.clone(),
        key: key.to_string(),
        reason,
    }
}

/// One law of a `[controller]` on one model, through the actuator channel (limit, lag, period).
fn run_closed_loop(
    scenario: &Scenario,
    case: &Case,
    spec: &ControlSpec,
    law: usize,
    model: Model,
    config: &ridecheck_twin::TwinConfig,
    twin_machine: &ridecheck_machine::Machine,
) -> Result<ControlRun, RunError> {
    let m = &case.machine;
    let input = |key: &str, reason: String| input_error(scenario, case, key, reason);
    let law_spec = &spec.laws[law];
    let controller = law_spec
        .build(m)
        .map_err(|e| input(&format!("controller.{}", law_spec.name()), e.to_string()))?;
    let mut channel = ridecheck_control::ActuatorChannel::with_settings(controller, spec.actuator);
    match model {
        Model::Analytic => {
            let (trace, actuator) = ridecheck_model::try_closed_loop_response_every(
                m,
                &case.terrain,
                &mut channel,
                spec.actuator.period_s,
                case.initial,
                case.duration_s,
                config.dt_s,
                1,
            )
            .map_err(|error| RunError::Model {
                scenario: scenario.name.clone(),
                file: scenario.file.clone(),
                error,
            })?;
            let full = ControlRun {
                trace,
                actuator,
                saturated_share: channel.saturated_share(),
                twin: None,
            };
            Ok(crate::control::thin_as_twin(m, full, config.sample_every, config.dt_s))
        }
        Model::Twin | Model::Unilateral => {
            let config = ridecheck_twin::TwinConfig {
                tires: if model == Model::Twin {
                    ridecheck_twin::TireModel::Linear
                } else {
                    ridecheck_twin::TireModel::Unilateral
                },
                ..*config
            };
            let (mut run, actuator) = ridecheck_twin::simulate_closed_loop(
                twin_machine,
                &case.terrain,
                case.initial,
                case.duration_s,
                &config,
                &mut channel,
                spec.actuator.period_s,
            )
            .map_err(|error| RunError::Twin {
                scenario: scenario.name.clone(),
                file: scenario.file.clone(),
                error,
            })?;
            if !crate::control::keeps_heightfield(law as u8, model) {
                run.heightfield.heights_m = Vec::new();
                run.heightfield.nx = 0;
                run.heightfield.ny = 0;
            }
            Ok(ControlRun {
                trace: std::mem::take(&mut run.trace),
                actuator,
                saturated_share: channel.saturated_share(),
                twin: Some(run),
            })
        }
        // The plan runs closed loops on `CLOSED_LOOP_MODELS` only (`run::plan::case_jobs`).
        Model::PrintedEq7 => unreachable!("no closed loop runs on the printed eq. (7) coefficients"),
    }
}

/// What [`assemble_control`] gives: the study, its runs `[law][model]` and its verdicts.
type Compared = (
    ControlStudy,
    Vec<[ControlRun; 3]>,
    Vec<ridecheck_assumptions::Assumption>,
);

/// The controllers of a case compared (`crate::control`): the runs put on one grid, their window,
/// their seats' comfort, the study and its assumption verdicts.
fn assemble_control(
    scenario: &Scenario,
    case: &Case,
    spec: &ControlSpec,
    runs: Vec<(u8, Model, ControlRun)>,
    derived: &Modes,
    output_dt_s: f64,
    options: &RunOptions,
) -> Result<Compared, RunError> {
    let input = |key: &str, reason: String| input_error(scenario, case, key, reason);
    let mut by_law: Vec<[Option<ControlRun>; 3]> = (0..spec.laws.len()).map(|_| [None, None, None]).collect();
    for (law, model, run) in runs {
        by_law[law as usize][model as usize] = Some(run);
    }
    let mut laws: Vec<[ControlRun; 3]> = by_law
        .into_iter()
        .map(|r| r.map(|x| x.expect("every law runs on every model")))
        .collect();
    for r in &mut laws {
        let [a, b, c] = r;
        crate::control::common_grid(a, b, output_dt_s).map_err(|e| input("output_dt_s", e.to_string()))?;
        crate::control::common_grid(a, c, output_dt_s).map_err(|e| input("output_dt_s", e.to_string()))?;
        crate::control::common_grid(a, b, output_dt_s).map_err(|e| input("output_dt_s", e.to_string()))?;
    }
    let window = if crate::comfort::applies(&case.terrain) {
        comfort_window(scenario, case, derived)?
    } else {
        (0.0, crate::comfort::WindowRule::WholeRun)
    };
    let t0 = window.0;
    let t = &laws[0][0].trace.t_s;
    let i0 = t.partition_point(|&x| x < t0 - 0.5 * output_dt_s);
    let mut seats = Vec::with_capacity(laws.len());
    for r in &laws {
        let mut three = Vec::with_capacity(3);
        for run in r {
            let a = crate::comfort::analyse(window, None, &[(Model::Analytic, &run.trace)])
                .map_err(|e| input(e.key, e.reason))?;
            three.push(a.models[0].seat.clone());
        }
        seats.push(<[ridecheck_signal::SeatComfort; 3]>::try_from(three).expect("three models"));
    }
    let poles = match spec
        .laws
        .iter()
        .position(|l| matches!(l, crate::control::LawSpec::Lqr(_)))
    {
        Some(k) if scenario.wants(ridecheck_record::Quantity::LqrPoleError) => {
            let crate::control::LawSpec::Lqr(w) = &spec.laws[k] else {
                unreachable!("the position of an LQR")
            };
            let check =
                crate::control::PoleCheck::new(&case.machine, w, &laws[k][0].trace, &laws[k][1].trace, output_dt_s)
                    .map_err(|e| {
                        input(
                            "controller.lqr",
                            format!("the closed-loop poles could not be identified: {e}"),
                        )
                    })?;
            Some((k, check))
        }
        _ => None,
    };
    let mut study = ControlStudy::new(spec, &case.machine, t0, &laws, i0, &seats, poles);
    study.case = case.case.clone();
    let label = match &case.case {
        Some(c) => format!("{} {c}", scenario.name),
        None => scenario.name.clone(),
    };
    let mut assumptions = Vec::new();
    if let Some(th) = &options.assumptions {
        let u = Model::Unilateral as usize;
        for law in study.laws.iter().skip(1) {
            let measured = ridecheck_assumptions::ClosedLoopLaw {
                name: law.name,
                aw_improvement: law.aw_improvement,
                travel_ratio: law.travel_ratio,
                saturated_share_unilateral: law.metrics[u].saturated_share,
            };
            assumptions.extend(ridecheck_assumptions::check_closed_loop(&label, &measured, th));
        }
    }
    Ok((study, laws, assumptions))
}

/// The comfort window of `case` ([`crate::comfort::window`]): the scenario's
/// `[comfort] window_start_s` or its road kind's default; a sinusoidal road too short for one
/// period of steady state is refused, naming `duration_s`.
fn comfort_window(
    scenario: &Scenario,
    case: &Case,
    modes: &Modes,
) -> Result<(f64, crate::comfort::WindowRule), RunError> {
    crate::comfort::window(
        &case.machine,
        &case.terrain_spec,
        modes,
        scenario.comfort_window_start_s,
        case.duration_s,
    )
    .ok_or_else(|| {
        input_error(
            scenario,
            case,
            "duration_s",
            format!(
                "the run ends before one whole period of the sinusoidal road's steady state: the comfort window waits for the last wheel on the road and {} time constants of the slowest mode (give `[comfort] window_start_s` to judge another window)",
                crate::comfort::PERIODIC_SETTLE_TIME_CONSTANTS
            ),
        )
    })
}

/// Whether a scenario asks for its comfort: a seat output or a `[comfort]` key. A case of any
/// other scenario whose comfort cannot be evaluated (a run shorter than its window) has no comfort
/// table rather than being refused.
fn wants_comfort(scenario: &Scenario) -> bool {
    scenario.outputs.iter().any(|q| q.group() == QuantityGroup::Comfort)
        || scenario.comfort_exposure_h.is_some()
        || scenario.comfort_window_start_s.is_some()
}

/// The outputs of a case's jobs, collected as they finish.
#[derive(Debug, Clone, Default)]
pub(crate) struct CaseOutputs {
    analytic: Option<AnalyticRun>,
    twin: Option<TwinRun>,
    unilateral: Option<TwinRun>,
    small: Option<TwinRun>,
    control: Vec<(u8, Model, ControlRun)>,
    /// Summed wall time of the jobs, s.
    wall_s: f64,
}

impl CaseOutputs {
    /// Stores the output of a job of kind `kind` that took `wall_s`.
    pub(crate) fn put(&mut self, kind: JobKind, output: JobOutput, wall_s: f64) {
        self.wall_s += wall_s;
        match (kind, output) {
            (JobKind::Analytic, JobOutput::Analytic(a)) => self.analytic = Some(*a),
            (JobKind::Twin, JobOutput::Twin(t)) => self.twin = Some(*t),
            (JobKind::Check(CheckRun::Unilateral), JobOutput::Twin(t)) => self.unilateral = Some(*t),
            (JobKind::Check(CheckRun::Small), JobOutput::Twin(t)) => self.small = Some(*t),
            (JobKind::Control(law, model), JobOutput::Control(r)) => self.control.push((law, model, *r)),
            (kind, _) => unreachable!("a {} job produces its own kind of output", kind.name()),
        }
    }
}

/// Puts a case together from the outputs of all its jobs: aligns the analytic trace with the
/// twin's, identifies the twin's modes when the scenario asks for them, and runs the assumption
/// checks on the traces when the case has them.
pub(crate) fn assemble(
    scenario: &Scenario,
    case: &Case,
    outputs: CaseOutputs,
    options: &RunOptions,
) -> Result<CaseResult, RunError> {
    let start = std::time::Instant::now();
    let config = twin_config(scenario, options);
    let output_dt_s = config.dt_s * config.sample_every as f64;
    let AnalyticRun {
        modes: derived,
        printed_modes,
        wheel_modes,
        trace: mut analytic,
    } = outputs.analytic.expect("every case has an analytic job");
    let mut twin = outputs.twin;
    let mut identified = None;
    let mut identified_hop = None;
    if let Some(run) = &mut twin {
        let (a, b, kept) = align(&analytic, &run.trace, output_dt_s, &scenario.name)?;
        analytic = a;
        run.trace = b;
        if run.scene.chassis.len() > kept.len() {
            pick(&mut run.scene.chassis, &kept);
            pick(&mut run.scene.corners_m, &kept);
            pick(&mut run.scene.tire_points_m, &kept);
            pick(&mut run.scene.wheels_m, &kept);
        }
        if scenario.wants_modes() {
            identified = Some(match &wheel_modes {
                Some(reference) => identify_twin_wheeled(&run.trace, output_dt_s, reference).map(|(body, hop)| {
                    identified_hop = Some(hop);
                    body
                }),
                None => identify_twin(&run.trace, output_dt_s, &derived),
            });
        }
    }
    // The unilateral run is on the twin's grid; align it with the analytic one as the twin is.
    let mut unilateral = outputs.unilateral;
    if let Some(run) = &mut unilateral
        && twin.is_none()
    {
        let (a, b, _) = align(&analytic, &run.trace, output_dt_s, &scenario.name)?;
        analytic = a;
        run.trace = b;
    }
    let wants_spectral = scenario
        .outputs
        .iter()
        .any(|q| matches!(q.group(), QuantityGroup::Spectral | QuantityGroup::Road));
    let spectral = if wants_spectral {
        let analysis = crate::spectral::analyse(
            &case.machine,
            &case.terrain_spec,
            &case.terrain,
            &derived,
            &analytic,
            twin.as_ref().map(|t| &t.trace),
            unilateral.as_ref().map(|t| &t.trace),
            scenario.spectral_segment_s,
        )
        .map_err(|e| RunError::Input {
            scenario: scenario.name.clone(),
            file: scenario.file.clone(),
            case: case.case.clone(),
            key: e.key.to_string(),
            reason: e.reason,
        })?;
        Some(analysis)
    } else {
        None
    };
    // A random road's statistics (shares off the road, RMS) over the window of its spectra.
    let road_statistics_from_s = case
        .terrain_spec
        .is_random()
        .then(|| crate::spectral::window_start_s(&case.machine, &case.terrain_spec, &derived));
    let contact_point = match (&case.road_point, &unilateral, &options.assumptions) {
        (Some(p), Some(u), Some(th)) => Some(ridecheck_assumptions::contact_point(
            p.class,
            &case.machine,
            &analytic,
            &u.trace,
            road_statistics_from_s.unwrap_or(0.0),
            th,
        )),
        _ => None,
    };
    let mut assumptions = Vec::new();
    // A road-sweep point's verdicts, named by its class and speed.
    if let (Some(p), Some(th)) = (&contact_point, &options.assumptions) {
        use ridecheck_assumptions::AssumptionKind;
        let label = format!("{} {}", scenario.name, case.case.as_deref().unwrap_or_default());
        for (kind, value, what) in [
            (
                AssumptionKind::RoadContact,
                p.off_road_share,
                "largest share of the run a unilateral tire is off the road",
            ),
            (
                AssumptionKind::RandomRoadRms,
                p.rms_difference,
                "largest RMS difference, linear model against the unilateral twin",
            ),
        ] {
            let threshold = th.limit(kind);
            assumptions.push(ridecheck_assumptions::Assumption::judge(
                label.clone(),
                kind,
                value,
                threshold,
                format!("class {} at {:.1} km/h: {what} {value:.4}", p.class, p.speed_km_h),
            ));
        }
    }
    let mut contact = None;
    if let (Some(th), Some(tw), true) = (&options.assumptions, &twin, checks_assumptions(scenario, case, options)) {
        let run = ScenarioRun {
            scenario: &scenario.name,
            machine: &case.machine,
            terrain: &case.terrain,
            initial: case.initial,
            twin_config: &config,
            analytic: &analytic,
            twin: &tw.trace,
            unilateral: unilateral.as_ref().map(|r| &r.trace),
            small: outputs.small.as_ref().map(|r| &r.trace),
            road_statistics_from_s,
        };
        let checked = check_scenario(&run, th)?;
        assumptions = checked.assumptions;
        contact = checked.contact;
    }
    let comfort = if crate::comfort::applies(&case.terrain) {
        let mut runs = vec![(Model::Analytic, &analytic)];
        runs.extend(twin.as_ref().map(|t| (Model::Twin, &t.trace)));
        runs.extend(unilateral.as_ref().map(|t| (Model::Unilateral, &t.trace)));
        runs.retain(|(_, tr)| tr.len() == analytic.len());
        let analysis = comfort_window(scenario, case, &derived).and_then(|window| {
            crate::comfort::analyse(window, scenario.comfort_exposure_h, &runs).map_err(|e| RunError::Input {
                scenario: scenario.name.clone(),
                file: scenario.file.clone(),
                case: case.case.clone(),
                key: e.key.to_string(),
                reason: e.reason,
            })
        });
        match analysis {
            Ok(analysis) => {
                if let Some(th) = &options.assumptions
                    && let Some(a) =
                        crate::comfort::prediction(&analysis, th, &scenario.name, case, contact_point.as_ref())
                {
                    assumptions.push(a);
                }
                Some(analysis)
            }
            Err(e) if wants_comfort(scenario) => return Err(e),
            Err(_) => None,
        }
    } else {
        None
    };
    let (control, control_runs) = match &scenario.control {
        Some(spec) if !outputs.control.is_empty() => {
            let (study, runs, verdicts) =
                assemble_control(scenario, case, spec, outputs.control, &derived, output_dt_s, options)?;
            assumptions.extend(verdicts);
            (Some(study), runs)
        }
        _ => (None, Vec::new()),
    };
    Ok(CaseResult {
        control,
        control_runs,
        case: case.clone(),
        modes: derived,
        printed_modes,
        analytic,
        twin,
        identified,
        wheel_modes,
        identified_hop,
        assumptions,
        unilateral,
        spectral,
        comfort,
        contact,
        contact_point,
        twin_config: config,
        output_dt_s,
        wall_s: outputs.wall_s + start.elapsed().as_secs_f64(),
    })
}
