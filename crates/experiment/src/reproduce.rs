//! `redundancy reproduce`: the sweep, the analyses, the figures and the report, into one
//! directory.

use crate::analysis::{self, constraint_name, nullspace_name, Finding, PlantStats, Table};
use crate::appendix_b;
use crate::figures::{self, Bar, BarPanel, Group, Line, LinePanel, Panel};
use crate::stats::stars;
use crate::sweep::{run_sweep, Run, SweepConfig, CONTROLLERS, NULLSPACES, WEIGHTINGS};
use serde::Serialize;
use sim::{Measure, PlantKind};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Options of a reproduction.
#[derive(Clone, Debug)]
pub struct Options {
    /// The sweep.
    pub sweep: SweepConfig,
    /// Output directory.
    pub out: PathBuf,
    /// The command line, for the report.
    pub command: String,
    /// q₀ of the Appendix B planar arm [deg].
    pub planar_q0_deg: [f64; 3],
}

/// What the reproduction produced.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Conditions that failed, with their errors.
    pub failed: Vec<String>,
    /// Wall time of the sweep and analyses [s].
    pub wall_s: f64,
    /// Verdicts per plant: (plant, finding number, verdict).
    pub verdicts: Vec<(String, usize, String)>,
}

/// The (W, nullspace) pairs drawn in Figs. 3 and 4 (their series are kept by the sweep).
const SERIES: [(&str, sim::Nullspace); 4] = [
    ("0", sim::Nullspace::OneD),
    ("I", sim::Nullspace::OneD),
    ("0", sim::Nullspace::FourD),
    ("I", sim::Nullspace::FourD),
];

/// The paper's natural frequencies (Appendix A) [Hz].
pub const PAPER_FREQUENCIES: [f64; 7] = [0.28, 0.38, 0.81, 1.09, 2.52, 3.65, 7.13];

#[derive(Serialize)]
struct PlantReport {
    plant: String,
    stats: PlantStats,
    findings: Vec<Finding>,
    natural_frequencies_hz: Vec<f64>,
}

/// Runs everything and writes it to `opts.out`. `tick` is called per finished trial.
pub fn reproduce(opts: &Options, tick: &(dyn Fn() + Sync)) -> Result<Outcome, String> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(&opts.out)
        .map_err(|e| format!("cannot create {}: {e}", opts.out.display()))?;
    // The planar simulation runs beside the sweep.
    let (runs, planar) = rayon::join(
        || run_sweep(&opts.sweep, tick),
        || appendix_b::run(opts.planar_q0_deg),
    );
    let b = analysis::appendix_b_finding(planar[0].rmse_x, planar[1].rmse_x);
    let practice = if opts.sweep.plants.len() == 2 {
        analysis::practice_finding(&runs)
    } else {
        None
    };
    let mut reports = Vec::new();
    for &plant in &opts.sweep.plants {
        let table = Table::new(&runs, plant);
        let stats = analysis::analyse(&table);
        let mut findings = analysis::findings(&table);
        if let Some(f) = &practice {
            findings.push(f.clone());
        }
        findings.push(b.clone());
        reports.push(PlantReport {
            plant: plant.name().into(),
            stats,
            findings,
            natural_frequencies_hz: mean_frequencies(&runs, plant),
        });
        figures_for(
            &opts.out,
            &table,
            plant,
            &reports.last().expect("just pushed").stats,
        )?;
    }
    figure_9(&opts.out, &planar)?;
    write_conditions(&opts.out.join("conditions.csv"), &runs)?;
    write_stats(&opts.out, &reports, &planar)?;
    let failed: Vec<String> = runs
        .iter()
        .filter_map(|r| {
            r.error.as_ref().map(|e| {
                format!(
                    "{}{}: {e}",
                    r.condition.label(),
                    r.variant
                        .as_ref()
                        .map(|v| format!(" ({v})"))
                        .unwrap_or_default()
                )
            })
        })
        .collect();
    let wall_s = start.elapsed().as_secs_f64();
    let report = report(opts, &runs, &reports, &planar, &failed, wall_s);
    std::fs::write(opts.out.join("report.md"), report).map_err(|e| e.to_string())?;
    let verdicts = reports
        .iter()
        .flat_map(|r| {
            r.findings
                .iter()
                .map(move |f| (r.plant.clone(), f.number, f.verdict.text().to_string()))
        })
        .collect();
    Ok(Outcome {
        failed,
        wall_s,
        verdicts,
    })
}

/// Appendix A: natural frequencies averaged over the trials with the full K_q.
fn mean_frequencies(runs: &[Run], plant: PlantKind) -> Vec<f64> {
    let v: Vec<&Vec<f64>> = runs
        .iter()
        .filter(|r| {
            r.condition.plant == plant
                && r.variant.is_none()
                && r.condition.controller != sim::ControllerKind::Low
        })
        .filter_map(|r| r.summary.as_ref().map(|s| &s.natural_frequencies_hz))
        .collect();
    let n = v.first().map_or(0, |f| f.len());
    (0..n)
        .map(|i| v.iter().map(|f| f[i]).sum::<f64>() / v.len() as f64)
        .collect()
}

fn write_conditions(path: &Path, runs: &[Run]) -> Result<(), String> {
    let mut s = String::from("plant,variant,weighting,nullspace,controller,constrained,seed,measure,revolution,rmse,error\n");
    for r in runs {
        let c = &r.condition;
        let head = format!(
            "{},{},{},{},{},{},{}",
            c.plant.name(),
            r.variant.clone().unwrap_or_default(),
            c.weighting,
            nullspace_name(c.nullspace),
            c.controller.name(),
            c.constrained,
            c.seed
        );
        match &r.summary {
            Some(sum) => {
                let m = match sum.measure {
                    Measure::PositionM => "position_m",
                    Measure::ForceN => "force_n",
                };
                for (k, v) in sum.rmse.iter().enumerate() {
                    writeln!(s, "{head},{m},{k},{v},").expect("string write");
                }
            }
            None => writeln!(
                s,
                "{head},,,,\"{}\"",
                r.error.clone().unwrap_or_default().replace('"', "'")
            )
            .expect("string write"),
        }
    }
    std::fs::write(path, s).map_err(|e| format!("{}: {e}", path.display()))
}

fn write_stats(
    dir: &Path,
    reports: &[PlantReport],
    planar: &[appendix_b::PlanarRun],
) -> Result<(), String> {
    let json = serde_json::json!({
        "plants": reports,
        "appendix_b": planar.iter().map(|p| serde_json::json!({"nullspace": p.nullspace, "rmse_x_m": p.rmse_x, "q0_deg": p.q0_deg})).collect::<Vec<_>>(),
        "paper_natural_frequencies_hz": PAPER_FREQUENCIES,
    });
    let w = |name: &str, text: String| {
        std::fs::write(dir.join(name), text).map_err(|e| format!("{name}: {e}"))
    };
    w(
        "stats.json",
        serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?,
    )?;
    let mut a = String::from("plant,analysis,effect,df,df_error,ss,f,p\n");
    let mut t = String::from("plant,test,t,df,p,mean\n");
    for r in reports {
        for an in &r.stats.anovas {
            for (effect, x) in [
                (an.factor_a.as_str(), an.table.a),
                (an.factor_b.as_str(), an.table.b),
                ("interaction", an.table.interaction),
            ] {
                writeln!(
                    a,
                    "{},{},{},{},{},{},{},{}",
                    r.plant, an.name, effect, x.df, x.df_error, x.ss, x.f, x.p
                )
                .expect("string write");
            }
        }
        for tt in &r.stats.ttests {
            writeln!(
                t,
                "{},{},{},{},{},{}",
                r.plant, tt.name, tt.test.t, tt.test.df, tt.test.p, tt.test.mean
            )
            .expect("string write");
        }
    }
    w("anova.csv", a)?;
    w("ttests.csv", t)?;
    let mut f = String::from("plant,mode,frequency_hz,paper_hz\n");
    for r in reports {
        for (i, x) in r.natural_frequencies_hz.iter().enumerate() {
            writeln!(
                f,
                "{},{},{x},{}",
                r.plant,
                i + 1,
                PAPER_FREQUENCIES.get(i).copied().unwrap_or(f64::NAN)
            )
            .expect("string write");
        }
    }
    w("frequencies.csv", f)
}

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

fn figures_for(dir: &Path, t: &Table, plant: PlantKind, stats: &PlantStats) -> Result<(), String> {
    let p = plant.name();
    let series = |w: &str, n, c| {
        t.run(w, n, sim::ControllerKind::Standard, c)
            .map(|r| &r.series)
    };
    // Fig. 3: handle trajectories.
    let mut panels = Vec::new();
    for c in [false, true] {
        let mut lines = vec![Line {
            label: "zero-force path r = 0.1 m".into(),
            points: figures::circle(0.1),
            color: 0,
            dashed: true,
        }];
        if c {
            lines.push(Line {
                label: "constraint r = 0.08 m".into(),
                points: figures::circle(0.08),
                color: 5,
                dashed: true,
            });
        }
        for (k, (w, n)) in SERIES.into_iter().enumerate() {
            if let Some(s) = series(w, n, c) {
                lines.push(Line {
                    label: format!("W={w}, {}", nullspace_name(n)),
                    points: s.iter().map(|x| (x.handle[0], x.handle[1])).collect(),
                    color: k + 1,
                    dashed: false,
                });
            }
        }
        panels.push(Panel::Lines(LinePanel {
            title: format!("{}, standard", constraint_name(c)),
            x_label: "x [m]".into(),
            y_label: "y [m]".into(),
            lines,
            equal: true,
        }));
    }
    figures::save(
        dir,
        &format!("fig3_trajectories_{p}"),
        &format!("Fig. 3 — handle paths ({p} plant)"),
        &panels,
        2,
    )?;
    // Fig. 4: normal force over the crank angle.
    let mut lines = Vec::new();
    let mut fe = 0.0;
    for (k, (w, n)) in SERIES.into_iter().enumerate() {
        if let Some(r) = t.run(w, n, sim::ControllerKind::Standard, true) {
            fe = r.summary.as_ref().map_or(fe, |s| s.f_expected_n);
            lines.push(Line {
                label: format!("W={w}, {}", nullspace_name(n)),
                points: r
                    .series
                    .iter()
                    .map(|x| (x.phi.to_degrees(), x.normal_force))
                    .collect(),
                color: k + 1,
                dashed: false,
            });
        }
    }
    let max_phi = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.0))
        .fold(0.0, f64::max);
    lines.push(Line {
        label: format!("f_expected = {fe:.2} N"),
        points: vec![(0.0, fe), (max_phi, fe)],
        color: 0,
        dashed: true,
    });
    let panel = Panel::Lines(LinePanel {
        title: "constrained, standard (first motion)".into(),
        x_label: "crank angle φ [deg]".into(),
        y_label: "normal force f_n [N]".into(),
        lines,
        equal: false,
    });
    figures::save(
        dir,
        &format!("fig4_normal_force_{p}"),
        &format!("Fig. 4 — normal force on the constraint ({p} plant)"),
        &[panel],
        1,
    )?;
    // Figs. 5 and 6: RMSE by weighting matrix and nullspace dimension.
    for (fig, c) in [(5, false), (6, true)] {
        let (k, unit) = scale(c);
        let groups = CONTROLLERS
            .iter()
            .flat_map(|&ctl| NULLSPACES.iter().map(move |&n| (ctl, n)))
            .map(|(ctl, n)| Group {
                label: format!("{} {}", ctl.name(), nullspace_name(n)),
                bars: WEIGHTINGS
                    .iter()
                    .enumerate()
                    .map(|(i, w)| {
                        let v = t.rmse(w, n, ctl, c);
                        Bar {
                            label: format!("W={w}"),
                            value: t.mean(w, n, ctl, c) * k,
                            err: sd(&v) * k,
                            mark: None,
                            color: i,
                        }
                    })
                    .collect(),
            })
            .collect();
        let panel = Panel::Bars(BarPanel {
            title: if c {
                "constrained: Δf = f_expected − f_n"
            } else {
                "unconstrained: Δx = 0.1 − r_n"
            }
            .into(),
            y_label: format!("RMSE [{unit}]"),
            groups,
        });
        figures::save(
            dir,
            &format!("fig{fig}_rmse_{}_{p}", constraint_name(c)),
            &format!("Fig. {fig} — RMSE by weighting matrix and nullspace ({p} plant)"),
            &[panel],
            1,
        )?;
    }
    // Fig. 7: RMSE 0 − I.
    let mut panels = Vec::new();
    for c in [false, true] {
        let (k, unit) = scale(c);
        let cn = constraint_name(c);
        let groups = CONTROLLERS
            .iter()
            .map(|&ctl| Group {
                label: ctl.name().into(),
                bars: NULLSPACES
                    .iter()
                    .enumerate()
                    .map(|(i, &n)| {
                        let d = t.diff("0", "I", n, ctl, c);
                        let mark = stats
                            .ttest(&format!(
                                "0 − I, {cn}, {}, {} vs 0",
                                ctl.name(),
                                nullspace_name(n)
                            ))
                            .map(|x| stars(x.p).to_string());
                        difference_bar(nullspace_name(n).into(), &d, k, mark, i + 1)
                    })
                    .collect(),
            })
            .collect();
        panels.push(Panel::Bars(BarPanel {
            title: cn.into(),
            y_label: format!("RMSE(0) − RMSE(I) [{unit}]"),
            groups,
        }));
    }
    figures::save(
        dir,
        &format!("fig7_diff_0_minus_I_{p}"),
        &format!("Fig. 7 — RMSE(0) − RMSE(I) ({p}; * p<.05 ** p<.01 *** p<.001)"),
        &panels,
        2,
    )?;
    // Fig. 8: RMSE I − W.
    let mut panels = Vec::new();
    for c in [false, true] {
        for &n in &NULLSPACES {
            let (k, unit) = scale(c);
            let cn = constraint_name(c);
            let groups = CONTROLLERS
                .iter()
                .map(|&ctl| Group {
                    label: ctl.name().into(),
                    bars: ["M", "B", "K"]
                        .iter()
                        .enumerate()
                        .map(|(i, w)| {
                            let d = t.diff("I", w, n, ctl, c);
                            let mark = stats
                                .ttest(&format!(
                                    "I − {w}, {cn}, {}, {} vs 0",
                                    ctl.name(),
                                    nullspace_name(n)
                                ))
                                .map(|x| stars(x.p).to_string());
                            difference_bar(format!("I − {w}"), &d, k, mark, i + 2)
                        })
                        .collect(),
                })
                .collect();
            panels.push(Panel::Bars(BarPanel {
                title: format!("{cn}, {}", nullspace_name(n)),
                y_label: format!("RMSE(I) − RMSE(W) [{unit}]"),
                groups,
            }));
        }
    }
    figures::save(
        dir,
        &format!("fig8_diff_I_minus_W_{p}"),
        &format!("Fig. 8 — RMSE(I) − RMSE(W) ({p}; * p<.05 ** p<.01 *** p<.001)"),
        &panels,
        2,
    )
}

/// A bar of per-revolution differences `d` (mean ± sd, scaled by `k`) with its mark.
fn difference_bar(label: String, d: &[f64], k: f64, mark: Option<String>, color: usize) -> Bar {
    Bar {
        label,
        value: mean(d) * k,
        err: sd(d) * k,
        mark,
        color,
    }
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

fn figure_9(dir: &Path, planar: &[appendix_b::PlanarRun]) -> Result<(), String> {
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
        points: vec![(0.75, -0.5), (0.75, 0.5)],
        color: 0,
        dashed: true,
    });
    let paths = Panel::Lines(LinePanel {
        title: "end-effector path".into(),
        x_label: "x [m]".into(),
        y_label: "y [m]".into(),
        lines,
        equal: false,
    });
    let bars = Panel::Bars(BarPanel {
        title: "x error".into(),
        y_label: "RMSE of x [mm]".into(),
        groups: vec![Group {
            label: "planar 3R, one 35 s cycle".into(),
            bars: planar
                .iter()
                .enumerate()
                .map(|(i, r)| Bar {
                    label: r.nullspace.clone(),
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

fn report(
    opts: &Options,
    runs: &[Run],
    reports: &[PlantReport],
    planar: &[appendix_b::PlanarRun],
    failed: &[String],
    wall_s: f64,
) -> String {
    let mut s = String::new();
    let w = &mut s;
    let commit = std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    let _ = writeln!(w, "# Reproduction of Hermus et al., *Exploiting Redundancy to Facilitate Physical Interaction* (T-RO 2021)\n");
    let _ = writeln!(w, "- command: `{}`", opts.command);
    let _ = writeln!(
        w,
        "- seed: {}; plants: {}; version {} (commit {commit})",
        opts.sweep.seed,
        opts.sweep
            .plants
            .iter()
            .map(|p| p.name())
            .collect::<Vec<_>>()
            .join(", "),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(w, "- {} trials, wall time {:.1} s", runs.len(), wall_s);
    if opts.sweep.quick {
        let _ = writeln!(w, "- **QUICK RUN**: shortened protocol (2 revolutions per motion, the first discarded: 2 RMSEs per condition instead of 4). The statistics are not the paper's design; use the full run for conclusions.");
    }
    if failed.is_empty() {
        let _ = writeln!(w, "- every condition finished\n");
    } else {
        let _ = writeln!(
            w,
            "- **{} condition(s) failed** (their cells are missing from the analyses):",
            failed.len()
        );
        for f in failed {
            let _ = writeln!(w, "  - {f}");
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(w, "Verdicts are computed from the data by the rule given with each finding: *holds* when every part of the rule is met, *partly* when some are, *does not hold* when none is.\n");
    let _ = writeln!(w, "## Verdicts\n");
    let _ = write!(w, "| # | finding |");
    for r in reports {
        let _ = write!(w, " {} |", r.plant);
    }
    let _ = writeln!(w);
    let _ = writeln!(w, "|---|---|{}", "---|".repeat(reports.len()));
    if let Some(first) = reports.first() {
        for (i, f) in first.findings.iter().enumerate() {
            let _ = write!(w, "| {} | {} |", f.number, f.claim);
            for r in reports {
                let _ = write!(
                    w,
                    " **{}** |",
                    r.findings.get(i).map_or("—", |x| x.verdict.text())
                );
            }
            let _ = writeln!(w);
        }
    }
    let _ = writeln!(w, "\nFinding 7 compares the two plants (the same verdict in both columns) and finding 8 is the planar simulation (plant-independent).\n");
    let _ = writeln!(w, "## Findings in detail\n");
    if let Some(first) = reports.first() {
        for (i, f) in first.findings.iter().enumerate() {
            let _ = writeln!(w, "### {}. {}\n\nRule: {}.\n", f.number, f.claim, f.rule);
            for r in reports {
                if let Some(x) = r.findings.get(i) {
                    let _ = writeln!(w, "- {}: {} — **{}**", r.plant, x.numbers, x.verdict.text());
                }
            }
            let _ = writeln!(w);
        }
    }
    for r in reports {
        let plant = if r.plant == "ideal" {
            PlantKind::Ideal
        } else {
            PlantKind::Hardware
        };
        let t = Table::new(runs, plant);
        let _ = writeln!(w, "## {} plant\n", r.plant);
        for c in [false, true] {
            let (k, unit) = scale(c);
            let _ = writeln!(
                w,
                "### RMSE, {} (mean ± sd of the revolutions) [{unit}]\n",
                constraint_name(c)
            );
            let _ = writeln!(
                w,
                "| controller | nullspace | {} |",
                WEIGHTINGS.map(|x| format!("W={x}")).join(" | ")
            );
            let _ = writeln!(w, "|---|---|{}", "---|".repeat(WEIGHTINGS.len()));
            for ctl in CONTROLLERS {
                for n in NULLSPACES {
                    let cells: Vec<String> = WEIGHTINGS
                        .iter()
                        .map(|x| {
                            format!(
                                "{:.3} ± {:.3}",
                                t.mean(x, n, ctl, c) * k,
                                sd(&t.rmse(x, n, ctl, c)) * k
                            )
                        })
                        .collect();
                    let _ = writeln!(
                        w,
                        "| {} | {} | {} |",
                        ctl.name(),
                        nullspace_name(n),
                        cells.join(" | ")
                    );
                }
            }
            let _ = writeln!(w);
        }
        let _ = writeln!(
            w,
            "### ANOVAs\n\n| analysis | effect | F(df, df_error) | p |\n|---|---|---|---|"
        );
        for an in &r.stats.anovas {
            for (effect, x) in [
                (an.factor_a.as_str(), an.table.a),
                (an.factor_b.as_str(), an.table.b),
                ("interaction", an.table.interaction),
            ] {
                let _ = writeln!(
                    w,
                    "| {} | {effect} | F({}, {}) = {:.3} | {:.3e} {} |",
                    an.name,
                    x.df,
                    x.df_error,
                    x.f,
                    x.p,
                    stars(x.p)
                );
            }
        }
        let _ = writeln!(
            w,
            "\n### t tests (two-sided)\n\n| test | mean | t | df | p |\n|---|---|---|---|---|"
        );
        for tt in &r.stats.ttests {
            let _ = writeln!(
                w,
                "| {} | {:.4e} | {:.3} | {:.1} | {:.3e} {} |",
                tt.name,
                tt.test.mean,
                tt.test.t,
                tt.test.df,
                tt.test.p,
                stars(tt.test.p)
            );
        }
        for p in &r.stats.problems {
            let _ = writeln!(w, "\n- problem: {p}");
        }
        let _ = writeln!(w, "\n### Appendix A: natural frequencies of M(q)⁻¹K_q [Hz], averaged over the K_q trials\n\n| mode | this run | paper |\n|---|---|---|");
        for (i, f) in r.natural_frequencies_hz.iter().enumerate() {
            let _ = writeln!(
                w,
                "| {} | {f:.3} | {:.2} |",
                i + 1,
                PAPER_FREQUENCIES.get(i).copied().unwrap_or(f64::NAN)
            );
        }
        let p = &r.plant;
        let _ = writeln!(w, "\n### Figures\n");
        for (name, cap) in [
            (format!("fig3_trajectories_{p}"), "Fig. 3: handle paths"),
            (format!("fig4_normal_force_{p}"), "Fig. 4: normal force"),
            (
                format!("fig5_rmse_unconstrained_{p}"),
                "Fig. 5: RMSE, unconstrained",
            ),
            (
                format!("fig6_rmse_constrained_{p}"),
                "Fig. 6: RMSE, constrained",
            ),
            (format!("fig7_diff_0_minus_I_{p}"), "Fig. 7: RMSE 0 − I"),
            (format!("fig8_diff_I_minus_W_{p}"), "Fig. 8: RMSE I − W"),
        ] {
            let _ = writeln!(w, "![{cap}]({name}.png)\n");
        }
    }
    let _ = writeln!(w, "## Appendix B: planar 3R\n\nq₀ = {:?}° (the paper draws it only; `--planar-q0` changes it); one 35 s cycle after settling at rest with the target held.\n\n| nullspace | RMSE of x [mm] |\n|---|---|", opts.planar_q0_deg);
    for r in planar {
        let _ = writeln!(w, "| {} | {:.3} |", r.nullspace, r.rmse_x * 1e3);
    }
    let _ = writeln!(w, "\n![Fig. 9: planar 3R](fig9_planar_3r.png)");
    s
}
