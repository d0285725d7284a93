//! Finding 6 against the controller's inertial model error. The paper: "W = M(q) was not
//! superior – even in the fast case", blamed on the lack of "an accurate inertial model". On
//! the hardware-like plant, each error of the model the controller holds is grown alone from
//! an otherwise exact inertial model (every other imperfection at its default), then all
//! together: at which error does M stop beating I in the fast cells?
//!
//! Each level runs the fast cells with W = I and W = M (1D and 4D, both constraint
//! conditions), the main run's replicates. With one robot seed every level draws the same
//! standard normals, so an axis scales one error pattern: a one-parameter family, not a new
//! robot per level.

use crate::analysis::findings::{self, Finding, Thresholds};
use crate::analysis::sensitivity::{self, Row};
use crate::experiment::crank::plant::scale_inertial_errors;
use crate::experiment::crank::Weighting::{Identity as WI, Mass as WM};
use crate::experiment::crank::{plant, ControllerKind, Trial};
use crate::experiment::sweep::{jobs, run_jobs, SetValue, SweepConfig, NULLSPACES};
use crate::outputs::table::Table;
use sim::{PlantKind, TrialConfig};
use std::sync::Arc;

/// The `parameter` of this sweep's rows in `sensitivity.csv` (each followed by its axis): they
/// carry finding 6's M-against-I checks only, not the whole finding.
pub const PARAMETER: &str = "inertial model error";

/// One error of the controller's inertial model, grown from zero.
#[derive(Clone, Copy, Debug)]
pub struct Axis {
    /// What is wrong in the model.
    pub name: &'static str,
    /// The errors swept (the axis's own unit, see `unit`), zero excluded: zero is the shared
    /// base level.
    pub levels: &'static [f64],
    /// The error's unit as printed.
    pub unit: &'static str,
    /// The hardware-like plant's default error on this axis, if any.
    pub default: Option<f64>,
    set: SetValue,
}

/// An exact inertial model: no mass, centre-of-mass or inertia error, the rotor inertia known
/// to the controller, the client's M unscaled. Everything else keeps its hardware default.
fn exact(c: &mut TrialConfig) {
    let mut p = plant(c);
    p.mass_rel_std = 0.0;
    p.com_std = 0.0;
    p.inertia_rel_std = 0.0;
    p.controller_knows_rotor = true;
    drop(p);
    c.client.last_inertia_scale = 1.0;
}

/// The rotor inertia the plant keeps and the controller does not know, as a fraction of the
/// reflected rotor inertia (its default 3 %: `crank::plant`).
fn unknown_rotor(c: &mut TrialConfig, f: f64) {
    let mut p = plant(c);
    p.rotor_fraction = f;
    p.controller_knows_rotor = false;
}

/// Every axis: each error alone, then the four model errors together (`s` × each one's
/// hardware default), then together with the authors' client scaling M₇₇ by 45.
pub const AXES: [Axis; 7] = [
    Axis {
        name: "link masses (relative std)",
        levels: &[0.05, 0.1, 0.2, 0.4],
        unit: "",
        default: Some(0.05),
        set: |c, x| plant(c).mass_rel_std = x,
    },
    Axis {
        name: "centres of mass (std per axis)",
        levels: &[0.005, 0.01, 0.02, 0.04],
        unit: "m",
        default: Some(0.005),
        set: |c, x| plant(c).com_std = x,
    },
    Axis {
        name: "link inertias about the CoM (relative std)",
        levels: &[0.05, 0.1, 0.2, 0.4],
        unit: "",
        default: None,
        set: |c, x| plant(c).inertia_rel_std = x,
    },
    Axis {
        name: "rotor inertia unknown to the controller (share of the reflected)",
        levels: &[0.03, 0.1, 0.3, 1.0],
        unit: "",
        default: Some(0.03),
        set: unknown_rotor,
    },
    Axis {
        name: "client: last M entry scaled by",
        levels: &[5.0, 15.0, 45.0],
        unit: "×",
        default: None,
        set: |c, x| c.client.last_inertia_scale = x,
    },
    Axis {
        name:
            "all four model errors × their defaults (masses 5 %, CoM 5 mm, inertias 5 %, rotor 3 %)",
        levels: &[1.0, 2.0, 4.0, 8.0],
        unit: "×",
        default: Some(1.0),
        set: together,
    },
    Axis {
        name: "all four × their defaults, and the client's × 45",
        levels: &[1.0, 2.0, 4.0, 8.0],
        unit: "×",
        default: Some(1.0),
        set: |c, s| {
            together(c, s);
            c.client.last_inertia_scale = 45.0;
        },
    },
];

/// The model errors × their hardware defaults, and the inertias about the CoM at 5 % × `s`
/// (their default is none).
fn together(c: &mut TrialConfig, s: f64) {
    scale_inertial_errors(c, s);
    plant(c).inertia_rel_std = 0.05 * s;
}

impl Axis {
    /// The same error at other levels (increasing, zero excluded).
    pub fn with_levels(self, levels: &'static [f64]) -> Self {
        Self { levels, ..self }
    }

    /// An error of this axis as printed.
    pub fn label(&self, x: f64) -> String {
        match self.unit {
            "" => format!("{} %", fmt(100.0 * x)),
            "m" => format!("{} mm", fmt(1e3 * x)),
            u => format!("{} {u}", fmt(x)),
        }
    }
}

/// Three significant digits, no trailing zeros.
fn fmt(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let decimals = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// One level of the sweep: the M-beats-I gain in each constraint condition.
#[derive(Clone, Debug)]
pub struct Point {
    /// The axis (an index into the sweep's axes); `None` for the exact model, the shared base.
    pub axis: Option<usize>,
    /// The error on that axis (0 for the base).
    pub error: f64,
    /// [`findings::m_gain`] unconstrained [m] and constrained [N]; `None` where a cell
    /// failed.
    pub gain: [Option<f64>; 2],
    /// The standard error of each gain from its first trial's revolution-wise differences
    /// (in the nullspace that gives the gain): the noise a crossing is read through.
    pub se: [Option<f64>; 2],
    /// Trials of this level that failed.
    pub failed: usize,
}

/// Where the M-beats-I gain of one axis falls below a threshold.
#[derive(Clone, Debug, PartialEq)]
pub enum Crossing {
    /// Already below at the exact model: M does not beat I by this much at any error.
    Never,
    /// Between two levels, linearly interpolated [the axis's unit].
    At(f64),
    /// Still above at the largest error swept.
    Beyond(f64),
    /// A level on the way failed or lacks a cell.
    Undetermined,
}

/// Where the gains of `points` (the base first, then one axis's levels in increasing error)
/// first fall below `threshold`.
pub fn crossing(points: &[(f64, Option<f64>)], threshold: f64) -> Crossing {
    let mut prev: Option<(f64, f64)> = None;
    for &(x, g) in points {
        let Some(g) = g else {
            return Crossing::Undetermined;
        };
        if g < threshold {
            return match prev {
                None => Crossing::Never,
                Some((x0, g0)) => Crossing::At(x0 + (x - x0) * (g0 - threshold) / (g0 - g)),
            };
        }
        prev = Some((x, g));
    }
    prev.map_or(Crossing::Undetermined, |(x, _)| Crossing::Beyond(x))
}

/// The sweep's results.
#[derive(Clone, Debug)]
pub struct InertialSweep {
    /// The axes swept.
    pub axes: Vec<Axis>,
    /// The base level, then every axis's levels in order.
    pub points: Vec<Point>,
    /// Every failed trial: its level, cell and error.
    pub failures: Vec<String>,
}

/// The trials of one level: the fast cells with W = I and W = M.
fn level_jobs(base: &SweepConfig, set: Option<(SetValue, f64)>) -> Vec<Trial> {
    let cfg = SweepConfig {
        adjust: Some(Arc::new(move |c: &mut TrialConfig| {
            exact(c);
            if let Some((f, x)) = set {
                f(c, x);
            }
        })),
        ..base.clone()
    };
    jobs(&cfg)
        .into_iter()
        .filter(|t| {
            let c = &t.condition;
            c.controller == ControllerKind::Fast && (c.weighting == WI || c.weighting == WM)
        })
        .collect()
}

impl InertialSweep {
    /// Runs the base level and every level of `axes` ([`AXES`] in the reproduction) on the
    /// hardware-like plant of robot `seed` with `replicates` trials per cell, all in one
    /// parallel batch.
    pub fn run(
        axes: &[Axis],
        seed: u64,
        quick: bool,
        replicates: u32,
        tick: &(dyn Fn() + Sync),
    ) -> Self {
        let base = SweepConfig {
            plants: vec![PlantKind::Hardware],
            seed,
            quick,
            replicates,
            keep_series: false,
            adjust: None,
        };
        let mut levels: Vec<(Option<usize>, f64)> = vec![(None, 0.0)];
        for (i, a) in axes.iter().enumerate() {
            levels.extend(a.levels.iter().map(|&x| (Some(i), x)));
        }
        let batches: Vec<Vec<Trial>> = levels
            .iter()
            .map(|&(a, x)| level_jobs(&base, a.map(|a| (axes[a].set, x))))
            .collect();
        let sizes: Vec<usize> = batches.iter().map(Vec::len).collect();
        let mut all =
            run_jobs(batches.into_iter().flatten().collect(), &|_, _, _| {}, tick).into_iter();
        let (mut points, mut failures) = (Vec::new(), Vec::new());
        for (&(axis, error), size) in levels.iter().zip(sizes) {
            let runs: Vec<_> = all.by_ref().take(size).collect();
            let name = axis.map_or("exact inertial model".to_string(), |a| {
                format!("{} = {}", axes[a].name, axes[a].label(error))
            });
            for r in runs.iter().filter(|r| r.error.is_some()) {
                failures.push(format!(
                    "{name}: {}: {}",
                    r.condition.label(),
                    r.error.as_deref().unwrap_or_default()
                ));
            }
            let t = Table::new(&runs, PlantKind::Hardware);
            points.push(Point {
                axis,
                error,
                gain: [findings::m_gain(&t, false), findings::m_gain(&t, true)],
                se: [gain_se(&t, false), gain_se(&t, true)],
                failed: runs.iter().filter(|r| r.error.is_some()).count(),
            });
        }
        Self {
            axes: axes.to_vec(),
            points,
            failures,
        }
    }

    /// The base level and axis `a`'s levels, as (error, gain) in increasing error.
    pub fn series(&self, a: usize, constrained: bool) -> Vec<(f64, Option<f64>)> {
        let k = usize::from(constrained);
        self.points
            .iter()
            .filter(|p| p.axis.is_none() || p.axis == Some(a))
            .map(|p| (p.error, p.gain[k]))
            .collect()
    }

    /// Where M stops beating I on axis `a`: the gain below the resolution (ours: "not
    /// superior"), and below zero (I at least as good).
    pub fn crossings(&self, a: usize, constrained: bool, th: &Thresholds) -> [Crossing; 2] {
        let s = self.series(a, constrained);
        [crossing(&s, resolution(th, constrained)), crossing(&s, 0.0)]
    }

    /// Whether axis `a`'s gains are all within two standard errors of `threshold`: its
    /// crossing is then read through the noise, not the error.
    pub fn within_noise(&self, a: usize, constrained: bool, threshold: f64) -> bool {
        let k = usize::from(constrained);
        self.points
            .iter()
            .filter(|p| p.axis.is_none() || p.axis == Some(a))
            .all(|p| match (p.gain[k], p.se[k]) {
                (Some(g), Some(e)) => (g - threshold).abs() < 2.0 * e,
                _ => false,
            })
    }

    /// Finding 6's M-against-I checks at each level, as rows of `sensitivity.csv`.
    pub fn rows(&self, th: &Thresholds) -> Vec<Row> {
        self.points
            .iter()
            .flat_map(|p| {
                let (parameter, value) = match p.axis {
                    None => (PARAMETER.to_string(), "none".to_string()),
                    Some(a) => (
                        format!("{PARAMETER}: {}", self.axes[a].name),
                        self.axes[a].label(p.error),
                    ),
                };
                let f = gain_finding(p, th);
                sensitivity::rows(&parameter, &value, PlantKind::Hardware.name(), &[f])
                    .into_iter()
                    .map(move |mut r| {
                        r.failed_trials = p.failed;
                        r
                    })
            })
            .collect()
    }
}

/// The standard error of [`findings::m_gain`]: sd / √n of the first trial's revolution-wise
/// RMSE(I) − RMSE(M) in the nullspace whose mean gap is the gain; `None` below two
/// revolutions.
fn gain_se(t: &Table, k: bool) -> Option<f64> {
    let n = NULLSPACES.into_iter().max_by(|&a, &b| {
        let g = |n| {
            t.gap(WI, WM, n, ControllerKind::Fast, k)
                .unwrap_or(f64::NEG_INFINITY)
        };
        g(a).total_cmp(&g(b))
    })?;
    let d = t.diff(WI, WM, n, ControllerKind::Fast, k)?;
    (d.len() >= 2).then(|| (study::stats::mean_var(&d).1 / d.len() as f64).sqrt())
}

/// The measurement's resolution (ours) in a constraint condition [m or N].
pub fn resolution(th: &Thresholds, constrained: bool) -> f64 {
    if constrained {
        th.resolution_n
    } else {
        th.resolution_m
    }
}

/// Finding 6 restricted to its M-against-I checks (only the fast cells are run).
fn gain_finding(p: &Point, th: &Thresholds) -> Finding {
    let checks = [false, true]
        .map(|k| findings::m_gain_check(p.gain[usize::from(k)], th, k))
        .to_vec();
    Finding::new(
        6,
        "W = M is not better than W = I in the fast cells, at this inertial model error.",
        vec!["one notable observation was that using the mass matrix, W = M(q), was not superior – even in the fast case."],
        "in each constraint condition M beats I by less than 0.1 mm / 0.1 N in the fast cells (ours: 'not superior')",
        checks,
    )
}
