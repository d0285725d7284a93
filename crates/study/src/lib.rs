//! # study — declared studies of trials
//!
//! A study file names a base configuration, fixed changes and factors by config path
//! ([`Study`]); the grid runs in parallel (or one deterministic shard of it, for a cluster),
//! and writes a tidy table with units in its column names ([`table`]), its two-way ANOVA and
//! one plot per factor and measure ([`analysis`]), on request a stability map
//! ([`stability`]) and every trial's replay page
//! with an index ([`pages`]). What a trial is comes from an
//! [`Experiment`]: [`trials::Trials`] runs the general trials of `sim` on any arm; an
//! application (a paper's experiment, say) implements its own. Also here: the statistics
//! ([`stats`]) and the figure toolkit ([`figures`]) they use.

#![warn(missing_docs)]

pub mod analysis;
pub mod figures;
pub mod fit;
pub mod grid;
pub mod pages;
pub mod run;
pub mod stability;
pub mod stats;
pub mod table;
pub mod trials;

pub use grid::{expanded, set_path, shard, text, Level, Point, Study, MAX_TRIALS};

/// What a trial of a study is: how a grid point becomes a configuration, how configurations
/// run, and what of their outcomes goes into the table.
pub trait Experiment: Sync {
    /// A trial's configuration.
    type Config: Clone + Send + Sync;
    /// A trial's outcome.
    type Outcome: Send;

    /// The study file's section holding the base configuration.
    fn section(&self) -> &'static str;
    /// The configuration of a grid point: the base, then `settings` (path, value) in order,
    /// repetition `replicate`; errors name the path.
    fn config(
        &self,
        base: &toml::Value,
        settings: &[(&str, &toml::Value)],
        replicate: u32,
    ) -> Result<Self::Config, String>;
    /// Whether repetitions of `config` can differ (false for a deterministic plant: the grid
    /// then runs only its first).
    fn varies(&self, config: &Self::Config) -> bool;
    /// Runs the trials (in parallel), outcomes in the order given; `tick` once per finished
    /// trial, from any thread. With `pages`, each trial's replay page is written there as it
    /// finishes (recorded as finely as the page needs; the outcome is the same); Err only when
    /// a page cannot be written.
    fn run(
        &self,
        trials: &[Point<Self::Config>],
        pages: Option<&pages::Pages>,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Vec<Self::Outcome>, String>;
    /// The table's measure columns, units in the names.
    fn columns(&self) -> Vec<String>;
    /// An outcome's rows of those columns, as text ("" where a measure does not apply).
    fn rows(&self, outcome: &Self::Outcome) -> Vec<Vec<String>>;
    /// An outcome's trial-level values by column name (for the ANOVA and the plots).
    fn values(&self, outcome: &Self::Outcome) -> Vec<(String, f64)>;
    /// An outcome for `study.json`: its summary and error.
    fn json(&self, outcome: &Self::Outcome) -> serde_json::Value;
    /// The outcome of the trial of `config` back from its [`json`](Self::json) (to merge
    /// shards into what one run writes); Err when the JSON does not deserialize.
    /// [`checked_outcome`] checks the rest before a merge takes it.
    fn outcome(
        &self,
        config: &Self::Config,
        json: &serde_json::Value,
    ) -> Result<Self::Outcome, String>;
    /// The directory relative paths of the study are resolved in, if any.
    fn dir(&self) -> Option<&std::path::Path> {
        None
    }
    /// The value columns that may be negative (a work, a signed mean); all others are
    /// magnitudes.
    fn signed(&self) -> Vec<String> {
        Vec::new()
    }
    /// Whether the trial failed.
    fn failed(&self, outcome: &Self::Outcome) -> bool;
    /// The measures the ANOVA takes when the file names none: the first every trial has.
    fn default_measures(&self) -> Vec<String>;
}

/// Checks a trial's JSON read back from a shard before it is merged as data: it holds a
/// summary or an error, exactly one, in this experiment's schema (written again it is what
/// was read), and every value of the outcome made from it is finite and, unless its column
/// is one of [`Experiment::signed`], non-negative (RMSEs, peaks, ratios, energies).
pub fn checked_outcome<E: Experiment>(
    experiment: &E,
    config: &E::Config,
    json: &serde_json::Value,
) -> Result<E::Outcome, String> {
    let signed = experiment.signed();
    let (summary, error) = (&json["summary"], &json["error"]);
    if summary.is_null() == error.is_null() {
        return Err(format!(
            "summary = {summary}, error = {error}: a trial has a summary or an error, exactly one"
        ));
    }
    let outcome = experiment.outcome(config, json)?;
    // Read back and written again, an outcome is what was read: no unknown or missing keys.
    if let serde_json::Value::Object(written) = experiment.json(&outcome) {
        if let Some((k, _)) = written.iter().find(|(k, v)| json[k.as_str()] != **v) {
            return Err(format!(
                "not the study's schema: {k} has keys or values this version does not write"
            ));
        }
    }
    for (name, v) in experiment.values(&outcome) {
        if !v.is_finite() || (v < 0.0 && !signed.contains(&name)) {
            return Err(format!(
                "{name} = {v}: not a value a trial gives (finite{})",
                if signed.contains(&name) {
                    ""
                } else {
                    ", non-negative"
                }
            ));
        }
    }
    Ok(outcome)
}
