//! `tractive calibrate` end to end: a fit to a record made from a run writes its results and a
//! calibrated scenario that runs; a record without a mapped column is refused with exit code 2
//! before anything runs or is written.

use std::path::Path;
use std::process::{Command, Output};

/// Run the binary with `args`.
fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

/// `tractive calibrate STUDY --measured MEASURED --out OUT` with the further arguments `more`.
fn calibrate(study: &Path, measured: &Path, out: &Path, more: &[&str]) -> Output {
    let mut args = vec![
        "calibrate",
        study.to_str().unwrap(),
        "--measured",
        measured.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(more);
    tractive(&args)
}

/// The ready study: the armature inductance and the running resistance's constant term fitted
/// to 20 s of the default start-up on the longitudinal model.
fn ready_study() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies/calibrate_inductance.toml")
}

/// The ready study's `set`: 20 s of the default start-up on the longitudinal model, finely
/// sampled, a tight solver.
const SETTINGS: [&str; 4] = [
    "vehicle.model=longitudinal",
    "simulation.duration_s=20",
    "simulation.output_interval_s=0.01",
    "simulation.relative_tolerance=1e-6",
];

/// Writes `measured.csv` in `dir` (columns t_s, current_A, speed_kmh) from a run with an
/// inductance of 5 mH and a = 25 N/t, plus a small pseudo-random noise; the `--map`s given to
/// the fit are the study's own, so either source works.
fn measured(dir: &Path) -> std::path::PathBuf {
    let run = dir.join("truth");
    let mut args = vec!["run", "--quiet", "--out", run.to_str().unwrap()];
    let sets = [
        "motor.armature_inductance_h=0.005",
        "train.resistance.a_n_per_t=25",
        "simulation.signals=figures",
    ];
    for set in SETTINGS.iter().chain(&sets) {
        args.extend(["--set", set]);
    }
    let o = tractive(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let series = std::fs::read_to_string(run.join("timeseries.csv")).unwrap();
    let mut lines = series.lines();
    let titles: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |title: &str| titles.iter().position(|t| *t == title).unwrap();
    let (t, current, speed) = (column("t [s]"), column("I_t [A]"), column("speed [km/h]"));
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut noise = || {
        // xorshift64: a uniform number in [-1, 1).
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    let mut text = String::from("t_s,current_A,speed_kmh\n");
    for line in lines {
        let values: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        text.push_str(&format!(
            "{},{},{}\n",
            values[t],
            values[current] + 2.0 * noise(),
            values[speed] + 0.04 * noise()
        ));
    }
    let path = dir.join("measured.csv");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_fit_writes_its_results_and_a_calibrated_scenario_that_runs() {
    let dir = tempfile::tempdir().unwrap();
    let measured = measured(dir.path());
    let study = ready_study();
    let out = dir.path().join("calibration");
    let maps = ["--map", "I_t=current_A", "--map", "speed=speed_kmh"];
    let o = calibrate(&study, &measured, &out, &maps);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("motor.armature_inductance_h"), "{stdout}");
    assert!(stdout.contains("correlations:"), "{stdout}");

    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("calibration.json")).unwrap())
            .unwrap();
    let inductance = report["parameters"][0]["value"].as_f64().unwrap();
    let error = report["parameters"][0]["standard_error"].as_f64().unwrap();
    assert!(error > 0.0 && error.is_finite(), "{report}");
    assert!((0.001..0.02).contains(&inductance), "{report}");
    assert!(report["runs"].as_u64().unwrap() >= 3, "{report}");
    assert_eq!(report["signals"].as_array().unwrap().len(), 2);

    let residuals = std::fs::read_to_string(out.join("residuals.csv")).unwrap();
    let mut rows = residuals.lines();
    assert_eq!(
        rows.next().unwrap(),
        "t [s],I_t_measured [A],I_t_simulated [A],I_t_residual [A],\
         speed_measured [km/h],speed_simulated [km/h],speed_residual [km/h]"
    );
    assert_eq!(rows.count(), 2001);

    let calibrated = out.join("calibrated.toml");
    let scenario: toml::Table = std::fs::read_to_string(&calibrated)
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(
        scenario["motor"]["armature_inductance_h"].as_float(),
        Some(inductance)
    );
    let rerun = dir.path().join("rerun");
    let o = tractive(&[
        "run",
        calibrated.to_str().unwrap(),
        "--quiet",
        "--out",
        rerun.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(rerun.join("timeseries.csv").is_file());
}

#[test]
fn a_record_without_a_mapped_column_is_refused_before_anything_runs() {
    let dir = tempfile::tempdir().unwrap();
    let measured = dir.path().join("measured.csv");
    std::fs::write(&measured, "t_s,current_A\n0,0\n0.5,200\n1,300\n").unwrap();
    let study =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies/calibrate_inductance.toml");
    let out = dir.path().join("out");
    let o = calibrate(&study, &measured, &out, &[]);
    assert_eq!(o.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("no column `speed_kmh`"), "{stderr}");
    assert!(!out.exists(), "nothing written");
    let entries = std::fs::read_dir(dir.path()).unwrap().count();
    assert_eq!(
        entries, 1,
        "only the measured file: no temporary result left"
    );
}
