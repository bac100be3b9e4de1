//! The study file as written: TOML read into plain structs, unknown keys refused. What each
//! `[[vary]]` entry means is decided in [`super::dimension`], so that all its problems can be
//! reported with their paths.

use std::path::Path;

use serde::de::DeserializeOwned;
use serde::Deserialize;
use toml::Value;

use super::error::StudyError;

/// A study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StudyFile {
    /// Base scenario file, relative to the study file; absent for the embedded default.
    pub base: Option<String>,
    /// `path=value` overrides applied to every case.
    #[serde(default)]
    pub set: Vec<String>,
    /// What varies; several entries combine as a cartesian grid.
    #[serde(default)]
    pub vary: Vec<VaryEntry>,
    /// Count a case whose overload relay tripped as failed.
    #[serde(default)]
    pub fail_on_overload_trip: bool,
    /// The summary metrics the table and the plots show; the four key ones when absent.
    #[serde(default)]
    pub metrics: Vec<String>,
}

/// One `[[vary]]` entry, every form's keys optional: which form it is follows from the keys
/// given.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VaryEntry {
    /// The scenario path of a list, a range or random samples.
    pub path: Option<String>,
    /// The scenario paths of paired lists.
    pub paths: Option<Vec<String>>,
    /// The values of a list, or the rows of paired lists (one array per case).
    pub values: Option<Vec<Value>>,
    /// First value of a range.
    pub from: Option<f64>,
    /// Last value of a range.
    pub to: Option<f64>,
    /// Number of values of a range, both ends included.
    pub steps: Option<i64>,
    /// Bounds `[lo, hi]` of uniform random samples.
    pub uniform: Option<Vec<f64>>,
    /// Mean and standard deviation `[mean, sd]` of normal random samples.
    pub normal: Option<Vec<f64>>,
    /// Number of random samples.
    pub samples: Option<i64>,
    /// Seed of the random samples.
    pub seed: Option<u64>,
}

/// Read the study file at `path`: its name as messages give it, and its text.
fn read(path: &Path) -> Result<(String, String), StudyError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| StudyError::single(&origin, "", format!("cannot read the study file: {e}")))?;
    Ok((origin, text))
}

/// Read the study file at `path` and check it with `from_text`, a relative `base` taken from
/// the study file's directory.
pub(super) fn load<T>(
    path: &Path,
    from_text: fn(&str, &str, &Path) -> Result<T, StudyError>,
) -> Result<T, StudyError> {
    let (origin, text) = read(path)?;
    from_text(&origin, &text, path.parent().unwrap_or(Path::new("")))
}

/// Parse study text named `origin` as TOML into `T`, a problem named by its place in the file.
pub(super) fn parse<T: DeserializeOwned>(origin: &str, text: &str) -> Result<T, StudyError> {
    let table = text.parse::<toml::Table>().map_err(|e| {
        StudyError::single(
            origin,
            "",
            format!("not valid TOML: {}", e.to_string().trim_end()),
        )
    })?;
    serde_path_to_error::deserialize(Value::Table(table)).map_err(|e| {
        let path = e.path().to_string();
        let message = e.into_inner().to_string();
        let first = message
            .lines()
            .next()
            .unwrap_or_default()
            .trim()
            .to_string();
        StudyError::single(origin, if path == "." { "" } else { &path }, first)
    })
}
