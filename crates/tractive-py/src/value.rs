//! Python values to TOML values and back, for `Scenario.set` and `Scenario.get`: numbers,
//! text, booleans, lists and dictionaries.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use toml::Value;

/// A Python value as TOML, or what kind of value it is when TOML has none for it.
pub fn to_toml(obj: &Bound<'_, PyAny>) -> Result<Value, String> {
    if obj.is_instance_of::<PyBool>() {
        return obj
            .extract::<bool>()
            .map(Value::Boolean)
            .map_err(|e| e.to_string());
    }
    if obj.is_instance_of::<PyInt>() {
        return obj
            .extract::<i64>()
            .map(Value::Integer)
            .map_err(|_| "an integer must fit 64 bits".to_string());
    }
    if obj.is_instance_of::<PyFloat>() {
        return obj
            .extract::<f64>()
            .map(Value::Float)
            .map_err(|e| e.to_string());
    }
    if obj.is_instance_of::<PyString>() {
        return obj
            .extract::<String>()
            .map(Value::String)
            .map_err(|e| e.to_string());
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = obj.extract().map_err(|e: PyErr| e.to_string())?;
        return items
            .iter()
            .map(to_toml)
            .collect::<Result<_, _>>()
            .map(Value::Array);
    }
    if let Ok(dict) = obj.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (key, value) in dict.iter() {
            let key: String = key
                .extract()
                .map_err(|_| format!("dictionary keys must be text, got {}", repr(&key)))?;
            table.insert(key, to_toml(&value)?);
        }
        return Ok(Value::Table(table));
    }
    Err("a value must be a number, text, a boolean, a list or a dict".to_string())
}

/// A TOML value as the Python value of the same kind.
pub fn to_python<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::String(text) => text.into_pyobject(py)?.into_any(),
        Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        Value::Float(x) => x.into_pyobject(py)?.into_any(),
        Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let items = items
                .iter()
                .map(|v| to_python(py, v))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Table(table) => {
            let dict = PyDict::new(py);
            for (key, value) in table {
                dict.set_item(key, to_python(py, value)?)?;
            }
            dict.into_any()
        }
    })
}

/// A value for messages: its repr and its type, e.g. `None (NoneType)`.
pub fn describe(obj: &Bound<'_, PyAny>) -> String {
    let kind = obj
        .get_type()
        .name()
        .map_or_else(|_| "?".to_string(), |n| n.to_string());
    format!("{} ({kind})", repr(obj))
}

fn repr(obj: &Bound<'_, PyAny>) -> String {
    obj.repr()
        .map_or_else(|_| "?".to_string(), |r| r.to_string())
}
