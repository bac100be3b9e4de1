//! `tractive optimise` end to end: a bad study refused with exit code 2 before anything runs or
//! is written; the ready gear-ratio study writes its optimum and the path of its search.

use std::path::Path;
use std::process::{Command, Output};

fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

#[test]
fn a_constraint_on_an_unknown_metric_is_refused_before_any_run() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.toml");
    std::fs::write(
        &study,
        "[objective]\nminimise = \"time_to_100_kmh_s\"\n\
         [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [3.5, 5.5]\n\
         [[constraint]]\nmetric = \"peak_current\"\nat_most = 600\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = tractive(&[
        "optimise",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("constraint[0].metric: the summary has no metric \"peak_current\""),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing written");
}

#[test]
fn the_gear_ratio_study_writes_its_optimum_and_its_search() {
    let dir = tempfile::tempdir().unwrap();
    let study = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies/gear_ratio_optimum.toml");
    let out = dir.path().join("out");
    let o = tractive(&[
        "optimise",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("optimum (run "), "{stdout}");
    assert!(stdout.contains("top_speed_kmh = "), "{stdout}");
    let optimum: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("optimum.json")).unwrap()).unwrap();
    let runs = optimum["runs"].as_u64().unwrap() as usize;
    let search = std::fs::read_to_string(out.join("search.csv")).unwrap();
    assert_eq!(search.lines().count(), runs + 1);
    assert!(search.starts_with("run,drive.gear_ratio,status,feasible,cost,"));
    let ratio = optimum["parameters"]["drive.gear_ratio"].as_f64().unwrap();
    let scenario = std::fs::read_to_string(out.join("scenario.toml")).unwrap();
    assert!(
        scenario.contains(&format!("gear_ratio = {ratio}")),
        "{ratio}"
    );
    for c in optimum["constraints"].as_array().unwrap() {
        assert_eq!(c["satisfied"], true, "{c}");
    }
}
