//! `[[check]]`: a tolerance on one quantity of `outputs`, with its reason.

use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{Coord, LoadError, Quantity};

use super::outputs::{names, quantity};
use super::{CheckSpec, ErrorKind};

/// Every `[[check]]` table, in file order.
pub(super) fn read_checks(t: &mut TomlTable, outputs: &[Quantity]) -> Result<Vec<CheckSpec>, LoadError> {
    t.opt_table_list("check")?
        .into_iter()
        .map(|c| read_check(c, outputs))
        .collect()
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
    let error = match c.opt_string("error")?.as_deref() {
        None | Some("relative") => ErrorKind::Relative,
        Some("absolute") => ErrorKind::Absolute,
        Some(other) => return Err(c.error("error", format!("`{other}` is not relative or absolute"))),
    };
    let tolerance = c.positive("tolerance")?;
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
