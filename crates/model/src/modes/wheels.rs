//! Modes of the 7-DOF model: the undamped ones (the generalized eigenproblem K phi = p^2 M phi, as
//! eq. 8 for the body) and the damped ones (eigenvalues of the 14x14 state matrix), each classified
//! as one of three body modes or one of four wheel-hop modes.

use nalgebra::Complex;
use ridecheck_machine::Coord;

use super::eigen::{self, state_matrix};
use crate::bounds::{ModelError, check_matrices};
use crate::modes::pairing::{assign_labels, energy_shares};
use crate::plant::{WHEEL_OFFSET, WheeledMatrices};

pub use ridecheck_machine::HopPattern;

/// What a mode of the 7-DOF model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeLabel {
    /// A body mode, labelled by its dominant body coordinate.
    Body(Coord),
    /// A wheel-hop mode, labelled by its wheel pattern.
    Hop(HopPattern),
}

/// An undamped mode of the 7-DOF model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheeledMode {
    /// Body or wheel-hop, and which.
    pub label: ModeLabel,
    /// Undamped pulsation p, rad/s.
    pub p_rad_s: f64,
    /// Mass-normalized shape (phi^T M phi = 1), q order, dominant component positive.
    pub shape: [f64; 7],
    /// Share of the mode's kinetic energy in the body coordinates (z, th1, th2); 1 - this in the
    /// wheels.
    pub body_share: f64,
}

impl WheeledMode {
    /// p / (2 pi), Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.p_rad_s / std::f64::consts::TAU
    }
}

/// A damped mode of the 7-DOF model: one conjugate pair of eigenvalues lambda of the state matrix,
/// or a pair of real ones (an overdamped mode, omega_d = 0, zeta > 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheeledDampedMode {
    /// Body or wheel-hop, and which.
    pub label: ModeLabel,
    /// |lambda|, rad/s.
    pub omega_n_rad_s: f64,
    /// Im(lambda), rad/s (0 for an overdamped mode).
    pub omega_d_rad_s: f64,
    /// Damping ratio -Re(lambda) / |lambda| (see [`wheeled_damped_modes`] for an overdamped mode).
    pub zeta: f64,
    /// The position part of the eigenvector (q order), scaled to unit kinetic-energy norm
    /// (sum m_i |v_i|^2 = 1) with its dominant component real and positive.
    pub shape: [Complex<f64>; 7],
    /// Share of the kinetic energy in the body coordinates.
    pub body_share: f64,
}

impl WheeledDampedMode {
    /// omega_n / (2 pi), Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.omega_n_rad_s / std::f64::consts::TAU
    }
}

/// The modes of the 7-DOF model, classified.
#[derive(Debug, Clone, PartialEq)]
pub struct WheeledModes {
    /// Undamped body modes, ordered heave, pitch, roll by label.
    pub body: [WheeledMode; 3],
    /// Undamped wheel-hop modes, ordered as [`HopPattern::ALL`].
    pub hop: [WheeledMode; 4],
    /// Damped body modes, ordered heave, pitch, roll.
    pub damped_body: [WheeledDampedMode; 3],
    /// Damped wheel-hop modes, ordered as [`HopPattern::ALL`].
    pub damped_hop: [WheeledDampedMode; 4],
}

/// Classifies seven modes from their kinetic energies per coordinate (m_i |v_i|^2) and their wheel
/// parts' projections on the hop patterns (|sum_w sign_w v_w|^2): the three modes with the largest
/// body share of kinetic energy are the body modes, labelled by [`assign_labels`] on their body
/// coordinates' shares; the other four are wheel-hop modes, labelled by the assignment of patterns
/// that maximizes the summed pattern shares. Returns (body mode indices in heave, pitch, roll order,
/// hop mode indices in [`HopPattern::ALL`] order).
fn classify(energies: &[[f64; 7]; 7], projections: &[[f64; 4]; 7]) -> ([usize; 3], [usize; 4]) {
    let share = |e: &[f64; 7]| e[..3].iter().sum::<f64>() / e.iter().sum::<f64>();
    let mut order: [usize; 7] = std::array::from_fn(|i| i);
    order.sort_by(|&a, &b| share(&energies[b]).total_cmp(&share(&energies[a])));
    let body_modes = [order[0], order[1], order[2]];
    let shares = body_modes.map(|m| energy_shares([1.0; 3], [energies[m][0], energies[m][1], energies[m][2]]));
    let labels = assign_labels(&shares);
    let mut body = [0; 3];
    for (k, &m) in body_modes.iter().enumerate() {
        body[labels[k]] = m;
    }
    let hop_modes = [order[3], order[4], order[5], order[6]];
    let pattern_shares = hop_modes.map(|m| {
        let total: f64 = projections[m].iter().sum();
        projections[m].map(|p| p / total)
    });
    let mut best = ([0, 1, 2, 3], f64::NEG_INFINITY);
    for_each_permutation(&mut [0, 1, 2, 3], 0, &mut |p| {
        let score: f64 = (0..4).map(|k| pattern_shares[k][p[k]]).sum();
        if score > best.1 {
            best = (*p, score);
        }
    });
    let mut hop = [0; 4];
    for (k, &m) in hop_modes.iter().enumerate() {
        hop[best.0[k]] = m;
    }
    (body, hop)
}

/// Calls `f` on every permutation of `items[start..]` (Heap-free recursive swapping).
fn for_each_permutation(items: &mut [usize; 4], start: usize, f: &mut dyn FnMut(&[usize; 4])) {
    if start == items.len() {
        f(items);
        return;
    }
    for i in start..items.len() {
        items.swap(start, i);
        for_each_permutation(items, start + 1, f);
        items.swap(start, i);
    }
}

/// The projections |sum_w sign_w v_w|^2 of the wheel part of `v` on the hop patterns.
fn projections(abs2_of_sum: impl Fn(&[f64; 4]) -> f64) -> [f64; 4] {
    HopPattern::ALL.map(|p| abs2_of_sum(&p.signs()))
}

/// The undamped modes: K phi = p^2 M phi (solved over the plant as for the 3-DOF one), mass-normalized
/// with the dominant component positive; classified by [`WheeledModes`]'s rules. Returns (body, hop).
pub fn wheeled_undamped_modes(matrices: &WheeledMatrices) -> ([WheeledMode; 3], [WheeledMode; 4]) {
    let md = matrices.mass_diagonal();
    let modes: [(f64, [f64; 7]); 7] = eigen::undamped(matrices).map(|(p, shape, norm2)| {
        let sign = shape[eigen::dominant::<7>(|i| md[i] * shape[i] * shape[i])].signum() / norm2.sqrt();
        (p, shape.map(|x| x * sign))
    });
    let energies = modes.map(|(_, shape)| std::array::from_fn(|i| md[i] * shape[i] * shape[i]));
    let proj = modes
        .map(|(_, shape)| projections(|signs| (0..4).map(|w| signs[w] * shape[WHEEL_OFFSET + w]).sum::<f64>().powi(2)));
    let (body, hop) = classify(&energies, &proj);
    let make = |m: usize, label| WheeledMode {
        label,
        p_rad_s: modes[m].0,
        shape: modes[m].1,
        body_share: energies[m][..3].iter().sum::<f64>() / energies[m].iter().sum::<f64>(),
    };
    (
        std::array::from_fn(|k| make(body[k], ModeLabel::Body(Coord::ALL[k]))),
        std::array::from_fn(|k| make(hop[k], ModeLabel::Hop(HopPattern::ALL[k]))),
    )
}

/// The damped modes of the 7-DOF model (the 14x14 state matrix, solved as
/// for the 3-DOF [`crate::modes::damped_modes`]), classified by the same rules as the undamped
/// modes (on the pair's mean energies for an overdamped mode). Returns (body, hop), or
/// [`ModelError::Modes`] when the eigenvalues are not finite or do not form seven modes.
pub fn wheeled_damped_modes(
    matrices: &WheeledMatrices,
) -> Result<([WheeledDampedMode; 3], [WheeledDampedMode; 4]), ModelError> {
    let candidates = eigen::damped(&state_matrix::<7, 14>(matrices), &matrices.mass_diagonal())?;
    let energies: [[f64; 7]; 7] = std::array::from_fn(|m| candidates[m].energies);
    let proj: [[f64; 4]; 7] = std::array::from_fn(|m| {
        projections(|signs| {
            (0..4)
                .map(|w| candidates[m].shape[WHEEL_OFFSET + w] * signs[w])
                .sum::<Complex<f64>>()
                .norm_sqr()
        })
    });
    let (body, hop) = classify(&energies, &proj);
    let make = |m: usize, label| {
        let c = &candidates[m];
        WheeledDampedMode {
            label,
            omega_n_rad_s: c.omega_n,
            omega_d_rad_s: c.omega_d,
            zeta: c.zeta,
            shape: c.shape,
            body_share: c.share_of_first(3),
        }
    };
    Ok((
        std::array::from_fn(|k| make(body[k], ModeLabel::Body(Coord::ALL[k]))),
        std::array::from_fn(|k| make(hop[k], ModeLabel::Hop(HopPattern::ALL[k]))),
    ))
}

/// Both modal analyses of the 7-DOF model ([`wheeled_undamped_modes`],
/// [`wheeled_damped_modes`]), after [`check_matrices`] (as for the 3-DOF model).
pub fn wheeled_modes(matrices: &WheeledMatrices) -> Result<WheeledModes, ModelError> {
    check_matrices(matrices)?;
    let (body, hop) = wheeled_undamped_modes(matrices);
    let (damped_body, damped_hop) = wheeled_damped_modes(matrices)?;
    Ok(WheeledModes {
        body,
        hop,
        damped_body,
        damped_hop,
    })
}
