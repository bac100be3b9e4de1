//! `tractive compare RUN --measured FILE` end to end: a "measured" record made from a run's own
//! time series, delayed by 0.7 s and with small deterministic noise, is aligned back and found
//! close; each kind of bad input is refused with exit code 2 and nothing written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the binary with `args`.
fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

/// A run of `duration` seconds into `dir/run`.
fn short_run(dir: &Path, duration: &str) -> PathBuf {
    let run = dir.join("run");
    let o = tractive(&[
        "run",
        "--quiet",
        "--set",
        &format!("simulation.duration_s={duration}"),
        "--out",
        run.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    run
}

/// The run's `t`, `I_t [A]` and `speed [km/h]` columns.
fn run_columns(run: &Path) -> Vec<[f64; 3]> {
    let text = std::fs::read_to_string(run.join("timeseries.csv")).unwrap();
    let mut lines = text.lines();
    let titles: Vec<&str> = lines.next().unwrap().split(',').collect();
    let index = |title: &str| titles.iter().position(|t| *t == title).unwrap();
    let (t, current, speed) = (index("t [s]"), index("I_t [A]"), index("speed [km/h]"));
    lines
        .map(|line| {
            let fields: Vec<f64> = line.split(',').map(|f| f.parse().unwrap()).collect();
            [fields[t], fields[current], fields[speed]]
        })
        .collect()
}

/// A measured record `t_s,current_A,v_kmh`: the run delayed by `delay` seconds, the current
/// with a deterministic noise of up to ±2 A, the speed with up to ±0.05 km/h.
fn measured_file(run: &Path, path: &Path, delay: f64) {
    let mut text = String::from("t_s,note,current_A,v_kmh\n");
    for (k, [t, current, speed]) in run_columns(run).into_iter().enumerate() {
        let noise = (k as f64 * 12.9898).sin();
        text.push_str(&format!(
            "{},x,{},{}\n",
            t + delay,
            current + 2.0 * noise,
            speed - 0.05 * noise
        ));
    }
    std::fs::write(path, text).unwrap();
}

/// The JSON file at `path`.
fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn a_delayed_noisy_copy_of_a_run_is_aligned_back_and_found_close() {
    let dir = tempfile::tempdir().unwrap();
    let run = short_run(dir.path(), "20");
    let measured = dir.path().join("measured.csv");
    measured_file(&run, &measured, 0.7);
    let out = dir.path().join("cmp");
    let o = tractive(&[
        "compare",
        run.to_str().unwrap(),
        "--measured",
        measured.to_str().unwrap(),
        "--map",
        "I_t=current_A",
        "--map",
        "speed=v_kmh",
        "--shift",
        "auto",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("shift 0.70"), "{stdout}");
    assert!(stdout.contains("I_t          current_A"), "{stdout}");
    let report = json(&out.join("comparison.json"));
    let shift = report["shift"]["seconds"].as_f64().unwrap();
    assert!((shift - 0.7).abs() < 0.05, "{report}");
    assert_eq!(report["shift"]["method"], "auto");
    assert!(report["shift"]["correlation"].as_f64().unwrap() > 0.99);
    let current = &report["signals"][0];
    assert_eq!(current["simulated"], "I_t");
    assert_eq!(current["unit"], "A");
    assert!(current["rms"].as_f64().unwrap() < 3.0, "{current}");
    assert!(
        current["max_abs_error"].as_f64().unwrap() < 10.0,
        "{current}"
    );
    assert!(current["nrms"].as_f64().unwrap() < 0.01, "{current}");
    let speed = &report["signals"][1];
    assert_eq!(speed["measured"], "v_kmh");
    assert!(speed["rms"].as_f64().unwrap() < 0.1, "{speed}");
    // The overlap after the shift is the whole run but its first 0.05 s sample or so.
    let samples = current["samples"].as_u64().unwrap();
    assert!((395..=401).contains(&samples), "{current}");
    let figure = std::fs::read_to_string(out.join("fig06_main_current.svg")).unwrap();
    assert!(
        figure.contains("measured.csv"),
        "the measured trace is in the legend"
    );

    let given = dir.path().join("given");
    let o = tractive(&[
        "compare",
        run.to_str().unwrap(),
        "--measured",
        measured.to_str().unwrap(),
        "--map",
        "I_t=current_A",
        "--shift",
        "0.7",
        "--out",
        given.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report = json(&given.join("comparison.json"));
    assert_eq!(report["shift"]["method"], "given");
    assert_eq!(report["shift"]["seconds"].as_f64(), Some(0.7));
    // Aligned exactly, only the noise is left: RMS of 2·sin, about √2 A.
    let rms = report["signals"][0]["rms"].as_f64().unwrap();
    assert!((rms - 2.0f64.sqrt()).abs() < 0.2, "{report}");
}

#[test]
fn bad_input_is_refused_with_exit_code_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let run = short_run(dir.path(), "3");
    let good = dir.path().join("measured.csv");
    measured_file(&run, &good, 0.2);
    let write = |name: &str, text: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        path
    };
    let backwards = write("backwards.csv", "t_s,current_A\n0,1\n1,2\n0.5,3\n");
    let nan = write("nan.csv", "t_s,current_A\n0,1\nNaN,2\n1,3\n");
    let far = write("far.csv", "t_s,current_A\n100,1\n101,2\n102,1\n");
    let cases: [(&Path, &[&str], &str); 7] = [
        (&good, &["--map", "I_t=amps"], "no column `amps`"),
        (&backwards, &["--map", "I_t=current_A"], "line 4: time 0.5"),
        (
            &nan,
            &["--map", "I_t=current_A"],
            "value `NaN` in column `t_s`",
        ),
        (&far, &["--map", "I_t=current_A"], "do not overlap"),
        (
            &good,
            &["--map", "I_t=current_A", "--shift", "50"],
            "no overlap",
        ),
        (&good, &["--map", "I_t"], "has no `=`"),
        (
            &good,
            &["--map", "I_x=current_A"],
            "no simulated signal `I_x`",
        ),
    ];
    for (measured, options, message) in cases {
        let out = dir.path().join("out");
        let mut args = vec![
            "compare",
            run.to_str().unwrap(),
            "--measured",
            measured.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(options);
        let o = tractive(&args);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{options:?}: {stderr}");
        assert!(stderr.contains(message), "{options:?}: {stderr}");
        assert!(!out.exists(), "{options:?}: nothing written");
    }
}
