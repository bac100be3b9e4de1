//! Studies: many runs of one scenario with some of its values varied.
//!
//! A study file names a base scenario (a file, or the embedded default), overrides applied to
//! every case (`set`), and what varies (`[[vary]]`: a list, a range, paired lists or seeded
//! random samples); several entries combine as a cartesian grid. [`Study::load`] checks the
//! whole file and builds every case's scenario before anything runs: a problem with the file
//! (an unknown key, a bad range, an override path the scenario does not have) is a
//! [`StudyError`] naming its place; a bad value in one case fails that case only. Cases then run
//! in parallel ([`Study::run`]) with no time series recorded, unless the study sets
//! `simulation.signals`; [`StudyTable`] lays the results out one row per case. A study can
//! also be cut into shares ([`Shard`]) or sent away case by case ([`ShippedCase`]), and the
//! parts joined again into the same table ([`StudyTable::merge`]).

mod base;
pub mod calibrate;
mod case;
mod dimension;
mod error;
mod file;
mod list;
mod merge;
pub mod optimise;
mod random;
pub mod resume;
mod run;
mod shard;
mod shipped;
mod table;

pub use case::Case;
pub use dimension::Dimension;
pub use error::{StudyError, StudyIssue};
pub use merge::{MergeError, TablePart};
pub use optimise::Optimisation;
pub use random::SplitMix64;
pub use run::{CaseResult, CaseStatus, WorkersError};
pub use shard::{Shard, ShardError};
pub use shipped::ShippedCase;
pub use table::{Cell, ColumnKind, StudyTable};

use crate::scenario::{name_with_overrides, Scenario, ScenarioError, SignalSet};
use base::sets_signals;
use file::StudyFile;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// A checked study with every case ready to run.
#[derive(Debug, Clone)]
pub struct Study {
    /// The study file, as named in messages.
    pub origin: String,
    /// The base scenario file, `None` for the embedded default.
    pub base: Option<PathBuf>,
    /// Overrides applied to every case.
    pub set: Vec<String>,
    /// What varies, in the order of the study file.
    pub dimensions: Vec<Dimension>,
    /// Whether an overload trip fails a case.
    pub fail_on_overload_trip: bool,
    /// The summary metrics the table and the plots show, in order.
    pub metrics: Vec<String>,
    /// The cases, in grid order.
    pub cases: Vec<Case>,
}

/// The metrics a study shows unless its file names others: the time to 80 km/h, the peak main
/// current, the energy from the line and the final speed.
pub const DEFAULT_METRICS: [&str; 4] = [
    "time_to_80_kmh_s",
    "peak_main_current_a",
    "energy_from_line_mj",
    "final_speed_kmh",
];

/// The study as resolved, for `study.toml` beside the results: the base as an absolute path and
/// every dimension as paired lists of its values (random samples drawn), so that loading it
/// again gives the same cases.
#[derive(Serialize)]
struct ResolvedStudy<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    base: Option<String>,
    set: &'a [String],
    fail_on_overload_trip: bool,
    metrics: &'a [String],
    vary: &'a [Dimension],
}

/// Each of `metrics` must be a summary metric of a run of `scenario` (a column of the table).
fn check_metrics(metrics: &[String], scenario: &Scenario, issues: &mut Vec<StudyIssue>) {
    let known = table::metric_names(scenario);
    for (i, metric) in metrics.iter().enumerate() {
        if !known.contains(metric) {
            issues.push(StudyIssue {
                path: format!("metrics[{i}]"),
                message: format!(
                    "\"{metric}\" is not a summary metric (a numeric column of study.csv, e.g. \
                     time_to_100_kmh_s, rms_main_current_a, energy_per_tonne_km_wh)"
                ),
            });
        }
    }
}

impl Study {
    /// Read and check a study file; a relative `base` is taken from the study file's directory.
    pub fn load(path: &Path) -> Result<Study, StudyError> {
        file::load(path, Study::from_text)
    }

    /// Check study text named `origin`, with a relative `base` taken from `dir`.
    pub fn from_text(origin: &str, text: &str, dir: &Path) -> Result<Study, StudyError> {
        let file: StudyFile = file::parse(origin, text)?;
        let mut issues = Vec::new();
        let base = file.base.as_ref().map(|b| dir.join(b));
        let base_text = match &base {
            Some(path) => match std::fs::read_to_string(path) {
                Ok(text) => Some(text),
                Err(e) => {
                    issues.push(StudyIssue {
                        path: "base".into(),
                        message: format!("cannot read {}: {e}", path.display()),
                    });
                    None
                }
            },
            None => None,
        };
        let dimensions: Vec<Dimension> = file
            .vary
            .iter()
            .enumerate()
            .filter_map(|(i, entry)| {
                Dimension::from_entry(&format!("vary[{i}]"), entry, &mut issues)
            })
            .collect();
        if issues.is_empty() {
            let source = base.as_ref().zip(base_text.as_deref());
            let source = source.map(|(path, text)| (path.display().to_string(), text));
            let base_dir = base.as_deref().and_then(Path::parent);
            match Scenario::from_sources_in(base_dir, source, &file.set) {
                Ok(scenario) => check_metrics(&file.metrics, &scenario, &mut issues),
                Err(e) => {
                    let place = if file.set.is_empty() { "base" } else { "set" };
                    for line in e.to_string().lines() {
                        issues.push(StudyIssue {
                            path: place.into(),
                            message: line.to_string(),
                        });
                    }
                }
            }
        }
        if !issues.is_empty() {
            return Err(StudyError {
                origin: origin.to_string(),
                issues,
            });
        }
        let source = base.as_ref().zip(base_text.as_deref());
        let source = source.map(|(path, text)| (path.display().to_string(), text));
        let mut cases = Vec::new();
        for (i, inputs) in case::grid(&dimensions).into_iter().enumerate() {
            let mut case = Case {
                number: i + 1,
                inputs,
                scenario: Err(String::new()),
            };
            let overrides: Vec<String> = file.set.iter().cloned().chain(case.overrides()).collect();
            let base_dir = base.as_deref().and_then(Path::parent);
            case.scenario = match Scenario::from_sources_in(base_dir, source.clone(), &overrides) {
                Ok(mut scenario) => {
                    scenario.name = name_with_overrides(&scenario.name, &overrides);
                    if !overrides.iter().any(|o| sets_signals(o)) {
                        scenario.simulation.signals = SignalSet::SummaryOnly;
                    }
                    Ok(scenario)
                }
                Err(e) => {
                    misplaced_paths(&e, &dimensions, &mut issues);
                    Err(e.to_string())
                }
            };
            cases.push(case);
        }
        if !issues.is_empty() {
            let mut distinct: Vec<StudyIssue> = Vec::new();
            for issue in issues {
                if !distinct.contains(&issue) {
                    distinct.push(issue);
                }
            }
            return Err(StudyError {
                origin: origin.to_string(),
                issues: distinct,
            });
        }
        Ok(Study {
            origin: origin.to_string(),
            base,
            set: file.set,
            dimensions,
            fail_on_overload_trip: file.fail_on_overload_trip,
            metrics: if file.metrics.is_empty() {
                DEFAULT_METRICS.map(String::from).to_vec()
            } else {
                file.metrics
            },
            cases,
        })
    }

    /// The study as resolved, as TOML (every entry as paired lists of the values used).
    pub fn resolved_toml(&self) -> String {
        let base = self.base.as_ref().map(|b| {
            std::path::absolute(b)
                .unwrap_or_else(|_| b.clone())
                .display()
                .to_string()
        });
        let resolved = ResolvedStudy {
            base,
            set: &self.set,
            fail_on_overload_trip: self.fail_on_overload_trip,
            metrics: &self.metrics,
            vary: &self.dimensions,
        };
        toml::to_string(&resolved).unwrap_or_else(|e| format!("# could not serialise: {e}\n"))
    }

    /// The varied scenario paths, in the order of the cases' inputs.
    pub fn varied_paths(&self) -> Vec<&str> {
        self.dimensions
            .iter()
            .flat_map(|d| d.paths.iter().map(String::as_str))
            .collect()
    }
}

/// Turn what in a case's scenario error is a fault of the study file (an override path the
/// scenario does not have, a malformed path) into issues at the `[[vary]]` entry concerned.
fn misplaced_paths(error: &ScenarioError, dimensions: &[Dimension], issues: &mut Vec<StudyIssue>) {
    let entry_of = |scenario_path: &str| {
        dimensions
            .iter()
            .position(|d| {
                d.paths
                    .iter()
                    .any(|p| p == scenario_path || p.starts_with(&format!("{scenario_path}.")))
            })
            .map_or_else(|| "vary".to_string(), |i| format!("vary[{i}]"))
    };
    match error {
        ScenarioError::Invalid(found) => {
            for issue in found.iter().filter(|i| i.is_unknown_key()) {
                issues.push(StudyIssue {
                    path: entry_of(&issue.path),
                    message: format!("the scenario has no path {}: {}", issue.path, issue.rule),
                });
            }
        }
        ScenarioError::Override { assignment, reason } => {
            let path = assignment.split_once('=').map_or("", |(p, _)| p.trim());
            issues.push(StudyIssue {
                path: entry_of(path),
                message: format!("{path}: {reason}"),
            });
        }
        ScenarioError::Read { .. } | ScenarioError::Syntax { .. } => {}
    }
}
