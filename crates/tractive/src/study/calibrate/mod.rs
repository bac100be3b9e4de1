//! Calibration studies: scenario values fitted to measured traces by least squares.
//!
//! The file names a base scenario and `set` overrides as the other studies do, one or more
//! `[[parameter]]`s (`path`, `bounds = [lo, hi]`, optionally `start`, else the base scenario's
//! value), the signals to fit (`map = ["I_t=current_A", …]`, simulated name = measured column),
//! optionally the measured file's `time_column` and `[fit]` settings (`max_runs`,
//! `relative_step`, `tolerance`). [`Calibration::load`] checks everything before any run;
//! [`Traces`] holds the measured samples and defines the residuals; [`Calibration::fit`] runs
//! Levenberg–Marquardt (module `fit`) and [`statistics`] says what the fit identifies.

mod file;
mod fit;
mod problem;
pub mod statistics;
mod traces;

#[cfg(test)]
mod tests;

pub use fit::{Fit, FittedParameter, SignalFit};
pub use traces::{SignalSink, Traces};

use super::base::{bounds, scenario_number, Base};
use super::error::{StudyError, StudyIssue};
use crate::compare::{parse_mapping, Mapping};
use crate::scenario::{Scenario, SignalSet};
use crate::sim::{recorded_signals, simulate_into, System};
use file::{CalibrateFile, ParameterEntry};
use std::path::Path;
use toml::Value;

/// Runs a fit may take unless `fit.max_runs` says otherwise.
const DEFAULT_MAX_RUNS: usize = 200;

/// Relative step `δ` of the forward differences unless `fit.relative_step` says otherwise.
/// It must outweigh the noise of a run, about the solver's relative tolerance: 1e-4 suits
/// `simulation.relative_tolerance = 1e-6` (as the ready study sets), where the start-up's
/// least-squares valleys are followed to the same minimum from either side; a larger step
/// (1e-2) makes the Jacobian too coarse for them and Levenberg–Marquardt stalls.
const DEFAULT_RELATIVE_STEP: f64 = 1e-4;

/// LM's relative tolerance on the cost and on the parameters unless `fit.tolerance` says
/// otherwise.
const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The measured file's time column unless the study or the command says otherwise.
pub const DEFAULT_TIME_COLUMN: &str = "t_s";

/// A scenario value fitted.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The scenario path.
    pub path: String,
    pub lo: f64,
    pub hi: f64,
    /// Where the fit starts.
    pub start: f64,
}

/// Settings of the fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitSettings {
    /// Most runs of the search (the final Jacobian may add one per parameter).
    pub max_runs: usize,
    /// Relative step `δ` of the forward differences.
    pub relative_step: f64,
    /// LM's `ftol` and `xtol`.
    pub tolerance: f64,
}

/// A checked calibration study, ready to fit.
#[derive(Debug, Clone)]
pub struct Calibration {
    /// The study file, as named in messages.
    pub origin: String,
    /// The base scenario and `set`.
    base: Base,
    pub parameters: Vec<Parameter>,
    /// The signals fitted (the study file's, or those [`Calibration::set_maps`] gave).
    pub maps: Vec<Mapping>,
    /// The study file's `time_column`, if it has one.
    pub time_column: Option<String>,
    pub settings: FitSettings,
    /// The base scenario with `set`.
    scenario: Scenario,
    /// The signal set that records every mapped signal, the smallest of `figures` and `all`.
    signals: SignalSet,
    /// The unit of each mapped signal.
    units: Vec<&'static str>,
}

/// Why a calibration cannot go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    /// The measured traces or the maps are unusable; nothing has run.
    #[error("{0}")]
    Input(String),
    /// A run failed during the fit.
    #[error("{0}")]
    Run(String),
}

impl Calibration {
    /// Read and check a study file; a relative `base` is taken from the study file's directory.
    pub fn load(path: &Path) -> Result<Calibration, StudyError> {
        super::file::load(path, Calibration::from_text)
    }

    /// Check study text named `origin`, with a relative `base` taken from `dir`.
    pub fn from_text(origin: &str, text: &str, dir: &Path) -> Result<Calibration, StudyError> {
        let file: CalibrateFile = super::file::parse(origin, text)?;
        let base = Base::read(origin, dir, file.base.as_deref(), &file.set)?;
        let scenario = base.resolve(&[]).map_err(|e| StudyError {
            origin: origin.to_string(),
            issues: base.issues(&e),
        })?;
        let mut issues = Vec::new();
        let mut report = |path: String, message: String| issues.push(StudyIssue { path, message });
        let mut calibration = Calibration {
            origin: origin.to_string(),
            base,
            parameters: Vec::new(),
            maps: Vec::new(),
            time_column: file.time_column.clone(),
            settings: FitSettings {
                max_runs: DEFAULT_MAX_RUNS,
                relative_step: DEFAULT_RELATIVE_STEP,
                tolerance: DEFAULT_TOLERANCE,
            },
            scenario,
            signals: SignalSet::Figures,
            units: Vec::new(),
        };
        if file.parameter.is_empty() {
            report(
                "parameter".into(),
                "give at least one [[parameter]] entry (path, bounds, start)".into(),
            );
        }
        for (i, entry) in file.parameter.iter().enumerate() {
            let place = format!("parameter[{i}]");
            if file.parameter[..i].iter().any(|p| p.path == entry.path) {
                report(
                    format!("{place}.path"),
                    format!("{} is already fitted", entry.path),
                );
            }
            if let Some(parameter) = calibration.parameter(&place, entry, &mut report) {
                calibration.parameters.push(parameter);
            }
        }
        let mut maps = Vec::new();
        for (i, text) in file.map.iter().enumerate() {
            match parse_mapping(text) {
                Ok(map) => maps.push(map),
                Err(e) => report(format!("map[{i}]"), e),
            }
        }
        if !maps.is_empty() {
            if let Err(e) = calibration.set_maps(maps) {
                report("map".into(), e);
            }
        }
        calibration.settings(&file, &mut report);
        if !issues.is_empty() {
            return Err(StudyError {
                origin: origin.to_string(),
                issues,
            });
        }
        Ok(calibration)
    }

    /// A `[[parameter]]` checked: a number of the scenario, bounds `lo < hi`, a start strictly
    /// within them, and a scenario that takes each of the three.
    fn parameter(
        &self,
        place: &str,
        entry: &ParameterEntry,
        report: &mut dyn FnMut(String, String),
    ) -> Option<Parameter> {
        let Some(current) = scenario_number(&self.scenario, &entry.path) else {
            report(
                format!("{place}.path"),
                format!(
                    "the scenario has no number at {} (see `tractive scenario default`)",
                    entry.path
                ),
            );
            return None;
        };
        let (lo, hi) = bounds(place, &entry.bounds, report)?;
        let start = entry.start.unwrap_or(current);
        if !(start > lo && start < hi) {
            let given = if entry.start.is_some() {
                "start"
            } else {
                "the base scenario's value (no start given)"
            };
            report(
                format!("{place}.start"),
                format!("{given} {start} does not lie strictly within the bounds [{lo}, {hi}]"),
            );
            return None;
        }
        for (key, value) in [("bounds", lo), ("bounds", hi), ("start", start)] {
            let set = override_text(&entry.path, value);
            if let Err(e) = self.base.resolve(std::slice::from_ref(&set)) {
                let first = e.lines().next().unwrap_or_default().to_string();
                report(format!("{place}.{key}"), format!("{set}: {first}"));
                return None;
            }
        }
        Some(Parameter {
            path: entry.path.clone(),
            lo,
            hi,
            start,
        })
    }

    /// The `[fit]` settings checked.
    fn settings(&mut self, file: &CalibrateFile, report: &mut dyn FnMut(String, String)) {
        let f = &file.fit;
        if let Some(runs) = f.max_runs {
            let least = self.parameters.len() as i64 + 1;
            if runs < least {
                report(
                    "fit.max_runs".into(),
                    format!("must be at least {least} (one Jacobian), got {runs}"),
                );
            } else {
                self.settings.max_runs = runs as usize;
            }
        }
        for (key, value, target) in [
            (
                "fit.relative_step",
                f.relative_step,
                &mut self.settings.relative_step,
            ),
            ("fit.tolerance", f.tolerance, &mut self.settings.tolerance),
        ] {
            match value {
                Some(v) if !(v.is_finite() && v > 0.0 && v < 1.0) => {
                    report(key.into(), format!("must lie in (0, 1), got {v}"))
                }
                Some(v) => *target = v,
                None => {}
            }
        }
    }

    /// Fit these signals instead of the study file's: each must be a signal the base scenario
    /// records, mapped once.
    pub fn set_maps(&mut self, maps: Vec<Mapping>) -> Result<(), String> {
        if maps.is_empty() {
            return Err(
                "no signal to fit: give map = [\"SIM=MEASURED\", …] in the study or \
                 --map SIM=MEASURED"
                    .into(),
            );
        }
        let mut system = System::from_scenario(&self.scenario).map_err(|e| e.to_string())?;
        let figures = recorded_signals(&mut system, SignalSet::Figures);
        let all = recorded_signals(&mut system, SignalSet::All);
        for (i, map) in maps.iter().enumerate() {
            if map.simulated == "t" || maps[..i].iter().any(|m| m.simulated == map.simulated) {
                return Err(format!(
                    "{}={}: `{}` is the time or is mapped twice; map each signal once",
                    map.simulated, map.measured, map.simulated
                ));
            }
            if !all.iter().any(|s| s.name == map.simulated) {
                return Err(format!(
                    "{}={}: the scenario records no signal `{}` (see `tractive signals`)",
                    map.simulated, map.measured, map.simulated
                ));
            }
        }
        self.units = maps
            .iter()
            .filter_map(|m| all.iter().find(|s| s.name == m.simulated).map(|s| s.unit))
            .collect();
        self.signals = if maps
            .iter()
            .all(|m| figures.iter().any(|s| s.name == m.simulated))
        {
            SignalSet::Figures
        } else {
            SignalSet::All
        };
        self.maps = maps;
        Ok(())
    }

    /// The run's duration, s: measured samples after it are left out.
    pub fn duration_s(&self) -> f64 {
        self.scenario.simulation.duration_s
    }

    /// The measured `columns` (one per map, in the maps' order) at `time`, checked.
    pub fn traces(&self, time: &[f64], columns: &[Vec<f64>]) -> Result<Traces, CalibrationError> {
        Traces::new(
            &self.maps,
            time,
            columns,
            self.duration_s(),
            self.parameters.len(),
        )
        .map_err(CalibrationError::Input)
    }

    /// The parameters as `path=value` overrides.
    fn overrides(&self, values: &[f64]) -> Vec<String> {
        self.parameters
            .iter()
            .zip(values)
            .map(|(p, &v)| override_text(&p.path, v))
            .collect()
    }

    /// One run at the parameter values `values`: the mapped signals at the measured times.
    fn run(&self, traces: &Traces, values: &[f64]) -> Result<Vec<Vec<f64>>, String> {
        let mut scenario = self.base.resolve(&self.overrides(values))?;
        scenario.simulation.signals = self.signals;
        let names: Vec<&str> = self.maps.iter().map(|m| m.simulated.as_str()).collect();
        let sim = simulate_into(&scenario, SignalSink::new(&names), &mut |_| {})
            .map_err(|e| e.to_string())?;
        traces.simulated(&sim.recording)
    }

    /// The base scenario with `set` and each identifiable fitted value, as TOML loadable by
    /// `tractive run` (an unidentifiable parameter keeps the base scenario's value).
    pub fn calibrated_toml(&self, fit: &Fit) -> Result<String, String> {
        let overrides: Vec<String> = fit
            .parameters
            .iter()
            .filter_map(|p| p.value.map(|v| override_text(&p.path, v)))
            .collect();
        Ok(self.base.resolve(&overrides)?.to_toml())
    }
}

/// `path=value` with the value as a TOML float.
fn override_text(path: &str, value: f64) -> String {
    format!("{path}={}", Value::Float(value))
}
