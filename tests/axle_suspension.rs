//! The axle-suspension machine (`validation/machines/mmt45-axle-suspension.toml`, docs/seven-dof.md)
//! through `validate`: its scenarios run the 7-DOF model beside the 7-DOF twin, with the wheels in
//! both traces and the wheel hop among the identified modes; the binary refuses a step too large for
//! the wheel hop, wheel quantities on the paper's machine, and runs only the scenarios of a machine's
//! kind under `--all --machine`.

use crate::cli::{text, validate};
use crate::util::{every_scenario_report, scenario_copy, temp_dir};

const AXLE_MACHINE: &str = "validation/machines/mmt45-axle-suspension.toml";

#[test]
fn every_axle_scenario_runs_model_and_twin_with_their_wheels() {
    let axle: Vec<_> = every_scenario_report()
        .iter()
        .filter(|r| r.scenario.cases[0].machine.suspension.is_some())
        // The comparisons of controllers run closed loops only (tests/control.rs).
        .filter(|r| r.scenario.control.is_none())
        .collect();
    assert!(axle.len() >= 10, "the axle-suspension scenarios: {}", axle.len());
    for r in axle {
        let name = &r.scenario.name;
        assert!(name.starts_with("axle-"), "{name}");
        for c in &r.results {
            assert!(c.wheel_modes.is_some(), "{name}: no 7-DOF modes");
            assert!(c.analytic.has_wheels(), "{name}: the analytic trace has no wheels");
            let twin = c.twin.as_ref().expect("the twin ran");
            assert!(twin.trace.has_wheels(), "{name}: the twin's trace has no wheels");
        }
        assert!(
            r.rows
                .iter()
                .any(|row| row.quantity.needs_wheels() && row.verdict.is_some()),
            "{name}: no checked wheel quantity"
        );
        assert!(
            r.rows.iter().all(|row| row.paper.is_none()),
            "{name}: the paper has no 7-DOF values"
        );
    }
    let eigen = every_scenario_report()
        .iter()
        .find(|r| r.scenario.name == "axle-eigen")
        .unwrap();
    let hop = eigen.results[0]
        .identified_hop
        .expect("the twin's wheel hop identified");
    let modes = eigen.results[0].wheel_modes.as_ref().unwrap();
    assert!(modes.hop.iter().all(|m| m.p_rad_s > 90.0));
    for m in hop {
        assert!(m.omega_n_rad_s > 90.0 && m.omega_n_rad_s < 110.0, "{m:?}");
    }
}

#[test]
fn a_step_too_large_for_the_wheel_hop_is_refused_naming_dt_s() {
    let dir = temp_dir("axle-dt");
    // 0.02 s with 4 substeps: the body modes (p <= 38 rad/s) would allow it, the wheel hop's bound
    // (105 rad/s) gives p h = 0.52 > 0.5.
    let o = validate(&["axle-free", "--dt", "0.02", "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("`dt_s`") && err.contains("wheel hop") && err.contains("axle-free.toml"),
        "{err}"
    );
}

#[test]
fn wheel_quantities_are_refused_on_a_machine_without_suspension() {
    let dir = temp_dir("axle-wheels");
    let file = scenario_copy(&dir, "free-damped", "free-damped-edited", None, &|t| {
        t.replace(
            "\"max_error_over_peak\",",
            "\"max_error_over_peak\", \"peak_travel_m\",",
        )
    });
    let o = validate(&[file.to_str().unwrap(), "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("peak_travel_m") && err.contains("[suspension]"), "{err}");
}

#[test]
fn all_on_one_machine_runs_only_the_scenarios_of_its_kind() {
    let dir = temp_dir("axle-kind");
    let o = validate(&["--all", "--list", "--machine", AXLE_MACHINE], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(
        err.contains("skipping") && err.contains("without an axle suspension") && err.contains("free-damped"),
        "{err}"
    );
    let listed: Vec<&str> = out
        .lines()
        .filter(|l| !l.starts_with(' '))
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(
        listed.len() >= 10 && listed.iter().all(|n| n.starts_with("axle-")),
        "{listed:?}"
    );

    let o = validate(
        &["--all", "--list", "--machine", "validation/machines/mmt45.toml"],
        &dir,
    );
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let (out, err) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(
        err.contains("with an axle suspension") && err.contains("axle-eigen"),
        "{err}"
    );
    assert!(!out.lines().any(|l| l.starts_with("axle-")), "{out}");
}
