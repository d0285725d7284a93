//! The results of one plant's sweep as cells of Table III, looked up by their factors. A cell
//! is missing when any of its trials failed: an analysis that needs it is then undetermined.

use crate::experiment::crank::Revolutions;
use crate::experiment::crank::{ControllerKind, Nullspace, Weighting};
use crate::experiment::sweep::Run;
use sim::PlantKind;
use std::collections::HashMap;

/// The factors of a cell.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Key {
    /// Weighting.
    pub weighting: Weighting,
    /// Nullspace dimension.
    pub nullspace: Nullspace,
    /// Controller condition.
    pub controller: ControllerKind,
    /// Constrained.
    pub constrained: bool,
}

impl Key {
    /// The key of these factors.
    pub fn new(w: Weighting, n: Nullspace, c: ControllerKind, constrained: bool) -> Self {
        Self {
            weighting: w,
            nullspace: n,
            controller: c,
            constrained,
        }
    }
}

/// What the analyses use of a cell [m unconstrained, N constrained].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Cell {
    /// RMSE of each kept revolution of the first trial (the paper's design).
    pub revolutions: Vec<f64>,
    /// Mean RMSE of each trial (the between-trial design), in repetition order.
    pub trials: Vec<f64>,
    /// Largest |Δx| or |Δf| over the first trial's kept revolutions.
    pub peak_error: f64,
    /// Smallest normal force over the first trial's kept revolutions [N].
    pub min_normal_force: f64,
}

impl Cell {
    /// The cell's mean RMSE: the mean of its trials' means.
    pub fn mean(&self) -> f64 {
        self.trials.iter().sum::<f64>() / self.trials.len().max(1) as f64
    }
}

/// One plant's cells.
#[derive(Clone, Debug, Default)]
pub struct Table {
    cells: HashMap<Key, Cell>,
}

impl Table {
    /// The plant's cells from the sweep's runs.
    pub fn new(runs: &[Run], plant: PlantKind) -> Self {
        let mut groups: HashMap<Key, Vec<&Run>> = HashMap::new();
        for r in runs.iter().filter(|r| r.condition.plant == plant) {
            let c = &r.condition;
            groups
                .entry(Key::new(
                    c.weighting,
                    c.nullspace,
                    c.controller,
                    c.constrained,
                ))
                .or_default()
                .push(r);
        }
        let mut t = Table::default();
        for (key, mut rs) in groups {
            rs.sort_by_key(|r| r.condition.replicate);
            let Some(sums) = rs
                .iter()
                .map(|r| r.summary.as_ref())
                .collect::<Option<Vec<_>>>()
            else {
                continue;
            };
            let first = sums[0];
            t.insert(
                key,
                Cell {
                    revolutions: first.crank().rmse.clone(),
                    trials: sums.iter().map(|s| s.crank().rmse_mean).collect(),
                    peak_error: first.crank().peak_error,
                    min_normal_force: first.crank().min_normal_force_n,
                },
            );
        }
        t
    }

    /// Sets a cell (synthetic tables in tests, or a subset).
    pub fn insert(&mut self, key: Key, cell: Cell) {
        self.cells.insert(key, cell);
    }

    /// Number of cells present.
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether no cell is present.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// The cell of these factors, if all its trials finished.
    pub fn cell(&self, w: Weighting, n: Nullspace, c: ControllerKind, k: bool) -> Option<&Cell> {
        self.cells.get(&Key::new(w, n, c, k))
    }

    /// Mean RMSE of a cell.
    pub fn mean(&self, w: Weighting, n: Nullspace, c: ControllerKind, k: bool) -> Option<f64> {
        self.cell(w, n, c, k).map(Cell::mean)
    }

    /// Mean RMSE(a) − RMSE(b).
    pub fn gap(
        &self,
        a: Weighting,
        b: Weighting,
        n: Nullspace,
        c: ControllerKind,
        k: bool,
    ) -> Option<f64> {
        Some(self.mean(a, n, c, k)? - self.mean(b, n, c, k)?)
    }

    /// Revolution-wise RMSE(a) − RMSE(b) of the first trials.
    pub fn diff(
        &self,
        a: Weighting,
        b: Weighting,
        n: Nullspace,
        c: ControllerKind,
        k: bool,
    ) -> Option<Vec<f64>> {
        self.pairwise(a, b, n, c, k, |x| &x.revolutions)
    }

    /// Trial-wise RMSE(a) − RMSE(b), pairing trials by repetition.
    pub fn diff_trials(
        &self,
        a: Weighting,
        b: Weighting,
        n: Nullspace,
        c: ControllerKind,
        k: bool,
    ) -> Option<Vec<f64>> {
        self.pairwise(a, b, n, c, k, |x| &x.trials)
    }

    fn pairwise(
        &self,
        a: Weighting,
        b: Weighting,
        n: Nullspace,
        c: ControllerKind,
        k: bool,
        field: fn(&Cell) -> &Vec<f64>,
    ) -> Option<Vec<f64>> {
        let (x, y) = (field(self.cell(a, n, c, k)?), field(self.cell(b, n, c, k)?));
        (x.len() == y.len()).then(|| x.iter().zip(y).map(|(p, q)| p - q).collect())
    }
}
