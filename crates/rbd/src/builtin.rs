//! The built-in robots: the KUKA LBR iiwa 7 R800 and the planar 3R arm of Appendix B.

use crate::model::Model;
use crate::spatial::Pose;
use crate::urdf::load_urdf_str;
use nalgebra::Vector3;

/// The iiwa7 URDF shipped with the crate (tool frame 0.06 m beyond the flange).
pub const IIWA7_URDF: &str = include_str!("../models/iiwa7.urdf");
/// The planar 3R URDF shipped with the crate.
pub const PLANAR3R_URDF: &str = include_str!("../models/planar3r.urdf");
/// Default distance from the flange to the centre of the U-joint [m] (SPEC §1).
pub const DEFAULT_TOOL_LENGTH: f64 = 0.06;
/// The paper's nominal joint configuration q0 [deg].
pub const IIWA7_Q0_DEG: [f64; 7] = [-56.16, -47.4, 87.7, 83.2, -42.1, -71.9, 28.8];

/// The KUKA LBR iiwa 7 R800 with its `tool` frame `tool_length` metres beyond the flange along
/// the flange's z axis.
pub fn iiwa7(tool_length: f64) -> Model {
    let mut m =
        load_urdf_str(IIWA7_URDF, "<built-in iiwa7>").expect("built-in iiwa7 URDF is valid");
    let tool = Pose {
        rotation: nalgebra::Matrix3::identity(),
        translation: Vector3::new(0.0, 0.0, tool_length),
    };
    m.add_frame("tool", "flange", tool)
        .expect("the iiwa7 URDF has a flange frame");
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

/// The iiwa7's q0 in radians.
pub fn iiwa7_q0() -> nalgebra::DVector<f64> {
    nalgebra::DVector::from_iterator(7, IIWA7_Q0_DEG.iter().map(|d| d.to_radians()))
}
