//! The plant: the arm's true model and its imperfections (SPEC §5). The controller sees the
//! nominal model; the plant may differ from it in every way listed here, each switchable alone.

use nalgebra::{DVector, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use rbd::Model;
use serde::{Deserialize, Serialize};

/// Which plant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PlantKind {
    /// The controller's model is the plant's: no friction, no noise, no free play.
    Ideal,
    /// Seeded, documented imperfections of a real iiwa (the defaults below).
    Hardware,
}

impl PlantKind {
    /// The plant's name: ideal or hardware.
    pub fn name(&self) -> &'static str {
        match self {
            PlantKind::Ideal => "ideal",
            PlantKind::Hardware => "hardware",
        }
    }
}

/// Reflected rotor inertia of the iiwa7's motors, rotor × 160² [kg·m²]
/// (`shared/data/iiwa7-r800.md`).
pub const IIWA7_REFLECTED_ROTOR_INERTIA: [f64; 7] = [
    7.171875e-5 * 25600.0,
    1.737109e-4 * 25600.0,
    1.266406e-4 * 25600.0,
    7.09765e-5 * 25600.0,
    5.4375e-5 * 25600.0,
    5.4765e-5 * 25600.0,
    5.4375e-5 * 25600.0,
];

/// Every imperfection of the plant, each a parameter that can be switched off alone (zero).
///
/// Hardware defaults and their reasons:
/// - `rotor_fraction` 0.03: a torque-controlled iiwa hides most of its motor inertia behind the
///   joint-torque loop, not all; below 0.01 the 200 Hz rotational damping of joint 7 is near its
///   stability limit (SPEC §5). Both plants carry it; only the ideal controller knows it.
/// - `joint_offset_std` 0.1°: residual zero-offset (mastering) error of a calibrated iiwa.
/// - `link_length_std` 0.5 mm: machining and assembly tolerance along each joint origin.
/// - `mass_rel_std` 5 %, `com_std` 5 mm: CAD-derived inertias scaled to the datasheet mass.
/// - `coulomb` ≈ 0.2–1 N·m, `viscous` ≈ 0.05–0.4 N·m·s/rad: friction of harmonic drives after the
///   torque loop, larger on the big proximal joints; `friction_compensated` 0.6: the robot's
///   friction compensation removes most but not all of it.
/// - `torque_noise_std` 0.1 N·m: ripple of the joint-torque control.
/// - `position_noise_std` 2e-5 rad (encoder), `velocity_noise_std` 4e-3 rad/s (differentiated at
///   200 Hz).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantParams {
    /// Ideal or hardware.
    pub kind: PlantKind,
    /// Fraction of the reflected rotor inertia the plant keeps as joint armature.
    pub rotor_fraction: f64,
    /// Whether the controller's model includes that armature.
    pub controller_knows_rotor: bool,
    /// Standard deviation of the joint zero offsets [rad] (measured q = true q + offset).
    pub joint_offset_std: f64,
    /// Standard deviation of the link-length error along each joint origin [m].
    pub link_length_std: f64,
    /// Relative standard deviation of the link masses.
    pub mass_rel_std: f64,
    /// Standard deviation of the centre-of-mass error per axis [m].
    pub com_std: f64,
    /// Coulomb friction per joint [N·m].
    pub coulomb: Vec<f64>,
    /// Viscous friction per joint [N·m·s/rad].
    pub viscous: Vec<f64>,
    /// Smoothing velocity of the Coulomb term tanh(q̇/v_s) [rad/s].
    pub friction_velocity_scale: f64,
    /// Fraction of the nominal friction the controller compensates.
    pub friction_compensated: f64,
    /// Torque noise per joint, white at the physics step [N·m].
    pub torque_noise_std: f64,
    /// Joint position sensor noise [rad].
    pub position_noise_std: f64,
    /// Joint velocity sensor noise [rad/s].
    pub velocity_noise_std: f64,
}

impl PlantParams {
    /// The ideal plant.
    pub fn ideal() -> Self {
        Self {
            kind: PlantKind::Ideal,
            rotor_fraction: 0.03,
            controller_knows_rotor: true,
            joint_offset_std: 0.0,
            link_length_std: 0.0,
            mass_rel_std: 0.0,
            com_std: 0.0,
            coulomb: vec![0.0; 7],
            viscous: vec![0.0; 7],
            friction_velocity_scale: 0.01,
            friction_compensated: 0.0,
            torque_noise_std: 0.0,
            position_noise_std: 0.0,
            velocity_noise_std: 0.0,
        }
    }

    /// The hardware-like plant with the defaults documented on the type.
    pub fn hardware() -> Self {
        Self {
            kind: PlantKind::Hardware,
            controller_knows_rotor: false,
            joint_offset_std: 0.1_f64.to_radians(),
            link_length_std: 0.0005,
            mass_rel_std: 0.05,
            com_std: 0.005,
            coulomb: vec![1.0, 1.0, 0.7, 0.7, 0.4, 0.3, 0.2],
            viscous: vec![0.4, 0.4, 0.3, 0.3, 0.1, 0.1, 0.05],
            friction_compensated: 0.6,
            torque_noise_std: 0.1,
            position_noise_std: 2e-5,
            velocity_noise_std: 4e-3,
            ..Self::ideal()
        }
    }

    /// Defaults for a kind.
    pub fn for_kind(kind: PlantKind) -> Self {
        match kind {
            PlantKind::Ideal => Self::ideal(),
            PlantKind::Hardware => Self::hardware(),
        }
    }
}

/// The plant as built for one seed: the true model, the controller's model, the sensor
/// offsets and friction.
#[derive(Clone, Debug)]
pub struct Plant {
    /// The true arm.
    pub model: Model,
    /// The arm as the controller believes it is.
    pub nominal: Model,
    /// Joint zero offsets: measured q = true q + offset.
    pub joint_offset: DVector<f64>,
    /// True Coulomb friction [N·m].
    pub coulomb: DVector<f64>,
    /// True viscous friction [N·m·s/rad].
    pub viscous: DVector<f64>,
    /// The parameters it was built from.
    pub params: PlantParams,
}

impl Plant {
    /// Builds the plant for `nominal` (the controller's model without armature) and `seed`.
    /// The same seed gives the same robot.
    pub fn new(nominal: &Model, params: &PlantParams, seed: u64) -> Self {
        let n = nominal.nv();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut normal = |std: f64| {
            if std > 0.0 {
                Normal::new(0.0, std).expect("finite std").sample(&mut rng)
            } else {
                0.0
            }
        };
        let mut model = nominal.clone();
        let rotor: Vec<f64> = (0..n)
            .map(|j| {
                params.rotor_fraction * IIWA7_REFLECTED_ROTOR_INERTIA.get(j).copied().unwrap_or(0.0)
            })
            .collect();
        model.armature = rotor.clone();
        for joint in model.joints.iter_mut() {
            let p = joint.placement.translation;
            let len = p.norm();
            if len > 0.0 {
                joint.placement.translation = p * (1.0 + normal(params.link_length_std) / len);
            }
        }
        for inertia in model.inertias.iter_mut() {
            let scale = (1.0 + normal(params.mass_rel_std)).max(0.1);
            inertia.mass *= scale;
            inertia.inertia_com *= scale;
            inertia.com += Vector3::new(
                normal(params.com_std),
                normal(params.com_std),
                normal(params.com_std),
            );
        }
        let joint_offset = DVector::from_fn(n, |_, _| normal(params.joint_offset_std));
        let mut controller_model = nominal.clone();
        if params.controller_knows_rotor {
            controller_model.armature = rotor;
        }
        let pad = |v: &[f64]| DVector::from_fn(n, |j, _| v.get(j).copied().unwrap_or(0.0));
        Self {
            model,
            nominal: controller_model,
            joint_offset,
            coulomb: pad(&params.coulomb),
            viscous: pad(&params.viscous),
            params: params.clone(),
        }
    }

    /// Joint friction torque opposing motion: −(f_c tanh(q̇/v_s) + f_v q̇), into `out`.
    pub fn friction(&self, qd: &DVector<f64>, out: &mut DVector<f64>) {
        let vs = self.params.friction_velocity_scale;
        for j in 0..qd.len() {
            out[j] = -(self.coulomb[j] * (qd[j] / vs).tanh() + self.viscous[j] * qd[j]);
        }
    }

    /// The controller's friction compensation: the compensated fraction of the nominal friction.
    pub fn friction_compensation(&self) -> Option<control::FrictionCompensation> {
        let k = self.params.friction_compensated;
        (k > 0.0).then(|| control::FrictionCompensation {
            coulomb: &self.coulomb * k,
            viscous: &self.viscous * k,
            velocity_scale: self.params.friction_velocity_scale,
        })
    }
}
