//! `readings`: the sentences of the paper's section 4 a scenario reports beside its rows, each
//! computed under every reading of the text with the analytic model ([`ridecheck_model::load_coefficient`
//! functions](ridecheck_model::load_coefficient::sine_load_readings)), once, on first use.
//!
//! - `"dlc"`: "for c = 800 Ns/m results the dynamic loads coefficient DLC = 1.6" (eq. 9), on the
//!   scenario's machine (its overrides applied: the `dlc` scenario sets c = 800 N s/m).
//! - `"damping_amplitude"`: "if the damping increases by more than eight times, the amplitude of
//!   motion decreases by only 128 %", between the first and the last value of the scenario's
//!   `[sweep]` over `c_n_s_m` (Fig. 4: 800 and 7000 N s/m), on the scenario's machine and at the
//!   centre of Fig. 3's stiffness range ([`FIG3_CENTRE_K_N_M`]).

use std::sync::OnceLock;

use ridecheck_machine::toml_table::TomlTable;
use ridecheck_machine::{LoadError, Machine};
use ridecheck_model::load_coefficient::{
    DampingReading, FIG3_CENTRE_K_N_M, SineLoadResponse, damping_readings, sine_load_readings,
};
use ridecheck_record::SweepParameter;

use super::Sweep;

/// A sentence of the paper a scenario reports under every reading.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PaperReading {
    /// DLC = 1.6 (section 4, eq. 9).
    Dlc,
    /// "the amplitude of motion decreases by only 128 %" (section 4, Fig. 4).
    DampingAmplitude,
}

impl PaperReading {
    /// Both, in the order of the format's documentation.
    pub const ALL: [PaperReading; 2] = [PaperReading::Dlc, PaperReading::DampingAmplitude];

    /// The name in scenario files: `dlc`, `damping_amplitude`.
    pub fn name(self) -> &'static str {
        match self {
            PaperReading::Dlc => "dlc",
            PaperReading::DampingAmplitude => "damping_amplitude",
        }
    }

    /// The reading of a name, `None` for an unknown one.
    pub fn from_name(name: &str) -> Option<PaperReading> {
        PaperReading::ALL.into_iter().find(|r| r.name() == name)
    }
}

/// The computed readings of a scenario.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReadingTables {
    /// Every reading of DLC = 1.6, on the scenario's machine (empty unless asked).
    pub dlc: Vec<SineLoadResponse>,
    /// Every reading of the damping sentence: the scenario's machine first, then at
    /// [`FIG3_CENTRE_K_N_M`] (empty unless asked).
    pub damping: Vec<DampingReading>,
}

/// The readings a scenario asks for, computed on first use ([`Readings::tables`]).
#[derive(Debug, Clone, Default)]
pub struct Readings {
    /// What the scenario asks for, in file order.
    pub kinds: Vec<PaperReading>,
    /// The damping range (c low, c high), N s/m, for [`PaperReading::DampingAmplitude`].
    pub damping_range_n_s_m: Option<(f64, f64)>,
    tables: OnceLock<ReadingTables>,
}

impl PartialEq for Readings {
    /// What is asked, not whether it was computed yet.
    fn eq(&self, other: &Readings) -> bool {
        self.kinds == other.kinds && self.damping_range_n_s_m == other.damping_range_n_s_m
    }
}

impl Readings {
    /// Whether any reading is asked for.
    pub fn is_empty(&self) -> bool {
        self.kinds.is_empty()
    }

    /// The tables for `machine` (the scenario's), computed the first time (a few hundred runs of
    /// the exact model of 10 s each, ~0.2 s in all) and kept.
    pub fn tables(&self, machine: &Machine) -> &ReadingTables {
        self.tables.get_or_init(|| {
            let mut t = ReadingTables::default();
            if self.kinds.contains(&PaperReading::Dlc) {
                t.dlc = sine_load_readings(machine);
            }
            if self.kinds.contains(&PaperReading::DampingAmplitude)
                && let Some((lo, hi)) = self.damping_range_n_s_m
            {
                let centre = Machine {
                    k_n_m: FIG3_CENTRE_K_N_M,
                    ..machine.clone()
                };
                let (a, b) = std::thread::scope(|s| {
                    let a = s.spawn(|| damping_readings(machine, lo, hi));
                    let b = damping_readings(&centre, lo, hi);
                    (a.join().expect("no panic in the exact model"), b)
                });
                t.damping = a;
                if machine.k_n_m != FIG3_CENTRE_K_N_M {
                    t.damping.extend(b);
                }
            }
            t
        })
    }
}

/// `readings` (optional): names of [`PaperReading`]; `damping_amplitude` needs a `[sweep]` over
/// `c_n_s_m` with at least two values (its first and last are the range).
pub(super) fn read_readings(t: &mut TomlTable, sweep: Option<&Sweep>) -> Result<Readings, LoadError> {
    let Some(names) = t.opt_string_list("readings")? else {
        return Ok(Readings::default());
    };
    let mut kinds = Vec::new();
    for n in &names {
        let r = PaperReading::from_name(n).ok_or_else(|| {
            let known: Vec<&str> = PaperReading::ALL.iter().map(|r| r.name()).collect();
            t.error("readings", format!("`{n}` is not one of {}", known.join(", ")))
        })?;
        kinds.push(r);
    }
    let damping_range_n_s_m = if kinds.contains(&PaperReading::DampingAmplitude) {
        match sweep {
            Some(s) if s.parameter == SweepParameter::TireDamping && s.values.len() >= 2 => {
                Some((s.values[0], s.values[s.values.len() - 1]))
            }
            _ => {
                return Err(t.error(
                    "readings",
                    "`damping_amplitude` needs a [sweep] over c_n_s_m with at least 2 values (its first and last are the range)",
                ));
            }
        }
    } else {
        None
    };
    Ok(Readings {
        kinds,
        damping_range_n_s_m,
        tables: OnceLock::new(),
    })
}
