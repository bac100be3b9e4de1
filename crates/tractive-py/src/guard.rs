//! Library calls off the interpreter's lock, with a panic turned into `InternalError` instead
//! of unwinding into Python.

use crate::errors::InternalError;
use pyo3::marker::Ungil;
use pyo3::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Run `work` with the GIL released, so that other Python threads go on meanwhile.
pub fn detached<T: Ungil + Send>(
    py: Python<'_>,
    work: impl FnOnce() -> T + Ungil + Send,
) -> PyResult<T> {
    py.detach(|| catch_unwind(AssertUnwindSafe(work)))
        .map_err(|payload| {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "no message".to_string());
            InternalError::new_err(format!("tractive panicked: {message}"))
        })
}
