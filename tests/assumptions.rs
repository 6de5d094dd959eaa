//! Assumption checks: each check that can fail is shown holding in one case and violated
//! in another, on real runs of the analytic model and the rapier twin.
//!
//! The cases: a 0.01 m half-sine bump on the paper's machine (small: no lift-off, linear, roll zero
//! for an axle bump) against the paper's own 0.2 m bump (the linear tires pull the ground; the
//! unilateral twin, whose wheels leave the road, differs); a large-angle roll on soft tires
//! (small-angle geometry and linearity break); uncompensated joints at a coarse step (the engine's
//! own damping exceeds 5% of c); the printed eq. (7). The twin runs are those validate's scheduler
//! makes for a scenario (the linear twin and [`CheckRun::needed`]); the crate only evaluates them.

use std::path::Path;

use ridecheck_assumptions::{
    Assumption, AssumptionKind, CheckRun, ScenarioAssumptions, ScenarioRun, Thresholds, check_machine, check_scenario,
};
use ridecheck_machine::{InitialState, Machine, Terrain, TerrainSpec, Trace, Track, Wheel};
use ridecheck_model::{Variant, response};
use ridecheck_twin::numerics::MIN_IMPLICIT_DAMPING_N_S_M;
use ridecheck_twin::{TwinConfig, simulate};

use AssumptionKind::*;

fn thresholds() -> Thresholds {
    Thresholds::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/assumptions.toml")).unwrap()
}

/// A half-sine bump of the paper (omega 11 rad/s at the machine's speed), front axle reaches it at 0.1 s.
fn bump(machine: &Machine, height_m: f64, track: Track) -> Terrain {
    TerrainSpec::paper_bump(height_m, track).resolve(machine).unwrap()
}

/// A scenario's runs as validate's scheduler makes them: the analytic model, the linear twin and
/// the extra twin runs the checks ask for ([`CheckRun::needed`]).
struct Case {
    machine: Machine,
    terrain: Terrain,
    initial: InitialState,
    config: TwinConfig,
    analytic: Trace,
    twin: Trace,
    unilateral: Option<Trace>,
    small: Option<Trace>,
}

fn run(machine: Machine, terrain: Terrain, initial: InitialState, duration_s: f64, config: TwinConfig) -> Case {
    let twin_of = |terrain: &Terrain, initial, config: &TwinConfig| {
        simulate(&machine, terrain, initial, duration_s, config).unwrap().trace
    };
    let twin = twin_of(&terrain, initial, &config);
    let (mut unilateral, mut small) = (None, None);
    for extra in CheckRun::needed(&terrain, &initial) {
        let input = extra.input(&terrain, initial, &config);
        let trace = Some(twin_of(&input.terrain, input.initial, &input.config));
        match extra {
            CheckRun::Unilateral => unilateral = trace,
            CheckRun::Small => small = trace,
        }
    }
    let analytic = response(&machine, Variant::Derived, &terrain, initial, duration_s, config.dt_s);
    Case {
        machine,
        terrain,
        initial,
        config,
        analytic,
        twin,
        unilateral,
        small,
    }
}

fn scenario_run(case: &Case) -> ScenarioRun<'_> {
    ScenarioRun {
        scenario: "test",
        machine: &case.machine,
        terrain: &case.terrain,
        initial: case.initial,
        twin_config: &case.config,
        analytic: &case.analytic,
        twin: &case.twin,
        unilateral: case.unilateral.as_ref(),
        small: case.small.as_ref(),
        road_statistics_from_s: None,
    }
}

fn check_all(case: &Case) -> ScenarioAssumptions {
    check_scenario(&scenario_run(case), &thresholds()).unwrap()
}

fn check(case: &Case) -> Vec<Assumption> {
    check_all(case).assumptions
}

/// The verdict of `kind`; every verdict of the list must read consistently: `holds` follows from
/// `value`, `threshold` and the kind's side of the threshold alone.
fn find(list: &[Assumption], kind: AssumptionKind) -> &Assumption {
    for a in list {
        assert_eq!(
            a.holds,
            a.assumption.holds_if().admits(a.value, a.threshold),
            "holds does not follow from value and threshold: {a:#?}"
        );
    }
    list.iter()
        .find(|a| a.assumption == kind)
        .unwrap_or_else(|| panic!("no `{kind}` in {list:#?}"))
}

#[test]
fn small_bump_holds_and_paper_bump_lifts_the_bumped_wheel() {
    let m = Machine::paper_mmt45();
    let small = run(
        m.clone(),
        bump(&m, 0.01, Track::Right),
        InitialState::REST,
        0.8,
        TwinConfig::default(),
    );
    let a = check(&small);
    for kind in [TiresPushOnly, UnilateralTwin, Linearity, SmallAngles] {
        let x = find(&a, kind);
        assert!(x.holds, "0.01 m bump: `{kind}` should hold: {x:#?}");
    }

    let big = run(
        m.clone(),
        bump(&m, 0.2, Track::Right),
        InitialState::REST,
        0.8,
        TwinConfig::default(),
    );
    let out = check_all(&big);
    let push = find(&out.assumptions, TiresPushOnly);
    assert!(
        !push.holds,
        "0.2 m bump: the linear front-right tire must pull the ground: {push:#?}"
    );
    let fr = &out.lift_off[Wheel::FrontRight.index()];
    assert!(fr.min_force_n < 0.0 && !fr.intervals_s.is_empty(), "{fr:#?}");
    let uni = find(&out.assumptions, UnilateralTwin);
    assert!(
        !uni.holds,
        "0.2 m bump: the unilateral twin must differ from the linear model: {uni:#?}"
    );
    let uni_run = big
        .unilateral
        .as_ref()
        .expect("a road scenario runs the unilateral twin");
    let min_uni = uni_run
        .tire_force_n
        .iter()
        .flat_map(|f| f.iter().copied())
        .fold(f64::INFINITY, f64::min);
    assert!(
        min_uni >= 0.0,
        "the unilateral twin never pulls the ground, lowest force {min_uni} N"
    );
}

#[test]
fn axle_bump_keeps_roll_at_zero() {
    let m = Machine::paper_mmt45();
    let case = run(
        m.clone(),
        bump(&m, 0.01, Track::Both),
        InitialState::REST,
        0.8,
        TwinConfig::default(),
    );
    let a = check(&case);
    let roll = find(&a, RollDecoupled);
    assert!(roll.holds, "{roll:#?}");
    // A right-track bump is not symmetric: no roll verdict is made.
    let case = run(
        m.clone(),
        bump(&m, 0.01, Track::Right),
        InitialState::REST,
        0.8,
        TwinConfig::default(),
    );
    assert!(check(&case).iter().all(|a| a.assumption != RollDecoupled));
    // A twin that rolled under a symmetric input would be caught.
    let mut rolled = run(
        m.clone(),
        bump(&m, 0.01, Track::Both),
        InitialState::REST,
        0.8,
        TwinConfig::default(),
    );
    rolled.twin.q.iter_mut().for_each(|q| q[2] += 1e-3);
    assert!(!find(&check(&rolled), RollDecoupled).holds);
}

#[test]
fn large_roll_on_soft_tires_breaks_small_angles_and_linearity() {
    let soft = Machine::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/machines/mmt45-soft-tires.toml"))
        .unwrap();
    // Roll pulsation sqrt(4 k l^2 / J2) = 40 rad/s: 12 rad/s of initial roll rate gives about 0.3 rad.
    let initial = InitialState {
        q: [0.0; 3],
        qd: [0.0, 0.0, 12.0],
        ..InitialState::REST
    };
    let case = run(soft, Terrain::Flat, initial, 1.0, TwinConfig::default());
    let a = check(&case);
    assert!(!find(&a, SmallAngles).holds, "{:#?}", find(&a, SmallAngles));
    assert!(!find(&a, Linearity).holds, "{:#?}", find(&a, Linearity));
}

#[test]
fn engine_damping_and_step_margin() {
    let m = Machine::paper_mmt45();
    let compensated = run(
        m.clone(),
        Terrain::Flat,
        InitialState::REST,
        0.01,
        TwinConfig::default(),
    );
    let a = check(&compensated);
    // Compensated (motor damping c - k h): no damping beyond c remains, whatever k h = 62.5 N s/m.
    let e = find(&a, EngineDamping);
    assert!(e.holds && e.value.abs() < 1e-9, "{e:#?}");
    assert!(
        (e.threshold - (0.05 * 800.0 + MIN_IMPLICIT_DAMPING_N_S_M)).abs() < 1e-12,
        "{e:#?}"
    );
    assert!(find(&a, StabilityMargin).holds, "{:#?}", find(&a, StabilityMargin));

    let coarse = TwinConfig {
        dt_s: 2e-3,
        compensate_damping: false,
        ..TwinConfig::default()
    };
    let case = run(m.clone(), Terrain::Flat, InitialState::REST, 0.01, coarse);
    let a = check(&case);
    let e = find(&a, EngineDamping);
    // k h = 2.5e6 N/m * 2e-3 s / 4 = 1250 N s/m, far above 5% of c = 800 N s/m; p_max h = 0.1.
    assert!(!e.holds && (e.value - 1250.0).abs() < 1e-9, "{e:#?}");
    assert!(!find(&a, StabilityMargin).holds);
}

#[test]
fn paper_coefficients_and_coupling() {
    let th = thresholds();
    let m = Machine::paper_mmt45();
    let a = check_machine("machine", &m, &th);
    let paper = find(&a, PaperCoefficients);
    // Printed eq. (7) doubles every pulsation: ratio 2, deviation 1.
    assert!(!paper.holds && (paper.value - 1.0).abs() < 1e-9, "{paper:#?}");
    assert!(find(&a, HeavePitchCoupling).holds);

    // l1 = 1.5, l2 = 2.5: heave (48 rad/s) and pitch (207 rad/s) lie far apart, coupling share 0.4%.
    let mild = Machine {
        l1_m: 1.5,
        l2_m: 2.5,
        ..Machine::paper_mmt45()
    };
    let a = check_machine("machine", &mild, &th);
    let share = find(&a, HeavePitchCoupling).value;
    assert!(share > 0.0 && share < th.limit(HeavePitchCoupling), "{share}");
    // A long-nosed machine with its pitch inertia raised towards heave couples strongly.
    let coupled = Machine {
        l1_m: 1.0,
        l2_m: 3.0,
        j1_pitch_kg_m2: 8000.0,
        ..Machine::paper_mmt45()
    };
    let a = check_machine("machine", &coupled, &th);
    assert!(
        !find(&a, HeavePitchCoupling).holds,
        "{:#?}",
        find(&a, HeavePitchCoupling)
    );
}

/// `validate assumptions` on the soft-tire machine (k = 4e5 N/m, the paper's sensitivity range):
/// the named scenarios run, only the assumption verdicts are printed, one section per scenario; the
/// twin and the linear model still agree (exit 0), while the verdicts show where the linear model
/// breaks (the 0.2 m inputs lift wheels) and where it holds (free vibrations). One scenario of each
/// kind the verdicts are asserted on (modes, free vibrations, the four bumps, the forced sine, a
/// sweep) covers the command; the random roads' verdicts are tested on their own
/// (tests/random_roads.rs, tests/comfort.rs).
#[test]
fn assumptions_command_on_soft_tires_reports_where_assumptions_break() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = crate::util::temp_dir("soft");
    let json = dir.join("soft.json");
    // A scenarios folder of those files, beside the machine files and the thresholds, as in
    // validation/.
    let validation = dir.join("validation");
    let scenarios = validation.join("scenarios");
    std::fs::create_dir_all(&scenarios).unwrap();
    for name in [
        "eigen",
        "free-undamped",
        "free-damped",
        "bump-front-right",
        "bump-rear-right",
        "bump-front-axle",
        "bump-rear-axle",
        "forced-sine",
        "sensitivity-stiffness",
    ] {
        let file = format!("{name}.toml");
        std::fs::copy(root.join("validation/scenarios").join(&file), scenarios.join(&file)).unwrap();
    }
    std::fs::copy(
        root.join("validation/assumptions.toml"),
        validation.join("assumptions.toml"),
    )
    .unwrap();
    let machines = validation.join("machines");
    if !machines.exists() {
        std::os::unix::fs::symlink(root.join("validation/machines"), &machines).unwrap();
    }
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_validate"))
        .args([
            "assumptions",
            "--no-record",
            "--machine",
            "validation/machines/mmt45-soft-tires.toml",
            "--scenarios",
        ])
        .arg(&scenarios)
        .arg("--json")
        .arg(&json)
        .arg("--out")
        .arg(dir.join("out"))
        .current_dir(root)
        .env("CI", "true")
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{out}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for s in [
        "eigen",
        "free-undamped",
        "bump-front-right",
        "forced-sine",
        "sensitivity-stiffness",
    ] {
        assert!(out.contains(&format!("== {s} [")), "no section for {s}:\n{out}");
    }
    assert!(out.contains("assumption tires_push_only      VIOLATED"), "{out}");
    assert!(
        !out.contains("max_error_over_peak"),
        "only assumptions are printed:\n{out}"
    );

    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let list = doc["assumptions"].as_array().expect("an assumptions list");
    let verdict = |scenario: &str, assumption: AssumptionKind| {
        list.iter()
            .find(|a| a["scenario"] == scenario && a["assumption"] == assumption.name())
            .unwrap_or_else(|| panic!("no {assumption} for {scenario}"))["holds"]
            .as_bool()
            .unwrap()
    };
    for s in [
        "bump-front-right",
        "bump-rear-right",
        "bump-front-axle",
        "bump-rear-axle",
        "forced-sine",
    ] {
        assert!(
            !verdict(s, TiresPushOnly),
            "{s}: soft tires must lift off on 0.2 m inputs"
        );
        assert!(!verdict(s, UnilateralTwin), "{s}");
    }
    for s in ["free-undamped", "free-damped"] {
        assert!(verdict(s, TiresPushOnly), "{s}");
        assert!(verdict(s, Linearity), "{s}");
        assert!(verdict(s, SmallAngles), "{s}");
    }
    for a in list {
        for key in ["scenario", "assumption", "value", "threshold", "holds"] {
            assert!(a.get(key).is_some(), "assumption without `{key}`: {a}");
        }
    }
}
