//! The study's files: `nullspace.csv`, the figure of conflict against nullspace dimension and
//! `nullspace.md` with the answer.

use super::{
    mean, stats, threshold_dimension, threshold_dimension_by, Method, Row, FRANKA_LAMBDA, SMALL_M,
    SMALL_N,
};
use std::path::Path;
use study::figures::{self, Line, LinePanel, Panel};

/// `nullspace.csv`, the figure and `nullspace.md` into `dir`.
pub fn write(dir: &Path, rows: &[Row], command: &str) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join("nullspace.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    w.write_record([
        "family",
        "n",
        "task_dims",
        "nullspace_dim",
        "method",
        "kq_scale",
        "pose",
        "task_rmse_mm",
        "task_peak_mm",
        "joint_rmse_rad",
        "conflict_energy_j",
        "task_force_rmse_n",
        "limit_excess_rad",
    ])
    .map_err(|e| e.to_string())?;
    let f = |x: Option<f64>, k: f64| x.map_or(String::new(), |v| (v * k).to_string());
    for r in rows {
        w.write_record([
            r.family.clone(),
            r.n.to_string(),
            r.task_dims.to_string(),
            r.nullspace_dim.to_string(),
            r.method.to_string(),
            r.kq_scale.to_string(),
            r.pose.to_string(),
            f(r.task_rmse_m, 1e3),
            f(r.task_peak_m, 1e3),
            f(r.joint_rmse_rad, 1.0),
            f(r.conflict_energy_j, 1.0),
            f(r.force_rmse_n, 1.0),
            f(r.limit_excess_rad, 1.0),
        ])
        .map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    let mut families: Vec<String> = Vec::new();
    let mut scales: Vec<f64> = Vec::new();
    for r in rows {
        if !families.contains(&r.family) {
            families.push(r.family.clone());
        }
        if !scales.contains(&r.kq_scale) {
            scales.push(r.kq_scale);
        }
    }
    let dims = |fam: &str| {
        let mut d: Vec<usize> = rows
            .iter()
            .filter(|r| r.family == fam)
            .map(|r| r.nullspace_dim)
            .collect();
        d.sort();
        d.dedup();
        d
    };
    // The figure: log₁₀ of superposition's and the damped projector's RMSE and conflict energy.
    let k1 = if scales.contains(&1.0) {
        1.0
    } else {
        scales[0]
    };
    let mut rmse_lines = Vec::new();
    let mut energy_lines = Vec::new();
    let mut force_lines = Vec::new();
    for (i, fam) in families.iter().enumerate() {
        for (method, dashed) in [
            (Method::Superposition, false),
            (Method::DampedPseudoInverse, true),
        ] {
            let pts = |g: &dyn Fn(&Row) -> Option<f64>, k: f64| -> Vec<(f64, f64)> {
                dims(fam)
                    .into_iter()
                    .filter_map(|d| {
                        mean(rows, fam, k1, d, method.name(), g)
                            .filter(|m| *m > 0.0)
                            .map(|m| (d as f64, (m * k).log10()))
                    })
                    .collect()
            };
            let label = format!(
                "{fam}, {}",
                if dashed {
                    "damped pinv"
                } else {
                    "superposition"
                }
            );
            rmse_lines.push(Line {
                label: label.clone(),
                points: pts(&|r| r.task_rmse_m, 1e3),
                color: i + 1,
                dashed,
            });
            energy_lines.push(Line {
                label: label.clone(),
                points: pts(&|r| r.conflict_energy_j, 1.0),
                color: i + 1,
                dashed,
            });
            let force = pts(&|r| r.force_rmse_n, 1.0);
            if !force.is_empty() {
                force_lines.push(Line {
                    label,
                    points: force,
                    color: i + 1,
                    dashed,
                });
            }
        }
    }
    let max_dim = rows.iter().map(|r| r.nullspace_dim).max().unwrap_or(1) as f64;
    rmse_lines.push(Line {
        label: "1.5 mm (the paper's 'small')".into(),
        points: (0..=20)
            .map(|i| (max_dim * i as f64 / 20.0, (SMALL_M * 1e3).log10()))
            .collect(),
        color: 0,
        dashed: true,
    });
    force_lines.push(Line {
        label: "1 N (the paper's 'small')".into(),
        points: (0..=20)
            .map(|i| (max_dim * i as f64 / 20.0, SMALL_N.log10()))
            .collect(),
        color: 0,
        dashed: true,
    });
    figures::save(
        dir,
        "fig_nullspace_dimension",
        &format!("Task conflict against nullspace dimension (mean over rest poses, K_q × {k1}; projection: zero)"),
        &[
            Panel::Lines(LinePanel { title: "task RMSE of superposition and of the damped pseudo-inverse".into(), x_label: "nullspace dimension n − m".into(), y_label: "log₁₀ task RMSE [mm]".into(), lines: rmse_lines, equal: false }),
            Panel::Lines(LinePanel { title: "force RMSE against the circular constraint".into(), x_label: "nullspace dimension n − m".into(), y_label: "log₁₀ force RMSE [N]".into(), lines: force_lines, equal: false }),
            Panel::Lines(LinePanel { title: "energy the joint impedance pushes through the task per revolution".into(), x_label: "nullspace dimension n − m".into(), y_label: "log₁₀ ∫|P_conf| dt [J]".into(), lines: energy_lines, equal: false }),
        ],
        3,
    )?;
    std::fs::write(
        dir.join("nullspace.md"),
        report(rows, &families, &scales, command),
    )
    .map_err(|e| e.to_string())
}

fn report(rows: &[Row], families: &[String], scales: &[f64], command: &str) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(w, "# The nullspace-dimension study\n\n- command: `{command}`\n- quasi-static (see `hermus2021::experiment::nullspace_dimension`): superposition, an exact projector (any W: quasi-statically W = I and W = M give the same path, their projected joint torque vanishes at equilibrium), and franka_ros's damped pseudo-inverse (λ = {FRANKA_LAMBDA}); a 0.1 m circle about the end-effector at each rest pose; planar chains of 1 m and 1 kg with Table IV's gains, the iiwa7 (Exp[licit] model) with Table II's; K_q scaled by {scales:?}.\n- failed paths (no static equilibrium found along the circle): {}\n- paths beyond a joint limit somewhere (`limit_excess_rad` > 0 in nullspace.csv; a real arm would stop there, the quasi-static path does not): {} of {} (iiwa7: {}), the largest by {:.2} rad\n", rows.iter().filter(|r| r.task_rmse_m.is_none()).count(), rows.iter().filter(|r| r.limit_excess_rad.is_some_and(|x| x > 0.0)).count(), rows.len(), rows.iter().filter(|r| r.family.starts_with("iiwa7") && r.limit_excess_rad.is_some_and(|x| x > 0.0)).count(), rows.iter().filter_map(|r| r.limit_excess_rad).fold(0.0, f64::max));
    let _ = writeln!(w, "## The answer\n\nThe smallest nullspace dimension from which on superposition's task RMSE (mean over the rest poses) stays below the paper's 1.5 mm:\n\n| family | {} |\n|---|{}", scales.iter().map(|k| format!("K_q × {k}")).collect::<Vec<_>>().join(" | "), "---|".repeat(scales.len()));
    for fam in families {
        let cells: Vec<String> = scales
            .iter()
            .map(|&k| {
                threshold_dimension(rows, fam, k)
                    .map_or("not within the dimensions swept".into(), |d| d.to_string())
            })
            .collect();
        let _ = writeln!(w, "| {fam} | {} |", cells.join(" | "));
    }
    let _ = writeln!(w, "\nThe same for the force against a circular constraint (r_c = 0.08 m, 2500 N/m, the InMotion's), superposition's force RMSE below the paper's 1 N (tasks that control x and y):\n\n| family | {} |\n|---|{}", scales.iter().map(|k| format!("K_q × {k}")).collect::<Vec<_>>().join(" | "), "---|".repeat(scales.len()));
    for fam in families.iter().filter(|f| {
        rows.iter()
            .any(|r| &r.family == *f && r.force_rmse_n.is_some())
    }) {
        let cells: Vec<String> = scales
            .iter()
            .map(|&k| {
                threshold_dimension_by(rows, fam, k, |r| r.force_rmse_n, SMALL_N)
                    .map_or("not within the dimensions swept".into(), |d| d.to_string())
            })
            .collect();
        let _ = writeln!(w, "| {fam} | {} |", cells.join(" | "));
    }
    for &k in scales {
        let _ = writeln!(w, "\n## K_q × {k}\n\n| family | nullspace dim | n | superposition RMSE [mm] mean (min–max) | damped pinv RMSE [mm] | projection RMSE [mm] | joint error, superposition / projection [rad] | conflict energy, superposition / damped [J] | force RMSE [N], superposition / damped / projection |\n|---|---|---|---|---|---|---|---|---|");
        for fam in families {
            let mut dims: Vec<(usize, usize)> = rows
                .iter()
                .filter(|r| &r.family == fam)
                .map(|r| (r.nullspace_dim, r.n))
                .collect();
            dims.sort();
            dims.dedup();
            for (d, n) in dims {
                let st = |m: Method, f: &dyn Fn(&Row) -> Option<f64>| {
                    stats(rows, fam, k, d, m.name(), f)
                };
                let mm = |x: Option<(f64, f64, f64)>| {
                    x.map_or("failed".into(), |(a, b, c)| {
                        format!("{:.3} ({:.3}–{:.3})", a * 1e3, b * 1e3, c * 1e3)
                    })
                };
                let one = |x: Option<(f64, f64, f64)>, k: f64| {
                    x.map_or("failed".into(), |(a, _, _)| format!("{:.3}", a * k))
                };
                // The force against the circle needs a task that controls x and y (every task
                // of two or more directions here does).
                let controls_xy = n - d >= 2;
                let force = |x: Option<(f64, f64, f64)>| {
                    if controls_xy {
                        one(x, 1.0)
                    } else {
                        "—".to_string()
                    }
                };
                let _ = writeln!(
                    w,
                    "| {fam} | {d} | {n} | {} | {} | {} | {} / {} | {} / {} | {} / {} / {} |",
                    mm(st(Method::Superposition, &|r| r.task_rmse_m)),
                    one(st(Method::DampedPseudoInverse, &|r| r.task_rmse_m), 1e3),
                    one(st(Method::Projection, &|r| r.task_rmse_m), 1e3),
                    one(st(Method::Superposition, &|r| r.joint_rmse_rad), 1.0),
                    one(st(Method::Projection, &|r| r.joint_rmse_rad), 1.0),
                    one(st(Method::Superposition, &|r| r.conflict_energy_j), 1.0),
                    one(
                        st(Method::DampedPseudoInverse, &|r| r.conflict_energy_j),
                        1.0
                    ),
                    force(st(Method::Superposition, &|r| r.force_rmse_n)),
                    force(st(Method::DampedPseudoInverse, &|r| r.force_rmse_n)),
                    force(st(Method::Projection, &|r| r.force_rmse_n)),
                );
            }
        }
    }
    let _ = writeln!(
        w,
        "\n![Task conflict against nullspace dimension](fig_nullspace_dimension.png)"
    );
    s
}
