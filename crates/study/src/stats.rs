//! Statistics: balanced two-way ANOVA with replication, and
//! one- and two-sample t-tests (Student and Welch). No simulation here. Distributions: statrs.

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, FisherSnedecor, StudentsT};

/// One F test of an ANOVA table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FTest {
    /// Sum of squares.
    pub ss: f64,
    /// Numerator degrees of freedom.
    pub df: usize,
    /// Denominator (error) degrees of freedom.
    pub df_error: usize,
    /// F statistic.
    pub f: f64,
    /// p value, P(F' ≥ F).
    pub p: f64,
    /// Effect size: partial η² = SS / (SS + SS_error).
    pub partial_eta_squared: f64,
}

/// A two-way ANOVA table: factor A, factor B, their interaction, and the residual.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TwoWayAnova {
    /// Main effect of A.
    pub a: FTest,
    /// Main effect of B.
    pub b: FTest,
    /// Interaction A × B.
    pub interaction: FTest,
    /// Residual sum of squares.
    pub ss_error: f64,
    /// Residual degrees of freedom ab(n − 1).
    pub df_error: usize,
}

/// An error in the shape of the data.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StatsError {
    /// Cells of unequal size, or too few observations.
    #[error("{0}")]
    Shape(String),
}

fn f_test(ss: f64, df: usize, ms_error: f64, df_error: usize) -> FTest {
    let f = (ss / df as f64) / ms_error;
    let partial_eta_squared = ss / (ss + ms_error * df_error as f64);
    let p = if f.is_finite() {
        FisherSnedecor::new(df as f64, df_error as f64)
            .map(|d| d.sf(f))
            .unwrap_or(f64::NAN)
    } else if f.is_nan() {
        f64::NAN
    } else {
        0.0
    };
    FTest {
        ss,
        df,
        df_error,
        f,
        p,
        partial_eta_squared,
    }
}

/// Balanced two-way ANOVA with replication: `cells[i][j]` holds the n observations at level i
/// of A and level j of B. SS_A = bn Σᵢ(ȳᵢ.. − ȳ)², SS_B = an Σⱼ(ȳ.ⱼ. − ȳ)²,
/// SS_AB = n Σᵢⱼ(ȳᵢⱼ. − ȳᵢ.. − ȳ.ⱼ. + ȳ)², SS_E = Σ(y − ȳᵢⱼ.)²; F = MS/MS_E with degrees of
/// freedom a − 1, b − 1, (a − 1)(b − 1) and ab(n − 1).
pub fn two_way_anova(cells: &[Vec<Vec<f64>>]) -> Result<TwoWayAnova, StatsError> {
    let a = cells.len();
    let b = cells.first().map_or(0, |r| r.len());
    let n = cells.first().and_then(|r| r.first()).map_or(0, |c| c.len());
    if a < 2 || b < 2 || n < 2 {
        return Err(StatsError::Shape(format!(
            "need ≥ 2 levels per factor and ≥ 2 replicates, got {a}×{b}×{n}"
        )));
    }
    if cells
        .iter()
        .any(|r| r.len() != b || r.iter().any(|c| c.len() != n))
    {
        return Err(StatsError::Shape(
            "unbalanced design: every cell needs the same number of observations".into(),
        ));
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let cell_mean: Vec<Vec<f64>> = cells
        .iter()
        .map(|r| r.iter().map(|c| mean(c)).collect())
        .collect();
    let grand = cell_mean.iter().flatten().sum::<f64>() / (a * b) as f64;
    let row: Vec<f64> = cell_mean.iter().map(|r| mean(r)).collect();
    let col: Vec<f64> = (0..b)
        .map(|j| cell_mean.iter().map(|r| r[j]).sum::<f64>() / a as f64)
        .collect();
    let nf = n as f64;
    let ss_a = b as f64 * nf * row.iter().map(|m| (m - grand).powi(2)).sum::<f64>();
    let ss_b = a as f64 * nf * col.iter().map(|m| (m - grand).powi(2)).sum::<f64>();
    let mut ss_ab = 0.0;
    let mut ss_e = 0.0;
    for i in 0..a {
        for j in 0..b {
            ss_ab += nf * (cell_mean[i][j] - row[i] - col[j] + grand).powi(2);
            ss_e += cells[i][j]
                .iter()
                .map(|y| (y - cell_mean[i][j]).powi(2))
                .sum::<f64>();
        }
    }
    let df_e = a * b * (n - 1);
    let ms_e = ss_e / df_e as f64;
    Ok(TwoWayAnova {
        a: f_test(ss_a, a - 1, ms_e, df_e),
        b: f_test(ss_b, b - 1, ms_e, df_e),
        interaction: f_test(ss_ab, (a - 1) * (b - 1), ms_e, df_e),
        ss_error: ss_e,
        df_error: df_e,
    })
}

/// A t test result (two-sided).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TTest {
    /// t statistic.
    pub t: f64,
    /// Degrees of freedom (fractional for Welch).
    pub df: f64,
    /// Two-sided p value.
    pub p: f64,
    /// The mean (one-sample) or the difference of means (two-sample).
    pub mean: f64,
    /// 95 % confidence interval of `mean`: mean ± t₀.₉₇₅(df) · se.
    pub ci95: [f64; 2],
}

fn ci95(mean: f64, se: f64, df: f64) -> [f64; 2] {
    let q = StudentsT::new(0.0, 1.0, df)
        .map(|d| d.inverse_cdf(0.975))
        .unwrap_or(f64::NAN);
    [mean - q * se, mean + q * se]
}

fn two_sided(t: f64, df: f64) -> f64 {
    if t.is_nan() {
        return f64::NAN;
    }
    if t.is_infinite() {
        return 0.0;
    }
    StudentsT::new(0.0, 1.0, df)
        .map(|d| 2.0 * d.sf(t.abs()))
        .unwrap_or(f64::NAN)
}

/// The sample mean and the unbiased sample variance Σ(x − x̄)² / (n − 1).
pub fn mean_var(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let v = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, v)
}

/// One-sample t test of mean(x) = μ₀: t = (x̄ − μ₀) / (s/√n), n − 1 degrees of freedom.
pub fn one_sample_t(x: &[f64], mu0: f64) -> Result<TTest, StatsError> {
    if x.len() < 2 {
        return Err(StatsError::Shape(format!(
            "one-sample t test needs ≥ 2 observations, got {}",
            x.len()
        )));
    }
    let (m, v) = mean_var(x);
    let n = x.len() as f64;
    let se = (v / n).sqrt();
    let t = (m - mu0) / se;
    Ok(TTest {
        t,
        df: n - 1.0,
        p: two_sided(t, n - 1.0),
        mean: m - mu0,
        ci95: ci95(m - mu0, se, n - 1.0),
    })
}

/// Two-sample t test of mean(x) = mean(y). Student (pooled variance, n₁ + n₂ − 2 degrees of
/// freedom) or Welch (separate variances, Welch–Satterthwaite degrees of freedom).
pub fn two_sample_t(x: &[f64], y: &[f64], welch: bool) -> Result<TTest, StatsError> {
    if x.len() < 2 || y.len() < 2 {
        return Err(StatsError::Shape(format!(
            "two-sample t test needs ≥ 2 observations per group, got {} and {}",
            x.len(),
            y.len()
        )));
    }
    let (mx, vx) = mean_var(x);
    let (my, vy) = mean_var(y);
    let (nx, ny) = (x.len() as f64, y.len() as f64);
    let (se, df) = if welch {
        let (ax, ay) = (vx / nx, vy / ny);
        let df = (ax + ay).powi(2) / (ax * ax / (nx - 1.0) + ay * ay / (ny - 1.0));
        ((ax + ay).sqrt(), df)
    } else {
        let df = nx + ny - 2.0;
        let sp = ((nx - 1.0) * vx + (ny - 1.0) * vy) / df;
        ((sp * (1.0 / nx + 1.0 / ny)).sqrt(), df)
    };
    let t = (mx - my) / se;
    Ok(TTest {
        t,
        df,
        p: two_sided(t, df),
        mean: mx - my,
        ci95: ci95(mx - my, se, df),
    })
}

/// The significance mark of a p value: `***` < 0.001, `**` < 0.01, `*` < 0.05, `n.s.` else.
pub fn stars(p: f64) -> &'static str {
    if p < 0.001 {
        "***"
    } else if p < 0.01 {
        "**"
    } else if p < 0.05 {
        "*"
    } else {
        "n.s."
    }
}
