//! Damped Newton for the static problems around the algorithms (equilibria, quasi-static
//! paths): a setup-time solver, which allocates.

use nalgebra::{DMatrix, DVector};

/// Solves f(z) = 0 from `z` by Newton's method with a central-difference Jacobian (step 1e-7)
/// and a step halved until |f| decreases (or the step is below `min_step`), for at most
/// `max_iter` iterations or until |f| < `tol`. Returns z and |f(z)|; at a singular Jacobian,
/// `Err(|f|)` at the point reached.
pub fn damped_newton(
    f: &mut dyn FnMut(&DVector<f64>) -> DVector<f64>,
    mut z: DVector<f64>,
    tol: f64,
    max_iter: usize,
    min_step: f64,
) -> Result<(DVector<f64>, f64), f64> {
    let dim = z.len();
    let mut r = f(&z);
    for _ in 0..max_iter {
        let norm = r.norm();
        if norm < tol {
            break;
        }
        let h = 1e-7;
        let mut jac = DMatrix::zeros(dim, dim);
        for k in 0..dim {
            let (mut zp, mut zm) = (z.clone(), z.clone());
            zp[k] += h;
            zm[k] -= h;
            jac.set_column(k, &((f(&zp) - f(&zm)) / (2.0 * h)));
        }
        let Some(dz) = jac.lu().solve(&(-&r)) else {
            return Err(norm);
        };
        let mut alpha = 1.0;
        loop {
            let zt = &z + &dz * alpha;
            let rt = f(&zt);
            if rt.norm() < norm || alpha < min_step {
                z = zt;
                r = rt;
                break;
            }
            alpha *= 0.5;
        }
    }
    let norm = r.norm();
    Ok((z, norm))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_nonlinear_system_and_reports_a_singular_one() {
        // x² + y² = 4, x = y: (√2, √2).
        let mut f = |z: &DVector<f64>| {
            DVector::from_vec(vec![z[0] * z[0] + z[1] * z[1] - 4.0, z[0] - z[1]])
        };
        let (z, r) =
            damped_newton(&mut f, DVector::from_vec(vec![3.0, 0.5]), 1e-12, 50, 1e-6).unwrap();
        assert!(
            r < 1e-12 && (z[0] - 2f64.sqrt()).abs() < 1e-12 && (z[1] - 2f64.sqrt()).abs() < 1e-12
        );
        // A residual that does not depend on z has a zero Jacobian.
        let mut g = |_: &DVector<f64>| DVector::from_vec(vec![1.0]);
        assert_eq!(
            damped_newton(&mut g, DVector::zeros(1), 1e-12, 10, 1e-6),
            Err(1.0)
        );
    }
}
