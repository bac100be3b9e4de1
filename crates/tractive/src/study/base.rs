//! What every search-like study file starts with: a base scenario (a file, or the embedded
//! default), `set` overrides for every run, and `[[parameter]]` bounds. `tractive optimise` and
//! `tractive calibrate` read them the same way.

use super::error::{StudyError, StudyIssue};
use crate::scenario::{name_with_overrides, Scenario, SignalSet};
use std::path::{Path, PathBuf};
use toml::Value;

/// The base scenario of a study and the overrides applied to every run of it.
#[derive(Debug, Clone)]
pub(super) struct Base {
    /// The base scenario file and its text, `None` for the embedded default.
    pub file: Option<(PathBuf, String)>,
    /// Overrides applied to every run.
    pub set: Vec<String>,
}

impl Base {
    /// Read the base file named `base` (relative to `dir`) of the study `origin`.
    pub fn read(
        origin: &str,
        dir: &Path,
        base: Option<&str>,
        set: &[String],
    ) -> Result<Base, StudyError> {
        let file = match base {
            Some(b) => {
                let path = dir.join(b);
                match std::fs::read_to_string(&path) {
                    Ok(text) => Some((path, text)),
                    Err(e) => {
                        let message = format!("cannot read {}: {e}", path.display());
                        return Err(StudyError::single(origin, "base", message));
                    }
                }
            }
            None => None,
        };
        Ok(Base {
            file,
            set: set.to_vec(),
        })
    }

    /// The scenario of the base, `set`, then `overrides`, named after the overrides; the
    /// error as text.
    pub fn resolve(&self, overrides: &[String]) -> Result<Scenario, String> {
        let all: Vec<String> = self.set.iter().chain(overrides).cloned().collect();
        let source = self
            .file
            .as_ref()
            .map(|(path, text)| (path.display().to_string(), text.as_str()));
        let dir = self.file.as_ref().and_then(|(path, _)| path.parent());
        let mut scenario =
            Scenario::from_sources_in(dir, source, &all).map_err(|e| e.to_string())?;
        scenario.name = name_with_overrides(&scenario.name, &all);
        Ok(scenario)
    }

    /// As [`Base::resolve`], with no time series unless `set` asks for one, as a study's run
    /// takes it.
    pub fn summary_scenario(&self, overrides: &[String]) -> Result<Scenario, String> {
        let mut scenario = self.resolve(overrides)?;
        if !self.set.iter().chain(overrides).any(|o| sets_signals(o)) {
            scenario.simulation.signals = SignalSet::SummaryOnly;
        }
        Ok(scenario)
    }

    /// The base file's path, `None` for the embedded default.
    pub fn path(&self) -> Option<PathBuf> {
        self.file.as_ref().map(|(path, _)| path.clone())
    }

    /// Each line of a base-or-set error as an issue at `base`, or at `set` when there is one.
    pub fn issues(&self, error: &str) -> Vec<StudyIssue> {
        let place = if self.set.is_empty() { "base" } else { "set" };
        error
            .lines()
            .map(|line| StudyIssue {
                path: place.into(),
                message: line.to_string(),
            })
            .collect()
    }
}

/// Whether an override sets `simulation.signals`.
pub(super) fn sets_signals(assignment: &str) -> bool {
    assignment
        .split_once('=')
        .is_some_and(|(path, _)| path.trim() == "simulation.signals")
}

/// The number at the dotted `path` of the scenario, if there is one.
pub(super) fn scenario_number(scenario: &Scenario, path: &str) -> Option<f64> {
    let mut value = Value::try_from(scenario).ok()?;
    for key in path.split('.') {
        value = value.get(key)?.clone();
    }
    value
        .as_float()
        .or_else(|| value.as_integer().map(|i| i as f64))
}

/// Where an entry's problems go: the study path and the message.
pub(super) type Report<'a> = dyn FnMut(String, String) + 'a;

/// A parameter's `bounds = [lo, hi]` at `place` checked: two finite numbers with `lo < hi`.
pub(super) fn bounds(place: &str, bounds: &[f64], report: &mut Report<'_>) -> Option<(f64, f64)> {
    if bounds.len() != 2 || bounds.iter().any(|b| !b.is_finite()) {
        report(
            format!("{place}.bounds"),
            format!("must be two finite numbers [lo, hi], got {bounds:?}"),
        );
        return None;
    }
    let (lo, hi) = (bounds[0], bounds[1]);
    if lo >= hi {
        report(
            format!("{place}.bounds"),
            format!("lo must be below hi, got [{lo}, {hi}]"),
        );
        return None;
    }
    Some((lo, hi))
}
