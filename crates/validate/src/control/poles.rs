//! An LQR's closed-loop poles, its design's against those the matrix pencil identifies in the
//! closed-loop free responses of the linear model and of the twin.

use ridecheck_machine::{Machine, Trace};
use ridecheck_model::control::{LqrWeights, design_lqr};

use crate::identify::IdentifyError;

/// An LQR's closed-loop poles: the design's, and the nearest ones the matrix pencil finds in the
/// free responses of the linear model and of the twin (each in the closed loop).
#[derive(Debug, Clone, PartialEq)]
pub struct PoleCheck {
    /// The design's poles of the machine (A - B K without the road's), Im >= 0, by |lambda|.
    pub design: Vec<nalgebra::Complex<f64>>,
    /// The nearest pole identified in the linear model's response, one per design pole.
    pub linear: Vec<nalgebra::Complex<f64>>,
    /// The nearest pole identified in the twin's response.
    pub twin: Vec<nalgebra::Complex<f64>>,
    /// Largest |linear - design| / |design|: what the sampled control (zero-order hold) moves.
    pub linear_error: f64,
    /// Largest |twin - design| / |design|.
    pub twin_error: f64,
}

/// The exponentials of a closed-loop free response: the matrix pencil on z, th1, th2 and (on a
/// machine with wheels) the four hop patterns, two per degree of freedom and a spare pair.
pub fn identified_poles(trace: &Trace, dt_s: f64) -> Result<Vec<nalgebra::Complex<f64>>, IdentifyError> {
    let channels: Vec<Vec<f64>> = if trace.has_wheels() {
        crate::identify::wheeled_channels(trace)
    } else {
        (0..3).map(|i| trace.q_series(i)).collect()
    };
    let n_dof = if trace.has_wheels() { 7 } else { 3 };
    // At the identification's step (IDENTIFY_DT_S, as the twin's open-loop modes), with one spare
    // pair beyond the machine's n_dof to take what the twin's response holds beyond the linear
    // model's (its drift at rest). Measured on axle-control-eigen.toml (1 ms samples), the twin's
    // largest pole error: every sample 0.76 (the heave pair lost), every second sample 2.0e-3,
    // and with the spare pair 6.4e-4, the linear model's own.
    let decimate = ((crate::identify::IDENTIFY_DT_S / dt_s).round() as usize).max(1);
    crate::identify::pencil_eigenvalues(&channels, dt_s, decimate, n_dof + 1, true)
        .map(|l| l.into_iter().filter(|l| l.im >= 0.0).collect())
}

/// Why an LQR's pole check could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoleError {
    /// The design failed (the file's weights were checked when it loaded, so only in code).
    #[error("{0}")]
    Design(#[from] ridecheck_model::control::LqrError),
    /// The matrix pencil found no poles in a run.
    #[error("{0}")]
    Identify(#[from] IdentifyError),
}

/// For each design pole the nearest identified one, and the largest relative distance.
fn nearest_poles(
    design: &[nalgebra::Complex<f64>],
    found: &[nalgebra::Complex<f64>],
) -> (Vec<nalgebra::Complex<f64>>, f64) {
    let mut worst = 0.0f64;
    let nearest = design
        .iter()
        .map(|p| {
            let best = found
                .iter()
                .copied()
                .min_by(|a, b| (a - p).norm().total_cmp(&(b - p).norm()))
                .unwrap_or(nalgebra::Complex::new(f64::NAN, f64::NAN));
            let e = (best - p).norm() / p.norm();
            worst = if e.is_nan() { f64::INFINITY } else { worst.max(e) };
            best
        })
        .collect();
    (nearest, worst)
}

impl PoleCheck {
    /// The check of an LQR designed on `machine` with `weights` from the closed loops `linear` and
    /// `twin` (free responses on one grid of step `dt_s`).
    pub fn new(
        machine: &Machine,
        weights: &LqrWeights,
        linear: &Trace,
        twin: &Trace,
        dt_s: f64,
    ) -> Result<PoleCheck, PoleError> {
        let design = design_lqr(machine, weights)?;
        let poles: Vec<nalgebra::Complex<f64>> = design
            .closed_loop_modes
            .iter()
            .filter(|m| !m.road)
            .map(|m| m.pole)
            .collect();
        let (lin, linear_error) = nearest_poles(&poles, &identified_poles(linear, dt_s)?);
        let (tw, twin_error) = nearest_poles(&poles, &identified_poles(twin, dt_s)?);
        Ok(PoleCheck {
            design: poles,
            linear: lin,
            twin: tw,
            linear_error,
            twin_error,
        })
    }
}
