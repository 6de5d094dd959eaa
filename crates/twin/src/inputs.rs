//! Refuses a run before any world is built: impossible machine values, settings, initial state or
//! terrain ([`TwinError::InvalidConfig`], naming the key), and a step too large for the stiffest
//! mode ([`TwinError::StepTooLarge`], see [`MAX_P_H`]).

use ridecheck_machine::{InitialState, Machine, Terrain};

use crate::config::TwinConfig;
use crate::error::{TwinError, invalid};
use crate::stability::{MAX_P_H, p_max_rad_s};

/// Checks every input of a run: `Ok` when a world can be built and stepped stably.
pub(crate) fn check_inputs(
    machine: &Machine,
    terrain: &Terrain,
    initial: &InitialState,
    duration_s: f64,
    config: &TwinConfig,
) -> Result<(), TwinError> {
    if let Err((key, reason)) = machine.check() {
        return Err(invalid(key, reason));
    }
    let positive = |key: &'static str, x: f64| {
        if !x.is_finite() || x <= 0.0 {
            Err(invalid(key, format!("must be a finite number > 0, found {x}")))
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
    if initial.q.iter().chain(initial.qd.iter()).any(|x| !x.is_finite()) {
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
    };
    if !terrain_ok {
        return Err(invalid(
            "terrain",
            format!("values must be finite and lengths > 0, found {terrain:?}"),
        ));
    }
    let p_max = p_max_rad_s(machine);
    let p_h = p_max * config.substep_s();
    if p_h > MAX_P_H {
        return Err(TwinError::StepTooLarge {
            dt_s: config.dt_s,
            substeps: config.substeps,
            p_max_rad_s: p_max,
            p_h,
            limit: MAX_P_H,
        });
    }
    Ok(())
}
