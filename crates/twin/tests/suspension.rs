//! The twin with wheels through the ordinary API: `simulate` on a machine with an axle suspension gives
//! the general trace (the body, the tire under each wheel, the wheels); unilateral tires; the bump
//! stops. (The step limit of the wheel hop is tested with the paper's machine's in `twin.rs`.)

use ridecheck_machine::{AxleSuspension, InitialState, Machine, Terrain, TerrainSpec, Track, Wheel};
use ridecheck_twin::{TireModel, TwinConfig, TwinRun, simulate};

use crate::axle::{AXLE, with_suspension};

fn paper_bump(m: &Machine, height_m: f64) -> Terrain {
    TerrainSpec::paper_bump(height_m, Track::Right).resolve(m).unwrap()
}

fn lowest(run: &TwinRun, wheel: usize) -> f64 {
    run.trace
        .tire_force_n
        .iter()
        .map(|f| f[wheel])
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn simulate_runs_the_wheels_of_a_machine_with_a_suspension() {
    let m = with_suspension(AXLE);
    let terrain = paper_bump(&m, 0.05);
    let config = TwinConfig::default();
    let run = simulate(&m, &terrain, InitialState::PAPER_FIG2, 0.5, &config).unwrap();
    let t = &run.trace;
    assert!(t.is_consistent() && t.has_wheels() && t.wheels.len() == t.len());
    assert_eq!(run.scene.wheels_m.len(), t.len());
    assert_eq!(t.static_load_n, m.tire_static_loads_n());
    for k in 0..t.len() {
        let w = &t.wheels[k];
        for i in 0..4 {
            // The deflection is the wheel's height above its static position minus the road's.
            assert_eq!(t.deflection_m[k][i], w.z_m[i] - t.road_m[k][i]);
            assert_eq!(run.scene.tire_points_m[k][i][2], t.road_m[k][i]);
        }
    }
    // At t = 0 the wheels are at rest in their static position, the body moves.
    assert_eq!(t.wheels[0].z_m, [0.0; 4]);
    assert_eq!(t.qd[0], InitialState::PAPER_FIG2.qd);
    // The wheels' z'' is the central difference of z' (as q'').
    let k = t.len() / 2;
    let dt = config.dt_s;
    let central = (t.wheels[k + 1].zd_m_s[0] - t.wheels[k - 1].zd_m_s[0]) / (2.0 * dt);
    assert_eq!(t.wheels[k].zdd_m_s2[0], central);
    // The field error is recorded along the wheel paths, the crests over every step.
    assert!(run.field_error.max_height_error_m.is_finite());
    assert!(run.crests.q[0].max.value >= t.q_series(0).iter().cloned().fold(f64::MIN, f64::max));
}

fn unilateral() -> TwinConfig {
    TwinConfig {
        tires: TireModel::Unilateral,
        ..TwinConfig::default()
    }
}

#[test]
fn a_unilateral_tire_never_pulls_and_its_wheel_leaves_the_road() {
    let m = with_suspension(AXLE);
    // The paper's 0.2 m bump under the right wheels at 20 km/h.
    let terrain = paper_bump(&m, 0.2);
    let fr = Wheel::FrontRight.index();
    let linear = simulate(&m, &terrain, InitialState::REST, 1.5, &TwinConfig::default()).unwrap();
    let lowest_linear = lowest(&linear, fr);
    assert!(lowest_linear < 0.0, "the linear tire should pull: {lowest_linear} N");
    let uni = simulate(&m, &terrain, InitialState::REST, 1.5, &unilateral()).unwrap();
    let least = (0..4).map(|i| lowest(&uni, i)).fold(f64::INFINITY, f64::min);
    assert!(least >= 0.0, "a unilateral tire pulled: {least} N");
    // Airborne: no force, and the wheel above the height where its unloaded tire just touches
    // (z_w - h > static load / k).
    let unloaded_m = m.tire_static_load_n(Wheel::FrontRight) / m.k_n_m;
    let airborne: Vec<usize> = (0..uni.trace.len())
        .filter(|&k| uni.trace.tire_force_n[k][fr] == 0.0)
        .collect();
    assert!(!airborne.is_empty(), "the front-right wheel never lifted");
    let highest = airborne
        .iter()
        .map(|&k| uni.trace.deflection_m[k][fr])
        .fold(f64::MIN, f64::max);
    eprintln!(
        "linear lowest {lowest_linear} N; airborne {} samples, highest clearance {} m above touching",
        airborne.len(),
        highest - unloaded_m
    );
    assert!(highest > unloaded_m, "airborne but never off the road: {highest} m");
    // It lands again: loaded after the flight.
    let last = *airborne.last().unwrap();
    assert!(uni.trace.tire_force_n[uni.trace.len() - 1][fr] > 0.0 && last + 1 < uni.trace.len());
}

fn largest_travel(run: &TwinRun) -> f64 {
    run.trace
        .wheels
        .iter()
        .flat_map(|w| w.travel_m)
        .fold(0.0f64, |a, s| a.max(s.abs()))
}

/// How far the twin's travel may pass a stop, m: rapier's limit row acts only once the joint is
/// past the limit at the start of a substep, so the joint may overrun by at most the closing speed
/// times one substep h (1.7 m/s x 2.5e-5 s = 4.2e-5 m in this run); measured 2.5e-6 m.
const STOP_OVERSHOOT_M: f64 = 5e-5;

/// Largest ratio of the travel rate after a stop's hit to the one before: rapier's limit row
/// stops the relative motion (velocity level, no restitution); what is left is the spring and the
/// position correction parting the two bodies in the next step (measured 0.08, closing at 1.6 m/s).
const MAX_STOP_RESTITUTION: f64 = 0.2;

#[test]
fn the_bump_stops_hold_the_travel_and_do_nothing_far_from_them() {
    let m = with_suspension(AXLE);
    let free = with_suspension(AxleSuspension { travel_m: None, ..AXLE });
    let config = TwinConfig::default();
    // A heave of 3 m/s: the free suspension travels far past 0.15 m.
    let hard = InitialState {
        q: [0.0; 3],
        qd: [-3.0, 0.0, 0.0],
        ..InitialState::REST
    };
    let unstopped = simulate(&free, &Terrain::Flat, hard, 1.0, &config).unwrap();
    let stopped = simulate(&m, &Terrain::Flat, hard, 1.0, &config).unwrap();
    let travel = AXLE.travel_m.unwrap();
    eprintln!(
        "largest travel: free {} m, with stops {} m (clearance {travel} m)",
        largest_travel(&unstopped),
        largest_travel(&stopped)
    );
    assert!(largest_travel(&unstopped) > 1.3 * travel);
    // The stop is inelastic: the travel rate at the first sample after the hit against the one
    // before it (the corner and the wheel then move together until the spring parts them).
    let w = &stopped.trace.wheels;
    let hit = (0..w.len()).find(|&k| w[k].travel_m[0] <= -travel).unwrap();
    let rate = |k: usize| (w[k + 1].travel_m[0] - w[k - 1].travel_m[0]) / (2.0 * config.dt_s);
    let restitution = -rate(hit + 1) / rate(hit - 1);
    eprintln!("closing rate {} m/s, restitution {restitution}", rate(hit - 1));
    assert!((0.0..MAX_STOP_RESTITUTION).contains(&restitution), "{restitution}");
    assert!(largest_travel(&stopped) <= travel + STOP_OVERSHOOT_M);
    // Far from the stops the limits change nothing, to the last bit.
    let gentle = simulate(&m, &paper_bump(&m, 0.02), InitialState::PAPER_FIG2, 1.0, &config).unwrap();
    assert!(largest_travel(&gentle) < 0.5 * travel);
    let gentle_free = simulate(&free, &paper_bump(&m, 0.02), InitialState::PAPER_FIG2, 1.0, &config).unwrap();
    assert_eq!(gentle.trace, gentle_free.trace);
}
