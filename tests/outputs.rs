//! The files a run writes, as a careful user meets them: an output never replaces an input or
//! another output of the run, an unwritable `--json` is refused before the run, two scenarios of one
//! name are refused naming both files, temporaries of killed runs are removed by the next run, a
//! full disk is said in words naming the file, a missing default folder names the working
//! directory (the singular of "1 scenario" is a unit test of `report::format::count`). Every case runs on a copy of `validation/`
//! in a temporary folder, so that a regression cannot damage the repository's files.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use crate::cli::{text, validate};
use crate::util::{root, scenario_copy, temp_dir};

/// A copy of `validation/` (machines, scenarios, thresholds) under `dir`; returns its path.
fn copy_validation(dir: &Path) -> PathBuf {
    let to = dir.join("validation");
    for sub in ["machines", "scenarios"] {
        std::fs::create_dir_all(to.join(sub)).unwrap();
        for e in std::fs::read_dir(root().join("validation").join(sub)).unwrap() {
            let e = e.unwrap();
            std::fs::copy(e.path(), to.join(sub).join(e.file_name())).unwrap();
        }
    }
    std::fs::copy(root().join("validation/assumptions.toml"), to.join("assumptions.toml")).unwrap();
    to
}

/// Longest a run of these tests may take, s: each is one short scenario or refused at once (well
/// under 5 s even on a loaded machine); a run that hangs (as rerun's file writer once did on a full
/// disk) fails the test instead of stalling the suite.
const RUN_LIMIT_S: f64 = 60.0;

/// Runs the binary in `cwd` with `args` (no `--out` added), killed after [`RUN_LIMIT_S`].
fn validate_in(cwd: &Path, args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_validate"))
        .args(args)
        .current_dir(cwd)
        .env("CI", "true")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the validate binary runs");
    let start = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed().as_secs_f64() > RUN_LIMIT_S {
            let _ = child.kill();
            let _ = child.wait();
            panic!("validate {args:?} still running after {RUN_LIMIT_S} s: killed");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The names in `dir` that are temporaries of the atomic writer.
fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".partial") || n.ends_with(".tmp"))
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn outputs_never_replace_inputs_or_each_other() {
    let dir = temp_dir("inputs");
    let v = copy_validation(&dir);
    let s = |p: &str| v.join(p).display().to_string();
    let out = dir.join("out");
    let o_ = |p: &str| out.join(p).display().to_string();
    #[cfg(unix)]
    std::os::unix::fs::symlink(v.join("machines"), dir.join("machines-link")).unwrap();
    let via_link = dir.join("machines-link/mmt45.toml").display().to_string();
    // (what, scenario, --json or --out, the path, the words the refusal must hold)
    let cases: Vec<(&str, &str, &str, String, &str)> = vec![
        (
            "the machine file",
            "eigen",
            "--json",
            s("machines/mmt45.toml"),
            "machine file",
        ),
        (
            "the machine file through ..",
            "eigen",
            "--json",
            s("scenarios/../machines/mmt45.toml"),
            "machine file",
        ),
        #[cfg(unix)]
        (
            "the machine file through a link",
            "eigen",
            "--json",
            via_link,
            "machine file",
        ),
        (
            "the scenario file",
            "eigen",
            "--json",
            s("scenarios/eigen.toml"),
            "scenario file",
        ),
        (
            "a scenario its `over` runs",
            "dlc",
            "--json",
            s("scenarios/forced-sine.toml"),
            "scenario file",
        ),
        (
            "the thresholds file",
            "eigen",
            "--json",
            s("assumptions.toml"),
            "thresholds file",
        ),
        (
            "--out as the machine file",
            "eigen",
            "--out",
            s("machines/mmt45.toml"),
            "machine file",
        ),
        ("the report", "eigen", "--json", o_("report.md"), "the report"),
        (
            "a recording",
            "eigen",
            "--json",
            o_("eigen.rrd"),
            "the recording of `eigen`",
        ),
    ];
    let scenarios = v.join("scenarios").display().to_string();
    for (what, scenario, option, path, words) in cases {
        let before: Vec<(PathBuf, Vec<u8>)> = walk(&v);
        let mut args = vec![scenario, "--scenarios", &scenarios, option, &path];
        if option == "--json" {
            args.extend(["--out", out.to_str().unwrap()]);
        }
        let o = validate_in(&dir, &args);
        assert_eq!(o.status.code(), Some(2), "{what}: {}", text(&o));
        let err = stderr(&o);
        assert!(err.contains(option) && err.contains(words), "{what}: {err}");
        assert_eq!(walk(&v), before, "{what}: an input file changed");
        assert!(!out.join("report.md").exists(), "{what}: refused only after the run");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every file under `dir` with its bytes, sorted.
fn walk(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files.extend(walk(&p));
        } else {
            files.push((p.clone(), std::fs::read(&p).unwrap()));
        }
    }
    files.sort();
    files
}

#[test]
fn an_unwritable_json_is_refused_before_the_run_and_leaves_nothing() {
    let dir = temp_dir("json-check");
    let folder = dir.join("a-folder");
    std::fs::create_dir(&folder).unwrap();
    let missing = dir.join("no-such-folder/r.json");
    let not_json = dir.join("notes.toml");
    std::fs::write(&not_json, "# not a JSON document\n").unwrap();
    for (what, json, words) in [
        ("a folder", &folder, "is a folder"),
        ("a missing folder", &missing, "does not exist"),
        ("a file that is not JSON", &not_json, "not a JSON document"),
    ] {
        let o = validate(&["eigen", "--no-record", "--json", json.to_str().unwrap()], &dir);
        assert_eq!(o.status.code(), Some(2), "{what}: {}", text(&o));
        let err = stderr(&o);
        assert!(err.contains("--json") && err.contains(words), "{what}: {err}");
        assert!(
            !dir.join("out/report.md").exists(),
            "{what}: refused only after the run"
        );
        assert!(temporaries(&dir).is_empty(), "{what}: left {:?}", temporaries(&dir));
    }
    assert_eq!(std::fs::read_to_string(&not_json).unwrap(), "# not a JSON document\n");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn two_scenarios_of_one_name_are_refused_naming_both_files() {
    let dir = temp_dir("same-name");
    let v = copy_validation(&dir);
    let other = dir.join("other");
    std::fs::create_dir(&other).unwrap();
    scenario_copy(&other, "eigen", "eigen", Some(&v.join("machines/mmt45.toml")), &|t| t);
    let first = v.join("scenarios/eigen.toml");
    let second = other.join("eigen.toml");
    let o = validate(&[first.to_str().unwrap(), second.to_str().unwrap()], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = stderr(&o);
    assert!(
        err.contains(first.to_str().unwrap()) && err.contains(second.to_str().unwrap()) && err.contains("`eigen`"),
        "{err}"
    );
    assert!(!dir.join("out/eigen.rrd").exists(), "refused only after the run");
    // One file given twice is refused too (its rows would appear twice under one name).
    let o = validate(&[first.to_str().unwrap(), first.to_str().unwrap(), "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(stderr(&o).contains("given twice"), "{}", text(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn temporaries_of_killed_runs_are_removed_by_the_next_run() {
    let dir = temp_dir("stale");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).unwrap();
    // No process has a pid above the kernel's pid_max (at most 2^22 on Linux); the test process runs.
    let dead = 4_999_999;
    let stale = [
        format!(".{dead}-eigen.rrd.partial"),
        format!(".{dead}-0-deadbeef-report.md.partial"),
    ];
    // A live process's temporary of a file the folder's lock does not cover (another run's --json).
    let kept = [
        format!(".{}-0-00000000-r.json.partial", std::process::id()),
        "notes.partial".to_string(),
    ];
    for n in stale.iter().chain(&kept) {
        std::fs::write(out.join(n), "half a file").unwrap();
    }
    let o = validate(&["eigen", "--no-record"], &dir);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    let mut left = temporaries(&out);
    left.sort();
    let mut want = kept.to_vec();
    want.sort();
    if Path::new("/proc/self").exists() {
        assert_eq!(left, want, "{}", text(&o));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A tmpfs of `size` mounted on `dir` for the life of the value (needs root; `None` where mounting
/// is not allowed).
struct TinyDisk {
    dir: PathBuf,
}

impl TinyDisk {
    fn mount(dir: &Path, size: &str) -> Option<TinyDisk> {
        std::fs::create_dir_all(dir).ok()?;
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(dir)
            .output()
            .is_ok_and(|o| o.status.success());
        ok.then(|| TinyDisk { dir: dir.to_path_buf() })
    }

    /// Fills the disk to the last byte.
    fn fill(&self) {
        use std::io::Write;
        let mut f = std::fs::File::create(self.dir.join("filler")).unwrap();
        let block = vec![0u8; 4096];
        while f.write_all(&block).is_ok() {}
        let _ = f.sync_all();
    }
}

impl Drop for TinyDisk {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.dir).output();
    }
}

#[test]
fn a_full_disk_says_no_space_left_and_names_the_file() {
    let dir = temp_dir("full");
    let scenarios = root().join("validation/scenarios");
    let scenarios = scenarios.to_str().unwrap();
    // A recording (1.4 MB) does not fit on 200 kB; the report does.
    let Some(disk) = TinyDisk::mount(&dir.join("tiny"), "200k") else {
        eprintln!("a_full_disk_says_no_space_left_and_names_the_file: skipped (cannot mount a tmpfs)");
        return;
    };
    let out = disk.dir.join("out");
    let o = validate_in(
        &dir,
        &["eigen", "--scenarios", scenarios, "--out", out.to_str().unwrap()],
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = stderr(&o);
    assert!(
        err.contains("no space left on device") && err.contains("eigen.rrd"),
        "{err}"
    );
    assert!(temporaries(&out).is_empty(), "left {:?}", temporaries(&out));
    assert!(!out.join("eigen.rrd").exists());
    // The report, then the JSON, on a disk filled to the last byte.
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::create_dir(&out).unwrap();
    disk.fill();
    let o = validate_in(
        &dir,
        &[
            "eigen",
            "--no-record",
            "--scenarios",
            scenarios,
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = stderr(&o);
    assert!(
        err.contains("no space left on device") && err.contains("report.md"),
        "{err}"
    );
    assert!(temporaries(&out).is_empty(), "left {:?}", temporaries(&out));
    let json = disk.dir.join("r.json");
    let elsewhere = dir.join("out");
    let o = validate_in(
        &dir,
        &[
            "eigen",
            "--no-record",
            "--scenarios",
            scenarios,
            "--out",
            elsewhere.to_str().unwrap(),
            "--json",
            json.to_str().unwrap(),
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let err = stderr(&o);
    assert!(
        err.contains("no space left on device") && err.contains("r.json"),
        "{err}"
    );
    assert!(temporaries(&disk.dir).is_empty(), "left {:?}", temporaries(&disk.dir));
    drop(disk);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_missing_default_folder_names_the_working_directory_and_what_to_do() {
    let dir = temp_dir("elsewhere");
    for args in [&["--all", "--no-record"][..], &["eigen", "--no-record"][..]] {
        let o = validate_in(&dir, args);
        assert_eq!(o.status.code(), Some(2), "{}", text(&o));
        let err = stderr(&o);
        assert!(
            err.contains("validation/scenarios")
                && err.contains(dir.to_str().unwrap())
                && err.contains("--scenarios")
                && err.contains("repository root"),
            "{err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
