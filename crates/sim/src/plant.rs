//! The plant: the arm's true model and its imperfections (docs/design.md §5). The controller sees the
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
    /// Seeded, documented imperfections of a real arm ([`PlantParams::hardware`]).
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

/// Every imperfection of the plant, each a parameter that can be switched off alone (zero;
/// `stiction_ratio` 1, `joint_stiffness` empty).
///
/// [`PlantParams::hardware`] sizes each imperfection from the arm's own model (its effort
/// limits and mass matrix), so that any arm gets imperfections of its own size; applications
/// with measured values for their arm set them directly.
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
    /// Relative standard deviation of each link's rotational inertia about its centre of mass,
    /// beyond the mass's own scaling (`mass_rel_std` scales a link as if uniformly denser; this
    /// changes its shape): I_c ← max(1 + σ ξ, 0.1) I_c, drawn from the robot seed's own stream.
    #[serde(default)]
    pub inertia_rel_std: f64,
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
    /// Torque ripple per joint [N·m]: a Gaussian sample held over each control period
    /// ([`crate::Simulator::advance`]), so that it does not change with the integration step.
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
    /// Stiffness of the robot's own joint impedance controller under the torque command, per
    /// joint [N·m/rad] (empty: none, a pure torque overlay). A KUKA LBR takes a torque
    /// command only on top of its joint impedance control mode, whose spring pulls toward the
    /// joint position the client sends with each command ([`crate::ClientConfig::position_filter`]):
    /// τ = K (q_set − q_enc) + D (q̇_set − q̇), q_enc what the encoder reads.
    #[serde(default)]
    pub setpoint_stiffness: Vec<f64>,
    /// Damping ratio ζ of that controller (KUKA's 0.1–1; ours: D = 2 ζ √(K M_jj), M_jj the
    /// true arm's at its home, as for the joint stops).
    #[serde(default)]
    pub setpoint_damping_ratio: f64,
}

impl PlantParams {
    /// The ideal plant for `model`: the controller's model is the plant's (no armature, no
    /// friction, no noise, rigid joints).
    pub fn ideal(model: &Model) -> Self {
        Self::perfect(model.nv())
    }

    /// A plant of `n` joints without any imperfection: no armature, friction, noise, delay or
    /// elasticity (the base that [`Self::ideal`] and an application's own plants start from).
    pub fn perfect(n: usize) -> Self {
        Self {
            kind: PlantKind::Ideal,
            rotor_inertia: vec![0.0; n],
            rotor_fraction: 0.0,
            controller_knows_rotor: true,
            joint_offset_std: 0.0,
            link_length_std: 0.0,
            mass_rel_std: 0.0,
            com_std: 0.0,
            inertia_rel_std: 0.0,
            coulomb: vec![0.0; n],
            viscous: vec![0.0; n],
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
            setpoint_stiffness: Vec::new(),
            setpoint_damping_ratio: 0.0,
        }
    }

    /// A hardware-like plant for `model`, every imperfection sized from the model (ours, none
    /// measured on a particular arm; see [`Self::per_effort`] for the rounding), τ̄_j the
    /// joint's effort limit and τ̄_min the weakest joint's:
    /// - reflected rotor inertia 0.01 s² τ̄_j (the iiwa7's is 0.01–0.035 s² τ̄_j), 3 % of it left
    ///   as armature the controller does not know (`rotor_fraction`: a torque loop hides most);
    /// - friction: Coulomb 0.5 % τ̄_j, viscous 0.2 % τ̄_j per rad/s, 60 % compensated, stiction
    ///   1.3× the Coulomb level, 10 % trial to trial;
    /// - joint stiffness 60 τ̄_j per rad (τ̄_j deflects a joint by about 1°);
    /// - torque ripple 0.045 % τ̄_min per 5 ms sample (the power of 0.1 % white at 1 kHz), slow
    ///   disturbance 0.1 % τ̄_min, torque-sensor offsets 0.06 % τ̄_min
    ///   (one level for all joints, from the weakest, so that no wrist is swamped);
    /// - kinematics and inertia: 0.1° zero offsets, 0.5 mm link lengths, 5 % masses, 5 mm CoM;
    /// - one control period of command delay, a 2 ms torque loop, 2e-5 rad encoders and
    ///   4e-3 rad/s velocity noise.
    ///
    /// Joints without an effort limit get the arm's largest; an arm without any, twice its
    /// largest gravity torque at home (at least 10 N·m).
    pub fn hardware(model: &Model) -> Self {
        let n = model.nv();
        let effort = model.effort_limits();
        let mut data = rbd::Data::new(model);
        let home = control::default_rest(model);
        let gravity = rbd::gravity(model, &mut data, &home).amax();
        let max = effort
            .iter()
            .copied()
            .filter(|e| e.is_finite())
            .fold(0.0, f64::max);
        let max = if max > 0.0 {
            max
        } else {
            (2.0 * gravity).max(10.0)
        };
        let tau = |j: usize| {
            let e = effort[j];
            if e.is_finite() && e > 0.0 {
                e
            } else {
                max
            }
        };
        let min = (0..n).map(tau).fold(f64::INFINITY, f64::min);
        Self {
            kind: PlantKind::Hardware,
            rotor_inertia: (0..n).map(|j| Self::per_effort(0.01, tau(j))).collect(),
            rotor_fraction: 0.03,
            controller_knows_rotor: false,
            joint_offset_std: 0.1_f64.to_radians(),
            link_length_std: 0.0005,
            mass_rel_std: 0.05,
            com_std: 0.005,
            coulomb: (0..n).map(|j| Self::per_effort(0.005, tau(j))).collect(),
            viscous: (0..n).map(|j| Self::per_effort(0.002, tau(j))).collect(),
            friction_compensated: 0.6,
            stiction_ratio: 1.3,
            friction_trial_rel_std: 0.1,
            torque_noise_std: Self::per_effort(0.00045, min),
            disturbance_std: Self::per_effort(0.001, min),
            torque_sensor_offset_std: Self::per_effort(0.0006, min),
            command_delay: 1,
            torque_loop_time_constant: 0.002,
            joint_stiffness: (0..n).map(|j| Self::per_effort(60.0, tau(j))).collect(),
            position_noise_std: 2e-5,
            velocity_noise_std: 4e-3,
            ..Self::ideal(model)
        }
    }

    /// `ratio` × τ̄, the rule that sizes an imperfection from a joint's effort limit τ̄
    /// (rounded to three significant digits so that printed configs stay readable).
    pub fn per_effort(ratio: f64, effort: f64) -> f64 {
        let x = ratio * effort;
        if x == 0.0 {
            return 0.0;
        }
        let scale = 10f64.powi(2 - x.abs().log10().floor() as i32);
        (x * scale).round() / scale
    }

    /// Whether two trials of this plant can differ (anything drawn per trial or per step is
    /// not zero); false for a deterministic plant, whose repetitions would be identical.
    pub fn varies_between_trials(&self) -> bool {
        [
            self.torque_noise_std,
            self.disturbance_std,
            self.friction_trial_rel_std,
            self.torque_sensor_offset_std,
            self.position_noise_std,
            self.velocity_noise_std,
        ]
        .iter()
        .any(|x| *x > 0.0)
    }

    /// Defaults of a kind for `model`.
    pub fn for_kind(kind: PlantKind, model: &Model) -> Self {
        match kind {
            PlantKind::Ideal => Self::ideal(model),
            PlantKind::Hardware => Self::hardware(model),
        }
    }

    /// Checks every field for an arm of `n` joints; the message names the field, the value and
    /// the allowed range.
    pub fn validate(&self, n: usize) -> Result<(), String> {
        let f = |name: &str, v: f64, lo: f64, hi: f64| in_range(name, v, lo, hi);
        f("plant.rotor_fraction", self.rotor_fraction, 0.0, 1.0)?;
        f("plant.joint_offset_std", self.joint_offset_std, 0.0, 0.2)?;
        f("plant.link_length_std", self.link_length_std, 0.0, 0.05)?;
        f("plant.mass_rel_std", self.mass_rel_std, 0.0, 0.5)?;
        f("plant.com_std", self.com_std, 0.0, 0.05)?;
        f("plant.inertia_rel_std", self.inertia_rel_std, 0.0, 0.5)?;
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
        list("joint_stiffness", &self.joint_stiffness, 1e-3, 1e9, true)?;
        list(
            "setpoint_stiffness",
            &self.setpoint_stiffness,
            0.0,
            1e5,
            true,
        )?;
        f(
            "plant.setpoint_damping_ratio",
            self.setpoint_damping_ratio,
            0.0,
            2.0,
        )?;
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
    /// The robot's joint impedance about the client's set point: K per joint [N·m/rad].
    pub setpoint_stiffness: DVector<f64>,
    /// Its damping D = 2 ζ √(K M_jj) per joint [N·m·s/rad].
    pub setpoint_damping: DVector<f64>,
    /// The true arm's joint stops.
    pub stops: crate::JointStops,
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
        // A stream of its own: the robot's other errors are the same with and without it.
        let mut shape_rng = ChaCha8Rng::seed_from_u64(seed);
        shape_rng.set_stream(1);
        for inertia in model.inertias.iter_mut() {
            inertia.inertia_com *= (1.0 + normal(&mut shape_rng, params.inertia_rel_std)).max(0.1);
        }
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
        let setpoint_stiffness = pad(&params.setpoint_stiffness);
        let setpoint_damping = if setpoint_stiffness.iter().any(|k| *k > 0.0) {
            let inertia = crate::stops::home_inertia(&model);
            DVector::from_fn(n, |j, _| {
                2.0 * params.setpoint_damping_ratio * (setpoint_stiffness[j] * inertia[j]).sqrt()
            })
        } else {
            DVector::zeros(n)
        };
        Self {
            stops: crate::JointStops::new(&model),
            model,
            nominal: controller_model,
            joint_offset,
            coulomb: nominal_coulomb.component_mul(&level),
            viscous: nominal_viscous.component_mul(&level),
            nominal_coulomb,
            nominal_viscous,
            torque_sensor_offset,
            joint_compliance,
            setpoint_stiffness,
            setpoint_damping,
            params: params.clone(),
        }
    }

    /// Joint friction torque opposing motion, into `out`:
    /// −[(f_c + (f_s − f_c) e^{−(q̇/v_st)²}) tanh(q̇/v_s) + f_v q̇], f_s = `stiction_ratio` f_c.
    pub fn friction(&self, qd: &DVector<f64>, out: &mut DVector<f64>) {
        let vs = self.params.friction_velocity_scale;
        for j in 0..qd.len() {
            let v = qd[j];
            out[j] = if self.coulomb[j] == 0.0 {
                -(self.viscous[j] * v)
            } else {
                -(self.coulomb[j] * self.stribeck(v) * tanh(v / vs) + self.viscous[j] * v)
            };
        }
    }

    /// The Stribeck factor 1 + (f_s/f_c − 1) e^{−(q̇/v_st)²} (1 without stiction); the
    /// exponential is 0 in f64 beyond (q̇/v_st)² > 746, so it is not called there.
    fn stribeck(&self, v: f64) -> f64 {
        let p = &self.params;
        let extra = p.stiction_ratio - 1.0;
        if extra > 0.0 {
            let x = v / p.stribeck_velocity;
            let x2 = x * x;
            if x2 > 746.0 {
                1.0
            } else {
                1.0 + extra * (-x2).exp()
            }
        } else {
            1.0
        }
    }

    /// The friction's dissipative slope −∂τ_f/∂q̇ ≥ 0, into `out`: f_c s(q̇) sech²(q̇/v_s)/v_s + f_v,
    /// s the Stribeck factor of [`friction`](Self::friction) (its own slope, which can be
    /// negative, left out): what the linearly implicit integrator treats implicitly.
    pub fn friction_slope(&self, qd: &DVector<f64>, out: &mut DVector<f64>) {
        let vs = self.params.friction_velocity_scale;
        for j in 0..qd.len() {
            let v = qd[j];
            out[j] = if self.coulomb[j] == 0.0 {
                self.viscous[j]
            } else {
                let sech = 1.0 / (v / vs).cosh();
                self.coulomb[j] * self.stribeck(v) * sech * sech / vs + self.viscous[j]
            };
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

/// `Ok` if `v` is finite and in [lo, hi]; else a message naming the field, value and range.
pub fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), String> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(format!(
            "{field} = {v}: must be a finite number in [{lo}, {hi}]"
        ))
    }
}

/// tanh x, with the libm call only where it is not ±1: for |x| ≥ 19.5, 1 − tanh |x| < 2⁻⁵⁵,
/// so tanh rounds to ±1 (the standard library returns exactly that there; the test checks).
/// Most of a moving joint's friction evaluations are there (|q̇| ≥ 19.5 v_s).
#[inline]
fn tanh(x: f64) -> f64 {
    if x.abs() >= 19.5 {
        1f64.copysign(x)
    } else {
        x.tanh()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn tanh_is_the_standard_librarys_bit_for_bit() {
        for i in 0..=200_000 {
            let x = -40.0 + f64::from(i) * 4e-4;
            assert_eq!(super::tanh(x).to_bits(), x.tanh().to_bits(), "x = {x}");
        }
        for x in [19.5, -19.5, 1e300, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(super::tanh(x), x.tanh(), "x = {x}");
        }
        assert!(super::tanh(f64::NAN).is_nan());
    }
}
