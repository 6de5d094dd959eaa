//! A scenario's `[controller]` table read and checked: the laws compared with passive, the actuator
//! channel's settings and each law's gains; the closed loops themselves run in `crate::control`.
//!
//! # Format
//! ```toml
//! [controller]
//! compare = ["skyhook", "groundhook", "lqr"]  # the laws compared with passive (which always runs)
//! control_dt_s = 1e-3                         # optional: control period (default 1e-3 s, 1 kHz)
//! force_limit_n = 2e4                         # optional: actuator force limit (default none)
//! lag_s = 0.0                                 # optional: actuator first-order lag (default none)
//! [controller.skyhook]
//! c_sky_n_s_m = 2e4                           # sky damper per corner (>= 0)
//! [controller.groundhook]
//! c_ground_n_s_m = 5e3                        # ground damper per wheel (>= 0; needs [suspension])
//! [controller.lqr]                            # sizes of the cost's terms (Bryson's rule)
//! seat_accel_m_s2 = 0.5
//! travel_m = 0.05
//! tire_deflection_m = 0.01
//! force_n = 5e3
//! road_cutoff_cycles_m = 0.011                # optional: the road model's cut-off n0
//! ```
//! A law named in `compare` needs its table (passive needs none); a table of a law not compared is
//! refused, as is an unknown name, a negative gain, a size <= 0, a force limit <= 0, a control
//! period shorter than the twin's step (or not a whole number of steps), and an LQR whose Riccati
//! equation has no stabilising solution (the design runs when the file loads): each names the key.
//!
//! On the paper's machine (no `[suspension]`) the actuator acts in parallel with each tire, between
//! the body corner and the road: the limit of a massless wheel (`docs/control.md`).

use ridecheck_control::{ActuatorSettings, Controller, Groundhook, Passive, Skyhook};
use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{KeyError, LoadError, Machine};
use ridecheck_model::control::{DEFAULT_ROAD_CUTOFF_CYCLES_M, LqrWeights, design_lqr};

/// Default control period, s: 1 kHz, a rate industrial suspension controllers run at and ten
/// samples per period of the wheel hop (about 16 Hz on the axle-suspension machine) and more.
pub const DEFAULT_CONTROL_DT_S: f64 = 1e-3;

/// Fewest control periods a run must hold: a law acts once a period, so over fewer than ten the
/// run shows when the command was sampled, not what the law does (the rule of
/// [`crate::scenario::MIN_SAMPLES_PER_RUN`] for the traces). A period as long as the run compares
/// laws that never acted: every one 0 N, 0 W, +0.0 %.
pub const MIN_CONTROL_PERIODS_PER_RUN: f64 = 10.0;

/// Fewest actuator time constants (`lag_s`) a run must hold: after three a first-order actuator
/// has delivered 1 - e^-3 = 95 % of a step command; a lag longer than a third of the run compares
/// commands the actuator never delivered (a lag of 1e9 s delivers none).
pub const MIN_LAG_TIME_CONSTANTS_PER_RUN: f64 = 3.0;

/// The laws a `[controller]` may compare, by name.
pub const LAW_NAMES: [&str; 4] = ["passive", "skyhook", "groundhook", "lqr"];

/// One law and its parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum LawSpec {
    /// u = 0.
    Passive,
    /// Skyhook at the corners, N s/m.
    Skyhook(f64),
    /// Groundhook at the wheels, N s/m.
    Groundhook(f64),
    /// LQR with these sizes of its cost.
    Lqr(LqrWeights),
}

impl LawSpec {
    /// Its name in files and reports.
    pub fn name(&self) -> &'static str {
        match self {
            LawSpec::Passive => "passive",
            LawSpec::Skyhook(_) => "skyhook",
            LawSpec::Groundhook(_) => "groundhook",
            LawSpec::Lqr(_) => "lqr",
        }
    }

    /// The law for `machine` (the LQR designed on it), or the design's refusal.
    pub fn build(&self, machine: &Machine) -> Result<Box<dyn Controller + Send>, ridecheck_model::control::LqrError> {
        Ok(match self {
            LawSpec::Passive => Box::new(Passive),
            LawSpec::Skyhook(c) => Box::new(Skyhook { c_sky_n_s_m: [*c; 4] }),
            LawSpec::Groundhook(c) => Box::new(Groundhook {
                c_ground_n_s_m: [*c; 4],
            }),
            LawSpec::Lqr(w) => Box::new(design_lqr(machine, w)?.controller()),
        })
    }

    /// The gains and closed-loop modes of an LQR's design (empty for the other laws).
    pub fn design_lines(&self, machine: &Machine) -> Vec<String> {
        match self {
            LawSpec::Lqr(w) => design_lqr(machine, w).map(|d| d.describe()).unwrap_or_default(),
            _ => Vec::new(),
        }
    }
}

/// A scenario's `[controller]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlSpec {
    /// Passive first, then the laws of `compare` in their order.
    pub laws: Vec<LawSpec>,
    /// The actuator's force limit (infinite: none), lag and control period, checked when read.
    pub actuator: ActuatorSettings,
}

/// Reads `[controller]` (module docs); `dt_s` is the twin's step the scenario runs at.
pub(crate) fn read_control(t: &mut TomlTable, machine: &Machine, dt_s: f64) -> Result<Option<ControlSpec>, LoadError> {
    let Some(mut c) = t.opt_table("controller")? else {
        return Ok(None);
    };
    c.declare(&[
        "compare",
        "control_dt_s",
        "force_limit_n",
        "lag_s",
        "skyhook",
        "groundhook",
        "lqr",
    ]);
    let names = c
        .opt_string_list("compare")?
        .ok_or_else(|| c.error("compare", "missing (a list of controllers is required)"))?;
    let control_dt_s = c.opt_f64("control_dt_s")?.unwrap_or(DEFAULT_CONTROL_DT_S);
    ridecheck_control::control_every(control_dt_s, dt_s)
        .map_err(|reason| c.error("control_dt_s", format!("{reason} (the twin's step here)")))?;
    let force_limit_n = c.opt_f64("force_limit_n")?.unwrap_or(f64::INFINITY);
    let lag_s = c.opt_f64("lag_s")?.unwrap_or(0.0);
    let actuator = ActuatorSettings::new(force_limit_n, lag_s, control_dt_s)
        .map_err(|KeyError { key, reason }| c.error(key, reason))?;
    let mut laws = vec![LawSpec::Passive];
    for name in &names {
        let law = match name.as_str() {
            "passive" => continue,
            "skyhook" => {
                let mut s = c.table("skyhook")?;
                let v = s.non_negative("c_sky_n_s_m")?;
                s.finish()?;
                LawSpec::Skyhook(v)
            }
            "groundhook" => {
                if machine.suspension.is_none() {
                    return Err(c.error(
                        "compare",
                        "groundhook damps the wheels, and the machine has no [suspension]: its actuator acts \
                         between the body and the road, whose \"wheel\" moves with the road",
                    ));
                }
                let mut s = c.table("groundhook")?;
                let v = s.non_negative("c_ground_n_s_m")?;
                s.finish()?;
                LawSpec::Groundhook(v)
            }
            "lqr" => {
                let mut s = c.table("lqr")?;
                let w = LqrWeights {
                    seat_accel_m_s2: s.f64("seat_accel_m_s2")?,
                    travel_m: s.f64("travel_m")?,
                    tire_deflection_m: s.f64("tire_deflection_m")?,
                    force_n: s.f64("force_n")?,
                    road_cutoff_cycles_m: s
                        .opt_f64("road_cutoff_cycles_m")?
                        .unwrap_or(DEFAULT_ROAD_CUTOFF_CYCLES_M),
                };
                design_lqr(machine, &w).map_err(|e| match &e {
                    ridecheck_model::control::LqrError::Weight { key, reason } => s.error(key, reason.clone()),
                    // No weight explains it (design_lqr names the one that does): the design as a whole.
                    ridecheck_model::control::LqrError::Riccati(r) => c.error(
                        "lqr",
                        format!(
                            "the LQR design on machine {} has no stabilising solution of its Riccati equation, \
                             and no single weight is out of range: {r}",
                            machine.name
                        ),
                    ),
                })?;
                s.finish()?;
                LawSpec::Lqr(w)
            }
            other => {
                let hint = ridecheck_machine::toml_table::suggestion(ridecheck_machine::toml_table::did_you_mean(
                    other, LAW_NAMES,
                ));
                return Err(c.error(
                    "compare",
                    format!("unknown controller `{other}`{hint}; known: {}", LAW_NAMES.join(", ")),
                ));
            }
        };
        if laws.iter().any(|l| l.name() == law.name()) {
            return Err(c.error("compare", format!("`{name}` is named twice")));
        }
        laws.push(law);
    }
    for table in ["skyhook", "groundhook", "lqr"] {
        if c.has(table) && !laws.iter().any(|l| l.name() == table) {
            return Err(c.error(table, format!("a table for `{table}`, which `compare` does not name")));
        }
    }
    c.finish()?;
    Ok(Some(ControlSpec { laws, actuator }))
}

impl ControlSpec {
    /// Refuses a controller that a run of `duration_s` (the shortest of the scenario's runs) could
    /// not show acting: fewer than [`MIN_CONTROL_PERIODS_PER_RUN`] control periods, or fewer than
    /// [`MIN_LAG_TIME_CONSTANTS_PER_RUN`] actuator time constants. Returns the key at fault
    /// (`control_dt_s` or `lag_s`, in `[controller]`) and the reason.
    pub fn check_run_length(&self, duration_s: f64) -> Result<(), KeyError> {
        use crate::format::num;
        let ActuatorSettings {
            lag_s,
            period_s: control_dt_s,
            ..
        } = self.actuator;
        let periods = duration_s / control_dt_s;
        if periods < MIN_CONTROL_PERIODS_PER_RUN {
            return Err(KeyError::new(
                "control_dt_s",
                format!(
                    "a control period of {} s leaves {} periods in the run of {} s, fewer than \
                     {MIN_CONTROL_PERIODS_PER_RUN}: the laws would hardly act, and their comparison would compare \
                     nothing (use control_dt_s <= {} s)",
                    num(control_dt_s),
                    num(periods),
                    num(duration_s),
                    num(duration_s / MIN_CONTROL_PERIODS_PER_RUN)
                ),
            ));
        }
        if lag_s * MIN_LAG_TIME_CONSTANTS_PER_RUN > duration_s {
            return Err(KeyError::new(
                "lag_s",
                format!(
                    "an actuator lag of {} s is more than 1/{MIN_LAG_TIME_CONSTANTS_PER_RUN} of the run of {} s: \
                     the actuator would not deliver 95 % of a command within the run (1 - e^-3), and the \
                     comparison would compare forces never applied (use lag_s <= {} s)",
                    num(lag_s),
                    num(duration_s),
                    num(duration_s / MIN_LAG_TIME_CONSTANTS_PER_RUN)
                ),
            ));
        }
        Ok(())
    }
}
