//! Errors of model loading and of model queries. Each names the file, the element and the value.

use thiserror::Error;

/// Where in a URDF file a problem is: the file, the element (e.g. `joint "A3"`) and its line.
#[derive(Clone, Debug, PartialEq)]
pub struct Location {
    /// The file path, or `<built-in NAME>` / `<string>`.
    pub file: String,
    /// The element, e.g. `joint "A3"` or `link "link_2"`.
    pub element: String,
    /// The 1-based line where the element starts, when it could be found.
    pub line: Option<usize>,
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{}: {}", self.file, l, self.element),
            None => write!(f, "{}: {}", self.file, self.element),
        }
    }
}

/// An error building or querying a [`Model`](crate::Model).
#[derive(Debug, Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("cannot read URDF file {path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The XML is malformed or does not have URDF's structure.
    #[error("{file}: malformed URDF: {message}")]
    Malformed {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// A joint names a link that does not exist.
    #[error("{at}: {field} link \"{link}\" does not exist")]
    UnknownLink {
        /// Where in the file.
        at: Box<Location>,
        /// The field or attribute.
        field: &'static str,
        /// The link named.
        link: String,
    },
    /// Two links or two joints share a name.
    #[error("{at}: the name \"{name}\" is used twice")]
    DuplicateName {
        /// Where in the file.
        at: Box<Location>,
        /// The name.
        name: String,
    },
    /// A link is the child of two joints: the joints close a loop.
    #[error("{at}: link \"{link}\" is the child of both joints \"{first}\" and \"{second}\": kinematic loops are not supported")]
    MultipleParents {
        /// Where in the file.
        at: Box<Location>,
        /// The link named.
        link: String,
        /// The first joint.
        first: String,
        /// The second joint.
        second: String,
    },
    /// More than one link has no parent joint.
    #[error("{file}: more than one root link: {roots:?} (a model must be one tree)")]
    MultipleRoots {
        /// The file.
        file: String,
        /// The links without a parent.
        roots: Vec<String>,
    },
    /// Every link has a parent: the joints form a loop.
    #[error("{file}: no root link: every link is a child, so the joints form a loop")]
    NoRoot {
        /// The file.
        file: String,
    },
    /// Links that the root cannot reach: they sit on a loop.
    #[error("{file}: links {links:?} are not reachable from the root \"{root}\": their joints form a loop")]
    Loop {
        /// The file.
        file: String,
        /// The root link.
        root: String,
        /// The links the root cannot reach.
        links: Vec<String>,
    },
    /// A joint type this crate does not model.
    #[error("{at}: joint type \"{joint_type}\" is not supported (supported: revolute, continuous, prismatic, fixed)")]
    UnsupportedJoint {
        /// Where in the file.
        at: Box<Location>,
        /// The type as written.
        joint_type: String,
    },
    /// A number is NaN or infinite.
    #[error("{at}: {field} = {value} is not a finite number")]
    NonFinite {
        /// Where in the file.
        at: Box<Location>,
        /// The field or attribute.
        field: String,
        /// The value.
        value: f64,
    },
    /// A link has a negative mass.
    #[error("{at}: mass = {value} is negative")]
    NegativeMass {
        /// Where in the file.
        at: Box<Location>,
        /// The value.
        value: f64,
    },
    /// An inertia tensor is not positive semi-definite.
    #[error("{at}: inertia tensor is not positive semi-definite (eigenvalues {eigenvalues:?})")]
    InertiaNotPsd {
        /// Where in the file.
        at: Box<Location>,
        /// The tensor's eigenvalues [kg·m²].
        eigenvalues: [f64; 3],
    },
    /// A joint axis of zero length.
    #[error("{at}: axis xyz = {axis:?} has zero length")]
    ZeroAxis {
        /// Where in the file.
        at: Box<Location>,
        /// The axis as written.
        axis: [f64; 3],
    },
    /// Joint limits that are inverted or negative.
    #[error("{at}: invalid limit: {message}")]
    BadLimit {
        /// Where in the file.
        at: Box<Location>,
        /// What is wrong.
        message: String,
    },
    /// A frame name the model does not have.
    #[error("unknown frame \"{name}\"; the model has: {available}")]
    UnknownFrame {
        /// The name.
        name: String,
        /// The frames the model has.
        available: String,
    },
    /// A joint that cannot be locked as asked ([`crate::lock_joints`]).
    #[error("cannot lock: {message}")]
    Reduce {
        /// What is wrong.
        message: String,
    },
    /// A model with no moving joint.
    #[error("{file}: the model has no revolute, continuous or prismatic joint")]
    NoJoints {
        /// The file.
        file: String,
    },
    /// A model name that is neither built in nor a file.
    #[error("\"{spec}\" is neither a built-in model ({names}) nor an existing URDF file")]
    UnknownModel {
        /// What was asked for.
        spec: String,
        /// The built-in names.
        names: String,
    },
    /// A tool length out of range, or given for a model from a file.
    #[error("tool length {value} m: {message}")]
    BadToolLength {
        /// The length asked for [m].
        value: f64,
        /// Why it cannot be.
        message: String,
    },
}
