//! One varied dimension of a study: what a `[[vary]]` entry means, checked, as the rows of
//! values it gives (one row per position along the dimension, one value per path).

use super::error::StudyIssue;
use super::file::VaryEntry;
use super::random::SplitMix64;
use serde::Serialize;
use toml::Value;

/// The forms a `[[vary]]` entry can take, for messages.
const FORMS: &str = "give one of: `path` with `values`; `path` with `from`, `to`, `steps`; \
     `paths` with `values`; `path` with `uniform` or `normal`, `samples`, `seed`";

/// A varied dimension: its scenario paths and, per position, a value for each path. It is
/// also the resolved form of every `[[vary]]` entry written to the resolved study (paired
/// lists), so a resolved study gives the same cases again.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Dimension {
    /// Scenario paths, e.g. `drive.gear_ratio`.
    pub paths: Vec<String>,
    /// One row per position, one value per path.
    pub values: Vec<Vec<Value>>,
}

impl Dimension {
    /// Read the `[[vary]]` entry at `place` (e.g. `vary[0]`); every problem goes to `issues`.
    pub(super) fn from_entry(
        place: &str,
        entry: &VaryEntry,
        issues: &mut Vec<StudyIssue>,
    ) -> Option<Dimension> {
        let mut report = |key: &str, message: String| {
            issues.push(StudyIssue {
                path: format!("{place}{key}"),
                message,
            })
        };
        let is_range = entry.from.is_some() || entry.to.is_some() || entry.steps.is_some();
        let is_random = entry.uniform.is_some()
            || entry.normal.is_some()
            || entry.samples.is_some()
            || entry.seed.is_some();
        let is_paired = entry.paths.is_some();
        let is_list = entry.values.is_some() && !is_paired;
        let forms = [is_range, is_random, is_paired, is_list];
        if forms.iter().filter(|&&f| f).count() != 1 {
            report("", FORMS.to_string());
            return None;
        }
        if is_paired {
            if entry.path.is_some() {
                report(".path", "paired lists name their paths in `paths`".into());
                return None;
            }
            return paired(entry, &mut report);
        }
        let Some(path) = entry.path.clone() else {
            report(".path", "missing: the scenario path to vary".into());
            return None;
        };
        let column = if is_list {
            list(entry, &mut report)
        } else if is_range {
            range(entry, &mut report)
        } else {
            random(entry, &mut report)
        }?;
        Some(Dimension {
            paths: vec![path],
            values: column.into_iter().map(|v| vec![v]).collect(),
        })
    }

    /// Number of positions along the dimension.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether the dimension has no position (never so for a checked one).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// Where an entry's problems go: the key within the entry and the message.
type Report<'a> = dyn FnMut(&str, String) + 'a;

/// The values of a list.
fn list(entry: &VaryEntry, report: &mut Report<'_>) -> Option<Vec<Value>> {
    let values = entry.values.clone().unwrap_or_default();
    if values.is_empty() {
        report(".values", "must hold at least one value".into());
        return None;
    }
    let mut fine = true;
    for (i, value) in values.iter().enumerate() {
        fine &= check_scalar(&format!(".values[{i}]"), value, report);
    }
    fine.then_some(values)
}

/// The rows of paired lists: one array per case, as long as `paths`.
fn paired(entry: &VaryEntry, report: &mut Report<'_>) -> Option<Dimension> {
    let paths = entry.paths.clone().unwrap_or_default();
    if paths.is_empty() {
        report(".paths", "must name at least one scenario path".into());
        return None;
    }
    let Some(rows) = &entry.values else {
        report(".values", "missing: one array of values per case".into());
        return None;
    };
    if rows.is_empty() {
        report(".values", "must hold at least one row".into());
        return None;
    }
    let mut fine = true;
    let mut values = Vec::with_capacity(rows.len());
    for (i, row) in rows.iter().enumerate() {
        let Some(row) = row.as_array() else {
            report(
                &format!(".values[{i}]"),
                format!("must be an array of {} values, got {row}", paths.len()),
            );
            fine = false;
            continue;
        };
        if row.len() != paths.len() {
            report(
                &format!(".values[{i}]"),
                format!(
                    "has {} values but `paths` names {}: paired lists need one value per path",
                    row.len(),
                    paths.len()
                ),
            );
            fine = false;
        }
        for (j, value) in row.iter().enumerate() {
            fine &= check_scalar(&format!(".values[{i}][{j}]"), value, report);
        }
        values.push(row.clone());
    }
    fine.then_some(Dimension { paths, values })
}

/// Evenly spaced values from `from` to `to`, both included.
fn range(entry: &VaryEntry, report: &mut Report<'_>) -> Option<Vec<Value>> {
    let mut fine = true;
    for (key, given) in [
        ("from", entry.from.is_some()),
        ("to", entry.to.is_some()),
        ("steps", entry.steps.is_some()),
    ] {
        if !given {
            report(
                &format!(".{key}"),
                "missing: a range needs from, to and steps".into(),
            );
            fine = false;
        }
    }
    let (Some(from), Some(to), Some(steps)) = (entry.from, entry.to, entry.steps) else {
        return None;
    };
    for (key, value) in [("from", from), ("to", to)] {
        if !value.is_finite() {
            report(&format!(".{key}"), format!("must be finite, got {value}"));
            fine = false;
        }
    }
    if steps < 2 {
        report(
            ".steps",
            format!("must be at least 2 (the range includes both ends), got {steps}"),
        );
        fine = false;
    }
    if !fine {
        return None;
    }
    let last = (steps - 1) as f64;
    Some(
        (0..steps)
            .map(|i| Value::Float(from + (to - from) * i as f64 / last))
            .collect(),
    )
}

/// Seeded uniform or normal samples.
fn random(entry: &VaryEntry, report: &mut Report<'_>) -> Option<Vec<Value>> {
    let mut fine = true;
    let law = match (&entry.uniform, &entry.normal) {
        (Some(bounds), None) => Some(("uniform", bounds)),
        (None, Some(moments)) => Some(("normal", moments)),
        (None, None) => {
            report(
                "",
                "random samples need `uniform = [lo, hi]` or `normal = [mean, sd]`".into(),
            );
            None
        }
        (Some(_), Some(_)) => {
            report("", "give `uniform` or `normal`, not both".into());
            None
        }
    };
    if let Some((key, pair)) = law {
        if pair.len() != 2 || pair.iter().any(|x| !x.is_finite()) {
            report(&format!(".{key}"), "must be two finite numbers".into());
            fine = false;
        } else if key == "uniform" && pair[0] >= pair[1] {
            report(
                ".uniform",
                format!("lo must be below hi, got [{}, {}]", pair[0], pair[1]),
            );
            fine = false;
        } else if key == "normal" && pair[1] <= 0.0 {
            report(".normal", format!("sd must be > 0, got {}", pair[1]));
            fine = false;
        }
    }
    match entry.samples {
        None => {
            report(".samples", "missing: the number of random samples".into());
            fine = false;
        }
        Some(n) if n < 1 => {
            report(".samples", format!("must be at least 1, got {n}"));
            fine = false;
        }
        Some(_) => {}
    }
    if entry.seed.is_none() {
        report(
            ".seed",
            "missing: random samples are drawn from a given seed".into(),
        );
        fine = false;
    }
    let (Some((key, pair)), Some(samples), Some(seed)) = (law, entry.samples, entry.seed) else {
        return None;
    };
    if !fine {
        return None;
    }
    let mut stream = SplitMix64::new(seed);
    Some(
        (0..samples)
            .map(|_| {
                Value::Float(if key == "uniform" {
                    stream.uniform(pair[0], pair[1])
                } else {
                    stream.normal(pair[0], pair[1])
                })
            })
            .collect(),
    )
}

/// A value must be a number, a string or a boolean (it becomes a `path=value` override).
fn check_scalar(key: &str, value: &Value, report: &mut Report<'_>) -> bool {
    match value {
        Value::Integer(_) | Value::Float(_) | Value::String(_) | Value::Boolean(_) => true,
        other => {
            report(
                key,
                format!("must be a number, a string or a boolean, got {other}"),
            );
            false
        }
    }
}
