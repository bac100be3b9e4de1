//! `tractive.Scenario`: a scenario as the library builds it, from the embedded default or a
//! TOML file or text, with `--set` overrides applied one by one.

use crate::errors::{scenario_error, scenario_issue};
use crate::value;
use pyo3::prelude::*;
use std::path::{Path, PathBuf};
use tractive::scenario::{name_with_overrides, Scenario};

/// A scenario: its source, the overrides applied so far and the scenario they build.
#[pyclass(name = "Scenario", module = "tractive", from_py_object)]
#[derive(Clone)]
pub struct PyScenario {
    /// The scenario file or text (with its name for messages); `None` for the default.
    source: Option<(String, String)>,
    /// The directory relative file paths in it are taken from.
    dir: Option<PathBuf>,
    /// The overrides, `path=value`, in the order they were set.
    overrides: Vec<String>,
    /// What they build.
    pub scenario: Scenario,
}

impl PyScenario {
    fn build(
        py: Python<'_>,
        source: Option<(String, String)>,
        dir: Option<PathBuf>,
        overrides: Vec<String>,
    ) -> PyResult<PyScenario> {
        let user = source
            .as_ref()
            .map(|(origin, text)| (origin.clone(), text.as_str()));
        let scenario = Scenario::from_sources_in(dir.as_deref(), user, &overrides)
            .map_err(|e| scenario_error(py, &e))?;
        Ok(PyScenario {
            source,
            dir,
            overrides,
            scenario,
        })
    }

    /// The scenario as it runs: named with its overrides, as `tractive run --set` names it.
    pub fn to_run(&self) -> Scenario {
        let mut scenario = self.scenario.clone();
        scenario.name = name_with_overrides(&scenario.name, &self.overrides);
        scenario
    }
}

#[pymethods]
impl PyScenario {
    /// The embedded EU07 default scenario.
    #[staticmethod]
    fn default(py: Python<'_>) -> PyResult<PyScenario> {
        PyScenario::build(py, None, None, Vec::new())
    }

    /// A scenario file (a path, or text ending in `.toml` on one line) or TOML text, merged
    /// over the default as `tractive run` merges a file.
    #[staticmethod]
    fn from_toml(py: Python<'_>, source: &Bound<'_, PyAny>) -> PyResult<PyScenario> {
        let text: Option<String> = source.extract().ok();
        let path: Option<PathBuf> = match &text {
            Some(t) if !t.contains('\n') && t.trim_end().ends_with(".toml") => {
                Some(PathBuf::from(t.trim()))
            }
            Some(_) => None,
            None => Some(source.extract()?),
        };
        match (path, text) {
            (Some(path), _) => {
                let text = std::fs::read_to_string(&path).map_err(|e| {
                    pyo3::exceptions::PyOSError::new_err(format!(
                        "cannot read scenario file {}: {e}",
                        path.display()
                    ))
                })?;
                let dir = path.parent().map(Path::to_path_buf);
                let origin = path.display().to_string();
                PyScenario::build(py, Some((origin, text)), dir, Vec::new())
            }
            (None, text) => {
                let text = text.unwrap_or_default();
                PyScenario::build(py, Some(("scenario text".into(), text)), None, Vec::new())
            }
        }
    }

    /// Set the value at a dotted scenario path, as `--set path=value` does; the scenario is
    /// unchanged when the value is refused (`ScenarioError` names the path).
    fn set(&mut self, py: Python<'_>, path: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let value = value::to_toml(value)
            .map_err(|rule| scenario_issue(py, path, &rule, &value::describe(value)))?;
        let mut overrides = self.overrides.clone();
        overrides.push(format!("{path}={value}"));
        *self = PyScenario::build(py, self.source.clone(), self.dir.clone(), overrides)?;
        Ok(())
    }

    /// The value at a dotted scenario path (`KeyError` when the scenario has none there).
    fn get<'py>(&self, py: Python<'py>, path: &str) -> PyResult<Bound<'py, PyAny>> {
        let tree = toml::Value::try_from(&self.scenario)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        let found = path.split('.').try_fold(&tree, |node, key| node.get(key));
        match found {
            Some(value) => value::to_python(py, value),
            None => Err(pyo3::exceptions::PyKeyError::new_err(format!(
                "the scenario has no value at {path}"
            ))),
        }
    }

    /// The overrides set so far, `path=value`, in order.
    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.overrides.clone()
    }

    /// The scenario's name as a run reports it (with its overrides).
    #[getter]
    fn name(&self) -> String {
        self.to_run().name
    }

    /// The fully resolved scenario as TOML, as `scenario.toml` beside a run's results.
    fn to_toml(&self) -> String {
        self.to_run().to_toml()
    }

    /// An independent copy.
    fn copy(&self) -> PyScenario {
        self.clone()
    }

    fn __copy__(&self) -> PyScenario {
        self.clone()
    }

    fn __repr__(&self) -> String {
        format!("Scenario({:?})", self.to_run().name)
    }
}
