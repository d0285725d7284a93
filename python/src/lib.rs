//! `redundancy._native`: the Rust side of the Python package (see `python/README.md`).

mod algorithms;
mod controller;
mod convert;
mod errors;
mod model;
mod run;

use pyo3::prelude::*;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

/// Rust heap allocations made so far on the calling thread (to check that a loop of calls on
/// a preallocated `Data` allocates nothing in Rust).
#[pyfunction]
fn rust_allocations() -> usize {
    alloc_counter::allocations()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<model::Model>()?;
    m.add_class::<model::Data>()?;
    m.add_class::<controller::Controller>()?;
    m.add_function(wrap_pyfunction!(rust_allocations, m)?)?;
    algorithms::register(m)?;
    for f in [
        wrap_pyfunction!(model::forward_kinematics, m)?,
        wrap_pyfunction!(model::frame_pose, m)?,
        wrap_pyfunction!(model::frame_jacobian, m)?,
        wrap_pyfunction!(model::frame_jdot_qdot, m)?,
        wrap_pyfunction!(model::task_inertia, m)?,
        wrap_pyfunction!(model::natural_frequencies, m)?,
        wrap_pyfunction!(run::run_trial, m)?,
        wrap_pyfunction!(run::run_study, m)?,
        wrap_pyfunction!(run::merge_study, m)?,
        wrap_pyfunction!(run::reproduce, m)?,
    ] {
        m.add_function(f)?;
    }
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
