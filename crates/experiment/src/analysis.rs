//! The analyses of SPEC §7 on the sweep's per-revolution RMSEs, and the verdicts on the
//! findings of SPEC §8, each by a rule stated next to it.

use crate::stats::{one_sample_t, two_sample_t, two_way_anova, TTest, TwoWayAnova};
use crate::sweep::{Run, CONTROLLERS, NULLSPACES};
use serde::Serialize;
use sim::{ControllerKind, Nullspace, PlantKind};

/// Per-revolution RMSEs of one condition, looked up by its factors.
pub struct Table<'a> {
    runs: Vec<&'a Run>,
}

/// Text names of the factors, as in the files.
pub fn nullspace_name(n: Nullspace) -> &'static str {
    match n {
        Nullspace::OneD => "1D",
        Nullspace::FourD => "4D",
    }
}

impl<'a> Table<'a> {
    /// The plant's runs of Table III (no diagnostic variants).
    pub fn new(runs: &'a [Run], plant: PlantKind) -> Self {
        Self {
            runs: runs
                .iter()
                .filter(|r| r.condition.plant == plant && r.variant.is_none())
                .collect(),
        }
    }

    /// The run of a condition.
    pub fn run(
        &self,
        w: &str,
        n: Nullspace,
        c: ControllerKind,
        constrained: bool,
    ) -> Option<&'a Run> {
        self.runs.iter().copied().find(|r| {
            let k = &r.condition;
            k.weighting == w
                && k.nullspace == n
                && k.controller == c
                && k.constrained == constrained
        })
    }

    /// Per-revolution RMSEs (empty if the trial failed).
    pub fn rmse(&self, w: &str, n: Nullspace, c: ControllerKind, constrained: bool) -> Vec<f64> {
        self.run(w, n, c, constrained)
            .and_then(|r| r.summary.as_ref())
            .map(|s| s.rmse.clone())
            .unwrap_or_default()
    }

    /// Mean RMSE (NaN if the trial failed).
    pub fn mean(&self, w: &str, n: Nullspace, c: ControllerKind, constrained: bool) -> f64 {
        let v = self.rmse(w, n, c, constrained);
        if v.is_empty() {
            f64::NAN
        } else {
            v.iter().sum::<f64>() / v.len() as f64
        }
    }

    /// Revolution-wise RMSE(a) − RMSE(b).
    pub fn diff(
        &self,
        a: &str,
        b: &str,
        n: Nullspace,
        c: ControllerKind,
        constrained: bool,
    ) -> Vec<f64> {
        let (x, y) = (
            self.rmse(a, n, c, constrained),
            self.rmse(b, n, c, constrained),
        );
        if x.len() != y.len() {
            return Vec::new();
        }
        x.iter().zip(&y).map(|(p, q)| p - q).collect()
    }
}

/// A named t test.
#[derive(Clone, Debug, Serialize)]
pub struct NamedTTest {
    /// What was tested.
    pub name: String,
    /// The result.
    pub test: TTest,
}

/// A named ANOVA.
#[derive(Clone, Debug, Serialize)]
pub struct NamedAnova {
    /// What was analysed, and its factors A and B.
    pub name: String,
    /// Factor A.
    pub factor_a: String,
    /// Factor B.
    pub factor_b: String,
    /// The table.
    pub table: TwoWayAnova,
}

/// Every statistic of one plant.
#[derive(Clone, Debug, Serialize, Default)]
pub struct PlantStats {
    /// The ANOVAs.
    pub anovas: Vec<NamedAnova>,
    /// The t tests.
    pub ttests: Vec<NamedTTest>,
    /// Problems (e.g. a failed condition leaving a cell empty).
    pub problems: Vec<String>,
}

/// "constrained" or "unconstrained".
pub fn constraint_name(c: bool) -> &'static str {
    if c {
        "constrained"
    } else {
        "unconstrained"
    }
}

/// The analyses of SPEC §7.
pub fn analyse(t: &Table) -> PlantStats {
    let mut out = PlantStats::default();
    for constrained in [false, true] {
        let cn = constraint_name(constrained);
        // RMSE 0 − I: nullspace × controller.
        let cells: Vec<Vec<Vec<f64>>> = NULLSPACES
            .iter()
            .map(|&n| {
                CONTROLLERS
                    .iter()
                    .map(|&c| t.diff("0", "I", n, c, constrained))
                    .collect()
            })
            .collect();
        match two_way_anova(&cells) {
            Ok(table) => out.anovas.push(NamedAnova {
                name: format!("RMSE 0 − I, {cn}"),
                factor_a: "nullspace dimension".into(),
                factor_b: "controller".into(),
                table,
            }),
            Err(e) => out.problems.push(format!("RMSE 0 − I, {cn}: {e}")),
        }
        for (j, &c) in CONTROLLERS.iter().enumerate() {
            match two_sample_t(&cells[0][j], &cells[1][j], false) {
                Ok(test) => out.ttests.push(NamedTTest {
                    name: format!("0 − I, {cn}, {}: 1D vs 4D (two-sample)", c.name()),
                    test,
                }),
                Err(e) => out.problems.push(e.to_string()),
            }
            for (i, &n) in NULLSPACES.iter().enumerate() {
                match one_sample_t(&cells[i][j], 0.0) {
                    Ok(test) => out.ttests.push(NamedTTest {
                        name: format!("0 − I, {cn}, {}, {} vs 0", c.name(), nullspace_name(n)),
                        test,
                    }),
                    Err(e) => out.problems.push(e.to_string()),
                }
            }
        }
        // RMSE I − W, W ∈ {M, B, K}: weighting × controller, per nullspace dimension.
        for &n in &NULLSPACES {
            let cells: Vec<Vec<Vec<f64>>> = ["M", "B", "K"]
                .iter()
                .map(|w| {
                    CONTROLLERS
                        .iter()
                        .map(|&c| t.diff("I", w, n, c, constrained))
                        .collect()
                })
                .collect();
            match two_way_anova(&cells) {
                Ok(table) => out.anovas.push(NamedAnova {
                    name: format!("RMSE I − W, {}, {cn}", nullspace_name(n)),
                    factor_a: "weighting matrix".into(),
                    factor_b: "controller".into(),
                    table,
                }),
                Err(e) => out
                    .problems
                    .push(format!("RMSE I − W, {}, {cn}: {e}", nullspace_name(n))),
            }
            for (i, w) in ["M", "B", "K"].iter().enumerate() {
                for (j, &c) in CONTROLLERS.iter().enumerate() {
                    match one_sample_t(&cells[i][j], 0.0) {
                        Ok(test) => out.ttests.push(NamedTTest {
                            name: format!(
                                "I − {w}, {cn}, {}, {} vs 0",
                                c.name(),
                                nullspace_name(n)
                            ),
                            test,
                        }),
                        Err(e) => out.problems.push(e.to_string()),
                    }
                }
            }
        }
    }
    out
}

impl PlantStats {
    /// The t test of that name.
    pub fn ttest(&self, name: &str) -> Option<&TTest> {
        self.ttests.iter().find(|t| t.name == name).map(|t| &t.test)
    }
}

/// A verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    /// Every part of the rule is met.
    Holds,
    /// Some parts are.
    Partly,
    /// None is.
    DoesNotHold,
    /// The data needed are missing (failed conditions).
    Undetermined,
}

impl Verdict {
    /// From the parts of a rule.
    pub fn from_parts(parts: &[bool]) -> Self {
        let k = parts.iter().filter(|p| **p).count();
        if parts.is_empty() {
            Verdict::Undetermined
        } else if k == parts.len() {
            Verdict::Holds
        } else if k == 0 {
            Verdict::DoesNotHold
        } else {
            Verdict::Partly
        }
    }

    /// As text.
    pub fn text(&self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Partly => "partly",
            Verdict::DoesNotHold => "does not hold",
            Verdict::Undetermined => "undetermined",
        }
    }
}

/// A finding's evaluation on one plant.
#[derive(Clone, Debug, Serialize)]
pub struct Finding {
    /// 1–8, SPEC §8.
    pub number: usize,
    /// The paper's claim.
    pub claim: String,
    /// The rule applied.
    pub rule: String,
    /// This run's numbers.
    pub numbers: String,
    /// The verdict.
    pub verdict: Verdict,
}

/// "Negligible" thresholds of the paper (finding 6): 1.5 mm, 1 N.
pub const NEGLIGIBLE_M: f64 = 1.5e-3;
/// 1 N.
pub const NEGLIGIBLE_N: f64 = 1.0;

fn negligible(constrained: bool) -> f64 {
    if constrained {
        NEGLIGIBLE_N
    } else {
        NEGLIGIBLE_M
    }
}

fn fmt(x: f64, constrained: bool) -> String {
    if constrained {
        format!("{x:.2} N")
    } else {
        format!("{:.2} mm", x * 1e3)
    }
}

/// Findings 1–6 of SPEC §8 on one plant (7 and 8 need other data; see [`practice_finding`] and
/// [`appendix_b_finding`]).
pub fn findings(t: &Table) -> Vec<Finding> {
    use ControllerKind::*;
    use Nullspace::*;
    let valid = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
    let mut out = Vec::new();

    // 1
    let mut parts = Vec::new();
    let mut nums = Vec::new();
    for c in [false, true] {
        let (s, p) = (
            t.mean("0", OneD, Standard, c),
            t.mean("I", OneD, Standard, c),
        );
        if valid(&[s, p]) {
            parts.push(s > 5.0 * p && s > 5.0 * negligible(c));
        }
        nums.push(format!(
            "{}: RMSE 0 = {}, I = {}",
            constraint_name(c),
            fmt(s, c),
            fmt(p, c)
        ));
    }
    out.push(Finding {
        number: 1,
        claim: "Standard condition, 1D nullspace: superposition gives large task conflict; projection with W = I nearly none.".into(),
        rule: "in each constraint condition RMSE(0) > 5 × RMSE(I) and RMSE(0) > 7.5 mm / 5 N (5 × the negligible threshold)".into(),
        numbers: nums.join("; "),
        verdict: Verdict::from_parts(&parts),
    });

    // 2
    let mut parts = Vec::new();
    let mut nums = Vec::new();
    for c in [false, true] {
        let (s, p) = (
            t.mean("0", FourD, Standard, c),
            t.mean("I", FourD, Standard, c),
        );
        if valid(&[s, p]) {
            parts.push(s - p < negligible(c) || s < 2.0 * p);
        }
        nums.push(format!(
            "{}: RMSE 0 = {}, I = {}",
            constraint_name(c),
            fmt(s, c),
            fmt(p, c)
        ));
    }
    out.push(Finding {
        number: 2,
        claim: "With a 4D nullspace, superposition is comparable to projection.".into(),
        rule: "standard 4D, in each constraint condition RMSE(0) − RMSE(I) < 1.5 mm / 1 N, or RMSE(0) < 2 × RMSE(I)".into(),
        numbers: nums.join("; "),
        verdict: Verdict::from_parts(&parts),
    });

    // 3
    let run = t
        .run("0", OneD, Standard, true)
        .and_then(|r| r.summary.as_ref());
    let (parts, numbers) = match run {
        Some(s) => (
            vec![s.min_normal_force_n < 0.0],
            format!(
                "min f_n = {:.2} N, mean f_n = {:.2} N (f_expected {:.2} N)",
                s.min_normal_force_n, s.mean_normal_force_n, s.f_expected_n
            ),
        ),
        None => (vec![], "condition failed".into()),
    };
    out.push(Finding {
        number: 3,
        claim: "Constrained, 1D superposition can push inward on the constraint (f_n < 0), which is destabilising.".into(),
        rule: "the minimum normal force of W = 0, 1D, standard, constrained is negative".into(),
        numbers,
        verdict: Verdict::from_parts(&parts),
    });

    // 4
    let mut parts = Vec::new();
    let mut nums = Vec::new();
    for c in [false, true] {
        for w in ["0", "I"] {
            let (f1, s1, f4) = (
                t.mean(w, OneD, Fast, c),
                t.mean(w, OneD, Standard, c),
                t.mean(w, FourD, Fast, c),
            );
            if valid(&[f1, s1, f4]) {
                if w == "I" {
                    parts.push(f1 > 2.0 * s1);
                }
                parts.push(f4 < f1);
            }
            nums.push(format!(
                "{} W={w}: 1D fast {}, 1D standard {}, 4D fast {}",
                constraint_name(c),
                fmt(f1, c),
                fmt(s1, c),
                fmt(f4, c)
            ));
        }
    }
    out.push(Finding {
        number: 4,
        claim: "Fast motion: both approaches deviate with 1D; 4D reduces the deviations.".into(),
        rule: "in each constraint condition RMSE(I, 1D, fast) > 2 × RMSE(I, 1D, standard), and RMSE(W, 4D, fast) < RMSE(W, 1D, fast) for W = 0 and I".into(),
        numbers: nums.join("; "),
        verdict: Verdict::from_parts(&parts),
    });

    // 5
    let mut parts = Vec::new();
    let mut nums = Vec::new();
    for c in [false, true] {
        let (s_low, p_low) = (t.mean("0", OneD, Low, c), t.mean("I", OneD, Low, c));
        let (s_std, p_std) = (
            t.mean("0", OneD, Standard, c),
            t.mean("I", OneD, Standard, c),
        );
        let (s4, p4) = (t.mean("0", FourD, Low, c), t.mean("I", FourD, Low, c));
        if valid(&[s_low, p_low, s_std, p_std, s4, p4]) {
            parts.push(s_low > p_low);
            parts.push(s_low - p_low < s_std - p_std);
            parts.push((s4 - p4).abs() < negligible(c));
        }
        nums.push(format!(
            "{}: 1D low 0 = {}, I = {}; 4D low 0 = {}, I = {}",
            constraint_name(c),
            fmt(s_low, c),
            fmt(p_low, c),
            fmt(s4, c),
            fmt(p4, c)
        ));
    }
    out.push(Finding {
        number: 5,
        claim: "Low stiffness: 1D superposition is still worse than projection, less so; with 4D the difference is negligible.".into(),
        rule: "in each constraint condition, low: RMSE(0, 1D) > RMSE(I, 1D), the 1D difference smaller than the standard one, and |RMSE(0, 4D) − RMSE(I, 4D)| < 1.5 mm / 1 N".into(),
        numbers: nums.join("; "),
        verdict: Verdict::from_parts(&parts),
    });

    // 6
    let mut parts = Vec::new();
    let mut worst = [0.0f64; 2];
    let mut m_gain = [f64::NEG_INFINITY; 2];
    for (ci, c) in [false, true].into_iter().enumerate() {
        for n in NULLSPACES {
            for k in CONTROLLERS {
                let i = t.mean("I", n, k, c);
                for w in ["M", "B", "K"] {
                    let x = t.mean(w, n, k, c);
                    if valid(&[i, x]) {
                        worst[ci] = worst[ci].max((x - i).abs());
                        if w == "M" && k == Fast {
                            m_gain[ci] = m_gain[ci].max(i - x);
                        }
                    }
                }
            }
        }
        parts.push(worst[ci] < negligible(c));
        parts.push(m_gain[ci] < negligible(c));
    }
    out.push(Finding {
        number: 6,
        claim: "The weighting matrices I, M, Bq, Kq differ negligibly (< 1.5 mm, < 1 N); M is not better, even fast.".into(),
        rule: "max |RMSE(W) − RMSE(I)| over W ∈ {M, B, K} and every cell < 1.5 mm / 1 N, and in the fast cells RMSE(I) − RMSE(M) < 1.5 mm / 1 N".into(),
        numbers: format!(
            "max |W − I|: unconstrained {}, constrained {}; best gain of M over I when fast: {}, {}",
            fmt(worst[0], false),
            fmt(worst[1], true),
            fmt(m_gain[0], false),
            fmt(m_gain[1], true)
        ),
        verdict: Verdict::from_parts(&parts),
    });
    out
}

/// Finding 7: projection shows measurable task conflict in practice (hardware-like plant) and
/// none in theory (ideal plant); with how much of it the free play and coupling explain.
pub fn practice_finding(runs: &[Run]) -> Option<Finding> {
    let ideal = Table::new(runs, PlantKind::Ideal);
    let hw = Table::new(runs, PlantKind::Hardware);
    let coupling = |c: bool| {
        runs.iter()
            .find(|r| {
                r.variant.as_deref() == Some("ideal-coupling") && r.condition.constrained == c
            })
            .and_then(|r| r.summary.as_ref())
            .map(|s| s.rmse_mean)
    };
    let mut parts = Vec::new();
    let mut nums = Vec::new();
    for c in [false, true] {
        let (pi, ph) = (
            ideal.mean("I", Nullspace::OneD, ControllerKind::Standard, c),
            hw.mean("I", Nullspace::OneD, ControllerKind::Standard, c),
        );
        if !(pi.is_finite() && ph.is_finite()) {
            return None;
        }
        let measurable = if c { 0.5 } else { 0.5e-3 };
        parts.push(ph > 3.0 * pi && ph > measurable);
        let explained = coupling(c).map(|x| {
            format!(
                " (with the ideal coupling {}: the free play and coupling explain {:.0} %)",
                fmt(x, c),
                100.0 * (ph - x) / (ph - pi)
            )
        });
        nums.push(format!(
            "{}: W = I, 1D, standard: ideal {}, hardware {}{}",
            constraint_name(c),
            fmt(pi, c),
            fmt(ph, c),
            explained.unwrap_or_default()
        ));
    }
    Some(Finding {
        number: 7,
        claim: "In practice (hardware-like plant) projection also shows measurable task conflict; in theory (ideal plant, quasi-static) it shows none.".into(),
        rule: "W = I, 1D, standard: hardware RMSE > 3 × ideal RMSE and > 0.5 mm / 0.5 N, in each constraint condition".into(),
        numbers: nums.join("; "),
        verdict: Verdict::from_parts(&parts),
    })
}

/// Finding 8 from the Appendix B simulation.
pub fn appendix_b_finding(rmse_0d: f64, rmse_1d: f64) -> Finding {
    Finding {
        number: 8,
        claim: "Appendix B: the x RMSE is much larger with a 0D nullspace than with 1D.".into(),
        rule: "RMSE_x(0D) > RMSE_x(1D), and RMSE_x(0D) > 3 × RMSE_x(1D)".into(),
        numbers: format!(
            "0D {:.2} mm, 1D {:.2} mm (ratio {:.2})",
            rmse_0d * 1e3,
            rmse_1d * 1e3,
            rmse_0d / rmse_1d
        ),
        verdict: Verdict::from_parts(&[rmse_0d > rmse_1d, rmse_0d > 3.0 * rmse_1d]),
    }
}
