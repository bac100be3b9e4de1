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
    /// Every recorded signal as (name, unit, meaning), in column order.
    fn signals(&self) -> Vec<(String, &'static str, String)> {
        self.sim
            .recording
            .signals()
            .iter()
            .map(|s| (s.name.clone(), s.unit, s.meaning.clone()))
            .collect()
    }

    /// Number of rows of the time series.
    fn rows(&self) -> usize {
        self.sim.recording.len()
    }

    /// The samples column after column (each `rows` long), as little-endian doubles.
    fn samples<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let recording = &self.sim.recording;
        let rows = recording.len();
        let width = recording.signals().len();
        PyBytes::new_with(py, rows * width * 8, |bytes| {
            for i in 0..rows {
                for (k, x) in recording.row(i).iter().enumerate() {
                    let at = (k * rows + i) * 8;
                    bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
                }
            }
            Ok(())
        })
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
