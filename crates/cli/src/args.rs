//! Argument helpers shared by the subcommands: robot selection and joint-vector parsing.

use anyhow::{bail, Context, Result};
use clap::Args;
use nalgebra::DMatrix;
use nalgebra::DVector;
use rbd::{JointType, Model};

/// `iiwa7`, `planar3r` or a path to a URDF file.
pub fn load_model(spec: &str, tool_length: Option<f64>) -> Result<Model> {
    rbd::builtin::resolve(spec, tool_length).map_err(|e| match e {
        rbd::ModelError::UnknownModel { .. } => anyhow::anyhow!("--model: {e}"),
        rbd::ModelError::BadToolLength { .. } => anyhow::anyhow!("--tool-length: {e}"),
        e => e.into(),
    })
}

/// The default frame: the tip of the model's longest chain ([`rbd::Model::tip_frame`]), said on
/// stderr when it is not the built-in iiwa7's `tool`.
pub fn default_frame(model: &Model) -> String {
    let name = model.frames[model.tip_frame()].name.clone();
    if name != "tool" {
        eprintln!("note: no --frame given; using \"{name}\", the tip of the longest chain");
    }
    name
}

/// The default configuration: the model's home (the paper's q₀ for the built-in iiwa7 models).
pub fn default_q(model: &Model) -> DVector<f64> {
    control::default_rest(model)
}

/// Parses `V,V,...` with one value per joint; degrees (deg/s) for revolute joints unless `rad`,
/// metres (m/s) for prismatic ones. `flag` names the option in errors.
pub fn joint_vector(flag: &str, text: &str, model: &Model, rad: bool) -> Result<DVector<f64>> {
    let values: Vec<f64> = text
        .split(',')
        .map(|s| {
            let s = s.trim();
            let v: f64 = s
                .parse()
                .with_context(|| format!("{flag}: \"{s}\" is not a number"))?;
            if !v.is_finite() {
                bail!("{flag}: value \"{s}\" is not finite");
            }
            Ok(v)
        })
        .collect::<Result<_>>()?;
    if values.len() != model.nv() {
        bail!(
            "{flag}: expected {} values (one per joint of {}: {}), got {}",
            model.nv(),
            model.name,
            model.joint_names(),
            values.len()
        );
    }
    Ok(DVector::from_iterator(
        values.len(),
        values.iter().zip(&model.joints).map(|(v, j)| {
            if rad || j.joint_type == JointType::Prismatic {
                *v
            } else {
                v.to_radians()
            }
        }),
    ))
}

/// A comma-separated list of `n` finite numbers (gains).
pub fn numbers(flag: &str, text: &str, n: usize) -> Result<Vec<f64>> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .with_context(|| format!("{flag}: \"{}\" is not a finite number", s.trim()))
        })
        .collect::<Result<_>>()?;
    if v.len() != n {
        bail!("{flag}: expected {n} values, got {}", v.len());
    }
    Ok(v)
}

/// The robot options shared by the commands that take one.
#[derive(Args, Debug)]
pub struct RobotArgs {
    /// Robot: iiwa7, iiwa7-explicit, planar3r or a URDF file.
    #[arg(long, default_value = "iiwa7")]
    pub model: String,
    /// Distance from the iiwa7 flange to the tool frame [m] (built-in models only); default
    /// 0.06.
    #[arg(long, allow_hyphen_values = true)]
    pub tool_length: Option<f64>,
}

impl RobotArgs {
    /// The model these options name; the loader's warnings go to stderr.
    pub fn load(&self) -> Result<Model> {
        let m = load_model(&self.model, self.tool_length)?;
        for w in &m.warnings {
            eprintln!("warning: {w}");
        }
        Ok(m)
    }
}

/// The joint-state options shared by `inspect` and `torque`.
#[derive(Args, Debug)]
pub struct StateArgs {
    /// Joint positions, comma-separated, degrees (metres for prismatic joints). Default: the
    /// model's home configuration (`torque`: the controller's rest pose).
    #[arg(long, allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Joint velocities, comma-separated, deg/s (m/s for prismatic joints). Default: zeros.
    #[arg(long, allow_hyphen_values = true)]
    pub qd: Option<String>,
    /// Read --q and --qd in radians and rad/s.
    #[arg(long)]
    pub rad: bool,
}

impl StateArgs {
    /// (q, q̇) in radians for `model`; q defaults to its home.
    pub fn state(&self, model: &Model) -> Result<(DVector<f64>, DVector<f64>)> {
        self.state_or(model, default_q(model))
    }

    /// (q, q̇) in radians for `model`; q defaults to `q_default`.
    pub fn state_or(
        &self,
        model: &Model,
        q_default: DVector<f64>,
    ) -> Result<(DVector<f64>, DVector<f64>)> {
        let q = match &self.q {
            Some(t) => joint_vector("--q", t, model, self.rad)?,
            None => q_default,
        };
        let qd = match &self.qd {
            Some(t) => joint_vector("--qd", t, model, self.rad)?,
            None => DVector::zeros(model.nv()),
        };
        Ok((q, qd))
    }
}

/// A matrix as nested rows, for JSON.
pub fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}
