//! The coupled arm–environment dynamics and their integrator.
//!
//! The joint state and the environment state integrated together over each control period,
//! the commanded torque and the plant's noise held over it and the torque loop's lag solved
//! exactly, so that the right-hand side is smooth within a period and the integration step
//! changes nothing but the integration error ([`Integrator`]): Dormand–Prince 5(4) with error
//! control (the trial's default), the Rosenbrock-W method ROS34PW2, linearly implicit in the
//! stiff couplings and the friction (`rosenbrock.rs`), or classic RK4 at a fixed step. The
//! couplings are stiff (1e5–1e6 N/m on a 2 kg handle, ω ≈ 300–1000 rad/s): explicitly, ωh ≈ 2
//! at 2.5 ms sits inside RK4's and Dormand–Prince's stability intervals; the linearly implicit
//! method steps a whole period where the coupling is the only fast mode, and where noise rings
//! a softer coupling every period the explicit pair resolves it cheaper (BENCHMARKS.md).
//! Semi-implicit Euler at 1 ms diverges on the free-falling arm (docs/design.md §5). The
//! adaptive pair earns its keep on the hardware-like plant, whose friction turning over near
//! q̇ = 0 is stiff for a moment: it shortens its step there and nowhere else. Energy drift is
//! measured in the tests.

use crate::environment::{EndEffector, Environment, Reading, Wrench};
use crate::plant::Plant;
use crate::stops::LimitTally;
use nalgebra::{DVector, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rbd::{Data, Reference};

mod integrator;
mod rosenbrock;
use integrator::STAGES;
pub use integrator::{Integrator, IntegratorStats, MAX_STEPS_PER_PERIOD, MIN_STEP};

/// Why a simulation stopped.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Divergence {
    /// The state became NaN or infinite.
    #[error("non-finite state at t = {t:.4} s")]
    NonFinite {
        /// Time [s].
        t: f64,
    },
    /// The arm's kinetic energy exceeded the bound.
    #[error("energy blow-up at t = {t:.4} s: kinetic energy {energy:.3e} J exceeds {limit:.3e} J")]
    Energy {
        /// Time [s].
        t: f64,
        /// The kinetic energy [J].
        energy: f64,
        /// The bound [J].
        limit: f64,
    },
    /// The adaptive integrator's step fell below [`MIN_STEP`], or a control period took more
    /// than [`MAX_STEPS_PER_PERIOD`] steps: the dynamics are too stiff (or too fast) for its
    /// tolerance.
    #[error("too stiff at t = {t:.4} s: the adaptive step reached {min:.1e} s after {steps} steps in one control period (a stiffer coupling or gain than the integrator resolves at its tolerance; try a looser tolerance, or integrator = \"rk4\" with a small physics_dt)")]
    Stiff {
        /// Time [s].
        t: f64,
        /// The step it reached [s].
        min: f64,
        /// Steps taken in the period.
        steps: u64,
    },
}

/// The plant, its environment and their state. Owns every buffer it needs: [`step`](Self::step)
/// allocates nothing.
pub struct Simulator {
    /// The plant. Its model stays the one the simulator was built with: the workspace, the
    /// bounds and the kinematics of the last evaluation are sized and kept for it.
    pub plant: Plant,
    /// The environment.
    pub env: Box<dyn Environment>,
    /// The end-effector frame of the true model.
    pub frame: usize,
    /// The integration step [s]: RK4's (a period is split into the fewest equal steps no
    /// longer than it), Dormand–Prince's largest.
    pub dt: f64,
    /// Bound on the arm's kinetic energy before the run is declared diverged [J] (default
    /// [`kinetic_energy_bound`]).
    pub max_kinetic_energy: f64,
    /// An upper bound on λ_max(M(q)) over all q, from the true model ([`rbd::inertia_bound`]).
    inertia_bound: f64,
    /// Time [s].
    pub t: f64,
    /// True joint positions.
    pub q: DVector<f64>,
    /// True joint velocities.
    pub qd: DVector<f64>,
    /// Environment state.
    pub s: Vec<f64>,
    /// Commanded torque, held (zero-order hold) until changed.
    pub tau_command: DVector<f64>,
    /// The joint position set point sent with it ([`crate::Client::setpoint`]), held.
    pub q_setpoint: DVector<f64>,
    /// The set point's rate over the period [rad/s], held.
    pub qd_setpoint: DVector<f64>,
    /// What the inner torque loop delivers at the start of the step: the command through a
    /// first-order lag, minus the torque-sensor offset [N·m]. Within a step it follows the
    /// lag's exact solution (the command is constant over a step).
    pub tau_actuator: DVector<f64>,
    /// The slowly varying joint torque disturbance (Ornstein–Uhlenbeck) [N·m].
    pub disturbance: DVector<f64>,
    /// The torque the joints transmit to the links at the last step (actuator, noise,
    /// disturbance, friction) [N·m]; it deflects the elastic joints.
    pub tau_joint: DVector<f64>,
    data: Data,
    rng: ChaCha8Rng,
    /// How [`advance`](Self::advance) integrates (RK4 unless set).
    pub integrator: Integrator,
    /// Steps taken and rejected so far.
    pub stats: IntegratorStats,
    /// Time against the joint stops so far, per joint.
    pub limits: LimitTally,
    /// The contact so far, checked after every accepted step, for an environment that can be
    /// left (a plane); None for others.
    pub contact: Option<ContactTally>,
    /// The adaptive integrator's first step of the next period [s]: what this period's first
    /// accepted step proposed.
    h_next: f64,
    tau_noise: DVector<f64>,
    /// The joint torque of the last evaluation (→ `tau_joint` at a step's start).
    tau_eval: DVector<f64>,
    tau: DVector<f64>,
    friction: DVector<f64>,
    kq: [DVector<f64>; STAGES],
    kv: [DVector<f64>; STAGES],
    ks: [Vec<f64>; STAGES],
    q_tmp: DVector<f64>,
    v_tmp: DVector<f64>,
    s_tmp: Vec<f64>,
    /// Per stage (and one for the step's end), the last offset c into the step, the time
    /// constant T and the lag e^{−c/T} ([`decay`](Self::decay)).
    decays: [[f64; 3]; STAGES + 1],
    implicit: rosenbrock::Implicit,
    kinematics_at: KinematicsAt,
}

/// The joint positions (bit for bit) and task frame whose kinematics `data` holds — the body
/// poses, joint axes, the frame's pose and Jacobian — if any. Every write of them goes through
/// [`Simulator::kinematics`], so a period's observation and its first evaluation find them
/// there when the last evaluation ended at that state (Dormand–Prince's last stage is its
/// step's end).
struct KinematicsAt {
    q: DVector<f64>,
    frame: usize,
    pose: rbd::Pose,
    valid: bool,
}

impl Simulator {
    /// A simulator at q, at rest, with the environment in its initial state for that pose.
    /// `seed` drives the torque and sensor noise.
    pub fn new(
        plant: Plant,
        env: Box<dyn Environment>,
        frame: usize,
        dt: f64,
        q: &DVector<f64>,
        seed: u64,
    ) -> Self {
        let n = plant.model.nv();
        let k = env.state_len();
        let data = Data::new(&plant.model);
        let z = || DVector::zeros(n);
        let mut sim = Self {
            env,
            frame,
            dt,
            max_kinetic_energy: kinetic_energy_bound(&plant.model),
            inertia_bound: rbd::inertia_bound(&plant.model),
            t: 0.0,
            q: q.clone(),
            qd: z(),
            s: vec![0.0; k],
            tau_command: z(),
            q_setpoint: q.clone(),
            qd_setpoint: z(),
            tau_actuator: z(),
            disturbance: z(),
            tau_joint: z(),
            data,
            rng: ChaCha8Rng::seed_from_u64(seed),
            integrator: Integrator::Rk4,
            stats: IntegratorStats::default(),
            limits: LimitTally::new(n),
            contact: None,
            h_next: dt,
            tau_noise: z(),
            tau_eval: z(),
            tau: z(),
            friction: z(),
            kq: std::array::from_fn(|_| z()),
            kv: std::array::from_fn(|_| z()),
            ks: std::array::from_fn(|_| vec![0.0; k]),
            q_tmp: z(),
            v_tmp: z(),
            s_tmp: vec![0.0; k],
            decays: [[f64::NAN; 3]; STAGES + 1],
            implicit: rosenbrock::Implicit::new(n, k),
            kinematics_at: KinematicsAt {
                q: z(),
                frame,
                pose: rbd::Pose::identity(),
                valid: false,
            },
            plant,
        };
        let ee = sim.end_effector();
        sim.env.initial_state(&ee, &mut sim.s);
        sim.contact = sim.env.contact(&ee, &sim.s).map(|c| ContactTally {
            in_contact: c,
            ..ContactTally::default()
        });
        sim
    }

    /// The end-effector's state at the current true state.
    pub fn end_effector(&mut self) -> EndEffector {
        let pose = self.kinematics(false);
        ee_from_jacobian(&self.data, &pose, &self.qd)
    }

    /// Forward kinematics and the task frame's Jacobian at the state's q (or, `at_stage`, at
    /// the stage's), unless `data` holds them already; the frame's pose.
    fn kinematics(&mut self, at_stage: bool) -> rbd::Pose {
        let q = if at_stage { &self.q_tmp } else { &self.q };
        let k = &mut self.kinematics_at;
        let same = k.valid
            && k.frame == self.frame
            && k.q
                .iter()
                .zip(q.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits());
        if !same {
            let model = &self.plant.model;
            rbd::forward_kinematics(model, &mut self.data, q);
            k.pose = rbd::frame_jacobian(model, &mut self.data, self.frame, Reference::Base);
            k.q.copy_from(q);
            k.frame = self.frame;
            k.valid = true;
        }
        k.pose
    }

    /// The environment's sensor readings now, without noise.
    pub fn reading(&mut self) -> Option<Reading> {
        let ee = self.end_effector();
        self.env.measure(&ee, &self.s)
    }

    /// The task frame's pose at the current true state.
    pub fn frame_pose(&mut self) -> rbd::Pose {
        self.kinematics(false)
    }

    /// The wrench the environment applies to the arm now [N, N·m] (base frame).
    pub fn wrench(&mut self) -> Wrench {
        let ee = self.end_effector();
        self.env.evaluate(&ee, &self.s, &mut self.s_tmp)
    }

    /// The arm's total mechanical energy T + V (true model, armature included) plus the
    /// environment's [J].
    pub fn energy(&mut self) -> f64 {
        let s = self.snapshot();
        s.kinetic_j + s.rest_j
    }

    /// The task frame's state, the environment's wrench and the energies at the current true
    /// state, from one pass of the kinematics (what a trial observes every control period).
    pub fn snapshot(&mut self) -> Snapshot {
        let ee = self.end_effector();
        let m = &self.plant.model;
        let wrench = self.env.evaluate(&ee, &self.s, &mut self.s_tmp);
        let kinetic_j = rbd::kinetic_energy_from_kinematics(m, &mut self.data, &self.qd);
        let gravity = rbd::potential_energy_from_kinematics(m, &self.data);
        Snapshot {
            ee,
            wrench,
            kinetic_j,
            rest_j: gravity + self.env.energy(&ee, &self.s),
        }
    }

    /// Joint readings as the controller gets them: the motor-side encoder, q + offset +
    /// τ_J / K_J + noise, and q̇ + noise.
    pub fn measure_joints(&mut self, q: &mut DVector<f64>, qd: &mut DVector<f64>) {
        let p = &self.plant.params;
        for j in 0..self.q.len() {
            q[j] = self.encoder(j, self.q[j]) + noise(&mut self.rng, p.position_noise_std);
            qd[j] = self.qd[j] + noise(&mut self.rng, p.velocity_noise_std);
        }
    }

    /// What joint j's motor-side encoder reads, without its noise, with the link at `q`:
    /// q + offset + τ_J / K_J, τ_J the transmitted torque of the last step.
    pub fn encoder(&self, j: usize, q: f64) -> f64 {
        q + self.plant.joint_offset[j] + self.plant.joint_compliance[j] * self.tau_joint[j]
    }

    /// Puts the inner torque loop at steady state on the current command (the start of a
    /// motion from rest).
    pub fn settle_actuators(&mut self) {
        for j in 0..self.tau_actuator.len() {
            self.tau_actuator[j] = self.tau_command[j] - self.plant.torque_sensor_offset[j];
        }
    }

    /// Draws the noise held over the next `period` [s]: the torque ripple τ_n ~ N(0, σ²) and
    /// the Ornstein–Uhlenbeck step d ← a d + σ_d √(1 − a²) ξ, a = e^{−P/T_d}, exact for the
    /// period P. Drawn once per control period by [`advance`](Self::advance), so that the
    /// realisation does not depend on the integration step.
    fn draw_noise(&mut self, period: f64) {
        let p = &self.plant.params;
        let a = (-period / p.disturbance_time_constant).exp();
        let kick = p.disturbance_std * (1.0 - a * a).sqrt();
        let (noise_std, dist_std) = (p.torque_noise_std, p.disturbance_std);
        for j in 0..self.tau_noise.len() {
            if dist_std > 0.0 {
                self.disturbance[j] = a * self.disturbance[j] + kick * noise(&mut self.rng, 1.0);
            }
            self.tau_noise[j] = self.disturbance[j] + noise(&mut self.rng, noise_std);
        }
    }

    /// The torque loop's output a time c into the step, `decay` = e^{−c/T}: the exact
    /// solution of T τ̇_a = τ_cmd − offset − τ_a from its value at the step's start (the
    /// command is constant over a step; T = 0, an ideal torque source, gives decay 0).
    fn actuator(&self, decay: f64, j: usize) -> f64 {
        let target = self.tau_command[j] - self.plant.torque_sensor_offset[j];
        target + (self.tau_actuator[j] - target) * decay
    }

    /// e^{−c/T} of the torque loop for an offset c into the step; 0 for an ideal torque
    /// source (T = 0), which follows the command from the step's start: at c = 0 too, the
    /// right-hand limit of a command that changed there.
    fn lag(&self, c: f64) -> f64 {
        let t = self.plant.params.torque_loop_time_constant;
        if t > 0.0 {
            (-c / t).exp()
        } else {
            0.0
        }
    }

    /// The torque joint j transmits to its link at position `q` and velocity `v`, the lag's
    /// `decay` into the step, with `self.friction` already at this velocity: the drive (at most
    /// its effort, nothing past its velocity limit; the stop acts on the link), the noise, the
    /// friction. The drive adds the robot's joint impedance about the set point,
    /// K (q_set − q_enc) + D (q̇_set − q̇), the encoder's q_enc = q + offset + τ_J/K_J with τ_J
    /// held from the step's start; it bypasses the torque loop's lag, which is short against
    /// any set point the client filters.
    fn transmitted(&self, j: usize, decay: f64, q: f64, v: f64) -> f64 {
        let p = &self.plant;
        let k = p.setpoint_stiffness[j];
        let hold = if k > 0.0 {
            k * (self.q_setpoint[j] - self.encoder(j, q))
                + p.setpoint_damping[j] * (self.qd_setpoint[j] - v)
        } else {
            0.0
        };
        p.stops.drive(j, self.actuator(decay, j) + hold, v) + self.tau_noise[j] + self.friction[j]
    }

    /// [`lag`](Self::lag) at c, remembered in `slot`: most steps have the largest length, so
    /// their stages' exponentials repeat (the same values, not recomputed).
    fn decay(&mut self, slot: usize, c: f64) -> f64 {
        let t = self.plant.params.torque_loop_time_constant;
        let [c0, t0, d] = self.decays[slot];
        if c0 == c && t0 == t {
            return d;
        }
        let d = self.lag(c);
        self.decays[slot] = [c, t, d];
        d
    }

    /// The torque loop's state at the end of a step of length `h`.
    fn settle_lag(&mut self, h: f64) {
        let decay = self.decay(STAGES, h);
        for j in 0..self.q.len() {
            self.tau_actuator[j] = self.actuator(decay, j);
        }
    }

    /// A zero-mean Gaussian sample from the simulator's noise stream (zero if `std` is 0).
    pub fn noise(&mut self, std: f64) -> f64 {
        noise(&mut self.rng, std)
    }

    /// The accelerations (q̈, ṡ) at (q, q̇, s) under the held command, a time `c` into the
    /// step, into stage buffer `stage`.
    fn derivative(&mut self, stage: usize, use_tmp: bool, c: f64) {
        let decay = self.decay(stage, c);
        let pose = self.kinematics(use_tmp);
        let (q, v, s) = if use_tmp {
            (&self.q_tmp, &self.v_tmp, &self.s_tmp)
        } else {
            (&self.q, &self.qd, &self.s)
        };
        let model = &self.plant.model;
        let ee = ee_from_jacobian(&self.data, &pose, v);
        let w: Wrench = self.env.evaluate(&ee, s, &mut self.ks[stage]);
        self.plant.friction(v, &mut self.friction);
        let jac = self.data.jacobian.as_slice();
        for j in 0..q.len() {
            let col = &jac[6 * j..6 * j + 6];
            let ext = col[0] * w.force.x
                + col[1] * w.force.y
                + col[2] * w.force.z
                + col[3] * w.moment.x
                + col[4] * w.moment.y
                + col[5] * w.moment.z;
            let joint = self.transmitted(j, decay, q[j], v[j]);
            self.tau_eval[j] = joint;
            self.tau[j] = joint + ext + self.plant.stops.torque(j, q[j], v[j]);
        }
        rbd::aba_from_kinematics(model, &mut self.data, v, &self.tau);
        self.kq[stage].copy_from(v);
        self.kv[stage].copy_from(&self.data.ddq);
    }

    /// After an accepted step of length `h`: the time against the stops, then whether the
    /// state diverged (non-finite, or kinetic energy beyond the bound).
    pub(crate) fn check(&mut self, h: f64) -> Result<(), Divergence> {
        self.limits.add(&self.plant.stops, h, &self.q, &self.qd);
        if let Some(mut c) = self.contact {
            let ee = self.end_effector();
            let now = self.env.contact(&ee, &self.s).unwrap_or(false);
            c.losses += u64::from(c.in_contact && !now);
            c.time_s += if now { h } else { 0.0 };
            c.in_contact = now;
            self.contact = Some(c);
        }
        let t = self.t;
        if self
            .q
            .iter()
            .chain(self.qd.iter())
            .chain(self.s.iter())
            .any(|x| !x.is_finite())
        {
            return Err(Divergence::NonFinite { t });
        }
        // ½ q̇ᵀ M q̇ ≤ ½ λ_max |q̇|²: a cheap test first, the exact energy only if needed.
        let v2 = self.qd.norm_squared();
        if 0.5 * self.inertia_bound * v2 > self.max_kinetic_energy {
            self.kinematics(false);
            let m = &self.plant.model;
            let energy = rbd::kinetic_energy_from_kinematics(m, &mut self.data, &self.qd);
            if energy > self.max_kinetic_energy {
                return Err(Divergence::Energy {
                    t,
                    energy,
                    limit: self.max_kinetic_energy,
                });
            }
        }
        Ok(())
    }
}

/// The plant at one state ([`Simulator::snapshot`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Snapshot {
    /// The task frame's state.
    pub ee: EndEffector,
    /// The environment's wrench on the arm [N, N·m] (base frame).
    pub wrench: Wrench,
    /// The arm's kinetic energy T (armature included) [J].
    pub kinetic_j: f64,
    /// The rest of the mechanical energy: gravity's V and the environment's [J].
    pub rest_j: f64,
}

/// The contact with an environment that can be left, over the accepted steps so far.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactTally {
    /// In contact after the last step.
    pub in_contact: bool,
    /// Times the contact was lost (in contact after one step, not after the next).
    pub losses: u64,
    /// Time in contact [s] (steps that end in contact).
    pub time_s: f64,
}

/// The speed assumed for a joint whose model gives no velocity limit [rad/s or m/s] (ours).
pub const SPEED_WITHOUT_LIMIT: f64 = 2.0 * std::f64::consts::PI;

/// The kinetic energy beyond which a plant has diverged, derived from its model (ours):
/// ½ λ̄ Σⱼ (2 q̇̄ⱼ)², λ̄ = [`rbd::inertia_bound`] ≥ λ_max(M(q)) for every q, q̇̄ⱼ the velocity
/// limits ([`SPEED_WITHOUT_LIMIT`] where none is given): more than the arm can hold at twice
/// its velocity limits. 1e3 J where λ̄ is unbounded (a prismatic joint without travel).
pub fn kinetic_energy_bound(model: &rbd::Model) -> f64 {
    let speed2: f64 = model
        .joints
        .iter()
        .map(|j| {
            let v = j.limits.velocity;
            let v = if v.is_finite() && v > 0.0 {
                v
            } else {
                SPEED_WITHOUT_LIMIT
            };
            4.0 * v * v
        })
        .sum();
    let bound = 0.5 * rbd::inertia_bound(model) * speed2;
    if bound.is_finite() {
        bound
    } else {
        1e3
    }
}

fn noise(rng: &mut ChaCha8Rng, std: f64) -> f64 {
    if std > 0.0 {
        let z: f64 = StandardNormal.sample(rng);
        std * z
    } else {
        0.0
    }
}

fn ee_from_jacobian(data: &Data, pose: &rbd::Pose, v: &DVector<f64>) -> EndEffector {
    let jac = data.jacobian.as_slice();
    let mut lin = Vector3::zeros();
    let mut ang = Vector3::zeros();
    for (j, vj) in v.iter().enumerate() {
        let col = &jac[6 * j..6 * j + 6];
        lin += Vector3::new(col[0], col[1], col[2]) * *vj;
        ang += Vector3::new(col[3], col[4], col[5]) * *vj;
    }
    EndEffector {
        position: pose.translation,
        velocity: lin,
        angular_velocity: ang,
    }
}

/// The end-effector state of `frame` at (q, q̇).
pub fn end_effector(
    model: &rbd::Model,
    data: &mut Data,
    frame: usize,
    q: &DVector<f64>,
    qd: &DVector<f64>,
) -> EndEffector {
    rbd::forward_kinematics(model, data, q);
    let pose = rbd::frame_jacobian(model, data, frame, Reference::Base);
    ee_from_jacobian(data, &pose, qd)
}
