//! One trial of the crank experiment, exactly SPEC §6: static equilibrium with the target at
//! φ = 0, two motions of three revolutions, the first revolution of each discarded, and the
//! measures (17) and (18) per revolution.

use crate::crank::condition::Condition;
use crate::crank::config::TrialConfig;
use crate::crank::equilibrium::equilibrium;
use control::Controller;
use nalgebra::{DMatrix, DVector, Vector3};
use serde::{Deserialize, Serialize};
use sim::Plant;
use sim::{Client, Divergence, Simulator};
use sim::{EndEffector, InMotionHandle};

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
    /// The target position x₀ [m] (base frame).
    pub target: [f64; 3],
    /// The commanded torque's task part Jᵀf [N·m].
    pub tau_task: Vec<f64>,
    /// Its joint-impedance part as applied, N τ_q [N·m].
    pub tau_null: Vec<f64>,
    /// Whether the projector used its damped fallback.
    pub damped: bool,
    /// Whether a torque limit was hit.
    pub saturated: bool,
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
    /// Largest |Δx| or |Δf| over the kept revolutions [m or N].
    pub peak_error: f64,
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
    /// Control steps where the controller reported a fault (non-finite input or result) and
    /// the safe torque was sent instead.
    pub fault_steps: usize,
    /// Control steps in all.
    pub control_steps: usize,
    /// The first fault, if any.
    pub first_fault: Option<String>,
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
    /// The controller faulted on more than `protocol.max_fault_share` of the steps.
    #[error("the controller faulted on {faults} of {steps} control steps (more than {limit_percent} %); first: {first}")]
    Faults {
        /// Steps with a fault.
        faults: usize,
        /// Steps run.
        steps: usize,
        /// The limit [%].
        limit_percent: f64,
        /// The first fault.
        first: String,
        /// What was recorded.
        partial: Box<TrialResult>,
    },
    /// A stop was requested ([`sim::interrupt`]).
    #[error("interrupted in motion {0}")]
    Interrupted(usize),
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
    let nominal = cfg.robot.model().map_err(TrialError::Config)?;
    let n = nominal.nv();
    cfg.validate(n).map_err(TrialError::Config)?;
    let p = &cfg.protocol;
    let substeps = (p.control_dt / p.physics_dt).round() as usize;
    let (noise_seed, trial_seed) = seeds(&cfg.condition);
    let plant = Plant::new(&nominal, &cfg.plant, cfg.condition.seed, trial_seed);
    let ccfg = cfg.controller_config();
    let mut controller = ccfg
        .build(&cfg.client.controller_model(&plant.nominal))
        .map_err(|e| TrialError::Config(format!("controller: {e}")))?;
    controller.friction = plant.friction_compensation();
    let frame = plant
        .model
        .frame_id("tool")
        .map_err(|e| TrialError::Config(e.to_string()))?;
    let period = ccfg.trajectory.period();
    // The experimenter puts the InMotion's centre under the real end-effector with the arm at
    // rest where it measures q₀ (its zero offsets and, under gravity, its elastic deflection
    // g/K between), the controller's circle is about where its model puts that point.
    let q0 = controller.joint.rest.clone();
    let q0_true = registered_pose(&plant, &q0);
    let real = rbd::frame_pose_at(&plant.model, frame, &q0_true).translation;
    let reg = cfg.handle.registration_error;
    let mut handle = cfg.handle.clone();
    handle.constrained = cfg.condition.constrained;
    let env = InMotionHandle {
        params: handle,
        center: real + Vector3::new(reg[0], reg[1], 0.0),
    };
    let mut sim = Simulator::new(
        plant,
        Box::new(env.clone()),
        frame,
        p.physics_dt,
        &q0_true,
        noise_seed,
    );
    sim.max_kinetic_energy = p.max_kinetic_energy;
    let (q_eq, s_eq) =
        equilibrium(&mut sim, &mut controller, &env).map_err(TrialError::Equilibrium)?;

    let f_expected = cfg.f_expected();
    let measure = if cfg.condition.constrained {
        Measure::ForceN
    } else {
        Measure::PositionM
    };
    let radius = ccfg.trajectory.radius();
    let steps = (p.revolutions as f64 * period / p.control_dt).round() as usize;
    let mut tally = Tally {
        squares: vec![(0.0, 0); p.revolutions * p.motions],
        peak_error: 0.0,
        normal_force_sum: 0.0,
        normal_force_min: f64::INFINITY,
        radius_sum: 0.0,
        kept: 0,
        damped_steps: 0,
        saturated_steps: 0,
        fault_steps: 0,
        control_steps: 0,
        first_fault: None,
        frequencies: Frequencies::new(&controller),
    };
    let mut samples = Vec::with_capacity(
        (p.motions * steps)
            .checked_div(p.record_every)
            .map_or(0, |c| c + 1),
    );
    let mut client = Client::new(&cfg.client, n, cfg.plant.command_delay, p.control_dt);
    let (mut qm, mut qdm) = (DVector::zeros(n), DVector::zeros(n));
    let sensors = &cfg.handle_noise;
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
            client.velocity(k, &qm, &mut qdm);
            let every = cfg.faults.nan_state_every;
            if every > 0 && (k + 1) % every == 0 {
                qm[0] = f64::NAN;
            }
            if let Err(e) = controller.step(&qm, &qdm, t) {
                tally.fault_steps += 1;
                tally
                    .first_fault
                    .get_or_insert_with(|| format!("motion {motion}, t = {t:.3} s: {e}"));
            }
            tally.control_steps += 1;
            let cmd = controller.command();
            client.send(k, &cmd.tau, &mut sim.tau_command);
            if k == 0 {
                sim.settle_actuators();
            }
            tally.damped_steps += cmd.projector.is_damped() as usize;
            tally.saturated_steps += cmd.saturated as usize;
            let ee = sim.end_effector();
            let reading = sim
                .env
                .measure(&ee, &sim.s)
                .expect("the handle has sensors");
            let mut pos = [0.0; 2];
            for (i, x) in [reading.position.x, reading.position.y]
                .into_iter()
                .enumerate()
            {
                pos[i] = quantise(
                    x + sim.noise(sensors.position_std),
                    sensors.position_quantum,
                );
            }
            let force = [
                reading.force.x + sim.noise(sensors.force_std),
                reading.force.y + sim.noise(sensors.force_std),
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
                    tally.peak_error = tally.peak_error.max(err.abs());
                    tally.normal_force_sum += f_n;
                    tally.normal_force_min = tally.normal_force_min.min(f_n);
                    tally.radius_sum += r;
                    tally.kept += 1;
                    tally.frequencies.add(&sim.q);
                }
            }
            if p.record_every > 0 && k % p.record_every == 0 {
                let tau = &sim.tau_command;
                let mut s = sample(motion, t, &sim, &ee, pos, force, f_n, tau, period);
                let cmd = controller.command();
                s.target = cmd.target.position.into();
                s.tau_task = cmd.tau_task.iter().copied().collect();
                s.tau_null = cmd.tau_joint_projected.iter().copied().collect();
                s.damped = cmd.projector.is_damped();
                s.saturated = cmd.saturated;
                samples.push(s);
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
                if sim::interrupt::requested() {
                    return Err(TrialError::Interrupted(motion));
                }
                progress((motion * steps + k) as f64 / total);
            }
        }
    }
    progress(1.0);
    let simulated = p.motions as f64 * steps as f64 * p.control_dt;
    let summary = tally.summary(cfg, measure, f_expected, simulated);
    if summary.fault_steps as f64 > p.max_fault_share * summary.control_steps as f64 {
        return Err(TrialError::Faults {
            faults: summary.fault_steps,
            steps: summary.control_steps,
            limit_percent: p.max_fault_share * 100.0,
            first: summary.first_fault.clone().unwrap_or_default(),
            partial: Box::new(TrialResult { summary, samples }),
        });
    }
    Ok(TrialResult { summary, samples })
}

/// The seeds of a trial's noise stream and of its per-trial draws (friction level, sensor
/// offsets): from the robot seed, the condition and the repetition, so that every trial of
/// the design is a run of its own and the same inputs give the same numbers.
fn seeds(c: &Condition) -> (u64, u64) {
    let base = c.seed ^ hash(&c.label());
    (base, base.rotate_left(17) ^ 0x9e37_79b9_7f4a_7c15)
}

/// The true joint angles at rest where the encoders read `q_measured`: q + offset + g(q)/K =
/// q_measured, by fixed-point iteration (the deflection is a few mrad: it converges at once).
fn registered_pose(plant: &Plant, q_measured: &DVector<f64>) -> DVector<f64> {
    let mut data = rbd::Data::new(&plant.model);
    let mut q = q_measured - &plant.joint_offset;
    if plant.joint_compliance.iter().all(|c| *c == 0.0) {
        return q;
    }
    for _ in 0..5 {
        let g = rbd::gravity(&plant.model, &mut data, &q).clone();
        q = q_measured - &plant.joint_offset - g.component_mul(&plant.joint_compliance);
    }
    q
}

fn quantise(x: f64, quantum: f64) -> f64 {
    if quantum > 0.0 {
        (x / quantum).round() * quantum
    } else {
        x
    }
}

/// What a trial accumulates per control sample.
struct Tally {
    /// (Σ err², count) per motion and revolution.
    squares: Vec<(f64, usize)>,
    peak_error: f64,
    normal_force_sum: f64,
    normal_force_min: f64,
    radius_sum: f64,
    /// Samples in the kept revolutions.
    kept: usize,
    damped_steps: usize,
    saturated_steps: usize,
    fault_steps: usize,
    control_steps: usize,
    first_fault: Option<String>,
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
            peak_error: self.peak_error,
            mean_normal_force_n: mean(self.normal_force_sum),
            min_normal_force_n: self.normal_force_min,
            mean_radius_m: mean(self.radius_sum),
            natural_frequencies_hz: self.frequencies.mean(),
            damped_steps: self.damped_steps,
            saturated_steps: self.saturated_steps,
            fault_steps: self.fault_steps,
            control_steps: self.control_steps,
            first_fault: self.first_fault.clone(),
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
        target: [0.0; 3],
        tau_task: Vec::new(),
        tau_null: Vec::new(),
        damped: false,
        saturated: false,
    }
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
