//! Nonlinear least squares for expensive, batch-evaluated models: Levenberg–Marquardt with a
//! forward-difference Jacobian, box bounds, and the usual asymptotic uncertainty.
//!
//! Minimises C(u) = ½ Σᵢ rᵢ(u)² over u in [lo, hi]. Each iteration evaluates the model at u
//! and at u + δ eⱼ for every parameter in *one batch* (the caller runs a batch in parallel:
//! here, a batch is a few hundred simulated trials), then solves
//! (JᵀJ + λ diag JᵀJ) Δ = −Jᵀr (Marquardt's scaling) and tries u + Δ, clipped to the bounds,
//! λ divided by 3 on success and multiplied by 10 on failure. At the end,
//! Cov(û) = s² (JᵀJ)⁻¹, s² = Σ rᵢ² / (m − p): the standard errors of a fit whose residuals
//! are as large as its misfit (Seber & Wild, *Nonlinear Regression*, §2.1). Written here
//! rather than taken from `levenberg-marquardt`, whose problem trait evaluates one point at a
//! time (no batches) and whose nalgebra is not this workspace's.

use nalgebra::{DMatrix, DVector};

/// The residuals at each point of a batch; `None` where the model cannot be evaluated there
/// (a trial failed): such a point counts as infinitely bad.
pub type Batch<'a> = dyn FnMut(&[Vec<f64>]) -> Vec<Option<Vec<f64>>> + 'a;

/// Settings of [`levenberg_marquardt`].
#[derive(Clone, Debug)]
pub struct Options {
    /// Forward-difference step in each parameter.
    pub step: f64,
    /// Iterations at most (each: one Jacobian batch and up to `retries` trial steps).
    pub max_iterations: usize,
    /// Trial steps per iteration before giving up.
    pub retries: usize,
    /// Stop when an accepted step lowers the cost by less than this share.
    pub rel_tolerance: f64,
    /// λ at the start.
    pub lambda: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            step: 0.1,
            max_iterations: 8,
            retries: 3,
            rel_tolerance: 1e-3,
            lambda: 1e-2,
        }
    }
}

/// The result of a fit.
#[derive(Clone, Debug)]
pub struct Fit {
    /// The parameters at the smallest cost found.
    pub u: Vec<f64>,
    /// Their standard errors from s² (JᵀJ)⁻¹ at the last Jacobian; `None` for a parameter
    /// the residuals do not determine (a singular JᵀJ).
    pub se: Vec<Option<f64>>,
    /// The residuals there.
    pub residuals: Vec<f64>,
    /// The Jacobian at the last point it was taken (m × p).
    pub jacobian: DMatrix<f64>,
    /// ½ Σ r² there.
    pub cost: f64,
    /// The cost after each accepted step, the start first.
    pub history: Vec<f64>,
    /// Model evaluations (points) used.
    pub evaluations: usize,
    /// Why it stopped.
    pub stop: &'static str,
}

fn cost(r: &[f64]) -> f64 {
    0.5 * r.iter().map(|x| x * x).sum::<f64>()
}

fn clip(u: &[f64], lo: &[f64], hi: &[f64]) -> Vec<f64> {
    u.iter()
        .zip(lo.iter().zip(hi))
        .map(|(x, (l, h))| x.clamp(*l, *h))
        .collect()
}

/// The residuals at `u` (unless `known`: the model is deterministic) and their
/// forward-difference Jacobian, in one batch (stepping inwards at an upper bound). Also
/// returns the points evaluated.
fn linearise(
    model: &mut Batch<'_>,
    u: &[f64],
    known: Option<Vec<f64>>,
    hi: &[f64],
    step: f64,
) -> Result<(Vec<f64>, DMatrix<f64>, usize), String> {
    let p = u.len();
    let first = usize::from(known.is_none());
    let mut batch = if known.is_none() {
        vec![u.to_vec()]
    } else {
        Vec::new()
    };
    let mut steps = Vec::with_capacity(p);
    for j in 0..p {
        let h = if u[j] + step <= hi[j] { step } else { -step };
        let mut x = u.to_vec();
        x[j] += h;
        batch.push(x);
        steps.push(h);
    }
    let out = model(&batch);
    let r = match known {
        Some(r) => r,
        None => out
            .first()
            .cloned()
            .flatten()
            .ok_or_else(|| format!("the model cannot be evaluated at {u:?}"))?,
    };
    let m = r.len();
    let mut jac = DMatrix::zeros(m, p);
    for j in 0..p {
        let rj = out
            .get(j + first)
            .and_then(|x| x.as_ref())
            .filter(|x| x.len() == m)
            .ok_or_else(|| {
                format!(
                    "the model cannot be evaluated at {:?} (a difference step)",
                    batch[j + first]
                )
            })?;
        for i in 0..m {
            jac[(i, j)] = (rj[i] - r[i]) / steps[j];
        }
    }
    Ok((r, jac, batch.len()))
}

/// Fits `model` from `u0` within [`lo`, `hi`] (every bound finite, lo < hi).
pub fn levenberg_marquardt(
    model: &mut Batch<'_>,
    u0: &[f64],
    lo: &[f64],
    hi: &[f64],
    opts: &Options,
) -> Result<Fit, String> {
    let p = u0.len();
    if p == 0 || lo.len() != p || hi.len() != p {
        return Err(format!(
            "a fit needs as many bounds as parameters: {p} parameters, {} lower and {} upper bounds",
            lo.len(),
            hi.len()
        ));
    }
    if let Some(j) = (0..p).find(|&j| !(lo[j].is_finite() && hi[j].is_finite() && lo[j] < hi[j])) {
        return Err(format!(
            "parameter {j}: bounds [{}, {}] are not a finite interval",
            lo[j], hi[j]
        ));
    }
    if !(opts.step.is_finite() && opts.step > 0.0) {
        return Err(format!("difference step {}: must be positive", opts.step));
    }
    let mut evaluations = 0;
    let mut u = clip(u0, lo, hi);
    let mut lambda = opts.lambda;
    let mut history = Vec::new();
    let mut stop = "the iteration limit";
    let (mut r, mut jac, n) = linearise(model, &u, None, hi, opts.step)?;
    evaluations += n;
    history.push(cost(&r));
    for _ in 0..opts.max_iterations {
        let c0 = cost(&r);
        let m = r.len();
        let jtj = jac.transpose() * &jac;
        let g = jac.transpose() * DVector::from_column_slice(&r);
        let mut accepted = None;
        for _ in 0..opts.retries {
            let mut a = jtj.clone();
            for j in 0..p {
                a[(j, j)] += lambda * jtj[(j, j)].max(1e-12);
            }
            let Some(delta) = a.cholesky().map(|c| c.solve(&(-&g))) else {
                lambda *= 10.0;
                continue;
            };
            let moved: Vec<f64> = u.iter().zip(delta.iter()).map(|(x, d)| x + d).collect();
            let cand = clip(&moved, lo, hi);
            if cand == u {
                break;
            }
            evaluations += 1;
            let rc = model(std::slice::from_ref(&cand))
                .into_iter()
                .next()
                .flatten();
            match rc {
                Some(rc) if rc.len() == m && cost(&rc) < c0 => {
                    lambda = (lambda / 3.0).max(1e-9);
                    accepted = Some((cand, rc));
                    break;
                }
                _ => lambda *= 10.0,
            }
        }
        let Some((cand, rc)) = accepted else {
            stop = "no step lowered the cost";
            break;
        };
        u = cand;
        let n;
        (r, jac, n) = linearise(model, &u, Some(rc), hi, opts.step)?;
        evaluations += n;
        let c1 = cost(&r);
        history.push(c1);
        if c0 - c1 < opts.rel_tolerance * c0 {
            stop = "a relative decrease below the tolerance";
            break;
        }
    }
    let se = standard_errors(&jac, &r);
    Ok(Fit {
        u,
        se,
        cost: cost(&r),
        residuals: r,
        jacobian: jac,
        history,
        evaluations,
        stop,
    })
}

/// √diag(s² (JᵀJ)⁻¹), s² = Σ r² / (m − p); `None` for every parameter if JᵀJ is singular or
/// there are no spare residuals (m ≤ p).
pub fn standard_errors(jac: &DMatrix<f64>, r: &[f64]) -> Vec<Option<f64>> {
    let (m, p) = jac.shape();
    if m <= p {
        return vec![None; p];
    }
    let s2 = r.iter().map(|x| x * x).sum::<f64>() / (m - p) as f64;
    let jtj = jac.transpose() * jac;
    // Singular when a parameter moves no residual: relative to the largest curvature.
    let scale = jtj.diagonal().max();
    match jtj.clone().try_inverse() {
        Some(inv) if scale > 0.0 && jtj.diagonal().min() > 1e-12 * scale => (0..p)
            .map(|j| {
                let v = s2 * inv[(j, j)];
                (v.is_finite() && v >= 0.0).then(|| v.sqrt())
            })
            .collect(),
        _ => vec![None; p],
    }
}
