//! The package's exceptions (defined in `redundancy/errors.py`, so that they can also be
//! `ValueError`s) raised from Rust, with the CLI's messages.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyType;

/// An exception of `redundancy.errors` by class name, e.g. `ConfigError`.
pub fn error(kind: &str, message: impl Into<String>) -> PyErr {
    let message = message.into();
    Python::attach(|py| {
        match py
            .import("redundancy.errors")
            .and_then(|m| m.getattr(kind))
            .and_then(|c| Ok(c.cast_into::<PyType>()?))
        {
            Ok(class) => PyErr::from_type(class, message),
            Err(_) => PyRuntimeError::new_err(message),
        }
    })
}

/// A model that cannot be built or a name it does not have.
pub fn model_error(e: impl std::fmt::Display) -> PyErr {
    error("ModelError", e.to_string())
}

/// A configuration that does not parse or is invalid.
pub fn config_error(e: impl std::fmt::Display) -> PyErr {
    error("ConfigError", e.to_string())
}
