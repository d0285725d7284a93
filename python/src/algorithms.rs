//! The rigid-body algorithms that take (q, v, a) and give a vector, a matrix or a number,
//! generated from one table: each reads its arguments into the `Data`'s buffers, calls the
//! `rbd` function of the same name and returns a new NumPy array (or a float).

use crate::convert::{matrix, vector};
use crate::errors::model_error;
use crate::model::{Data, Model};
use nalgebra::{DMatrix, DVector};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

/// An algorithm's result as the Python value it returns (`n` = nv, the size of a matrix).
trait Output<'py, T> {
    fn to_py(self, py: Python<'py>, n: usize) -> PyResult<T>;
}

impl<'py> Output<'py, Bound<'py, PyArray1<f64>>> for &DVector<f64> {
    fn to_py(self, py: Python<'py>, _: usize) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(vector(py, self.as_slice()))
    }
}

impl<'py> Output<'py, Bound<'py, PyArray2<f64>>> for &DMatrix<f64> {
    fn to_py(self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(matrix(py, self, n, n))
    }
}

impl<'py> Output<'py, f64> for f64 {
    fn to_py(self, _: Python<'py>, _: usize) -> PyResult<f64> {
        Ok(self)
    }
}

impl<'py, T, O: Output<'py, T>, E: std::fmt::Display> Output<'py, T> for Result<O, E> {
    fn to_py(self, py: Python<'py>, n: usize) -> PyResult<T> {
        self.map_err(model_error)?.to_py(py, n)
    }
}

type Vector<'py> = Bound<'py, PyArray1<f64>>;
type Matrix<'py> = Bound<'py, PyArray2<f64>>;

/// `name(model, data, q[, v[, a]]) -> Out`: the arguments after `q` fill the workspace's `v`
/// and `a` in order (named as Python sees them); `rbd::$name` is called on them.
macro_rules! algorithms {
    ($($(#[$doc:meta])* fn $name:ident($($arg:ident),*) -> $out:ident = |$m:ident, $d:ident| $call:expr;)*) => {
        $(
            $(#[$doc])*
            #[pyfunction]
            pub fn $name<'py>(
                py: Python<'py>,
                model: PyRef<'_, Model>,
                mut data: PyRefMut<'_, Data>,
                $($arg: &Bound<'py, PyAny>),*
            ) -> PyResult<$out<'py>> {
                let d = &mut *data;
                d.load(&model, &[$((stringify!($arg), $arg)),*])?;
                let ($m, $d) = (&*model.inner, d);
                let n = $m.nv();
                Output::to_py($call, py, n)
            }
        )*
        /// Every function of the table, to register in the module.
        pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
            $(m.add_function(wrap_pyfunction!($name, m)?)?;)*
            Ok(())
        }
    };
}

/// A number returned as a Python float.
type Scalar<'py> = f64;

algorithms! {
    /// Inverse dynamics τ = M(q) a + C(q, v) v + g(q) (Featherstone's RNEA).
    fn rnea(q, v, a) -> Vector = |m, d| rbd::rnea(m, &mut d.data, &d.q, &d.v, &d.a);
    /// The gravity torque g(q) (Pinocchio's `computeGeneralizedGravity`; `model.gravity` is
    /// the gravity vector).
    fn generalized_gravity(q) -> Vector = |m, d| rbd::gravity(m, &mut d.data, &d.q);
    /// C(q, v) v + g(q) (Pinocchio's `nonLinearEffects`).
    fn nonlinear_effects(q, v) -> Vector = |m, d| rbd::nonlinear_effects(m, &mut d.data, &d.q, &d.v);
    /// The Coriolis and centrifugal torque C(q, v) v.
    fn coriolis_torque(q, v) -> Vector = |m, d| rbd::coriolis_torque(m, &mut d.data, &d.q, &d.v);
    /// The Coriolis matrix C(q, v), Ṁ − 2C skew-symmetric (Pinocchio's `computeCoriolisMatrix`).
    fn coriolis_matrix(q, v) -> Matrix = |m, d| rbd::coriolis_matrix(m, &mut d.data, &d.q, &d.v);
    /// The joint-space inertia M(q), full and symmetric, armature included (CRBA; Pinocchio's
    /// `crba` fills only the upper triangle).
    fn crba(q) -> Matrix = |m, d| rbd::crba(m, &mut d.data, &d.q);
    /// Forward dynamics a = M⁻¹ (τ − C v − g) (Featherstone's ABA).
    fn aba(q, v, tau) -> Vector = |m, d| rbd::aba(m, &mut d.data, &d.q, &d.v, &d.a);
    /// M(q)⁻¹ (Pinocchio's `computeMinverse`, full and symmetric).
    fn minv(q) -> Matrix = |m, d| rbd::minv(m, &mut d.data, &d.q);
    /// Kinetic energy ½ vᵀ M(q) v [J].
    fn kinetic_energy(q, v) -> Scalar = |m, d| rbd::kinetic_energy(m, &mut d.data, &d.q, &d.v);
    /// Potential energy in gravity [J].
    fn potential_energy(q) -> Scalar = |m, d| rbd::potential_energy(m, &mut d.data, &d.q);
}
