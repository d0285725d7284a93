//! Measures per period of a circular trajectory against the handle (`docs/design.md` §6):
//! free, the handle's distance r from the centre against the circle's radius, Δx = r₀ − r
//! (17); on the circular constraint, the normal force against the series-spring expectation,
//! Δf = f_expected − f_n (18); each as an RMSE per period, the first periods of each motion
//! left out.

use super::config::SensorNoise;
use super::engine::Stepper;
use crate::environment::Reading;
use control::Controller;
use nalgebra::{DMatrix, DVector, Vector3};
use serde::{Deserialize, Serialize};

/// What is measured: position (17) free, force (18) on the constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Δx = r₀ − r [m].
    PositionM,
    /// Δf = f_expected − f_n [N].
    ForceN,
}

/// What the per-period measures found.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PeriodMeasures {
    /// What was measured.
    pub measure: Quantity,
    /// RMSE of each kept period, in motion order [m or N].
    pub rmse: Vec<f64>,
    /// Their mean.
    pub rmse_mean: f64,
    /// f_expected = (r₀ − R) k_x k_c /(k_x + k_c) [N] on the constraint; None free (no
    /// constraint to expect a force from).
    pub f_expected_n: Option<f64>,
    /// Largest |Δx| or |Δf| over the kept periods [m or N].
    pub peak_error: f64,
    /// Mean of f_n over the kept periods [N].
    pub mean_normal_force_n: f64,
    /// Minimum of f_n over the kept periods [N] (negative: pushing inward).
    pub min_normal_force_n: f64,
    /// Mean distance of the handle from the centre over the kept periods [m].
    pub mean_radius_m: f64,
    /// Time-averaged natural frequencies of M(q)⁻¹K_q of the controller's link model (no
    /// armature) along the kept periods [Hz], ascending (`rbd::natural_frequencies`).
    pub natural_frequencies_hz: Vec<f64>,
}

/// The sensors of a handle: the reading with noise and quantisation, f_n from what they read.
#[derive(Clone, Debug, Default)]
pub struct Sensors(pub SensorNoise);

impl Sensors {
    /// The reading the sensors give of the true `reading` (noise drawn from the plant's
    /// stream): position and force in x–y, f_n = F·p / |p| (0 at the centre).
    pub fn read(&self, reading: &Reading, st: &mut Stepper) -> Reading {
        let s = &self.0;
        let sim = &mut st.sim;
        let mut pos = [0.0; 2];
        for (i, x) in [reading.position.x, reading.position.y]
            .into_iter()
            .enumerate()
        {
            pos[i] = quantise(x + sim.noise(s.position_std), s.position_quantum);
        }
        let force = [
            reading.force.x + sim.noise(s.force_std),
            reading.force.y + sim.noise(s.force_std),
        ];
        let r = (pos[0] * pos[0] + pos[1] * pos[1]).sqrt();
        let f_n = if r > 1e-12 {
            (force[0] * pos[0] + force[1] * pos[1]) / r
        } else {
            0.0
        };
        Reading {
            position: Vector3::new(pos[0], pos[1], 0.0),
            force: Vector3::new(force[0], force[1], 0.0),
            normal_force: Some(f_n),
        }
    }
}

fn quantise(x: f64, quantum: f64) -> f64 {
    if quantum > 0.0 {
        (x / quantum).round() * quantum
    } else {
        x
    }
}

/// What the per-period measures count: `motions` of `periods` periods of a circle of `radius`
/// [m] in `period` [s], measuring `measure` (against `f_expected` [N] for the force), the first
/// `discard` of each motion left out.
#[derive(Clone, Debug, PartialEq)]
pub struct PeriodWindow {
    /// What is measured.
    pub measure: Quantity,
    /// f_expected [N] (what the force is measured against).
    pub f_expected: f64,
    /// The circle's radius r₀ [m].
    pub radius: f64,
    /// Its period [s].
    pub period: f64,
    /// Periods per motion.
    pub periods: usize,
    /// Periods left out at the start of each motion.
    pub discard: usize,
    /// Motions.
    pub motions: usize,
}

/// The per-period sums.
pub struct PeriodTally {
    window: PeriodWindow,
    /// (Σ err², count) per motion and period.
    squares: Vec<(f64, usize)>,
    peak_error: f64,
    normal_force_sum: f64,
    normal_force_min: f64,
    radius_sum: f64,
    kept: usize,
    frequencies: Frequencies,
}

impl PeriodTally {
    /// The sums of `window` (preallocated), with the natural frequencies of `controller`.
    pub fn new(controller: &Controller, window: PeriodWindow) -> Self {
        Self {
            squares: vec![(0.0, 0); window.periods * window.motions],
            window,
            peak_error: 0.0,
            normal_force_sum: 0.0,
            normal_force_min: f64::INFINITY,
            radius_sum: 0.0,
            kept: 0,
            frequencies: Frequencies::new(controller),
        }
    }

    /// Adds the sensed `reading` of a step at `t` into `motion`, the true q.
    pub fn add(&mut self, motion: usize, t: f64, reading: &Reading, q: &DVector<f64>) {
        let (p, f_n) = (reading.position, reading.normal_force.unwrap_or(0.0));
        let w = &self.window;
        let r = (p.x * p.x + p.y * p.y).sqrt();
        let k = ((t / w.period) + 1e-9).floor() as usize;
        let err = match w.measure {
            Quantity::PositionM => w.radius - r,
            Quantity::ForceN => w.f_expected - f_n,
        };
        if k < w.periods {
            let a = &mut self.squares[motion * w.periods + k];
            a.0 += err * err;
            a.1 += 1;
            if k >= w.discard {
                self.peak_error = self.peak_error.max(err.abs());
                self.normal_force_sum += f_n;
                self.normal_force_min = self.normal_force_min.min(f_n);
                self.radius_sum += r;
                self.kept += 1;
                self.frequencies.add(q);
            }
        }
    }

    /// The measures so far.
    pub fn finish(&self) -> PeriodMeasures {
        let w = &self.window;
        let rmse: Vec<f64> = (0..w.motions)
            .flat_map(|m| (w.discard..w.periods).map(move |r| m * w.periods + r))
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
        PeriodMeasures {
            measure: w.measure,
            rmse_mean: rmse.iter().sum::<f64>() / rmse.len().max(1) as f64,
            rmse,
            f_expected_n: (w.measure == Quantity::ForceN).then_some(w.f_expected),
            peak_error: self.peak_error,
            mean_normal_force_n: mean(self.normal_force_sum),
            min_normal_force_n: self.normal_force_min,
            mean_radius_m: mean(self.radius_sum),
            natural_frequencies_hz: self.frequencies.mean(),
        }
    }
}

/// Running mean of the natural frequencies of M(q)⁻¹K_q on the controller's link model
/// without armature, sampled every 20 kept control steps.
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
