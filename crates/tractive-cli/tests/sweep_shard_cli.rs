//! `tractive sweep --shard I/N` and `tractive sweep merge`: the shares of a study joined give
//! the results of one run of the whole study; bad shard specs and shares that do not fit are
//! refused with exit code 2.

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

/// Five cases, the second failing, short runs.
const STUDY: &str = "set = [\"simulation.duration_s=20\"]\n\
    [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, -1.0, 4.5, 5.0, 5.5]\n";

fn text(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn sweep(study: &Path, out: &Path, shard: Option<&str>) -> Output {
    let mut args = vec!["sweep", study.to_str().unwrap(), "--quiet", "--jobs", "1"];
    args.extend(["--out", out.to_str().unwrap()]);
    if let Some(spec) = shard {
        args.extend(["--shard", spec]);
    }
    tractive(&args)
}

#[test]
fn three_shares_merged_give_the_results_of_the_whole_study() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.toml");
    std::fs::write(&study, STUDY).unwrap();
    assert!(sweep(&study, &dir.path().join("full"), None)
        .status
        .success());
    let mut shares = Vec::new();
    for spec in ["1/3", "2/3", "3/3"] {
        let out = dir.path().join(format!("share{}", &spec[..1]));
        let o = sweep(&study, &out, Some(spec));
        assert!(o.status.success(), "{spec}: {}", stderr(&o));
        shares.push(out.to_str().unwrap().to_string());
    }
    assert_eq!(
        text(&dir.path().join("share2/study.csv")).lines().count(),
        1 + 2
    );
    let merged = dir.path().join("merged");
    let mut args = vec![
        "sweep",
        "merge",
        "--quiet",
        "--out",
        merged.to_str().unwrap(),
    ];
    args.extend(shares.iter().map(String::as_str));
    let o = tractive(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let full = dir.path().join("full");
    for file in [
        "study.csv",
        "study.toml",
        "cases/0002/error.txt",
        "cases/0005/summary.json",
    ] {
        assert_eq!(text(&merged.join(file)), text(&full.join(file)), "{file}");
    }
    assert!(merged.join("plots").is_dir());
}

#[test]
fn a_bad_shard_spec_is_refused_with_its_rule() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.toml");
    std::fs::write(&study, STUDY).unwrap();
    let out = dir.path().join("out");
    for (spec, rule) in [
        ("0/3", "--shard 0/3: I must be from 1 to N = 3, got 0"),
        ("4/3", "--shard 4/3: I must be from 1 to N = 3, got 4"),
        ("x", "--shard x: must be I/N, share I of N, e.g. 2/3"),
    ] {
        let o = sweep(&study, &out, Some(spec));
        assert_eq!(o.status.code(), Some(2), "{spec}");
        assert!(stderr(&o).contains(rule), "{spec}: {}", stderr(&o));
        assert!(!out.exists(), "{spec}: nothing is written");
    }
}

#[test]
fn shares_that_miss_cases_or_come_from_another_study_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.toml");
    std::fs::write(&study, STUDY).unwrap();
    let other = dir.path().join("other.toml");
    std::fs::write(&other, STUDY.replace("5.5", "6.0")).unwrap();
    let share = |study: &Path, name: &str, spec: &str| {
        let out = dir.path().join(name);
        assert!(sweep(study, &out, Some(spec)).status.success());
        out.to_str().unwrap().to_string()
    };
    let first = share(&study, "a", "1/2");
    let foreign = share(&other, "b", "2/2");
    let merged = dir.path().join("merged");
    let merge = |dirs: &[&str]| {
        let mut args = vec![
            "sweep",
            "merge",
            "--quiet",
            "--out",
            merged.to_str().unwrap(),
        ];
        args.extend(dirs);
        tractive(&args)
    };
    let o = merge(&[&first]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("2 of 5 cases are in no part: 2, 4"),
        "{}",
        stderr(&o)
    );
    let o = merge(&[&first, &foreign]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("a different study"), "{}", stderr(&o));
    assert!(!merged.exists());
}
