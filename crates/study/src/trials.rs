//! Studies of the general trials of `sim` on any arm: the base is a `[trial]` section (a
//! [`sim::TrialConfig`], as `redundancy run --config` reads it), one row per trial.

use crate::{set_path, Experiment};
use rayon::prelude::*;
use sim::{TrialConfig, TrialError, TrialSummary};
use std::path::PathBuf;

/// The general trial as an experiment; paths in the study file are found relative to `dir`.
#[derive(Clone, Debug, Default)]
pub struct Trials {
    /// The study file's directory.
    pub dir: PathBuf,
}

/// One trial's outcome: its summary (also of a diverged trial, up to the divergence) and error.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The summary.
    pub summary: Option<TrialSummary>,
    /// Why it failed, if it did.
    pub error: Option<String>,
}

/// The sections a trial may leave out (their defaults are filled in when a path sets them).
const OPTIONAL: [&str; 4] = ["controller", "plant", "environment", "client"];

/// The numeric measures of a summary, by column name (units in the names).
fn measures(s: &TrialSummary) -> Vec<(&'static str, Option<f64>)> {
    let m = &s.measures;
    let mm = |x: Option<f64>| x.map(|v| 1e3 * v);
    vec![
        ("task_rmse_mm", mm(m.task_rmse_m)),
        ("task_peak_mm", mm(m.task_peak_m)),
        (
            "task_rotation_rmse_deg",
            m.task_rotation_rmse_rad.map(f64::to_degrees),
        ),
        ("force_rmse_n", m.force_rmse_n),
        ("mean_force_n", m.mean_force_n),
        ("joint_rmse_deg", Some(m.joint_rmse_rad.to_degrees())),
        ("conflict_energy_j", Some(m.conflict_energy_j)),
        ("conflict_work_j", Some(m.conflict_work_j)),
        ("peak_torque_ratio", Some(m.peak_torque_ratio)),
        ("damped_steps", Some(s.damped_steps as f64)),
        ("saturated_steps", Some(s.saturated_steps as f64)),
        ("fault_steps", Some(s.fault_steps as f64)),
    ]
}

impl Experiment for Trials {
    type Config = TrialConfig;
    type Outcome = Outcome;

    fn section(&self) -> &'static str {
        "trial"
    }

    fn config(
        &self,
        base: &toml::Value,
        settings: &[(&str, &toml::Value)],
        replicate: u32,
    ) -> Result<TrialConfig, String> {
        let mut root = base.clone();
        let (controller, other): (Vec<_>, Vec<_>) = settings
            .iter()
            .partition(|(p, _)| p.starts_with("controller."));
        for (path, v) in &other {
            set_path(&mut root, path, v, &OPTIONAL)?;
        }
        let mut cfg: TrialConfig = root
            .clone()
            .try_into()
            .map_err(|e: toml::de::Error| format!("trial: {e}"))?;
        cfg.resolve_paths(&self.dir);
        if !controller.is_empty() {
            // A path into the controller sets a key of the robot's generic one when the base
            // gives none.
            if cfg.controller.is_none() {
                let model = cfg.robot.load()?;
                cfg.controller = Some(control::ControllerConfig::generic(&model));
            }
            let mut root = toml::Value::try_from(&cfg).map_err(|e| e.to_string())?;
            for (path, v) in &controller {
                set_path(&mut root, path, v, &OPTIONAL)?;
            }
            cfg = root
                .try_into()
                .map_err(|e: toml::de::Error| format!("trial: {e}"))?;
        }
        cfg.replicate = replicate;
        cfg.record_every = 0;
        cfg.validate_timing()?;
        let model = cfg.robot.load()?;
        cfg.plant_params(&model)?;
        cfg.controller_config(&model)
            .build(&model)
            .map_err(|e| format!("controller.{e}"))?;
        Ok(cfg)
    }

    fn varies(&self, cfg: &TrialConfig) -> bool {
        let Ok(model) = cfg.robot.load() else {
            return true;
        };
        let Ok(p) = cfg.plant_params(&model) else {
            return true;
        };
        [
            p.torque_noise_std,
            p.disturbance_std,
            p.friction_trial_rel_std,
            p.torque_sensor_offset_std,
            p.position_noise_std,
            p.velocity_noise_std,
        ]
        .iter()
        .any(|x| *x > 0.0)
    }

    fn run(&self, configs: Vec<TrialConfig>, tick: &(dyn Fn() + Sync)) -> Vec<Outcome> {
        configs
            .into_par_iter()
            .map(|c| {
                let o = match sim::run_trial(&c, &mut |_| {}) {
                    Ok(r) => Outcome {
                        summary: Some(r.summary),
                        error: None,
                    },
                    Err(TrialError::Diverged { reason, partial }) => Outcome {
                        summary: Some(partial.summary),
                        error: Some(format!("diverged: {reason}")),
                    },
                    Err(e) => Outcome {
                        summary: None,
                        error: Some(e.to_string()),
                    },
                };
                tick();
                o
            })
            .collect()
    }

    fn columns(&self) -> Vec<String> {
        let empty = TrialSummary {
            model: String::new(),
            joints: Vec::new(),
            frame: String::new(),
            environment: String::new(),
            plant: String::new(),
            weighting: String::new(),
            nullspace_dimension: 0,
            measures: Default::default(),
            damped_steps: 0,
            saturated_steps: 0,
            fault_steps: 0,
            control_steps: 0,
            first_fault: None,
            simulated_s: 0.0,
        };
        let mut c: Vec<String> = vec!["nullspace_dimension".into()];
        c.extend(measures(&empty).iter().map(|(k, _)| k.to_string()));
        c.push("error".into());
        c
    }

    fn rows(&self, o: &Outcome) -> Vec<Vec<String>> {
        let mut row = Vec::new();
        match &o.summary {
            Some(s) => {
                row.push(s.nullspace_dimension.to_string());
                row.extend(
                    measures(s)
                        .into_iter()
                        .map(|(_, v)| v.map_or(String::new(), |x| x.to_string())),
                );
            }
            None => row.extend(std::iter::repeat_n(String::new(), self.columns().len() - 1)),
        }
        row.push(o.error.clone().unwrap_or_default());
        vec![row]
    }

    fn values(&self, o: &Outcome) -> Vec<(String, f64)> {
        match (&o.summary, &o.error) {
            // The step counts stay in the table; the plots and the ANOVA take the measures.
            (Some(s), None) => measures(s)
                .into_iter()
                .filter(|(k, _)| !k.ends_with("_steps"))
                .filter_map(|(k, v)| v.map(|x| (k.to_string(), x)))
                .collect(),
            _ => Vec::new(),
        }
    }

    fn json(&self, o: &Outcome) -> serde_json::Value {
        serde_json::json!({ "summary": o.summary, "error": o.error })
    }

    fn failed(&self, o: &Outcome) -> bool {
        o.error.is_some()
    }

    fn default_measures(&self) -> Vec<String> {
        vec!["task_rmse_mm".into(), "force_rmse_n".into()]
    }
}
