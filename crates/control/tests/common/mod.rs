//! The controller the tests use: the generic one of the model, on its first `dims` directions.

use control::ControllerConfig;

/// [`ControllerConfig::generic`] with the task cut to its first `dims` directions.
pub fn config(model: &rbd::Model, dims: usize) -> ControllerConfig {
    let mut c = ControllerConfig::generic(model);
    c.task.directions.truncate(dims);
    c.task.stiffness.truncate(dims);
    if let Some(b) = c.task.damping.as_mut() {
        b.truncate(dims);
    }
    c
}
