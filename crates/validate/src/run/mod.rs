//! Running both models on every case of the scenarios, on a small work queue of threads.
//!
//! Stage by stage:
//! - [`preflight`]: every case checked before any job starts (the model's matrices, the twin's
//!   stable step, a run long enough to identify its modes) and the [`budget`] of the plan (steps,
//!   samples, memory, heightfields against [`Limits`]): nothing runs that would hang, panic or
//!   exhaust memory;
//! - [`plan`]: the jobs of each scenario (analytic model, linear twin, and the extra twin runs of the
//!   assumption checks), ordered longest first;
//! - `queue`: the work queue ([`run_all`]) that runs them on `--jobs` threads, with progress;
//! - `case`: one job's run, and a case put together once all its jobs are done (alignment of the
//!   traces, the twin's identified modes, the assumption checks on the traces);
//! - `grid`: the analytic trace thinned and aligned to the twin's output grid.

pub mod blame;
pub mod budget;
mod case;
mod grid;
pub mod perturb;
pub mod plan;
pub mod preflight;
mod queue;

use std::path::PathBuf;
use std::sync::Arc;

use ridecheck_assumptions::{Assumption, ScenarioError, Thresholds};
use ridecheck_machine::Trace;
use ridecheck_model::{ModelError, Modes, modes::WheeledModes};
use ridecheck_twin::{TwinConfig, TwinError, TwinRun};

use crate::identify::{IdentifiedMode, IdentifyError, match_to_reference, matrix_pencil, pencil_eigenvalues};
use crate::scenario::{Case, Scenario};

pub use budget::Limits;
pub use perturb::TwinPerturbation;
pub use queue::run_all;

use crate::identify::{IDENTIFY_DT_S, wheeled_channels};

/// Settings of a run that come from the command line.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// Twin step override, s (`--dt`).
    pub dt_s: Option<f64>,
    /// Whether the twin compensates the implicit motor's extra damping (not `--uncompensated`).
    pub compensate_damping: bool,
    /// Worker threads.
    pub workers: usize,
    /// Thresholds of the assumption checks; `None` skips them.
    pub assumptions: Option<Arc<Thresholds>>,
    /// Limits of the plan's budget (`--max-steps`, `--max-memory-mb`).
    pub limits: Limits,
    /// Factors on the twin's tire k and c (`--perturb-twin-k`, `--perturb-twin-c`; 1 and 1 unless
    /// a run means to show that the checks catch a wrong twin).
    pub twin_perturbation: TwinPerturbation,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            dt_s: None,
            compensate_damping: true,
            workers: std::thread::available_parallelism().map_or(2, |n| n.get()),
            assumptions: None,
            limits: Limits::default(),
            twin_perturbation: TwinPerturbation::NONE,
        }
    }
}

/// Why a run could not be made (bad input, not a failed check).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RunError {
    /// The twin refused the settings.
    #[error("{} (scenario {scenario}): {}", file.display(), twin_reason(error))]
    Twin {
        /// The scenario.
        scenario: String,
        /// The scenario file.
        file: PathBuf,
        /// The twin's reason.
        error: TwinError,
    },
    /// The analytic model refused the case (what [`preflight`] checks first; kept for callers
    /// that run jobs without it).
    #[error("{} (scenario {scenario}): {error}", file.display())]
    Model {
        /// The scenario.
        scenario: String,
        /// The scenario file.
        file: PathBuf,
        /// The model's reason.
        error: ModelError,
    },
    /// The two traces are not on the same time grid.
    #[error("scenario {scenario}: {reason}")]
    Grid {
        /// The scenario.
        scenario: String,
        /// What differs.
        reason: String,
    },
    /// The traces handed to the assumption checks do not match the runs they need.
    #[error(transparent)]
    Assumptions(#[from] ScenarioError),
    /// A case refused before any run: beyond the model's numerics, too short for what it measures,
    /// or beyond the budget ([`budget`], [`preflight`]).
    #[error("{}key `{key}`: {reason}{}", file_prefix(file), context(scenario, case.as_deref()))]
    Input {
        /// The scenario (empty for the machine's own checks).
        scenario: String,
        /// The file that holds the key (empty for a command-line option).
        file: PathBuf,
        /// The case (sibling scenario or sweep value), for multi-case scenarios.
        case: Option<String>,
        /// The key to change, with its table (`sweep.step`) or the option (`--dt`).
        key: String,
        /// Why.
        reason: String,
    },
}

/// ` (scenario S, case C)` for messages; nothing for the machine's own checks (no scenario).
fn context(scenario: &str, case: Option<&str>) -> String {
    match (scenario.is_empty(), case) {
        (true, _) => String::new(),
        (false, None) => format!(" (scenario {scenario})"),
        (false, Some(c)) => format!(" (scenario {scenario}, case {c})"),
    }
}

/// `file: ` for messages, nothing for an empty path (a command-line option).
fn file_prefix(file: &std::path::Path) -> String {
    if file.as_os_str().is_empty() {
        String::new()
    } else {
        format!("{}: ", file.display())
    }
}

/// The twin's reason, with the key to change when the step is too large.
fn twin_reason(error: &TwinError) -> String {
    match error {
        TwinError::StepTooLarge { .. } => format!("key `dt_s` (or --dt): {error}; use a smaller step"),
        _ => error.to_string(),
    }
}

/// Both models on one case.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// The case.
    pub case: Case,
    /// Modes of the derived matrices (eq. 2-5).
    pub modes: Modes,
    /// Modes of the matrices as printed in eq. (7).
    pub printed_modes: Modes,
    /// The analytic response, on the twin's output grid.
    pub analytic: Trace,
    /// The twin's run, when the case has one.
    pub twin: Option<TwinRun>,
    /// The twin's modes identified from its free response, in the order heave, pitch, roll
    /// (labelled by the nearest analytic pulsation), when the scenario asks for modes.
    pub identified: Option<Result<[IdentifiedMode; 3], IdentifyError>>,
    /// The full modes of a machine with an axle suspension (body and wheel-hop, `docs/seven-dof.md`);
    /// `modes` then holds its body modes.
    pub wheel_modes: Option<WheeledModes>,
    /// The twin's wheel-hop modes identified with its body modes, in
    /// [`ridecheck_machine::HopPattern::ALL`] order (a machine with an axle suspension).
    pub identified_hop: Option<[IdentifiedMode; 4]>,
    /// Verdicts of the assumption checks ([`ridecheck_assumptions::check_scenario`]) for
    /// single-run scenarios, when thresholds were given.
    pub assumptions: Vec<Assumption>,
    /// The unilateral twin's run of the assumption checks (scenarios with a road).
    pub unilateral: Option<TwinRun>,
    /// The frequency domain of a run over an ISO 8608 road (analytic exact, twin estimated).
    pub spectral: Option<crate::spectral::SpectralAnalysis>,
    /// ISO 2631-1 comfort at the seat of every model that ran (cases with a road).
    pub comfort: Option<crate::comfort::ComfortAnalysis>,
    /// Per tire, contact and load of the linear model against the unilateral twin (sampled roads).
    pub contact: Option<[ridecheck_assumptions::ContactReport; 4]>,
    /// A point of a road sweep: the linear model against the unilateral twin.
    pub contact_point: Option<ridecheck_assumptions::ContactPoint>,
    /// The controllers compared, for a scenario with a `[controller]`.
    pub control: Option<crate::control::ControlStudy>,
    /// Their runs, `[law][model]` (passive first; [`crate::control::CLOSED_LOOP_MODELS`] order).
    pub control_runs: Vec<[crate::control::ControlRun; 3]>,
    /// The twin settings used.
    pub twin_config: TwinConfig,
    /// Sample step of both traces, s.
    pub output_dt_s: f64,
    /// Wall time of the case's jobs, s (summed; kept out of the JSON report).
    pub wall_s: f64,
}

/// The twin settings of a case: the scenario's step unless overridden, and a sampling that gives
/// the scenario's output step (rounded to a whole number of steps).
pub fn twin_config(scenario: &Scenario, options: &RunOptions) -> TwinConfig {
    let default = TwinConfig::default();
    let dt_s = options.dt_s.or(scenario.dt_s).unwrap_or(default.dt_s);
    let sample_every = ((scenario.output_dt_s / dt_s).round() as usize).max(1);
    TwinConfig {
        dt_s,
        substeps: scenario.substeps.unwrap_or(default.substeps),
        compensate_damping: options.compensate_damping,
        sample_every,
        max_field_samples: options.limits.max_field_samples(),
        ..default
    }
}

/// Runs one case's jobs one after the other on this thread (what [`run_all`] does in parallel).
pub fn run_case(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<CaseResult, RunError> {
    let mut outputs = case::CaseOutputs::default();
    for kind in plan::case_jobs(scenario, case, options) {
        let start = std::time::Instant::now();
        let output = case::run_job(scenario, case, kind, options)?;
        outputs.put(kind, output, start.elapsed().as_secs_f64());
    }
    case::assemble(scenario, case, outputs, options)
}

/// The twin's modes from its free response, as a black box: the matrix pencil on q = (z, th1, th2),
/// labelled heave, pitch, roll by the nearest analytic pulsation (|lambda| of the damped modes).
pub fn identify_twin(trace: &Trace, dt_s: f64, reference: &Modes) -> Result<[IdentifiedMode; 3], IdentifyError> {
    let channels: Vec<Vec<f64>> = (0..3).map(|i| trace.q_series(i)).collect();
    let decimate = ((IDENTIFY_DT_S / dt_s).round() as usize).max(1);
    // An offset term absorbs any constant error of the twin's equilibrium.
    let found = matrix_pencil(&channels, dt_s, decimate, 3, true)?;
    let refs: Vec<f64> = reference.damped.iter().map(|d| d.omega_n_rad_s).collect();
    let idx = match_to_reference(&found, &refs);
    Ok([found[idx[0]], found[idx[1]], found[idx[2]]])
}

/// The twin's modes of a machine with an axle suspension from its free response, as a black box:
/// the matrix pencil on the seven coordinates (z, th1, th2 and the four wheels' heights, taken as
/// their hop patterns). The
/// oscillating modes are labelled by the one-to-one pairing with the analytic |lambda| that is
/// nearest on a log scale; an analytic mode that is overdamped (the body's pitch and roll can be,
/// `docs/seven-dof.md`) is matched by the two real decays of the pencil nearest its own real
/// eigenvalues l_a, l_b = -omega_n (zeta -+ sqrt(zeta^2 - 1)), and reported as the model reports
/// it: omega_n = sqrt(l_a l_b), zeta = -(l_a + l_b) / (2 omega_n), omega_d = 0. Returns the body
/// modes (heave, pitch, roll) and the wheel-hop modes in [`ridecheck_machine::HopPattern::ALL`]
/// order.
pub fn identify_twin_wheeled(
    trace: &Trace,
    dt_s: f64,
    reference: &WheeledModes,
) -> Result<([IdentifiedMode; 3], [IdentifiedMode; 4]), IdentifyError> {
    let channels = wheeled_channels(trace);
    let decimate = ((IDENTIFY_DT_S / dt_s).round() as usize).max(1);
    let lambdas = pencil_eigenvalues(&channels, dt_s, decimate, 7, true)?;
    let refs: Vec<_> = reference.damped_body.iter().chain(&reference.damped_hop).collect();
    let oscillating: Vec<IdentifiedMode> = lambdas
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| IdentifiedMode {
            omega_n_rad_s: l.norm(),
            omega_d_rad_s: l.im,
            zeta: -l.re / l.norm(),
        })
        .collect();
    let osc_refs: Vec<usize> = (0..7).filter(|&k| refs[k].omega_d_rad_s > 0.0).collect();
    let missing = |found: usize| IdentifyError::ModesMissing { wanted: 7, found };
    if oscillating.len() < osc_refs.len() {
        return Err(missing(oscillating.len()));
    }
    let pairing = match_to_reference(
        &oscillating,
        &osc_refs.iter().map(|&k| refs[k].omega_n_rad_s).collect::<Vec<f64>>(),
    );
    let mut out: Vec<Option<IdentifiedMode>> = vec![None; 7];
    for (j, &k) in osc_refs.iter().enumerate() {
        out[k] = Some(oscillating[pairing[j]]);
    }
    // Real decays, without the offset's (|lambda| far below every mode's).
    let slowest = refs.iter().map(|d| d.omega_n_rad_s).fold(f64::INFINITY, f64::min);
    let mut reals: Vec<f64> = lambdas
        .iter()
        .filter(|l| l.im == 0.0 && l.re < -OFFSET_DECAY_SHARE * slowest)
        .map(|l| l.re)
        .collect();
    for k in (0..7).filter(|&k| refs[k].omega_d_rad_s == 0.0) {
        let (w, z) = (refs[k].omega_n_rad_s, refs[k].zeta);
        let root = (z * z - 1.0).max(0.0).sqrt();
        let mut pair = Vec::with_capacity(2);
        for target in [-w * (z - root), -w * (z + root)] {
            let nearest = reals
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1 / target).ln().abs().total_cmp(&(b.1 / target).ln().abs()))
                .map(|(i, _)| i)
                .ok_or_else(|| missing(7 - out.iter().filter(|m| m.is_none()).count()))?;
            pair.push(reals.remove(nearest));
        }
        let omega_n = (pair[0] * pair[1]).sqrt();
        out[k] = Some(IdentifiedMode {
            omega_n_rad_s: omega_n,
            omega_d_rad_s: 0.0,
            zeta: -(pair[0] + pair[1]) / (2.0 * omega_n),
        });
    }
    let mode = |k: usize| out[k].expect("every reference mode is matched");
    Ok((std::array::from_fn(mode), std::array::from_fn(|i| mode(3 + i))))
}

/// A real decay of the pencil slower than this share of the slowest mode's omega_n is the offset
/// term's (z = 1, lambda = 0 up to round-off), not a mode's: an overdamped mode's slower decay is
/// omega_n (zeta - sqrt(zeta^2 - 1)) >= omega_n / (2 zeta), 1e-2 allows zeta up to 50.
const OFFSET_DECAY_SHARE: f64 = 1e-2;

/// Progress of a run: jobs done, jobs in all, and the label of the job just finished (scenario and
/// job, e.g. `bump-front-right: unilateral twin`).
pub type Progress<'a> = &'a (dyn Fn(usize, usize, &str) + Sync);

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    use ridecheck_machine::{InitialState, Machine, Terrain};
    use ridecheck_model::{Matrices, Variant, modes::modes, response};

    /// The exact response is a sum of damped exponentials sampled without error; what is left is
    /// the conditioning of the pencil, far below the 0.1% / 5% goals.
    const EXACT_RESPONSE_RELATIVE_TOL: f64 = 1e-6;

    fn recovers_modes_of(machine: &Machine) {
        let dt = 1e-3;
        // Several lengths: a wrong pseudo-inverse once failed at 2.0 s and 2.1 s only.
        for duration_s in [1.9, 2.0, 2.1, 3.0] {
            let trace = response(
                machine,
                Variant::Derived,
                &Terrain::Flat,
                InitialState::PAPER_FIG2,
                duration_s,
                dt,
            );
            let reference = modes(&Matrices::new(machine, Variant::Derived));
            let found = identify_twin(&trace, dt, &reference).unwrap();
            for (i, f) in found.iter().enumerate() {
                let d = reference.damped[i];
                let ew = (f.omega_n_rad_s - d.omega_n_rad_s).abs() / d.omega_n_rad_s;
                let ez = (f.zeta - d.zeta).abs() / d.zeta;
                assert!(
                    ew < EXACT_RESPONSE_RELATIVE_TOL && ez < EXACT_RESPONSE_RELATIVE_TOL,
                    "mode {i}: found {:?}, expected {d:?} ({ew:e}, {ez:e})",
                    f
                );
            }
        }
    }

    /// The exact 7-DOF response of the axle-suspension machine file (pitch overdamped, four
    /// wheel-hop modes within 1% of each other) gives back every analytic mode.
    #[test]
    fn recovers_the_body_and_wheel_hop_modes_of_the_axle_suspension_machine() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let m = Machine::load(&root.join("validation/machines/mmt45-axle-suspension.toml")).unwrap();
        let initial = InitialState {
            qd: [0.1, 0.1, 0.1],
            wheel_qd_m_s: [0.3, -0.1, 0.2, 0.05],
            ..InitialState::REST
        };
        let dt = 1e-3;
        let trace = response(&m, Variant::Derived, &Terrain::Flat, initial, 3.0, dt);
        let reference = ridecheck_model::try_machine_modes(&m).unwrap().wheeled.unwrap();
        assert!(
            reference.damped_body.iter().any(|d| d.omega_d_rad_s == 0.0),
            "the file's pitch is overdamped: the test covers that path"
        );
        let (body, hop) = identify_twin_wheeled(&trace, dt, &reference).unwrap();
        let expected = reference.damped_body.iter().chain(&reference.damped_hop);
        for (k, (f, d)) in body.iter().chain(&hop).zip(expected).enumerate() {
            let ew = (f.omega_n_rad_s - d.omega_n_rad_s).abs() / d.omega_n_rad_s;
            let ez = (f.zeta - d.zeta).abs() / d.zeta;
            assert!(
                ew < WHEELED_EXACT_RELATIVE_TOL && ez < WHEELED_EXACT_RELATIVE_TOL,
                "mode {k}: found {f:?}, expected {d:?} ({ew:e}, {ez:e})"
            );
        }
    }

    /// Seven modes from seven channels of an exact response, the hop modes 1% apart and decayed
    /// within 0.4 s of a 3 s record: the pencil's conditioning, still far below the twin's checks.
    const WHEELED_EXACT_RELATIVE_TOL: f64 = 1e-5;

    #[test]
    fn the_queue_runs_the_plan_as_one_case_after_the_other_would() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let scenario = crate::scenario::load(&root.join("validation/scenarios/bump-front-right.toml"), None).unwrap();
        let options = RunOptions {
            // A coarse step keeps the test fast; p_max h = 200 rad/s x 2.5e-4 s = 0.05 is still stable.
            dt_s: Some(1e-3),
            workers: 3,
            assumptions: Some(Arc::new(
                Thresholds::load(&root.join("validation/assumptions.toml")).unwrap(),
            )),
            ..RunOptions::default()
        };
        let jobs: Vec<plan::JobKind> = plan::plan(0, &scenario, &options).iter().map(|j| j.kind).collect();
        use ridecheck_assumptions::CheckRun;
        assert_eq!(
            jobs,
            [
                plan::JobKind::Analytic,
                plan::JobKind::Twin,
                plan::JobKind::Check(CheckRun::Unilateral),
                plan::JobKind::Check(CheckRun::Small)
            ]
        );
        let labels = Mutex::new(Vec::new());
        let queued = run_all(std::slice::from_ref(&scenario), &options, &|done, total, label| {
            labels.lock().unwrap().push((done, total, label.to_string()));
        })
        .unwrap();
        let one = run_case(&scenario, &scenario.cases[0], &options).unwrap();
        let q = &queued[0][0];
        assert_eq!(q.analytic, one.analytic);
        assert_eq!(q.twin.as_ref().map(|t| &t.trace), one.twin.as_ref().map(|t| &t.trace));
        assert_eq!(
            q.unilateral.as_ref().map(|t| &t.trace),
            one.unilateral.as_ref().map(|t| &t.trace)
        );
        assert_eq!(q.assumptions, one.assumptions);
        // Six of the scenario checks, and comfort_prediction (a road with the unilateral twin).
        assert_eq!(q.assumptions.len(), 7, "{:#?}", q.assumptions);
        let mut labels = labels.into_inner().unwrap();
        labels.sort();
        assert_eq!(labels.len(), 4);
        assert_eq!(labels[3].0, 4);
        assert!(
            labels
                .iter()
                .any(|(_, n, l)| *n == 4 && l == "bump-front-right: linearity at A/10")
        );
    }

    #[test]
    fn identifies_the_paper_machine_from_its_exact_free_response() {
        recovers_modes_of(&Machine::paper_mmt45());
    }

    #[test]
    fn separates_coupled_heave_and_pitch_when_l1_differs_from_l2() {
        // l1 != l2 couples heave and pitch (eq. 7's off-diagonal terms); J1 chosen so that the
        // uncoupled heave and pitch pulsations would be equal (K_zz / m = K_th1th1 / J1): the
        // coupling then splits them by about 25%, with both modes mixing heave and pitch.
        let m = Machine {
            l1_m: 1.5,
            l2_m: 2.5,
            j1_pitch_kg_m2: 17000.0,
            c_n_s_m: 2000.0,
            ..Machine::paper_mmt45()
        };
        let r = modes(&Matrices::new(&m, Variant::Derived));
        let (a, b) = (r.damped[0].omega_n_rad_s, r.damped[1].omega_n_rad_s);
        assert!((a / b - 1.0).abs() < 0.3, "modes not close: {a} {b}");
        recovers_modes_of(&m);
    }
}
