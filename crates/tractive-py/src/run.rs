//! `tractive.run`: one scenario run with the time series in memory, handed to Python as raw
//! columns that the Python half makes into a pyarrow table.

use crate::errors::{scenario_error, RunError};
use crate::guard::detached;
use crate::scenario::PyScenario;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, SimError, Simulation};

/// A finished run as raw data.
#[pyclass(module = "tractive._native")]
pub struct RawRun {
    sim: Simulation,
    summary: Summary,
}

#[pymethods]
impl RawRun {
    /// Every recorded signal: (name, unit, meaning, its samples as little-endian doubles).
    fn columns<'py>(&self, py: Python<'py>) -> Vec<(String, String, String, Bound<'py, PyBytes>)> {
        let recording = &self.sim.recording;
        let rows = recording.len();
        recording
            .signals()
            .iter()
            .enumerate()
            .map(|(k, signal)| {
                let bytes: Vec<u8> = (0..rows)
                    .flat_map(|i| recording.row(i)[k].to_le_bytes())
                    .collect();
                (
                    signal.name.clone(),
                    signal.unit.to_string(),
                    signal.meaning.clone(),
                    PyBytes::new(py, &bytes),
                )
            })
            .collect()
    }

    /// The summary as JSON text, as `summary.json` holds it.
    fn summary_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.summary)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    /// The events as columns: time (s), event, position, field step, main current (A).
    #[allow(clippy::type_complexity)]
    fn events(&self) -> (Vec<f64>, Vec<&'static str>, Vec<u32>, Vec<u32>, Vec<f64>) {
        let events = &self.sim.events;
        (
            events.iter().map(|e| e.t).collect(),
            events.iter().map(|e| e.kind.as_str()).collect(),
            events.iter().map(|e| e.controller.position).collect(),
            events.iter().map(|e| e.controller.field_step).collect(),
            events.iter().map(|e| e.current).collect(),
        )
    }
}

/// Run a scenario with the interpreter's lock released.
#[pyfunction]
pub fn run(py: Python<'_>, scenario: &PyScenario) -> PyResult<RawRun> {
    let scenario = scenario.to_run();
    let outcome = detached(py, || {
        simulate(&scenario, &mut |_| {}).map(|sim| {
            let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
            RawRun { sim, summary }
        })
    })?;
    outcome.map_err(|e| match e {
        SimError::Invalid(invalid) => scenario_error(py, &invalid),
        other => RunError::new_err(other.to_string()),
    })
}
