//! The analytic model's speed, one module per question: `response` (the exact response of the
//! paper's machine, 10 s at 1e-4 s, free and over the bump), `random_road` (60 s of a random
//! two-track road at 1e-4 s, every sample kept), `frequency` (transfer functions and PSDs at 2,000
//! frequencies), `wheeled` (the 7-DOF plant), `lqr` (the LQR design of both machines).
//!
//! Each bench's id names its run; the throughput column (`item/s`) counts output samples (or
//! frequencies) per second. The allocation columns (divan's `AllocProfiler`) count the bytes each
//! run allocates: a machine-independent figure of the trace's memory.
//!
//! `cargo bench --bench model` (a filter selects a module: `-- random_road`).

mod frequency;
mod lqr;
mod random_road;
mod response;
mod wheeled;

/// Counts every allocation of the timed runs (a thin layer over the system allocator).
#[global_allocator]
static ALLOC: divan::AllocProfiler = divan::AllocProfiler::system();

/// Output step of every time-domain bench, s.
const DT_S: f64 = 1e-4;

fn main() {
    divan::main();
}
