//! A linear quadratic regulator of the actuator forces, designed on the linear model with the road
//! as a disturbance model ([`design_lqr`]), and the controller it gives ([`Lqr`]).
//!
//! # Plant
//! The linear model of either machine, with the actuator forces u (four, one per corner):
//! - the axle-suspension machine (`docs/seven-dof.md`): q = (z, th1, th2, z_fd, z_fs, z_sd, z_ss),
//!   `M q'' + C q' + K q = Kr h + Cr h' + F u`, u between each body corner and its wheel;
//! - the paper's machine (eq. 6 with the road as input, derived matrices): q = (z, th1, th2),
//!   `M q'' + C q' + K q = Kr h + Cr h' + B^T u`, u in parallel with each tire between the body
//!   corner and the road (the limit of a massless wheel; `B^T` the corner rows of eq. 2).
//!
//! # Road model
//! The road under each wheel is a disturbance state h_i with `h' = -w0 h + xi`, xi white. An
//! ISO 8608 road has a displacement PSD `Gd(n) ~ n^-2` (ISO 8608:2016, the classes' spectra with
//! waviness w = 2), so at speed v its height's rate has a flat PSD: the road's velocity is white.
//! The pure integrator (w0 = 0) would be a mode the actuators cannot move and that does not decay,
//! and the Riccati equation would have no stabilising solution; the cut-off `w0 = 2 pi n0 v` at the
//! standard's lowest spatial frequency n0 (0.011 cycles/m: its band's lower edge) bounds it, as the
//! generated roads are bounded ([`ridecheck_machine::RandomRoad`]). The design never sees xi: the
//! gain of an LQR does not depend on the disturbance's intensity (certainty equivalence), only on
//! the road states' dynamics. The four tracks are taken independent (a conservative choice: the
//! design does not assume the front and rear wheels meet the same road).
//!
//! # Cost
//! `J = integral of |a_seat|^2 / a0^2 + sum s_i^2 / s0^2 + sum d_i^2 / d0^2 + sum u_i^2 / u0^2 dt`:
//! the seat's acceleration (the linearised seat kinematics of [`ridecheck_machine::Seat`], three
//! axes), the suspension travel s_i (the tire's deflection on the paper's machine), the tire
//! deflection d_i and the force, each over the size a designer accepts for it (Bryson's rule:
//! A. E. Bryson & Y.-C. Ho, *Applied Optimal Control*, 1975, sec. 5.4). The seat's acceleration
//! depends on u directly (`a = C_a x + D_a u`), which gives the cross term `N = C_a^T D_a / a0^2`;
//! it is removed by the usual change `A' = A - B R^-1 N^T`, `Q' = Q - N R^-1 N^T`, and the gain
//! is `K = R^-1 (B^T P + N^T)`, `u = -K x` (Anderson & Moore, *Optimal Control: Linear Quadratic
//! Methods*, 1990, sec. 2.4).
//!
//! # Sensing
//! The law is full-state feedback on x = (q, q', h): it reads [`Sensed::q`], [`Sensed::qd`] and
//! [`Sensed::road_m`]. On a machine these come from an observer over the body's accelerometers,
//! the wheels' and ride-height sensors; the twin hands over its own sampled bodies and the road of
//! its heightfield under the wheels, never the analytic model's state.

use nalgebra::{Complex, DMatrix};
use ridecheck_control::{Controller, Sensed};
use ridecheck_machine::{Machine, Wheel, show};

use crate::Variant;
use crate::control::riccati::{Care, RiccatiError, solve_care};
use crate::plant::LinearPlant;

/// The lowest spatial frequency of ISO 8608's band, cycles/m (wavelength 91 m): the default road
/// cut-off n0 of the disturbance model.
pub const DEFAULT_ROAD_CUTOFF_CYCLES_M: f64 = 0.011;

/// The sizes a designer accepts for each term of the cost (Bryson's rule: each weight is 1 / size^2).
/// A size may be infinite (the term is not weighted), except the force's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LqrWeights {
    /// Seat acceleration, m/s^2 (the three axes' magnitude).
    pub seat_accel_m_s2: f64,
    /// Suspension travel per wheel, m (the tire's deflection on a machine without a suspension).
    pub travel_m: f64,
    /// Tire deflection per wheel, m.
    pub tire_deflection_m: f64,
    /// Actuator force per corner, N.
    pub force_n: f64,
    /// The road model's cut-off n0, cycles/m (w0 = 2 pi n0 v).
    pub road_cutoff_cycles_m: f64,
}

/// Why a design is refused: the key of the weight, and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LqrError {
    /// A weight out of its range.
    #[error("{key}: {reason}")]
    Weight {
        /// The key (`seat_accel_m_s2`, ...).
        key: &'static str,
        /// Why.
        reason: String,
    },
    /// The Riccati equation was refused (no stabilising solution, or a bad weight matrix).
    #[error("the Riccati equation of the design: {0}")]
    Riccati(#[from] RiccatiError),
}

/// One closed-loop mode of a design: a complex pair (or a real pole).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopMode {
    /// The pole, 1/s (imaginary part >= 0).
    pub pole: Complex<f64>,
    /// |pole|, rad/s.
    pub wn_rad_s: f64,
    /// Damping ratio -Re / |pole| (1 for a real pole).
    pub zeta: f64,
    /// Whether it is one of the road model's poles (-w0: uncontrollable, not a mode of the machine).
    pub road: bool,
}

/// A designed LQR: the gain, the check of its Riccati solution and the modes it gives.
#[derive(Debug, Clone)]
pub struct LqrDesign {
    /// Degrees of freedom of the plant (3 or 7).
    pub n_dof: usize,
    /// The gain K (4 x (2 n_dof + 4)) on x = (q, q', h): u = -K x, N per unit state.
    pub gain: DMatrix<f64>,
    /// The Riccati solution's check (relative residual, closed-loop poles).
    pub care: Care,
    /// The road model's cut-off w0, rad/s.
    pub road_cutoff_rad_s: f64,
    /// The passive machine's modes (A's poles), as [`LoopMode`]s.
    pub passive_modes: Vec<LoopMode>,
    /// The closed loop's modes (A - B K), the road's poles marked.
    pub closed_loop_modes: Vec<LoopMode>,
    /// The state names, for the gain table.
    pub state_names: Vec<String>,
}

/// The linear plant of a machine with its road states: x' = A x + B u, and the rows of the cost.
struct Plant {
    n_dof: usize,
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    /// Seat acceleration a = c_a x + d_a u (3 rows).
    c_a: DMatrix<f64>,
    d_a: DMatrix<f64>,
    /// Suspension travel (4 rows).
    c_s: DMatrix<f64>,
    /// Tire deflection (4 rows).
    c_d: DMatrix<f64>,
}

/// n_dof, M's diagonal, C, K, Kr, Cr and F of either plant as dense matrices of n_dof rows.
#[allow(clippy::type_complexity)]
fn dense<const N: usize>(
    p: &impl LinearPlant<N>,
) -> (
    usize,
    Vec<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
) {
    let d = |x: &dyn Fn(usize, usize) -> f64, cols: usize| DMatrix::from_fn(N, cols, x);
    let f = p.actuator();
    (
        N,
        p.mass_diagonal().to_vec(),
        d(&|i, j| p.damping()[(i, j)], N),
        d(&|i, j| p.stiffness()[(i, j)], N),
        d(&|i, j| p.road_stiffness()[(i, j)], 4),
        d(&|i, j| p.road_damping()[(i, j)], 4),
        d(&|i, j| f[(i, j)], 4),
    )
}

impl Plant {
    fn new(machine: &Machine, w0: f64) -> Plant {
        // M (diagonal), C, K, Kr, Cr and the actuator's F, as dense matrices of n_dof rows.
        let plant = crate::Plant::new(machine, Variant::Derived).expect("every machine has the derived plant");
        let (n_dof, md, c, k, kr, cr, f) = match plant {
            crate::Plant::Wheeled(m) => dense(&m),
            // The actuator in parallel with the tire: a force at the corner, B^T u (eq. 2).
            crate::Plant::Body(m) => dense(&m),
        };
        let nd = n_dof;
        let n = 2 * nd + 4;
        let minv = DMatrix::from_fn(nd, nd, |i, j| if i == j { 1.0 / md[i] } else { 0.0 });
        // q'' = M^-1 (-K q - C q' + (Kr - w0 Cr) h + F u) (+ M^-1 Cr xi, the disturbance).
        let acc_x = {
            let mut r = DMatrix::zeros(nd, n);
            r.view_mut((0, 0), (nd, nd)).copy_from(&(-&minv * &k));
            r.view_mut((0, nd), (nd, nd)).copy_from(&(-&minv * &c));
            r.view_mut((0, 2 * nd), (nd, 4)).copy_from(&(&minv * (&kr - &cr * w0)));
            r
        };
        let acc_u = &minv * &f;
        let mut a = DMatrix::zeros(n, n);
        for i in 0..nd {
            a[(i, nd + i)] = 1.0;
        }
        a.view_mut((nd, 0), (nd, n)).copy_from(&acc_x);
        for i in 0..4 {
            a[(2 * nd + i, 2 * nd + i)] = -w0;
        }
        let mut b = DMatrix::zeros(n, 4);
        b.view_mut((nd, 0), (nd, 4)).copy_from(&acc_u);
        // The seat: a = L q''_body (the linearised seat kinematics).
        let l = machine.seat.kinematics();
        let l = DMatrix::from_fn(3, nd, |i, j| if j < 3 { l[i][j] } else { 0.0 });
        let c_a = &l * &acc_x;
        let d_a = &l * &acc_u;
        let rows = Wheel::ALL.map(|w| machine.corner_row(w));
        let mut c_s = DMatrix::zeros(4, n);
        let mut c_d = DMatrix::zeros(4, n);
        for (i, row) in rows.iter().enumerate() {
            for j in 0..3 {
                c_s[(i, j)] = row[j];
            }
            if nd == 7 {
                // s = B q_body - z_w; d = z_w - h.
                c_s[(i, 3 + i)] = -1.0;
                c_d[(i, 3 + i)] = 1.0;
            } else {
                // The massless wheel: the travel is the tire's deflection B q - h.
                c_s[(i, 2 * nd + i)] = -1.0;
                for j in 0..3 {
                    c_d[(i, j)] = row[j];
                }
            }
            c_d[(i, 2 * nd + i)] = -1.0;
        }
        Plant {
            n_dof,
            a,
            b,
            c_a,
            d_a,
            c_s,
            c_d,
        }
    }
}

/// The size of a weight: > 0 (infinite: the term is not weighted); its weight 1 / size^2, which
/// must be a finite number in f64 (a size below about 1e-154 overflows it), and > 0 for a term that
/// must be weighted (the force's: a size above about 1e154 makes it 0, a force that costs nothing).
fn weight_of(key: &'static str, size: f64, may_be_infinite: bool) -> Result<f64, LqrError> {
    if size.is_nan() || size <= 0.0 || (!may_be_infinite && size.is_infinite()) {
        return Err(LqrError::Weight {
            key,
            reason: format!(
                "the size of this term of the cost must be a number > 0{} (its weight is 1 / size^2), found {}",
                if may_be_infinite { "" } else { " and finite" },
                show(size)
            ),
        });
    }
    let weight = 1.0 / (size * size);
    if !weight.is_finite() || (!may_be_infinite && weight == 0.0) {
        return Err(LqrError::Weight {
            key,
            reason: format!(
                "the size {} is out of range: its weight 1 / size^2 is {} in f64{}",
                show(size),
                show(weight),
                if weight == 0.0 {
                    " (the term would cost nothing)"
                } else {
                    ""
                }
            ),
        });
    }
    Ok(weight)
}

fn modes_of(poles: &[Complex<f64>], road_rad_s: Option<f64>) -> Vec<LoopMode> {
    let mut modes: Vec<LoopMode> = poles
        .iter()
        .filter(|p| p.im >= 0.0)
        .map(|&pole| {
            let wn = pole.norm();
            LoopMode {
                pole,
                wn_rad_s: wn,
                zeta: if wn > 0.0 { -pole.re / wn } else { 0.0 },
                road: road_rad_s.is_some_and(|w0| pole.im == 0.0 && (pole.re + w0).abs() <= 1e-6 * w0.max(1.0)),
            }
        })
        .collect();
    modes.sort_by(|a, b| a.wn_rad_s.total_cmp(&b.wn_rad_s));
    modes
}

/// The sizes of the LQR designed for the axle-suspension machine in
/// `validation/scenarios/axle-control-road-c.toml` (whose comments give the reasons), with the
/// default road cut-off: ordinary sizes, the reference against which a design the Riccati equation
/// refuses finds the size at fault ([`design_lqr`]).
pub const REFERENCE_WEIGHTS: LqrWeights = LqrWeights {
    seat_accel_m_s2: 0.3,
    travel_m: 0.05,
    tire_deflection_m: 0.01,
    force_n: 5e3,
    road_cutoff_cycles_m: DEFAULT_ROAD_CUTOFF_CYCLES_M,
};

/// The sizes of [`LqrWeights`] by key: (key, read, write).
#[allow(clippy::type_complexity)]
const WEIGHT_KEYS: [(&str, fn(&LqrWeights) -> f64, fn(&mut LqrWeights, f64)); 5] = [
    ("seat_accel_m_s2", |w| w.seat_accel_m_s2, |w, v| w.seat_accel_m_s2 = v),
    ("travel_m", |w| w.travel_m, |w, v| w.travel_m = v),
    (
        "tire_deflection_m",
        |w| w.tire_deflection_m,
        |w, v| w.tire_deflection_m = v,
    ),
    ("force_n", |w| w.force_n, |w, v| w.force_n = v),
    (
        "road_cutoff_cycles_m",
        |w| w.road_cutoff_cycles_m,
        |w, v| w.road_cutoff_cycles_m = v,
    ),
];

/// Designs the LQR of `machine` (with or without an axle suspension) at its speed, with the cost
/// and road model of the module docs. A size out of its range is refused by its key; a design whose
/// weights or Riccati equation the solver refuses names the size that, set back to its
/// [`REFERENCE_WEIGHTS`] value alone, gives a solved design (of several, the furthest from it in
/// orders of magnitude), and is [`LqrError::Riccati`] when no single size does (the machine).
pub fn design_lqr(machine: &Machine, weights: &LqrWeights) -> Result<LqrDesign, LqrError> {
    let error = match design(machine, weights) {
        Err(LqrError::Riccati(e)) => e,
        other => return other,
    };
    let distance = |value: f64, reference: f64| {
        if value > 0.0 && value.is_finite() {
            (value / reference).ln().abs()
        } else {
            f64::INFINITY
        }
    };
    let culprit = WEIGHT_KEYS
        .iter()
        .filter_map(|(key, get, set)| {
            let (value, reference) = (get(weights), get(&REFERENCE_WEIGHTS));
            if value == reference {
                return None;
            }
            let mut restored = *weights;
            set(&mut restored, reference);
            design(machine, &restored)
                .is_ok()
                .then(|| (*key, value, reference, distance(value, reference)))
        })
        .max_by(|a, b| a.3.total_cmp(&b.3));
    match culprit {
        Some((key, value, reference, _)) => Err(LqrError::Weight {
            key,
            reason: format!(
                "{} puts the design out of range ({key} = {} gives one): {error}",
                show(value),
                show(reference)
            ),
        }),
        None => Err(LqrError::Riccati(error)),
    }
}

/// [`design_lqr`] without the search for the size at fault: the weights' own ranges are refused by
/// key, the rest of the solver's refusals are [`LqrError::Riccati`].
fn design(machine: &Machine, weights: &LqrWeights) -> Result<LqrDesign, LqrError> {
    let wa = weight_of("seat_accel_m_s2", weights.seat_accel_m_s2, true)?;
    let ws = weight_of("travel_m", weights.travel_m, true)?;
    let wd = weight_of("tire_deflection_m", weights.tire_deflection_m, true)?;
    let wu = weight_of("force_n", weights.force_n, false)?;
    let n0 = weights.road_cutoff_cycles_m;
    if !(n0.is_finite() && n0 >= 0.0) {
        return Err(LqrError::Weight {
            key: "road_cutoff_cycles_m",
            reason: format!("must be a number >= 0 cycles/m, found {}", show(n0)),
        });
    }
    let w0 = 2.0 * std::f64::consts::PI * n0 * machine.speed_m_s;
    let plant = Plant::new(machine, w0);
    let q = plant.c_a.transpose() * &plant.c_a * wa
        + plant.c_s.transpose() * &plant.c_s * ws
        + plant.c_d.transpose() * &plant.c_d * wd;
    let nx = plant.c_a.transpose() * &plant.d_a * wa;
    let r = plant.d_a.transpose() * &plant.d_a * wa + DMatrix::identity(4, 4) * wu;
    // At large weights the 4x4 inverse's determinant overflows: R is symmetric, so its inverse by
    // Cholesky then, which forms none.
    let r_inv = r
        .clone()
        .try_inverse()
        .filter(|i| i.iter().all(|x| x.is_finite()))
        .or_else(|| r.clone().cholesky().map(|c| c.inverse()))
        .ok_or_else(|| {
            LqrError::Riccati(RiccatiError::Weight {
                what: "r",
                reason: format!(
                    "R = D_a^T D_a / seat_accel_m_s2^2 + I / force_n^2 is not positive definite in f64 (the force's \
                 weight 1 / force_n^2 = {} beside the seat's term)",
                    show(wu)
                ),
            })
        })?;
    // Remove the cross term (module docs): A' = A - B R^-1 N^T, Q' = Q - N R^-1 N^T.
    let a_bar = &plant.a - &plant.b * &r_inv * nx.transpose();
    let q_bar = &q - &nx * &r_inv * nx.transpose();
    let q_bar = (&q_bar + q_bar.transpose()) * 0.5;
    let care = solve_care(&a_bar, &plant.b, &q_bar, &r).map_err(|e| match e {
        RiccatiError::NoStabilisingSolution { reason } if n0 == 0.0 => RiccatiError::NoStabilisingSolution {
            reason: format!(
                "{reason}; road_cutoff_cycles_m = 0 makes the road states pure integrators (the road's \
                 height under each wheel, a random walk), which the actuators cannot move and which never \
                 decay: give the road model a cut-off > 0 (the default {DEFAULT_ROAD_CUTOFF_CYCLES_M} \
                 cycles/m is ISO 8608's lowest spatial frequency)"
            ),
        },
        e => e,
    })?;
    let gain = &r_inv * (plant.b.transpose() * &care.p + nx.transpose());
    let nd = plant.n_dof;
    let coord = ["z", "th1", "th2", "z_fd", "z_fs", "z_sd", "z_ss"];
    let mut state_names: Vec<String> = (0..nd).map(|i| coord[i].to_string()).collect();
    state_names.extend((0..nd).map(|i| format!("{}'", coord[i])));
    state_names.extend(Wheel::ALL.map(|w| format!("h_{}", w.name())));
    Ok(LqrDesign {
        n_dof: nd,
        gain,
        passive_modes: modes_of(
            &plant.a.complex_eigenvalues().iter().copied().collect::<Vec<_>>(),
            Some(w0),
        ),
        closed_loop_modes: modes_of(&care.closed_loop_poles, Some(w0)),
        care,
        road_cutoff_rad_s: w0,
        state_names,
    })
}

impl LqrDesign {
    /// The controller of this design.
    pub fn controller(&self) -> Lqr {
        Lqr {
            n_dof: self.n_dof,
            gain: self.gain.clone(),
        }
    }

    /// The gains and the modes, as lines of text for a report.
    pub fn describe(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "LQR on the {}-DOF linear model with {} road states (cut-off w0 = {:.3} rad/s): relative residual {:.1e}, {} sign steps",
            self.n_dof, 4, self.road_cutoff_rad_s, self.care.relative_residual, self.care.iterations
        )];
        lines.push(format!(
            "gain K (u = -K x), N per unit state; states {}",
            self.state_names.join(" ")
        ));
        for (i, w) in Wheel::ALL.iter().enumerate() {
            let row: Vec<String> = (0..self.gain.ncols())
                .map(|j| format!("{:.3e}", self.gain[(i, j)]))
                .collect();
            lines.push(format!("  u_{}: {}", w.name(), row.join(" ")));
        }
        let show = |m: &LoopMode| {
            if m.pole.im == 0.0 {
                format!("real {:.2} 1/s{}", m.pole.re, if m.road { " (road)" } else { "" })
            } else {
                format!("{:.3} Hz zeta {:.3}", m.wn_rad_s / (2.0 * std::f64::consts::PI), m.zeta)
            }
        };
        lines.push(format!(
            "passive modes: {}",
            self.passive_modes.iter().map(show).collect::<Vec<_>>().join("; ")
        ));
        lines.push(format!(
            "closed-loop modes: {}",
            self.closed_loop_modes.iter().map(show).collect::<Vec<_>>().join("; ")
        ));
        lines
    }
}

/// The LQR law u = -K x on the sensed state x = (q, q', h) (module docs, *Sensing*).
#[derive(Debug, Clone)]
pub struct Lqr {
    n_dof: usize,
    gain: DMatrix<f64>,
}

impl Controller for Lqr {
    fn name(&self) -> &str {
        "lqr"
    }
    fn force_n(&mut self, s: &Sensed) -> [f64; 4] {
        let nd = self.n_dof;
        let x = |j: usize| {
            if j < nd {
                s.q[j]
            } else if j < 2 * nd {
                s.qd[j - nd]
            } else {
                s.road_m[j - 2 * nd]
            }
        };
        std::array::from_fn(|i| -(0..self.gain.ncols()).map(|j| self.gain[(i, j)] * x(j)).sum::<f64>())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn weights() -> LqrWeights {
        LqrWeights {
            seat_accel_m_s2: 1.0,
            travel_m: 0.05,
            tire_deflection_m: 0.01,
            force_n: 5e3,
            road_cutoff_cycles_m: DEFAULT_ROAD_CUTOFF_CYCLES_M,
        }
    }

    #[test]
    fn a_design_on_the_paper_machine_is_stable_and_checked() {
        let m = Machine::paper_mmt45();
        let d = design_lqr(&m, &weights()).unwrap();
        assert_eq!(d.gain.shape(), (4, 10));
        assert!(d.care.relative_residual < 1e-9);
        assert!(d.closed_loop_modes.iter().all(|p| p.pole.re < 0.0));
        // The road's poles stay where the road model puts them (the actuators cannot move the road).
        assert_eq!(
            d.closed_loop_modes.iter().filter(|p| p.road).count(),
            4,
            "{:?}",
            d.closed_loop_modes
        );
    }

    #[test]
    fn no_road_cutoff_has_no_stabilising_solution_and_says_why() {
        let m = Machine::paper_mmt45();
        let e = design_lqr(
            &m,
            &LqrWeights {
                road_cutoff_cycles_m: 0.0,
                ..weights()
            },
        )
        .unwrap_err();
        assert!(e.to_string().contains("road_cutoff_cycles_m = 0"), "{e}");
    }

    #[test]
    fn a_size_that_breaks_the_design_is_named() {
        let m = Machine::paper_mmt45();
        // Weights beyond f64 (1 / size^2 overflows or is 0), and sizes whose weights the Riccati
        // solver refuses (R lost in rounding beside the seat's term, at 1e150 N or 1e-100 m/s^2).
        for (key, size) in [
            ("force_n", 1e-300),
            ("force_n", 1e300),
            ("force_n", 1e150),
            ("seat_accel_m_s2", 1e-100),
            ("travel_m", 1e-300),
        ] {
            let mut w = weights();
            let (_, _, set) = WEIGHT_KEYS.iter().find(|(k, ..)| *k == key).unwrap();
            set(&mut w, size);
            match design_lqr(&m, &w) {
                Err(LqrError::Weight { key: k, reason }) => {
                    assert_eq!(k, key, "{key} = {size:e}: {reason}");
                    assert!(reason.contains(&show(size)), "{key} = {size:e}: {reason}");
                }
                other => panic!("{key} = {size:e}: {other:?}"),
            }
        }
    }

    #[test]
    fn sizes_out_of_range_are_refused_by_key() {
        let m = Machine::paper_mmt45();
        for (w, key) in [
            (
                LqrWeights {
                    travel_m: -1.0,
                    ..weights()
                },
                "travel_m",
            ),
            (
                LqrWeights {
                    force_n: f64::INFINITY,
                    ..weights()
                },
                "force_n",
            ),
            (
                LqrWeights {
                    road_cutoff_cycles_m: -0.1,
                    ..weights()
                },
                "road_cutoff_cycles_m",
            ),
        ] {
            match design_lqr(&m, &w) {
                Err(LqrError::Weight { key: k, .. }) => assert_eq!(k, key),
                other => panic!("{key}: {other:?}"),
            }
        }
    }
}
