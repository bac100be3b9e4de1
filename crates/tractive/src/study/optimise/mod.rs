//! Optimisation studies: one summary metric minimised or maximised over one to three scenario
//! values, subject to constraints on other metrics.
//!
//! The file names a base scenario and `set` overrides as a sweep does, an `[objective]`
//! (`minimise = "METRIC"` or `maximise = "METRIC"`), one to three `[[parameter]]`s (`path`,
//! `bounds = [lo, hi]`, optionally `integer = true` and `tolerance`), any `[[constraint]]`s
//! (`metric` with `at_most` or `at_least`, a number or the scenario path of a number read from
//! each run's scenario, e.g. `at_most = "control.overload_current_a"`) and optional `[search]`
//! settings (`max_runs`, `penalty`, `cost_tolerance`). Metrics are the study table's columns
//! ([`super::StudyTable`]). [`Optimisation::load`] checks everything before any run; how
//! the search treats constraints is in [`search`].

mod file;
pub mod search;

use super::base::{bounds, scenario_number, Base, Report};
use super::case::Case;
use super::error::{StudyError, StudyIssue};
use super::run::{CaseResult, CaseStatus};
use super::table::{metric_names, numeric_metrics, Cell};
use super::Study;
use crate::scenario::Scenario;
use crate::sim::summary::Summary;
use file::{ConstraintEntry, OptimiseFile, ParameterEntry};
use search::{Dimension, Outcome, Relation, SearchError, Searched, Sense, Settings};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;
use toml::Value;

/// Runs a search may take unless `search.max_runs` says otherwise.
const DEFAULT_MAX_RUNS: usize = 200;

/// Penalty weight unless `search.penalty` says otherwise: objective units per unit of relative
/// violation (a 1 % violation costs 10 of them).
const DEFAULT_PENALTY: f64 = 1000.0;

/// Nelder–Mead's stop unless `search.cost_tolerance` says otherwise, objective units.
const DEFAULT_COST_TOLERANCE: f64 = 1e-3;

/// A parameter's final bracket unless its `tolerance` says otherwise: this share of its range.
const DEFAULT_RELATIVE_TOLERANCE: f64 = 1e-3;

/// A scenario value searched over.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The scenario path.
    pub path: String,
    /// Its range and step.
    pub dimension: Dimension,
}

/// A constraint's bound.
#[derive(Debug, Clone, PartialEq)]
pub enum Bound {
    /// A number.
    Value(f64),
    /// The number at this scenario path of each run's scenario.
    Path(String),
}

/// A condition on a metric.
#[derive(Debug, Clone, PartialEq)]
pub struct Constraint {
    pub metric: String,
    pub relation: Relation,
    pub bound: Bound,
}

/// A checked optimisation study, ready to search.
#[derive(Debug, Clone)]
pub struct Optimisation {
    /// The study file, as named in messages.
    pub origin: String,
    /// The base scenario and `set`.
    base: Base,
    /// Overrides applied to every run.
    pub set: Vec<String>,
    /// Whether an overload trip fails a run.
    pub fail_on_overload_trip: bool,
    /// The objective metric.
    pub objective: String,
    pub sense: Sense,
    pub parameters: Vec<Parameter>,
    pub constraints: Vec<Constraint>,
    /// Search settings (the constraints' relations among them).
    pub settings: Settings,
}

/// One run of the search: its overrides, its result and its resolved scenario.
#[derive(Debug, Clone)]
pub struct Run {
    /// The parameters as `path=value` overrides.
    pub overrides: Vec<String>,
    pub result: CaseResult,
    /// The resolved scenario, when it could be built.
    pub scenario_toml: Option<String>,
}

impl Optimisation {
    /// Read and check a study file; a relative `base` is taken from the study file's directory.
    pub fn load(path: &Path) -> Result<Optimisation, StudyError> {
        super::file::load(path, Optimisation::from_text)
    }

    /// Check study text named `origin`, with a relative `base` taken from `dir`.
    pub fn from_text(origin: &str, text: &str, dir: &Path) -> Result<Optimisation, StudyError> {
        let file: OptimiseFile = super::file::parse(origin, text)?;
        let base = Base::read(origin, dir, file.base.as_deref(), &file.set)?;
        let mut issues = Vec::new();
        let mut report = |path: String, message: String| issues.push(StudyIssue { path, message });
        let mut optimisation = Optimisation {
            origin: origin.to_string(),
            base,
            set: file.set.clone(),
            fail_on_overload_trip: file.fail_on_overload_trip,
            objective: String::new(),
            sense: Sense::Minimise,
            parameters: Vec::new(),
            constraints: Vec::new(),
            settings: Settings {
                sense: Sense::Minimise,
                relations: Vec::new(),
                penalty: DEFAULT_PENALTY,
                max_runs: DEFAULT_MAX_RUNS,
                cost_tolerance: DEFAULT_COST_TOLERANCE,
            },
        };
        let scenario = match optimisation.scenario(&[]) {
            Ok(scenario) => scenario,
            Err(e) => {
                return Err(StudyError {
                    origin: origin.to_string(),
                    issues: optimisation.base.issues(&e),
                });
            }
        };
        let metrics = metric_names(&scenario);
        let known = |metric: &str| metrics.iter().any(|m| m == metric);
        let unknown = |metric: &str| {
            format!(
                "the summary has no metric {metric:?} (the metrics are the numeric columns of \
                 study.csv, e.g. time_to_100_kmh_s, peak_main_current_a, top_speed_kmh)"
            )
        };

        match (&file.objective.minimise, &file.objective.maximise) {
            (Some(metric), None) | (None, Some(metric)) => {
                let key = if file.objective.minimise.is_some() {
                    optimisation.sense = Sense::Minimise;
                    "objective.minimise"
                } else {
                    optimisation.sense = Sense::Maximise;
                    "objective.maximise"
                };
                if !known(metric) {
                    report(key.into(), unknown(metric));
                }
                optimisation.objective = metric.clone();
            }
            _ => report(
                "objective".into(),
                "give one of `minimise = \"METRIC\"` or `maximise = \"METRIC\"`".into(),
            ),
        }

        if file.parameter.is_empty() || file.parameter.len() > 3 {
            report(
                "parameter".into(),
                format!(
                    "give one to three [[parameter]] entries, got {}",
                    file.parameter.len()
                ),
            );
        }
        for (i, entry) in file.parameter.iter().enumerate() {
            let place = format!("parameter[{i}]");
            if file.parameter[..i].iter().any(|p| p.path == entry.path) {
                report(
                    format!("{place}.path"),
                    format!("{} is already searched over", entry.path),
                );
            }
            if let Some(parameter) = parameter(&place, entry, &mut report) {
                for end in [parameter.dimension.lo, parameter.dimension.hi] {
                    let set = format!("{}={}", entry.path, number_text(end, entry.integer));
                    if let Err(e) = optimisation.scenario(std::slice::from_ref(&set)) {
                        let first = e.lines().next().unwrap_or_default().to_string();
                        report(format!("{place}.bounds"), format!("{set}: {first}"));
                    }
                }
                optimisation.parameters.push(parameter);
            }
        }

        for (i, entry) in file.constraint.iter().enumerate() {
            let place = format!("constraint[{i}]");
            if !known(&entry.metric) {
                report(format!("{place}.metric"), unknown(&entry.metric));
            }
            if let Some(c) = constraint(&place, entry, &scenario, &mut report) {
                optimisation.constraints.push(c);
            }
        }

        let s = &file.search;
        if let Some(runs) = s.max_runs {
            if runs < 1 {
                report(
                    "search.max_runs".into(),
                    format!("must be at least 1, got {runs}"),
                );
            } else {
                optimisation.settings.max_runs = runs as usize;
            }
        }
        if let Some(penalty) = s.penalty {
            if !(penalty.is_finite() && penalty > 0.0) {
                report(
                    "search.penalty".into(),
                    format!("must be finite and > 0, got {penalty}"),
                );
            } else {
                optimisation.settings.penalty = penalty;
            }
        }
        if let Some(tolerance) = s.cost_tolerance {
            if !(tolerance.is_finite() && tolerance >= 0.0) {
                let message = format!("must be finite and >= 0, got {tolerance}");
                report("search.cost_tolerance".into(), message);
            } else {
                optimisation.settings.cost_tolerance = tolerance;
            }
        }
        if !issues.is_empty() {
            return Err(StudyError {
                origin: origin.to_string(),
                issues,
            });
        }
        optimisation.settings.sense = optimisation.sense;
        optimisation.settings.relations = optimisation
            .constraints
            .iter()
            .map(|c| c.relation)
            .collect();
        Ok(optimisation)
    }

    /// The scenario of the base, the study's `set`, then `overrides`, as a run takes it (no
    /// time series unless `set` asks for one); the error as text.
    fn scenario(&self, overrides: &[String]) -> Result<Scenario, String> {
        self.base.summary_scenario(overrides)
    }

    /// Search: every run in order, the optimum among them (see [`search`]).
    pub fn run(&self) -> Result<Searched<Run>, SearchError> {
        let runner = Study {
            origin: self.origin.clone(),
            base: self.base.path(),
            set: self.set.clone(),
            dimensions: Vec::new(),
            fail_on_overload_trip: self.fail_on_overload_trip,
            metrics: super::DEFAULT_METRICS.map(String::from).to_vec(),
            cases: Vec::new(),
        };
        let mut number = 0;
        let mut evaluate = |values: &[f64]| {
            number += 1;
            let overrides: Vec<String> = self
                .parameters
                .iter()
                .zip(values)
                .map(|(p, &v)| format!("{}={}", p.path, number_text(v, p.dimension.integer)))
                .collect();
            let scenario = self.scenario(&overrides);
            let case = Case {
                number,
                inputs: Vec::new(),
                scenario: scenario.clone(),
            };
            let result = runner.run_case(&case);
            let outcome = self.outcome(&result, scenario.as_ref().ok());
            let run = Run {
                overrides,
                result,
                scenario_toml: scenario.ok().map(|s| s.to_toml()),
            };
            (outcome, run)
        };
        search::search(
            &self
                .parameters
                .iter()
                .map(|p| p.dimension.clone())
                .collect::<Vec<_>>(),
            &self.settings,
            &mut evaluate,
        )
    }

    /// The objective and constraint values of a run.
    fn outcome(&self, result: &CaseResult, scenario: Option<&Scenario>) -> Outcome {
        let metrics: BTreeMap<String, Option<f64>> = result
            .summary
            .as_ref()
            .map(|s| numeric_metrics(s).into_iter().collect())
            .unwrap_or_default();
        let metric = |name: &str| metrics.get(name).copied().flatten();
        Outcome {
            ok: result.status == CaseStatus::Ok,
            objective: metric(&self.objective),
            constraints: self
                .constraints
                .iter()
                .map(|c| {
                    let bound = match &c.bound {
                        Bound::Value(b) => *b,
                        Bound::Path(path) => scenario
                            .and_then(|s| scenario_number(s, path))
                            .unwrap_or(f64::NAN),
                    };
                    (metric(&c.metric), bound)
                })
                .collect(),
        }
    }

    /// The path of the search as a table: `run`, the parameters, `status`, `feasible`, `cost`
    /// (empty for a failed run), the objective, each constraint's value and bound, `error`.
    pub fn path_table(&self, searched: &Searched<Run>) -> (Vec<String>, Vec<Vec<Cell>>) {
        let mut columns = vec!["run".to_string()];
        columns.extend(self.parameters.iter().map(|p| p.path.clone()));
        columns.extend(["status", "feasible", "cost"].map(String::from));
        columns.push(format!("objective:{}", self.objective));
        for (i, c) in self.constraints.iter().enumerate() {
            columns.push(format!("constraint[{i}]:{}", c.metric));
            columns.push(format!("constraint[{i}]:bound"));
        }
        columns.push("error".into());
        let number = |x: Option<f64>| x.map_or(Cell::Empty, Cell::Number);
        let rows = searched
            .path
            .iter()
            .enumerate()
            .map(|(i, point)| {
                let mut row = vec![Cell::Number((i + 1) as f64)];
                row.extend(point.values.iter().map(|&v| Cell::Number(v)));
                row.push(Cell::Text(point.detail.result.status.as_str().into()));
                row.push(Cell::Text(point.feasible.to_string()));
                row.push(if point.cost == search::FAILED {
                    Cell::Empty
                } else {
                    Cell::Number(point.cost)
                });
                row.push(number(point.outcome.objective));
                for &(value, bound) in &point.outcome.constraints {
                    row.push(number(value));
                    row.push(number(Some(bound).filter(|b| b.is_finite())));
                }
                row.push(
                    point
                        .detail
                        .result
                        .error
                        .clone()
                        .map_or(Cell::Empty, Cell::Text),
                );
                row
            })
            .collect();
        (columns, rows)
    }

    /// What `optimum.json` holds: the optimum, its constraint values, the search's figures.
    pub fn report<'a>(&'a self, searched: &'a Searched<Run>) -> OptimumReport<'a> {
        let best = searched.best.map(|b| &searched.path[b]);
        let constraints = self
            .constraints
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let (value, bound) = best.map_or((None, None), |p| {
                    let (value, bound) = p.outcome.constraints[i];
                    (value, Some(bound))
                });
                ConstraintReport {
                    metric: &c.metric,
                    relation: c.relation.symbol(),
                    bound,
                    bound_from: match &c.bound {
                        Bound::Path(path) => Some(path),
                        Bound::Value(_) => None,
                    },
                    value,
                    satisfied: value
                        .zip(bound)
                        .is_some_and(|(g, b)| c.relation.holds(g, b)),
                }
            })
            .collect();
        OptimumReport {
            study: &self.origin,
            method: searched.method,
            stopped: &searched.stopped,
            runs: searched.path.len(),
            feasible_runs: searched.path.iter().filter(|p| p.feasible).count(),
            objective: ObjectiveReport {
                metric: &self.objective,
                sense: match self.sense {
                    Sense::Minimise => "minimise",
                    Sense::Maximise => "maximise",
                },
                value: best.and_then(|p| p.outcome.objective),
            },
            run: searched.best.map(|b| b + 1),
            parameters: best.map(|p| {
                self.parameters
                    .iter()
                    .zip(&p.values)
                    .map(|(parameter, &v)| (parameter.path.as_str(), v))
                    .collect()
            }),
            constraints,
            summary: best.and_then(|p| p.detail.result.summary.as_ref()),
        }
    }
}

/// `optimum.json`.
#[derive(Debug, Serialize)]
pub struct OptimumReport<'a> {
    pub study: &'a str,
    pub method: &'static str,
    /// Why the search stopped.
    pub stopped: &'a str,
    /// Distinct runs of the search.
    pub runs: usize,
    /// Runs that met every constraint.
    pub feasible_runs: usize,
    pub objective: ObjectiveReport<'a>,
    /// The optimum's run number in `search.csv`; `None` when no run was feasible.
    pub run: Option<usize>,
    /// The optimum's parameter values by scenario path.
    pub parameters: Option<BTreeMap<&'a str, f64>>,
    pub constraints: Vec<ConstraintReport<'a>>,
    /// The optimum's summary.
    pub summary: Option<&'a Summary>,
}

/// The objective at the optimum.
#[derive(Debug, Serialize)]
pub struct ObjectiveReport<'a> {
    pub metric: &'a str,
    pub sense: &'static str,
    pub value: Option<f64>,
}

/// A constraint at the optimum.
#[derive(Debug, Serialize)]
pub struct ConstraintReport<'a> {
    pub metric: &'a str,
    /// `<=` or `>=`.
    pub relation: &'static str,
    pub bound: Option<f64>,
    /// The scenario path the bound was read from, if it was.
    pub bound_from: Option<&'a str>,
    pub value: Option<f64>,
    pub satisfied: bool,
}

/// A parameter value as override text: a whole number for an integer parameter, else a float.
fn number_text(value: f64, integer: bool) -> String {
    if integer {
        Value::Integer(value as i64).to_string()
    } else {
        Value::Float(value).to_string()
    }
}

/// A `[[parameter]]` checked.
fn parameter(place: &str, entry: &ParameterEntry, report: &mut Report<'_>) -> Option<Parameter> {
    let (lo, hi) = bounds(place, &entry.bounds, report)?;
    if entry.integer && (lo.fract() != 0.0 || hi.fract() != 0.0) {
        report(
            format!("{place}.bounds"),
            format!("an integer parameter needs whole-number bounds, got [{lo}, {hi}]"),
        );
        return None;
    }
    let tolerance = entry
        .tolerance
        .unwrap_or(DEFAULT_RELATIVE_TOLERANCE * (hi - lo));
    if !(tolerance > 0.0 && tolerance < hi - lo) {
        report(
            format!("{place}.tolerance"),
            format!(
                "must be > 0 and below the range hi - lo = {}, got {tolerance}",
                hi - lo
            ),
        );
        return None;
    }
    Some(Parameter {
        path: entry.path.clone(),
        dimension: Dimension {
            lo,
            hi,
            integer: entry.integer,
            tolerance,
        },
    })
}

/// A `[[constraint]]` checked; a bound given as a path must name a number of `scenario`.
fn constraint(
    place: &str,
    entry: &ConstraintEntry,
    scenario: &Scenario,
    report: &mut Report<'_>,
) -> Option<Constraint> {
    let (key, relation, value) = match (&entry.at_most, &entry.at_least) {
        (Some(v), None) => ("at_most", Relation::AtMost, v),
        (None, Some(v)) => ("at_least", Relation::AtLeast, v),
        _ => {
            report(
                place.to_string(),
                "give one of `at_most` or `at_least`: a number or a scenario path".into(),
            );
            return None;
        }
    };
    let bound = match value {
        Value::Integer(i) => Bound::Value(*i as f64),
        Value::Float(x) if x.is_finite() => Bound::Value(*x),
        Value::String(path) if scenario_number(scenario, path).is_some() => {
            Bound::Path(path.clone())
        }
        Value::String(path) => {
            report(
                format!("{place}.{key}"),
                format!("the scenario has no number at {path}"),
            );
            return None;
        }
        other => {
            report(
                format!("{place}.{key}"),
                format!("must be a finite number or a scenario path, got {other}"),
            );
            return None;
        }
    };
    Some(Constraint {
        metric: entry.metric.clone(),
        relation,
        bound,
    })
}
