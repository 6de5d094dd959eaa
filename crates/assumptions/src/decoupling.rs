//! Decoupling: roll stays zero under left/right-symmetric inputs (paper, conclusion), and the
//! heave and pitch modes keep to their own coordinate (l1 != l2 couples them through eq. 7's
//! off-diagonal terms).

use ridecheck_machine::{Coord, InitialState, Machine, Terrain, Trace, Track};
use ridecheck_model::{Modes, modes::energy_shares};

use crate::peaks::peak_abs;
use crate::{Assumption, AssumptionKind, Thresholds};

/// Whether the road and the initial state are left/right symmetric, so that roll must stay zero.
pub(crate) fn is_symmetric(terrain: &Terrain, initial: &InitialState) -> bool {
    let road = match terrain {
        Terrain::Flat => true,
        Terrain::Sinusoid { crest_angle_rad, .. } => *crest_angle_rad == 0.0,
        Terrain::Bump { track, .. } => *track == Track::Both,
        // Symmetric when the two tracks are the same heights, sample for sample.
        Terrain::Profile(p) => p.left_m == p.right_m,
    };
    road && initial.q[Coord::Roll.index()] == 0.0 && initial.qd[Coord::Roll.index()] == 0.0
}

/// The twin's largest roll, for a scenario whose inputs are symmetric ([`is_symmetric`]).
pub(crate) fn roll_decoupled(scenario: &str, twin: &Trace, th: &Thresholds) -> Assumption {
    let limit = th.limit(AssumptionKind::RollDecoupled);
    let roll = peak_abs(twin.q.iter().map(|q| q[Coord::Roll.index()]));
    Assumption::judge(
        scenario.to_string(),
        AssumptionKind::RollDecoupled,
        roll,
        limit,
        format!("left/right-symmetric input: largest twin roll {roll:.3e} rad"),
    )
}

/// The largest kinetic-energy share of the other coordinate in the heave or the pitch mode of the
/// derived matrices (eq. 2-5).
pub(crate) fn heave_pitch_coupling(scenario: &str, machine: &Machine, derived: &Modes, th: &Thresholds) -> Assumption {
    let limit = th.limit(AssumptionKind::HeavePitchCoupling);
    let mass = [machine.mass_kg, machine.j1_pitch_kg_m2, machine.j2_roll_kg_m2];
    let mut share: f64 = 0.0;
    let mut parts = Vec::new();
    for md in &derived.undamped {
        let s = energy_shares(mass, md.shape.map(|x| x * x));
        let other = match md.label {
            Coord::Heave => s[Coord::Pitch.index()],
            Coord::Pitch => s[Coord::Heave.index()],
            Coord::Roll => continue,
        };
        share = share.max(other);
        parts.push(format!(
            "{} mode {:.3} rad/s: shape (z, th1, th2) = ({:.4}, {:.4}, {:.4}), energy share of the other coordinate {:.2e}",
            md.label.name(),
            md.p_rad_s,
            md.shape[0],
            md.shape[1],
            md.shape[2],
            other
        ));
    }
    Assumption::judge(
        scenario.to_string(),
        AssumptionKind::HeavePitchCoupling,
        share,
        limit,
        format!("l1 = {} m, l2 = {} m; {}", machine.l1_m, machine.l2_m, parts.join("; ")),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symmetry_of_inputs() {
        let bump = |track| Terrain::Bump {
            height_m: 0.1,
            length_m: 1.0,
            start_x_m: 3.0,
            track,
        };
        assert!(is_symmetric(&bump(Track::Both), &InitialState::REST));
        assert!(!is_symmetric(&bump(Track::Right), &InitialState::REST));
        assert!(!is_symmetric(&Terrain::Flat, &InitialState::PAPER_FIG2));
        let profile = |right: Vec<f64>| {
            Terrain::Profile(std::sync::Arc::new(
                ridecheck_machine::RoadProfile::new(0.0, 0.1, vec![0.0, 0.01, -0.02], right).unwrap(),
            ))
        };
        assert!(is_symmetric(&profile(vec![0.0, 0.01, -0.02]), &InitialState::REST));
        assert!(!is_symmetric(&profile(vec![0.0, 0.01, -0.03]), &InitialState::REST));
    }
}
