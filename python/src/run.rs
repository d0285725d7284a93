//! Trials, studies and the reproduction: long calls, run with the GIL released on a worker
//! thread while the calling thread checks for Ctrl-C (which stops the trials, see
//! `sim::interrupt`, and raises `KeyboardInterrupt`).

use crate::controller::config_text;
use crate::convert::{json_to_py, matrix_fn};
use crate::errors::{config_error, error};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Runs `work` off the GIL on another thread; checks for signals every 20 ms. On Ctrl-C asks
/// the trials to stop, waits for them and raises `KeyboardInterrupt` (the request is withdrawn
/// before it returns, either way).
fn interruptible<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    sim::interrupt::clear();
    std::thread::scope(|s| {
        let handle = s.spawn(work);
        loop {
            if handle.is_finished() {
                let out = handle
                    .join()
                    .map_err(|_| error("RedundancyError", "the run panicked"));
                sim::interrupt::clear();
                return out;
            }
            if let Err(e) = py.check_signals() {
                sim::interrupt::request();
                py.detach(|| {
                    while !handle.is_finished() {
                        std::thread::sleep(Duration::from_millis(5));
                    }
                });
                let _ = handle.join();
                sim::interrupt::clear();
                return Err(e);
            }
            py.detach(|| std::thread::sleep(Duration::from_millis(20)));
        }
    })
}

/// What `run_trial` returns: summary, columns, the samples × columns array, error or None.
type TrialTuple<'py> = (
    Bound<'py, PyAny>,
    Vec<String>,
    Bound<'py, PyAny>,
    Option<String>,
);

/// `run_trial(config)`: the general trial of any arm (dict, TOML file or text, as `redundancy
/// run --config`). Returns (summary, columns, samples × columns array, error or None).
#[pyfunction]
pub fn run_trial<'py>(py: Python<'py>, config: &Bound<'py, PyAny>) -> PyResult<TrialTuple<'py>> {
    let (mut cfg, dir) = config_text(config, sim::TrialConfig::from_toml)?;
    if let Some(d) = &dir {
        cfg.resolve_paths(d);
    }
    let model = cfg.robot.load().map_err(config_error)?;
    let outcome = interruptible(py, || sim::run_trial(&cfg, &mut |_| {}))?;
    let (result, err) = match outcome {
        Ok(r) => (r, None),
        Err(sim::TrialError::Diverged {
            reason, partial, ..
        }) => (*partial, Some(format!("diverged: {reason}"))),
        Err(sim::TrialError::Interrupted { .. }) => {
            return Err(pyo3::exceptions::PyKeyboardInterrupt::new_err(
                "interrupted",
            ))
        }
        Err(e) => return Err(config_error(e)),
    };
    let columns = sim::series_columns(&model);
    let rows: Vec<&sim::Sample> = result.samples.iter().collect();
    let width = columns.len();
    let mut flat = Vec::with_capacity(rows.len() * width);
    for s in &rows {
        flat.extend(s.values());
    }
    let series = matrix_fn(py, rows.len(), width, |i, j| flat[i * width + j]);
    let summary =
        serde_json::to_value(&result.summary).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok((json_to_py(py, &summary)?, columns, series.into_any(), err))
}

fn study_run<'py, E: study::Experiment>(
    py: Python<'py>,
    text: &str,
    experiment: &E,
    shard: Option<(usize, usize)>,
    out: &Path,
    html: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let s = study::Study::from_toml(text, experiment).map_err(config_error)?;
    let r = interruptible(py, || {
        study::run::run(&s, experiment, shard, out, html.then_some(&[][..]), &|| {})
    })?
    .map_err(config_error)?;
    let d = PyDict::new(py);
    d.set_item("header", &r.header)?;
    d.set_item("rows", &r.rows)?;
    d.set_item("json", json_to_py(py, &r.json)?)?;
    d.set_item("trials", r.trials)?;
    d.set_item("total", r.total)?;
    d.set_item("failed", r.failed)?;
    d.set_item("wall_s", r.wall_s)?;
    d.set_item("out", out.display().to_string())?;
    Ok(d.into_any())
}

/// `run_study(study, out, shard, html)`: a study (dict, TOML file or text, as `redundancy
/// study`) into `out`; shard (i, n) runs every n-th trial from the i-th; html also writes every
/// trial's replay page and their index in `out/replays` (`study --html`).
#[pyfunction]
#[pyo3(signature = (study, out, shard = None, html = false))]
pub fn run_study<'py>(
    py: Python<'py>,
    study: &Bound<'py, PyAny>,
    out: PathBuf,
    shard: Option<(usize, usize)>,
    html: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let (text, dir) = config_text(study, |t| Ok::<_, String>(t.to_string()))?;
    let dir = dir.map(|d| {
        let d = if d.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            d
        };
        d.canonicalize().unwrap_or(d)
    });
    if is_crank(&text)? {
        study_run(
            py,
            &text,
            &hermus2021::experiment::study::Crank::default(),
            shard,
            &out,
            html,
        )
    } else {
        let dir = dir.unwrap_or_else(|| PathBuf::from("."));
        study_run(py, &text, &study::trials::Trials { dir }, shard, &out, html)
    }
}

fn is_crank(text: &str) -> PyResult<bool> {
    let table: toml::Table = toml::from_str(text).map_err(|e| config_error(e.to_string()))?;
    Ok(table.contains_key("condition"))
}

fn merge_with<E: study::Experiment>(
    text: &str,
    shards: &[PathBuf],
    out: &Path,
    e: &E,
) -> PyResult<usize> {
    let s = study::Study::from_toml(text, e).map_err(config_error)?;
    Ok(study::run::merge(&s, e, shards, out)
        .map_err(config_error)?
        .trials)
}

/// `merge_study(shards, out)`: joins shard directories into exactly what one run of the whole
/// grid writes (study.csv, study.json with the ANOVA, the figures), as `redundancy study
/// merge`; returns the number of trials.
#[pyfunction]
pub fn merge_study(shards: Vec<PathBuf>, out: PathBuf) -> PyResult<usize> {
    let first = shards
        .first()
        .ok_or_else(|| PyValueError::new_err("shards: give at least one directory"))?;
    let (text, dir) = study::run::source(first).map_err(config_error)?;
    if is_crank(&text)? {
        merge_with(
            &text,
            &shards,
            &out,
            &hermus2021::experiment::study::Crank::default(),
        )
    } else {
        let dir = dir.unwrap_or_else(|| PathBuf::from("."));
        merge_with(&text, &shards, &out, &study::trials::Trials { dir })
    }
}

/// `reproduce(...)`: the paper's reproduction into `out` (as `redundancy reproduce`; html: its
/// `--html`). Returns a dict: trials, wall_s, failed, verdicts [(plant, finding, verdict,
/// knife_edge)].
#[pyfunction]
#[pyo3(signature = (out = PathBuf::from("out"), plant = "both", replicates = 2, seed = 1, quick = false, sensitivity = false, jobs = None, html = false))]
#[allow(clippy::too_many_arguments)]
pub fn reproduce<'py>(
    py: Python<'py>,
    out: PathBuf,
    plant: &str,
    replicates: u32,
    seed: u64,
    quick: bool,
    sensitivity: bool,
    jobs: Option<usize>,
    html: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let command = format!(
        "redundancy.reproduce(out={out:?}, plant={plant:?}, replicates={replicates}, seed={seed}, quick={quick}, sensitivity={sensitivity}, html={html})"
    );
    let mut opts = hermus2021::reproduce::Options::new(
        plant,
        replicates,
        seed,
        quick,
        sensitivity,
        out,
        command,
    )
    .map_err(config_error)?;
    opts.html = html;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(match jobs {
            Some(0) => return Err(PyValueError::new_err("jobs: must be at least 1")),
            Some(j) => j,
            None => 0,
        })
        .build()
        .map_err(|e| PyValueError::new_err(format!("cannot start the worker threads: {e}")))?;
    let trials = opts.trials();
    let outcome = interruptible(py, || {
        pool.install(|| hermus2021::reproduce::reproduce(&opts, &|| {}))
    })?;
    let o = outcome.map_err(|e| error("RedundancyError", e))?;
    let d = PyDict::new(py);
    d.set_item("trials", trials)?;
    d.set_item("wall_s", o.wall_s)?;
    d.set_item("failed", o.failed)?;
    d.set_item("verdicts", o.verdicts)?;
    d.set_item("out", opts.out.display().to_string())?;
    Ok(d.into_any())
}
