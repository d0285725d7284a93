//! Studies of the general trials of `sim` on any arm: the base is a `[trial]` section (a
//! [`sim::TrialConfig`], as `redundancy run --config` reads it), one row per trial.

use crate::pages::Pages;
use crate::{expanded, set_path, Experiment, Point};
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

/// The measure columns of a summary, units in the names (the order of [`measures`]).
const COLUMNS: [&str; 22] = [
    "task_rmse_mm",
    "task_peak_mm",
    "task_rotation_rmse_deg",
    "force_rmse_n",
    "mean_force_n",
    "joint_rmse_deg",
    "conflict_energy_j",
    "conflict_work_j",
    "peak_torque_ratio",
    "time_at_limits_s",
    "damped_steps",
    "saturated_steps",
    "fault_steps",
    "lower_excess_j",
    "lower_excess_peak_j",
    "damping_guarded_steps",
    "tank_valve_steps",
    "tank_energy_min_j",
    "kinetic_peak_first_j",
    "kinetic_peak_second_j",
    "contact_losses",
    "contact_share",
];

/// The values of [`COLUMNS`] for a summary (None where a measure does not apply).
fn measures(s: &TrialSummary) -> [(&'static str, Option<f64>); 22] {
    let m = &s.measures;
    let (e, st, c) = (m.energy.as_ref(), m.stability.as_ref(), &s.counts);
    let mm = |x: Option<f64>| x.map(|v| 1e3 * v);
    let values = [
        mm(m.task_rmse_m),
        mm(m.task_peak_m),
        m.task_rotation_rmse_rad.map(f64::to_degrees),
        m.force_rmse_n,
        m.mean_force_n,
        Some(m.joint_rmse_rad.to_degrees()),
        Some(m.conflict_energy_j),
        Some(m.conflict_work_j),
        Some(m.peak_torque_ratio),
        Some(s.counts.joint_limits.iter().fold(0.0, |a, l| a + l.time_s)),
        Some(s.counts.damped_steps as f64),
        Some(s.counts.saturated_steps as f64),
        Some(s.counts.fault_steps as f64),
        e.map(|e| e.lower_excess_j),
        e.map(|e| e.lower_excess_peak_j),
        Some(c.damping_guarded_steps as f64),
        c.tank_energy_min_j.map(|_| c.tank_valve_steps as f64),
        c.tank_energy_min_j,
        st.map(|s| s.kinetic_peak_first_j),
        st.map(|s| s.kinetic_peak_second_j),
        st.and_then(|s| s.contact_losses.map(|n| n as f64)),
        st.and_then(|s| s.contact_share),
    ];
    std::array::from_fn(|i| (COLUMNS[i], values[i]))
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
        for (path, _) in settings {
            let why = match *path {
                "replicate" => "the study's replicates set it",
                "record_every" => "a study records no series (its pages keep their own rate)",
                _ => continue,
            };
            return Err(format!("{path}: not a study path: {why}"));
        }
        // Every key of the schema, those left at their defaults too, can be set.
        let mut root = expanded::<TrialConfig>(base);
        let (controller, other): (Vec<_>, Vec<_>) = settings
            .iter()
            .partition(|(p, _)| p.starts_with("controller."));
        for (path, v) in &other {
            set_path(&mut root, path, v, sim::TrialConfig::OPTIONAL)?;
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
                set_path(&mut root, path, v, sim::TrialConfig::OPTIONAL)?;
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
        cfg.plant_params(&model)
            .map_or(true, |p| p.varies_between_trials())
    }

    fn run(
        &self,
        trials: &[Point<TrialConfig>],
        pages: Option<&Pages>,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Vec<Outcome>, String> {
        crate::run::largest_first(
            trials,
            |p| p.config.physics_steps(),
            |_, p| {
                let mut c = p.config.clone();
                if pages.is_some() {
                    c.record_every = crate::pages::record_every(c.control_dt, c.record_every);
                }
                let (o, samples) = match sim::run_trial(&c, &mut |_| {}) {
                    Ok(r) => (
                        Outcome {
                            summary: Some(r.summary),
                            error: None,
                        },
                        r.samples,
                    ),
                    Err(TrialError::Diverged {
                        reason, partial, ..
                    }) => (
                        Outcome {
                            summary: Some(partial.summary),
                            error: Some(format!("diverged: {reason}")),
                        },
                        partial.samples,
                    ),
                    Err(e) => (
                        Outcome {
                            summary: None,
                            error: Some(e.to_string()),
                        },
                        Vec::new(),
                    ),
                };
                if let (Some(pages), Some(s)) = (pages, &o.summary) {
                    page(pages, p, s, &samples)?;
                }
                tick();
                Ok(o)
            },
        )
        .into_iter()
        .collect()
    }

    fn columns(&self) -> Vec<String> {
        let mut c: Vec<String> = vec!["nullspace_dimension".into()];
        c.extend(COLUMNS.iter().map(|k| k.to_string()));
        c.push("error".into());
        c
    }

    fn rows(&self, o: &Outcome) -> Vec<Vec<String>> {
        let mut row = Vec::new();
        match &o.summary {
            Some(s) => {
                row.push(s.head.nullspace_dimension.to_string());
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
            (Some(s), None) => measures(s)
                .into_iter()
                .filter_map(|(k, v)| v.map(|x| (k.to_string(), x)))
                .collect(),
            _ => Vec::new(),
        }
    }

    fn json(&self, o: &Outcome) -> serde_json::Value {
        serde_json::json!({ "summary": o.summary, "error": o.error })
    }

    fn outcome(&self, _: &TrialConfig, json: &serde_json::Value) -> Result<Outcome, String> {
        Ok(Outcome {
            summary: serde_json::from_value(json["summary"].clone()).map_err(|e| e.to_string())?,
            error: serde_json::from_value(json["error"].clone()).map_err(|e| e.to_string())?,
        })
    }

    fn dir(&self) -> Option<&std::path::Path> {
        Some(&self.dir)
    }

    fn signed(&self) -> Vec<String> {
        vec![
            "mean_force_n".into(),
            "conflict_work_j".into(),
            "lower_excess_j".into(),
        ]
    }

    fn failed(&self, o: &Outcome) -> bool {
        o.error.is_some()
    }

    fn default_measures(&self) -> Vec<String> {
        vec!["task_rmse_mm".into(), "force_rmse_n".into()]
    }
}

/// Writes the page of trial `p` (summary `s`, its recorded `samples`).
fn page(
    pages: &Pages,
    p: &Point<TrialConfig>,
    s: &TrialSummary,
    samples: &[sim::Sample],
) -> Result<(), String> {
    let model = p.config.robot.load()?;
    let frame = model.frame_id(&s.head.frame).map_err(|e| e.to_string())?;
    let trace = replay::Trace {
        name: format!("W = {}", s.head.weighting),
        caption: replay::trial::caption(s),
        samples,
        model: &model,
        frame,
        circle: replay::trial::circle(&p.config)?,
        expected_normal_force: None,
        meshes: Some(pages.meshes.as_ref()),
    };
    pages.write(p, &[trace]).map(|_| ())
}
