//! Where the output goes wrong: a full disk or a closed pipe on standard output, a signal in the
//! middle of a run, a result directory that already holds a result.

use std::path::Path;
use std::process::{Child, Command, Output, Stdio};

fn tractive() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Commands that print, each with arguments that make it succeed.
fn printing_commands(out: &Path) -> Vec<Vec<String>> {
    let out = out.to_str().expect("utf-8 path").to_string();
    [
        vec!["signals"],
        vec!["scenario", "default"],
        vec!["contact", "point"],
        vec!["run", "--out", &out, "--set", "simulation.duration_s=2"],
    ]
    .into_iter()
    .map(|args| args.into_iter().map(String::from).collect())
    .collect()
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_disk_on_standard_output_is_an_error_with_exit_code_1() {
    let dir = tempfile::tempdir().unwrap();
    for args in printing_commands(&dir.path().join("run")) {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = tractive().args(&args).stdout(full).output().unwrap();
        let message = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {message}");
        assert!(
            message.contains("error: cannot write to standard output")
                && !message.contains("panicked"),
            "{args:?}: {message}"
        );
    }
}

#[test]
fn a_closed_pipe_on_standard_output_ends_the_program_quietly() {
    let dir = tempfile::tempdir().unwrap();
    for args in printing_commands(&dir.path().join("run")) {
        let mut child = tractive()
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away before the program has started writing.
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert_eq!(stderr(&o), "", "{args:?}");
    }
}

/// Names in `dir` of temporary files or directories.
fn temporaries(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.starts_with(".tractive-"))
        .collect()
}

/// The temporary result directory of a run into `out`, once it appears (the run has started).
fn wait_for_temporary(out: &Path, child: &mut Child) -> std::path::PathBuf {
    loop {
        if let Some(name) = temporaries(out).first() {
            return out.join(name);
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before it was interrupted"
        );
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
}

fn send(signal: &str, child: &Child) {
    let status = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
}

/// A run long enough to be interrupted while it writes its 600 000-row time series.
fn long_run(out: &Path) -> Child {
    tractive()
        .args(["run", "--quiet", "--out", out.to_str().unwrap()])
        .args(["--set", "simulation.duration_s=600"])
        .args(["--set", "simulation.output_interval_s=0.001"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// A previous result in `out`, to be kept whole through an interrupted run.
fn previous_result(out: &Path) {
    let o = tractive()
        .args(["run", "--quiet", "--out", out.to_str().unwrap()])
        .args(["--set", "simulation.duration_s=2"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
}

fn snapshot(out: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    for dir in [out.to_path_buf(), out.join("plots")] {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_file() {
                files.push((path.display().to_string(), std::fs::read(&path).unwrap()));
            }
        }
    }
    files.sort();
    files
}

#[cfg(unix)]
#[test]
fn sigterm_while_the_results_are_written_keeps_the_previous_result_and_no_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    previous_result(&out);
    let before = snapshot(&out);
    let mut child = long_run(&out);
    let temporary = wait_for_temporary(&out, &mut child);
    // Wait until the time series is being written, then stop the run.
    while !temporary.join("timeseries.csv").exists() {
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    send("-TERM", &child);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(143), "{}", stderr(&o));
    assert_eq!(temporaries(&out), Vec::<String>::new());
    assert_eq!(temporaries(dir.path()), Vec::<String>::new());
    assert!(snapshot(&out) == before, "the previous result changed");
}

#[cfg(unix)]
#[test]
fn sigint_during_the_simulation_of_a_new_result_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("new");
    let mut child = long_run(&out);
    wait_for_temporary(dir.path(), &mut child);
    send("-INT", &child);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", stderr(&o));
    assert_eq!(temporaries(dir.path()), Vec::<String>::new());
    assert!(!out.exists());
}

#[test]
fn a_new_result_replaces_every_file_of_the_previous_one_and_keeps_other_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    previous_result(&out);
    std::fs::write(out.join("notes.txt"), "my notes").unwrap();
    // Where the old code failed half-way: a directory in the way of one result file.
    std::fs::remove_file(out.join("summary.json")).unwrap();
    std::fs::create_dir(out.join("summary.json")).unwrap();
    let o = tractive()
        .args(["run", "--quiet", "--out", out.to_str().unwrap()])
        .args(["--set", "simulation.duration_s=3"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let scenario = std::fs::read_to_string(out.join("scenario.toml")).unwrap();
    assert!(scenario.contains("duration_s = 3.0"), "{scenario}");
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    // 3 s at the default 0.05 s: 61 samples and the title row.
    assert_eq!(series.lines().count(), 62);
    assert!(out.join("summary.json").is_file());
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "my notes"
    );
    assert_eq!(temporaries(&out), Vec::<String>::new());
}
