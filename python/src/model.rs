//! `Model` and `Data` and the rigid-body algorithms as plain functions
//! `algorithm(model, data, q, ...)`, as in Pinocchio; every array float64.

use crate::convert::{matrix, matrix_arg, matrix_fn, read_vector, square_size, vector};
use crate::errors::model_error;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyFileNotFoundError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyInt, PyString};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

static NEXT_ID: AtomicU64 = AtomicU64::new(1);

/// A robot model: joints, bodies, frames, limits (constant; see `Data` for the workspace).
#[pyclass(module = "redundancy", frozen)]
pub struct Model {
    pub(crate) inner: Arc<rbd::Model>,
    /// What it was loaded from: a built-in name or a URDF's path.
    pub(crate) spec: String,
    id: u64,
}

impl Model {
    pub(crate) fn wrap(inner: rbd::Model, spec: String) -> Self {
        Self {
            inner: Arc::new(inner),
            spec,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        }
    }

    /// The index of a frame given by name or index (allocates nothing in Rust: under the
    /// 3.9 stable ABI a name is read through its UTF-8 bytes).
    pub(crate) fn frame(&self, frame: &Bound<'_, PyAny>) -> PyResult<usize> {
        let by_name = with_str(frame, |name| {
            match self.inner.frames.iter().position(|f| f.name == name) {
                Some(i) => Ok(i),
                None => Err(model_error(self.inner.frame_id(name).unwrap_err())),
            }
        })?;
        if let Some(i) = by_name {
            return Ok(i);
        }
        let index = if frame.cast::<PyInt>().is_ok() {
            frame.extract::<usize>().ok()
        } else {
            None
        };
        match index {
            Some(i) if i < self.inner.frames.len() => Ok(i),
            _ => Err(PyValueError::new_err(format!(
                "frame: {} is neither a frame name nor an index below {}",
                frame.repr().map(|r| r.to_string()).unwrap_or_default(),
                self.inner.frames.len()
            ))),
        }
    }
}

/// `f` of the text of `obj` if it is a str (None otherwise), without a Rust allocation: under
/// the 3.9 stable ABI a str is read through its UTF-8 bytes.
pub(crate) fn with_str<R>(
    obj: &Bound<'_, PyAny>,
    f: impl FnOnce(&str) -> PyResult<R>,
) -> PyResult<Option<R>> {
    let Ok(s) = obj.cast::<PyString>() else {
        return Ok(None);
    };
    // SAFETY: `s` is a str; the call returns a new reference, or NULL with an exception set.
    let bytes = unsafe {
        Bound::from_owned_ptr_or_err(obj.py(), pyo3::ffi::PyUnicode_AsUTF8String(s.as_ptr()))?
    };
    let bytes = bytes.cast::<PyBytes>()?;
    let text =
        std::str::from_utf8(bytes.as_bytes()).map_err(|e| PyValueError::new_err(e.to_string()))?;
    f(text).map(Some)
}

/// A built-in model or a URDF file ([`rbd::builtin::resolve`], as `--model` and a config's
/// `robot.model`); a name that is neither is a `FileNotFoundError`.
pub(crate) fn load(spec: &str, tool_length: Option<f64>) -> PyResult<rbd::Model> {
    rbd::builtin::resolve(spec, tool_length).map_err(|e| match e {
        rbd::ModelError::UnknownModel { .. } => PyFileNotFoundError::new_err(e.to_string()),
        rbd::ModelError::BadToolLength { .. } => PyValueError::new_err(format!("tool_length: {e}")),
        e => model_error(e),
    })
}

fn limits(m: &rbd::Model, f: impl Fn(&rbd::JointLimits) -> f64) -> Vec<f64> {
    m.joints.iter().map(|j| f(&j.limits)).collect()
}

#[pymethods]
impl Model {
    /// A built-in model (`iiwa7`, `iiwa7-explicit`, `planar3r`; `tool_length` places the
    /// iiwa7's tool frame, default 0.06 m) or a URDF file.
    #[new]
    #[pyo3(signature = (name = "iiwa7", tool_length = None))]
    fn new(name: &str, tool_length: Option<f64>) -> PyResult<Self> {
        Ok(Self::wrap(load(name, tool_length)?, name.to_string()))
    }

    /// A model from a URDF file.
    #[staticmethod]
    fn from_urdf(path: std::path::PathBuf) -> PyResult<Self> {
        if !path.exists() {
            return Err(PyFileNotFoundError::new_err(format!(
                "no URDF file at \"{}\"",
                path.display()
            )));
        }
        Ok(Self::wrap(
            rbd::load_urdf_file(&path).map_err(model_error)?,
            path.display().to_string(),
        ))
    }

    /// A model from URDF text; `source` names it in errors.
    #[staticmethod]
    #[pyo3(signature = (text, source = "<string>"))]
    fn from_urdf_string(text: &str, source: &str) -> PyResult<Self> {
        Ok(Self::wrap(
            rbd::load_urdf_str(text, source).map_err(model_error)?,
            source.to_string(),
        ))
    }

    /// A new workspace for this model (Pinocchio's `model.createData()`).
    fn create_data(slf: &Bound<'_, Self>) -> Data {
        Data::for_model(slf.get())
    }

    /// The model's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }
    /// Degrees of freedom (= len q = len v).
    #[getter]
    fn nv(&self) -> usize {
        self.inner.nv()
    }
    /// Configuration size (= nv: revolute and prismatic joints only).
    #[getter]
    fn nq(&self) -> usize {
        self.inner.nv()
    }
    /// The joints' names, in the order of q.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints.iter().map(|j| j.name.clone()).collect()
    }
    /// The frames' names (links, fixed frames, built-in tool frames), by index.
    #[getter]
    fn frame_names(&self) -> Vec<String> {
        self.inner.frames.iter().map(|f| f.name.clone()).collect()
    }
    /// The tip of the longest chain (the default task frame).
    #[getter]
    fn tip_frame(&self) -> String {
        self.inner.frames[self.inner.tip_frame()].name.clone()
    }
    /// Lower joint limits [rad or m].
    #[getter]
    fn lower_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &limits(&self.inner, |l| l.lower))
    }
    /// Upper joint limits [rad or m].
    #[getter]
    fn upper_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &limits(&self.inner, |l| l.upper))
    }
    /// Velocity limits [rad/s or m/s].
    #[getter]
    fn velocity_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &limits(&self.inner, |l| l.velocity))
    }
    /// Effort limits τ̄ [N·m or N].
    #[getter]
    fn effort_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, &limits(&self.inner, |l| l.effort))
    }
    /// The home configuration: the model's own rest pose (`docs/models.md`).
    #[getter]
    fn home<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, control::default_rest(&self.inner).as_slice())
    }
    /// Gravity in the base frame [m/s²].
    #[getter]
    fn gravity<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.inner.gravity.as_slice())
    }
    /// Total mass [kg].
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass()
    }
    /// What the loader noticed (e.g. joints without limits).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }
    /// The links' shapes for drawing, one dict each: `link`, `body` (index of the body it
    /// moves with, None for the base), `source` ("visual", or "collision" where a link's
    /// visuals are meshes), `kind` (box, cylinder, sphere, capsule, mesh) with its sizes [m]
    /// (`size`; `radius`, `length`) or its `filename` (as the URDF names it) and `scale`,
    /// `placement` (4 × 4, in the body's frame) and `color` (the material's r, g, b, a, or
    /// None).
    #[getter]
    fn geometry<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let shapes: Vec<serde_json::Value> = self
            .inner
            .geometry
            .iter()
            .map(|g| {
                let mut v = match &g.shape {
                    rbd::Shape::Box { size } => serde_json::json!({"kind": "box", "size": size}),
                    rbd::Shape::Cylinder { radius, length } => {
                        serde_json::json!({"kind": "cylinder", "radius": radius, "length": length})
                    }
                    rbd::Shape::Capsule { radius, length } => {
                        serde_json::json!({"kind": "capsule", "radius": radius, "length": length})
                    }
                    rbd::Shape::Sphere { radius } => {
                        serde_json::json!({"kind": "sphere", "radius": radius})
                    }
                    rbd::Shape::Mesh { filename, scale } => {
                        serde_json::json!({"kind": "mesh", "filename": filename, "scale": scale})
                    }
                };
                let (r, t) = (g.placement.rotation, g.placement.translation);
                let placement: Vec<Vec<f64>> = (0..4)
                    .map(|i| {
                        if i == 3 {
                            vec![0.0, 0.0, 0.0, 1.0]
                        } else {
                            vec![r[(i, 0)], r[(i, 1)], r[(i, 2)], t[i]]
                        }
                    })
                    .collect();
                v["link"] = g.link.clone().into();
                v["body"] = serde_json::json!(g.body);
                v["source"] = match g.source {
                    rbd::geometry::Source::Visual => "visual",
                    rbd::geometry::Source::Collision => "collision",
                }
                .into();
                v["placement"] = serde_json::json!(placement);
                v["color"] = serde_json::json!(g.color);
                v
            })
            .collect();
        crate::convert::json_to_py(py, &serde_json::Value::Array(shapes))
    }
    /// The index of the frame called `name`.
    fn frame_id(&self, name: &str) -> PyResult<usize> {
        self.inner.frame_id(name).map_err(model_error)
    }
    fn __repr__(&self) -> String {
        format!(
            "Model(name={:?}, nv={}, joints={:?})",
            self.inner.name,
            self.inner.nv(),
            self.joint_names()
        )
    }
}

/// The workspace of the algorithms for one model, preallocated: calls on it allocate nothing
/// in Rust (their results are new NumPy arrays).
#[pyclass(module = "redundancy")]
pub struct Data {
    pub(crate) data: rbd::Data,
    model_id: u64,
    pub(crate) q: nalgebra::DVector<f64>,
    pub(crate) v: nalgebra::DVector<f64>,
    pub(crate) a: nalgebra::DVector<f64>,
}

impl Data {
    fn for_model(m: &Model) -> Self {
        let n = m.inner.nv();
        Self {
            data: rbd::Data::new(&m.inner),
            model_id: m.id,
            q: nalgebra::DVector::zeros(n),
            v: nalgebra::DVector::zeros(n),
            a: nalgebra::DVector::zeros(n),
        }
    }

    fn check(&self, model: &Model) -> PyResult<()> {
        if self.model_id != model.id {
            return Err(PyValueError::new_err(
                "data: this workspace was made for another model; use model.create_data()",
            ));
        }
        Ok(())
    }

    /// Checks the model and reads `args` in order into q, v and a (each named as Python
    /// sees it in errors).
    pub(crate) fn load(
        &mut self,
        model: &Model,
        args: &[(&str, &Bound<'_, PyAny>)],
    ) -> PyResult<()> {
        self.check(model)?;
        for ((name, x), buffer) in args.iter().zip([&mut self.q, &mut self.v, &mut self.a]) {
            read_vector(name, x, buffer, "one value per joint")?;
        }
        Ok(())
    }
}

#[pymethods]
impl Data {
    /// A workspace for `model` (the same as `model.create_data()`).
    #[new]
    fn new(model: PyRef<'_, Model>) -> Self {
        Self::for_model(&model)
    }
}

fn reference(name: Option<&Bound<'_, PyAny>>) -> PyResult<rbd::Reference> {
    let Some(name) = name else {
        return Ok(rbd::Reference::Base);
    };
    let bad = || {
        PyValueError::new_err(format!(
            "reference: {} is not \"world_aligned\" (Pinocchio's LOCAL_WORLD_ALIGNED) or \"local\"",
            name.repr().map(|r| r.to_string()).unwrap_or_default()
        ))
    };
    with_str(name, |s| {
        if s.eq_ignore_ascii_case("world_aligned") || s.eq_ignore_ascii_case("local_world_aligned")
        {
            Ok(rbd::Reference::Base)
        } else if s.eq_ignore_ascii_case("local") {
            Ok(rbd::Reference::Local)
        } else {
            Err(bad())
        }
    })?
    .ok_or_else(bad)
}

/// Task directions by name: all, translation, rotation, or a list of x, y, z, rx, ry, rz.
pub(crate) fn directions(obj: &Bound<'_, PyAny>) -> PyResult<rbd::Directions> {
    const NAMES: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];
    if let Ok(s) = obj.extract::<String>() {
        return match s.as_str() {
            "all" => Ok(rbd::Directions::ALL),
            "translation" => Ok(rbd::Directions::TRANSLATION),
            "rotation" => Ok(rbd::Directions::ROTATION),
            other => Err(PyValueError::new_err(format!(
                "directions: \"{other}\" is not all, translation, rotation or a list of x, y, z, rx, ry, rz"
            ))),
        };
    }
    let names: Vec<String> = obj.extract().map_err(|_| {
        PyValueError::new_err(
            "directions: expected \"all\", \"translation\", \"rotation\" or a list of names",
        )
    })?;
    let rows = names
        .iter()
        .map(|n| {
            NAMES.iter().position(|x| x == n).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "directions: \"{n}\" is not one of x, y, z, rx, ry, rz"
                ))
            })
        })
        .collect::<PyResult<Vec<usize>>>()?;
    rbd::Directions::from_rows(&rows)
        .ok_or_else(|| PyValueError::new_err("directions: the list is empty"))
}

/// Forward kinematics: the pose of every frame at q (`model.frame_names` order) as an
/// (n_frames, 4, 4) array of homogeneous matrices (Pinocchio's `forwardKinematics` +
/// `updateFramePlacements`, `data.oMf`).
#[pyfunction]
pub fn forward_kinematics<'py>(
    py: Python<'py>,
    model: PyRef<'_, Model>,
    mut data: PyRefMut<'_, Data>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, numpy::PyArray3<f64>>> {
    let d = &mut *data;
    d.load(&model, &[("q", q)])?;
    let m = &model.inner;
    rbd::forward_kinematics(m, &mut d.data, &d.q);
    let out = numpy::PyArray3::<f64>::zeros(py, [m.frames.len(), 4, 4], false);
    // SAFETY: a new array that no one else has seen yet.
    let s =
        unsafe { numpy::PyArrayMethods::as_slice_mut(&out) }.expect("a new array is contiguous");
    for (f, h) in s.chunks_exact_mut(16).enumerate() {
        let p = rbd::frame_pose(m, &d.data, f);
        for i in 0..3 {
            for j in 0..3 {
                h[4 * i + j] = p.rotation[(i, j)];
            }
            h[4 * i + 3] = p.translation[i];
        }
        h[15] = 1.0;
    }
    Ok(out)
}

/// The pose of `frame` at q as a 4 × 4 homogeneous matrix (Pinocchio's
/// `updateFramePlacement(...).homogeneous`).
#[pyfunction]
pub fn frame_pose<'py>(
    py: Python<'py>,
    model: PyRef<'_, Model>,
    mut data: PyRefMut<'_, Data>,
    q: &Bound<'py, PyAny>,
    frame: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let f = model.frame(frame)?;
    let d = &mut *data;
    d.load(&model, &[("q", q)])?;
    rbd::forward_kinematics(&model.inner, &mut d.data, &d.q);
    let p = rbd::frame_pose(&model.inner, &d.data, f);
    Ok(matrix_fn(py, 4, 4, |i, j| match (i, j) {
        (3, 3) => 1.0,
        (3, _) => 0.0,
        (_, 3) => p.translation[i],
        _ => p.rotation[(i, j)],
    }))
}

/// The 6 × nv Jacobian of `frame`'s origin at q, rows (v, ω): in base axes
/// (`"world_aligned"`, Pinocchio's LOCAL_WORLD_ALIGNED) or the frame's (`"local"`).
#[pyfunction]
#[pyo3(signature = (model, data, q, frame, reference = None))]
pub fn frame_jacobian<'py>(
    py: Python<'py>,
    model: PyRef<'_, Model>,
    mut data: PyRefMut<'_, Data>,
    q: &Bound<'py, PyAny>,
    frame: &Bound<'py, PyAny>,
    reference: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (f, r) = (model.frame(frame)?, self::reference(reference)?);
    let d = &mut *data;
    d.load(&model, &[("q", q)])?;
    rbd::forward_kinematics(&model.inner, &mut d.data, &d.q);
    rbd::frame_jacobian(&model.inner, &mut d.data, f, r);
    Ok(matrix(py, &d.data.jacobian, 6, model.inner.nv()))
}

/// J̇(q, v) v of `frame` in base axes: the classical acceleration (linear, angular) of its
/// origin at zero joint acceleration, without gravity.
#[pyfunction]
pub fn frame_jdot_qdot<'py>(
    py: Python<'py>,
    model: PyRef<'_, Model>,
    mut data: PyRefMut<'_, Data>,
    q: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    frame: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let f = model.frame(frame)?;
    let d = &mut *data;
    d.load(&model, &[("q", q), ("v", v)])?;
    let x = rbd::frame_jdot_qdot(&model.inner, &mut d.data, &d.q, &d.v, f);
    Ok(vector(py, x.as_slice()))
}

/// The task-space inertia Λ = (J M⁻¹ Jᵀ)⁻¹ of `frame` in `directions` (base axes).
#[pyfunction]
#[pyo3(signature = (model, data, q, frame, directions = None))]
pub fn task_inertia<'py>(
    py: Python<'py>,
    model: PyRef<'_, Model>,
    mut data: PyRefMut<'_, Data>,
    q: &Bound<'py, PyAny>,
    frame: &Bound<'py, PyAny>,
    directions: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let f = model.frame(frame)?;
    let dirs = directions
        .map(self::directions)
        .transpose()?
        .unwrap_or(rbd::Directions::ALL);
    let d = &mut *data;
    d.load(&model, &[("q", q)])?;
    let m = &model.inner;
    rbd::forward_kinematics(m, &mut d.data, &d.q);
    rbd::frame_jacobian(m, &mut d.data, f, rbd::Reference::Base);
    rbd::crba_from_kinematics(m, &mut d.data);
    rbd::factor_mass_matrix(&mut d.data).map_err(model_error)?;
    // The Jacobian is read while Λ is written: a swap keeps both without a copy.
    let jac = std::mem::replace(&mut d.data.jacobian, nalgebra::DMatrix::zeros(0, 0));
    let m = dirs.len();
    let lam =
        rbd::task_inertia(&mut d.data, &jac, dirs).map(|l| matrix_fn(py, m, m, |i, j| l[(i, j)]));
    d.data.jacobian = jac;
    lam.map_err(|e| {
        PyValueError::new_err(format!(
            "task_inertia: J M⁻¹ Jᵀ is singular in these directions at this q (the Jacobian loses rank): {e}"
        ))
    })
}

/// Natural frequencies [Hz], ascending, of M⁻¹K: K a = ω² M a (the paper's Appendix A).
#[pyfunction]
pub fn natural_frequencies<'py>(
    py: Python<'py>,
    mass: &Bound<'py, PyAny>,
    stiffness: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let n = square_size("mass", mass)?;
    let m = matrix_arg("mass", mass, n, "square")?;
    let k = matrix_arg("stiffness", stiffness, n, "the size of mass")?;
    let f = rbd::natural_frequencies(&m, &k)
        .ok_or_else(|| PyValueError::new_err("mass: not symmetric positive definite"))?;
    Ok(vector(py, &f))
}
