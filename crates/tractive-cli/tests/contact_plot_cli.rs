//! Integration tests of `tractive contact point --plot DIR`, running the built binary.

use std::path::Path;
use std::process::{Command, Output};

fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the tractive binary runs")
}

/// Runs `contact point` with `args` and `--plot dir`, expecting success.
fn plot(dir: &Path, args: &[&str]) -> String {
    let dir = dir.to_str().expect("a UTF-8 temporary path");
    let mut all = vec!["contact", "point", "--plot", dir];
    all.extend_from_slice(args);
    let out = tractive(&all);
    assert!(
        out.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The names of the files in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Asserts that `<stem>.svg` and `<stem>.png` in `dir` are a non-empty SVG and PNG, the SVG with
/// the texts `labels`.
fn assert_figure(dir: &Path, stem: &str, labels: &[&str]) {
    let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg")))
        .unwrap_or_else(|e| panic!("{stem}.svg: {e}; files {:?}", names(dir)));
    assert!(svg.starts_with("<svg") && svg.len() > 2000, "{stem}.svg");
    for label in labels {
        assert!(svg.contains(label), "{stem}.svg lacks {label}");
    }
    let png = std::fs::read(dir.join(format!("{stem}.png"))).unwrap();
    assert!(
        png.len() > 2000 && png.starts_with(b"\x89PNG\r\n\x1a\n"),
        "{stem}.png"
    );
}

/// The per-patch figures of `patch` (e.g. `left_tread`) and their labels.
fn assert_patch_figures(dir: &Path, patch: &str) {
    assert_figure(
        dir,
        &format!("{patch}_pressure"),
        &["p [MPa]", "p_max = ", "x, rolling direction [mm]"],
    );
    assert_figure(dir, &format!("{patch}_traction"), &["|q| [MPa]", "FASTSIM"]);
    assert_figure(
        dir,
        &format!("{patch}_stick_slip"),
        &["stick", "slip", "traction bound μp", "Traction [MPa]"],
    );
}

#[test]
fn a_tread_point_writes_the_figures_of_each_wheel_and_patch() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("figures");
    let stdout = plot(&dir, &["--y-mm", "2"]);
    for side in ["left", "right"] {
        assert_figure(
            &dir,
            &format!("{side}_contact"),
            &[
                "wheel",
                "rail",
                "tread patch",
                "Track y, + to the left [mm]",
            ],
        );
        assert_patch_figures(&dir, &format!("{side}_tread"));
    }
    // 2 wheels × (1 + 3 figures) × 2 formats, each listed on standard output.
    let files = names(&dir);
    assert_eq!(files.len(), 16, "{files:?}");
    for name in &files {
        assert!(stdout.contains(name.as_str()), "{name} not listed");
    }
    assert!(stdout.contains("figures written in"));
}

#[test]
fn a_flange_contact_gets_its_own_figures_with_either_normal_contact() {
    for normal in ["hertz", "semi-hertzian"] {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        plot(
            dir,
            &["--y-mm", "8", "--normal", normal, "--creep", "fastsim"],
        );
        assert_figure(dir, "left_contact", &["flange patch"]);
        assert_patch_figures(dir, "left_flange");
        assert_patch_figures(dir, "right_tread");
        assert!(
            !dir.join("left_tread_pressure.svg").exists(),
            "{normal}: {:?}",
            names(dir)
        );
    }
}

#[test]
fn two_tread_points_are_numbered() {
    let tmp = tempfile::tempdir().unwrap();
    plot(tmp.path(), &[]);
    for patch in ["left_tread_1", "left_tread_2"] {
        assert_patch_figures(tmp.path(), patch);
    }
}

#[test]
fn plot_onto_a_file_or_under_one_is_an_input_error_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("report.txt");
    std::fs::write(&file, "kept").unwrap();
    for target in [file.clone(), file.join("figures")] {
        let path = target.to_str().unwrap();
        let out = tractive(&["contact", "point", "--plot", path]);
        assert_eq!(out.status.code(), Some(2), "{path}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            stderr.contains(path) && stderr.contains("--plot"),
            "{stderr}"
        );
        assert!(out.stdout.is_empty(), "no report without its figures");
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "kept");
    assert_eq!(names(tmp.path()), ["report.txt"]);
}
