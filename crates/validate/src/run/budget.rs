//! The budget of a plan, checked before any run: steps, samples and memory of every job, and the
//! road's heightfield, against stated limits ([`Limits`]). What exceeds them is refused with the key
//! to change ([`RunError::Input`]); `--max-steps` and `--max-memory-mb` raise the limits.
//!
//! # What is counted
//! - steps: a twin run takes round(duration / dt) steps of `substeps` solver substeps each (the
//!   unit of its work); an analytic run round(duration / dt) steps of the exact stepper (at the
//!   twin's step, see `case::run_job`). The plan's total is held to [`Limits::max_steps`].
//! - memory: what the runs keep until the report, all cases at once, and what the jobs running at
//!   once (`--jobs`) hold above it while they run ([`held_bytes`]). A sample takes what its types
//!   say ([`sample_bytes`]: [`Trace::bytes_per_sample`] for this machine, with or without wheels,
//!   plus [`Scene::bytes_per_sample`] for a twin run and [`ActuatorTrace::bytes_per_sample`] for a
//!   closed loop). The runs thin to the output step while stepping (every `sample_every`-th step),
//!   except the linear closed loop, which keeps every step and thins at its end
//!   (`crate::control::thin_as_twin`): it holds both while it thins. A twin run holds its
//!   heightfield ([`FIELD_SAMPLE_BYTES`] per height) while its world steps; a comparison of
//!   controllers keeps one of them after. Held to [`Limits::max_memory_bytes`]; a counting
//!   allocator holds each kind of job's estimate within 25 % of its measured peak
//!   (`crates/validate/tests/budget.rs`).
//! - the heightfield of each twin run, held to [`Limits::max_field_samples`] (the twin's
//!   [`MAX_FIELD_SAMPLES`], raised in proportion with the memory limit).
//!
//! # Which key is named
//! A run with too many steps names `duration_s` when the run would exceed the limit at the twin's
//! default step and substeps; otherwise the step (`dt_s`, or `--dt`) or `substeps`, whichever is
//! further from its default. Too much memory names the sweep's `values` / `step` when one sweep
//! point alone fits, `output_dt_s` when the file's step is finer than the default and the default
//! would fit, else `duration_s`. Several scenarios that fit alone but not together name the limit.

use std::path::{Path, PathBuf};

use ridecheck_control::ActuatorTrace;
use ridecheck_machine::{Machine, Scene, Trace};
use ridecheck_record::Model;
use ridecheck_twin::TwinConfig;
use ridecheck_twin::field::{MAX_FIELD_SAMPLES, field_samples};

use crate::run::plan::{JobKind, case_jobs};
use crate::run::{RunError, RunOptions, twin_config};
use crate::scenario::{Case, DEFAULT_OUTPUT_DT_S, Scenario};

/// Default ceiling of the plan's steps (twin solver substeps plus analytic steps): about 10 minutes
/// of one core at the measured ~5.5 us per twin substep (forced-sine: three twin runs of 4e5
/// substeps in 6.6 s). `validate --all` plans 1.5e7 (the random roads included); a one-hour run at
/// the default step plans 1.4e8 per twin run and needs `--max-steps`.
pub const DEFAULT_MAX_STEPS: u64 = 100_000_000;

/// Default ceiling of the memory the runs keep, MB (1e6 bytes): 2 GB leaves room on a machine of
/// 8 GB for the build, a second run and the recording of a scenario, which the writer makes from
/// these traces one scenario at a time. `validate --all --no-record` (the random roads included)
/// is estimated at 632 MB held at once and peaks at 583 MB resident as a whole process (measured
/// with `/usr/bin/time -v`, two workers).
pub const DEFAULT_MAX_MEMORY_MB: u64 = 2_000;

/// Bytes per height of a twin run's heightfield while the world steps: the grid the run returns,
/// the field's parry shape and the collider's clone of it (8 bytes per height each, plus parry's
/// cell statuses), measured 25.6-25.7 bytes per height by a counting allocator
/// (`cargo run --release --example field_memory`); rounded up.
pub const FIELD_SAMPLE_BYTES: u64 = 26;

/// The limits a plan is held to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Largest total of steps ([`DEFAULT_MAX_STEPS`], `--max-steps`).
    pub max_steps: u64,
    /// Largest memory kept by the runs, bytes ([`DEFAULT_MAX_MEMORY_MB`], `--max-memory-mb`).
    pub max_memory_bytes: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_steps: DEFAULT_MAX_STEPS,
            max_memory_bytes: DEFAULT_MAX_MEMORY_MB * 1_000_000,
        }
    }
}

impl Limits {
    /// Largest heightfield of one twin run: the twin's [`MAX_FIELD_SAMPLES`], scaled by how far the
    /// memory limit is raised above its default (never below the twin's own).
    pub fn max_field_samples(&self) -> usize {
        let default = DEFAULT_MAX_MEMORY_MB * 1_000_000;
        if self.max_memory_bytes <= default {
            MAX_FIELD_SAMPLES
        } else {
            let scaled = MAX_FIELD_SAMPLES as f64 * (self.max_memory_bytes as f64 / default as f64);
            scaled.min(usize::MAX as f64) as usize
        }
    }
}

/// The estimate of one job.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JobCost {
    /// Steps (solver substeps for the twin), saturating.
    pub steps: u64,
    /// Samples kept.
    pub samples: u64,
    /// Heights of the twin's field (0 for the analytic model).
    pub field_samples: u64,
    /// Bytes kept until the report, saturating.
    pub bytes: u64,
    /// The most bytes the job holds while it runs (at least `bytes`), saturating.
    pub peak_bytes: u64,
}

/// The estimate of a whole plan.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Budget {
    /// Steps of every job, saturating.
    pub steps: u64,
    /// Bytes kept by every job, and held above that by the jobs running at once, saturating.
    pub bytes: u64,
    /// Jobs counted.
    pub jobs: usize,
}

/// Steps of a run of `duration_s` at `dt_s`, as the models count them (round(duration / dt));
/// saturating for absurd inputs.
fn run_steps(duration_s: f64, dt_s: f64) -> u64 {
    let n = (duration_s / dt_s).round();
    if n.is_finite() && n < u64::MAX as f64 {
        n as u64
    } else {
        u64::MAX
    }
}

/// Bytes of one sample a job of `kind` keeps on `machine`: its trace, the twin's 3-D poses, the
/// closed loop's actuator channel.
pub fn sample_bytes(machine: &Machine, kind: JobKind) -> u64 {
    let trace = Trace::bytes_per_sample(machine);
    let scene = Scene::bytes_per_sample(machine);
    let actuator = ActuatorTrace::bytes_per_sample();
    (match kind {
        JobKind::Analytic => trace,
        JobKind::Twin | JobKind::Check(_) => trace + scene,
        JobKind::Control(_, Model::Analytic) => trace + actuator,
        JobKind::Control(..) => trace + scene + actuator,
    }) as u64
}

/// The cost of one job of `case` with the twin settings `config`.
pub fn job_cost(case: &Case, kind: JobKind, config: &TwinConfig) -> JobCost {
    let every = config.sample_every.max(1) as u64;
    let per_sample = sample_bytes(&case.machine, kind);
    match kind {
        JobKind::Analytic => {
            let steps = run_steps(case.duration_s, config.dt_s);
            let samples = steps / every + 1;
            let bytes = samples.saturating_mul(per_sample);
            JobCost {
                steps,
                samples,
                field_samples: 0,
                bytes,
                peak_bytes: bytes,
            }
        }
        JobKind::Control(_, Model::Analytic) => {
            // Every step kept, then thinned to the output step with both held.
            let steps = run_steps(case.duration_s, config.dt_s);
            let samples = steps / every + 1;
            let bytes = samples.saturating_mul(per_sample);
            JobCost {
                steps,
                samples,
                field_samples: 0,
                bytes,
                peak_bytes: (steps + 1).saturating_mul(per_sample).saturating_add(bytes),
            }
        }
        JobKind::Twin | JobKind::Check(_) | JobKind::Control(..) => {
            let n = run_steps(case.duration_s, config.dt_s).max(1);
            let samples = n / every + 1;
            let field = field_samples(&case.machine, &case.terrain, case.duration_s, config.heightfield_cell_m) as u64;
            // A comparison of controllers keeps one heightfield, its first twin run's
            // (`crate::control::keeps_heightfield`); the others drop theirs when they end.
            let kept_field = match kind {
                JobKind::Control(law, model) if !crate::control::keeps_heightfield(law, model) => 0,
                _ => field,
            };
            let traces = samples.saturating_mul(per_sample);
            JobCost {
                steps: n.saturating_mul(config.substeps as u64),
                samples,
                field_samples: field,
                bytes: traces.saturating_add(kept_field.saturating_mul(FIELD_SAMPLE_BYTES)),
                peak_bytes: traces.saturating_add(field.saturating_mul(FIELD_SAMPLE_BYTES)),
            }
        }
    }
}

/// The memory a set of jobs needs, bytes: what each keeps, plus what the `workers` of them that
/// hold the most above that while they run hold at once (the work queue runs `workers` jobs at a
/// time, longest first; counted as if the worst of them overlapped).
pub fn held_bytes(costs: &[JobCost], workers: usize) -> u64 {
    let mut above: Vec<u64> = costs.iter().map(|c| c.peak_bytes.saturating_sub(c.bytes)).collect();
    above.sort_unstable_by(|a, b| b.cmp(a));
    costs
        .iter()
        .map(|c| c.bytes)
        .chain(above.into_iter().take(workers.max(1)))
        .fold(0u64, u64::saturating_add)
}

/// Runs one job of `case` and drops what it made: what [`JobCost::peak_bytes`] estimates, for its
/// measurement by a counting allocator (`crates/validate/tests/budget.rs`).
#[doc(hidden)]
pub fn run_job_and_drop(scenario: &Scenario, case: &Case, kind: JobKind, options: &RunOptions) -> Result<(), RunError> {
    super::case::run_job(scenario, case, kind, options).map(drop)
}

/// A refusal of the budget, naming `key` of `file`.
fn refuse(scenario: &Scenario, case: Option<&Case>, key: &str, reason: String) -> RunError {
    let file = match (key, case) {
        ("duration_s", Some(c)) => c.source.clone(),
        ("--dt" | "--max-steps" | "--max-memory-mb", _) => PathBuf::new(),
        _ => scenario.file.clone(),
    };
    RunError::Input {
        scenario: scenario.name.clone(),
        file,
        case: case.and_then(case_label),
        key: key.to_string(),
        reason,
    }
}

/// The label of a case in messages: its sibling scenario or its sweep value.
pub(crate) fn case_label(case: &Case) -> Option<String> {
    match (&case.case, case.parameter) {
        (Some(name), _) => Some(name.clone()),
        (None, Some((p, v))) => Some(format!("{p} = {v:e}")),
        (None, None) => None,
    }
}

/// The key to name when one run of `case` takes too many steps (see the module's *Which key is
/// named*).
fn steps_key(scenario: &Scenario, case: &Case, kind: JobKind, options: &RunOptions, limits: &Limits) -> &'static str {
    let default = TwinConfig::default();
    let substeps = if kind == JobKind::Analytic { 1 } else { default.substeps };
    let at_defaults = run_steps(case.duration_s, default.dt_s).saturating_mul(substeps as u64);
    if at_defaults > limits.max_steps {
        return "duration_s";
    }
    let config = twin_config(scenario, options);
    let dt_factor = default.dt_s / config.dt_s;
    let substeps_factor = if kind == JobKind::Analytic {
        0.0
    } else {
        config.substeps as f64 / default.substeps as f64
    };
    if substeps_factor > dt_factor && scenario.substeps.is_some() {
        "substeps"
    } else if options.dt_s.is_some() {
        "--dt"
    } else if scenario.dt_s.is_some() {
        "dt_s"
    } else {
        "duration_s"
    }
}

/// Megabytes, for messages (6 significant digits).
fn mb(bytes: u64) -> String {
    format!("{} MB", crate::format::num(bytes as f64 / 1e6))
}

/// Estimates every job of every scenario and refuses what exceeds `options.limits`: a run's
/// heightfield, the plan's steps, the memory the runs keep. Returns the estimate.
pub fn check_budget(scenarios: &[Scenario], options: &RunOptions) -> Result<Budget, RunError> {
    let limits = &options.limits;
    let mut budget = Budget::default();
    // (bytes, scenario index) per scenario, and the largest single case per scenario.
    let mut per_scenario: Vec<(u64, u64)> = Vec::with_capacity(scenarios.len());
    let mut all_costs: Vec<JobCost> = Vec::new();
    for scenario in scenarios {
        let config = twin_config(scenario, options);
        let mut largest_case = 0u64;
        let mut scenario_costs: Vec<JobCost> = Vec::new();
        for case in &scenario.cases {
            let mut case_costs: Vec<JobCost> = Vec::new();
            for kind in case_jobs(scenario, case, options) {
                let cost = job_cost(case, kind, &config);
                if cost.field_samples > limits.max_field_samples() as u64 {
                    return Err(refuse(
                        scenario,
                        Some(case),
                        "duration_s",
                        format!(
                            "{} s at {:.3} m/s needs a road of {:.0} m: its heightfield would hold {:e} heights, \
                             more than the limit {:e} (raise it with --max-memory-mb, or shorten the run)",
                            case.duration_s,
                            case.machine.speed_m_s,
                            case.machine.speed_m_s * case.duration_s,
                            cost.field_samples as f64,
                            limits.max_field_samples() as f64
                        ),
                    ));
                }
                if cost.steps > limits.max_steps {
                    let key = steps_key(scenario, case, kind, options, limits);
                    let what = match kind {
                        JobKind::Analytic => format!(
                            "the analytic run takes {:e} steps (duration_s {} s / step {} s)",
                            cost.steps as f64, case.duration_s, config.dt_s
                        ),
                        _ => format!(
                            "the twin run ({}) takes {:e} solver steps (duration_s {} s / dt {} s x {} substeps)",
                            kind.name(),
                            cost.steps as f64,
                            case.duration_s,
                            config.dt_s,
                            config.substeps
                        ),
                    };
                    return Err(refuse(
                        scenario,
                        Some(case),
                        key,
                        format!(
                            "{what}, more than the limit {:e} (--max-steps)",
                            limits.max_steps as f64
                        ),
                    ));
                }
                budget.steps = budget.steps.saturating_add(cost.steps);
                budget.jobs += 1;
                case_costs.push(cost);
            }
            let case_bytes = held_bytes(&case_costs, options.workers);
            if case_bytes > limits.max_memory_bytes {
                let finer_than_default = scenario.output_dt_given && scenario.output_dt_s < DEFAULT_OUTPUT_DT_S;
                let at_default = (case_bytes as f64 * scenario.output_dt_s / DEFAULT_OUTPUT_DT_S) as u64;
                let key = if finer_than_default && at_default <= limits.max_memory_bytes {
                    "output_dt_s"
                } else {
                    "duration_s"
                };
                return Err(refuse(
                    scenario,
                    Some(case),
                    key,
                    format!(
                        "the runs of {} s sampled every {} s would keep {} in memory, more than the limit {} (--max-memory-mb)",
                        case.duration_s,
                        config.dt_s * config.sample_every as f64,
                        mb(case_bytes),
                        mb(limits.max_memory_bytes)
                    ),
                ));
            }
            scenario_costs.extend(case_costs);
            largest_case = largest_case.max(case_bytes);
        }
        let scenario_bytes = held_bytes(&scenario_costs, options.workers);
        if scenario_bytes > limits.max_memory_bytes {
            let key = scenario
                .sweep
                .as_ref()
                .map_or("duration_s", |s| sweep_key(s.values_key));
            return Err(refuse(
                scenario,
                None,
                key,
                format!(
                    "its {} runs would keep {} in memory ({} the largest), more than the limit {} (--max-memory-mb)",
                    scenario.cases.len(),
                    mb(scenario_bytes),
                    mb(largest_case),
                    mb(limits.max_memory_bytes)
                ),
            ));
        }
        all_costs.extend(scenario_costs);
        per_scenario.push((scenario_bytes, largest_case));
        if budget.steps > limits.max_steps {
            let key = scenario
                .sweep
                .as_ref()
                .map_or("--max-steps", |s| sweep_key(s.values_key));
            return Err(refuse(
                scenario,
                None,
                key,
                format!(
                    "the runs planned up to this scenario take {:e} steps, more than the limit {:e} (--max-steps)",
                    budget.steps as f64, limits.max_steps as f64
                ),
            ));
        }
    }
    budget.bytes = held_bytes(&all_costs, options.workers);
    if budget.bytes > limits.max_memory_bytes {
        let (i, _) = per_scenario
            .iter()
            .enumerate()
            .max_by_key(|(_, (b, _))| *b)
            .expect("some scenario when memory is used");
        return Err(refuse(
            &scenarios[i],
            None,
            "--max-memory-mb",
            format!(
                "the {} scenarios together would keep {} in memory (this one {}), more than the limit {}",
                scenarios.len(),
                mb(budget.bytes),
                mb(per_scenario[i].0),
                mb(limits.max_memory_bytes)
            ),
        ));
    }
    check_machine_memory(scenarios, &per_scenario, &budget, limits)?;
    Ok(budget)
}

/// The memory of this machine, bytes, as the kernel reports it (`/proc/meminfo`, Linux): `MemTotal`
/// and `MemAvailable` (what can be allocated without swapping, an estimate the kernel makes since
/// Linux 3.14), the latter lowered to what a cgroup v2 limit leaves (`memory.max` minus
/// `memory.current` of `/sys/fs/cgroup`), where there is one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MachineMemory {
    /// Installed memory, bytes.
    pub total_bytes: u64,
    /// Memory available to a new allocation, bytes.
    pub available_bytes: u64,
}

impl MachineMemory {
    /// This machine's memory, or `None` where `/proc/meminfo` is missing (not Linux).
    pub fn read() -> Option<MachineMemory> {
        let info = std::fs::read_to_string("/proc/meminfo").ok()?;
        let mut memory = MachineMemory::parse(&info)?;
        let cgroup = |name: &str| {
            std::fs::read_to_string(Path::new("/sys/fs/cgroup").join(name))
                .ok()
                .and_then(|t| t.trim().parse::<u64>().ok())
        };
        if let (Some(max), Some(current)) = (cgroup("memory.max"), cgroup("memory.current")) {
            memory.available_bytes = memory.available_bytes.min(max.saturating_sub(current));
        }
        Some(memory)
    }

    /// The `MemTotal` and `MemAvailable` lines of a `/proc/meminfo` text (kB, 1024 bytes).
    pub fn parse(meminfo: &str) -> Option<MachineMemory> {
        let field = |name: &str| {
            meminfo.lines().find_map(|l| {
                let rest = l.strip_prefix(name)?.strip_prefix(':')?;
                let kb: u64 = rest.trim().strip_suffix("kB")?.trim().parse().ok()?;
                Some(kb.saturating_mul(1024))
            })
        };
        Some(MachineMemory {
            total_bytes: field("MemTotal")?,
            available_bytes: field("MemAvailable")?,
        })
    }
}

/// Refuses a plan within the limits whose memory this machine cannot give: more than its available
/// memory ([`MachineMemory`]), or more than the allocator grants at once (asked through
/// `try_reserve_exact` and given back untouched: with the kernel's overcommit a reservation costs
/// address space only). Without the check, a raised `--max-memory-mb` let the first trace buffer's
/// allocation fail and abort the process.
fn check_machine_memory(
    scenarios: &[Scenario],
    per_scenario: &[(u64, u64)],
    budget: &Budget,
    limits: &Limits,
) -> Result<(), RunError> {
    let Some((i, _)) = per_scenario.iter().enumerate().max_by_key(|(_, (b, _))| *b) else {
        return Ok(());
    };
    let memory = MachineMemory::read();
    let has = match memory {
        Some(m) => format!(
            "this machine has {} available of {} installed (/proc/meminfo)",
            mb(m.available_bytes),
            mb(m.total_bytes)
        ),
        None => "this machine's memory is unknown (no /proc/meminfo)".to_string(),
    };
    let refuse_memory = |why: &str| {
        Err(refuse(
            &scenarios[i],
            None,
            "--max-memory-mb",
            format!(
                "the runs would keep {} in memory ({} this scenario), within the limit {} (--max-memory-mb) but {why}; \
                 {has}: shorten the runs or sample them coarser (output_dt_s)",
                mb(budget.bytes),
                mb(per_scenario[i].0),
                mb(limits.max_memory_bytes)
            ),
        ))
    };
    if let Some(m) = memory
        && budget.bytes > m.available_bytes
    {
        return refuse_memory("more than this machine can give");
    }
    let mut probe: Vec<u8> = Vec::new();
    let refused = match usize::try_from(budget.bytes) {
        Ok(n) => probe.try_reserve_exact(n).is_err(),
        Err(_) => true,
    };
    if refused {
        return refuse_memory("the allocator refuses that much");
    }
    Ok(())
}

/// The full name of the key that gave a sweep's values: `sweep.values` or `sweep.step`.
fn sweep_key(key: &str) -> &'static str {
    if key == "step" { "sweep.step" } else { "sweep.values" }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_machine_memory_is_read_from_meminfo() {
        let info = "MemTotal:       24680960 kB\nMemFree:        1000 kB\nMemAvailable:   23548928 kB\n";
        assert_eq!(
            MachineMemory::parse(info),
            Some(MachineMemory {
                total_bytes: 24_680_960 * 1024,
                available_bytes: 23_548_928 * 1024,
            })
        );
        assert_eq!(MachineMemory::parse("MemTotal: 1 kB\n"), None);
        if let Some(m) = MachineMemory::read() {
            assert!(m.available_bytes > 0 && m.total_bytes >= m.available_bytes.min(m.total_bytes));
        }
    }

    #[test]
    fn jobs_running_at_once_add_what_they_hold_above_what_they_keep() {
        let cost = |bytes, peak_bytes| JobCost {
            steps: 0,
            samples: 0,
            field_samples: 0,
            bytes,
            peak_bytes,
        };
        let costs = [cost(10, 110), cost(20, 20), cost(5, 1005), cost(1, 51)];
        // Kept: 36; above it: 1000, 100, 50, 0.
        assert_eq!(held_bytes(&costs, 1), 36 + 1000);
        assert_eq!(held_bytes(&costs, 2), 36 + 1000 + 100);
        assert_eq!(held_bytes(&costs, 8), 36 + 1150);
        assert_eq!(held_bytes(&[], 4), 0);
    }

    #[test]
    fn the_field_limit_grows_with_the_memory_limit_only() {
        assert_eq!(Limits::default().max_field_samples(), MAX_FIELD_SAMPLES);
        let raised = Limits {
            max_memory_bytes: 4 * DEFAULT_MAX_MEMORY_MB * 1_000_000,
            ..Limits::default()
        };
        assert_eq!(raised.max_field_samples(), 4 * MAX_FIELD_SAMPLES);
        let lowered = Limits {
            max_memory_bytes: 1_000_000,
            ..Limits::default()
        };
        assert_eq!(lowered.max_field_samples(), MAX_FIELD_SAMPLES);
    }
}
