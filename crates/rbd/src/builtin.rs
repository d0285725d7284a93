//! The built-in robots: the KUKA LBR iiwa 7 R800 (two parameter sets) and a planar 3R arm.

use crate::error::ModelError;
use crate::model::Model;
use crate::spatial::Pose;
use crate::urdf::load_urdf_str;
use nalgebra::Vector3;

/// The iiwa7 URDF shipped with the crate (tool frame 0.06 m beyond the flange).
pub const IIWA7_URDF: &str = include_str!("../models/iiwa7.urdf");
/// The iiwa7 with the parameters of the Exp[licit] toolbox (explicit-robotics/Explicit-MATLAB,
/// `robots/iiwa7.m`; `docs/models.md`).
pub const IIWA7_EXPLICIT_URDF: &str = include_str!("../models/iiwa7-explicit.urdf");
/// The names [`by_name`] knows.
pub const NAMES: [&str; 3] = ["iiwa7", "iiwa7-explicit", "planar3r"];
/// The planar 3R URDF shipped with the crate.
pub const PLANAR3R_URDF: &str = include_str!("../models/planar3r.urdf");
/// Default distance from the flange to the centre of the U-joint [m] (docs/design.md §1).
pub const DEFAULT_TOOL_LENGTH: f64 = 0.06;
/// The built-in iiwa7's home [deg]: shoulder 40° forward, elbow −80°, wrist 50°, the other
/// joints at zero — a pose of ours, well inside every joint limit and away from the arm's
/// singularities (no two joint axes aligned), so that a task at the tool can move in all six
/// directions from it. (The URDF's all-zero pose is the arm stretched straight up: singular.)
pub const IIWA7_HOME_DEG: [f64; 7] = [0.0, 40.0, 0.0, -80.0, 0.0, 50.0, 0.0];

/// The KUKA LBR iiwa 7 R800 with its `tool` frame `tool_length` metres beyond the flange along
/// the flange's z axis; its home is [`IIWA7_HOME_DEG`].
pub fn iiwa7(tool_length: f64) -> Model {
    with_tool(
        load_urdf_str(IIWA7_URDF, "<built-in iiwa7>").expect("built-in iiwa7 URDF is valid"),
        tool_length,
    )
}

/// The iiwa7 as the Exp[licit] toolbox models it: masses 2.7426 4.9464 2.5451 4.6376 1.7140
/// 2.4272 0.4219 kg, diagonal inertias about the COMs, flange 31.4 mm beyond joint 7; `tool`
/// frame `tool_length` beyond the flange; home [`IIWA7_HOME_DEG`] (`docs/models.md`).
pub fn iiwa7_explicit(tool_length: f64) -> Model {
    with_tool(
        load_urdf_str(IIWA7_EXPLICIT_URDF, "<built-in iiwa7-explicit>")
            .expect("built-in iiwa7-explicit URDF is valid"),
        tool_length,
    )
}

/// The most a tool frame may reach beyond the flange [m].
pub const MAX_TOOL_LENGTH: f64 = 0.5;

/// The one resolver of a model's name, used by every command, config and binding: a built-in
/// robot (see [`NAMES`]; `tool_length` places its tool frame, default
/// [`DEFAULT_TOOL_LENGTH`]) or else the path of a URDF file (which takes no tool length).
pub fn resolve(spec: &str, tool_length: Option<f64>) -> Result<Model, ModelError> {
    if let Some(l) = tool_length {
        if !(l.is_finite() && (0.0..=MAX_TOOL_LENGTH).contains(&l)) {
            return Err(ModelError::BadToolLength {
                value: l,
                message: format!("must be a finite length in [0, {MAX_TOOL_LENGTH}] m"),
            });
        }
    }
    if let Some(m) = by_name(spec, tool_length.unwrap_or(DEFAULT_TOOL_LENGTH)) {
        return Ok(m);
    }
    let path = std::path::Path::new(spec);
    if !path.exists() || path.is_dir() {
        return Err(ModelError::UnknownModel {
            spec: spec.to_string(),
            names: NAMES.join(", "),
        });
    }
    if let Some(l) = tool_length {
        return Err(ModelError::BadToolLength {
            value: l,
            message: format!("only built-in models take a tool length; \"{spec}\" is a file"),
        });
    }
    crate::load_urdf_file(spec)
}

/// A built-in robot by name (see [`NAMES`]); `tool_length` applies to the iiwa7 variants.
pub fn by_name(name: &str, tool_length: f64) -> Option<Model> {
    match name {
        "iiwa7" => Some(iiwa7(tool_length)),
        "iiwa7-explicit" => Some(iiwa7_explicit(tool_length)),
        "planar3r" => Some(planar3r()),
        _ => None,
    }
}

fn with_tool(mut m: Model, tool_length: f64) -> Model {
    let tool = Pose {
        rotation: nalgebra::Matrix3::identity(),
        translation: Vector3::new(0.0, 0.0, tool_length),
    };
    m.add_frame("tool", "flange", tool)
        .expect("the iiwa7 URDF has a flange frame");
    m.home = iiwa7_home().iter().copied().collect();
    m
}

/// The planar 3R arm: three thin rods of 1/3 m and 1/3 kg in the horizontal plane (no gravity),
/// frame `tip` at the end of the last link.
pub fn planar3r() -> Model {
    let mut m = load_urdf_str(PLANAR3R_URDF, "<built-in planar3r>")
        .expect("built-in planar3r URDF is valid");
    m.gravity = Vector3::zeros();
    m
}

/// URDF text of a planar chain of `n` revolute joints about z: equal thin rods of total length
/// `length` and total mass `mass` (each m/n, l/n, inertia (m/n)(l/n)²/12 about its centre),
/// frame `tip` at the end; [`planar3r`] is `planar_chain_urdf(3, 1.0, 1.0)`.
pub fn planar_chain_urdf(n: usize, length: f64, mass: f64) -> String {
    chain_urdf(
        &format!("planar{n}"),
        n,
        length,
        mass,
        0,
        &["0 0 1"],
        "continuous",
        "",
        0.0,
    )
}

/// URDF text of a spatial chain of `n` revolute joints whose axes turn z, y, x, z, …: rods of
/// 1/n m and 1/n kg along z (inertia m l²/12 across, m l²/120 about the rod, so that M is
/// positive definite everywhere), joint limits ±3 rad, frame `tip` at the end. The generated
/// arm of the scaling benchmarks (the same file on Pinocchio's side).
pub fn spatial_chain_urdf(n: usize) -> String {
    let limit = "<limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/>";
    let axes = ["0 0 1", "0 1 0", "1 0 0"];
    chain_urdf(
        &format!("chain{n}"),
        n,
        1.0,
        1.0,
        2,
        &axes,
        "revolute",
        limit,
        0.1,
    )
}

/// A chain of `n` equal rods along base axis `along` (0 = x, 2 = z) with joint axes cycling
/// through `axes`; `polar` is the inertia about the rod as a share of the inertia across it.
#[allow(clippy::too_many_arguments)]
fn chain_urdf(
    name: &str,
    n: usize,
    length: f64,
    mass: f64,
    along: usize,
    axes: &[&str],
    joint_type: &str,
    limit: &str,
    polar: f64,
) -> String {
    let (l, m) = (length / n as f64, mass / n as f64);
    let i = m * l * l / 12.0;
    let vec = |v: f64| match along {
        0 => format!("{v:?} 0 0"),
        _ => format!("0 0 {v:?}"),
    };
    let about = if polar == 0.0 {
        "0".to_string()
    } else {
        format!("{:?}", i * polar)
    };
    let across = format!("{i:?}");
    let (ixx, izz) = if along == 0 {
        (&about, &across)
    } else {
        (&across, &about)
    };
    let mut s = format!("<robot name=\"{name}\">\n  <link name=\"base\"/>\n");
    for k in 1..=n {
        let parent = if k == 1 {
            "base".to_string()
        } else {
            format!("link{}", k - 1)
        };
        let offset = if k == 1 { 0.0 } else { l };
        s += &format!(
            "  <link name=\"link{k}\"><inertial><origin xyz=\"{}\"/><mass value=\"{m:?}\"/><inertia ixx=\"{ixx}\" ixy=\"0\" ixz=\"0\" iyy=\"{across}\" iyz=\"0\" izz=\"{izz}\"/></inertial></link>\n",
            vec(l / 2.0)
        );
        s += &format!(
            "  <joint name=\"joint{k}\" type=\"{joint_type}\"><parent link=\"{parent}\"/><child link=\"link{k}\"/><origin xyz=\"{}\"/><axis xyz=\"{}\"/>{limit}</joint>\n",
            vec(offset),
            axes[(k - 1) % axes.len()]
        );
    }
    s += &format!(
        "  <link name=\"tip\"/>\n  <joint name=\"tip_joint\" type=\"fixed\"><parent link=\"link{n}\"/><child link=\"tip\"/><origin xyz=\"{}\"/></joint>\n</robot>\n",
        vec(l)
    );
    s
}

/// The planar chain of [`planar_chain_urdf`] as a model, in a horizontal plane (no gravity).
pub fn planar_chain(n: usize, length: f64, mass: f64) -> Model {
    let mut m = load_urdf_str(
        &planar_chain_urdf(n, length, mass),
        "<built-in planar chain>",
    )
    .expect("generated planar chain URDF is valid");
    m.gravity = Vector3::zeros();
    m
}

/// The built-in iiwa7's home ([`IIWA7_HOME_DEG`]) in radians.
pub fn iiwa7_home() -> nalgebra::DVector<f64> {
    nalgebra::DVector::from_iterator(7, IIWA7_HOME_DEG.iter().map(|d| d.to_radians()))
}
