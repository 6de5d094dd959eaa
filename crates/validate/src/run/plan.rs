//! The plan of a scenario: every run its cases need, each one job of the work queue.
//!
//! A case needs the analytic model ([`JobKind::Analytic`]) and, unless it is an analytic-only
//! sweep point, the linear twin ([`JobKind::Twin`]). A single-run scenario checked for its
//! assumptions needs the extra twin runs of [`CheckRun::needed`] ([`JobKind::Check`]: the unilateral
//! twin, the linearity run at a tenth of the input).

use ridecheck_assumptions::CheckRun;

pub use ridecheck_record::Model;

use crate::control::CLOSED_LOOP_MODELS;
use crate::run::RunOptions;
use crate::scenario::{Case, Scenario};

/// What one job runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum JobKind {
    /// The analytic model: its modes and its response on the twin's grid.
    Analytic,
    /// The (linear) twin of the scenario.
    Twin,
    /// An extra twin run of the assumption checks.
    Check(CheckRun),
    /// A closed loop of a `[controller]`: the law (its index in [`crate::control::ControlSpec::laws`])
    /// on one model.
    Control(u8, Model),
}

impl JobKind {
    /// A short label for the progress.
    pub fn name(self) -> &'static str {
        match self {
            JobKind::Analytic => "analytic",
            JobKind::Twin => "twin",
            JobKind::Check(run) => run.name(),
            JobKind::Control(_, model) => match model {
                Model::Analytic => "closed loop (analytic)",
                Model::Twin => "closed loop (twin)",
                Model::Unilateral => "closed loop (unilateral)",
                Model::PrintedEq7 => "closed loop (printed eq. 7)",
            },
        }
    }
}

/// One job: a run of one case of one scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Job {
    /// Index of the scenario in the list run.
    pub scenario: usize,
    /// Index of the case in its scenario.
    pub case: usize,
    /// What runs.
    pub kind: JobKind,
}

/// Whether the assumption checks run on this case: thresholds were given, the twin runs, and the
/// scenario is a single run (a sweep or a multi-case scenario repeats runs checked elsewhere).
pub fn checks_assumptions(scenario: &Scenario, case: &Case, options: &RunOptions) -> bool {
    options.assumptions.is_some() && case.twin && scenario.sweep.is_none() && case.case.is_none()
}

/// The jobs of one case, in the order a case lists them.
pub fn case_jobs(scenario: &Scenario, case: &Case, options: &RunOptions) -> Vec<JobKind> {
    let mut kinds = vec![JobKind::Analytic];
    // A comparison of controllers: every law on every model; its passive runs are the open loops.
    if let Some(control) = &scenario.control {
        for law in 0..control.laws.len() {
            kinds.extend(CLOSED_LOOP_MODELS.map(|m| JobKind::Control(law as u8, m)));
        }
        return kinds;
    }
    if case.twin {
        kinds.push(JobKind::Twin);
    }
    // A point of a road sweep: the linear model against the unilateral twin, nothing else.
    if case.road_point.is_some() {
        kinds.push(JobKind::Check(CheckRun::Unilateral));
    }
    if checks_assumptions(scenario, case, options) {
        kinds.extend(
            CheckRun::needed(&case.terrain, &case.initial)
                .into_iter()
                .map(JobKind::Check),
        );
    }
    kinds
}

/// The plan of one scenario (index `s` of the list run): the jobs of every case, in case order.
pub fn plan(s: usize, scenario: &Scenario, options: &RunOptions) -> Vec<Job> {
    scenario
        .cases
        .iter()
        .enumerate()
        .flat_map(|(c, case)| {
            case_jobs(scenario, case, options).into_iter().map(move |kind| Job {
                scenario: s,
                case: c,
                kind,
            })
        })
        .collect()
}

/// Expected cost of a job, for the longest-first order: the simulated time of a twin run (the
/// analytic response is cheap beside it).
pub fn cost(job: &Job, scenarios: &[Scenario]) -> f64 {
    match job.kind {
        JobKind::Analytic | JobKind::Control(_, Model::Analytic) => 0.0,
        JobKind::Twin | JobKind::Check(_) | JobKind::Control(..) => scenarios[job.scenario].cases[job.case].duration_s,
    }
}

/// Every job of every scenario, longest first (ties in plan order, so the order is deterministic).
pub fn schedule(scenarios: &[Scenario], options: &RunOptions) -> Vec<Job> {
    let mut jobs: Vec<Job> = scenarios
        .iter()
        .enumerate()
        .flat_map(|(s, sc)| plan(s, sc, options))
        .collect();
    jobs.sort_by(|a, b| cost(b, scenarios).total_cmp(&cost(a, scenarios)).then(a.cmp(b)));
    jobs
}
