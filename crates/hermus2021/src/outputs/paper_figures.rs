//! The paper's Figs. 3–9 from the sweep, numbered and titled as the paper's: Fig. 3 standard
//! unconstrained, Fig. 4 standard constrained, Fig. 5 fast, Fig. 6 low stiffness, Fig. 7 RMSE
//! 0 − I, Fig. 8 RMSE I − W, Fig. 9 Appendix B.

use crate::analysis::appendix_b::PlanarRun;
use crate::analysis::statistics::{
    constraint_name, gap_test_name, weighting_test_name, PlantStats,
};
use crate::experiment::crank::Revolutions;
use crate::experiment::crank::Weighting::{
    Damping as WB, Identity as WI, Mass as WM, Stiffness as WK, Zero as W0,
};
use crate::experiment::crank::{ControllerKind, Nullspace};
use crate::experiment::sweep::{Run, CONTROLLERS, NULLSPACES, WEIGHTINGS};
use crate::outputs::table::Table;
use sim::PlantKind;
use std::path::Path;
use study::figures::{self, Bar, BarPanel, Group, Line, LinePanel, Panel};
use study::stats::stars;

/// (file stem without the plant, the paper's figure, what it shows).
pub const FIGURES: [(&str, &str, &str); 7] = [
    (
        "fig3_standard_unconstrained",
        "Fig. 3",
        "standard condition, unconstrained: handle paths (1D, 4D) and position RMSE",
    ),
    (
        "fig4_standard_constrained",
        "Fig. 4",
        "standard condition, constrained: handle paths, normal force and force RMSE",
    ),
    (
        "fig5_fast",
        "Fig. 5",
        "fast motion: paths (unconstrained), normal force (constrained), RMSE",
    ),
    (
        "fig6_low_stiffness",
        "Fig. 6",
        "low stiffness: paths (unconstrained), normal force (constrained), RMSE",
    ),
    (
        "fig7_rmse_0_minus_I",
        "Fig. 7",
        "RMSE 0 − I by controller and nullspace dimension",
    ),
    (
        "fig8_rmse_I_minus_W",
        "Fig. 8",
        "RMSE I − W for W = M, B, K",
    ),
    (
        "fig9_planar_3r",
        "Fig. 9",
        "Appendix B: planar 3R, 0D vs 1D nullspace (plant-independent)",
    ),
];

fn scale(constrained: bool) -> (f64, &'static str) {
    if constrained {
        (1.0, "N")
    } else {
        (1e3, "mm")
    }
}

fn sd(v: &[f64]) -> f64 {
    if v.len() < 2 {
        return 0.0;
    }
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

struct Source<'a> {
    runs: &'a [Run],
    table: &'a Table,
    plant: PlantKind,
    stats: Option<&'a PlantStats>,
}

impl Source<'_> {
    fn run(
        &self,
        w: crate::experiment::crank::Weighting,
        n: Nullspace,
        c: ControllerKind,
        k: bool,
    ) -> Option<&Run> {
        self.runs.iter().find(|r| {
            let x = &r.condition;
            x.plant == self.plant
                && x.replicate == 0
                && x.weighting == w
                && x.nullspace == n
                && x.controller == c
                && x.constrained == k
        })
    }

    fn paths(&self, n: Nullspace, c: ControllerKind, k: bool) -> Panel {
        let mut lines = vec![Line {
            label: "zero-force path r = 0.1 m".into(),
            points: figures::circle(0.1),
            color: 0,
            dashed: true,
        }];
        if k {
            lines.push(Line {
                label: "constraint r = 0.08 m".into(),
                points: figures::circle(0.08),
                color: 5,
                dashed: true,
            });
        }
        for (w, color) in [(W0, 1), (WI, 2)] {
            if let Some(r) = self.run(w, n, c, k) {
                let label = if w == W0 { "W⁻¹ = 0" } else { "W = I" };
                lines.push(Line {
                    label: label.into(),
                    points: r
                        .series
                        .iter()
                        .map(|s| {
                            let ([x, y], _) = crate::experiment::crank::handle_reading(s);
                            (x, y)
                        })
                        .collect(),
                    color,
                    dashed: false,
                });
            }
        }
        Panel::Lines(LinePanel {
            title: format!(
                "{} nullspace, {}: handle path",
                n.name(),
                constraint_name(k)
            ),
            x_label: "x [m]".into(),
            y_label: "y [m]".into(),
            lines,
            equal: true,
        })
    }

    fn normal_force(&self, n: Nullspace, c: ControllerKind) -> Panel {
        let mut lines = Vec::new();
        let mut fe = f64::NAN;
        for (w, color) in [(W0, 1), (WI, 2)] {
            if let Some(r) = self.run(w, n, c, true) {
                fe = r
                    .summary
                    .as_ref()
                    .and_then(|s| s.crank().f_expected_n)
                    .unwrap_or(fe);
                let label = if w == W0 { "W⁻¹ = 0" } else { "W = I" };
                lines.push(Line {
                    label: label.into(),
                    points: r
                        .series
                        .iter()
                        .map(|s| {
                            let phi = crate::experiment::crank::crank_angle(s.t, c.period());
                            (
                                phi.to_degrees(),
                                crate::experiment::crank::handle_reading(s).1,
                            )
                        })
                        .collect(),
                    color,
                    dashed: false,
                });
            }
        }
        let end = lines
            .iter()
            .flat_map(|l| l.points.iter().map(|p| p.0))
            .fold(0.0, f64::max);
        lines.push(Line {
            label: format!("f_expected = {fe:.2} N"),
            points: (0..=60).map(|i| (end * i as f64 / 60.0, fe)).collect(),
            color: 0,
            dashed: true,
        });
        Panel::Lines(LinePanel {
            title: format!(
                "{} nullspace, constrained: normal force (first motion)",
                n.name()
            ),
            x_label: "crank angle φ [deg]".into(),
            y_label: "normal force f_n [N]".into(),
            lines,
            equal: false,
        })
    }

    fn rmse(&self, c: ControllerKind, k: bool) -> Panel {
        let (s, unit) = scale(k);
        let groups = NULLSPACES
            .iter()
            .map(|&n| Group {
                label: format!("{} nullspace", n.name()),
                bars: WEIGHTINGS
                    .iter()
                    .enumerate()
                    .map(|(i, &w)| {
                        let cell = self.table.cell(w, n, c, k);
                        Bar {
                            label: if w == W0 {
                                "W⁻¹ = 0".into()
                            } else {
                                format!("W = {w}")
                            },
                            value: cell.map_or(f64::NAN, |x| x.mean() * s),
                            err: cell.map_or(0.0, |x| sd(&x.revolutions) * s),
                            mark: None,
                            color: i + 1,
                        }
                    })
                    .collect(),
            })
            .collect();
        Panel::Bars(BarPanel {
            title: format!(
                "{}: RMSE of {}",
                constraint_name(k),
                if k {
                    "Δf = f_expected − f_n"
                } else {
                    "Δx = 0.1 − r_n"
                }
            ),
            y_label: format!("RMSE [{unit}]"),
            groups,
        })
    }

    fn mark(&self, name: &str) -> Option<String> {
        self.stats
            .and_then(|s| s.ttest(name))
            .map(|t| stars(t.p).to_string())
    }
}

/// Figs. 3–8 of one plant. `stats` (the paper's design) gives the significance marks; none
/// for a deterministic plant.
pub fn plant_figures(
    dir: &Path,
    runs: &[Run],
    table: &Table,
    plant: PlantKind,
    stats: Option<&PlantStats>,
) -> Result<(), String> {
    use ControllerKind::*;
    use Nullspace::*;
    let src = Source {
        runs,
        table,
        plant,
        stats,
    };
    let p = plant.name();
    let title = |fig: &str, what: &str| format!("{fig} — {what} ({p} plant)");
    let sig = if stats.is_some() {
        "; * p < .05, ** p < .01, *** p < .001"
    } else {
        ""
    };
    figures::save(
        dir,
        &format!("fig3_standard_unconstrained_{p}"),
        &title("Fig. 3", "standard condition, unconstrained"),
        &[
            src.paths(OneD, Standard, false),
            src.paths(FourD, Standard, false),
            src.rmse(Standard, false),
        ],
        3,
    )?;
    figures::save(
        dir,
        &format!("fig4_standard_constrained_{p}"),
        &title("Fig. 4", "standard condition, constrained"),
        &[
            src.paths(OneD, Standard, true),
            src.paths(FourD, Standard, true),
            src.rmse(Standard, true),
            src.normal_force(OneD, Standard),
            src.normal_force(FourD, Standard),
        ],
        3,
    )?;
    for (fig, stem, c, what) in [
        ("Fig. 5", "fig5_fast", Fast, "fast motion (4 s/rev)"),
        ("Fig. 6", "fig6_low_stiffness", Low, "low joint stiffness"),
    ] {
        figures::save(
            dir,
            &format!("{stem}_{p}"),
            &title(fig, what),
            &[
                src.paths(OneD, c, false),
                src.paths(FourD, c, false),
                src.rmse(c, false),
                src.normal_force(OneD, c),
                src.normal_force(FourD, c),
                src.rmse(c, true),
            ],
            3,
        )?;
    }
    let diff_bar = |d: Option<Vec<f64>>, label: String, k: bool, mark, color| {
        let (s, _) = scale(k);
        let d = d.unwrap_or_default();
        Bar {
            label,
            value: if d.is_empty() { f64::NAN } else { mean(&d) * s },
            err: sd(&d) * s,
            mark,
            color,
        }
    };
    let mut panels = Vec::new();
    for k in [false, true] {
        let groups = CONTROLLERS
            .iter()
            .map(|&c| Group {
                label: c.name().into(),
                bars: NULLSPACES
                    .iter()
                    .enumerate()
                    .map(|(i, &n)| {
                        diff_bar(
                            table.diff(W0, WI, n, c, k),
                            format!("{} nullspace", n.name()),
                            k,
                            src.mark(&gap_test_name(k, c, n)),
                            i + 1,
                        )
                    })
                    .collect(),
            })
            .collect();
        panels.push(Panel::Bars(BarPanel {
            title: constraint_name(k).into(),
            y_label: format!("RMSE 0 − I [{}]", scale(k).1),
            groups,
        }));
    }
    figures::save(
        dir,
        &format!("fig7_rmse_0_minus_I_{p}"),
        &format!("Fig. 7 — RMSE 0 − I ({p} plant; mean ± sd of the revolutions{sig})"),
        &panels,
        2,
    )?;
    let mut panels = Vec::new();
    for k in [false, true] {
        for &n in &NULLSPACES {
            let groups = CONTROLLERS
                .iter()
                .map(|&c| Group {
                    label: c.name().into(),
                    bars: [WM, WB, WK]
                        .iter()
                        .enumerate()
                        .map(|(i, &w)| {
                            diff_bar(
                                table.diff(WI, w, n, c, k),
                                format!("I − {w}"),
                                k,
                                src.mark(&weighting_test_name(w, k, c, n)),
                                i + 3,
                            )
                        })
                        .collect(),
                })
                .collect();
            panels.push(Panel::Bars(BarPanel {
                title: format!("{}, {} nullspace", constraint_name(k), n.name()),
                y_label: format!("RMSE I − W [{}]", scale(k).1),
                groups,
            }));
        }
    }
    figures::save(
        dir,
        &format!("fig8_rmse_I_minus_W_{p}"),
        &format!("Fig. 8 — RMSE I − W ({p} plant; mean ± sd of the revolutions{sig})"),
        &panels,
        2,
    )
}

/// Fig. 9: the planar arm's paths and x RMSE.
pub fn figure_9(dir: &Path, planar: &[PlanarRun]) -> Result<(), String> {
    let mut lines: Vec<Line> = planar
        .iter()
        .enumerate()
        .map(|(i, r)| Line {
            label: format!("{} nullspace", r.nullspace),
            points: r.path.clone(),
            color: i + 1,
            dashed: false,
        })
        .collect();
    lines.push(Line {
        label: "target x₀ = 0.75 m".into(),
        points: (0..=40).map(|i| (0.75, -0.5 + i as f64 / 40.0)).collect(),
        color: 0,
        dashed: true,
    });
    let paths = Panel::Lines(LinePanel {
        title: "end-effector path (x stretched to show the error)".into(),
        x_label: "x [m]".into(),
        y_label: "y [m]".into(),
        lines,
        equal: false,
    });
    let bars = Panel::Bars(BarPanel {
        title: "x error over one 35 s cycle".into(),
        y_label: "RMSE of x [mm]".into(),
        groups: vec![Group {
            label: "planar 3R".into(),
            bars: planar
                .iter()
                .enumerate()
                .map(|(i, r)| Bar {
                    label: format!("{} nullspace", r.nullspace),
                    value: r.rmse_x * 1e3,
                    err: 0.0,
                    mark: None,
                    color: i + 1,
                })
                .collect(),
        }],
    });
    figures::save(
        dir,
        "fig9_planar_3r",
        &format!(
            "Fig. 9 — Appendix B, planar 3R (q₀ = {:?}°)",
            planar[0].q0_deg
        ),
        &[paths, bars],
        2,
    )
}
