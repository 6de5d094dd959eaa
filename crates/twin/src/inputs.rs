//! Refuses a run before any world is built: impossible machine values, settings, initial state or
//! terrain ([`TwinError::InvalidConfig`], naming the key), a stiffness about rest beyond what the
//! eigen solver can take ([`MAX_STIFFNESS_RATE`]), a step too large for the stiffest mode
//! ([`TwinError::StepTooLarge`], see [`MAX_P_H`](crate::numerics::MAX_P_H); for a machine with an axle
//! suspension the wheel hop's) and a heightfield beyond its limit; cheap checks
//! only, in that order, so that none of them hangs or panics on any finite input ([`check_run`]).

use ridecheck_machine::{InitialState, Machine, Terrain};

use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::field::field_samples;
use crate::stability::{check_step, stiffness_matrix};

/// Largest magnitude of an entry of M^-1/2 K M^-1/2 (s^-2) that [`p_max_rad_s`] gives to the
/// symmetric eigen solver: its sums of squares stay below 1e201, far from f64::MAX = 1.8e308. The
/// paper's machine has 4e4 s^-2; any machine near the bound is refused by the step limit anyway,
/// but the eigen solve comes first and must not see an overflow.
pub const MAX_STIFFNESS_RATE: f64 = 1e100;

/// Checks every input of a run: `Ok` when a world can be built and stepped stably. The checks of
/// [`simulate`](crate::simulate) before it builds anything, for a caller that plans runs.
pub fn check_run(
    machine: &Machine,
    terrain: &Terrain,
    initial: &InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<(), TwinError> {
    if let Err(ridecheck_machine::KeyError { key, reason }) = machine.check() {
        return Err(invalid(key, reason));
    }
    let positive = |key: &'static str, x: f64| {
        if !x.is_finite() || x <= 0.0 {
            Err(invalid(
                key,
                format!("must be a finite number > 0, found {}", ridecheck_machine::show(x)),
            ))
        } else {
            Ok(())
        }
    };
    positive("dt_s", config.dt_s)?;
    positive("duration_s", duration_s)?;
    positive("heightfield_cell_m", config.heightfield_cell_m)?;
    if config.substeps == 0 {
        return Err(invalid("substeps", "must be >= 1, found 0"));
    }
    if config.sample_every == 0 {
        return Err(invalid("sample_every", "must be >= 1, found 0"));
    }
    if !config.roll_seed_rad.is_finite() || config.roll_seed_rad.abs() >= std::f64::consts::FRAC_PI_2 {
        return Err(invalid(
            "roll_seed_rad",
            format!(
                "must be finite and below pi/2 in magnitude, found {}",
                config.roll_seed_rad
            ),
        ));
    }
    let state = [&initial.q[..], &initial.qd, &initial.wheel_q_m, &initial.wheel_qd_m_s];
    if state.iter().flat_map(|x| x.iter()).any(|x| !x.is_finite()) {
        return Err(invalid(
            "initial",
            format!("q and q' must be finite, found {initial:?}"),
        ));
    }
    let terrain_ok = match *terrain {
        Terrain::Flat => true,
        Terrain::Sinusoid {
            amplitude_m,
            wavelength_m,
            start_x_m,
            crest_angle_rad,
        } => {
            [amplitude_m, start_x_m, crest_angle_rad].iter().all(|x| x.is_finite())
                && wavelength_m.is_finite()
                && wavelength_m > 0.0
                && crest_angle_rad.abs() < std::f64::consts::FRAC_PI_2
        }
        Terrain::Bump {
            height_m,
            length_m,
            start_x_m,
            ..
        } => height_m.is_finite() && start_x_m.is_finite() && length_m.is_finite() && length_m > 0.0,
        // `RoadProfile::new` already refused non-finite heights and spacings.
        Terrain::Profile(ref p) => p.x0_m.is_finite(),
    };
    if !terrain_ok {
        return Err(invalid(
            "terrain",
            format!("values must be finite and lengths > 0, found {terrain:?}"),
        ));
    }
    let md = [machine.mass_kg, machine.j1_pitch_kg_m2, machine.j2_roll_kg_m2];
    let k = stiffness_matrix(machine);
    let largest = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| k[(i, j)] / (md[i].sqrt() * md[j].sqrt()))
        .fold(
            0.0f64,
            |a, x| if x.is_finite() { a.max(x.abs()) } else { f64::INFINITY },
        );
    if largest > MAX_STIFFNESS_RATE {
        return Err(invalid(
            "machine",
            format!(
                "the twin's stiffness about rest overflows: M^-1/2 K M^-1/2 has an entry {largest:e} s^-2, beyond {MAX_STIFFNESS_RATE:e}"
            ),
        ));
    }
    check_step(machine, config)?;
    let samples = field_samples(machine, terrain, duration_s, config.heightfield_cell_m);
    if samples > config.max_field_samples {
        return Err(invalid(
            "heightfield_cell_m",
            format!(
                "the heightfield would need {samples} samples, more than {} (a longer road than the limit allows: shorten duration_s or lower the speed)",
                config.max_field_samples
            ),
        ));
    }
    Ok(())
}
