//! The checks that compare one random record with an expectation (`psd_rms_*`, `psd_seat_aw_m_s2`,
//! `peak_gain_*`) are z-scores against the spread computed from the record (Bendat & Piersol 2010),
//! not fixed tolerances typed into the files; the report prints that spread; a file that types a
//! tolerance for one of them is refused; and a twin whose tire damping is 10 % off fails
//! `road-class-a`.

use ridecheck_validate::run::{RunOptions, TwinPerturbation};
use ridecheck_validate::scenario::{ErrorKind, STATISTICAL_Z_LIMIT, is_statistical};

use crate::cli::{text, validate};
use crate::util::{every_scenario_report, root, scenario_copy, temp_dir};

#[test]
fn every_statistical_check_is_a_z_score_against_the_spread_of_its_record() {
    let mut seen = 0;
    for r in every_scenario_report() {
        for row in r.rows.iter().filter(|row| is_statistical(row.quantity)) {
            let Some(v) = &row.verdict else { continue };
            seen += 1;
            let label = format!("{} {}", r.scenario.name, row.label());
            assert_eq!(v.error_kind, ErrorKind::Statistical, "{label}");
            assert_eq!(v.tolerance, STATISTICAL_Z_LIMIT, "{label}");
            let s = v.spread.as_ref().unwrap_or_else(|| panic!("{label}: no spread"));
            // A record's relative spread: positive, finite, below 1 for records of many cycles.
            assert!(s.sigma > 0.0 && s.sigma < 1.0, "{label}: {s:?}");
            let twin = row.twin.unwrap();
            let z = ((twin / row.analytic - 1.0) - s.bias).abs() / s.sigma;
            assert!((v.error - z).abs() <= 1e-12 * z.max(1.0), "{label}: {} vs {z}", v.error);
            println!(
                "{label}: z {:.3} (sd {:.4}, bias {:.4}; {})",
                v.error, s.sigma, s.bias, s.basis
            );
            assert!(v.pass, "{label}: z {} > {STATISTICAL_Z_LIMIT}", v.error);
        }
        // The terminal prints the spread of each statistical check.
        if r.rows
            .iter()
            .any(|row| is_statistical(row.quantity) && row.verdict.is_some())
        {
            let t = ridecheck_validate::report::terminal(r);
            assert!(t.contains("spread of ") && t.contains("(sd "), "{t}");
        }
    }
    assert!(seen >= 10, "only {seen} statistical checks");
}

#[test]
fn a_tolerance_typed_into_a_statistical_check_is_refused() {
    let dir = temp_dir("stat-tol");
    let file = scenario_copy(&dir, "road-class-a", "road-class-a-edited", None, &|t| {
        t.replace(
            "quantity = \"psd_rms_pitch_rad\"\n",
            "quantity = \"psd_rms_pitch_rad\"\ntolerance = 0.12\n",
        )
    });
    let o = validate(&[file.to_str().unwrap(), "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("road-class-a-edited.toml")
            && err.contains("tolerance")
            && err.contains("computed from the record"),
        "{err}"
    );
    let file = scenario_copy(&dir, "road-class-a", "road-class-a-edited", None, &|t| {
        t.replace(
            "quantity = \"psd_rms_pitch_rad\"\n",
            "quantity = \"psd_rms_pitch_rad\"\nerror = \"relative\"\n",
        )
    });
    let o = validate(&[file.to_str().unwrap(), "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("statistical"),
        "{}",
        text(&o)
    );
}

#[test]
fn a_ten_percent_error_of_the_twins_tire_damping_fails_road_class_a() {
    let file = root().join("validation/scenarios/road-class-a.toml");
    let options = RunOptions {
        twin_perturbation: TwinPerturbation {
            k_factor: 1.0,
            c_factor: 1.1,
        },
        ..RunOptions::default()
    };
    let reports = ridecheck_validate::run_scenarios(
        ridecheck_validate::load_all(&[file], None).unwrap(),
        &options,
        &|_, _, _| {},
    )
    .unwrap();
    let r = &reports[0];
    let failed: Vec<String> = r
        .rows
        .iter()
        .filter(|row| row.failed())
        .map(|row| {
            let v = row.verdict.as_ref().unwrap();
            format!("{}: {} > {}", row.label(), v.error, v.tolerance)
        })
        .collect();
    for row in r.rows.iter().filter(|row| is_statistical(row.quantity)) {
        let v = row.verdict.as_ref().unwrap();
        println!(
            "{}: z {:.3} ({})",
            row.label(),
            v.error,
            if v.pass { "pass" } else { "FAIL" }
        );
    }
    println!("failed with the twin's c x1.1: {failed:#?}");
    assert!(
        !failed.is_empty(),
        "road-class-a passed with the twin's tire damping 10 % off"
    );
}
