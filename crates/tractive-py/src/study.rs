//! `tractive.sweep`'s native half: a study loaded and checked by the library, run in process
//! on its own threads or case by case wherever the caller sends them, and the results table
//! as columns (numbers or text, as `StudyTable::column_kinds` says).

use crate::errors::study_error;
use crate::guard::detached;
use crate::scenario::PyScenario;
use pyo3::prelude::*;
use std::path::PathBuf;
use tractive::study::{Cell, ColumnKind, ShippedCase, Study, StudyTable, TablePart};

/// A results table column by column: its name, whether it holds text, and its cells (`None`
/// where empty).
type Columns = Vec<(String, bool, Vec<Option<CellValue>>)>;

/// One non-empty cell, in the kind of its column.
#[derive(IntoPyObject)]
pub enum CellValue {
    Number(f64),
    Text(String),
}

/// A part of a results table as it travels: origin, columns, rows of text.
type Part = (String, Vec<String>, Vec<Vec<String>>);

/// A checked study.
#[pyclass(name = "Study", module = "tractive._native")]
pub struct PyStudy {
    study: Study,
}

#[pymethods]
impl PyStudy {
    /// Read and check a study file, as `tractive sweep` does (`StudyError` names each place).
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyStudy> {
        Study::load(&path)
            .map(|study| PyStudy { study })
            .map_err(|e| study_error(py, &e))
    }

    /// A study of the given scenarios, one case each, in order.
    #[staticmethod]
    fn of_scenarios(scenarios: Vec<PyScenario>) -> PyStudy {
        let scenarios = scenarios.iter().map(PyScenario::to_run).collect();
        PyStudy {
            study: Study::of_scenarios("scenarios", scenarios),
        }
    }

    /// Number of cases.
    fn __len__(&self) -> usize {
        self.study.cases.len()
    }

    /// The cases as they are sent away: (number, resolved scenario TOML or None, why it could
    /// not be built or None, fail_on_overload_trip).
    fn shipped(&self) -> Vec<(usize, Option<String>, Option<String>, bool)> {
        self.study
            .shipped_cases()
            .into_iter()
            .map(|case| {
                let (text, error) = match case.scenario {
                    Ok(text) => (Some(text), None),
                    Err(error) => (None, Some(error)),
                };
                (case.number, text, error, case.fail_on_overload_trip)
            })
            .collect()
    }

    /// Run every case here on `jobs` threads (0: one per core), the GIL released.
    fn run(&self, py: Python<'_>, jobs: usize) -> PyResult<Columns> {
        let results = detached(py, || self.study.run(jobs, &|_| {}))?
            .map_err(|e| crate::errors::RunError::new_err(e.to_string()))?;
        Ok(columns(&StudyTable::of(&self.study, &results)))
    }

    /// Join the rows of cases run elsewhere into the study's table.
    fn merge(&self, parts: Vec<Part>) -> PyResult<Columns> {
        let parts: Vec<TablePart> = parts
            .into_iter()
            .map(|(origin, columns, rows)| TablePart {
                origin,
                columns,
                rows,
            })
            .collect();
        StudyTable::merge(&self.study, &parts)
            .map(|table| columns(&table))
            .map_err(|e| crate::errors::StudyError::new_err(e.to_string()))
    }
}

/// Run one shipped case (in a worker: a process pool's, a cluster's) and give its row.
#[pyfunction]
#[pyo3(signature = (number, scenario, error, fail_on_overload_trip))]
pub fn run_shipped(
    py: Python<'_>,
    number: usize,
    scenario: Option<String>,
    error: Option<String>,
    fail_on_overload_trip: bool,
) -> PyResult<Part> {
    let case = ShippedCase {
        number,
        scenario: scenario.ok_or_else(|| error.unwrap_or_default()),
        fail_on_overload_trip,
    };
    let part = detached(py, || case.run())?;
    Ok((part.origin, part.columns, part.rows))
}

fn columns(table: &StudyTable) -> Columns {
    table
        .columns
        .iter()
        .zip(table.column_kinds())
        .enumerate()
        .map(|(j, (name, kind))| {
            let cells = table
                .rows
                .iter()
                .map(|row| match &row[j] {
                    Cell::Empty => None,
                    Cell::Number(x) if kind == ColumnKind::Number => Some(CellValue::Number(*x)),
                    cell => Some(CellValue::Text(cell.to_string())),
                })
                .collect();
            (name.clone(), kind == ColumnKind::Text, cells)
        })
        .collect()
}
