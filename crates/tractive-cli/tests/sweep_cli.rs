//! `tractive sweep` end to end: bad study files refused before anything runs, results that
//! match single runs, failed cases recorded.

use std::path::Path;
use std::process::{Command, Output};

fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Write `text` as `study.toml` in `dir` and sweep it into `dir/out`.
fn sweep(dir: &Path, text: &str, jobs: &str) -> Output {
    let study = dir.join("study.toml");
    std::fs::write(&study, text).unwrap();
    let out = dir.join("out");
    tractive(&[
        "sweep",
        study.to_str().unwrap(),
        "--quiet",
        "--jobs",
        jobs,
        "--out",
        out.to_str().unwrap(),
    ])
}

/// A summary without `output_rows`, the one field a run with a time series has and a sweep's
/// summary-only case has not.
fn without_rows(path: &Path) -> serde_json::Value {
    let mut summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    summary.as_object_mut().unwrap().remove("output_rows");
    summary
}

#[test]
fn bad_study_files_exit_2_naming_the_place_and_write_nothing() {
    let cases = [
        ("[[vary]]\npath = \"drive.gear_ratio\"\nvalue = [4.0]\n", "vary[0].value: unknown field"),
        (
            "[[vary]]\npath = \"drive.gear_ratio\"\nfrom = 3.5\nto = 5.5\nsteps = 1\n",
            "vary[0].steps: must be at least 2",
        ),
        (
            "[[vary]]\npaths = [\"train.mass_t\", \"drive.gear_ratio\"]\nvalues = [[200, 4.0], [300]]\n",
            "vary[0].values[1]: has 1 values but `paths` names 2",
        ),
        (
            "[[vary]]\npath = \"drive.gear_ratoi\"\nvalues = [4.0]\n",
            "vary[0]: the scenario has no path drive.gear_ratoi",
        ),
        ("base = \"missing.toml\"\n", "base: cannot read"),
    ];
    for (text, expected) in cases {
        let dir = tempfile::tempdir().unwrap();
        let o = sweep(dir.path(), text, "1");
        assert_eq!(o.status.code(), Some(2), "{text}: {}", stderr(&o));
        assert!(stderr(&o).contains(expected), "{text}: {}", stderr(&o));
        assert!(
            !dir.path().join("out").exists(),
            "{text}: nothing is written"
        );
    }
}

#[test]
fn a_sweep_over_8_gear_ratios_matches_8_single_runs_with_1_and_2_jobs() {
    let dir = tempfile::tempdir().unwrap();
    let study = "set = [\"simulation.duration_s=20\"]\n\
                 [[vary]]\npath = \"drive.gear_ratio\"\nfrom = 3.5\nto = 5.25\nsteps = 8\n";
    let ratios = ["3.5", "3.75", "4.0", "4.25", "4.5", "4.75", "5.0", "5.25"];
    let singles: Vec<serde_json::Value> = ratios
        .iter()
        .map(|ratio| {
            let out = dir.path().join(format!("run-{ratio}"));
            let o = tractive(&[
                "run",
                "--quiet",
                "--out",
                out.to_str().unwrap(),
                "--set",
                "simulation.duration_s=20",
                "--set",
                &format!("drive.gear_ratio={ratio}"),
            ]);
            assert!(o.status.success(), "{}", stderr(&o));
            without_rows(&out.join("summary.json"))
        })
        .collect();
    for jobs in ["1", "2"] {
        let o = sweep(dir.path(), study, jobs);
        assert!(o.status.success(), "{}", stderr(&o));
        let out = dir.path().join("out");
        for (i, single) in singles.iter().enumerate() {
            let case = out.join(format!("cases/{:04}/summary.json", i + 1));
            assert_eq!(
                &without_rows(&case),
                single,
                "case {} with --jobs {jobs}",
                i + 1
            );
        }
        let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
        assert_eq!(csv.lines().count(), 1 + 8);
        assert!(
            csv.starts_with("case,drive.gear_ratio,status,error,"),
            "{csv}"
        );
        assert!(csv.contains("energy_balance.from_line_mj"));
        assert!(out.join("plots/time_to_80_kmh_s.svg").exists());
    }
}

#[test]
fn a_failed_case_is_recorded_and_the_others_run() {
    let dir = tempfile::tempdir().unwrap();
    let o = sweep(
        dir.path(),
        "set = [\"simulation.duration_s=10\"]\n\
         [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, -2.0, 5.0]\n",
        "2",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("case 2: failed"), "{}", stderr(&o));
    let out = dir.path().join("out");
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    let status: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|line| line.split(',').nth(2).unwrap())
        .collect();
    assert_eq!(status, ["ok", "failed", "ok"]);
    let error = std::fs::read_to_string(out.join("cases/0002/error.txt")).unwrap();
    assert!(error.contains("drive.gear_ratio"), "{error}");
    assert!(out.join("cases/0003/summary.json").exists());
}

#[test]
fn resume_takes_finished_cases_from_the_journal_and_gives_the_same_results() {
    let study = |ratios: &str| {
        format!(
            "set = [\"simulation.duration_s=10\"]\n[[vary]]\npath = \"drive.gear_ratio\"\n\
             values = [{ratios}]\n"
        )
    };
    let run = |dir: &Path, text: &str, resume: bool| {
        let file = dir.join("study.toml");
        std::fs::write(&file, text).unwrap();
        let out = dir.join("out");
        let mut args = vec!["sweep", file.to_str().unwrap(), "--jobs", "2"];
        args.extend(["--out", out.to_str().unwrap()]);
        if resume {
            args.push("--resume");
        }
        tractive(&args)
    };
    // A sweep that stopped after two of its four cases: the journal holds those two.
    let resumed = tempfile::tempdir().unwrap();
    assert!(run(resumed.path(), &study("4.0, 5.0"), false)
        .status
        .success());
    let o = run(resumed.path(), &study("4.0, 4.5, 5.0, 5.5"), true);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("2 of 4 cases taken from .sweep-journal, 2 run"),
        "{stdout}"
    );
    // The same table as a sweep that ran every case.
    let fresh = tempfile::tempdir().unwrap();
    assert!(run(fresh.path(), &study("4.0, 4.5, 5.0, 5.5"), false)
        .status
        .success());
    let table = |dir: &Path| std::fs::read_to_string(dir.join("out/study.csv")).unwrap();
    assert_eq!(table(resumed.path()), table(fresh.path()));
    // Resuming a finished sweep runs nothing; without --resume the journal starts afresh.
    let o = run(resumed.path(), &study("4.0, 4.5, 5.0, 5.5"), true);
    assert!(String::from_utf8_lossy(&o.stdout).contains("4 of 4 cases taken"));
    assert!(run(resumed.path(), &study("4.0"), false).status.success());
    let journal = std::fs::read_dir(resumed.path().join("out/.sweep-journal")).unwrap();
    assert_eq!(journal.count(), 1);
}

#[cfg(unix)]
#[test]
fn a_sweep_stopped_by_sigint_resumes_where_it_stopped() {
    let dir = tempfile::tempdir().unwrap();
    // 100 short cases on one thread: seconds of work, stopped after its first case. On the
    // longitudinal model: the multibody vehicle's take 28 s.
    let study = dir.path().join("study.toml");
    std::fs::write(
        &study,
        "set = [\"vehicle.model=longitudinal\", \"simulation.duration_s=10\"]\n\
         [[vary]]\npath = \"train.mass_t\"\nfrom = 100\nto = 500\nsteps = 100\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let args = [
        "sweep",
        study.to_str().unwrap(),
        "--quiet",
        "--jobs",
        "1",
        "--out",
        out.to_str().unwrap(),
    ];
    let mut child = Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let journal = out.join(".sweep-journal");
    let recorded = || {
        std::fs::read_dir(&journal).map_or(0, |entries| {
            entries
                .filter(|e| {
                    e.as_ref()
                        .unwrap()
                        .path()
                        .extension()
                        .is_some_and(|x| x == "json")
                })
                .count()
        })
    };
    while recorded() == 0 {
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended early");
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert!(
        !out.join("study.csv").exists(),
        "no results table after the interruption"
    );
    let finished = recorded();
    assert!((1..100).contains(&finished), "{finished} cases recorded");

    let mut resumed = args.to_vec();
    resumed.retain(|a| *a != "--quiet");
    resumed.push("--resume");
    let o = tractive(&resumed);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let taken = format!(
        "{finished} of 100 cases taken from .sweep-journal, {} run",
        100 - finished
    );
    assert!(stdout.contains(&taken), "{taken} in {stdout}");
    let table = std::fs::read_to_string(out.join("study.csv")).unwrap();
    assert_eq!(table.lines().count(), 101);
}

#[test]
fn a_study_plots_and_tabulates_the_metrics_it_names() {
    let dir = tempfile::tempdir().unwrap();
    let o = sweep(
        dir.path(),
        "set = [\"simulation.duration_s=30\"]\nmetrics = [\"time_to_40_kmh_s\", \"rms_main_current_a\"]\n\
         [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, 5.0]\n",
        "2",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let plots = dir.path().join("out/plots");
    for metric in ["time_to_40_kmh_s", "rms_main_current_a"] {
        assert!(plots.join(format!("{metric}.svg")).is_file(), "{metric}");
    }
    assert!(!plots.join("time_to_80_kmh_s.svg").exists());
    let resolved = std::fs::read_to_string(dir.path().join("out/study.toml")).unwrap();
    assert!(
        resolved.contains("metrics = [\"time_to_40_kmh_s\", \"rms_main_current_a\"]"),
        "{resolved}"
    );
}

#[test]
fn two_varied_parameters_get_a_heat_map_of_each_key_metric() {
    let dir = tempfile::tempdir().unwrap();
    let o = sweep(
        dir.path(),
        "set = [\"simulation.duration_s=10\"]\n\
         [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, 5.0]\n\
         [[vary]]\npath = \"train.mass_t\"\nvalues = [200, 300, 400]\n",
        "2",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let plots = dir.path().join("out/plots");
    for metric in [
        "time_to_80_kmh_s",
        "peak_main_current_a",
        "energy_from_line_mj",
    ] {
        let svg = std::fs::read_to_string(plots.join(format!("heatmap_{metric}.svg"))).unwrap();
        assert!(svg.contains("drive.gear_ratio") && svg.contains("train.mass_t"));
        assert!(plots.join(format!("heatmap_{metric}.png")).is_file());
    }
    // One varied parameter: no heat map.
    let o = sweep(
        dir.path(),
        "set = [\"simulation.duration_s=10\"]\n[[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, 5.0]\n",
        "2",
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let heat_maps = std::fs::read_dir(dir.path().join("out/plots"))
        .unwrap()
        .filter(|e| {
            let name = e.as_ref().unwrap().file_name();
            name.to_string_lossy().starts_with("heatmap_")
        })
        .count();
    assert_eq!(heat_maps, 0);
}
