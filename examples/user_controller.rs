//! A controller of your own, plugged into both models: implement `ridecheck_control::Controller`
//! and hand it to the closed-loop entry points of the linear model and of the twin.
//!
//! `cargo run --release --example user_controller`
//!
//! The law here is a hybrid of skyhook and groundhook (Ahmadian & Pare, "A quarter-car experimental
//! analysis of alternative semiactive control methods", J. Intelligent Material Systems and
//! Structures 11, 2000, 604-612): `u_i = -alpha c v_corner,i + (1 - alpha) c v_wheel,i`, which
//! trades the body's comfort (alpha = 1, skyhook) against the wheel's grip (alpha = 0,
//! groundhook). It runs on the axle-suspension machine over a class C road at 20 km/h, through an
//! actuator limited to 10 kN with a 5 ms lag at 1 kHz, on the linear model and on the twin with
//! unilateral tires, and prints the seat's vertical RMS acceleration, the tires' dynamic load and
//! the actuators' mean power beside the passive machine's.
//!
//! The scenario (machine, road, run, checks) is built in Rust and validated first through the
//! library's entry point (`ridecheck_validate::entry::run`): the passive machine's twin against its
//! linear model on this road, as `validate` would run a scenario file. Its placed road is the one
//! the closed loops then drive over.

use std::path::Path;

use ridecheck_control::{ActuatorChannel, Controller, Passive, Sensed};
use ridecheck_machine::{InitialState, Machine, RandomRoad, RoadClass, TerrainSpec, Trace};
use ridecheck_record::{Focus, Quantity};
use ridecheck_twin::{TireModel, TwinConfig};
use ridecheck_validate::entry::{self, Assumptions, Request, Scenarios};
use ridecheck_validate::scenario::ScenarioBuilder;

/// The hybrid law (module docs).
struct Hybrid {
    /// Share of skyhook, 0..1.
    alpha: f64,
    /// Damper, N s/m.
    c_n_s_m: f64,
}

impl Controller for Hybrid {
    fn name(&self) -> &str {
        "hybrid"
    }
    fn force_n(&mut self, s: &Sensed) -> [f64; 4] {
        std::array::from_fn(|i| {
            self.c_n_s_m * (-self.alpha * s.corner_vz_m_s[i] + (1.0 - self.alpha) * s.wheel_vz_m_s[i])
        })
    }
}

/// RMS of the seat's vertical acceleration, the largest RMS dynamic tire load over its static load,
/// and the actuators' mean power (summed), over the samples from `i0`.
fn summary(trace: &Trace, force_n: &[[f64; 4]], rate_m_s: &[[f64; 4]], i0: usize) -> (f64, f64, f64) {
    let n = trace.len() - i0;
    let rms = |f: &dyn Fn(usize) -> f64| ((i0..trace.len()).map(|i| f(i).powi(2)).sum::<f64>() / n as f64).sqrt();
    let seat = rms(&|i| trace.seat_accel_m_s2[i][2]);
    let dlc = (0..4)
        .map(|w| rms(&|i| trace.tire_force_n[i][w] / trace.static_load_n[w] - 1.0))
        .fold(0.0, f64::max);
    let power = (i0..trace.len())
        .map(|i| (0..4).map(|w| force_n[i][w] * rate_m_s[i][w]).sum::<f64>())
        .sum::<f64>()
        / n as f64;
    (seat, dlc, power)
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let machine_file = root.join("validation/machines/mmt45-axle-suspension.toml");
    let machine = Machine::load(&machine_file).expect("machine file");
    let (duration_s, dt_s, control_dt_s) = (20.0, 1e-3, 1e-3);
    // An ISO 8608 class C road, 2 km, its band cut at 8 cycles/m (the default seed and tracks).
    let road = RandomRoad {
        band_cycles_m: (RandomRoad::of_class(RoadClass::C).band_cycles_m.0, 8.0),
        length_m: Some(2000.0),
        ..RandomRoad::of_class(RoadClass::C)
    };
    let scenario = ScenarioBuilder::new("user-controller-road", machine.clone())
        .machine_file(&machine_file)
        .describe(
            "axle suspension, passive, on a class C road at 20 km/h",
            "ISO 8608; eq. (6)",
        )
        .road(TerrainSpec::Random(road))
        .duration_s(duration_s)
        .dt_s(dt_s)
        .output_dt_s(4.0 * dt_s)
        .focus(Focus::Accel)
        .outputs([Quantity::RmsAccel])
        .relative(
            Quantity::MaxErrorOverPeak,
            0.02,
            "as axle-road-class-c.toml: both models over the same sampled road",
        )
        .relative(Quantity::NrmsError, 0.05, "as axle-road-class-c.toml")
        .build()
        .expect("a scenario the loader's rules accept");
    let terrain = scenario.cases[0].terrain.clone();
    let out_dir = std::env::temp_dir().join(format!("ridecheck-user-controller-{}", std::process::id()));
    let request = Request {
        assumptions: Assumptions::Skip,
        out_dir: out_dir.clone(),
        record: false,
        ..Request::new(Scenarios::Built(vec![scenario]))
    };
    let finished = entry::run(&request, &|_, _, _| {}, &|note| eprintln!("{note}")).expect("the validation runs");
    let _ = std::fs::remove_dir_all(&out_dir);
    println!(
        "passive twin against the linear model: {}\n",
        finished.outcome.verdict(false)
    );
    let config = TwinConfig {
        dt_s,
        sample_every: 4,
        tires: TireModel::Unilateral,
        ..TwinConfig::default()
    };
    // The first 5 s hold the start from rest; the statistics are over the rest of the run.
    let i0 = (5.0 / (dt_s * 4.0)) as usize;
    println!("law      model       seat z'' RMS m/s^2   DLC RMS   power W");
    // (name, share of skyhook); None: the passive machine.
    let laws = [
        ("passive", None),
        ("sky", Some(1.0)),
        ("hybrid", Some(0.5)),
        ("ground", Some(0.0)),
    ];
    let make = |alpha: Option<f64>| -> Box<dyn Controller> {
        match alpha {
            Some(alpha) => Box::new(Hybrid { alpha, c_n_s_m: 1.5e4 }),
            None => Box::new(Passive),
        }
    };
    for &(name, alpha) in &laws {
        let mut model_law = ActuatorChannel::new(make(alpha), 1e4, 5e-3, control_dt_s).expect("actuator");
        let (trace, act) = ridecheck_model::try_closed_loop_response_every(
            &machine,
            &terrain,
            &mut model_law,
            control_dt_s,
            InitialState::default(),
            duration_s,
            dt_s,
            4,
        )
        .expect("the linear model's closed loop");
        let (seat, dlc, power) = summary(&trace, &act.force_n, &act.extension_rate_m_s, i0);
        println!("{name:<8} linear      {seat:>10.4}          {dlc:>8.4}  {power:>8.1}");
        let mut twin_law = ActuatorChannel::new(make(alpha), 1e4, 5e-3, control_dt_s).expect("actuator");
        let (run, act) = ridecheck_twin::simulate_closed_loop(
            &machine,
            &terrain,
            InitialState::default(),
            duration_s,
            &config,
            &mut twin_law,
            control_dt_s,
        )
        .expect("the twin's closed loop");
        let (seat, dlc, power) = summary(&run.trace, &act.force_n, &act.extension_rate_m_s, i0);
        println!("{name:<8} unilateral  {seat:>10.4}          {dlc:>8.4}  {power:>8.1}");
    }
}
