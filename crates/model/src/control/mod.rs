//! Control on the linear plant: the LQR of either machine with its road states ([`design_lqr`],
//! [`Lqr`]) and the stabilising solution of the continuous-time algebraic Riccati equation it is
//! designed with ([`solve_care`]).

mod lqr;
mod riccati;

pub use lqr::{
    DEFAULT_ROAD_CUTOFF_CYCLES_M, LoopMode, Lqr, LqrDesign, LqrError, LqrWeights, REFERENCE_WEIGHTS, design_lqr,
};
pub use riccati::{
    Care, MAX_RELATIVE_RESIDUAL, MAX_SIGN_ITERATIONS, MIN_R_CONDITION, RiccatiError, SIGN_TOLERANCE, solve_care,
};
