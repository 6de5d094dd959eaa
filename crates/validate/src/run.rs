//! Running both models on every case of the scenarios, on a small work queue of threads.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use ridecheck_assumptions::{Assumption, ScenarioRun, Thresholds, check_scenario};
use ridecheck_machine::Trace;
use ridecheck_model::{Matrices, Modes, Variant, modes, response};
use ridecheck_twin::{TwinConfig, TwinError, TwinRun, simulate};

use crate::identify::{IdentifiedMode, IdentifyError, match_to_reference, matrix_pencil};
use crate::scenario::{Case, Scenario};

/// Sample step of the signals the matrix pencil sees, s. Decimating the 1 ms traces to 2 ms keeps
/// 15 samples per period of the stiffest (200 rad/s) mode and a small SVD.
pub const IDENTIFY_DT_S: f64 = 2e-3;

/// Settings of a run that come from the command line.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// Twin step override, s (`--dt`).
    pub dt_s: Option<f64>,
    /// Whether the twin compensates the implicit motor's extra damping (not `--uncompensated`).
    pub compensate_damping: bool,
    /// Worker threads.
    pub workers: usize,
    /// Thresholds of the assumption checks (issue 6); `None` skips them.
    pub assumptions: Option<Arc<Thresholds>>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            dt_s: None,
            compensate_damping: true,
            workers: std::thread::available_parallelism().map_or(2, |n| n.get()),
            assumptions: None,
        }
    }
}

/// Why a run could not be made (bad input, not a failed check).
#[derive(Debug, Clone, PartialEq)]
pub enum RunError {
    /// The twin refused the settings.
    Twin {
        /// The scenario.
        scenario: String,
        /// The scenario file.
        file: std::path::PathBuf,
        /// The twin's reason.
        error: TwinError,
    },
    /// The two traces are not on the same time grid.
    Grid {
        /// The scenario.
        scenario: String,
        /// What differs.
        reason: String,
    },
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Twin { scenario, file, error } => match error {
                TwinError::StepTooLarge { .. } => write!(
                    f,
                    "{} (scenario {scenario}): key `dt_s` (or --dt): {error}; use a smaller step",
                    file.display()
                ),
                _ => write!(f, "{} (scenario {scenario}): {error}", file.display()),
            },
            RunError::Grid { scenario, reason } => write!(f, "scenario {scenario}: {reason}"),
        }
    }
}

impl std::error::Error for RunError {}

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
    /// Verdicts of the assumption checks ([`ridecheck_assumptions::check_scenario`]) for
    /// single-run scenarios, when thresholds were given.
    pub assumptions: Vec<Assumption>,
    /// The unilateral twin's run of the assumption checks (scenarios with a road).
    pub unilateral: Option<TwinRun>,
    /// The twin settings used.
    pub twin_config: TwinConfig,
    /// Sample step of both traces, s.
    pub output_dt_s: f64,
    /// Wall time of the case, s (kept out of the JSON report).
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
        ..default
    }
}

/// Keeps the samples of `analytic` at the times of `twin` (both start at 0 on grids of the same
/// step); fails when a twin sample has no analytic sample at its time.
fn align(analytic: &Trace, twin: &Trace, dt_s: f64, scenario: &str) -> Result<(Trace, Trace, Vec<usize>), RunError> {
    // Times agree to round-off of k * dt; a thousandth of a step is far from the next sample.
    let slack_s = 1e-3 * dt_s;
    let mut a = Trace {
        static_load_n: analytic.static_load_n,
        ..Trace::default()
    };
    let mut b = Trace {
        static_load_n: twin.static_load_n,
        ..Trace::default()
    };
    let mut kept = Vec::with_capacity(twin.len());
    for (j, &t) in twin.t_s.iter().enumerate() {
        let i = (t / dt_s).round() as usize;
        if i >= analytic.len() {
            break;
        }
        if (analytic.t_s[i] - t).abs() > slack_s {
            return Err(RunError::Grid {
                scenario: scenario.to_string(),
                reason: format!(
                    "twin sample at t = {t} s has no analytic sample (nearest {})",
                    analytic.t_s[i]
                ),
            });
        }
        push(&mut a, analytic, i);
        push(&mut b, twin, j);
        kept.push(j);
    }
    if a.len() < analytic.len().min(twin.len()).saturating_sub(1) || a.is_empty() {
        return Err(RunError::Grid {
            scenario: scenario.to_string(),
            reason: format!(
                "only {} of {} twin samples match the analytic grid",
                a.len(),
                twin.len()
            ),
        });
    }
    Ok((a, b, kept))
}

/// Every `every`-th sample of `trace`, from the first.
fn thin(trace: &Trace, every: usize) -> Trace {
    let mut out = Trace {
        static_load_n: trace.static_load_n,
        ..Trace::default()
    };
    for i in (0..trace.len()).step_by(every.max(1)) {
        push(&mut out, trace, i);
    }
    out
}

fn push(out: &mut Trace, from: &Trace, i: usize) {
    out.t_s.push(from.t_s[i]);
    out.q.push(from.q[i]);
    out.qd.push(from.qd[i]);
    out.qdd.push(from.qdd[i]);
    out.road_m.push(from.road_m[i]);
    out.deflection_m.push(from.deflection_m[i]);
    out.tire_force_n.push(from.tire_force_n[i]);
}

/// Runs one case: the analytic modes and response, the twin, and the twin's identified modes.
pub fn run_case(scenario: &Scenario, case: &Case, options: &RunOptions) -> Result<CaseResult, RunError> {
    let start = Instant::now();
    let config = twin_config(scenario, options);
    let output_dt_s = config.dt_s * config.sample_every as f64;
    let m = &case.machine;
    let derived = modes(&Matrices::new(m, Variant::Derived));
    let printed_modes = modes(&Matrices::new(m, Variant::PrintedEq7));
    // The exact response is computed at the twin's own step and thinned to the output grid: its
    // first-order hold then interpolates the road every dt (as the twin feels it), not every output
    // step, whose interpolation of the 0.2 m bump would alone differ by 2.5e-4 of the pitch peak.
    let fine = response(
        m,
        Variant::Derived,
        &case.terrain,
        case.initial,
        case.duration_s,
        config.dt_s,
    );
    let mut analytic = thin(&fine, config.sample_every);
    let mut twin = None;
    let mut identified = None;
    if case.twin {
        let mut run =
            simulate(m, &case.terrain, case.initial, case.duration_s, &config).map_err(|error| RunError::Twin {
                scenario: scenario.name.clone(),
                file: scenario.file.clone(),
                error,
            })?;
        let (a, b, kept) = align(&analytic, &run.trace, output_dt_s, &scenario.name)?;
        analytic = a;
        run.trace = b;
        if run.scene.chassis.len() > kept.len() {
            fn pick<T: Clone>(v: &mut Vec<T>, kept: &[usize]) {
                let old = std::mem::take(v);
                *v = kept.iter().filter_map(|&j| old.get(j).cloned()).collect();
            }
            pick(&mut run.scene.chassis, &kept);
            pick(&mut run.scene.corners_m, &kept);
            pick(&mut run.scene.tire_points_m, &kept);
        }
        if scenario.wants_modes() {
            identified = Some(identify_twin(&run.trace, output_dt_s, &derived));
        }
        twin = Some(run);
    }
    let mut assumptions = Vec::new();
    let mut unilateral = None;
    // Single-run scenarios only: a sweep or a multi-case scenario repeats runs checked elsewhere.
    if let (Some(th), Some(tw), None, None) = (&options.assumptions, &twin, &scenario.sweep, &case.case) {
        let run = ScenarioRun {
            scenario: &scenario.name,
            machine: m,
            terrain: &case.terrain,
            initial: case.initial,
            duration_s: case.duration_s,
            twin_config: &config,
            analytic: &analytic,
            twin: &tw.trace,
        };
        let checked = check_scenario(&run, th).map_err(|error| RunError::Twin {
            scenario: scenario.name.clone(),
            file: scenario.file.clone(),
            error,
        })?;
        assumptions = checked.assumptions;
        unilateral = checked.unilateral;
    }
    Ok(CaseResult {
        case: case.clone(),
        modes: derived,
        printed_modes,
        analytic,
        twin,
        identified,
        assumptions,
        unilateral,
        twin_config: config,
        output_dt_s,
        wall_s: start.elapsed().as_secs_f64(),
    })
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

/// Progress of a run: jobs done, jobs in all, and the scenario of the job just finished.
pub type Progress<'a> = &'a (dyn Fn(usize, usize, &str) + Sync);

/// Runs every case of every scenario on `options.workers` threads (a shared queue, longest jobs
/// first). Results come back in scenario and case order whatever the scheduling, so reports are
/// deterministic.
pub fn run_all(
    scenarios: &[Scenario],
    options: &RunOptions,
    progress: Progress,
) -> Result<Vec<Vec<CaseResult>>, RunError> {
    let mut jobs: Vec<(usize, usize)> = scenarios
        .iter()
        .enumerate()
        .flat_map(|(s, sc)| (0..sc.cases.len()).map(move |c| (s, c)))
        .collect();
    // Longest first: simulated time of twin runs (analytic-only points are cheap).
    let cost = |&(s, c): &(usize, usize)| {
        let case = &scenarios[s].cases[c];
        let sc = &scenarios[s];
        // The assumption checks run the twin twice more (unilateral, a tenth of the input) on roads.
        let reruns = if options.assumptions.is_some()
            && sc.sweep.is_none()
            && case.case.is_none()
            && !matches!(case.terrain, ridecheck_machine::Terrain::Flat)
        {
            3.0
        } else {
            1.0
        };
        if case.twin { reruns * case.duration_s } else { 0.0 }
    };
    jobs.sort_by(|a, b| cost(b).total_cmp(&cost(a)).then(a.cmp(b)));
    let total = jobs.len();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<CaseResult, RunError>>>> = Mutex::new((0..total).map(|_| None).collect());
    let workers = options.workers.clamp(1, total.max(1));
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    if k >= total {
                        break;
                    }
                    let (s, c) = jobs[k];
                    let r = run_case(&scenarios[s], &scenarios[s].cases[c], options);
                    let failed = r.is_err();
                    results.lock().expect("no worker panics holding the lock")[k] = Some(r);
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    progress(n, total, &scenarios[s].name);
                    if failed {
                        // Stop handing out work; the error is reported below.
                        next.store(total, Ordering::SeqCst);
                    }
                }
            });
        }
    });
    let mut by_job = results.into_inner().expect("workers finished");
    let mut out: Vec<Vec<Option<CaseResult>>> = scenarios.iter().map(|s| vec![None; s.cases.len()]).collect();
    let mut first_error: Option<(usize, usize, RunError)> = None;
    for (k, r) in by_job.iter_mut().enumerate() {
        let (s, c) = jobs[k];
        match r.take() {
            Some(Ok(res)) => out[s][c] = Some(res),
            Some(Err(e)) if first_error.as_ref().is_none_or(|(fs, fc, _)| (s, c) < (*fs, *fc)) => {
                first_error = Some((s, c, e));
            }
            Some(Err(_)) => {}
            None => {}
        }
    }
    if let Some((_, _, e)) = first_error {
        return Err(e);
    }
    Ok(out
        .into_iter()
        .map(|v| v.into_iter().map(|c| c.expect("every job ran")).collect())
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use ridecheck_machine::{InitialState, Machine, Terrain};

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
