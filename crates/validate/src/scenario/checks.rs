//! `[[check]]`: a tolerance on one quantity of `outputs`, with its reason.

use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{Coord, LoadError};
use ridecheck_record::Quantity;

use super::outputs::{names, quantity};
use super::{CheckSpec, ErrorKind, STATISTICAL_Z_LIMIT, is_statistical};

/// A relative tolerance (and any tolerance of a quantity that is an error already) must lie below
/// this: a relative error of 1 is that of a value of 0 against any reference, so at 1 or more a
/// check passes a twin that measured nothing (for a quantity bounded by the reference, such as a
/// coherence against the linear model's 1, it cannot fail at all).
pub const MAX_RELATIVE_TOLERANCE: f64 = 1.0;

/// Whether `q` is an error already (the check uses its value as the error, whatever `error`
/// says): each is a relative measure, 1 for a twin or an estimate of nothing.
pub(super) fn is_error_metric(q: Quantity) -> bool {
    matches!(
        q,
        Quantity::MaxErrorOverPeak
            | Quantity::NrmsError
            | Quantity::WheelErrorOverPeak
            | Quantity::ClosedLoopErrorOverPeak
            | Quantity::LqrPoleError
            | Quantity::RoadPsdError
            | Quantity::RoadVarianceError
    )
}

/// Every `[[check]]` table, in file order.
/// Two tables that judge the same row are refused: a row takes the first that matches, so the
/// second would never judge anything.
pub(super) fn read_checks(t: &mut TomlTable, outputs: &[Quantity]) -> Result<Vec<CheckSpec>, LoadError> {
    let checks = t
        .opt_table_list("check")?
        .into_iter()
        .map(|c| read_check(c, outputs))
        .collect::<Result<Vec<_>, _>>()?;
    let overlap = |a: &CheckSpec, b: &CheckSpec| {
        a.quantity == b.quantity
            && (a.coordinates.is_empty()
                || b.coordinates.is_empty()
                || a.coordinates.iter().any(|c| b.coordinates.contains(c)))
    };
    for (i, c) in checks.iter().enumerate() {
        if let Some(j) = checks[..i].iter().position(|d| overlap(d, c)) {
            return Err(t.error(
                &format!("check[{i}]"),
                format!(
                    "this [[check]] and check[{j}] both judge `{}`{}: a row takes the first, so this one would judge nothing",
                    c.quantity,
                    if c.coordinates.is_empty() { "" } else { " (the same coordinates)" }
                ),
            ));
        }
    }
    Ok(checks)
}

fn read_check(mut c: TomlTable, outputs: &[Quantity]) -> Result<CheckSpec, LoadError> {
    c.declare(&["quantity", "coordinates", "error", "tolerance", "why"]);
    let name = c.string("quantity")?;
    let quantity = quantity(&c, "quantity", &name)?;
    if !outputs.contains(&quantity) {
        return Err(c.error(
            "quantity",
            format!("`{name}` is not one of `outputs` ({})", names(outputs)),
        ));
    }
    let coordinates = match c.opt_string_list("coordinates")? {
        None => Vec::new(),
        Some(names) => names
            .iter()
            .map(|n| {
                Coord::ALL
                    .into_iter()
                    .find(|co| co.name() == n)
                    .ok_or_else(|| c.error("coordinates", format!("`{n}` is not heave, pitch or roll")))
            })
            .collect::<Result<Vec<_>, _>>()?,
    };
    let statistical = is_statistical(quantity);
    let error = match (c.opt_string("error")?.as_deref(), statistical) {
        (None | Some("statistical"), true) => ErrorKind::Statistical,
        (Some(other), true) => {
            return Err(c.error(
                "error",
                format!("`{name}` compares one random record with its expectation: its error is `statistical` (a z-score), not `{other}`"),
            ));
        }
        (None | Some("relative"), false) => ErrorKind::Relative,
        (Some("absolute"), false) => ErrorKind::Absolute,
        (Some("statistical"), false) => {
            return Err(c.error(
                "error",
                format!("`{name}` is not a statistic of one random record: its error is relative or absolute"),
            ));
        }
        (Some(other), false) => return Err(c.error("error", format!("`{other}` is not relative or absolute"))),
    };
    let tolerance = if statistical {
        if c.has("tolerance") {
            return Err(c.error(
                "tolerance",
                format!(
                    "`{name}` compares one random record with its expectation: its tolerance is computed from the record (z <= {STATISTICAL_Z_LIMIT} standard deviations of its expected spread); remove `tolerance`"
                ),
            ));
        }
        STATISTICAL_Z_LIMIT
    } else {
        c.positive("tolerance")?
    };
    if !statistical
        && (error == ErrorKind::Relative || is_error_metric(quantity))
        && tolerance >= MAX_RELATIVE_TOLERANCE
    {
        return Err(c.error(
            "tolerance",
            format!(
                "a tolerance of {} cannot fail a twin that measured nothing: a relative error of \
                 {MAX_RELATIVE_TOLERANCE} is that of a twin (or an estimate) of 0 against any reference \
                 (|0 - a| / |a| = 1; a history at rest has max_error_over_peak = 1), so {MAX_RELATIVE_TOLERANCE} or more \
                 passes it: give a tolerance below {MAX_RELATIVE_TOLERANCE}",
                crate::format::num(tolerance)
            ),
        ));
    }
    let why = c.string("why")?;
    if why.trim().is_empty() {
        return Err(c.error("why", "must give the reason for the tolerance"));
    }
    c.finish()?;
    Ok(CheckSpec {
        quantity,
        coordinates,
        error,
        tolerance,
        why,
    })
}
