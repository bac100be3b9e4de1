//! The results of a study as one table: a row per case with its number, every varied input,
//! its status and error, and every numeric metric of its summary (nested ones by dotted name,
//! e.g. `energy_balance.from_line_mj`).

use super::run::CaseResult;
use super::Study;
use crate::control::PositionTable;
use crate::scenario::Scenario;
use crate::sim::summary::{position_key, Summary};
use std::collections::HashMap;
use std::fmt;
use toml::Value;

/// One cell of the results table.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// A number (a metric, a numeric input, the case number).
    Number(f64),
    /// Text (a text or boolean input, the status, an error).
    Text(String),
    /// No value: a metric the run did not reach or a case without a summary.
    Empty,
}

impl fmt::Display for Cell {
    /// Numbers in the shortest form that reads back to the same double.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Cell::Number(x) => write!(f, "{x}"),
            Cell::Text(text) => write!(f, "{text}"),
            Cell::Empty => Ok(()),
        }
    }
}

/// The results table of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyTable {
    /// Column names: `case`, the varied paths, `status`, `error`, then the metrics.
    pub columns: Vec<String>,
    /// One row per case, in case order, a cell per column.
    pub rows: Vec<Vec<Cell>>,
}

impl StudyTable {
    /// Lay out the results of `study`'s cases (in case order, as [`Study::run`] gives them).
    pub fn of(study: &Study, results: &[CaseResult]) -> StudyTable {
        let metrics: Vec<String> = results
            .iter()
            .find_map(|r| r.summary.as_ref())
            .map(|s| {
                numeric_metrics(s)
                    .into_iter()
                    .map(|(name, _)| name)
                    .collect()
            })
            .unwrap_or_default();
        let mut columns = vec!["case".to_string()];
        columns.extend(study.varied_paths().into_iter().map(String::from));
        columns.extend(["status".to_string(), "error".to_string()]);
        columns.extend(metrics.iter().cloned());
        let rows = study
            .cases
            .iter()
            .zip(results)
            .map(|(case, result)| {
                let mut row = vec![Cell::Number(case.number as f64)];
                row.extend(case.inputs.iter().map(|(_, value)| input_cell(value)));
                row.push(Cell::Text(result.status.as_str().to_string()));
                row.push(result.error.clone().map_or(Cell::Empty, Cell::Text));
                // By name: cases whose controllers have other numbers of positions have other
                // `time_at_position_s` metrics.
                let found: HashMap<String, Option<f64>> = result
                    .summary
                    .as_ref()
                    .map(|s| numeric_metrics(s).into_iter().collect())
                    .unwrap_or_default();
                row.extend(metrics.iter().map(|name| {
                    found
                        .get(name)
                        .copied()
                        .flatten()
                        .map_or(Cell::Empty, Cell::Number)
                }));
                row
            })
            .collect();
        StudyTable { columns, rows }
    }

    /// The number column `name` with one entry per case (`None` where it is empty).
    pub fn numbers(&self, name: &str) -> Option<Vec<Option<f64>>> {
        let index = self.columns.iter().position(|c| c == name)?;
        Some(
            self.rows
                .iter()
                .map(|row| match row[index] {
                    Cell::Number(x) => Some(x),
                    _ => None,
                })
                .collect(),
        )
    }
}

/// What a column holds, for writers that type their columns (Parquet, Arrow).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// Numbers, some perhaps empty.
    Number,
    /// Text in at least one row (numbers in it are written as text).
    Text,
}

impl StudyTable {
    /// The kind of every column: `error` and the columns where any row holds text are text,
    /// the others numbers.
    pub fn column_kinds(&self) -> Vec<ColumnKind> {
        (0..self.columns.len())
            .map(|j| {
                let text = self.columns[j] == "error"
                    || self.rows.iter().any(|row| matches!(row[j], Cell::Text(_)));
                if text {
                    ColumnKind::Text
                } else {
                    ColumnKind::Number
                }
            })
            .collect()
    }
}

/// A varied input as a cell: numbers as numbers, the rest as text.
pub(super) fn input_cell(value: &Value) -> Cell {
    match value {
        Value::Integer(i) => Cell::Number(*i as f64),
        Value::Float(x) => Cell::Number(*x),
        Value::String(text) => Cell::Text(text.clone()),
        other => Cell::Text(other.to_string()),
    }
}

/// Every metric name a run of `scenario` has in the study table.
pub(crate) fn metric_names(scenario: &Scenario) -> Vec<String> {
    let last = PositionTable::from_scenario(&scenario.circuit).last_position() as usize;
    let summary = Summary {
        time_at_position_s: (0..=last).map(|p| (position_key(p, last), 0.0)).collect(),
        ..Summary::default()
    };
    numeric_metrics(&summary)
        .into_iter()
        .map(|(name, _)| name)
        .collect()
}

/// Every numeric field of a summary, nested ones by dotted name, in alphabetical order; a metric
/// that is absent (a speed never reached) is `None`.
pub fn numeric_metrics(summary: &Summary) -> Vec<(String, Option<f64>)> {
    let mut metrics = Vec::new();
    if let Ok(json) = serde_json::to_value(summary) {
        flatten("", &json, &mut metrics);
    }
    metrics
}

fn flatten(prefix: &str, json: &serde_json::Value, out: &mut Vec<(String, Option<f64>)>) {
    match json {
        serde_json::Value::Object(fields) => {
            for (key, value) in fields {
                let name = if prefix.is_empty() {
                    key.clone()
                } else {
                    format!("{prefix}.{key}")
                };
                flatten(&name, value, out);
            }
        }
        serde_json::Value::Number(number) => out.push((prefix.to_string(), number.as_f64())),
        serde_json::Value::Null => out.push((prefix.to_string(), None)),
        serde_json::Value::String(_) | serde_json::Value::Bool(_) | serde_json::Value::Array(_) => {
        }
    }
}
