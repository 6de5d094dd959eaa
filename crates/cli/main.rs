//! `validate`: the main job of ridecheck. Parses the command line, calls `ridecheck_validate` and
//! prints; the library decides the exit code ([`Outcome::exit_code`]): 0 (every check passed), 1 (a
//! check failed), 2 (bad input or usage).

mod args;
mod progress;

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{anyhow, bail};
use clap::Parser;
use ridecheck_files::write_atomic;
use ridecheck_machine::Machine;
use ridecheck_record::{RecordOptions, write_recording};
use ridecheck_validate::output_files::JsonSink;
use ridecheck_validate::parallel::par_map;
use ridecheck_validate::report::count;
use ridecheck_validate::ridecheck_assumptions::Thresholds;
use ridecheck_validate::run::RunOptions;
use ridecheck_validate::{EXIT_BAD_INPUT, EXIT_PASS, Outcome, OutputPlan, output_files, recording, scenario};

use crate::args::{Args, Command, DEFAULT_SCENARIOS_DIR, Options};

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(code) => ExitCode::from(code),
        // A closed stdout (`validate --all | head`) is not an error of the run.
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            ExitCode::from(EXIT_PASS)
        }
        Err(e) => {
            eprintln!("validate: error: {e:#}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

/// The scenario files asked for: every file of the folder (`--all`, `--list`, `validate
/// assumptions`), or names in the folder and paths.
fn scenario_files(args: &Args) -> anyhow::Result<Vec<PathBuf>> {
    let dir = &args.options.scenarios_dir;
    if args.all || args.list || args.command.is_some() {
        if !dir.is_dir() {
            bail!("{}", missing_folder(dir));
        }
        let files = scenario::list_dir(dir)?;
        if files.is_empty() {
            bail!("{}: no scenario files (*.toml)", dir.display());
        }
        return Ok(files);
    }
    args.scenarios
        .iter()
        .map(|s| {
            let by_name = dir.join(format!("{s}.toml"));
            let as_path = PathBuf::from(s);
            if by_name.is_file() {
                Ok(by_name)
            } else if as_path.is_file() {
                Ok(as_path)
            } else if !dir.is_dir() {
                Err(anyhow!(
                    "no scenario `{s}`: no file of that path, and {}",
                    missing_folder(dir)
                ))
            } else {
                Err(anyhow!(
                    "no scenario `{s}`: neither {} nor a file of that path exists (see --list)",
                    by_name.display()
                ))
            }
        })
        .collect()
}

/// Why the scenarios folder `dir` is not there: relative paths are read from the working directory,
/// which is named, with what to do.
fn missing_folder(dir: &std::path::Path) -> String {
    let cwd = std::env::current_dir().map_or_else(|_| "?".to_string(), |d| d.display().to_string());
    let hint = if dir == std::path::Path::new(DEFAULT_SCENARIOS_DIR) {
        "run from the repository root or give --scenarios DIR"
    } else {
        "give --scenarios DIR of an existing folder"
    };
    let place = if dir.is_relative() {
        format!(" in the working directory {cwd}")
    } else {
        String::new()
    };
    format!("the scenarios folder {} does not exist{place} ({hint})", dir.display())
}

/// The name of the thresholds file looked up beside a scenarios folder (`<folder>/../assumptions.toml`).
const THRESHOLDS_FILE: &str = "assumptions.toml";

/// Thresholds of the assumption checks, with where they came from in words (for the output): the
/// file given (`--assumptions`); else `assumptions.toml` beside the folder of the scenario files
/// (`<folder>/../assumptions.toml`, as `validation/` holds `scenarios/` and the thresholds), so a
/// scenario given by path finds its own wherever the run starts; else the one beside the
/// `--scenarios` folder; else the built-in thresholds (the repository's file as built), said so.
/// Scenario files whose folders have different thresholds files are refused (give --assumptions).
fn thresholds(o: &Options, files: &[PathBuf]) -> anyhow::Result<Option<(Thresholds, Option<PathBuf>, String)>> {
    if o.no_assumptions {
        return Ok(None);
    }
    if let Some(p) = &o.assumptions {
        return Ok(Some((
            Thresholds::load(p)?,
            Some(p.clone()),
            format!("{} (--assumptions)", p.display()),
        )));
    }
    let beside = |dir: &Path| dir.join("..").join(THRESHOLDS_FILE);
    let mut found: Vec<(PathBuf, PathBuf)> = Vec::new();
    for f in files {
        let candidate = beside(f.parent().unwrap_or(Path::new(".")));
        if candidate.is_file() {
            let resolved = candidate.canonicalize().unwrap_or_else(|_| candidate.clone());
            if !found.iter().any(|(r, _)| *r == resolved) {
                found.push((resolved, candidate));
            }
        }
    }
    if let [(_, a), (_, b), ..] = found.as_slice() {
        bail!(
            "the scenario files come from folders with different thresholds files, {} and {}: give --assumptions FILE",
            a.display(),
            b.display()
        );
    }
    if let Some((_, file)) = found.pop() {
        let said = format!("{} (beside the scenario files' folder)", file.display());
        return Ok(Some((Thresholds::load(&file)?, Some(file), said)));
    }
    let default = beside(&o.scenarios_dir);
    if default.is_file() {
        let said = format!(
            "{} (beside --scenarios {})",
            default.display(),
            o.scenarios_dir.display()
        );
        return Ok(Some((Thresholds::load(&default)?, Some(default), said)));
    }
    if o.strict_assumptions {
        bail!(
            "--strict-assumptions: no thresholds file {} nor beside the scenario files' folder (give --assumptions FILE)",
            default.display()
        )
    }
    Ok(Some((
        Thresholds::built_in(),
        None,
        format!(
            "built-in defaults, {} (no {THRESHOLDS_FILE} beside the scenario files' folder or --scenarios)",
            ridecheck_validate::ridecheck_assumptions::BUILT_IN_THRESHOLDS
        ),
    )))
}

fn run(args: &Args) -> anyhow::Result<u8> {
    let start = Instant::now();
    let o = &args.options;
    if let Some(dt) = o.dt
        && !(dt.is_finite() && dt > 0.0)
    {
        bail!("--dt: must be a finite number > 0, found {dt}");
    }
    if o.jobs == Some(0) {
        bail!("--jobs: must be >= 1");
    }
    let twin_perturbation = o.twin_perturbation()?;
    let assumptions_only = matches!(args.command, Some(Command::Assumptions));
    if assumptions_only && o.no_assumptions {
        bail!("`validate assumptions` and --no-assumptions contradict each other");
    }
    let mut files = scenario_files(args)?;
    // Every file of the folder on one machine: only the scenarios written for its kind of machine.
    if let (true, Some(path)) = (args.all || args.list || args.command.is_some(), &o.machine) {
        let (same, other) = scenario::split_by_machine_kind(&files, &Machine::load(path)?)?;
        if !other.is_empty() {
            let names: Vec<String> = other
                .iter()
                .filter_map(|f| f.file_stem().map(|s| s.to_string_lossy().into_owned()))
                .collect();
            eprintln!(
                "validate: --machine {}: skipping {} scenarios written for a machine {} an axle suspension: {}",
                path.display(),
                other.len(),
                if Machine::load(path)?.suspension.is_some() {
                    "without"
                } else {
                    "with"
                },
                names.join(", ")
            );
        }
        files = same;
    }
    // Scenarios named one by one on a machine of the other kind: refused, whichever kind it is (the
    // scenario's initial state, road and checks are written for its own kind of machine).
    // A machine file that cannot be read is left to the scenario loader, which names its key.
    if let (false, Some(path)) = (args.all || args.list || args.command.is_some(), &o.machine)
        && let Ok(given) = Machine::load(path)
    {
        let (_, other) = scenario::split_by_machine_kind(&files, &given)?;
        if let Some(f) = other.first() {
            let (has, written) = if given.suspension.is_some() {
                ("has an axle suspension ([suspension])", "without one")
            } else {
                ("has no axle suspension ([suspension])", "with one")
            };
            bail!(
                "--machine {}: {has}, and the scenario {} was written for a machine {written} (its key `machine`); \
                 give a machine of its kind, or run it without --machine",
                path.display(),
                f.display()
            );
        }
    }
    let scenarios = ridecheck_validate::load_all(&files, o.machine.as_deref())?;
    if args.list {
        let mut out = String::new();
        for s in &scenarios {
            writeln!(out, "{:<24} {:<28} {}", s.name, s.cites, s.description)?;
            // Each check with its tolerance and its reason: what the scenario holds the twin to.
            for c in &s.checks {
                let coords: Vec<&str> = c.coordinates.iter().map(|c| c.name()).collect();
                let of = if coords.is_empty() {
                    String::new()
                } else {
                    format!(" ({})", coords.join(", "))
                };
                writeln!(
                    out,
                    "    check {}{of} {} error <= {:e}: {}",
                    c.quantity,
                    c.error.name(),
                    c.tolerance,
                    c.why
                )?;
            }
        }
        print_stdout(&out)?;
        return Ok(EXIT_PASS);
    }
    let machine = match &o.machine {
        Some(p) => Machine::load(p)?,
        None => Machine::load(&scenarios[0].machine_file)?,
    };

    let thresholds = thresholds(o, &files)?;

    // Every output is planned and checked before any simulation runs: distinct scenario names, no
    // output that is an input or another output, the folder locked for this run, --json writable.
    let record = !o.no_record;
    let inputs = output_files::inputs(
        &scenarios,
        o.machine.as_deref(),
        thresholds.as_ref().and_then(|t| t.1.as_deref()),
    );
    let plan = OutputPlan::new(&o.out, o.json.as_deref(), record, &scenarios, &inputs)?;
    let prepared = plan.prepare()?;
    let stale = &prepared.removed;
    if !stale.is_empty() {
        eprintln!(
            "validate: removed {} left by other runs: {}",
            count(stale.len(), "temporary file"),
            stale
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }

    let options = RunOptions {
        dt_s: o.dt,
        compensate_damping: !o.uncompensated,
        workers: o.jobs.unwrap_or(RunOptions::default().workers),
        assumptions: thresholds.as_ref().map(|t| Arc::new(t.0.clone())),
        limits: o.limits()?,
        twin_perturbation,
    };
    let bar = progress::Bar::new();
    let outcome = Outcome::run(scenarios, machine, &options, &|d, t, s| bar.update(d, t, s))?;
    let run_s = start.elapsed().as_secs_f64();
    let strict = o.strict_assumptions;

    let perturbed = twin_perturbation.describe();
    let mut out = String::new();
    if let Some(p) = &perturbed {
        writeln!(out, "== {p}")?;
    }
    out.push_str(&outcome.terminal(assumptions_only));
    let header = format!(
        "Scenarios from {}; twin {}; {}.",
        o.scenarios_dir.display(),
        if o.uncompensated {
            "joints UNCOMPENSATED"
        } else {
            "joints compensated"
        },
        count(options.workers, "worker")
    );
    let mut header = match &thresholds {
        Some((_, _, said)) => format!("{header} Assumption thresholds: {said}."),
        None => header,
    };
    if let Some(p) = &perturbed {
        write!(header, "\n\n**{p}**")?;
    }
    write_atomic(&plan.report, outcome.markdown(&header))?;
    // `--json -`: the document is stdout, so the human report goes to stderr.
    let json_to_stdout = matches!(prepared.json, Some(JsonSink::Stdout));
    if let Some(sink) = prepared.json {
        let mut json = outcome.json();
        if let (Some(p), Some(map)) = (&perturbed, json.as_object_mut()) {
            map.insert(
                "twin_perturbation".into(),
                serde_json::json!({
                    "k_factor": twin_perturbation.k_factor,
                    "c_factor": twin_perturbation.c_factor,
                    "note": p,
                }),
            );
        }
        sink.write(serde_json::to_string_pretty(&json)?.as_bytes())?;
    }
    let recorded = write_recordings(&outcome.reports, &plan.recordings, options.workers)?;

    if !recorded.is_empty() {
        writeln!(out, "== recordings (Rerun .rrd)\n{}", recorded.trim_end())?;
    }
    if let Some((_, _, said)) = &thresholds {
        writeln!(out, "   assumption thresholds: {said}")?;
    }
    writeln!(
        out,
        "\n{}{}: {}, {} failed, {}; assumptions {} checked, {} violated{}; report {}; wall time {:.1} s (runs {:.1} s)",
        outcome.verdict(strict),
        if perturbed.is_some() { " (TWIN PERTURBED)" } else { "" },
        count(outcome.check_count(), "check"),
        outcome.failed_count(),
        count(outcome.reports.len(), "scenario"),
        outcome.assumptions().count(),
        outcome.violated().count(),
        if strict { " (strict)" } else { " (findings)" },
        plan.report.display(),
        start.elapsed().as_secs_f64(),
        run_s
    )?;
    out.push_str(&outcome.failures(strict));
    if json_to_stdout {
        eprint!("{out}");
    } else {
        print_stdout(&out)?;
    }
    Ok(outcome.exit_code(strict))
}

/// Writes each scenario's recording (`paths[i]` for `reports[i]`), `workers` at a time: the
/// recordings are independent, and encoding them is a tenth of a `validate --all`. Returns one line
/// per recording, in scenario order, or the first error in that order (each file appears whole or
/// not at all, `write_recording`).
fn write_recordings(
    reports: &[ridecheck_validate::ScenarioReport],
    paths: &[PathBuf],
    workers: usize,
) -> anyhow::Result<String> {
    let pairs: Vec<_> = reports.iter().zip(paths).collect();
    par_map(&pairs, workers, |(r, path)| {
        let stats = write_recording(path, &recording::content(r), &RecordOptions::default())
            .map_err(|e| anyhow!("recording {}: {e}", r.scenario.name))?;
        Ok(format!(
            "   {}: {:.2} MB written in {:.3} s (its runs took {:.3} s)\n",
            path.display(),
            stats.bytes as f64 / 1e6,
            stats.write_s,
            r.wall_s()
        ))
    })
    .into_iter()
    .collect()
}

/// Prints the text; a closed stdout (`validate --all | head`) is not an error of the run, so the
/// exit code still tells whether the checks passed.
fn print_stdout(text: &str) -> anyhow::Result<()> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}
