//! The measures of a trial, accumulated per control step without allocating.

use super::config::EnvironmentConfig;
use super::energy::{EnergyAccount, EnergyLedger};
use super::engine::{Measure, Observation, Step, Stepper};
use super::periods::{PeriodMeasures, PeriodTally, Sensors};
use super::stability::{Stability, StabilityTally};
use crate::environment::Reading;
use control::Controller;
use nalgebra::{DVector, Vector3};
use rbd::Directions;
use serde::{Deserialize, Serialize};

/// What a trial measured after `settle` (None where it does not apply).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Measures {
    /// RMS of |x₀ − x| over the controlled translations [m].
    pub task_rmse_m: Option<f64>,
    /// Its largest value [m].
    pub task_peak_m: Option<f64>,
    /// RMS of the rotation error over the controlled rotations [rad].
    pub task_rotation_rmse_rad: Option<f64>,
    /// RMS of the force error against the series-spring expectation [N].
    pub force_rmse_n: Option<f64>,
    /// Mean magnitude of the environment's force on the arm [N].
    pub mean_force_n: Option<f64>,
    /// RMS of |q − q_rest| [rad].
    pub joint_rmse_rad: f64,
    /// ∫ |P_conf| dt [J].
    pub conflict_energy_j: f64,
    /// ∫ P_conf dt [J].
    pub conflict_work_j: f64,
    /// Control steps where P_conf was undefined (a singular task or M) and counted as 0.
    pub conflict_undefined_steps: usize,
    /// Largest |τ_j| / τ̄_j of the command.
    pub peak_torque_ratio: f64,
    /// The per-period measures, where the trial takes them (`measures.per_period`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub periods: Option<PeriodMeasures>,
    /// The energy account ([`EnergyAccount`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub energy: Option<EnergyAccount>,
    /// The stability measures ([`Stability`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stability: Option<Stability>,
}

/// What force the task spring alone would give, in series with the environment.
#[derive(Clone, Debug, PartialEq)]
pub enum ExpectedForce {
    /// No force to expect (free space, the unconstrained handle).
    None,
    /// A spring of stiffness k to `anchor`: per controlled axis i, −k k_x,i /(k + k_x,i) (x₀ − a).
    Spring {
        /// a [m].
        anchor: Vector3<f64>,
        /// Series stiffness per axis (0: uncontrolled) [N/m].
        series: Vector3<f64>,
    },
    /// A plane through `point` with normal n: k k_n /(k + k_n) max(0, (p − x₀)·n).
    Plane {
        /// p [m].
        point: Vector3<f64>,
        /// n.
        normal: Vector3<f64>,
        /// k k_n /(k + k_n) [N/m].
        series: f64,
    },
    /// The circular constraint about `center`: f_n = k_x k_c /(k_x + k_c) (r₀ − R).
    Circle {
        /// Centre [m].
        center: Vector3<f64>,
        /// R [m].
        radius: f64,
        /// k_x k_c /(k_x + k_c) [N/m].
        series: f64,
    },
}

impl ExpectedForce {
    /// The expectation for `env` and the controller's task stiffness.
    pub fn new(
        env: &EnvironmentConfig,
        controller: &Controller,
        rest: Vector3<f64>,
        center: Option<Vector3<f64>>,
    ) -> Self {
        let kx = Vector3::from_fn(|i, _| {
            if controller.task.directions.rows().any(|r| r == i) {
                controller.task.stiffness[i]
            } else {
                0.0
            }
        });
        let series = |a: f64, b: f64| if a + b > 0.0 { a * b / (a + b) } else { 0.0 };
        match env {
            EnvironmentConfig::Free {} => Self::None,
            EnvironmentConfig::Handle {
                constrained,
                params,
                ..
            } => {
                if !constrained {
                    return Self::None;
                }
                let p = params.clone().unwrap_or_else(crate::HandleParams::ideal);
                Self::Circle {
                    center: center.unwrap_or(rest),
                    radius: p.constraint_radius,
                    series: series(kx.x, p.constraint_stiffness),
                }
            }
            // A moving anchor has no quasi-static expectation: at its frequency the arm's
            // dynamics set the force.
            EnvironmentConfig::Spring { frequency_hz, .. } if *frequency_hz > 0.0 => Self::None,
            EnvironmentConfig::Spring {
                anchor, stiffness, ..
            } => Self::Spring {
                anchor: rest + Vector3::from(*anchor),
                series: kx.map(|k| series(k, *stiffness)),
            },
            EnvironmentConfig::Plane {
                offset,
                normal,
                stiffness,
                ..
            } => {
                let n = Vector3::from(*normal)
                    .try_normalize(1e-9)
                    .unwrap_or(Vector3::z());
                let kn = n.component_mul(&n).dot(&kx);
                Self::Plane {
                    point: rest + Vector3::from(*offset),
                    normal: n,
                    series: series(kn, *stiffness),
                }
            }
        }
    }

    /// The force error at target x₀, environment force `force` on the arm and (handle) the
    /// sensors' reading; None where nothing is expected.
    fn error(
        &self,
        target: &Vector3<f64>,
        force: &Vector3<f64>,
        reading: Option<&Reading>,
    ) -> Option<f64> {
        match self {
            Self::None => None,
            Self::Spring { anchor, series } => {
                let mut e2 = 0.0;
                for i in 0..3 {
                    if series[i] > 0.0 {
                        let want = -series[i] * (target[i] - anchor[i]);
                        e2 += (force[i] - want).powi(2);
                    }
                }
                Some(e2.sqrt())
            }
            Self::Plane {
                point,
                normal,
                series,
            } => {
                let want = series * (point - target).dot(normal).max(0.0);
                Some(force.dot(normal) - want)
            }
            Self::Circle {
                center,
                radius,
                series,
            } => {
                let r0 = ((target.x - center.x).powi(2) + (target.y - center.y).powi(2)).sqrt();
                let want = series * (r0 - radius);
                reading.and_then(|r| r.normal_force).map(|f| want - f)
            }
        }
    }
}

/// The measures of a trial ([`Measures`]): the task accumulator, the expected force, the
/// time after which steps count, the handle's sensors and the per-period sums if any.
pub struct TaskMeasures {
    /// The sums.
    pub accumulator: Accumulator,
    /// What the environment's force should be.
    pub expected: ExpectedForce,
    /// Steps before this time [s] are not measured.
    pub settle: f64,
    /// The sensors the environment's reading passes through (a handle's).
    pub sensors: Option<Sensors>,
    /// The per-period sums.
    pub periods: Option<PeriodTally>,
    /// The energy account.
    pub energy: EnergyLedger,
    /// The stability measures.
    pub stability: StabilityTally,
}

impl Measure for TaskMeasures {
    type Output = Measures;

    fn observe(&mut self, step: &Step, st: &mut Stepper) -> Observation {
        let truth = st.sim.env.measure(&step.plant.ee, &st.sim.s);
        let reading = match (&self.sensors, truth) {
            (Some(sensors), Some(r)) => Some(sensors.read(&r, st)),
            (_, r) => r,
        };
        if let (Some(p), Some(r)) = (&mut self.periods, &reading) {
            p.add(step.motion, step.t, r, &st.sim.q);
        }
        let conflict_power_w = self.accumulator.add(
            step.t >= self.settle,
            &mut st.controller,
            &step.plant.ee.position,
            &step.plant.wrench.force,
            reading.as_ref(),
            &self.expected,
            &st.qm,
            &st.qdm,
            &st.sim.q,
        );
        let energy = step.plant.kinetic_j + step.plant.rest_j;
        self.stability.add(step.t, step.plant.kinetic_j, &st.sim);
        self.energy.add(
            step.t >= self.settle,
            step.motion,
            energy,
            &st.sim.q,
            &st.qm,
            &st.controller,
        );
        Observation {
            conflict_power_w,
            reading,
        }
    }

    fn finish(&self) -> Measures {
        Measures {
            periods: self.periods.as_ref().map(PeriodTally::finish),
            energy: Some(self.energy.finish()),
            stability: Some(self.stability.finish()),
            ..self.accumulator.finish()
        }
    }
}

/// The trial's measures summed over the kept control steps ([`add`](Self::add) allocates
/// nothing; the conflict power comes from the controller's own step, `Controller::conflict_power`).
pub struct Accumulator {
    dt: f64,
    translation: bool,
    rotation: bool,
    kept: usize,
    task2: f64,
    task_peak: f64,
    rot2: f64,
    force2: f64,
    forced: usize,
    force_sum: f64,
    joint2: f64,
    conflict_abs: f64,
    conflict: f64,
    peak_torque: f64,
    conflict_undefined: usize,
}

impl Accumulator {
    /// For `controller`'s task at control period `dt` [s].
    pub fn new(controller: &Controller, dt: f64) -> Self {
        let dirs = controller.task.directions;
        let translation = dirs.rows().any(|r| r < 3);
        let rotation = dirs.rows().any(|r| r >= 3);
        Self {
            dt,
            translation,
            rotation,
            kept: 0,
            task2: 0.0,
            task_peak: 0.0,
            rot2: 0.0,
            force2: 0.0,
            forced: 0,
            force_sum: 0.0,
            joint2: 0.0,
            conflict_abs: 0.0,
            conflict: 0.0,
            peak_torque: 0.0,
            conflict_undefined: 0,
        }
    }

    /// Adds one control step (if `keep`): the controller after its step at the measured
    /// (q, q̇) `qm`, `qdm`, the frame's `position` and the environment's `force` on the arm, the
    /// handle's `reading` if any, and the true q; returns the step's conflict power [W].
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        keep: bool,
        controller: &mut Controller,
        position: &Vector3<f64>,
        force: &Vector3<f64>,
        reading: Option<&Reading>,
        expected: &ExpectedForce,
        qm: &DVector<f64>,
        qdm: &DVector<f64>,
        q_true: &DVector<f64>,
    ) -> f64 {
        let dirs: Directions = controller.task.directions;
        let power = self.conflict_power(controller, qm, qdm);
        if !keep {
            return power;
        }
        let cmd = controller.command();
        let target = cmd.target;
        let mut e2 = 0.0;
        let mut r2 = 0.0;
        let rot = control::rotation_vector(&(target.orientation * cmd.pose.rotation.transpose()));
        for r in dirs.rows() {
            if r < 3 {
                e2 += (target.position[r] - position[r]).powi(2);
            } else {
                r2 += rot[r - 3].powi(2);
            }
        }
        self.kept += 1;
        self.task2 += e2;
        self.task_peak = self.task_peak.max(e2.sqrt());
        self.rot2 += r2;
        if let Some(e) = expected.error(&target.position, force, reading) {
            self.force2 += e * e;
            self.forced += 1;
        }
        self.force_sum += force.norm();
        let rest = &controller.joint.rest;
        self.joint2 += (0..rest.len())
            .map(|j| (q_true[j] - rest[j]).powi(2))
            .sum::<f64>();
        self.conflict_abs += power.abs() * self.dt;
        self.conflict += power * self.dt;
        let limit = &controller.torque_limit;
        for j in 0..cmd.tau.len() {
            self.peak_torque = self.peak_torque.max(cmd.tau[j].abs() / limit[j]);
        }
        power
    }

    fn conflict_power(
        &mut self,
        controller: &mut Controller,
        qm: &DVector<f64>,
        qdm: &DVector<f64>,
    ) -> f64 {
        if qm.iter().chain(qdm.iter()).any(|x| !x.is_finite()) {
            return 0.0;
        }
        match controller.conflict_power(qdm) {
            Ok(p) if p.is_finite() => p,
            _ => {
                // A singular task: no Λ to pair with; counted as no conflict, and said.
                self.conflict_undefined += 1;
                0.0
            }
        }
    }

    /// The measures so far.
    pub fn finish(&self) -> Measures {
        let k = self.kept.max(1) as f64;
        let some = |x: f64| (self.kept > 0).then_some(x);
        Measures {
            task_rmse_m: if self.translation {
                some((self.task2 / k).sqrt())
            } else {
                None
            },
            task_peak_m: if self.translation {
                some(self.task_peak)
            } else {
                None
            },
            task_rotation_rmse_rad: if self.rotation {
                some((self.rot2 / k).sqrt())
            } else {
                None
            },
            force_rmse_n: (self.forced > 0).then(|| (self.force2 / self.forced as f64).sqrt()),
            mean_force_n: some(self.force_sum / k),
            joint_rmse_rad: (self.joint2 / k).sqrt(),
            conflict_energy_j: self.conflict_abs,
            conflict_work_j: self.conflict,
            conflict_undefined_steps: self.conflict_undefined,
            peak_torque_ratio: self.peak_torque,
            periods: None,
            energy: None,
            stability: None,
        }
    }
}
