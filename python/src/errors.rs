//! The library's errors as Python exceptions.
//!
//! The classes live in `solitary/_errors.py` (they need multiple inheritance: bad input is both a
//! `solitary.Error` and a `ValueError`, an interruption both a `solitary.Error` and a
//! `KeyboardInterrupt`); this module raises them with the library's one-line message.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;
use solitary::error::{Error, Kind};

static INPUT_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static COMPUTATION_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static INTERRUPTED: PyOnceLock<Py<PyType>> = PyOnceLock::new();

fn class<'py>(
    py: Python<'py>,
    cell: &'static PyOnceLock<Py<PyType>>,
    name: &str,
) -> PyResult<&'py Bound<'py, PyType>> {
    cell.import(py, "solitary._errors", name)
}

/// Bad input, raised as `solitary.InputError` (a `ValueError`); falls back to a plain
/// `ValueError` should the Python half of the package be missing.
pub fn input_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    let message = message.into();
    match class(py, &INPUT_ERROR, "InputError") {
        Ok(cls) => PyErr::from_type(cls.clone(), message),
        Err(_) => PyValueError::new_err(message),
    }
}

/// The message, with the command line's `--force` said the Python way.
fn message(err: &Error) -> String {
    err.to_string().replace("--force", "force=True")
}

/// A library error as the matching Python exception.
pub fn to_py(py: Python<'_>, err: &Error) -> PyErr {
    let text = message(err);
    let (cell, name) = match err.kind() {
        Kind::BadInput => return input_error(py, text),
        Kind::Failed => (&COMPUTATION_ERROR, "ComputationError"),
        Kind::Interrupted => (&INTERRUPTED, "Interrupted"),
    };
    match class(py, cell, name) {
        Ok(cls) => PyErr::from_type(cls.clone(), text),
        Err(import) => import,
    }
}

/// A computation that cannot stand behind its result, raised as `solitary.ComputationError`.
pub fn computation_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    match class(py, &COMPUTATION_ERROR, "ComputationError") {
        Ok(cls) => PyErr::from_type(cls.clone(), message.into()),
        Err(import) => import,
    }
}

static DIVERGENCE_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// A truncation asked for past its best, raised as `solitary.DivergenceError` with the time,
/// the order and the best order `K*` as attributes.
pub fn divergence_error(
    py: Python<'_>,
    message: String,
    t: f64,
    order: usize,
    best_order: usize,
) -> PyErr {
    match class(py, &DIVERGENCE_ERROR, "DivergenceError")
        .and_then(|cls| cls.call1((message, t, order, best_order)))
    {
        Ok(err) => PyErr::from_value(err),
        Err(import) => import,
    }
}

static ACCURACY_WARNING: PyOnceLock<Py<PyType>> = PyOnceLock::new();

/// Flags values that are computed correctly but do not describe the wave, as
/// `solitary.AccuracyWarning` (which a warnings filter may turn into an exception).
pub fn warn_accuracy(py: Python<'_>, message: &str) -> PyResult<()> {
    let category = class(py, &ACCURACY_WARNING, "AccuracyWarning")?;
    let message = std::ffi::CString::new(message).unwrap_or_default();
    PyErr::warn(py, category.as_any(), &message, 1)
}
