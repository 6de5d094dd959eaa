//! The pieces the terminal and markdown reports share: the setup line of a scenario, the cells of a
//! row, the modes table.

use std::fmt::Write as _;

use ridecheck_machine::Coord;

use crate::ScenarioReport;
use crate::evaluate::Row;
use crate::format::{num, opt};
use crate::scenario::{ErrorKind, Scenario};

/// Columns of the tables; `at (s)` is the time of the peaks (analytic / twin) or of the largest error.
pub(super) const HEADERS: [&str; 10] = [
    "quantity",
    "of",
    "unit",
    "analytic",
    "twin",
    "error",
    "tolerance",
    "result",
    "paper",
    "at (s)",
];

/// Whether the scenario runs the cases of sibling scenarios (`over`), each with its own road and
/// duration.
pub(super) fn is_multi_case(s: &Scenario) -> bool {
    s.cases.len() > 1 && s.cases[0].case.is_some()
}

/// The setup line of a scenario: machine, overrides, road, duration, twin settings, output step.
pub(super) fn setup(r: &ScenarioReport) -> String {
    let s = &r.scenario;
    let c = &r.results[0];
    let m = &c.case.machine;
    let overrides: Vec<String> = s.machine_overrides.iter().map(|(k, v)| format!("{k} = {v}")).collect();
    let cfg = &c.twin_config;
    let multi = is_multi_case(s);
    format!(
        "machine {} ({}){}; road: {}; {}; twin dt {} s x {} substeps, {}; output every {} s",
        m.name,
        s.machine_file.display(),
        if overrides.is_empty() {
            String::new()
        } else {
            format!(", overrides {}", overrides.join(", "))
        },
        if multi {
            "per case (below)".to_string()
        } else {
            road_text(&c.case)
        },
        if multi {
            "durations per case".to_string()
        } else {
            format!("{} s", c.case.duration_s)
        },
        cfg.dt_s,
        cfg.substeps,
        if cfg.compensate_damping {
            "damping compensated"
        } else {
            "UNCOMPENSATED joints"
        },
        c.output_dt_s
    )
}

/// The road of a case as placed, and for an ISO 8608 road beyond the standard's band the note that
/// its Gd is extrapolated there ([`ridecheck_machine::RandomRoad::extrapolation_note`]).
pub(super) fn road_text(case: &crate::scenario::Case) -> String {
    let placed = case.terrain.describe();
    match &case.terrain_spec {
        ridecheck_machine::TerrainSpec::Random(road) => match road.extrapolation_note() {
            Some(note) => format!("{placed}, {note}"),
            None => placed,
        },
        _ => placed,
    }
}

/// `case <name>: <road>, <duration> s` for each case of a multi-case scenario (none otherwise).
pub(super) fn case_lines(s: &Scenario) -> Vec<String> {
    if !is_multi_case(s) {
        return Vec::new();
    }
    s.cases
        .iter()
        .map(|c| {
            format!(
                "case {}: {}, {} s",
                c.case.as_deref().unwrap_or(""),
                road_text(c),
                c.duration_s
            )
        })
        .collect()
}

/// The cells of a row under [`HEADERS`].
pub(super) fn row_cells(row: &Row) -> [String; 10] {
    let (err, tol, result) = match &row.verdict {
        Some(v) => (
            num(v.error),
            match (v.error_kind, &v.spread) {
                // A z-score: the limit, and the record's expected spread it is counted in.
                (ErrorKind::Statistical, Some(s)) => format!("z<={} (sd {})", num(v.tolerance), num(s.sigma)),
                (ErrorKind::Statistical, None) => format!("z<={} (sd unknown)", num(v.tolerance)),
                (kind, _) => format!(
                    "{:e} {}",
                    v.tolerance,
                    match kind {
                        ErrorKind::Absolute => "abs",
                        _ => "rel",
                    }
                ),
            },
            if v.pass { "pass".to_string() } else { "FAIL".to_string() },
        ),
        None => (opt(row.default_error()), "-".to_string(), "info".to_string()),
    };
    let at = match row.at_s {
        Some((a, Some(b))) if a != b => format!("{} / {}", num(a), num(b)),
        Some((a, _)) => num(a),
        None => String::new(),
    };
    [
        row.quantity.name().to_string(),
        row.qualifier(),
        row.unit.to_string(),
        num(row.analytic),
        opt(row.twin),
        err,
        tol,
        result,
        row.paper.map(num).unwrap_or_default(),
        at,
    ]
}

/// The modes table of a scenario that identifies modes on a single run: undamped p (eq. 8) and
/// damped pulsations in rad/s and Hz, damping ratios, the printed eq. (7) beside them, and the
/// twin's identified modes.
pub(super) fn modes_table(r: &ScenarioReport) -> Option<String> {
    if !r.scenario.wants_modes() || r.results.len() != 1 {
        return None;
    }
    let c = &r.results[0];
    let tau = std::f64::consts::TAU;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| mode | p (rad/s) | p (Hz) | printed eq. 7 p (rad/s) | printed (Hz) | damped w_d (rad/s) | w_d (Hz) | zeta | twin omega_n = abs(lambda) (rad/s) | twin w_d (rad/s) | twin zeta |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|");
    let ident = c.identified.as_ref().and_then(|i| i.as_ref().ok());
    // The printed eq. (7) is the paper's 3-DOF machine: no column for one with a suspension.
    let printed = |p: f64| {
        if c.wheel_modes.is_none() {
            num(p)
        } else {
            "–".to_string()
        }
    };
    for coord in Coord::ALL {
        let i = coord.index();
        let u = c.modes.undamped[i];
        let d = c.modes.damped[i];
        let p = c.printed_modes.undamped[i];
        let t = ident.map(|m| m[i]);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            coord.name(),
            num(u.p_rad_s),
            num(u.p_rad_s / tau),
            printed(p.p_rad_s),
            printed(p.p_rad_s / tau),
            num(d.omega_d_rad_s),
            num(d.omega_d_rad_s / tau),
            num(d.zeta),
            opt(t.map(|m| m.omega_n_rad_s)),
            opt(t.map(|m| m.omega_d_rad_s)),
            opt(t.map(|m| m.zeta)),
        );
    }
    // The wheel-hop modes of a machine with an axle suspension (docs/seven-dof.md).
    if let Some(seven) = &c.wheel_modes {
        for (k, pattern) in ridecheck_machine::HopPattern::ALL.into_iter().enumerate() {
            let u = seven.hop[k];
            let d = seven.damped_hop[k];
            let t = c.identified_hop.map(|m| m[k]);
            let _ = writeln!(
                s,
                "| wheel hop ({}) | {} | {} | – | – | {} | {} | {} | {} | {} | {} |",
                pattern.name(),
                num(u.p_rad_s),
                num(u.p_rad_s / tau),
                num(d.omega_d_rad_s),
                num(d.omega_d_rad_s / tau),
                num(d.zeta),
                opt(t.map(|m| m.omega_n_rad_s)),
                opt(t.map(|m| m.omega_d_rad_s)),
                opt(t.map(|m| m.zeta)),
            );
        }
    }
    if let Some(Err(e)) = &c.identified {
        let _ = writeln!(s, "\nidentification of the twin's modes failed: {e}");
    }
    Some(s)
}
