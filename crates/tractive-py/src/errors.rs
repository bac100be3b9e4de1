//! The library's errors as Python exceptions, with the scenario path, the rule and the value
//! as attributes.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use tractive::scenario::ScenarioError as LibraryScenarioError;
use tractive::study::StudyError as LibraryStudyError;

create_exception!(
    tractive,
    TractiveError,
    PyException,
    "Every error of tractive."
);
create_exception!(
    tractive,
    ScenarioError,
    TractiveError,
    "A scenario that cannot be built: `path` (the dotted scenario path), `rule`, `value`, and \
     `issues`, a list of (path, rule, value) for every broken rule."
);
create_exception!(
    tractive,
    StudyError,
    TractiveError,
    "A study that cannot run: `issues`, a list of (place, message), the place in the study file."
);
create_exception!(
    tractive,
    RunError,
    TractiveError,
    "A run that could not start: its vehicle cannot be built (e.g. stand at rest) or its solver \
     refuses its options. A solver failure during the run ends it early instead, with its \
     results so far and the reason in `summary[\"problems\"]`."
);
create_exception!(
    tractive,
    ContactError,
    TractiveError,
    "A wheelset state the contact tools refuse (an argument out of range, named in the \
     message) or cannot solve (no rigid contact, loads no height and roll carry)."
);
create_exception!(
    tractive,
    InternalError,
    TractiveError,
    "A fault inside tractive (a Rust panic); please report it with the scenario."
);

/// A scenario error as `ScenarioError`, its first issue as `path`, `rule`, `value`.
pub fn scenario_error(py: Python<'_>, error: &LibraryScenarioError) -> PyErr {
    let issues: Vec<(String, String, String)> = match error {
        LibraryScenarioError::Invalid(issues) => issues
            .iter()
            .map(|i| (i.path.clone(), i.rule.clone(), i.value.clone()))
            .collect(),
        LibraryScenarioError::Override { assignment, reason } => {
            let (path, value) = assignment.split_once('=').unwrap_or((assignment, ""));
            vec![(path.trim().to_string(), reason.clone(), value.to_string())]
        }
        LibraryScenarioError::Syntax { origin, reason } => {
            vec![(
                String::new(),
                format!("{origin}: not valid TOML: {reason}"),
                String::new(),
            )]
        }
        LibraryScenarioError::Read { path, reason } => {
            vec![(
                String::new(),
                format!("cannot read {path}: {reason}"),
                String::new(),
            )]
        }
    };
    with_issue_attributes(py, ScenarioError::new_err(error.to_string()), issues)
}

/// A `ScenarioError` of one issue.
pub fn scenario_issue(py: Python<'_>, path: &str, rule: &str, value: &str) -> PyErr {
    let message = format!("{path}: {rule}, got {value}");
    let issue = (path.to_string(), rule.to_string(), value.to_string());
    with_issue_attributes(py, ScenarioError::new_err(message), vec![issue])
}

fn with_issue_attributes(
    py: Python<'_>,
    err: PyErr,
    issues: Vec<(String, String, String)>,
) -> PyErr {
    let (path, rule, value) = issues.first().cloned().unwrap_or_default();
    let instance = err.value(py);
    let set = || -> PyResult<()> {
        instance.setattr("path", path)?;
        instance.setattr("rule", rule)?;
        instance.setattr("value", value)?;
        instance.setattr("issues", issues)
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// A study error as `StudyError`, with its issues as (place, message).
pub fn study_error(py: Python<'_>, error: &LibraryStudyError) -> PyErr {
    let err = StudyError::new_err(error.to_string());
    let issues: Vec<(String, String)> = error
        .issues
        .iter()
        .map(|i| (i.path.clone(), i.message.clone()))
        .collect();
    match err.value(py).setattr("issues", issues) {
        Ok(()) => err,
        Err(e) => e,
    }
}
