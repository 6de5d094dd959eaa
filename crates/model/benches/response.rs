//! Times the exact response (eq. 6 discretized by [`ridecheck_model::response::ExactStepper`]) of the paper's
//! machine: 10 s at a 1e-4 s output step (100,001 samples), free (Fig. 2 initial velocities) and on
//! the section-4 bump z = 0.2 sin(11 t) under the front-right wheel. Goal: under 10 ms per response.
//!
//! Run: `cargo bench -p ridecheck-model --bench response` (the bench profile inherits release).

use std::hint::black_box;
use std::time::Instant;

use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Trace, Track};
use ridecheck_model::{
    Matrices, Variant, response,
    response::{ExactStepper, output_steps, road_inputs},
};

/// Timed runs per case; the median is reported.
const RUNS: usize = 21;
/// Simulated duration, s.
const DURATION_S: f64 = 10.0;
/// Output step, s.
const DT_S: f64 = 1e-4;
/// The goal per response, ms.
const GOAL_MS: f64 = 10.0;

/// (median, fastest) of the timed runs, ms, and the sample count. The fastest run is the one least
/// disturbed by other processes on a shared machine.
fn median_ms(mut f: impl FnMut() -> usize) -> ((f64, f64), usize) {
    let mut samples = 0;
    // One untimed run to fault in memory.
    black_box(f());
    let mut times: Vec<f64> = (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            samples = black_box(f());
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    times.sort_by(f64::total_cmp);
    ((times[RUNS / 2], times[0]), samples)
}

fn main() {
    let machine = Machine::paper_mmt45();
    let bump = TerrainSpec::paper_bump(0.2, Track::Right)
        .resolve(&machine)
        .expect("the paper's machine moves");
    let cases: [(&str, Terrain, InitialState); 2] = [
        ("free (Fig. 2)", Terrain::Flat, InitialState::PAPER_FIG2),
        ("bump front-right (sec. 4)", bump, InitialState::REST),
    ];
    println!("exact response, {DURATION_S} s at dt = {DT_S} s, {RUNS} runs: median (fastest) ms; goal < {GOAL_MS} ms");
    // The floor set by the output alone: allocating, filling and dropping a fresh trace of this
    // length (~20.0 MB), with no physics.
    let samples = output_steps(DURATION_S, DT_S) + 1;
    let ((median, fastest), _) = median_ms(|| {
        let mut trace = Trace::with_capacity(&machine, samples);
        for i in 0..samples {
            let x = i as f64;
            trace.t_s.push(x);
            trace.q.push([x; 3]);
            trace.qd.push([x; 3]);
            trace.qdd.push([x; 3]);
            trace.road_m.push([x; 4]);
            trace.deflection_m.push([x; 4]);
            trace.tire_force_n.push([x; 4]);
            trace.seat_accel_m_s2.push([x; 3]);
        }
        black_box(&trace);
        trace.len()
    });
    println!("  fresh trace memory only (allocate, fill, drop): {median:7.3} ({fastest:7.3}) ms");
    for variant in Variant::ALL {
        for (name, terrain, initial) in &cases {
            let ((median, fastest), samples) =
                median_ms(|| response(&machine, variant, terrain, *initial, DURATION_S, DT_S).len());
            let verdict = if median < GOAL_MS { "ok" } else { "SLOWER THAN GOAL" };
            println!(
                "  {:<12} {name:<27} response()        {samples} samples  {median:7.3} ({fastest:7.3}) ms  \
                 {:6.1} ns/sample  {verdict}",
                variant.name(),
                median * 1e6 / samples as f64
            );
            // The same with the discretization and the trace buffers reused: the per-sample cost
            // without the first touch of ~17.6 MB of fresh trace memory.
            let stepper = ExactStepper::new(&machine, &Matrices::new(&machine, variant), DT_S);
            let inputs = road_inputs(&machine, terrain);
            let steps = output_steps(DURATION_S, DT_S);
            let mut trace = Trace::default();
            let ((median, fastest), samples) = median_ms(|| {
                stepper.run_into(&mut trace, &inputs, *initial, steps);
                trace.len()
            });
            println!(
                "  {:<12} {name:<27} run_into (reused) {samples} samples  {median:7.3} ({fastest:7.3}) ms  \
                 {:6.1} ns/sample",
                variant.name(),
                median * 1e6 / samples as f64
            );
        }
    }
}
