//! NumPy arrays in and out, checked at the border: float64, the right shape, contiguous,
//! finite. Inputs are copied into preallocated buffers (no Rust allocation); outputs are new
//! NumPy arrays (allocated by NumPy).

use nalgebra::{DMatrix, DVector};
use numpy::{
    dtype, PyArray1, PyArray2, PyArrayDescrMethods, PyArrayMethods, PyUntypedArray,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// A shape as NumPy prints it: (7,) or (7, 7).
fn tuple(shape: &[usize]) -> String {
    let dims: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    format!(
        "({}{})",
        dims.join(", "),
        if shape.len() == 1 { "," } else { "" }
    )
}

/// The array behind `obj`, checked to be float64 of `shape` and C-contiguous.
fn checked<'py>(
    name: &str,
    obj: &Bound<'py, PyAny>,
    shape: &[usize],
    meaning: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let py = obj.py();
    let want = || tuple(shape);
    let arr = obj.cast::<PyUntypedArray>().map_err(|_| {
        let ty = obj
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_else(|_| "?".into());
        PyTypeError::new_err(format!(
            "{name}: expected a NumPy float64 array of shape {} ({meaning}), got a {ty}; use np.asarray({name}, dtype=np.float64)",
            want()
        ))
    })?;
    let dt = arr.dtype();
    if !dt.is_equiv_to(&dtype::<f64>(py)) {
        return Err(PyTypeError::new_err(format!(
            "{name}: dtype {}, expected float64; use np.asarray({name}, dtype=np.float64)",
            dt.str()
                .map(|s| s.to_string())
                .unwrap_or_else(|_| "?".into())
        )));
    }
    if arr.shape() != shape {
        return Err(PyValueError::new_err(format!(
            "{name}: shape {}, expected {} ({meaning})",
            tuple(arr.shape()),
            want()
        )));
    }
    if !arr.is_c_contiguous() {
        return Err(PyValueError::new_err(format!(
            "{name}: the array is not contiguous (a strided view?); pass np.ascontiguousarray({name})"
        )));
    }
    Ok(arr.clone())
}

fn finite(name: &str, values: &[f64], cols: usize) -> PyResult<()> {
    match values.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(k) if cols > 1 => Err(PyValueError::new_err(format!(
            "{name}[{}, {}] = {} is not finite",
            k / cols,
            k % cols,
            values[k]
        ))),
        Some(k) => Err(PyValueError::new_err(format!(
            "{name}[{k}] = {} is not finite",
            values[k]
        ))),
    }
}

/// Copies the vector `obj` (n float64 values, finite) into `out`, whose length is n.
pub fn read_vector(
    name: &str,
    obj: &Bound<'_, PyAny>,
    out: &mut DVector<f64>,
    meaning: &str,
) -> PyResult<()> {
    let arr = checked(name, obj, &[out.len()], meaning)?;
    let arr = arr.cast::<PyArray1<f64>>()?;
    // SAFETY: we hold the GIL, the array is C-contiguous float64 (checked), and the slice is
    // copied before any Python code can run.
    let s = unsafe { arr.as_slice() }.map_err(|e| PyValueError::new_err(e.to_string()))?;
    finite(name, s, 1)?;
    out.as_mut_slice().copy_from_slice(s);
    Ok(())
}

/// A new square matrix from `obj` (n × n, finite).
pub fn matrix_arg(
    name: &str,
    obj: &Bound<'_, PyAny>,
    n: usize,
    meaning: &str,
) -> PyResult<DMatrix<f64>> {
    let arr = checked(name, obj, &[n, n], meaning)?;
    let arr = arr.cast::<PyArray2<f64>>()?;
    // SAFETY: as in `read_vector`.
    let s = unsafe { arr.as_slice() }.map_err(|e| PyValueError::new_err(e.to_string()))?;
    finite(name, s, n)?;
    Ok(DMatrix::from_row_slice(n, n, s))
}

/// The size of the square matrix `obj`.
pub fn square_size(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    match obj.cast::<PyUntypedArray>() {
        Ok(a) if a.ndim() == 2 && a.shape()[0] == a.shape()[1] => Ok(a.shape()[0]),
        Ok(a) => Err(PyValueError::new_err(format!(
            "{name}: shape {}, expected a square matrix",
            tuple(a.shape())
        ))),
        Err(_) => Err(PyTypeError::new_err(format!(
            "{name}: expected a square NumPy float64 array"
        ))),
    }
}

/// A new NumPy vector.
pub fn vector<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// A new C-ordered NumPy matrix of the top-left `rows × cols` block of `m`.
pub fn matrix<'py>(
    py: Python<'py>,
    m: &DMatrix<f64>,
    rows: usize,
    cols: usize,
) -> Bound<'py, PyArray2<f64>> {
    matrix_fn(py, rows, cols, |i, j| m[(i, j)])
}

/// A new C-ordered `rows × cols` NumPy matrix of `f(i, j)`.
pub fn matrix_fn<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    f: impl Fn(usize, usize) -> f64,
) -> Bound<'py, PyArray2<f64>> {
    let out = PyArray2::<f64>::zeros(py, [rows, cols], false);
    // SAFETY: a new array that no one else has seen yet.
    let s = unsafe { out.as_slice_mut() }.expect("a new array is contiguous");
    for i in 0..rows {
        for j in 0..cols {
            s[i * cols + j] = f(i, j);
        }
    }
    out
}

/// JSON as Python: objects as dicts, arrays of numbers as float64 arrays (arrays of equal
/// rows of numbers as matrices), other arrays as lists.
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            (_, Some(x)) => x.into_pyobject(py)?.into_any(),
            _ => n.to_string().into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let numbers = |a: &[Value]| a.iter().all(|x| x.is_f64());
            if !a.is_empty() && numbers(a) {
                let xs: Vec<f64> = a.iter().filter_map(Value::as_f64).collect();
                vector(py, &xs).into_any()
            } else if let Some(rows) = matrix_rows(a) {
                let (r, c) = (rows.len(), rows[0].len());
                let m = DMatrix::from_fn(r, c, |i, j| rows[i][j]);
                matrix(py, &m, r, c).into_any()
            } else {
                let l = PyList::empty(py);
                for x in a {
                    l.append(json_to_py(py, x)?)?;
                }
                l.into_any()
            }
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

fn matrix_rows(a: &[serde_json::Value]) -> Option<Vec<Vec<f64>>> {
    let rows: Vec<Vec<f64>> = a
        .iter()
        .map(|r| {
            let r = r.as_array()?;
            r.iter()
                .map(|x| if x.is_f64() { x.as_f64() } else { None })
                .collect::<Option<Vec<f64>>>()
        })
        .collect::<Option<_>>()?;
    let c = rows.first()?.len();
    (c > 0 && rows.iter().all(|r| r.len() == c)).then_some(rows)
}
