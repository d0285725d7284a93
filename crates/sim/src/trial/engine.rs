//! The one trial engine. A [`Stepper`] holds what runs — the controller, the robot-side
//! client and the plant with its environment — and steps them one control period at a time
//! (the controller's torque held over the plant's steps). A [`Measure`] observes every
//! control step. [`run`] drives both through a [`Protocol`] (motions, each optionally from a
//! given start at rest, the samples recorded) and returns one [`TrialResult`].

use super::{Counts, Head, Sample, TrialError, TrialResult, TrialSummary, MAX_SAMPLES};
use crate::client::Client;
use crate::environment::Reading;
use crate::simulator::{Divergence, Simulator, Snapshot};
use control::Controller;
use nalgebra::DVector;

/// The controller, the client and the plant, stepped together (preallocated: a step
/// allocates nothing).
pub struct Stepper {
    /// The controller, on the client's model of the robot.
    pub controller: Controller,
    /// The plant and its environment.
    pub sim: Simulator,
    /// The robot-side client (velocity filter, torque averaging, command delay).
    pub client: Client,
    /// The joint positions as the controller got them this step.
    pub qm: DVector<f64>,
    /// The joint velocities as the controller got them this step.
    pub qdm: DVector<f64>,
    /// The control period [s].
    pub control_dt: f64,
    /// What the steps so far counted.
    pub counts: Counts,
}

/// Where a control step is in the protocol, and what the plant looks like at it.
#[derive(Clone, Debug)]
pub struct Step {
    /// The motion (0-based).
    pub motion: usize,
    /// The control step within the motion.
    pub k: usize,
    /// Time since the motion started [s].
    pub t: f64,
    /// The plant at this step (true model): its task frame, the wrench on it, its energies.
    pub plant: Snapshot,
}

/// What a [`Measure`] shows of one step in its [`Sample`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observation {
    /// The conflict power of the step [W] (0 where the measure takes none).
    pub conflict_power_w: f64,
    /// The environment's reading as the measure's sensors saw it.
    pub reading: Option<Reading>,
}

/// What a trial measures: observed once per control step, after the command went out and
/// before the plant moves on; per trial or per window (e.g. per revolution) as it likes.
pub trait Measure {
    /// The measures in the summary.
    type Output;
    /// Observes `step`; may draw from the stepper's noise stream (sensor noise).
    fn observe(&mut self, step: &Step, stepper: &mut Stepper) -> Observation;
    /// The measures so far (also of a trial that ended early).
    fn finish(&self) -> Self::Output;
}

/// A state at rest that each motion starts from.
#[derive(Clone, Debug, PartialEq)]
pub struct Start {
    /// The plant's joint positions.
    pub q: DVector<f64>,
    /// The environment's state.
    pub s: Vec<f64>,
}

/// How a trial runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Protocol {
    /// Motions.
    pub motions: usize,
    /// Control steps per motion.
    pub steps: usize,
    /// Keep every k-th control sample (0: none).
    pub record_every: usize,
    /// Each motion starts here at rest, its clock at 0 and the controller reset; without it
    /// the single motion starts from the stepper's state as it is.
    pub start: Option<Start>,
    /// Every k-th step the controller gets a NaN joint position (0: never): its fault path.
    pub nan_state_every: usize,
    /// The share of control steps with a controller fault above which the trial fails.
    pub max_fault_share: f64,
}

impl Stepper {
    /// Controller, plant and client at control period `control_dt` (a multiple of the
    /// plant's step).
    pub fn new(controller: Controller, sim: Simulator, client: Client, control_dt: f64) -> Self {
        let n = sim.q.len();
        Self {
            controller,
            sim,
            client,
            qm: DVector::zeros(n),
            qdm: DVector::zeros(n),
            control_dt,
            counts: Counts::default(),
        }
    }

    /// Control step `k` at `t` (of `motion`, named in a fault where there are several): the
    /// joints read through the client (q₁ ← NaN if `corrupt`), the controller (a fault is
    /// counted and its safe torque sent), its command through the client to the plant (whose
    /// torque loop settles on the first command of a motion).
    pub fn control(&mut self, motion: Option<usize>, k: usize, t: f64, corrupt: bool) {
        self.sim.measure_joints(&mut self.qm, &mut self.qdm);
        self.client.velocity(k, &self.qm, &mut self.qdm);
        let sim = &mut self.sim;
        self.client
            .setpoint(k, &self.qm, &mut sim.q_setpoint, &mut sim.qd_setpoint);
        if corrupt {
            self.qm[0] = f64::NAN;
        }
        let c = &mut self.counts;
        if let Err(e) = self.controller.step(&self.qm, &self.qdm, t) {
            c.fault_steps += 1;
            c.first_fault.get_or_insert_with(|| match motion {
                Some(m) => format!("motion {m}, t = {t:.3} s: {e}"),
                None => format!("t = {t:.3} s: {e}"),
            });
        }
        c.control_steps += 1;
        let cmd = self.controller.command();
        self.client.send(k, &cmd.tau, &mut self.sim.tau_command);
        if k == 0 {
            self.sim.settle_actuators();
        }
        c.damped_steps += cmd.projector.is_damped() as usize;
        c.saturated_steps += cmd.saturated as usize;
        c.damping_guarded_steps += (cmd.damping_scale < 1.0) as usize;
        c.damping_scale_min = c.damping_scale_min.min(cmd.damping_scale);
        if let Some(e) = cmd.tank_energy {
            c.tank_valve_steps += (cmd.tank_valve < 1.0) as usize;
            c.tank_energy_min_j = Some(c.tank_energy_min_j.map_or(e, |m| m.min(e)));
        }
    }

    /// The plant one control period on.
    pub fn advance(&mut self) -> Result<(), Divergence> {
        self.sim.advance(self.control_dt)
    }

    /// The step's sample: the plant's state, the command and its parts, `obs`.
    fn sample(&mut self, step: &Step, obs: Observation) -> Sample {
        let cmd = self.controller.command();
        let rotation = control::rotation_vector(&self.sim.frame_pose().rotation);
        Sample {
            motion: step.motion,
            t: step.t,
            q: self.sim.q.iter().copied().collect(),
            qd: self.sim.qd.iter().copied().collect(),
            tau: self.sim.tau_command.iter().copied().collect(),
            tau_task: cmd.tau_task.iter().copied().collect(),
            tau_null: cmd.tau_joint_projected.iter().copied().collect(),
            damped: cmd.projector.is_damped(),
            saturated: cmd.saturated,
            position: step.plant.ee.position.into(),
            rotation: rotation.into(),
            target: cmd.target.position.into(),
            force: step.plant.wrench.force.into(),
            conflict_power_w: obs.conflict_power_w,
            reading: obs.reading,
            tank_energy_j: cmd.tank_energy,
            tank_valve: cmd.tank_valve,
        }
    }
}

/// Runs `protocol` on `stepper` under `measure`; `head` heads the summary, `progress(fraction)`
/// is called now and then.
pub fn run<M: Measure>(
    stepper: &mut Stepper,
    protocol: &Protocol,
    measure: &mut M,
    head: Head,
    progress: &mut dyn FnMut(f64),
) -> Result<TrialResult<M::Output>, TrialError<M::Output>> {
    let p = protocol;
    let total = p.motions.saturating_mul(p.steps);
    let recorded = total.checked_div(p.record_every).map_or(0, |c| c + 1);
    if recorded > MAX_SAMPLES {
        return Err(TrialError::Config(format!(
            "the trial would record {recorded} samples, more than {MAX_SAMPLES}: record less often"
        )));
    }
    let mut samples = Vec::with_capacity(recorded);
    let steps0 = stepper.sim.stats;
    stepper.sim.limits.clear();
    let mut elapsed = 0.0;
    let result = |st: &Stepper, m: &M, samples, simulated_s| TrialResult {
        summary: TrialSummary {
            head: head.clone(),
            measures: m.finish(),
            counts: Counts {
                simulated_s,
                physics_steps: st.sim.stats.steps - steps0.steps,
                rejected_steps: st.sim.stats.rejected - steps0.rejected,
                joint_limits: st.sim.limits.touched(&st.sim.plant.model),
                ..st.counts.clone()
            },
        },
        samples,
    };
    for motion in 0..p.motions {
        if let Some(start) = &p.start {
            let sim = &mut stepper.sim;
            sim.q.copy_from(&start.q);
            sim.qd.fill(0.0);
            sim.s.copy_from_slice(&start.s);
            sim.t = 0.0;
            stepper.controller.reset();
        }
        for k in 0..p.steps {
            let t = k as f64 * stepper.control_dt;
            let corrupt = p.nan_state_every > 0 && (k + 1) % p.nan_state_every == 0;
            stepper.control((p.motions > 1).then_some(motion), k, t, corrupt);
            let step = Step {
                motion,
                k,
                t,
                plant: stepper.sim.snapshot(),
            };
            let obs = measure.observe(&step, stepper);
            if p.record_every > 0 && k % p.record_every == 0 {
                samples.push(stepper.sample(&step, obs));
            }
            if let Err(reason) = stepper.advance() {
                let partial = result(stepper, measure, samples, elapsed + stepper.sim.t);
                return Err(TrialError::Diverged {
                    motion,
                    reason,
                    partial: Box::new(partial),
                });
            }
            if k % 200 == 0 {
                if crate::interrupt::requested() {
                    return Err(TrialError::Interrupted { motion, t });
                }
                progress((motion * p.steps + k) as f64 / total as f64);
            }
        }
        elapsed += stepper.sim.t;
    }
    progress(1.0);
    let done = result(stepper, measure, samples, elapsed);
    let c = &done.summary.counts;
    if c.fault_steps as f64 > p.max_fault_share * c.control_steps as f64 {
        return Err(TrialError::Faults {
            faults: c.fault_steps,
            steps: c.control_steps,
            limit_percent: p.max_fault_share * 100.0,
            first: c.first_fault.clone().unwrap_or_default(),
            partial: Box::new(done),
        });
    }
    Ok(done)
}
