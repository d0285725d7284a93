//! `redundancy nullspace-dimension`: the paper's open question, as a built-in study.

use anyhow::{bail, Result};
use clap::Args;
use hermus2021::experiment::nullspace_dimension::{
    cases, run as run_study, write, Method, Row, SMALL_M,
};
use std::path::PathBuf;

/// Options of `nullspace-dimension`.
#[derive(Args, Debug)]
pub struct NullspaceArgs {
    /// Output directory.
    #[arg(long, default_value = "out/nullspace")]
    out: PathBuf,
    /// Rest poses per arm (drawn with the seed; the first iiwa7 pose is the paper's q₀).
    #[arg(long, default_value_t = 5)]
    poses: usize,
    /// Seed of the rest poses.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Planar chains of 3, 6 and 12 joints, 2 poses, K_q × 1 only (a smoke test).
    #[arg(long)]
    quick: bool,
}

/// Runs the study.
pub fn run(a: &NullspaceArgs) -> Result<()> {
    if a.poses == 0 || a.poses > 100 {
        bail!("--poses: {} must be between 1 and 100", a.poses);
    }
    let start = std::time::Instant::now();
    let list = if a.quick {
        cases(&[3, 6, 12], a.poses.min(2), &[1.0], false)
    } else {
        cases(
            &[3, 4, 5, 6, 8, 10, 15, 20, 30],
            a.poses,
            &[0.2, 1.0, 5.0],
            true,
        )
    };
    let rows: Vec<Row> = run_study(&list, a.seed);
    let command = std::iter::once("redundancy".to_string())
        .chain(std::env::args().skip(1))
        .collect::<Vec<_>>()
        .join(" ");
    write(&a.out, &rows, &command).map_err(anyhow::Error::msg)?;
    let dynamic = hermus2021::experiment::nullspace_dimension::dynamic::run(&list, a.seed);
    hermus2021::experiment::nullspace_dimension::dynamic::write(&a.out, &dynamic)
        .map_err(anyhow::Error::msg)?;
    println!(
        "{} cases, {} paths in {:.1} s; wrote {}/nullspace.md, nullspace.csv and fig_nullspace_dimension.png",
        list.len(),
        rows.len(),
        start.elapsed().as_secs_f64(),
        a.out.display()
    );
    let mut families: Vec<&str> = Vec::new();
    for r in &rows {
        if !families.contains(&r.family.as_str()) {
            families.push(&r.family);
        }
    }
    for fam in families {
        let d = hermus2021::experiment::nullspace_dimension::threshold_dimension(&rows, fam, 1.0);
        println!(
            "{fam}: superposition within {:.1} mm of projection from nullspace dimension {}",
            SMALL_M * 1e3,
            d.map_or("(not within the dimensions swept)".into(), |d| d
                .to_string())
        );
    }
    let failed = rows.iter().filter(|r| r.task_rmse_m.is_none()).count();
    if failed > 0 {
        eprintln!("note: {failed} paths found no static equilibrium along the circle (listed as empty in nullspace.csv); {} is the method name used", Method::Superposition.name());
    }
    Ok(())
}
