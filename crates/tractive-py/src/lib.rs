//! The native half of the `tractive` Python package: thin wrappers over the `tractive`
//! library, which computes everything. The Python half (`python/tractive/`) turns what these
//! return into pyarrow tables and dictionaries.

mod contact;
mod errors;
mod guard;
mod run;
mod scenario;
mod study;
mod value;

use pyo3::prelude::*;

#[pymodule(name = "_native")]
fn tractive_native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("TractiveError", py.get_type::<errors::TractiveError>())?;
    m.add("ScenarioError", py.get_type::<errors::ScenarioError>())?;
    m.add("StudyError", py.get_type::<errors::StudyError>())?;
    m.add("RunError", py.get_type::<errors::RunError>())?;
    m.add("InternalError", py.get_type::<errors::InternalError>())?;
    m.add("ContactError", py.get_type::<errors::ContactError>())?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<run::RawRun>()?;
    m.add_class::<study::PyStudy>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(study::run_shipped, m)?)?;
    m.add_function(wrap_pyfunction!(contact::contact_point, m)?)?;
    Ok(())
}
