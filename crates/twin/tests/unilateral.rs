//! Unilateral tires: a tire pushes only. On the paper's 0.2 m bump under the front-right
//! wheel (k = 25e5 N/m, c = 800 N s/m) the linear tire would pull the ground (its total force goes
//! below zero: the wheel would leave the road); the unilateral tire carries no force instead, and
//! takes load again on contact. While every tire stays loaded the two models are the same, on the
//! paper's machine and on the one with an axle suspension.

use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Track, Wheel};
use ridecheck_twin::world::Twin;
use ridecheck_twin::{TireModel, TwinConfig, simulate};

use crate::machine_files::{MACHINE_FILES, machine_file};

fn paper_bump(m: &Machine, height_m: f64) -> Terrain {
    TerrainSpec::paper_bump(height_m, Track::Right).resolve(m).unwrap()
}

fn unilateral() -> TwinConfig {
    TwinConfig {
        tires: TireModel::Unilateral,
        ..TwinConfig::default()
    }
}

#[test]
fn linear_tire_pulls_on_the_paper_bump_and_unilateral_never_does() {
    let m = Machine::paper_mmt45();
    let terrain = paper_bump(&m, 0.2);
    let fr = Wheel::FrontRight.index();
    let linear = simulate(&m, &terrain, InitialState::REST, 2.0, &TwinConfig::default()).unwrap();
    let lowest_linear = linear
        .trace
        .tire_force_n
        .iter()
        .map(|f| f[fr])
        .fold(f64::INFINITY, f64::min);
    assert!(
        lowest_linear < 0.0,
        "the linear front-right tire should pull: {lowest_linear} N"
    );
    let uni = simulate(&m, &terrain, InitialState::REST, 2.0, &unilateral()).unwrap();
    let lowest = uni
        .trace
        .tire_force_n
        .iter()
        .flatten()
        .fold(f64::INFINITY, |a, &f| a.min(f));
    assert!(lowest >= 0.0, "a unilateral tire pulled: {lowest} N");
    // The wheel really leaves the road (zero force for a while: off in a step means its predicted
    // force static - k delta - c delta' was negative, extended beyond its static compression or
    // rebounding faster than its damper allows), then takes load again.
    let airborne: Vec<usize> = (0..uni.trace.len())
        .filter(|&k| uni.trace.tire_force_n[k][fr] == 0.0)
        .collect();
    assert!(!airborne.is_empty(), "the front-right wheel never lifted");
    let lifted = airborne[0];
    let static_fr = m.static_load_n(Wheel::FrontRight);
    let most_extended = airborne
        .iter()
        .map(|&k| uni.trace.deflection_m[k][fr])
        .fold(0.0f64, f64::max);
    assert!(
        most_extended > static_fr / m.k_n_m,
        "airborne but never extended: {most_extended} m"
    );
    let relanded = (lifted..uni.trace.len()).find(|&k| uni.trace.tire_force_n[k][fr] > 0.0);
    assert!(relanded.is_some(), "the front-right wheel never landed again");
    println!(
        "linear lowest front-right force {lowest_linear:.0} N; unilateral: lifts at {:.4} s, lands at {:.4} s, up to {:.3} m",
        uni.trace.t_s[lifted],
        uni.trace.t_s[relanded.unwrap()],
        most_extended
    );
    // With every wheel off the road the machine is in free flight: z'' = -g (samples whose
    // neighbours are airborne too, so that q'' by central differences sees no contact). The angle
    // accelerations need not vanish: a constant angular velocity changes th1', th2' at large angles.
    let flying = |k: usize| uni.trace.tire_force_n[k].iter().all(|&f| f == 0.0);
    let mut flight_samples = 0;
    const FREE_FLIGHT_M_S2: f64 = 1e-6;
    for k in 1..uni.trace.len() - 1 {
        if flying(k - 1) && flying(k) && flying(k + 1) {
            flight_samples += 1;
            let a = uni.trace.qdd[k];
            assert!(
                (a[0] + m.g_m_s2).abs() < FREE_FLIGHT_M_S2,
                "t {}: z'' = {}",
                uni.trace.t_s[k],
                a[0]
            );
        }
    }
    assert!(flight_samples > 100, "free flight samples: {flight_samples}");
    // It changes the motion: the unilateral twin differs from the linear one.
    let roll_diff = linear
        .trace
        .q
        .iter()
        .zip(&uni.trace.q)
        .fold(0.0f64, |a, (x, y)| a.max((x[2] - y[2]).abs()));
    const VISIBLE_ROLL_RAD: f64 = 1e-4;
    assert!(roll_diff > VISIBLE_ROLL_RAD, "roll difference {roll_diff}");
}

/// The machine files, the paper's and the one with an axle suspension: each behaviour below holds
/// on both, the tires joined to the chassis corners or to the wheels.
fn machine_files() -> [Machine; 2] {
    MACHINE_FILES.map(machine_file)
}

#[test]
fn the_joint_never_pulls_either() {
    // The impulse rapier applied, not only the recorded law, stays >= 0, on both machines.
    for m in machine_files() {
        let terrain = paper_bump(&m, 0.2);
        let mut twin = Twin::new(&m, &terrain, InitialState::REST, 1.0, &unilateral()).unwrap();
        let mut lowest = f64::INFINITY;
        for _ in 0..twin.n_steps() {
            twin.step();
            lowest = twin.joint_forces_n().iter().fold(lowest, |a, &f| a.min(f));
        }
        assert!(
            lowest >= 0.0,
            "wheels {}: a joint pulled: {lowest} N",
            twin.has_wheels()
        );
    }
}

#[test]
fn unilateral_equals_linear_while_every_tire_is_loaded() {
    // Bumps under which the dynamic forces stay below the static loads: 2 mm on the paper's stiff
    // machine from rest (a 2 cm one already lifts its front-right wheel), 2 cm on the suspended one
    // from the velocities of Fig. 2.
    let cases = [(0.002, InitialState::REST, 2.0), (0.02, InitialState::PAPER_FIG2, 1.0)];
    for (m, (bump_m, initial, duration_s)) in machine_files().into_iter().zip(cases) {
        let terrain = paper_bump(&m, bump_m);
        let linear = simulate(&m, &terrain, initial, duration_s, &TwinConfig::default()).unwrap();
        let lowest = linear
            .trace
            .tire_force_n
            .iter()
            .flatten()
            .fold(f64::INFINITY, |a, &f| a.min(f));
        let wheels = m.suspension.is_some();
        assert!(
            lowest > 0.0,
            "wheels {wheels}: precondition: every tire loaded, lowest {lowest} N"
        );
        let uni = simulate(&m, &terrain, initial, duration_s, &unilateral()).unwrap();
        if let Some(k) = (0..linear.trace.len()).find(|&k| linear.trace.q[k] != uni.trace.q[k]) {
            panic!(
                "wheels {wheels}: differ at t = {}: {:?} vs {:?}",
                linear.trace.t_s[k], linear.trace.q[k], uni.trace.q[k]
            );
        }
        assert!(uni.trace == linear.trace, "wheels {wheels}: the traces differ");
    }
}
