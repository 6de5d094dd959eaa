//! The paper section: the pulsations of the printed eq. (7) beside those derived from eq. (2)-(5),
//! and every entry of the printed eq. (6)-(7) matrices that departs from the derivation (findings,
//! not failures).

use std::fmt::Write as _;

use ridecheck_machine::{Coord, Machine};
use ridecheck_model::plant::{Departure, printed_eq7_departures};
use ridecheck_model::{Matrices, Variant, modes::modes};

use crate::format::{num, ratio};

/// The paper section: printed-eq.-7 pulsations beside the derived ones, and every departure of the
/// printed matrices from the derived ones. Findings, not failures.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperFindings {
    /// (mode, derived p rad/s, printed p rad/s).
    pub pulsations: Vec<(Coord, f64, f64)>,
    /// Entries that differ.
    pub departures: Vec<Departure>,
}

/// The printed-eq.-7 pulsations beside the derived ones and the departures of the printed matrices
/// ([`ridecheck_model::plant::printed_eq7_departures`]) for `machine`.
pub fn paper_findings(machine: &Machine) -> PaperFindings {
    let md = modes(&Matrices::new(machine, Variant::Derived));
    let mp = modes(&Matrices::new(machine, Variant::PrintedEq7));
    let pulsations = Coord::ALL
        .into_iter()
        .map(|c| (c, md.undamped[c.index()].p_rad_s, mp.undamped[c.index()].p_rad_s))
        .collect();
    let departures = printed_eq7_departures(machine);
    PaperFindings { pulsations, departures }
}

/// The entry of a departure and where it is printed, for reports: `K[z, th1] eq. (7)`.
pub fn entry_label(d: &Departure) -> String {
    format!("{} {}", d.entry_name(), d.matrix.printed_source())
}

/// The paper section as text lines (terminal and markdown share it).
pub fn paper_markdown(machine: &Machine) -> String {
    let f = paper_findings(machine);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Undamped pulsations of the printed eq. (7) beside those derived from eq. (2)-(5), machine {}:\n",
        machine.name
    );
    let _ = writeln!(
        s,
        "| mode | derived p (rad/s) | derived (Hz) | printed eq. 7 p (rad/s) | printed (Hz) | printed / derived |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for (m, d, p) in &f.pulsations {
        let tau = std::f64::consts::TAU;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} |",
            m.name(),
            num(*d),
            num(d / tau),
            num(*p),
            num(p / tau),
            ratio(*p, *d)
        );
    }
    let _ = writeln!(
        s,
        "\nEntries of eq. (6)-(7) as printed that depart from the derivation (findings, not failures):\n"
    );
    if f.departures.is_empty() {
        let _ = writeln!(s, "(none for this machine)");
    } else {
        let _ = writeln!(s, "| entry | derived | printed | printed / derived |");
        let _ = writeln!(s, "|---|---|---|---|");
        for d in &f.departures {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                entry_label(d),
                num(d.derived),
                num(d.printed),
                ratio(d.printed, d.derived)
            );
        }
    }
    s
}
