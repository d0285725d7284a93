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
/// (`shared/data/iiwa7-r800.md`): the default of [`PlantParams::rotor_inertia`].
pub const IIWA7_REFLECTED_ROTOR_INERTIA: [f64; 7] = [
    7.171875e-5 * 25600.0,
    1.737109e-4 * 25600.0,
    1.266406e-4 * 25600.0,
    7.09765e-5 * 25600.0,
    5.4375e-5 * 25600.0,
    5.4765e-5 * 25600.0,
    5.4375e-5 * 25600.0,
];

/// Every imperfection of the plant, each a parameter that can be switched off alone (zero;
/// `stiction_ratio` 1, `joint_stiffness` empty).
///
/// Hardware defaults and their reasons (none of them is given by the paper; all are ours):
/// - `rotor_fraction` 0.03 of `rotor_inertia`: a torque-controlled iiwa hides most of its
///   motor inertia behind the joint-torque loop, not all; below 0.01 the 200 Hz rotational
///   damping of joint 7 is near its stability limit (SPEC §5). Only the ideal controller knows it.
/// - `joint_offset_std` 0.1°: residual zero-offset (mastering) error of a calibrated iiwa.
/// - `link_length_std` 0.5 mm: machining and assembly tolerance along each joint origin.
/// - `mass_rel_std` 5 %, `com_std` 5 mm: CAD-derived inertias scaled to the datasheet mass.
/// - `coulomb` ≈ 0.2–1 N·m, `viscous` ≈ 0.05–0.4 N·m·s/rad: friction of harmonic drives after
///   the torque loop, larger on the big proximal joints; `friction_compensated` 0.6: the
///   robot's friction compensation removes most but not all of it.
/// - `stiction_ratio` 1.3, `stribeck_velocity` 0.02 rad/s: break-away friction above the
///   Coulomb level at low speed (Stribeck), which the compensation does not model.
/// - `friction_trial_rel_std` 10 %: friction changes between trials with temperature and
///   lubrication; drawn once per trial, it makes trials differ from each other.
/// - `torque_noise_std` 0.1 N·m: ripple of the joint-torque control (white, per physics step).
/// - `disturbance_std` 0.15 N·m, `disturbance_time_constant` 2 s: a slowly varying joint
///   torque (cable forces, torque-sensor drift, unmodelled friction), an Ornstein–Uhlenbeck
///   process. It is what makes one revolution differ from the next; its size is chosen so that
///   the within-cell spread of RMSE 0 − I between revolutions is of the order the paper's own
///   F values imply with this simulation's effects (measured on seed 1: 0.10 mm and 0.19 N
///   against 0.12–0.16 mm and 0.10–0.14 N implied; the report's statistics section recomputes
///   both on every run). With 0.05 N·m the revolutions differ by a third of that.
/// - `torque_sensor_offset_std` 0.1 N·m: offset of the joint-torque sensors after zeroing,
///   drawn per trial; the inner loop regulates the sensed torque, so the joint gets the
///   command minus the offset.
/// - `command_delay` 1 control period: the external 200 Hz torque command reaches the joints
///   one FRI cycle after the state it was computed from.
/// - `torque_loop_time_constant` 2 ms: the inner joint-torque loop as a first-order lag
///   (≈ 80 Hz bandwidth).
/// - `joint_stiffness` 1e4 N·m/rad (joints 1–4), 5e3 (5–7): harmonic-drive elasticity of the
///   order the LWR literature reports (Albu-Schäffer et al., IJRR 2007); modelled
///   quasi-statically: the motor-side encoder reads the link angle plus τ_J / K_J.
/// - `position_noise_std` 2e-5 rad (encoder), `velocity_noise_std` 4e-3 rad/s (differentiated
///   at 200 Hz).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantParams {
    /// Ideal or hardware.
    pub kind: PlantKind,
    /// Reflected rotor inertia per joint [kg·m²] (missing joints: none).
    pub rotor_inertia: Vec<f64>,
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
    /// Static over Coulomb friction f_s / f_c (1: no Stribeck effect).
    pub stiction_ratio: f64,
    /// Stribeck velocity v_st of f_c + (f_s − f_c) exp(−(q̇/v_st)²) [rad/s].
    pub stribeck_velocity: f64,
    /// Relative standard deviation of the friction of a trial about its nominal value.
    pub friction_trial_rel_std: f64,
    /// Torque noise per joint, white at the physics step [N·m].
    pub torque_noise_std: f64,
    /// Stationary standard deviation of the slowly varying joint torque disturbance [N·m].
    pub disturbance_std: f64,
    /// Correlation time of that disturbance [s].
    pub disturbance_time_constant: f64,
    /// Standard deviation of the joint-torque sensor offsets, drawn per trial [N·m].
    pub torque_sensor_offset_std: f64,
    /// Delay of the torque command [control periods] (0 or 1).
    pub command_delay: usize,
    /// Time constant of the inner joint-torque loop [s] (0: ideal torque source).
    pub torque_loop_time_constant: f64,
    /// Joint stiffness per joint [N·m/rad] (empty: rigid joints).
    pub joint_stiffness: Vec<f64>,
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
            rotor_inertia: IIWA7_REFLECTED_ROTOR_INERTIA.to_vec(),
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
            stiction_ratio: 1.0,
            stribeck_velocity: 0.02,
            friction_trial_rel_std: 0.0,
            torque_noise_std: 0.0,
            disturbance_std: 0.0,
            disturbance_time_constant: 2.0,
            torque_sensor_offset_std: 0.0,
            command_delay: 0,
            torque_loop_time_constant: 0.0,
            joint_stiffness: Vec::new(),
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
            stiction_ratio: 1.3,
            friction_trial_rel_std: 0.1,
            torque_noise_std: 0.1,
            disturbance_std: 0.15,
            torque_sensor_offset_std: 0.1,
            command_delay: 1,
            torque_loop_time_constant: 0.002,
            joint_stiffness: vec![1e4, 1e4, 1e4, 1e4, 5e3, 5e3, 5e3],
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

    /// Checks every field for an arm of `n` joints; the message names the field, the value and
    /// the allowed range.
    pub fn validate(&self, n: usize) -> Result<(), String> {
        let f = |name: &str, v: f64, lo: f64, hi: f64| crate::config::in_range(name, v, lo, hi);
        f("plant.rotor_fraction", self.rotor_fraction, 0.0, 1.0)?;
        f("plant.joint_offset_std", self.joint_offset_std, 0.0, 0.2)?;
        f("plant.link_length_std", self.link_length_std, 0.0, 0.05)?;
        f("plant.mass_rel_std", self.mass_rel_std, 0.0, 0.5)?;
        f("plant.com_std", self.com_std, 0.0, 0.05)?;
        f(
            "plant.friction_velocity_scale",
            self.friction_velocity_scale,
            1e-6,
            10.0,
        )?;
        if self.friction_velocity_scale <= 0.0 {
            return Err("plant.friction_velocity_scale must be positive".into());
        }
        f(
            "plant.friction_compensated",
            self.friction_compensated,
            0.0,
            1.0,
        )?;
        f("plant.stiction_ratio", self.stiction_ratio, 1.0, 5.0)?;
        f(
            "plant.stribeck_velocity",
            self.stribeck_velocity,
            1e-6,
            10.0,
        )?;
        f(
            "plant.friction_trial_rel_std",
            self.friction_trial_rel_std,
            0.0,
            0.5,
        )?;
        f("plant.torque_noise_std", self.torque_noise_std, 0.0, 10.0)?;
        f("plant.disturbance_std", self.disturbance_std, 0.0, 10.0)?;
        f(
            "plant.disturbance_time_constant",
            self.disturbance_time_constant,
            1e-3,
            1e3,
        )?;
        f(
            "plant.torque_sensor_offset_std",
            self.torque_sensor_offset_std,
            0.0,
            10.0,
        )?;
        f(
            "plant.torque_loop_time_constant",
            self.torque_loop_time_constant,
            0.0,
            0.1,
        )?;
        f(
            "plant.position_noise_std",
            self.position_noise_std,
            0.0,
            0.01,
        )?;
        f(
            "plant.velocity_noise_std",
            self.velocity_noise_std,
            0.0,
            1.0,
        )?;
        if self.command_delay > 1 {
            return Err(format!(
                "plant.command_delay = {}: must be 0 or 1 control periods",
                self.command_delay
            ));
        }
        let list = |name: &str, v: &[f64], lo: f64, hi: f64, empty_ok: bool| {
            if !(v.len() == n || (empty_ok && v.is_empty())) {
                return Err(format!(
                    "plant.{name} has {} values: expected {n} (one per joint){}",
                    v.len(),
                    if empty_ok { " or none" } else { "" }
                ));
            }
            for (j, x) in v.iter().enumerate() {
                f(&format!("plant.{name}[{j}]"), *x, lo, hi)?;
            }
            Ok(())
        };
        list("rotor_inertia", &self.rotor_inertia, 0.0, 100.0, false)?;
        list("coulomb", &self.coulomb, 0.0, 100.0, false)?;
        list("viscous", &self.viscous, 0.0, 100.0, false)?;
        list("joint_stiffness", &self.joint_stiffness, 1.0, 1e9, true)?;
        Ok(())
    }
}

/// The plant as built for one robot seed and one trial: the true model, the controller's
/// model, the sensor offsets and the friction of that trial.
#[derive(Clone, Debug)]
pub struct Plant {
    /// The true arm.
    pub model: Model,
    /// The arm as the controller believes it is.
    pub nominal: Model,
    /// Joint zero offsets: measured q = true q + offset.
    pub joint_offset: DVector<f64>,
    /// True Coulomb friction of this trial [N·m].
    pub coulomb: DVector<f64>,
    /// True viscous friction of this trial [N·m·s/rad].
    pub viscous: DVector<f64>,
    /// Nominal Coulomb friction (what the compensation is based on) [N·m].
    pub nominal_coulomb: DVector<f64>,
    /// Nominal viscous friction [N·m·s/rad].
    pub nominal_viscous: DVector<f64>,
    /// Joint-torque sensor offsets of this trial [N·m].
    pub torque_sensor_offset: DVector<f64>,
    /// 1 / K_J per joint [rad/(N·m)] (zero: rigid).
    pub joint_compliance: DVector<f64>,
    /// The parameters it was built from.
    pub params: PlantParams,
}

impl Plant {
    /// Builds the plant for `nominal` (the controller's model without armature): `seed` draws
    /// the robot (its kinematic and inertial errors, the same for every trial of that robot),
    /// `trial_seed` what changes from trial to trial (friction level, torque-sensor offsets).
    pub fn new(nominal: &Model, params: &PlantParams, seed: u64, trial_seed: u64) -> Self {
        let n = nominal.nv();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut trial_rng = ChaCha8Rng::seed_from_u64(trial_seed);
        let mut model = nominal.clone();
        let rotor: Vec<f64> = (0..n)
            .map(|j| params.rotor_fraction * params.rotor_inertia.get(j).copied().unwrap_or(0.0))
            .collect();
        model.armature = rotor.clone();
        for joint in model.joints.iter_mut() {
            let p = joint.placement.translation;
            let len = p.norm();
            if len > 0.0 {
                joint.placement.translation =
                    p * (1.0 + normal(&mut rng, params.link_length_std) / len);
            }
        }
        for inertia in model.inertias.iter_mut() {
            let scale = (1.0 + normal(&mut rng, params.mass_rel_std)).max(0.1);
            inertia.mass *= scale;
            inertia.inertia_com *= scale;
            inertia.com += Vector3::new(
                normal(&mut rng, params.com_std),
                normal(&mut rng, params.com_std),
                normal(&mut rng, params.com_std),
            );
        }
        let joint_offset = DVector::from_fn(n, |_, _| normal(&mut rng, params.joint_offset_std));
        let mut controller_model = nominal.clone();
        if params.controller_knows_rotor {
            controller_model.armature = rotor;
        }
        let pad = |v: &[f64]| DVector::from_fn(n, |j, _| v.get(j).copied().unwrap_or(0.0));
        let (nominal_coulomb, nominal_viscous) = (pad(&params.coulomb), pad(&params.viscous));
        let level = DVector::from_fn(n, |_, _| {
            (1.0 + normal(&mut trial_rng, params.friction_trial_rel_std)).max(0.0)
        });
        let torque_sensor_offset = DVector::from_fn(n, |_, _| {
            normal(&mut trial_rng, params.torque_sensor_offset_std)
        });
        let joint_compliance = DVector::from_fn(n, |j, _| {
            params.joint_stiffness.get(j).map_or(0.0, |k| 1.0 / k)
        });
        Self {
            model,
            nominal: controller_model,
            joint_offset,
            coulomb: nominal_coulomb.component_mul(&level),
            viscous: nominal_viscous.component_mul(&level),
            nominal_coulomb,
            nominal_viscous,
            torque_sensor_offset,
            joint_compliance,
            params: params.clone(),
        }
    }

    /// Joint friction torque opposing motion, into `out`:
    /// −[(f_c + (f_s − f_c) e^{−(q̇/v_st)²}) tanh(q̇/v_s) + f_v q̇], f_s = `stiction_ratio` f_c.
    pub fn friction(&self, qd: &DVector<f64>, out: &mut DVector<f64>) {
        let p = &self.params;
        let (vs, vst, extra) = (
            p.friction_velocity_scale,
            p.stribeck_velocity,
            p.stiction_ratio - 1.0,
        );
        for j in 0..qd.len() {
            let v = qd[j];
            let stribeck = if extra > 0.0 {
                1.0 + extra * (-(v / vst) * (v / vst)).exp()
            } else {
                1.0
            };
            out[j] = -(self.coulomb[j] * stribeck * (v / vs).tanh() + self.viscous[j] * v);
        }
    }

    /// The controller's friction compensation: the compensated fraction of the nominal
    /// Coulomb + viscous friction (it knows neither the Stribeck term nor this trial's level).
    pub fn friction_compensation(&self) -> Option<control::FrictionCompensation> {
        let k = self.params.friction_compensated;
        (k > 0.0).then(|| control::FrictionCompensation {
            coulomb: &self.nominal_coulomb * k,
            viscous: &self.nominal_viscous * k,
            velocity_scale: self.params.friction_velocity_scale,
        })
    }
}

fn normal(rng: &mut ChaCha8Rng, std: f64) -> f64 {
    if std > 0.0 {
        Normal::new(0.0, std).expect("finite std").sample(rng)
    } else {
        0.0
    }
}
