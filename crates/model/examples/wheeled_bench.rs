//! Times the 7-DOF model (groundwork) of the paper's machine on a test suspension (m_u 150 kg,
//! k_s 1.5e5 N/m, c_s 8e3 N s/m per wheel): the exact response of 1e5 samples at 1e-4 s to a
//! two-track sinusoidal road (passive, and with actuator forces), the discretization (the 26x26
//! exponential), and the modes; prints the modal table. Goal: the response under 20 ms.
//!
//! Also timed, to show where the time goes: the stepping on precomputed road inputs (without the
//! road's eight sines and cosines per sample) and the memory of a fresh full trace alone (allocate,
//! fill, drop: 336 bytes per sample, whose first touch costs page faults).
//!
//! Then the path `validate` takes: the ordinary API on the suspended machine
//! (`try_response_with_inputs_every`: the discretization and a fresh general `Trace` with its
//! wheels, 392 bytes per sample), keeping every sample and every 10th, and the memory of such a
//! fresh trace alone. On a fresh trace the first touch of its pages costs more than the model: 39 MB
//! of a fresh general trace took ~40 ms to allocate, fill and drop (4 KiB page faults) against
//! ~4 ms with transparent huge pages for glibc's allocations (`GLIBC_TUNABLES=glibc.malloc.hugetlb=1`
//! in the environment, glibc >= 2.35, THP in `madvise` mode): every = 1 then took ~26 ms instead of
//! ~66 ms (measured on two shared cores).
//!
//! Run by hand: `cargo run --release -p ridecheck-model --example wheeled_bench`.

use std::f64::consts::TAU;
use std::hint::black_box;

use ridecheck_machine::{AxleSuspension, InitialState, Machine, Suspension, Trace, WheelSample};
use ridecheck_model::{
    Variant,
    modes::{ModeLabel, WheeledDampedMode, WheeledMode, wheeled_modes},
    plant::WheeledMatrices,
    response::{RoadInputs, WheeledState, WheeledStepper, try_response_with_inputs_every},
};

/// Timed runs per case; the median is reported.
const RUNS: usize = 11;
/// Samples per response.
const SAMPLES: usize = 100_000;
/// Step, s.
const DT_S: f64 = 1e-4;
/// The goal per response, ms.
const GOAL_MS: f64 = 20.0;

mod timing;

/// [`timing::median_ms`] over [`RUNS`] runs.
fn median_ms<T>(f: impl FnMut() -> T) -> (f64, f64) {
    timing::median_ms(RUNS, f)
}

fn label(l: ModeLabel) -> String {
    match l {
        ModeLabel::Body(c) => format!("body {}", c.name()),
        ModeLabel::Hop(p) => format!("hop {}", p.name()),
    }
}

fn row(u: &WheeledMode, d: &WheeledDampedMode) {
    let shape: Vec<String> = u.shape.iter().map(|x| format!("{x:+.2e}")).collect();
    println!(
        "  {:<12} {:7.3} Hz  {:7.3} Hz  zeta {:.3}  body KE {:.3}  phi = [{}]",
        label(u.label),
        u.frequency_hz(),
        d.frequency_hz(),
        d.zeta,
        u.body_share,
        shape.join(" ")
    );
}

fn main() {
    let machine = Machine::paper_mmt45();
    let axle = AxleSuspension {
        m_u_kg: 150.0,
        k_s_n_m: 1.5e5,
        c_s_n_s_m: 8e3,
        travel_m: None,
    };
    let suspension = Suspension {
        front: axle,
        rear: axle,
    };
    let matrices = WheeledMatrices::new(&machine, &suspension);
    let modes = wheeled_modes(&matrices).expect("the test suspension oscillates");
    println!(
        "7-DOF modes of {} (m_u 150 kg, k_s 1.5e5 N/m, c_s 8e3 N s/m):",
        machine.name
    );
    println!("  mode         undamped f   damped f_n");
    for (u, d) in modes.body.iter().zip(&modes.damped_body) {
        row(u, d);
    }
    for (u, d) in modes.hop.iter().zip(&modes.damped_hop) {
        row(u, d);
    }
    println!("  (phi: z, th1, th2, z_fd, z_fs, z_sd, z_ss, mass-normalized)");

    // Two tracks of 2 Hz and 3 Hz sinusoids, the rear delayed by the wheelbase.
    let delay_s = machine.wheelbase_m() / machine.speed_m_s;
    let road = move |t: f64| -> RoadInputs {
        let track = |f: f64, t: f64| (0.02 * (TAU * f * t).sin(), 0.02 * TAU * f * (TAU * f * t).cos());
        let (r, rd) = track(2.0, t);
        let (l, ld) = track(3.0, t);
        let (rr, rrd) = track(2.0, t - delay_s);
        let (rl, rld) = track(3.0, t - delay_s);
        ([r, l, rr, rl], [rd, ld, rrd, rld])
    };
    let actuator = |t: f64| [500.0 * (TAU * 1.5 * t).sin(), 0.0, 0.0, -300.0];
    let steps = SAMPLES - 1;
    println!("\n{SAMPLES} samples at {DT_S} s, {RUNS} runs: median (fastest) ms; goal < {GOAL_MS} ms");
    let (median, fastest) = median_ms(|| {
        WheeledStepper::try_new(&machine, &matrices, DT_S)
            .expect("the step's exponential is in range")
            .hold
            .dt_s
    });
    println!("  discretization (26x26 exp)  {median:8.3} ({fastest:8.3}) ms");
    let stepper = WheeledStepper::try_new(&machine, &matrices, DT_S).expect("in range");
    // The machine with its suspension: the general Trace's static loads count the wheels.
    let suspended = Machine {
        suspension: Some(suspension),
        ..machine.clone()
    };
    let (median, fastest) = median_ms(|| {
        let trace = stepper.run_trace_every(&suspended, &road, None, WheeledState::REST, steps, 1);
        trace.q[steps][0]
    });
    let verdict = |m: f64| if m < GOAL_MS { "ok" } else { "SLOWER THAN GOAL" };
    println!(
        "  response, passive (fresh)   {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/sample  {}",
        median * 1e6 / SAMPLES as f64,
        verdict(median)
    );
    let mut trace = Trace::default();
    let (median, fastest) = median_ms(|| {
        stepper.run_trace_into(&mut trace, &suspended, &road, None, WheeledState::REST, steps, 1);
        trace.q[steps][0]
    });
    println!(
        "  response, passive (reused)  {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/sample  {}",
        median * 1e6 / SAMPLES as f64,
        verdict(median)
    );
    // The road's 8 sines and cosines per sample precomputed: the stepping alone.
    let table: Vec<RoadInputs> = (0..SAMPLES).map(|n| road(n as f64 * DT_S)).collect();
    let precomputed = |t: f64| table[(t / DT_S).round() as usize];
    let (median, fastest) = median_ms(|| {
        stepper.run_trace_into(&mut trace, &suspended, &precomputed, None, WheeledState::REST, steps, 1);
        trace.q[steps][0]
    });
    println!(
        "  stepping alone (reused)     {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/sample  {}",
        median * 1e6 / SAMPLES as f64,
        verdict(median)
    );
    let (median, fastest) = median_ms(|| {
        stepper.run_trace_into(
            &mut trace,
            &suspended,
            &road,
            Some(&actuator),
            WheeledState::REST,
            steps,
            1,
        );
        trace.q[steps][0]
    });
    println!(
        "  response, with actuators    {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/sample  {}",
        median * 1e6 / SAMPLES as f64,
        verdict(median)
    );
    // The ordinary API, as validate calls it: discretization + a fresh general Trace.
    for every in [1, 10] {
        let (median, fastest) = median_ms(|| {
            let trace = try_response_with_inputs_every(
                &suspended,
                Variant::Derived,
                &road,
                InitialState::REST,
                steps,
                DT_S,
                every,
            )
            .expect("in range");
            trace.q[trace.len() - 1][0]
        });
        println!(
            "  ordinary API, every {every:<2} (fresh Trace) {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/step  {}",
            median * 1e6 / SAMPLES as f64,
            verdict(median)
        );
    }
    let mut general = Trace::default();
    let (median, fastest) = median_ms(|| {
        stepper.run_trace_into(&mut general, &suspended, &road, None, WheeledState::REST, steps, 1);
        general.q[steps][0]
    });
    println!(
        "  general Trace (reused)      {median:8.3} ({fastest:8.3}) ms  {:6.1} ns/sample  {}",
        median * 1e6 / SAMPLES as f64,
        verdict(median)
    );
    let (median, fastest) = median_ms(|| {
        let trace = Trace {
            t_s: vec![1.0; SAMPLES],
            q: vec![[1.0; 3]; SAMPLES],
            qd: vec![[1.0; 3]; SAMPLES],
            qdd: vec![[1.0; 3]; SAMPLES],
            road_m: vec![[1.0; 4]; SAMPLES],
            deflection_m: vec![[1.0; 4]; SAMPLES],
            tire_force_n: vec![[1.0; 4]; SAMPLES],
            seat_accel_m_s2: vec![[1.0; 3]; SAMPLES],
            static_load_n: [1.0; 4],
            wheels: vec![
                WheelSample {
                    z_m: [1.0; 4],
                    ..WheelSample::default()
                };
                SAMPLES
            ],
        };
        black_box(&trace);
        trace.q[steps][0]
    });
    println!("  fresh general Trace memory  {median:8.3} ({fastest:8.3}) ms  (allocate, fill, drop)");
    let (median, fastest) = median_ms(|| wheeled_modes(&matrices).expect("oscillates").body[0].p_rad_s);
    println!("  modes (undamped + damped)   {median:8.3} ({fastest:8.3}) ms");
}
