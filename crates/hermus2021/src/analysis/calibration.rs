//! The hardware-like plant fitted to the paper's F statistics (§III-E,
//! `../shared/paper/exploiting-redundancy-hermus-2021.md`).
//!
//! Each F is an effect over the within-cell variance of one trial's four revolutions, so
//! together they constrain what the plant leaves free. The criterion (ours): least squares
//! on ln(F_sim / F_paper) over the twelve Fs the paper prints, plus, for each effect it calls
//! not significant, the one-sided ln(F_sim / F_crit) where F_sim exceeds the 5 % critical
//! value. The knobs are fitted in logarithms, within bounds, by Levenberg–Marquardt
//! ([`study::fit`]); every evaluation is a sweep of the hardware-like plant's 60 cells with
//! one trial each (the paper's design uses one trial per cell), the same seeds at every point.

use crate::analysis::findings::{self, Finding, Thresholds};
use crate::analysis::statistics::{analyse, Design, PlantStats};
use crate::experiment::crank::plant::{scale_friction, scale_inertial_errors};
use crate::experiment::crank::{plant, Trial};
use crate::experiment::sweep::{jobs, run_jobs, SetValue, SweepConfig};
use crate::outputs::table::Table;
use sim::{PlantKind, TrialConfig};
use statrs::distribution::{ContinuousCDF, FisherSnedecor};
use std::collections::HashMap;
use std::sync::Arc;

/// Which F of a two-way ANOVA.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// The first factor (nullspace dimension, or weighting matrix).
    A,
    /// The second (controller).
    B,
    /// Their interaction.
    Interaction,
}

/// What the paper says of one F.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reported {
    /// Its value.
    Value(f64),
    /// "no significant effect" (P ≥ 0.05), no value.
    NotSignificant,
}

/// One F of §III-E.
#[derive(Clone, Copy, Debug)]
pub struct PaperF {
    /// The ANOVA, as [`analyse`] names it.
    pub anova: &'static str,
    /// The effect.
    pub effect: Effect,
    /// Its degrees of freedom (effect, error).
    pub df: (usize, usize),
    /// What the paper reports.
    pub reported: Reported,
}

const fn f(anova: &'static str, effect: Effect, df: (usize, usize), r: Reported) -> PaperF {
    PaperF {
        anova,
        effect,
        df,
        reported: r,
    }
}

use Effect::{Interaction as AB, A, B};
use Reported::{NotSignificant as NS, Value as V};

/// The paper's Fs: the twelve values and the four effects it calls not significant (the
/// interactions of the two constrained weighting ANOVAs are not mentioned and not used).
pub const PAPER_F: [PaperF; 16] = [
    f("RMSE 0 − I, unconstrained", A, (1, 18), V(8148.94)),
    f("RMSE 0 − I, unconstrained", B, (2, 18), V(2494.55)),
    f("RMSE 0 − I, unconstrained", AB, (2, 18), V(1886.36)),
    f("RMSE 0 − I, constrained", A, (1, 18), V(9960.34)),
    f("RMSE 0 − I, constrained", B, (2, 18), V(3672.30)),
    f("RMSE 0 − I, constrained", AB, (2, 18), V(2078.45)),
    f("RMSE I − W, 1D, unconstrained", A, (2, 27), NS),
    f("RMSE I − W, 1D, unconstrained", B, (2, 27), V(3.31)),
    f("RMSE I − W, 1D, unconstrained", AB, (4, 27), NS),
    f("RMSE I − W, 1D, constrained", A, (2, 27), NS),
    f("RMSE I − W, 1D, constrained", B, (2, 27), NS),
    f("RMSE I − W, 4D, unconstrained", A, (2, 27), V(95.47)),
    f("RMSE I − W, 4D, unconstrained", B, (2, 27), V(98.45)),
    f("RMSE I − W, 4D, unconstrained", AB, (4, 27), V(43.77)),
    f("RMSE I − W, 4D, constrained", A, (2, 27), V(11.36)),
    f("RMSE I − W, 4D, constrained", B, (2, 27), V(9.40)),
];

/// The significance level of "significant" (the paper's P < 0.05).
pub const ALPHA: f64 = 0.05;

impl PaperF {
    /// The label of this F in tables.
    pub fn label(&self) -> String {
        let e = match self.effect {
            A if self.anova.contains("0 − I") => "nullspace dimension",
            A => "weighting matrix",
            B => "controller",
            AB => "interaction",
        };
        format!("{}: {e}, F({}, {})", self.anova, self.df.0, self.df.1)
    }

    /// The critical F at [`ALPHA`] for its degrees of freedom.
    pub fn critical(&self) -> f64 {
        FisherSnedecor::new(self.df.0 as f64, self.df.1 as f64)
            .map(|d| d.inverse_cdf(1.0 - ALPHA))
            .unwrap_or(f64::NAN)
    }

    /// Its term of the criterion at a simulated F: ln(F/F_paper), or for a "not significant"
    /// effect max(0, ln(F/F_crit)). F is floored at 1e-6 (a vanishing effect).
    pub fn residual(&self, f_sim: f64) -> f64 {
        let x = f_sim.max(1e-6).ln();
        match self.reported {
            Reported::Value(v) => x - v.ln(),
            Reported::NotSignificant => (x - self.critical().ln()).max(0.0),
        }
    }
}

/// The simulated F of each of `targets` ([`PAPER_F`]) in a plant's statistics (`None` where
/// its ANOVA is missing).
pub fn simulated(targets: &[PaperF], stats: &PlantStats) -> Vec<Option<f64>> {
    targets
        .iter()
        .map(|p| {
            let t = stats.anova(p.anova)?;
            Some(match p.effect {
                A => t.a.f,
                B => t.b.f,
                AB => t.interaction.f,
            })
        })
        .collect()
}

/// One post-hoc test of §III-E and whether the paper found it significant (P < [`ALPHA`];
/// for the weighting tests, significantly *better* than I: RMSE(I) − RMSE(W) > 0).
#[derive(Clone, Debug, PartialEq)]
pub struct PostHoc {
    /// The test, as [`analyse`] names it.
    pub test: String,
    /// The paper's finding.
    pub paper: bool,
    /// At the default plant (`None`: the test is missing).
    pub default: Option<bool>,
    /// At the fitted plant.
    pub fitted: Option<bool>,
}

/// The post-hoc tests the paper reports the outcome of: 1D vs 4D at every controller
/// unconstrained and at standard and fast (not low) constrained; and "only the unconstrained
/// fast speed B matrix condition was significantly better than the I weighting matrix" over
/// the 4D weighting tests of both constraint conditions.
pub fn post_hoc_tests() -> Vec<(String, bool)> {
    use crate::analysis::statistics::{constraint_name, weighting_test_name};
    use crate::experiment::crank::{ControllerKind::*, Nullspace, Weighting};
    let mut v = Vec::new();
    for k in [false, true] {
        for c in [Standard, Fast, Low] {
            let name = format!(
                "0 − I, {}, {}: 1D vs 4D (two-sample)",
                constraint_name(k),
                c.name()
            );
            v.push((name, !(k && c == Low)));
        }
    }
    for k in [false, true] {
        for w in [Weighting::Mass, Weighting::Damping, Weighting::Stiffness] {
            for c in [Standard, Fast, Low] {
                let better = !k && c == Fast && w == Weighting::Damping;
                v.push((weighting_test_name(w, k, c, Nullspace::FourD), better));
            }
        }
    }
    v
}

/// Whether each of `tests` came out significant in `stats` (the weighting tests: and in I − W
/// > 0).
fn significant(stats: &PlantStats, test: &str) -> Option<bool> {
    let t = stats.ttest(test)?;
    let direction = !test.starts_with("I − ") || t.mean > 0.0;
    Some(t.p < ALPHA && direction)
}

/// One free parameter of the plant, fitted as ln of its value.
#[derive(Clone, Copy, Debug)]
pub struct Knob {
    /// What it is, with its unit.
    pub name: &'static str,
    /// Its hardware-like default (the fit's start).
    pub default: f64,
    /// Bounds.
    pub lo: f64,
    /// Bounds.
    pub hi: f64,
    set: SetValue,
}

impl Knob {
    /// A knob: its name with unit, default (the fit's start), bounds, and how it sets a trial.
    pub const fn new(name: &'static str, default: f64, lo: f64, hi: f64, set: SetValue) -> Self {
        Self {
            name,
            default,
            lo,
            hi,
            set,
        }
    }
}

/// The knobs fitted: the noise that spreads the revolutions, the friction that differs
/// between weightings, and the inertial model error that separates M from I.
pub const KNOBS: [Knob; 4] = [
    Knob {
        name: "slow disturbance std [N·m]",
        default: 0.15,
        lo: 0.015,
        hi: 1.5,
        set: |c, x| plant(c).disturbance_std = x,
    },
    Knob {
        name: "torque ripple std [N·m]",
        default: 0.045,
        lo: 0.0045,
        hi: 0.45,
        set: |c, x| plant(c).torque_noise_std = x,
    },
    Knob {
        name: "friction (× default Coulomb and viscous)",
        default: 1.0,
        lo: 0.1,
        hi: 10.0,
        set: scale_friction,
    },
    Knob {
        name: "inertial model error (× default: masses 5 %, CoM 5 mm, rotor 3 %)",
        default: 1.0,
        lo: 0.1,
        hi: 8.0,
        set: scale_inertial_errors,
    },
];

/// The plant's configuration at knob values `x` (natural units).
pub fn apply(knobs: &[Knob], x: &[f64]) -> Arc<dyn Fn(&mut TrialConfig) + Send + Sync> {
    let set: Vec<(SetValue, f64)> = knobs.iter().zip(x).map(|(k, &v)| (k.set, v)).collect();
    Arc::new(move |c: &mut TrialConfig| set.iter().for_each(|(f, v)| f(c, *v)))
}

/// The simulated Fs at each point (natural units) of a batch: one hardware sweep each, one
/// trial per cell (`quick`: the shortened protocol, two revolutions per cell), all in one
/// parallel batch. Also the failed trials' descriptions.
pub fn evaluate(
    knobs: &[Knob],
    points: &[Vec<f64>],
    seed: u64,
    quick: bool,
    tick: &(dyn Fn() + Sync),
) -> Vec<(Vec<Option<f64>>, Vec<String>)> {
    let batches: Vec<Vec<Trial>> = points
        .iter()
        .map(|x| {
            jobs(&SweepConfig {
                plants: vec![PlantKind::Hardware],
                seed,
                quick,
                replicates: 1,
                keep_series: false,
                adjust: Some(apply(knobs, x)),
            })
        })
        .collect();
    let sizes: Vec<usize> = batches.iter().map(Vec::len).collect();
    let mut all =
        run_jobs(batches.into_iter().flatten().collect(), &|_, _, _| {}, tick).into_iter();
    sizes
        .into_iter()
        .map(|n| {
            let runs: Vec<_> = all.by_ref().take(n).collect();
            let failed = runs
                .iter()
                .filter_map(|r| Some(format!("{}: {}", r.condition.label(), r.error.as_ref()?)))
                .collect();
            let t = Table::new(&runs, PlantKind::Hardware);
            (
                simulated(&PAPER_F, &analyse(&t, Design::Revolutions)),
                failed,
            )
        })
        .collect()
}

/// The criterion's residuals at a point's simulated Fs (in `targets` order); `None` if one
/// is missing.
pub fn residuals(targets: &[PaperF], fs: &[Option<f64>]) -> Option<Vec<f64>> {
    targets
        .iter()
        .zip(fs)
        .map(|(p, f)| f.map(|f| p.residual(f)))
        .collect()
}

/// The fit's result.
#[derive(Clone, Debug)]
pub struct Calibration {
    /// What was fitted to ([`PAPER_F`] in the reproduction).
    pub targets: Vec<PaperF>,
    /// The knobs.
    pub knobs: Vec<Knob>,
    /// The fitted values (natural units).
    pub fitted: Vec<f64>,
    /// The standard error of each ln value (`None`: not determined by the Fs).
    pub se_log: Vec<Option<f64>>,
    /// Whether each fitted value sits at a bound.
    pub at_bound: Vec<bool>,
    /// The simulated Fs at the defaults and at the fit.
    pub f_default: Vec<Option<f64>>,
    /// The simulated Fs at the fit.
    pub f_fitted: Vec<Option<f64>>,
    /// ∂ residual / ∂ ln knob at the fit (rows in `targets` order).
    pub sensitivity: Vec<Vec<f64>>,
    /// The criterion ½ Σ r² at the defaults and at the fit.
    pub cost: (f64, f64),
    /// Sweeps run, and why the fit stopped.
    pub sweeps: usize,
    /// Why it stopped.
    pub stop: &'static str,
    /// Failed trials anywhere in the fit.
    pub failures: Vec<String>,
    /// Findings 1–7 on the hardware-like plant at the fit ([`Calibration::verdicts`]; empty
    /// until then).
    pub findings: Vec<Finding>,
    /// The paper's post-hoc tests at the default and the fitted plant (empty until
    /// [`Calibration::verdicts`]).
    pub post_hoc: Vec<PostHoc>,
}

impl Calibration {
    /// Runs the reproduction's hardware sweep (`sweep`'s seed, protocol and replicates) at the
    /// fitted plant and sets [`Self::findings`] (1–6 on it, 7 against the `ideal` table) and
    /// [`Self::post_hoc`] (against the `default` hardware table). Failed trials join
    /// [`Self::failures`].
    pub fn verdicts(
        &mut self,
        sweep: &SweepConfig,
        ideal: &Table,
        default: &Table,
        th: &Thresholds,
        tick: &(dyn Fn() + Sync),
    ) {
        let cfg = SweepConfig {
            plants: vec![PlantKind::Hardware],
            keep_series: false,
            adjust: Some(apply(&self.knobs, &self.fitted)),
            ..sweep.clone()
        };
        let runs = run_jobs(jobs(&cfg), &|_, _, _| {}, tick);
        self.failures.extend(runs.iter().filter_map(|r| {
            Some(format!(
                "at the fit: {}: {}",
                r.condition.label(),
                r.error.as_ref()?
            ))
        }));
        let t = Table::new(&runs, PlantKind::Hardware);
        let mut fs = findings::findings(&t, th);
        fs.push(findings::practice_finding(ideal, &t, th));
        self.findings = fs;
        let (d, f) = (
            analyse(default, Design::Revolutions),
            analyse(&t, Design::Revolutions),
        );
        self.post_hoc = post_hoc_tests()
            .into_iter()
            .map(|(test, paper)| PostHoc {
                default: significant(&d, &test),
                fitted: significant(&f, &test),
                test,
                paper,
            })
            .collect();
    }
}

/// A residual beyond ln 2 (a factor of two, ours) is an F the fitted plant does not reach.
pub const REACHED: f64 = std::f64::consts::LN_2;

impl PaperF {
    /// Whether a simulated F reaches the paper's: within a factor of two ([`REACHED`]) of its
    /// value, or below the critical value for an effect it calls not significant.
    pub fn reached(&self, f_sim: f64) -> bool {
        match self.reported {
            Reported::Value(_) => self.residual(f_sim).abs() <= REACHED,
            Reported::NotSignificant => f_sim < self.critical(),
        }
    }
}

/// The fit's settings in `reproduce --calibrate` (ours): 15 % difference steps in ln, at most
/// six iterations of up to four trial steps from λ = 1, stopping at a 1 % decrease — at most
/// 5 + 6 × 8 sweeps.
pub fn options() -> study::fit::Options {
    study::fit::Options {
        step: 0.15,
        max_iterations: 6,
        retries: 4,
        rel_tolerance: 1e-2,
        lambda: 1.0,
    }
}

/// Fits `knobs` from their defaults on robot `seed` ([`evaluate`] for `quick`).
pub fn calibrate(
    knobs: &[Knob],
    seed: u64,
    quick: bool,
    opts: &study::fit::Options,
    tick: &(dyn Fn() + Sync),
) -> Result<Calibration, String> {
    fit(
        knobs,
        &PAPER_F,
        &mut |xs: &[Vec<f64>]| evaluate(knobs, xs, seed, quick, tick),
        opts,
    )
}

/// What gives the simulated Fs (and the failed trials) at a batch of knob values in natural
/// units: [`evaluate`], or a synthetic plant in a test.
pub type Evaluate<'a> = dyn FnMut(&[Vec<f64>]) -> Vec<(Vec<Option<f64>>, Vec<String>)> + 'a;

/// Fits `knobs` from their defaults to `targets` ([`PAPER_F`]), each point's Fs (in `targets`
/// order) from `evaluate`, asked once per point: the plant is deterministic.
pub fn fit(
    knobs: &[Knob],
    targets: &[PaperF],
    evaluate: &mut Evaluate<'_>,
    opts: &study::fit::Options,
) -> Result<Calibration, String> {
    let mut cache: HashMap<Vec<u64>, Vec<Option<f64>>> = HashMap::new();
    let mut failures = Vec::new();
    let key = |u: &[f64]| u.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let natural = |u: &[f64]| u.iter().map(|x| x.exp()).collect::<Vec<f64>>();
    let mut sweeps = 0;
    let mut model = |batch: &[Vec<f64>]| {
        let todo: Vec<Vec<f64>> = batch
            .iter()
            .filter(|u| !cache.contains_key(&key(u)))
            .cloned()
            .collect();
        let xs: Vec<Vec<f64>> = todo.iter().map(|u| natural(u)).collect();
        sweeps += xs.len();
        for (u, (fs, failed)) in todo.iter().zip(evaluate(&xs)) {
            failures.extend(
                failed
                    .into_iter()
                    .map(|e| format!("at {:?}: {e}", natural(u))),
            );
            cache.insert(key(u), fs);
        }
        batch
            .iter()
            .map(|u| residuals(targets, &cache[&key(u)]))
            .collect()
    };
    let u0: Vec<f64> = knobs.iter().map(|k| k.default.ln()).collect();
    let lo: Vec<f64> = knobs.iter().map(|k| k.lo.ln()).collect();
    let hi: Vec<f64> = knobs.iter().map(|k| k.hi.ln()).collect();
    let fit = study::fit::levenberg_marquardt(&mut model, &u0, &lo, &hi, opts)?;
    let f_default = cache[&key(&u0)].clone();
    let f_fitted = cache[&key(&fit.u)].clone();
    let cost0 = residuals(targets, &f_default).map_or(f64::INFINITY, |r| {
        0.5 * r.iter().map(|x| x * x).sum::<f64>()
    });
    Ok(Calibration {
        targets: targets.to_vec(),
        knobs: knobs.to_vec(),
        fitted: natural(&fit.u),
        se_log: fit.se.clone(),
        at_bound: (0..knobs.len())
            .map(|j| (fit.u[j] - lo[j]).abs() < 1e-9 || (fit.u[j] - hi[j]).abs() < 1e-9)
            .collect(),
        f_default,
        f_fitted,
        sensitivity: fit
            .jacobian
            .row_iter()
            .map(|r| r.iter().copied().collect())
            .collect(),
        cost: (cost0, fit.cost),
        sweeps,
        stop: fit.stop,
        failures,
        findings: Vec::new(),
        post_hoc: Vec::new(),
    })
}

/// `calibration_parameters.csv` (each knob: default, fit, its ±1 standard error range, at a
/// bound) and `calibration_f.csv` (each F: the paper's, at the defaults, at the fit, the
/// residual, whether reached) in `dir`.
pub fn write_csv(dir: &std::path::Path, c: &Calibration) -> Result<(), String> {
    let err = |p: &std::path::Path, e: csv::Error| format!("{}: {e}", p.display());
    let path = dir.join("calibration_parameters.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| err(&path, e))?;
    let num = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x:.6e}"));
    w.write_record([
        "parameter",
        "default",
        "fitted",
        "se_ln",
        "low_1se",
        "high_1se",
        "at_bound",
    ])
    .map_err(|e| err(&path, e))?;
    for (j, k) in c.knobs.iter().enumerate() {
        let (x, se) = (c.fitted[j], c.se_log[j]);
        w.write_record([
            k.name.to_string(),
            format!("{:.6e}", k.default),
            format!("{x:.6e}"),
            num(se),
            num(se.map(|s| x * (-s).exp())),
            num(se.map(|s| x * s.exp())),
            c.at_bound[j].to_string(),
        ])
        .map_err(|e| err(&path, e))?;
    }
    w.flush().map_err(|e| format!("{}: {e}", path.display()))?;
    let path = dir.join("calibration_f.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| err(&path, e))?;
    w.write_record(["f", "paper", "default", "fitted", "residual_ln", "reached"])
        .map_err(|e| err(&path, e))?;
    for (i, p) in c.targets.iter().enumerate() {
        let paper = match p.reported {
            Reported::Value(v) => v.to_string(),
            Reported::NotSignificant => format!("not significant (< {:.2})", p.critical()),
        };
        let r = c.f_fitted[i].map(|f| p.residual(f));
        let reached = c.f_fitted[i].map(|f| p.reached(f));
        w.write_record([
            p.label(),
            paper,
            num(c.f_default[i]),
            num(c.f_fitted[i]),
            num(r),
            reached.map_or("undetermined".into(), |r| r.to_string()),
        ])
        .map_err(|e| err(&path, e))?;
    }
    w.flush().map_err(|e| format!("{}: {e}", path.display()))
}
