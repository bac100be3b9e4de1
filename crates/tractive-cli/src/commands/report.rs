//! `tractive report`: one self-contained HTML page of a run or a study directory.

use crate::atomic::replace_file;
use crate::error::CliError;
use crate::report;
use crate::stdout::outln;
use std::io::Write;
use std::path::Path;

/// What a directory holds, by the files that tell the kinds apart.
#[derive(Debug, PartialEq, Eq)]
enum Kind {
    /// `tractive run --out DIR`: `summary.json` beside `scenario.toml` and `events.csv`.
    Run,
    /// `tractive sweep --out DIR`: `study.csv` beside `study.toml`.
    Study,
}

/// The files only a run directory has, besides `summary.json`.
const RUN_FILES: [&str; 3] = ["scenario.toml", "events.csv", "timeseries.csv"];

/// Which kind of result `dir` is, or why it is neither.
fn kind(dir: &Path) -> Result<Kind, CliError> {
    let neither = |why: String| {
        CliError::Input(format!(
            "{}: {why}; give a run directory (`tractive run --out DIR`: summary.json, \
             scenario.toml, events.csv) or a study directory (`tractive sweep --out DIR`: \
             study.csv, study.toml)",
            dir.display()
        ))
    };
    if !dir.exists() {
        return Err(neither("no such directory".into()));
    }
    if !dir.is_dir() {
        return Err(neither("not a directory".into()));
    }
    if dir.join("study.csv").is_file() {
        return Ok(Kind::Study);
    }
    if dir.join("summary.json").is_file() {
        return Ok(Kind::Run);
    }
    if RUN_FILES.iter().any(|name| dir.join(name).exists()) {
        return Err(neither(
            "summary.json is missing, without which a run directory has no summary".into(),
        ));
    }
    Err(neither(
        "neither summary.json nor study.csv is in it".into(),
    ))
}

/// Write the report of `dir` to `out` (default `dir/report.html`) through a temporary file,
/// and say where it is.
pub fn report(dir: &Path, out: Option<&Path>) -> Result<(), CliError> {
    let html = match kind(dir)? {
        Kind::Run => report::run::page(dir)?,
        Kind::Study => report::study::page(dir)?,
    };
    let out = out.map_or_else(|| dir.join("report.html"), Path::to_path_buf);
    replace_file(&out, |w| w.write_all(html.as_bytes()))?;
    outln!("Report in {}", out.display())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kind_is_told_by_its_files_and_anything_else_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let message = |dir: &Path| kind(dir).err().unwrap().to_string();
        assert!(message(dir.path()).contains("neither summary.json nor study.csv"));
        assert!(message(&dir.path().join("absent")).contains("absent: no such directory"));
        let file = dir.path().join("file");
        std::fs::write(&file, "").unwrap();
        assert!(message(&file).contains("file: not a directory"));
        std::fs::write(dir.path().join("events.csv"), "").unwrap();
        assert!(message(dir.path()).contains("summary.json is missing"));
        std::fs::write(dir.path().join("summary.json"), "{}").unwrap();
        assert_eq!(kind(dir.path()).unwrap(), Kind::Run);
        std::fs::write(dir.path().join("study.csv"), "").unwrap();
        assert_eq!(kind(dir.path()).unwrap(), Kind::Study);
    }
}
