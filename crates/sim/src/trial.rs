//! One trial of the crank experiment, exactly SPEC §6: static equilibrium with the target at
//! φ = 0, two motions of three revolutions, the first revolution of each discarded, and the
//! measures (17) and (18) per revolution.

use crate::environment::{EndEffector, Environment, HandleParams, InMotionHandle};
use crate::plant::{Plant, PlantKind, PlantParams};
use crate::simulator::{end_effector, Divergence, Simulator};
use control::{Controller, ControllerConfig, WeightingSpec};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Nullspace dimension of the iiwa7 task: 6D task (1D nullspace) or translation only (4D).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Nullspace {
    /// 6D task.
    #[serde(rename = "1d")]
    OneD,
    /// 3D task.
    #[serde(rename = "4d")]
    FourD,
}

impl ControllerKind {
    /// The condition's name: standard, fast or low.
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::Standard => "standard",
            ControllerKind::Fast => "fast",
            ControllerKind::Low => "low",
        }
    }
}

/// The controller condition of Table III.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// K_q, 13 s/rev.
    Standard,
    /// K_q, 4 s/rev.
    Fast,
    /// K_q,low, 13 s/rev.
    Low,
}

/// One cell of Table III (plus the plant and the seed).
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Condition {
    /// Weighting matrix: 0, I, M, B, K.
    pub weighting: String,
    /// Nullspace dimension.
    pub nullspace: Nullspace,
    /// Controller.
    pub controller: ControllerKind,
    /// Circular constraint on.
    pub constrained: bool,
    /// Plant.
    pub plant: PlantKind,
    /// Seed of the hardware errors and the noise.
    pub seed: u64,
}

impl Condition {
    /// The standard condition's name fields as text, e.g. `W=I 1d standard unconstrained ideal`.
    pub fn label(&self) -> String {
        format!(
            "W={} {} {} {} {}",
            self.weighting,
            match self.nullspace {
                Nullspace::OneD => "1d",
                Nullspace::FourD => "4d",
            },
            self.controller.name(),
            if self.constrained {
                "constrained"
            } else {
                "unconstrained"
            },
            self.plant.name()
        )
    }

    /// The controller of this condition: Table II's preset, the weighting, the period.
    pub fn controller_config(&self) -> ControllerConfig {
        let preset = match (self.nullspace, self.controller) {
            (Nullspace::OneD, ControllerKind::Low) => "paper-1d-low",
            (Nullspace::FourD, ControllerKind::Low) => "paper-4d-low",
            (Nullspace::OneD, _) => "paper-1d",
            (Nullspace::FourD, _) => "paper-4d",
        };
        let mut c = ControllerConfig::preset(preset).expect("built-in preset");
        c.projector.weighting = WeightingSpec::Name(self.weighting.clone());
        c.trajectory.period = if self.controller == ControllerKind::Fast {
            4.0
        } else {
            13.0
        };
        c
    }
}

/// Timing and protocol of a trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Protocol {
    /// Physics time step [s].
    pub physics_dt: f64,
    /// Controller sample time, zero-order hold [s] (a multiple of `physics_dt`).
    pub control_dt: f64,
    /// Motions per trial.
    pub motions: usize,
    /// Revolutions per motion.
    pub revolutions: usize,
    /// Revolutions discarded at the start of each motion.
    pub discard: usize,
    /// Distance from the flange to the end-effector point [m].
    pub tool_length: f64,
    /// Keep every k-th control sample in the time series (0: keep none).
    pub record_every: usize,
    /// Kinetic energy above which the run is declared diverged [J].
    pub max_kinetic_energy: f64,
}

impl Default for Protocol {
    fn default() -> Self {
        Self {
            physics_dt: 0.001,
            control_dt: 0.005,
            motions: 2,
            revolutions: 3,
            discard: 1,
            tool_length: rbd::builtin::DEFAULT_TOOL_LENGTH,
            record_every: 1,
            max_kinetic_energy: 1e3,
        }
    }
}

/// Measurement noise of the InMotion's sensors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorNoise {
    /// Handle position noise [m] (16-bit encoders: about 1e-5 m).
    pub position_std: f64,
    /// Force sensor noise [N].
    pub force_std: f64,
}

/// Everything one trial needs; the TOML config of `redundancy run`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialConfig {
    /// The condition.
    pub condition: Condition,
    /// The plant's imperfections.
    pub plant: PlantParams,
    /// The handle and its coupling (`constrained` follows the condition).
    pub handle: HandleParams,
    /// The InMotion's measurement noise.
    pub handle_noise: SensorNoise,
    /// Timing.
    pub protocol: Protocol,
    /// The controller; default: the condition's preset. Its `projector.weighting` and
    /// `trajectory.period` always follow the condition.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub controller: Option<ControllerConfig>,
}

impl TrialConfig {
    /// The defaults for a condition: its plant's parameters and coupling.
    pub fn new(condition: Condition) -> Self {
        let hardware = condition.plant == PlantKind::Hardware;
        let mut handle = if hardware {
            HandleParams::hardware()
        } else {
            HandleParams::ideal()
        };
        handle.constrained = condition.constrained;
        Self {
            plant: PlantParams::for_kind(condition.plant),
            handle,
            handle_noise: SensorNoise {
                position_std: if hardware { 1e-5 } else { 0.0 },
                force_std: if hardware { 0.1 } else { 0.0 },
            },
            protocol: Protocol::default(),
            controller: Some(condition.controller_config()),
            condition,
        }
    }

    /// The controller description in force: the given one (with the condition's weighting and
    /// period) or the condition's preset.
    pub fn controller_config(&self) -> ControllerConfig {
        match &self.controller {
            Some(c) => {
                let mut c = c.clone();
                let d = self.condition.controller_config();
                c.projector.weighting = d.projector.weighting;
                c.trajectory.period = d.trajectory.period;
                c
            }
            None => self.condition.controller_config(),
        }
    }

    /// f_expected = (r₀ − r_c) k_x k_c / (k_x + k_c): the static normal force of the task spring
    /// in series with the constraint, from the gains in force (SPEC §6).
    pub fn f_expected(&self) -> f64 {
        let c = self.controller_config();
        let kx = c.task.stiffness[0];
        let kc = self.handle.constraint_stiffness;
        (c.trajectory.radius - self.handle.constraint_radius) * kx * kc / (kx + kc)
    }
}

/// What is measured: position (17) unconstrained, force (18) constrained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// Δx = 0.1 − r_n [m].
    PositionM,
    /// Δf = f_expected − f_n [N].
    ForceN,
}

/// One recorded control sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Motion index.
    pub motion: usize,
    /// Time since the motion started [s].
    pub t: f64,
    /// Crank angle of the target [rad].
    pub phi: f64,
    /// True joint positions [rad].
    pub q: Vec<f64>,
    /// True joint velocities [rad/s].
    pub qd: Vec<f64>,
    /// Commanded torque [N·m].
    pub tau: Vec<f64>,
    /// End-effector position [m] (base frame).
    pub ee_position: [f64; 3],
    /// End-effector rotation vector [rad] (base frame).
    pub ee_rotation: [f64; 3],
    /// Measured handle position relative to the centre [m].
    pub handle: [f64; 2],
    /// Measured force on the handle [N].
    pub force: [f64; 2],
    /// Measured normal force f_n [N].
    pub normal_force: f64,
}

/// The outcome of a trial.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialSummary {
    /// The condition.
    pub condition: Condition,
    /// What was measured.
    pub measure: Measure,
    /// RMSE of each kept revolution, in motion order [m or N].
    pub rmse: Vec<f64>,
    /// Their mean.
    pub rmse_mean: f64,
    /// f_expected [N].
    pub f_expected_n: f64,
    /// Mean of f_n over the kept revolutions [N].
    pub mean_normal_force_n: f64,
    /// Minimum of f_n over the kept revolutions [N] (negative: pushing inward).
    pub min_normal_force_n: f64,
    /// Mean distance of the handle from the centre over the kept revolutions [m].
    pub mean_radius_m: f64,
    /// Time-averaged natural frequencies of M(q)⁻¹K_q of the controller's link model (no
    /// armature) along the kept revolutions [Hz], ascending (Appendix A).
    pub natural_frequencies_hz: Vec<f64>,
    /// Control steps where the projector used its damped fallback.
    pub damped_steps: usize,
    /// Control steps where a torque limit was hit.
    pub saturated_steps: usize,
    /// Simulated time [s].
    pub simulated_s: f64,
}

/// The result of a trial: summary and recorded samples.
#[derive(Clone, Debug, PartialEq)]
pub struct TrialResult {
    /// Summary.
    pub summary: TrialSummary,
    /// Recorded samples (every `record_every`-th control step).
    pub samples: Vec<Sample>,
}

/// A trial that could not finish: why, and what was recorded until then.
#[derive(Debug, thiserror::Error)]
pub enum TrialError {
    /// The configuration is invalid.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// No static equilibrium was found for the start.
    #[error("no static equilibrium found at the start: {0}")]
    Equilibrium(String),
    /// The simulation diverged.
    #[error("motion {motion}: {reason}")]
    Diverged {
        /// Which motion.
        motion: usize,
        /// Why, and when.
        reason: Divergence,
        /// What was recorded until then.
        partial: Box<TrialResult>,
    },
}

/// Runs one trial; `progress(fraction)` is called now and then.
pub fn run_trial(
    cfg: &TrialConfig,
    progress: &mut dyn FnMut(f64),
) -> Result<TrialResult, TrialError> {
    let p = &cfg.protocol;
    let ratio = p.control_dt / p.physics_dt;
    let substeps = ratio.round() as usize;
    if !(p.physics_dt > 0.0 && p.control_dt > 0.0)
        || substeps == 0
        || (ratio - substeps as f64).abs() > 1e-9
    {
        return Err(TrialError::Config(format!(
            "protocol.control_dt = {} must be a positive multiple of protocol.physics_dt = {}",
            p.control_dt, p.physics_dt
        )));
    }
    if cfg.plant.kind != cfg.condition.plant {
        return Err(TrialError::Config(format!(
            "plant.kind = {:?} but condition.plant = {:?}: they must agree",
            cfg.plant.kind, cfg.condition.plant
        )));
    }
    if p.discard >= p.revolutions {
        return Err(TrialError::Config(format!(
            "protocol.discard = {} leaves no revolution of {}",
            p.discard, p.revolutions
        )));
    }
    let nominal = rbd::builtin::iiwa7(p.tool_length);
    let plant = Plant::new(&nominal, &cfg.plant, cfg.condition.seed);
    let ccfg = cfg.controller_config();
    let mut controller = ccfg
        .build(&plant.nominal)
        .map_err(|e| TrialError::Config(e.to_string()))?;
    controller.friction = plant.friction_compensation();
    let frame = plant
        .model
        .frame_id("tool")
        .expect("iiwa7 has a tool frame");
    let period = ccfg.trajectory.period;
    let center = match &controller.target {
        control::TargetSource::Crank(c) => c.center,
        control::TargetSource::Fixed(t) => t.position,
    };
    let mut handle = cfg.handle.clone();
    handle.constrained = cfg.condition.constrained;
    let env = InMotionHandle {
        params: handle,
        center,
    };
    let q0 = controller.joint.rest.clone();
    // Physics noise depends on the seed and the condition, the robot's errors on the seed only.
    let noise_seed = cfg.condition.seed ^ hash(&cfg.condition.label());
    let mut sim = Simulator::new(
        plant,
        Box::new(env.clone()),
        frame,
        p.physics_dt,
        &q0,
        noise_seed,
    );
    sim.max_kinetic_energy = p.max_kinetic_energy;
    let (q_eq, s_eq) =
        equilibrium(&mut sim, &mut controller, &env).map_err(TrialError::Equilibrium)?;

    let n = q0.len();
    let f_expected = cfg.f_expected();
    let measure = if cfg.condition.constrained {
        Measure::ForceN
    } else {
        Measure::PositionM
    };
    let radius = ccfg.trajectory.radius;
    let steps = (p.revolutions as f64 * period / p.control_dt).round() as usize;
    let mut tally = Tally {
        squares: vec![(0.0, 0); p.revolutions * p.motions],
        normal_force_sum: 0.0,
        normal_force_min: f64::INFINITY,
        radius_sum: 0.0,
        kept: 0,
        damped_steps: 0,
        saturated_steps: 0,
        frequencies: Frequencies::new(&controller),
    };
    let mut samples = Vec::with_capacity(
        (p.motions * steps)
            .checked_div(p.record_every)
            .map_or(0, |c| c + 1),
    );
    let (mut qm, mut qdm) = (DVector::zeros(n), DVector::zeros(n));
    let total = (p.motions * steps) as f64;
    for motion in 0..p.motions {
        sim.q.copy_from(&q_eq);
        sim.qd.fill(0.0);
        sim.s.copy_from_slice(&s_eq);
        sim.t = 0.0;
        controller.reset();
        for k in 0..steps {
            let t = k as f64 * p.control_dt;
            sim.measure_joints(&mut qm, &mut qdm);
            // A fault leaves the safe torque in the command; the divergence checks catch the rest.
            let _ = controller.step(&qm, &qdm, t);
            let cmd = controller.command();
            sim.tau_command.copy_from(&cmd.tau);
            tally.damped_steps += cmd.projector.is_damped() as usize;
            tally.saturated_steps += cmd.saturated as usize;
            let ee = sim.end_effector();
            let reading = sim
                .env
                .measure(&ee, &sim.s)
                .expect("the handle has sensors");
            let pos = [
                reading.position.x + sim.noise(cfg.handle_noise.position_std),
                reading.position.y + sim.noise(cfg.handle_noise.position_std),
            ];
            let force = [
                reading.force.x + sim.noise(cfg.handle_noise.force_std),
                reading.force.y + sim.noise(cfg.handle_noise.force_std),
            ];
            let r = (pos[0] * pos[0] + pos[1] * pos[1]).sqrt();
            let f_n = if r > 1e-12 {
                (force[0] * pos[0] + force[1] * pos[1]) / r
            } else {
                0.0
            };
            let rev = ((t / period) + 1e-9).floor() as usize;
            let err = match measure {
                Measure::PositionM => radius - r,
                Measure::ForceN => f_expected - f_n,
            };
            if rev < p.revolutions {
                let a = &mut tally.squares[motion * p.revolutions + rev];
                a.0 += err * err;
                a.1 += 1;
                if rev >= p.discard {
                    tally.normal_force_sum += f_n;
                    tally.normal_force_min = tally.normal_force_min.min(f_n);
                    tally.radius_sum += r;
                    tally.kept += 1;
                    tally.frequencies.add(&sim.q);
                }
            }
            if p.record_every > 0 && k % p.record_every == 0 {
                samples.push(sample(
                    motion, t, &sim, &ee, pos, force, f_n, &cmd.tau, period,
                ));
            }
            for _ in 0..substeps {
                if let Err(reason) = sim.step() {
                    let elapsed = sim.t + motion as f64 * steps as f64 * p.control_dt;
                    let summary = tally.summary(cfg, measure, f_expected, elapsed);
                    return Err(TrialError::Diverged {
                        motion,
                        reason,
                        partial: Box::new(TrialResult { summary, samples }),
                    });
                }
            }
            if k % 200 == 0 {
                progress((motion * steps + k) as f64 / total);
            }
        }
    }
    progress(1.0);
    let simulated = p.motions as f64 * steps as f64 * p.control_dt;
    let summary = tally.summary(cfg, measure, f_expected, simulated);
    Ok(TrialResult { summary, samples })
}

/// What a trial accumulates per control sample.
struct Tally {
    /// (Σ err², count) per motion and revolution.
    squares: Vec<(f64, usize)>,
    normal_force_sum: f64,
    normal_force_min: f64,
    radius_sum: f64,
    /// Samples in the kept revolutions.
    kept: usize,
    damped_steps: usize,
    saturated_steps: usize,
    frequencies: Frequencies,
}

impl Tally {
    fn summary(
        &self,
        cfg: &TrialConfig,
        measure: Measure,
        f_expected: f64,
        simulated_s: f64,
    ) -> TrialSummary {
        let p = &cfg.protocol;
        let rmse: Vec<f64> = (0..p.motions)
            .flat_map(|m| (p.discard..p.revolutions).map(move |r| m * p.revolutions + r))
            .filter(|&i| self.squares[i].1 > 0)
            .map(|i| (self.squares[i].0 / self.squares[i].1 as f64).sqrt())
            .collect();
        let mean = |s: f64| {
            if self.kept > 0 {
                s / self.kept as f64
            } else {
                f64::NAN
            }
        };
        TrialSummary {
            condition: cfg.condition.clone(),
            measure,
            rmse_mean: rmse.iter().sum::<f64>() / rmse.len().max(1) as f64,
            rmse,
            f_expected_n: f_expected,
            mean_normal_force_n: mean(self.normal_force_sum),
            min_normal_force_n: self.normal_force_min,
            mean_radius_m: mean(self.radius_sum),
            natural_frequencies_hz: self.frequencies.mean(),
            damped_steps: self.damped_steps,
            saturated_steps: self.saturated_steps,
            simulated_s,
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn sample(
    motion: usize,
    t: f64,
    sim: &Simulator,
    ee: &EndEffector,
    handle: [f64; 2],
    force: [f64; 2],
    normal_force: f64,
    tau: &DVector<f64>,
    period: f64,
) -> Sample {
    let rot = rbd::frame_pose_at(&sim.plant.model, sim.frame, &sim.q).rotation;
    let rv = control::rotation_vector(&rot);
    Sample {
        motion,
        t,
        phi: 2.0 * std::f64::consts::PI * t / period,
        q: sim.q.iter().copied().collect(),
        qd: sim.qd.iter().copied().collect(),
        tau: tau.iter().copied().collect(),
        ee_position: [ee.position.x, ee.position.y, ee.position.z],
        ee_rotation: [rv.x, rv.y, rv.z],
        handle,
        force,
        normal_force,
    }
}

/// The start: (q, s) at rest where the controller's torque, the coupling and gravity balance
/// with the target at φ = 0 (and, constrained, the handle is in equilibrium on the circle).
///
/// Found by continuation from q₀, each step solved by damped Newton on the static residual with
/// a finite-difference Jacobian: first the target moves from the frame's pose at q₀ to its pose
/// at φ = 0 with the constraint off (the handle follows the end-effector), then the constraint
/// stiffness ramps up from zero. Going straight to the end would start 0.1 m and 22° away,
/// where the torques saturate, and could settle the handle on the wrong side of the circle.
fn equilibrium(
    sim: &mut Simulator,
    controller: &mut Controller,
    env: &InMotionHandle,
) -> Result<(DVector<f64>, Vec<f64>), String> {
    let n = sim.q.len();
    let model = sim.plant.model.clone();
    let mut data = rbd::Data::new(&model);
    let offset = sim.plant.joint_offset.clone();
    let frame = sim.frame;
    let original = controller.target.clone();
    let goal = original.at(0.0);
    let start = rbd::frame_pose_at(
        controller.model(),
        controller.task.frame,
        &(&sim.q + &offset),
    );
    let turn = control::rotation_vector(&(goal.orientation * start.rotation.transpose()));
    let axis = turn.try_normalize(0.0).unwrap_or(nalgebra::Vector3::z());
    // (target fraction, constraint fraction) per continuation step.
    let steps = 40;
    let mut stages: Vec<(f64, f64)> = (1..=steps)
        .map(|k| (k as f64 / steps as f64, 0.0))
        .collect();
    if env.params.constrained {
        stages.extend((1..=steps).map(|k| (1.0, k as f64 / steps as f64)));
    }
    let mut q = sim.q.clone();
    let mut handle = nalgebra::Vector2::zeros();
    let mut norm = f64::INFINITY;
    for &(l, mu) in &stages {
        let with_handle = mu > 0.0;
        let dim = n + if with_handle { 2 } else { 0 };
        let rot = rbd::spatial::axis_angle_to_matrix(&axis, turn.norm() * l) * start.rotation;
        controller.target = control::TargetSource::Fixed(control::Target::fixed(
            start.translation * (1.0 - l) + goal.position * l,
            rot,
        ));
        let mut env_l = env.clone();
        env_l.params.constrained = with_handle;
        env_l.params.constraint_stiffness = env.params.constraint_stiffness * mu;
        env_l.params.constraint_damping = env.params.constraint_damping * mu;
        if with_handle && mu == stages.iter().find(|s| s.1 > 0.0).map_or(0.0, |s| s.1) {
            // The constraint switches on with the handle where the end-effector left it.
            let ee = end_effector(&model, &mut data, frame, &q, &DVector::zeros(n));
            handle =
                nalgebra::Vector2::new(ee.position.x - env.center.x, ee.position.y - env.center.y);
        }
        let mut residual = |z: &DVector<f64>, controller: &mut Controller| -> DVector<f64> {
            let q = z.rows(0, n).clone_owned();
            let zero = DVector::zeros(n);
            let ee = end_effector(&model, &mut data, frame, &q, &zero);
            let mut s = vec![0.0; 4];
            env_l.initial_state(&ee, &mut s);
            if with_handle {
                s[0] = z[n];
                s[1] = z[n + 1];
            }
            let mut ds = vec![0.0; 4];
            let w = env_l.evaluate(&ee, &s, &mut ds);
            let jac = data.jacobian.clone();
            controller.reset();
            let _ = controller.step(&(&q + &offset), &zero, 0.0);
            let g = rbd::gravity(&model, &mut data, &q).clone();
            let mut r = DVector::zeros(dim);
            for j in 0..n {
                let ext =
                    jac[(0, j)] * w.force.x + jac[(1, j)] * w.force.y + jac[(2, j)] * w.force.z;
                r[j] = controller.command().tau[j] + ext - g[j];
            }
            if with_handle {
                r[n] = ds[2] * env.params.mass;
                r[n + 1] = ds[3] * env.params.mass;
            }
            r
        };
        let mut z = DVector::zeros(dim);
        z.rows_mut(0, n).copy_from(&q);
        if with_handle {
            z[n] = handle.x;
            z[n + 1] = handle.y;
        }
        let mut r = residual(&z, controller);
        let last = l == 1.0 && (mu == 1.0 || !env.params.constrained);
        let tol = if last { 1e-10 } else { 1e-6 };
        for _ in 0..50 {
            norm = r.norm();
            if norm < tol {
                break;
            }
            let mut jac = DMatrix::zeros(dim, dim);
            for k in 0..dim {
                let h = 1e-7;
                let mut zp = z.clone();
                zp[k] += h;
                let mut zm = z.clone();
                zm[k] -= h;
                let col = (residual(&zp, controller) - residual(&zm, controller)) / (2.0 * h);
                jac.set_column(k, &col);
            }
            let Some(dz) = jac.lu().solve(&(-&r)) else {
                controller.target = original;
                return Err(format!("singular static Jacobian (residual {norm:.3e})"));
            };
            let mut alpha = 1.0;
            loop {
                let zt = &z + &dz * alpha;
                let rt = residual(&zt, controller);
                if rt.norm() < norm || alpha < 1e-4 {
                    z = zt;
                    r = rt;
                    break;
                }
                alpha *= 0.5;
            }
        }
        norm = r.norm();
        q = z.rows(0, n).clone_owned();
        if with_handle {
            handle = nalgebra::Vector2::new(z[n], z[n + 1]);
        }
    }
    controller.target = original;
    controller.reset();
    if norm > 1e-7 {
        return Err(format!("Newton stalled with residual {norm:.3e}"));
    }
    sim.q.copy_from(&q);
    sim.qd.fill(0.0);
    let ee = sim.end_effector();
    let mut s = vec![0.0; sim.s.len()];
    env.initial_state(&ee, &mut s);
    if env.params.constrained {
        s[0] = handle.x;
        s[1] = handle.y;
    }
    Ok((q, s))
}

/// Running mean of the natural frequencies of M(q)⁻¹K_q (Appendix A), on the controller's
/// link model without armature, sampled every 20 control steps.
struct Frequencies {
    model: rbd::Model,
    data: rbd::Data,
    kq: DMatrix<f64>,
    sum: Vec<f64>,
    count: usize,
    calls: usize,
}

impl Frequencies {
    fn new(c: &Controller) -> Self {
        let mut model = c.model().clone();
        model.armature = vec![0.0; model.nv()];
        Self {
            data: rbd::Data::new(&model),
            kq: DMatrix::from_diagonal(&c.joint.stiffness),
            sum: vec![0.0; model.nv()],
            model,
            count: 0,
            calls: 0,
        }
    }

    fn add(&mut self, q: &DVector<f64>) {
        self.calls += 1;
        if self.calls % 20 != 1 {
            return;
        }
        let m = rbd::crba(&self.model, &mut self.data, q).clone();
        if let Some(f) = rbd::natural_frequencies(&m, &self.kq) {
            self.sum.iter_mut().zip(f).for_each(|(s, x)| *s += x);
            self.count += 1;
        }
    }

    fn mean(&self) -> Vec<f64> {
        self.sum
            .iter()
            .map(|s| s / self.count.max(1) as f64)
            .collect()
    }
}

/// FNV-1a, for deriving noise streams from labels deterministically.
fn hash(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}
