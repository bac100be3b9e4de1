//! `tractive run` checking itself: problems fail the run after its results are written,
//! warnings are reported, implausible values and runs that cannot fit their step cap are
//! refused before anything is written, and the time series is streamed to disk.

use std::path::Path;
use std::process::{Command, Output};

fn run(out: &Path, sets: &[&str]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_tractive"));
    command.args(["run", "--quiet", "--out", out.to_str().expect("utf-8 path")]);
    for set in sets {
        command.args(["--set", set]);
    }
    command.output().expect("the binary starts")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn summary(out: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(out.join("summary.json")).expect("summary.json");
    serde_json::from_str(&text).expect("JSON")
}

#[test]
fn a_run_whose_energy_balance_does_not_close_writes_its_results_and_exits_1() {
    let dir = tempfile::tempdir().unwrap();
    // Valid settings, but a tolerance so loose that the energy accounts drift apart.
    let o = run(
        dir.path(),
        &[
            "simulation.duration_s=30",
            "simulation.relative_tolerance=0.09",
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(
        message.contains("the energy balance does not close"),
        "{message}"
    );
    let s = summary(dir.path());
    let problems = s["problems"].as_array().expect("a problems list");
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(message.contains(problems[0].as_str().unwrap()), "{message}");
    for file in ["timeseries.csv", "events.csv", "scenario.toml", "plots"] {
        assert!(dir.path().join(file).exists(), "{file} written");
    }
}

#[test]
fn a_sound_run_lists_no_problems_and_no_warnings() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(dir.path(), &["simulation.duration_s=8"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stderr(&o), "");
    let s = summary(dir.path());
    assert_eq!(s["problems"], serde_json::json!([]));
    assert_eq!(s["warnings"], serde_json::json!([]));
    assert_eq!(s["end_time_s"], 8.0);
}

const SHORT_TRACK: &str = "track.segments=[{ length_m = 100, gradient_permille = 30 }]";

#[test]
fn a_track_shorter_than_the_run_is_a_warning_or_the_end_of_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(dir.path(), &["simulation.duration_s=60", SHORT_TRACK]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = summary(dir.path());
    let warning = s["warnings"][0].as_str().expect("a warning");
    assert!(
        warning.starts_with("the vehicle passed the end of the track data at 100 m at t = ")
            && warning.ends_with("; the last segment was continued"),
        "{warning}"
    );
    assert_eq!(stderr(&o), format!("warning: {warning}\n"));
    assert!(s["final_distance_m"].as_f64().unwrap() > 100.0);
    let events = std::fs::read_to_string(dir.path().join("events.csv")).unwrap();
    assert!(events.contains(",end_of_track,"), "{events}");

    let stop = tempfile::tempdir().unwrap();
    let o = run(
        stop.path(),
        &[
            "simulation.duration_s=60",
            SHORT_TRACK,
            "track.beyond_end=stop",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let s = summary(stop.path());
    assert!(s["end_time_s"].as_f64().unwrap() < 60.0, "{s}");
    assert!((s["final_distance_m"].as_f64().unwrap() - 100.0).abs() < 1e-6);
    assert!(s["warnings"][0]
        .as_str()
        .unwrap()
        .ends_with("the run stopped there (track.beyond_end = \"stop\")"));
}

#[test]
fn implausible_values_and_unfittable_runs_are_refused_at_once_writing_nothing() {
    let cases: [(&[&str], &str); 7] = [
        (
            // The longitudinal vehicle: the multibody one first names its own mass, 80 t.
            &["vehicle.model=longitudinal", "locomotive.mass_t=1e-9"],
            "error: locomotive.mass_t: locomotive mass must be in [10, 400] t",
        ),
        (
            &["locomotive.mass_t=1e-9"],
            "error: locomotive.mass_t: must equal the multibody vehicle's mass within 1 %",
        ),
        (
            &["track.beyond_end=sideways"],
            "error: track.beyond_end: unknown variant `sideways`",
        ),
        (
            &["simulation.duration_s=1e6"],
            "error: simulation.max_steps: the run needs at least simulation.duration_s / \
             simulation.max_step_s = 1000000 s / 1 s = 1000000 solver steps",
        ),
        (
            &["simulation.duration_s=50000", "simulation.max_step_s=0.1"],
            "error: simulation.max_steps: the run needs at least simulation.duration_s / \
             simulation.max_step_s = 50000 s / 0.1 s = 500000 solver steps",
        ),
        // A vehicle that cannot stand: a carbody on no vertical springs, or on springs so soft
        // that it would sink below the rails.
        (
            &[
                "vehicle.model=multibody",
                "vehicle.multibody.secondary.stiffness_n_per_m=[0.0, 0.25e6, 0.0]",
            ],
            "error: vehicle.multibody: no static equilibrium found after 60 Newton iterations",
        ),
        (
            &[
                "vehicle.model=multibody",
                "vehicle.multibody.secondary.stiffness_n_per_m=[0.0, 0.25e6, 1.0e3]",
            ],
            "error: vehicle.multibody: the carbody sinks 102.5",
        ),
    ];
    for (sets, start) in cases {
        let parent = tempfile::tempdir().unwrap();
        let out = parent.path().join("out");
        let started = std::time::Instant::now();
        let o = run(&out, sets);
        assert_eq!(o.status.code(), Some(2), "{sets:?}: {}", stderr(&o));
        assert!(stderr(&o).starts_with(start), "{sets:?}: {}", stderr(&o));
        assert!(!out.exists(), "{sets:?}: nothing written");
        // Refused before computing: far below the minutes the run would take.
        assert!(started.elapsed().as_secs() < 30, "{sets:?}");
    }
}

#[test]
fn the_step_cap_of_the_whole_run_stops_it_writing_its_results_with_exit_1() {
    let parent = tempfile::tempdir().unwrap();
    let out = parent.path().join("out");
    let o = run(&out, &["simulation.max_steps=2000"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("the run needed more than simulation.max_steps = 2000 solver steps"),
        "{}",
        stderr(&o)
    );
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(summary.contains("simulation.max_steps = 2000"), "{summary}");
    assert!(out.join("timeseries.csv").exists());
}

#[test]
fn the_streamed_time_series_has_every_row_and_the_plots_are_drawn() {
    let dir = tempfile::tempdir().unwrap();
    // 20 s at 1 ms: 20 001 rows, more than the plots keep.
    let o = run(
        dir.path(),
        &[
            "simulation.duration_s=20",
            "simulation.output_interval_s=0.001",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with("t [s],position [-]"));
    assert_eq!(lines.clone().count(), 20_001);
    assert_eq!(summary(dir.path())["output_rows"], 20_001);
    let last = lines.last().unwrap();
    assert!(last.starts_with("20,"), "{last}");
    let svg = std::fs::read_to_string(dir.path().join("plots/fig06_main_current.svg")).unwrap();
    assert!(svg.starts_with("<svg"));
}

#[test]
fn a_wheelset_at_the_edge_of_its_contact_table_stops_the_run_writing_its_results_and_exits_1() {
    // The coach at 110 km/h into R300 on a contact table of ±6.2 mm: its leading wheelset,
    // pressed towards its flange, reaches the table's edge (after about 1.9 s) before its
    // flange carries it.
    let dir = tempfile::tempdir().unwrap();
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/coach_mbench_r300.toml"
    );
    let o = Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(["run", scenario, "--quiet", "--out"])
        .arg(dir.path())
        .args(["--set", "vehicle.multibody.contact_range_mm=6.2"])
        .args(["--set", "simulation.duration_s=6"])
        .output()
        .expect("the binary starts");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let cause = "wheelset 1 reached the edge of its contact table (6.2 mm from its rails' centre";
    assert!(stderr(&o).contains(cause), "{}", stderr(&o));
    let s = summary(dir.path());
    assert!(s["problems"][0].as_str().unwrap().starts_with(cause), "{s}");
    let end = s["end_time_s"].as_f64().unwrap();
    assert!(end > 1.0 && end < 6.0, "{end}");
    // The time series runs up to the stop.
    let csv = std::fs::read_to_string(dir.path().join("timeseries.csv")).unwrap();
    let last: f64 = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(last <= end && last > end - 0.02, "{last} against {end}");
    for file in ["events.csv", "scenario.toml", "plots"] {
        assert!(dir.path().join(file).exists(), "{file} written");
    }
}
