//! `tractive report` end to end: the page of a real run and of a real study holds every figure,
//! every summary value and nothing fetched from elsewhere; bad directories are refused with
//! exit code 2 and no page written.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Command, Output};

/// Runs the binary with `args`.
fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

/// Runs `args` and asserts that it succeeded.
fn succeed(args: &[&str]) {
    let o = tractive(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Runs `tractive report DIR` and asserts that it failed with exit code 2, naming `DIR`; returns
/// the message.
fn refused(dir: &Path) -> String {
    let o = tractive(&["report", dir.to_str().unwrap()]);
    let message = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{message}");
    assert!(message.contains(dir.to_str().unwrap()), "{message}");
    message
}

/// The figures of a result: the stems of the SVG and PNG files in `dir/plots`.
fn figure_stems(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir.join("plots"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "svg" || e == "png"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect()
}

/// Every number of a summary (its members and those of its groups, a level down) with its
/// dotted name, as a study table names it.
fn numbers(summary: &serde_json::Value) -> Vec<(String, f64)> {
    let mut numbers = Vec::new();
    for (key, value) in summary.as_object().unwrap() {
        let members: Vec<(String, &serde_json::Value)> = match value.as_object() {
            Some(group) => group
                .iter()
                .map(|(k, v)| (format!("{key}.{k}"), v))
                .collect(),
            None => vec![(key.clone(), value)],
        };
        numbers.extend(
            members
                .into_iter()
                .filter_map(|(path, v)| Some((path, v.as_f64()?))),
        );
    }
    numbers
}

/// Asserts what every page must be: whole, with one image per figure file stem and no web
/// address.
fn assert_page(html: &str, dir: &Path) {
    assert!(html.starts_with("<!DOCTYPE html>") && html.ends_with("</html>\n"));
    let figures = figure_stems(dir);
    assert!(!figures.is_empty());
    assert_eq!(html.matches("<img ").count(), figures.len());
    for stem in &figures {
        assert!(
            html.contains(&format!("<code>plots/{stem}.svg</code>")),
            "{stem}"
        );
    }
    assert!(!html.contains("http://") && !html.contains("https://"));
}

#[test]
fn the_page_of_a_run_has_every_figure_every_summary_value_the_events_and_the_scenario() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let run_arg = run.to_str().unwrap();
    succeed(&[
        "run",
        "--out",
        run_arg,
        "--quiet",
        "--set",
        "simulation.duration_s=5",
    ]);
    succeed(&["report", run_arg]);
    let html = std::fs::read_to_string(run.join("report.html")).unwrap();
    assert_page(&html, &run);
    assert!(html.contains("<title>EU07 start-up, 224 t train"), "title");
    assert!(html.contains("Fig. 6 of the paper: Main circuit current"));

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap()).unwrap();
    let numbers = numbers(&summary);
    assert!(numbers.len() > 80, "{}", numbers.len());
    for (path, value) in numbers {
        let row = format!("title=\"{value}\"");
        let name = format!("<code>{path}</code>");
        let at = html
            .find(&name)
            .unwrap_or_else(|| panic!("{path} is missing"));
        let line_start = html[..at].rfind("<tr>").unwrap();
        assert!(html[line_start..at].contains(&row), "{path}: {value}");
    }

    let events = std::fs::read_to_string(run.join("events.csv")).unwrap();
    let event_rows = events.lines().count() - 1;
    assert!(event_rows > 0);
    assert!(html.contains(&format!("Events ({event_rows}, events.csv)")));
    let tbody_rows = html
        .split("<h2>Events")
        .nth(1)
        .unwrap()
        .split("</table>")
        .next()
        .unwrap();
    assert_eq!(tbody_rows.matches("<tr>").count(), event_rows + 1);
    assert!(
        html.contains("<pre>name = &quot;EU07 start-up"),
        "the scenario, escaped"
    );
}

#[test]
fn the_page_of_a_study_has_every_figure_and_marks_the_failed_case() {
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.toml");
    std::fs::write(
        &study,
        "set = [\"simulation.duration_s=5\"]\n\
         [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, -2.0, 5.0]\n",
    )
    .unwrap();
    let sweep = dir.path().join("sweep");
    let sweep_arg = sweep.to_str().unwrap();
    succeed(&[
        "sweep",
        study.to_str().unwrap(),
        "--out",
        sweep_arg,
        "--quiet",
    ]);
    let page = dir.path().join("elsewhere/study.html");
    succeed(&["report", sweep_arg, "--out", page.to_str().unwrap()]);
    assert!(!sweep.join("report.html").exists());
    let html = std::fs::read_to_string(&page).unwrap();
    assert_page(&html, &sweep);
    assert!(html.contains("<title>Study over drive.gear_ratio</title>"));
    assert!(html.contains("peak I [A] against drive.gear_ratio"));
    let cases = html.split("<h2>Cases").nth(1).unwrap();
    assert_eq!(cases.matches("<tr class=\"failed\">").count(), 1);
    assert_eq!(cases.matches("<tr>").count(), 1 + 2);
    assert!(html.contains("<th>Failed</th><td class=\"number\">1</td>"));
}

#[test]
fn a_missing_or_empty_directory_or_a_run_without_its_summary_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    assert!(refused(&dir.path().join("absent")).contains("no such directory"));
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    assert!(refused(&empty).contains("neither summary.json nor study.csv"));
    let run = dir.path().join("run");
    succeed(&[
        "run",
        "--out",
        run.to_str().unwrap(),
        "--quiet",
        "--set",
        "simulation.duration_s=3",
    ]);
    std::fs::write(run.join("summary.json"), "{\"scenario\": 1").unwrap();
    assert!(refused(&run).contains("summary.json: not the summary of a run"));
    std::fs::remove_file(run.join("summary.json")).unwrap();
    assert!(refused(&run).contains("summary.json is missing"));
    for checked in [&empty, &run] {
        let left: Vec<_> = std::fs::read_dir(checked)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .filter(|name| {
                name.to_string_lossy().contains("report")
                    || name.to_string_lossy().ends_with(".part")
            })
            .collect();
        assert!(left.is_empty(), "{left:?}");
    }
    assert!(!dir.path().join("absent").exists());
}
