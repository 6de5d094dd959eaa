//! What a scenario reports: `outputs` (the quantities), `focus` (the recording's quantity of
//! interest) and `[reference]` (the paper's printed values), read into [`Quantity`] and [`Focus`];
//! and whether the runs can produce the outputs (modes need a free response, sensitivities a
//! stiffness sweep).

use ridecheck_machine::toml_table::{self, TomlTable};
use ridecheck_machine::{LoadError, Terrain};
use ridecheck_record::{Focus, Quantity, QuantityGroup, SweepParameter};

use super::{Case, Sweep, wants_group};

/// A quantity name of the file, or an error on `key` listing the known names.
pub(super) fn quantity(t: &TomlTable, key: &str, name: &str) -> Result<Quantity, LoadError> {
    Quantity::from_name(name).ok_or_else(|| {
        t.error(
            key,
            format!(
                "unknown quantity `{name}`{} (known: {})",
                toml_table::suggestion(toml_table::did_you_mean(name, Quantity::ALL.iter().map(|q| q.name()))),
                Quantity::known_names()
            ),
        )
    })
}

/// The names of `outputs`, comma-separated (for error messages).
pub(super) fn names(outputs: &[Quantity]) -> String {
    outputs.iter().map(|q| q.name()).collect::<Vec<_>>().join(", ")
}

/// `outputs`: at least one known quantity.
pub(super) fn read_outputs(t: &mut TomlTable) -> Result<Vec<Quantity>, LoadError> {
    let names = t
        .opt_string_list("outputs")?
        .ok_or_else(|| t.error("outputs", "missing (a list of quantity names is required)"))?;
    let outputs = names
        .iter()
        .map(|n| quantity(t, "outputs", n))
        .collect::<Result<Vec<_>, _>>()?;
    if outputs.is_empty() {
        return Err(t.error("outputs", "must name at least one quantity"));
    }
    Ok(outputs)
}

/// `focus` (default heave): one of [`Focus::ALL`] by name, no aliases.
pub(super) fn read_focus(t: &mut TomlTable) -> Result<Focus, LoadError> {
    match t.opt_string("focus")? {
        None => Ok(Focus::default()),
        Some(f) => Focus::from_name(&f).ok_or_else(|| {
            let known: Vec<&str> = Focus::ALL.iter().map(|f| f.name()).collect();
            t.error("focus", format!("`{f}` is not one of {}", known.join(", ")))
        }),
    }
}

/// `[reference]`: quantity = the paper's printed value, for quantities of `outputs`.
pub(super) fn read_reference(t: &mut TomlTable, outputs: &[Quantity]) -> Result<Vec<(Quantity, f64)>, LoadError> {
    let mut reference = Vec::new();
    if let Some(mut r) = t.opt_table("reference")? {
        for key in r.keys() {
            let q = quantity(&r, &key, &key)?;
            if !outputs.contains(&q) {
                return Err(r.error(&key, "a reference value must be for one of `outputs`"));
            }
            let v = r.f64(&key)?;
            reference.push((q, v));
        }
        r.finish()?;
    }
    Ok(reference)
}

/// Whether the runs can produce the outputs: mode quantities need a free response with every
/// coordinate excited (eq. 7-8 are identified from it), sensitivities a sweep of the tire stiffness
/// over at least two values (Fig. 3) and the pulsations they derive from.
pub(super) fn check_runs_give_outputs(
    t: &TomlTable,
    outputs: &[Quantity],
    sweep: Option<&Sweep>,
    cases: &[Case],
) -> Result<(), LoadError> {
    if let Some(q) = outputs.iter().find(|q| q.needs_wheels()) {
        for c in cases {
            if c.machine.suspension.is_none() {
                return Err(t.error(
                    "outputs",
                    format!(
                        "{q} needs the wheels of an axle suspension; the machine has no [suspension] (its tires sit at the body's corners)"
                    ),
                ));
            }
        }
    }
    let wants_modes = wants_group(outputs, QuantityGroup::Mode);
    if wants_modes {
        for c in cases {
            if !matches!(c.terrain, Terrain::Flat) {
                return Err(t.error(
                    "outputs",
                    "mode quantities need a free response: [terrain] kind = \"flat\"",
                ));
            }
            if (0..3).any(|i| c.initial.q[i] == 0.0 && c.initial.qd[i] == 0.0) {
                return Err(t.error(
                    "initial",
                    "mode quantities need every coordinate excited (a nonzero q or qd for each)",
                ));
            }
            // The twin's modes of a machine with an axle suspension are identified from all seven
            // coordinates, and the body's motion never reaches the wheels' warp
            // (docs/seven-dof.md): a free response that shows every mode starts the wheels too.
            if c.machine.suspension.is_some() && !c.initial.moves_wheels() {
                return Err(t.error(
                    "initial",
                    "mode quantities of a machine with an axle suspension need the wheels excited (wheel_q_m or wheel_qd_m_s): the body's motion alone never excites the warp hop",
                ));
            }
        }
    }
    let road_groups = [QuantityGroup::Road, QuantityGroup::Spectral];
    if road_groups.iter().any(|&g| wants_group(outputs, g)) {
        for c in cases {
            if !matches!(c.terrain_spec, ridecheck_machine::TerrainSpec::Random(_)) {
                return Err(t.error(
                    "outputs",
                    "road_*, psd_rms_*, resonance_*, peak_gain_*, notch_* and coherence_* need an ISO 8608 road: [terrain] kind = \"iso8608\"",
                ));
            }
        }
    }
    if wants_group(outputs, QuantityGroup::Comfort) {
        for c in cases {
            if matches!(c.terrain, Terrain::Flat) {
                return Err(t.error(
                    "outputs",
                    "seat_* (ISO 2631-1 comfort at the seat) need a road: a [terrain] other than kind = \"flat\"",
                ));
            }
        }
    }
    if wants_group(outputs, QuantityGroup::Sensitivity) {
        match sweep {
            Some(s) if s.parameter == SweepParameter::TireStiffness && s.values.len() >= 2 => {}
            _ => {
                return Err(t.error(
                    "outputs",
                    "dlnp_dlnk_* need a [sweep] over k_n_m with at least 2 values",
                ));
            }
        }
        if !wants_modes {
            return Err(t.error("outputs", "dlnp_dlnk_* need the pulsations p_*_rad_s among the outputs"));
        }
    }
    Ok(())
}

/// The closed-loop quantities need a `[controller]`, and a `[controller]` does not combine with a
/// `[sweep]` of the machine (the comparison is of laws; a `[road_sweep]` repeats it on every road).
pub(super) fn check_control_outputs(
    t: &TomlTable,
    outputs: &[Quantity],
    control: Option<&crate::scenario::controller::ControlSpec>,
    swept: bool,
) -> Result<(), LoadError> {
    let wants = wants_group(outputs, QuantityGroup::Control);
    match control {
        None if wants => Err(t.error(
            "outputs",
            "closed_loop_* quantities compare controllers: they need a [controller] table",
        )),
        Some(_) if swept => Err(t.error("controller", "cannot be combined with [sweep]")),
        _ => Ok(()),
    }
}
