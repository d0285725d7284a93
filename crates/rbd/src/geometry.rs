//! Link geometry for drawing: the shapes of a URDF's `<visual>` elements with their material's
//! colour, and its `<collision>` ones where a link has no visual primitive (what a drawing falls
//! back on when a visual mesh file cannot be found), each placed in the body its link is merged
//! into. Kinematics and dynamics never read it.

use crate::model::Frame;
use crate::spatial::Pose;

/// A shape in its own frame, as URDF defines it.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A box centred on the origin, edge lengths along x, y, z [m].
    Box {
        /// Edge lengths [m].
        size: [f64; 3],
    },
    /// A cylinder along z centred on the origin [m].
    Cylinder {
        /// Radius [m].
        radius: f64,
        /// Length [m].
        length: f64,
    },
    /// A sphere centred on the origin [m].
    Sphere {
        /// Radius [m].
        radius: f64,
    },
    /// A capsule along z centred on the origin: a cylinder of `length` with hemispherical caps [m].
    Capsule {
        /// Radius [m].
        radius: f64,
        /// Length of the cylinder between the caps [m].
        length: f64,
    },
    /// A mesh file, as the URDF names it (`package://`, `file://` or a path relative to the
    /// URDF); read by the drawing (`replay::mesh`), never by the dynamics.
    Mesh {
        /// The file as the URDF names it.
        filename: String,
        /// Scale along x, y, z.
        scale: [f64; 3],
    },
}

/// Where a shape came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// A `<visual>` element.
    Visual,
    /// A `<collision>` element (its link has no visual primitive).
    Collision,
}

/// One shape fixed to a body.
#[derive(Clone, Debug, PartialEq)]
pub struct Geometry {
    /// The URDF link it belongs to.
    pub link: String,
    /// The body it moves with; `None` for the base.
    pub body: Option<usize>,
    /// Its frame in the body's frame: the link's placement ∘ the element's `<origin>`.
    pub placement: Pose,
    /// The shape.
    pub shape: Shape,
    /// The element it came from.
    pub source: Source,
    /// The `<material>`'s colour (r, g, b, a in [0, 1]), inline or by name from the robot's
    /// materials; a visual's only.
    pub color: Option<[f64; 4]>,
}

impl Geometry {
    /// Whether a drawing can show it (every shape but a mesh).
    pub fn is_primitive(&self) -> bool {
        !matches!(self.shape, Shape::Mesh { .. })
    }
}

/// The shapes of `robot`'s links (whose frames are `frames`, one per link by name), and a
/// warning for each element that cannot be drawn as given (a non-positive or non-finite size:
/// left out).
pub(crate) fn link_geometry(
    robot: &urdf_rs::Robot,
    frames: &[Frame],
    at: &dyn Fn(&str) -> String,
) -> (Vec<Geometry>, Vec<String>) {
    let (mut out, mut warnings) = (Vec::new(), Vec::new());
    for link in &robot.links {
        let Some(frame) = frames.iter().find(|f| f.name == link.name) else {
            continue;
        };
        let visual: Vec<_> = link
            .visual
            .iter()
            .map(|v| (&v.origin, &v.geometry, "visual"))
            .collect();
        let collision: Vec<_> = link
            .collision
            .iter()
            .map(|c| (&c.origin, &c.geometry, "collision"))
            .collect();
        let drawable = |v: &[(&urdf_rs::Pose, &urdf_rs::Geometry, &str)]| {
            v.iter()
                .any(|(_, g, _)| !matches!(g, urdf_rs::Geometry::Mesh { .. }))
        };
        // A link drawn by its visual primitives needs nothing else; a link with visual meshes
        // also keeps its collision shapes, to draw where the mesh files are missing.
        let elements: Vec<_> = if drawable(&visual) {
            visual
        } else {
            visual.into_iter().chain(collision).collect()
        };
        let colors: Vec<Option<[f64; 4]>> = link
            .visual
            .iter()
            .map(|v| material_color(robot, v.material.as_ref()))
            .collect();
        for (k, (origin, g, tag)) in elements.into_iter().enumerate() {
            let (source, color) = if tag == "visual" {
                (Source::Visual, colors[k])
            } else {
                (Source::Collision, None)
            };
            let shape = match shape(g) {
                Ok(s) => s,
                Err(e) => {
                    warnings.push(format!("{}: {tag} {e}: not drawn", at(&link.name)));
                    continue;
                }
            };
            let xyz_rpy: Vec<f64> = origin.xyz.0.iter().chain(&origin.rpy.0).copied().collect();
            if let Some(v) = xyz_rpy.iter().find(|x| !x.is_finite()) {
                warnings.push(format!(
                    "{}: {tag} origin has the non-finite value {v}: not drawn",
                    at(&link.name)
                ));
                continue;
            }
            out.push(Geometry {
                link: link.name.clone(),
                body: frame.body,
                placement: frame
                    .placement
                    .compose(&Pose::from_xyz_rpy(origin.xyz.0, origin.rpy.0)),
                shape,
                source,
                color,
            });
        }
    }
    (out, warnings)
}

/// A visual's material colour: its own `<color>`, else the robot-level material of its name;
/// a component outside [0, 1] or not finite gives none.
fn material_color(robot: &urdf_rs::Robot, m: Option<&urdf_rs::Material>) -> Option<[f64; 4]> {
    let m = m?;
    let color = m.color.as_ref().or_else(|| {
        robot
            .materials
            .iter()
            .find(|r| r.name == m.name)
            .and_then(|r| r.color.as_ref())
    })?;
    let c = color.rgba.0;
    c.iter()
        .all(|x| x.is_finite() && (0.0..=1.0).contains(x))
        .then_some(c)
}

/// A URDF geometry as a [`Shape`], its sizes checked (positive and finite).
fn shape(g: &urdf_rs::Geometry) -> Result<Shape, String> {
    let positive = |field: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(format!("{field} = {v} must be a positive number"))
        }
    };
    Ok(match g {
        urdf_rs::Geometry::Box { size } => Shape::Box {
            size: [
                positive("box size x", size.0[0])?,
                positive("box size y", size.0[1])?,
                positive("box size z", size.0[2])?,
            ],
        },
        urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
            radius: positive("cylinder radius", *radius)?,
            length: positive("cylinder length", *length)?,
        },
        urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
            radius: positive("capsule radius", *radius)?,
            length: positive("capsule length", *length)?,
        },
        urdf_rs::Geometry::Sphere { radius } => Shape::Sphere {
            radius: positive("sphere radius", *radius)?,
        },
        urdf_rs::Geometry::Mesh { filename, scale } => Shape::Mesh {
            filename: filename.clone(),
            scale: scale.map_or([1.0; 3], |s| s.0),
        },
    })
}
