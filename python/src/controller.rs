//! `Controller`: a preset, a TOML text or file, or a dict, built on a `Model`.

use crate::convert::{json_to_py, read_vector, vector};
use crate::errors::config_error;
use crate::model::Model;
use numpy::PyArray1;
use pyo3::exceptions::{PyFileNotFoundError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A configuration given as a dict (through JSON), a path (`pathlib.Path` or a `str` ending
/// in `.toml`) or TOML text, parsed by `parse`; `dir` is the file's directory, if any.
pub(crate) fn config_text<T>(
    config: &Bound<'_, PyAny>,
    from_toml: impl Fn(&str) -> Result<T, String>,
) -> PyResult<(T, Option<std::path::PathBuf>)> {
    let py = config.py();
    if config.is_instance_of::<PyDict>() {
        let text: String = py
            .import("json")?
            .call_method1("dumps", (config,))?
            .extract()?;
        let v: toml::Value =
            serde_json::from_str(&text).map_err(|e| config_error(format!("config (dict): {e}")))?;
        let text = toml::to_string(&v).map_err(|e| config_error(format!("config (dict): {e}")))?;
        return Ok((from_toml(&text).map_err(config_error)?, None));
    }
    let path: Option<std::path::PathBuf> = match config.extract::<String>() {
        Ok(s) if s.trim_end().ends_with(".toml") && !s.contains('\n') => Some(s.into()),
        Ok(s) => return Ok((from_toml(&s).map_err(config_error)?, None)),
        Err(_) => Some(config.extract().map_err(|_| {
            PyValueError::new_err(
                "config: expected a dict, a path (pathlib.Path or a str ending in .toml) or TOML text",
            )
        })?),
    };
    let path = path.expect("set above");
    if !path.exists() {
        return Err(PyFileNotFoundError::new_err(format!(
            "cannot read \"{}\": no such file",
            path.display()
        )));
    }
    let text = rbd::read_text(&path, sim::MAX_CONFIG_BYTES, "a configuration file")
        .map_err(|e| config_error(format!("cannot read \"{}\": {e}", path.display())))?;
    let parsed =
        from_toml(&text).map_err(|e| config_error(format!("in {}: {e}", path.display())))?;
    Ok((parsed, path.parent().map(|p| p.to_path_buf())))
}

/// Task 1 + N · Task 2 with compensation and limits, on its own model of the robot.
#[pyclass(module = "redundancy")]
pub struct Controller {
    inner: control::Controller,
    q: nalgebra::DVector<f64>,
    qd: nalgebra::DVector<f64>,
    t: f64,
}

impl Controller {
    fn read(&mut self, q: &Bound<'_, PyAny>, qd: &Bound<'_, PyAny>, t: f64) -> PyResult<()> {
        read_vector("q", q, &mut self.q, "one value per joint")?;
        read_vector("qd", qd, &mut self.qd, "one value per joint")?;
        if !t.is_finite() {
            return Err(PyValueError::new_err(format!(
                "t: {t} is not a finite time"
            )));
        }
        self.t = t;
        self.inner
            .step(&self.q, &self.qd, t)
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }
}

#[pymethods]
impl Controller {
    /// A controller for `model`: `config` a dict, a TOML file or TOML text (a controller
    /// section, or a whole trial file as `run --print-config` writes it), or `preset` one
    /// of paper-1d, paper-4d, paper-1d-low, paper-4d-low (Table II, for the iiwa7) or generic
    /// (sized from any model); neither: paper-1d on the built-in iiwa7 models, generic
    /// otherwise (as `redundancy torque`). `weighting` (0, I, M, B, K) and `frame` override.
    #[new]
    #[pyo3(signature = (model, config = None, *, preset = None, weighting = None, frame = None))]
    fn new(
        model: PyRef<'_, Model>,
        config: Option<&Bound<'_, PyAny>>,
        preset: Option<&str>,
        weighting: Option<&str>,
        frame: Option<&str>,
    ) -> PyResult<Self> {
        let m = &model.inner;
        let mut cfg = match (config, preset) {
            (Some(_), Some(_)) => {
                return Err(PyValueError::new_err("give config or preset, not both"))
            }
            (Some(c), None) => {
                config_text(c, |t| {
                    // A trial file (it names its robot): its [controller], as `run` builds it.
                    let table: toml::Table = toml::from_str(t).map_err(|e| e.to_string())?;
                    if table.contains_key("robot") {
                        Ok(sim::TrialConfig::from_toml(t)?.controller_config(m))
                    } else {
                        control::ControllerConfig::from_toml(t).map_err(|e| e.to_string())
                    }
                })?
                .0
            }
            (None, p) => hermus2021::experiment::table2::for_model(p, &model.spec, m)
                .map_err(config_error)?,
        };
        if let Some(f) = frame {
            cfg.task.frame = Some(f.to_string());
        }
        if let Some(w) = weighting {
            cfg.projector.weighting = control::WeightingSpec::Name(
                w.parse()
                    .map_err(|e: String| config_error(format!("weighting: {e}")))?,
            );
        }
        let inner = cfg.build(m).map_err(config_error)?;
        let n = m.nv();
        Ok(Self {
            inner,
            q: nalgebra::DVector::zeros(n),
            qd: nalgebra::DVector::zeros(n),
            t: 0.0,
        })
    }

    /// One step at (q, qd, t): a dict of the torque and its parts, the keys of
    /// `redundancy torque --json` (tau, tau_task, tau_joint, tau_joint_projected, tau_gravity,
    /// nullspace_projector, wrench, target_position, frame_position, saturated, ...).
    #[pyo3(signature = (q, qd, t = 0.0))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        t: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.read(q, qd, t)?;
        let report = control::StepReport::new(&mut self.inner, &self.q, &self.qd, t);
        let v = serde_json::to_value(&report).map_err(|e| PyValueError::new_err(e.to_string()))?;
        json_to_py(py, &v)
    }

    /// One step at (q, qd, t) returning only the commanded torque (allocates nothing in Rust).
    #[pyo3(signature = (q, qd, t = 0.0))]
    fn torque<'py>(
        &mut self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        t: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.read(q, qd, t)?;
        Ok(vector(py, self.inner.command().tau.as_slice()))
    }

    /// Forgets the previous command (for the torque-rate limit).
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// The weighting matrix's symbol.
    #[getter]
    fn weighting(&self) -> &'static str {
        self.inner.projector.weighting.symbol()
    }

    /// The task frame's name.
    #[getter]
    fn frame(&self) -> String {
        let m = self.inner.model();
        m.frames[self.inner.task.frame].name.clone()
    }

    /// The rest pose of the joint impedance [rad].
    #[getter]
    fn rest<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.inner.joint.rest.as_slice())
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller(frame={:?}, weighting={:?})",
            self.frame(),
            self.weighting()
        )
    }
}
