//! `validate`: the main job of ridecheck. Parses the command line and calls `ridecheck_validate`;
//! exit codes 0 (every check passed), 1 (a check failed), 2 (bad input or usage).

mod args;
mod progress;

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, anyhow, bail};
use clap::Parser;
use ridecheck_machine::Machine;
use ridecheck_record::{RecordOptions, check_output_dir, write_recording};
use ridecheck_validate::ridecheck_assumptions::{Assumption, Thresholds, check_machine};
use ridecheck_validate::run::RunOptions;
use ridecheck_validate::{ScenarioReport, recording, report, scenario};

use crate::args::Args;

fn main() -> ExitCode {
    let args = Args::parse();
    match run(args) {
        Ok(code) => ExitCode::from(code),
        // A closed stdout (`validate --all | head`) is not an error of the run.
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            ExitCode::from(0)
        }
        Err(e) => {
            eprintln!("validate: error: {e:#}");
            ExitCode::from(2)
        }
    }
}

/// Whether the command is `validate assumptions`: every scenario, reporting the assumption checks
/// (unless the scenarios folder holds a scenario of that name).
fn is_assumptions_command(args: &Args) -> bool {
    args.scenarios.len() == 1
        && args.scenarios[0] == ASSUMPTIONS_COMMAND
        && !args.scenarios_dir.join(format!("{ASSUMPTIONS_COMMAND}.toml")).is_file()
}

/// The positional word that asks for the assumption report.
const ASSUMPTIONS_COMMAND: &str = "assumptions";

/// The scenario files asked for: names in the folder or paths.
fn scenario_files(args: &Args) -> anyhow::Result<Vec<PathBuf>> {
    if args.all || args.list || is_assumptions_command(args) {
        let files = scenario::list_dir(&args.scenarios_dir)?;
        if files.is_empty() {
            bail!("{}: no scenario files (*.toml)", args.scenarios_dir.display());
        }
        return Ok(files);
    }
    args.scenarios
        .iter()
        .map(|s| {
            let by_name = args.scenarios_dir.join(format!("{s}.toml"));
            let as_path = PathBuf::from(s);
            if by_name.is_file() {
                Ok(by_name)
            } else if as_path.is_file() {
                Ok(as_path)
            } else {
                Err(anyhow!(
                    "no scenario `{s}`: neither {} nor a file of that path exists (see --list)",
                    by_name.display()
                ))
            }
        })
        .collect()
}

/// Writes `text` to `path` through a temporary name in the same folder, then renames it.
fn write_atomic(path: &Path, text: &str) -> anyhow::Result<()> {
    let tmp = path.with_extension(format!(
        "{}.tmp",
        path.extension()
            .map(|e| e.to_string_lossy().into_owned())
            .unwrap_or_default()
    ));
    std::fs::write(&tmp, text).with_context(|| format!("{}: cannot write", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("{}: cannot rename to {}", tmp.display(), path.display()))?;
    Ok(())
}

fn run(args: Args) -> anyhow::Result<u8> {
    let start = Instant::now();
    if let Some(dt) = args.dt
        && !(dt.is_finite() && dt > 0.0)
    {
        bail!("--dt: must be a finite number > 0, found {dt}");
    }
    if args.jobs == Some(0) {
        bail!("--jobs: must be >= 1");
    }
    let assumptions_only = is_assumptions_command(&args);
    if assumptions_only && args.no_assumptions {
        bail!("`validate assumptions` and --no-assumptions contradict each other");
    }
    let files = scenario_files(&args)?;
    let scenarios = ridecheck_validate::load_all(&files, args.machine.as_deref())?;
    if args.list {
        let mut out = String::new();
        for s in &scenarios {
            writeln!(out, "{:<24} {:<28} {}", s.name, s.cites, s.description)?;
        }
        print_stdout(&out)?;
        return Ok(0);
    }
    let machine = match &args.machine {
        Some(p) => Machine::load(p)?,
        None => Machine::load(&scenarios[0].machine_file)?,
    };

    // The output folder is checked before any simulation runs.
    let record = !args.no_record;
    if record {
        check_output_dir(&args.out).map_err(|e| anyhow!("--out: {e}"))?;
    }
    std::fs::create_dir_all(&args.out).with_context(|| format!("--out: {}: cannot create", args.out.display()))?;

    // Thresholds of the assumption checks: the file given, or the default one when it exists.
    let thresholds = if args.no_assumptions {
        None
    } else {
        let default = args.scenarios_dir.join("../assumptions.toml");
        match &args.assumptions {
            Some(p) => Some(Thresholds::load(p)?),
            None if default.is_file() => Some(Thresholds::load(&default)?),
            None if args.strict_assumptions => {
                bail!(
                    "--strict-assumptions: no thresholds file {} (give --assumptions FILE)",
                    default.display()
                )
            }
            None => None,
        }
    };
    let options = RunOptions {
        dt_s: args.dt,
        compensate_damping: !args.uncompensated,
        workers: args.jobs.unwrap_or(RunOptions::default().workers),
        assumptions: thresholds.clone().map(Arc::new),
    };
    let bar = progress::Bar::new();
    let reports = ridecheck_validate::run_scenarios(scenarios, &options, &|d, t, s| bar.update(d, t, s))?;
    let run_s = start.elapsed().as_secs_f64();

    let mut out = String::new();
    for r in &reports {
        if assumptions_only {
            writeln!(out, "{}", report::assumptions_terminal(r))?;
        } else {
            writeln!(out, "{}", report::terminal(r))?;
        }
    }
    if !assumptions_only {
        writeln!(
            out,
            "== paper: printed eq. (7) and eq. (6) against the derivation (findings, not failures)"
        )?;
        for l in report::paper_markdown(&machine).lines() {
            writeln!(out, "   {l}")?;
        }
    }
    let machine_assumptions = thresholds
        .as_ref()
        .map(|th| check_machine("machine", &machine, th))
        .unwrap_or_default();
    if !machine_assumptions.is_empty() {
        writeln!(out, "== assumptions of the machine (findings, not failures)")?;
        for a in &machine_assumptions {
            writeln!(out, "{}", report::assumption_line(a))?;
        }
    }
    let all_assumptions: Vec<&Assumption> = reports
        .iter()
        .flat_map(|r| r.results.iter().flat_map(|c| &c.assumptions))
        .chain(&machine_assumptions)
        .collect();
    let violated: Vec<&&Assumption> = all_assumptions.iter().filter(|a| !a.holds).collect();
    let total: usize = reports.iter().map(ScenarioReport::check_count).sum();
    let failed: usize = reports.iter().map(ScenarioReport::failed_count).sum();
    let failed_run = failed > 0 || (args.strict_assumptions && !violated.is_empty());

    let header = format!(
        "Scenarios from {}; twin {}; {} workers.",
        args.scenarios_dir.display(),
        if args.uncompensated {
            "joints UNCOMPENSATED"
        } else {
            "joints compensated"
        },
        options.workers
    );
    let mut md = report::markdown(&reports, &machine, &header);
    if !machine_assumptions.is_empty() {
        md.push_str("\n## Assumptions of the machine (findings, not failures)\n\n");
        md.push_str(&report::assumptions_table(
            &machine_assumptions.iter().collect::<Vec<_>>(),
        ));
    }
    let report_path = args.out.join("report.md");
    write_atomic(&report_path, &md)?;
    if let Some(json_path) = &args.json {
        let doc = report::json(
            &reports,
            &machine,
            all_assumptions.iter().map(|a| report::assumption_json(a)).collect(),
        );
        write_atomic(json_path, &serde_json::to_string_pretty(&doc)?)?;
    }
    let mut recorded = String::new();
    if record {
        for r in &reports {
            let content = recording::content(r);
            let path = args.out.join(format!("{}.rrd", r.scenario.name));
            let stats = write_recording(&path, &content, &RecordOptions::default())
                .map_err(|e| anyhow!("recording {}: {e}", path.display()))?;
            writeln!(
                recorded,
                "   {}: {:.2} MB written in {:.3} s (its runs took {:.3} s)",
                path.display(),
                stats.bytes as f64 / 1e6,
                stats.write_s,
                r.wall_s()
            )?;
        }
    }

    if !recorded.is_empty() {
        writeln!(out, "== recordings (Rerun .rrd)\n{}", recorded.trim_end())?;
    }
    writeln!(
        out,
        "\n{}: {total} checks, {failed} failed, {} scenarios; assumptions {} checked, {} violated{}; report {}; wall time {:.1} s (runs {:.1} s)",
        if failed_run { "FAIL" } else { "PASS" },
        reports.len(),
        all_assumptions.len(),
        violated.len(),
        if args.strict_assumptions {
            " (strict)"
        } else {
            " (findings)"
        },
        report_path.display(),
        start.elapsed().as_secs_f64(),
        run_s
    )?;
    if failed > 0 {
        writeln!(out, "failed checks:")?;
        for r in &reports {
            for row in r.rows.iter().filter(|row| row.failed()) {
                let v = row.verdict.as_ref().expect("failed rows have a verdict");
                writeln!(
                    out,
                    "  {} {}: error {} > tolerance {:e}",
                    r.scenario.name,
                    row.label(),
                    report::num(v.error),
                    v.tolerance
                )?;
            }
        }
    }
    if args.strict_assumptions && !violated.is_empty() {
        writeln!(out, "violated assumptions (--strict-assumptions):")?;
        for a in &violated {
            writeln!(out, "  {} {}: {}", a.scenario, a.assumption, a.detail)?;
        }
    }
    print_stdout(&out)?;
    Ok(if failed_run { 1 } else { 0 })
}

/// Prints the text; a closed stdout (`validate --all | head`) is not an error of the run, so the
/// exit code still tells whether the checks passed.
fn print_stdout(text: &str) -> anyhow::Result<()> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}
