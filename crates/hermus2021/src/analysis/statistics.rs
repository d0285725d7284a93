//! The analyses of docs/design.md §7 (the paper's §II-E) on one plant's table, in two designs: the
//! paper's, with the revolutions of one trial as replicates, and the between-trial one, with
//! each trial's mean as the unit. A deterministic plant gets neither (see [`analyse`]).

use crate::experiment::crank::Weighting::{
    Damping as WB, Identity as WI, Mass as WM, Stiffness as WK, Zero as W0,
};
use crate::experiment::crank::{ControllerKind, Nullspace, Weighting};
use crate::experiment::sweep::{CONTROLLERS, NULLSPACES};
use crate::outputs::table::Table;
use serde::Serialize;
use study::stats::{one_sample_t, two_sample_t, two_way_anova, TTest, TwoWayAnova};

/// "constrained" or "unconstrained".
pub fn constraint_name(c: bool) -> &'static str {
    if c {
        "constrained"
    } else {
        "unconstrained"
    }
}

/// The unit of replication.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Design {
    /// The paper's: the 4 kept revolutions of one trial per cell.
    Revolutions,
    /// Trials as the unit: the mean of each repetition.
    Trials,
}

impl Design {
    /// As text.
    pub fn name(&self) -> &'static str {
        match self {
            Design::Revolutions => "revolutions",
            Design::Trials => "trials",
        }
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
    /// What was analysed.
    pub name: String,
    /// Factor A.
    pub factor_a: String,
    /// Factor B.
    pub factor_b: String,
    /// The table.
    pub table: TwoWayAnova,
}

/// Every statistic of one plant in one design.
#[derive(Clone, Debug, Serialize)]
pub struct PlantStats {
    /// The design.
    pub design: Design,
    /// The ANOVAs.
    pub anovas: Vec<NamedAnova>,
    /// The t tests.
    pub ttests: Vec<NamedTTest>,
    /// Problems (a missing cell, too few replicates).
    pub problems: Vec<String>,
}

impl PlantStats {
    /// The t test of that name.
    pub fn ttest(&self, name: &str) -> Option<&TTest> {
        self.ttests.iter().find(|t| t.name == name).map(|t| &t.test)
    }

    /// The ANOVA of that name.
    pub fn anova(&self, name: &str) -> Option<&TwoWayAnova> {
        self.anovas
            .iter()
            .find(|a| a.name == name)
            .map(|a| &a.table)
    }
}

/// Name of the 0 − I t test of a cell.
pub fn gap_test_name(k: bool, c: ControllerKind, n: Nullspace) -> String {
    format!(
        "0 − I, {}, {}, {} vs 0",
        constraint_name(k),
        c.name(),
        n.name()
    )
}

/// Name of an I − W t test of a cell.
pub fn weighting_test_name(w: Weighting, k: bool, c: ControllerKind, n: Nullspace) -> String {
    format!(
        "I − {w}, {}, {}, {} vs 0",
        constraint_name(k),
        c.name(),
        n.name()
    )
}

/// The analyses of docs/design.md §7 in a design. The caller decides whether the plant's replicates
/// vary for a physical reason; the ideal plant's do not (identical revolutions), so the
/// reproduction reports its effects against the practical thresholds instead.
pub fn analyse(t: &Table, design: Design) -> PlantStats {
    let mut out = PlantStats {
        design,
        anovas: Vec::new(),
        ttests: Vec::new(),
        problems: Vec::new(),
    };
    let diff = |a: Weighting, b: Weighting, n, c, k| match design {
        Design::Revolutions => t.diff(a, b, n, c, k),
        Design::Trials => t.diff_trials(a, b, n, c, k),
    };
    for k in [false, true] {
        let cn = constraint_name(k);
        let cells: Option<Vec<Vec<Vec<f64>>>> = NULLSPACES
            .iter()
            .map(|&n| CONTROLLERS.iter().map(|&c| diff(W0, WI, n, c, k)).collect())
            .collect();
        let Some(cells) = cells else {
            out.problems
                .push(format!("RMSE 0 − I, {cn}: a cell is missing"));
            continue;
        };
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
                        name: gap_test_name(k, c, n),
                        test,
                    }),
                    Err(e) => out.problems.push(e.to_string()),
                }
            }
        }
        for &n in &NULLSPACES {
            let cells: Option<Vec<Vec<Vec<f64>>>> = [WM, WB, WK]
                .iter()
                .map(|&w| CONTROLLERS.iter().map(|&c| diff(WI, w, n, c, k)).collect())
                .collect();
            let name = format!("RMSE I − W, {}, {cn}", n.name());
            let Some(cells) = cells else {
                out.problems.push(format!("{name}: a cell is missing"));
                continue;
            };
            match two_way_anova(&cells) {
                Ok(table) => out.anovas.push(NamedAnova {
                    name,
                    factor_a: "weighting matrix".into(),
                    factor_b: "controller".into(),
                    table,
                }),
                Err(e) => out.problems.push(format!("{name}: {e}")),
            }
            for (i, &w) in [WM, WB, WK].iter().enumerate() {
                for (j, &c) in CONTROLLERS.iter().enumerate() {
                    match one_sample_t(&cells[i][j], 0.0) {
                        Ok(test) => out.ttests.push(NamedTTest {
                            name: weighting_test_name(w, k, c, n),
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

/// The paper's F values (§III-E) for RMSE 0 − I: (constrained, effect, F).
pub const PAPER_F_GAP: [(bool, &str, f64); 6] = [
    (false, "nullspace dimension", 8148.94),
    (false, "controller", 2494.55),
    (false, "interaction", 1886.36),
    (true, "nullspace dimension", 9960.34),
    (true, "controller", 3672.30),
    (true, "interaction", 2078.45),
];

/// The within-cell standard deviation of RMSE 0 − I that the paper's F for an effect would
/// imply given *this* table's effect: σ = √(MS_effect / F_paper), MS from this table's cell
/// means with the paper's n = 4. Compare with this plant's own within-cell spread.
pub fn implied_spread(t: &Table, constrained: bool, effect: &str, f_paper: f64) -> Option<f64> {
    let m: Vec<Vec<f64>> = NULLSPACES
        .iter()
        .map(|&n| {
            CONTROLLERS
                .iter()
                .map(|&c| t.gap(W0, WI, n, c, constrained))
                .collect::<Option<Vec<f64>>>()
        })
        .collect::<Option<_>>()?;
    let (a, b, n) = (m.len(), m[0].len(), 4.0);
    let grand = m.iter().flatten().sum::<f64>() / (a * b) as f64;
    let row: Vec<f64> = m.iter().map(|r| r.iter().sum::<f64>() / b as f64).collect();
    let col: Vec<f64> = (0..b)
        .map(|j| m.iter().map(|r| r[j]).sum::<f64>() / a as f64)
        .collect();
    let (ss, df) = match effect {
        "nullspace dimension" => (
            b as f64 * n * row.iter().map(|x| (x - grand).powi(2)).sum::<f64>(),
            a - 1,
        ),
        "controller" => (
            a as f64 * n * col.iter().map(|x| (x - grand).powi(2)).sum::<f64>(),
            b - 1,
        ),
        _ => {
            let mut ss = 0.0;
            for i in 0..a {
                for j in 0..b {
                    ss += n * (m[i][j] - row[i] - col[j] + grand).powi(2);
                }
            }
            (ss, (a - 1) * (b - 1))
        }
    };
    Some((ss / df as f64 / f_paper).sqrt())
}

/// The pooled within-cell standard deviation of RMSE 0 − I in a design.
pub fn within_spread(t: &Table, constrained: bool, design: Design) -> Option<f64> {
    let mut ss = 0.0;
    let mut df = 0usize;
    for n in NULLSPACES {
        for c in CONTROLLERS {
            let d = match design {
                Design::Revolutions => t.diff(W0, WI, n, c, constrained)?,
                Design::Trials => t.diff_trials(W0, WI, n, c, constrained)?,
            };
            if d.len() < 2 {
                return None;
            }
            let m = d.iter().sum::<f64>() / d.len() as f64;
            ss += d.iter().map(|x| (x - m).powi(2)).sum::<f64>();
            df += d.len() - 1;
        }
    }
    Some((ss / df as f64).sqrt())
}
