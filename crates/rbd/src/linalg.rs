//! Dense symmetric positive-definite factorisations in place, on preallocated matrices, for the
//! small systems of robot control (n ≤ a few tens). Nothing here allocates.

use nalgebra::{DMatrix, DVector};

/// A matrix that is not (numerically) symmetric positive definite: the pivot `index` was `pivot`.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("matrix is not positive definite: pivot {index} is {pivot:e}")]
pub struct NotPositiveDefinite {
    /// Row of the failing pivot.
    pub index: usize,
    /// Its value (≤ 0 or not finite).
    pub pivot: f64,
}

/// Cholesky factorisation A = L Lᵀ of the top-left `n × n` block of `a`, in place: L is left in
/// the lower triangle, the strict upper triangle is zeroed.
pub fn cholesky_in_place(a: &mut DMatrix<f64>, n: usize) -> Result<(), NotPositiveDefinite> {
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        if !(d > 0.0 && d.is_finite()) {
            return Err(NotPositiveDefinite { index: j, pivot: d });
        }
        let d = d.sqrt();
        a[(j, j)] = d;
        let inv = 1.0 / d;
        for i in (j + 1)..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s * inv;
            a[(j, i)] = 0.0;
        }
    }
    Ok(())
}

/// Solves L Lᵀ x = b in place for column `col` of `b` (first `n` rows), L from [`cholesky_in_place`].
pub fn cholesky_solve_column(l: &DMatrix<f64>, n: usize, b: &mut DMatrix<f64>, col: usize) {
    for i in 0..n {
        let mut s = b[(i, col)];
        for k in 0..i {
            s -= l[(i, k)] * b[(k, col)];
        }
        b[(i, col)] = s / l[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[(i, col)];
        for k in (i + 1)..n {
            s -= l[(k, i)] * b[(k, col)];
        }
        b[(i, col)] = s / l[(i, i)];
    }
}

/// Solves L Lᵀ x = b in place for a vector.
pub fn cholesky_solve_vector(l: &DMatrix<f64>, b: &mut DVector<f64>) {
    let n = b.len();
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[(i, k)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= l[(k, i)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
}

/// A⁻¹ = L⁻ᵀ L⁻¹ in place: `a` holds L (from [`cholesky_in_place`]) in its top-left `n × n`
/// block on entry and A⁻¹ (both triangles) on return.
pub fn cholesky_inverse_in_place(a: &mut DMatrix<f64>, n: usize) {
    // W = L⁻¹ column by column: W(i, j) = −Σ_{k=j}^{i−1} L(i, k) W(k, j) / L(i, i). Column j of
    // L is read only at (i, j) just before it is overwritten, later columns are still L.
    for j in 0..n {
        a[(j, j)] = 1.0 / a[(j, j)];
        for i in (j + 1)..n {
            let mut s = 0.0;
            for k in j..i {
                s -= a[(i, k)] * a[(k, j)];
            }
            a[(i, j)] = s / a[(i, i)];
        }
    }
    // A⁻¹ = Wᵀ W: entry (i, j), i ≤ j, reads W only at rows k ≥ j of columns i and j (lower
    // triangle and diagonal entries not yet overwritten), and writes the upper triangle.
    for i in 0..n {
        for j in i..n {
            let mut s = 0.0;
            for k in j..n {
                s += a[(k, i)] * a[(k, j)];
            }
            a[(i, j)] = s;
        }
    }
    for i in 0..n {
        for j in (i + 1)..n {
            a[(j, i)] = a[(i, j)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_and_solve_agree_with_nalgebra() {
        let b = DMatrix::from_fn(5, 5, |i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 1.5 + (i == j) as u8 as f64
        });
        let a = &b * b.transpose() + DMatrix::identity(5, 5);
        let mut l = a.clone();
        cholesky_in_place(&mut l, 5).unwrap();
        assert!((&l * l.transpose() - &a).norm() < 1e-12);
        let mut inv = l.clone();
        cholesky_inverse_in_place(&mut inv, 5);
        assert!((&inv * &a - DMatrix::identity(5, 5)).norm() < 1e-10);
        let mut x = DVector::from_fn(5, |i, _| i as f64);
        let rhs = x.clone();
        cholesky_solve_vector(&l, &mut x);
        assert!((&a * x - rhs).norm() < 1e-10);
    }

    #[test]
    fn indefinite_matrix_is_rejected() {
        let mut a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        let e = cholesky_in_place(&mut a, 2).unwrap_err();
        assert_eq!(e.index, 1);
    }
}
