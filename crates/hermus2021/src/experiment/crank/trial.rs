//! One trial of the crank experiment, exactly docs/design.md §6: static equilibrium with the target at
//! φ = 0, two motions of three revolutions, the first revolution of each discarded, and the
//! measures (17) and (18) per revolution.

use crate::experiment::crank::condition::Condition;
use crate::experiment::crank::config::{SensorNoise, TrialConfig};
use crate::experiment::crank::equilibrium::equilibrium;
use control::Controller;
use nalgebra::{DMatrix, DVector, Vector3};
use serde::{Deserialize, Serialize};
use sim::{Client, Head, Observation, PlanarHandle, Plant, Protocol, Reading, Simulator};
use sim::{Start, Step, Stepper};

/// What is measured: position (17) unconstrained, force (18) constrained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// Δx = 0.1 − r_n [m].
    PositionM,
    /// Δf = f_expected − f_n [N].
    ForceN,
}

/// What the crank trial measured.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CrankMeasures {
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
}

/// The outcome of a crank trial.
pub type TrialSummary = sim::TrialSummary<CrankMeasures>;
/// A crank trial's summary and samples.
pub type TrialResult = sim::TrialResult<CrankMeasures>;
/// A crank trial that could not run or finish.
pub type TrialError = sim::TrialError<CrankMeasures>;

/// The crank angle of the target at `t` into a motion of revolutions of `period` [rad].
pub fn crank_angle(t: f64, period: f64) -> f64 {
    2.0 * std::f64::consts::PI * t / period
}

/// The handle's position (x, y) relative to the centre [m] and f_n [N] in a crank sample, as
/// its sensors read them (NaN in a sample without a reading).
pub fn handle_reading(s: &sim::Sample) -> ([f64; 2], f64) {
    match s.reading {
        Some(r) => (
            [r.position.x, r.position.y],
            r.normal_force.unwrap_or(f64::NAN),
        ),
        None => ([f64::NAN; 2], f64::NAN),
    }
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
    let (noise_seed, trial_seed) = seeds(&cfg.condition);
    let plant = Plant::new(&nominal, &cfg.plant, cfg.condition.seed, trial_seed);
    let ccfg = cfg.controller_config();
    let mut controller = ccfg
        .build(&cfg.client.controller_model(&plant.nominal))
        .map_err(|e| TrialError::Config(format!("controller: {e}")))?;
    // A friction table in the controller's config is what runs; without one, the plant's
    // compensated fraction of its nominal friction.
    if controller.friction.is_none() {
        controller.friction = plant.friction_compensation();
    }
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
    let env = PlanarHandle {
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
    let measure = if cfg.condition.constrained {
        Measure::ForceN
    } else {
        Measure::PositionM
    };
    let mut tally = Tally {
        condition: cfg.condition.clone(),
        measure,
        f_expected: cfg.f_expected(),
        radius: ccfg.trajectory.radius(),
        period,
        revolutions: p.revolutions,
        discard: p.discard,
        motions: p.motions,
        sensors: cfg.handle_noise.clone(),
        squares: vec![(0.0, 0); p.revolutions * p.motions],
        peak_error: 0.0,
        normal_force_sum: 0.0,
        normal_force_min: f64::INFINITY,
        radius_sum: 0.0,
        kept: 0,
        frequencies: Frequencies::new(&controller),
    };
    let head = Head::new(&nominal, &controller, "handle", cfg.plant.kind.name());
    let client = Client::new(&cfg.client, n, cfg.plant.command_delay, p.control_dt);
    let protocol = Protocol {
        motions: p.motions,
        steps: (p.revolutions as f64 * period / p.control_dt).round() as usize,
        record_every: p.record_every,
        start: Some(Start { q: q_eq, s: s_eq }),
        nan_state_every: cfg.faults.nan_state_every,
        max_fault_share: p.max_fault_share,
    };
    let mut stepper = Stepper::new(controller, sim, client, p.control_dt);
    sim::engine::run(&mut stepper, &protocol, &mut tally, head, progress)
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

/// The measures (17) and (18) per revolution, from the handle's sensors.
struct Tally {
    condition: Condition,
    measure: Measure,
    f_expected: f64,
    radius: f64,
    period: f64,
    revolutions: usize,
    discard: usize,
    motions: usize,
    sensors: SensorNoise,
    /// (Σ err², count) per motion and revolution.
    squares: Vec<(f64, usize)>,
    peak_error: f64,
    normal_force_sum: f64,
    normal_force_min: f64,
    radius_sum: f64,
    /// Samples in the kept revolutions.
    kept: usize,
    frequencies: Frequencies,
}

impl sim::Measure for Tally {
    type Output = CrankMeasures;

    fn observe(&mut self, step: &Step, st: &mut Stepper) -> Observation {
        let sim = &mut st.sim;
        let reading = sim
            .env
            .measure(&step.ee, &sim.s)
            .expect("the handle has sensors");
        let sensors = &self.sensors;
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
        let rev = ((step.t / self.period) + 1e-9).floor() as usize;
        let err = match self.measure {
            Measure::PositionM => self.radius - r,
            Measure::ForceN => self.f_expected - f_n,
        };
        if rev < self.revolutions {
            let a = &mut self.squares[step.motion * self.revolutions + rev];
            a.0 += err * err;
            a.1 += 1;
            if rev >= self.discard {
                self.peak_error = self.peak_error.max(err.abs());
                self.normal_force_sum += f_n;
                self.normal_force_min = self.normal_force_min.min(f_n);
                self.radius_sum += r;
                self.kept += 1;
                self.frequencies.add(&sim.q);
            }
        }
        Observation {
            conflict_power_w: 0.0,
            reading: Some(Reading {
                position: Vector3::new(pos[0], pos[1], 0.0),
                force: Vector3::new(force[0], force[1], 0.0),
                normal_force: Some(f_n),
            }),
        }
    }

    fn finish(&self) -> CrankMeasures {
        let rmse: Vec<f64> = (0..self.motions)
            .flat_map(|m| (self.discard..self.revolutions).map(move |r| m * self.revolutions + r))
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
        CrankMeasures {
            condition: self.condition.clone(),
            measure: self.measure,
            rmse_mean: rmse.iter().sum::<f64>() / rmse.len().max(1) as f64,
            rmse,
            f_expected_n: self.f_expected,
            peak_error: self.peak_error,
            mean_normal_force_n: mean(self.normal_force_sum),
            min_normal_force_n: self.normal_force_min,
            mean_radius_m: mean(self.radius_sum),
            natural_frequencies_hz: self.frequencies.mean(),
        }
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
