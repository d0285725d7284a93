//! Building a [`Model`] from URDF text: the tree is checked, fixed links are merged into their
//! parent body, and every number is validated. Parsing is `urdf-rs`'s; the checks are ours.

use crate::error::{Location, ModelError};
use crate::model::{Frame, Joint, JointLimits, JointType, Model};
use crate::spatial::{Inertia, Pose};
use nalgebra::{Matrix3, Vector3};
use std::collections::HashMap;
use std::path::Path;

/// Loads a URDF file (at most [`MAX_URDF_BYTES`](crate::urdf_text::MAX_URDF_BYTES)).
pub fn load_urdf_file(path: impl AsRef<Path>) -> Result<Model, ModelError> {
    let path = path.as_ref();
    let text = crate::urdf_text::read_bounded(path)?;
    load_urdf_str(&text, &path.display().to_string())
}

/// Builds a model from URDF text; `source` names it in error messages. Material, gazebo and
/// transmission elements are ignored (they change neither kinematics nor dynamics); the
/// primitive shapes of the visual and collision elements are kept for drawing
/// ([`Model::geometry`]): where they cannot be read the model still loads, with a warning; the
/// nesting is bounded.
pub fn load_urdf_str(text: &str, source: &str) -> Result<Model, ModelError> {
    if text.trim().is_empty() {
        return Err(ModelError::Malformed {
            file: source.to_string(),
            message: "the file is empty".into(),
        });
    }
    let stripped = crate::urdf_text::strip(text, source)?;
    let robot = urdf_rs::read_from_string(&stripped).map_err(|e| ModelError::Malformed {
        file: source.to_string(),
        message: e.to_string(),
    })?;
    let builder = Builder {
        text,
        source,
        warnings: Default::default(),
    };
    let mut model = builder.build(&robot)?;
    // The shapes are read apart: a rendering extension our parser does not know costs the
    // drawing, never the model.
    let read = |ignored: &[&str]| {
        crate::urdf_text::strip_elements(text, source, ignored).and_then(|t| {
            urdf_rs::read_from_string(&t).map_err(|e| ModelError::Malformed {
                file: source.to_string(),
                message: e.to_string(),
            })
        })
    };
    // With the materials' colours if our parser reads them, else without.
    let shapes = read(&["gazebo", "transmission"])
        .or_else(|_| read(&["material", "gazebo", "transmission"]));
    match shapes {
        Ok(robot) => {
            let at = |link: &str| builder.at("link", link).to_string();
            let (geometry, warnings) = crate::geometry::link_geometry(&robot, &model.frames, &at);
            model.geometry = geometry;
            model.warnings.extend(warnings);
        }
        Err(e) => model.warnings.push(format!(
            "visual and collision geometry not read ({e}): drawn with capsules"
        )),
    }
    Ok(model)
}

/// A link to visit: (link, joint it hangs from, parent body, placement in the parent body,
/// parent link's frame).
type Visit = (usize, Option<usize>, Option<usize>, Pose, Option<usize>);

struct Builder<'a> {
    text: &'a str,
    source: &'a str,
    warnings: std::cell::RefCell<Vec<String>>,
}

/// A negative inertia eigenvalue is refused only beyond this share of the tensor's largest
/// entry and beyond [`INERTIA_ABS_TOL`]; smaller ones (rounding in exported CAD values) load
/// with a warning, as Pinocchio loads them.
pub const INERTIA_REL_TOL: f64 = 0.1;
/// [kg·m²].
pub const INERTIA_ABS_TOL: f64 = 1e-6;

impl Builder<'_> {
    fn at(&self, tag: &str, name: &str) -> Box<Location> {
        Box::new(Location {
            file: self.source.to_string(),
            element: format!("{tag} \"{name}\""),
            line: line_of(self.text, tag, name),
        })
    }

    fn finite(&self, tag: &str, name: &str, field: &str, v: &[f64]) -> Result<(), ModelError> {
        match v.iter().find(|x| !x.is_finite()) {
            Some(&value) => Err(ModelError::NonFinite {
                at: self.at(tag, name),
                field: field.to_string(),
                value,
            }),
            None => Ok(()),
        }
    }

    fn pose(
        &self,
        tag: &str,
        name: &str,
        field: &str,
        p: &urdf_rs::Pose,
    ) -> Result<Pose, ModelError> {
        self.finite(tag, name, &format!("{field} xyz"), &p.xyz.0)?;
        self.finite(tag, name, &format!("{field} rpy"), &p.rpy.0)?;
        Ok(Pose::from_xyz_rpy(p.xyz.0, p.rpy.0))
    }

    fn inertia(&self, link: &urdf_rs::Link) -> Result<Inertia, ModelError> {
        let i = &link.inertial;
        let name = &link.name;
        self.finite("link", name, "mass", &[i.mass.value])?;
        if i.mass.value < 0.0 {
            return Err(ModelError::NegativeMass {
                at: self.at("link", name),
                value: i.mass.value,
            });
        }
        let t = &i.inertia;
        self.finite(
            "link",
            name,
            "inertia",
            &[t.ixx, t.ixy, t.ixz, t.iyy, t.iyz, t.izz],
        )?;
        let tensor = Matrix3::new(
            t.ixx, t.ixy, t.ixz, t.ixy, t.iyy, t.iyz, t.ixz, t.iyz, t.izz,
        );
        let eig = tensor.symmetric_eigenvalues();
        let scale = tensor.abs().max().max(1e-12);
        let lowest = eig.min();
        if lowest < -(INERTIA_REL_TOL * scale).max(INERTIA_ABS_TOL) {
            return Err(ModelError::InertiaNotPsd {
                at: self.at("link", name),
                eigenvalues: [eig[0], eig[1], eig[2]],
            });
        }
        if lowest < -1e-9 * scale {
            self.warnings.borrow_mut().push(format!(
                "{}: inertia eigenvalue {lowest:.3e} kg·m² is negative ({:.1e} of the tensor's scale): loaded as given",
                self.at("link", name),
                -lowest / scale
            ));
        }
        let origin = self.pose("link", name, "inertial origin", &i.origin)?;
        Ok(Inertia {
            mass: i.mass.value,
            com: Vector3::zeros(),
            inertia_com: tensor,
        }
        .transformed(&origin))
    }

    fn limits(
        &self,
        j: &urdf_rs::Joint,
        ty: &urdf_rs::JointType,
    ) -> Result<JointLimits, ModelError> {
        let l = &j.limit;
        let at = || self.at("joint", &j.name);
        for (field, v) in [("limit lower", l.lower), ("limit upper", l.upper)] {
            if v.is_nan() {
                return Err(ModelError::NonFinite {
                    at: at(),
                    field: field.into(),
                    value: v,
                });
            }
        }
        let mut out = JointLimits::unlimited();
        if !matches!(ty, urdf_rs::JointType::Continuous) && (l.lower != 0.0 || l.upper != 0.0) {
            if l.lower > l.upper {
                return Err(ModelError::BadLimit {
                    at: at(),
                    message: format!("lower = {} is above upper = {}", l.lower, l.upper),
                });
            }
            out.lower = l.lower;
            out.upper = l.upper;
        }
        // URDF makes effort and velocity mandatory but urdf-rs reads a missing one as 0: treat 0 as "none".
        for (field, v, slot) in [
            ("limit effort", l.effort, &mut out.effort),
            ("limit velocity", l.velocity, &mut out.velocity),
        ] {
            if v.is_nan() || v < 0.0 {
                return Err(ModelError::BadLimit {
                    at: at(),
                    message: format!("{field} = {v} must be a non-negative number"),
                });
            }
            if v > 0.0 {
                *slot = v;
            }
        }
        Ok(out)
    }

    fn build(&self, robot: &urdf_rs::Robot) -> Result<Model, ModelError> {
        let file = self.source.to_string();
        let mut links: HashMap<&str, usize> = HashMap::new();
        for (i, l) in robot.links.iter().enumerate() {
            if links.insert(l.name.as_str(), i).is_some() {
                return Err(ModelError::DuplicateName {
                    at: self.at("link", &l.name),
                    name: l.name.clone(),
                });
            }
        }
        let mut joint_names: HashMap<&str, ()> = HashMap::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
        for (ji, j) in robot.joints.iter().enumerate() {
            if joint_names.insert(j.name.as_str(), ()).is_some() {
                return Err(ModelError::DuplicateName {
                    at: self.at("joint", &j.name),
                    name: j.name.clone(),
                });
            }
            let find = |field: &'static str, link: &str| {
                links
                    .get(link)
                    .copied()
                    .ok_or_else(|| ModelError::UnknownLink {
                        at: self.at("joint", &j.name),
                        field,
                        link: link.to_string(),
                    })
            };
            let p = find("parent", &j.parent.link)?;
            let c = find("child", &j.child.link)?;
            if let Some(prev) = parent_joint[c] {
                return Err(ModelError::MultipleParents {
                    at: self.at("joint", &j.name),
                    link: j.child.link.clone(),
                    first: robot.joints[prev].name.clone(),
                    second: j.name.clone(),
                });
            }
            parent_joint[c] = Some(ji);
            children[p].push(ji);
        }
        // Pinocchio's order: depth first, the children of a link by joint name (urdfdom keeps its
        // joints in a name-sorted map).
        for c in children.iter_mut() {
            c.sort_by(|a, b| robot.joints[*a].name.cmp(&robot.joints[*b].name));
        }
        let roots: Vec<usize> = (0..robot.links.len())
            .filter(|&i| parent_joint[i].is_none())
            .collect();
        let root = match roots.as_slice() {
            [] => return Err(ModelError::NoRoot { file }),
            [r] => *r,
            _ => {
                return Err(ModelError::MultipleRoots {
                    file,
                    roots: roots.iter().map(|&i| robot.links[i].name.clone()).collect(),
                })
            }
        };

        let mut model = Model {
            name: robot.name.clone(),
            source: file.clone(),
            joints: Vec::new(),
            inertias: Vec::new(),
            frames: Vec::new(),
            gravity: Vector3::new(0.0, 0.0, -9.81),
            armature: Vec::new(),
            warnings: Vec::new(),
            home: Vec::new(),
            geometry: Vec::new(),
            locked: Vec::new(),
        };
        let mut visited = vec![false; robot.links.len()];
        // Depth-first, children by joint name, bodies numbered when reached: parents first.
        let mut stack: Vec<Visit> = vec![(root, None, None, Pose::identity(), None)];
        while let Some((li, via, parent_body, to_link, parent_frame)) = stack.pop() {
            visited[li] = true;
            let link = &robot.links[li];
            let (body, placement) = match via {
                None => (parent_body, to_link),
                Some(ji) => {
                    let joint = self.joint(&robot.joints[ji], parent_body, to_link)?;
                    match joint {
                        None => (parent_body, to_link),
                        Some(j) => {
                            model.joints.push(j);
                            model.inertias.push(Inertia::zero());
                            (Some(model.joints.len() - 1), Pose::identity())
                        }
                    }
                }
            };
            let inertia = self.inertia(link)?;
            if let Some(b) = body {
                model.inertias[b] = model.inertias[b].merged(&inertia.transformed(&placement));
            }
            model.frames.push(Frame {
                name: link.name.clone(),
                body,
                placement,
                parent: parent_frame,
                mass: inertia.mass,
            });
            let this = Some(model.frames.len() - 1);
            for &ji in children[li].iter().rev() {
                let j = &robot.joints[ji];
                let origin = self.pose("joint", &j.name, "origin", &j.origin)?;
                let child = links[j.child.link.as_str()];
                stack.push((child, Some(ji), body, placement.compose(&origin), this));
            }
        }
        let unreached: Vec<String> = (0..robot.links.len())
            .filter(|&i| !visited[i])
            .map(|i| robot.links[i].name.clone())
            .collect();
        if !unreached.is_empty() {
            return Err(ModelError::Loop {
                file,
                root: robot.links[root].name.clone(),
                links: unreached,
            });
        }
        model.armature = vec![0.0; model.joints.len()];
        // The joints that others follow, a fixed joint's <mimic> included (TALOS's fingers),
        // with the links that hang from each follower.
        for j in &robot.joints {
            if let Some(m) = &j.mimic {
                if let Some(master) = model.joints.iter_mut().find(|k| k.name == m.joint) {
                    let mut below = vec![j.child.link.clone()];
                    let mut k = 0;
                    while k < below.len() && below.len() <= robot.links.len() {
                        let link = below[k].clone();
                        below.extend(
                            robot
                                .joints
                                .iter()
                                .filter(|c| c.parent.link == link)
                                .map(|c| c.child.link.clone()),
                        );
                        k += 1;
                    }
                    master.followers.extend(below);
                }
            }
        }
        // Zero where it is well inside the limits, else the middle of the range (the Panda's
        // elbow and wrist: −1.57, 1.87 rad).
        model.home = model
            .joints
            .iter()
            .map(|j| {
                let (lo, hi) = (j.limits.lower, j.limits.upper);
                let margin = 0.1 * (hi - lo);
                if !(lo.is_finite() && hi.is_finite()) || (lo + margin..=hi - margin).contains(&0.0)
                {
                    0.0
                } else {
                    0.5 * (lo + hi)
                }
            })
            .collect();
        if model.joints.is_empty() {
            return Err(ModelError::NoJoints { file });
        }
        model.warnings = self.warnings.take();
        Ok(model)
    }

    /// The moving joint for URDF joint `j`, or `None` for a fixed joint.
    fn joint(
        &self,
        j: &urdf_rs::Joint,
        parent: Option<usize>,
        placement: Pose,
    ) -> Result<Option<Joint>, ModelError> {
        let joint_type = match j.joint_type {
            urdf_rs::JointType::Fixed => return Ok(None),
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointType::Revolute,
            urdf_rs::JointType::Prismatic => JointType::Prismatic,
            ref other => {
                return Err(ModelError::UnsupportedJoint {
                    at: self.at("joint", &j.name),
                    joint_type: format!("{other:?}").to_lowercase(),
                })
            }
        };
        self.finite("joint", &j.name, "axis xyz", &j.axis.xyz.0)?;
        let axis = Vector3::from(j.axis.xyz.0);
        let norm = axis.norm();
        if norm < 1e-12 {
            return Err(ModelError::ZeroAxis {
                at: self.at("joint", &j.name),
                axis: j.axis.xyz.0,
            });
        }
        let axis = axis / norm;
        let dynamics = j.dynamics.as_ref();
        for (field, v) in [
            ("dynamics damping", dynamics.map_or(0.0, |d| d.damping)),
            ("dynamics friction", dynamics.map_or(0.0, |d| d.friction)),
        ] {
            self.finite("joint", &j.name, field, &[v])?;
        }
        Ok(Some(Joint {
            name: j.name.clone(),
            joint_type,
            axis,
            aligned: (0..3).find(|&k| axis[k] == 1.0),
            parent,
            placement,
            placement_is_translation: placement.rotation == nalgebra::Matrix3::identity(),
            limits: self.limits(j, &j.joint_type)?,
            damping: dynamics.map_or(0.0, |d| d.damping),
            friction: dynamics.map_or(0.0, |d| d.friction),
            followers: Vec::new(),
            mimic: match &j.mimic {
                Some(m) => {
                    let (multiplier, offset) =
                        (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
                    self.finite("joint", &j.name, "mimic multiplier", &[multiplier])?;
                    self.finite("joint", &j.name, "mimic offset", &[offset])?;
                    Some(crate::model::Mimic {
                        joint: m.joint.clone(),
                        multiplier,
                        offset,
                    })
                }
                None => None,
            },
        }))
    }
}

/// The 1-based line of `<tag ... name="name"`, if the text has it on one line.
fn line_of(text: &str, tag: &str, name: &str) -> Option<usize> {
    let open = format!("<{tag}");
    let quoted = [format!("\"{name}\""), format!("'{name}'")];
    text.lines()
        .position(|line| {
            line.find(&open).is_some_and(|p| {
                let rest = &line[p..];
                let rest = &rest[..rest.find('>').unwrap_or(rest.len())];
                quoted.iter().any(|q| rest.contains(q.as_str()))
            })
        })
        .map(|n| n + 1)
}
