//! The crank trial as a [`study::Experiment`]: a study file with a `[condition]` base (a
//! [`Condition`]); a `condition.` path is a factor of the condition, any other path a key of
//! the general trial it expands to ([`sim::TrialConfig`], as `run --print-config` prints it):
//! `"condition.weighting" = ["0", "I", "M"]`, `"robot.tool_length" = [0.0, 0.15]`,
//! `"condition.seed" = "1..8"`, `"environment.params.free_play" = [0.0, 0.001]`. The reproduction itself is such a study:
//! `studies/hermus2021.toml` ([`REPRODUCTION`]).
//!
//! ```toml
//! replicates = 2                  # condition.replicate = 0, 1 (one for the ideal plant)
//! anova = ["condition.weighting", "condition.controller"]
//! [condition]                     # the base condition
//! weighting = "I"
//! nullspace = "1d"
//! controller = "standard"
//! constrained = false
//! plant = "hardware"
//! seed = 1
//! [set]                           # fixed changes to the defaults, by path
//! "motions" = 1
//! [factors]                       # the grid, by path (sorted by path; the last varies fastest)
//! "condition.weighting" = ["0", "I"]
//! "condition.controller" = ["standard", "fast"]
//! ```

use crate::experiment::crank::{Condition, Measure, Revolutions, Trial};
use crate::experiment::sweep::{run_jobs, trial_config, Run, SweepConfig};
use crate::outputs::output::{measure_rows, MEASURE_COLUMNS};
use study::pages::Pages;
use study::{set_path, Experiment, Point};

/// The reproduction of the paper as a study file: every condition of Table III on both plants.
pub const REPRODUCTION: &str = include_str!("../../../../studies/hermus2021.toml");

/// The crank experiment; configurations are built as the sweep builds them (`sweep`'s
/// protocol, recording and adjustment; its plants and seed are not used: the file's are).
#[derive(Clone)]
pub struct Crank {
    /// How trials are built.
    pub sweep: SweepConfig,
}

impl Default for Crank {
    /// Trials as the sweep builds them, with no series recorded.
    fn default() -> Self {
        let mut sweep = SweepConfig::new(Vec::new(), 1);
        sweep.keep_series = false;
        Self { sweep }
    }
}

impl Experiment for Crank {
    type Config = Trial;
    type Outcome = Run;

    fn section(&self) -> &'static str {
        "condition"
    }

    /// The condition (with its factors) and its plant's defaults as the sweep builds them, then
    /// the fixed changes, then the other factors; validated.
    fn config(
        &self,
        base: &toml::Value,
        settings: &[(&str, &toml::Value)],
        replicate: u32,
    ) -> Result<Trial, String> {
        let mut cond = study::expanded::<Condition>(base);
        for (path, v) in settings {
            if let Some(p) = path.strip_prefix("condition.") {
                set_path(&mut cond, p, v, &[]).map_err(|e| format!("condition.{e}"))?;
            }
        }
        let mut condition: Condition = cond
            .try_into()
            .map_err(|e: toml::de::Error| format!("condition: {e}"))?;
        condition.replicate = replicate;
        let t = trial_config(&condition, &self.sweep);
        let mut root = toml::Value::try_from(&t.config).map_err(|e| e.to_string())?;
        for (path, v) in settings {
            if !path.starts_with("condition.") {
                set_path(&mut root, path, v, sim::TrialConfig::OPTIONAL)?;
            }
        }
        let t = Trial {
            condition: t.condition,
            config: root
                .try_into()
                .map_err(|e: toml::de::Error| e.to_string())?,
        };
        t.validate()?;
        Ok(t)
    }

    fn varies(&self, t: &Trial) -> bool {
        let sensors = t.config.environment.sensors();
        let plant = t
            .config
            .robot
            .load()
            .and_then(|m| t.config.plant_params(&m));
        plant.map_or(true, |p| p.varies_between_trials())
            || sensors.position_std > 0.0
            || sensors.force_std > 0.0
    }

    /// With `pages`: each trial's first motion on its page, recorded at the page's rate
    /// (where the figures want a series, at a rate that contains theirs, which is what they
    /// keep); the first replicate's page data stays in [`Run::replay`], to show again.
    fn run(
        &self,
        trials: &[Point<Trial>],
        pages: Option<&Pages>,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Vec<Run>, String> {
        let Some(pages) = pages else {
            let configs = trials.iter().map(|p| p.config.clone()).collect();
            return Ok(run_jobs(configs, &|_, _, _| {}, tick));
        };
        let errors = std::sync::Mutex::new(Vec::new());
        // Per trial: the figures' recording (0: none) and the page's.
        let every: Vec<(usize, usize)> = trials
            .iter()
            .map(|p| {
                let c = &p.config.config;
                (
                    c.record_every,
                    study::pages::record_every(c.control_dt, c.record_every),
                )
            })
            .collect();
        let configs = trials
            .iter()
            .zip(&every)
            .map(|(p, &(_, page))| {
                let mut c = p.config.clone();
                c.config.record_every = page;
                c
            })
            .collect();
        let runs = run_jobs(
            configs,
            &|i, config, run| {
                let p = &trials[i];
                match page(pages, p, config, run) {
                    Ok(e) => run.replay = (p.replicate == 0).then_some(e),
                    Err(e) => errors.lock().expect("no panic holds it").push(e),
                }
                let (figures, page) = every[i];
                run.series = match figures {
                    0 => Vec::new(),
                    f => run.series.iter().step_by(f / page).cloned().collect(),
                };
            },
            tick,
        );
        match errors.into_inner().expect("no panic holds it").first() {
            Some(e) => Err(e.clone()),
            None => Ok(runs),
        }
    }

    fn columns(&self) -> Vec<String> {
        MEASURE_COLUMNS.map(String::from).to_vec()
    }

    fn rows(&self, r: &Run) -> Vec<Vec<String>> {
        measure_rows(r)
    }

    /// The mean RMSE over the kept revolutions and the peak error, in mm or N.
    fn values(&self, r: &Run) -> Vec<(String, f64)> {
        let Some(s) = &r.summary else {
            return Vec::new();
        };
        let (unit, k) = match s.crank().measure {
            Measure::PositionM => ("position_mm", 1e3),
            Measure::ForceN => ("force_n", 1.0),
        };
        vec![
            (format!("rmse_{unit}"), s.crank().rmse_mean * k),
            (format!("peak_error_{unit}"), s.crank().peak_error * k),
        ]
    }

    fn json(&self, r: &Run) -> serde_json::Value {
        serde_json::json!({ "summary": r.summary, "error": r.error })
    }

    fn outcome(&self, config: &Trial, json: &serde_json::Value) -> Result<Run, String> {
        Ok(Run {
            condition: config.condition.clone(),
            summary: serde_json::from_value(json["summary"].clone()).map_err(|e| e.to_string())?,
            error: serde_json::from_value(json["error"].clone()).map_err(|e| e.to_string())?,
            series: Vec::new(),
            replay: None,
        })
    }

    fn failed(&self, r: &Run) -> bool {
        r.error.is_some()
    }

    fn default_measures(&self) -> Vec<String> {
        vec!["rmse_position_mm".into(), "rmse_force_n".into()]
    }
}

/// Writes trial `p`'s page (its configuration as run, `config`), returns its data.
fn page(
    pages: &Pages,
    p: &Point<Trial>,
    config: &Trial,
    run: &Run,
) -> Result<replay::Encoded, String> {
    let model = config.config.robot.load()?;
    let trace = crate::outputs::replays::trace(
        format!(
            "W = {} ({} plant)",
            config.condition.weighting,
            config.condition.plant.name()
        ),
        config,
        run.summary.as_ref(),
        run.error.as_deref(),
        crate::outputs::replays::first_motion(&run.series),
        &model,
    )?;
    let mut e = pages.write(p, &[trace])?;
    Ok(e.remove(0))
}
