//! Dense symmetric positive-definite factorisations in place, on preallocated matrices, for the
//! small systems of robot control (n ≤ a few tens). Nothing here allocates.

use nalgebra::DMatrix;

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
/// the lower triangle, the strict upper triangle is zeroed. Sizes up to 8 run on stack arrays
/// with constant loop bounds (robot-sized systems: the loops unroll); larger ones on the matrix.
pub fn cholesky_in_place(a: &mut DMatrix<f64>, n: usize) -> Result<(), NotPositiveDefinite> {
    macro_rules! fixed {
        ($($k:literal)*) => {
            match n {
                $($k => cholesky_fixed::<$k>(a),)*
                _ => cholesky_dynamic(a, n),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8)
}

/// A⁻¹ = L⁻ᵀ L⁻¹ into the top-left `n × n` block of `out` (both triangles), from the factor L
/// of A (from [`cholesky_in_place`]); `l` and `out` are different matrices.
pub fn cholesky_inverse(l: &DMatrix<f64>, n: usize, out: &mut DMatrix<f64>) {
    macro_rules! fixed {
        ($($k:literal)*) => {
            match n {
                $($k => inverse_fixed::<$k>(l, out),)*
                _ => inverse_dynamic(l, n, out),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8)
}

/// L⁻¹ into the lower triangle of the top-left `n × n` block of `out` (strict upper triangle
/// zeroed), from the factor L of [`cholesky_in_place`]: with it A⁻¹ = L⁻ᵀ L⁻¹ applies as two
/// triangular products and tr A⁻¹ = ‖L⁻¹‖²_F, without forming A⁻¹.
pub fn lower_inverse(l: &DMatrix<f64>, n: usize, out: &mut DMatrix<f64>) {
    macro_rules! fixed {
        ($($k:literal)*) => {
            match n {
                $($k => store(&lower_inverse_fixed::<$k>(&load::<$k>(l)), out),)*
                _ => lower_inverse_dynamic(l, n, out),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8)
}

/// X ← L⁻¹ X for the first `cols` columns of `x` (n rows each, column-major), L the Cholesky
/// factor in the lower triangle of `l`. Up to 8 rows on stack arrays: one column by
/// substitution with one division per pivot; several by forming L⁻¹ once and multiplying,
/// which has no chain of dependent steps per column. Larger systems by substitution (forming
/// L⁻¹ would cost O(n³)).
pub fn forward_substitute(l: &DMatrix<f64>, n: usize, x: &mut DMatrix<f64>, cols: usize) {
    macro_rules! fixed {
        ($($k:literal)*) => {
            match n {
                $($k => forward_fixed::<$k>(l, x, cols),)*
                _ => forward_dynamic(l, n, x, cols),
            }
        };
    }
    fixed!(1 2 3 4 5 6 7 8)
}

// Index loops with constant bounds: the textbook recurrences, unrolled by the compiler.
#[allow(clippy::needless_range_loop)]
fn forward_fixed<const N: usize>(l: &DMatrix<f64>, x: &mut DMatrix<f64>, cols: usize) {
    let c = load::<N>(l);
    let ld = x.nrows();
    let s = x.as_mut_slice();
    if cols == 1 {
        let inv: [f64; N] = std::array::from_fn(|j| 1.0 / c[j][j]);
        let b = &mut s[..N];
        for j in 0..N {
            let v = b[j] * inv[j];
            b[j] = v;
            for i in (j + 1)..N {
                b[i] -= c[j][i] * v;
            }
        }
        return;
    }
    let w = lower_inverse_fixed(&c);
    for col in 0..cols {
        let b = &mut s[col * ld..col * ld + N];
        // Σₖ (L⁻¹)ᵢₖ bₖ over whole columns (the zeros above the diagonal included): constant
        // bounds, so it unrolls and vectorises.
        let mut out = [0.0; N];
        for (wk, bk) in w.iter().zip(b.iter()) {
            for (o, wik) in out.iter_mut().zip(wk) {
                *o += wik * bk;
            }
        }
        b.copy_from_slice(&out);
    }
}

fn forward_dynamic(l: &DMatrix<f64>, n: usize, x: &mut DMatrix<f64>, cols: usize) {
    let (ldl, ld) = (l.nrows(), x.nrows());
    let ls = l.as_slice();
    let s = x.as_mut_slice();
    for col in 0..cols {
        let b = &mut s[col * ld..col * ld + n];
        for j in 0..n {
            let lj = &ls[j * ldl..j * ldl + n];
            let v = b[j] / lj[j];
            b[j] = v;
            for (bi, li) in b[j + 1..].iter_mut().zip(&lj[j + 1..]) {
                *bi -= li * v;
            }
        }
    }
}

/// X ← L⁻ᵀ X for the first `cols` columns of `x` (n rows each), L the Cholesky factor in the
/// lower triangle of `l`: back substitution, each Xᵢ = (Xᵢ − Σ_{k > i} Lₖᵢ Xₖ) / Lᵢᵢ, with
/// column i of L contiguous.
pub fn backward_substitute(l: &DMatrix<f64>, n: usize, x: &mut DMatrix<f64>, cols: usize) {
    let (ldl, ld) = (l.nrows(), x.nrows());
    let ls = l.as_slice();
    let s = x.as_mut_slice();
    for col in 0..cols {
        let b = &mut s[col * ld..col * ld + n];
        for i in (0..n).rev() {
            let li = &ls[i * ldl..i * ldl + n];
            let t: f64 = li[i + 1..]
                .iter()
                .zip(&b[i + 1..])
                .map(|(p, q)| p * q)
                .sum();
            b[i] = (b[i] - t) / li[i];
        }
    }
}

#[inline(always)]
fn load<const N: usize>(a: &DMatrix<f64>) -> [[f64; N]; N] {
    // c[j][i] = A(i, j): column-major, like the storage.
    let ld = a.nrows();
    let s = a.as_slice();
    let mut c = [[0.0; N]; N];
    for (j, col) in c.iter_mut().enumerate() {
        col.copy_from_slice(&s[j * ld..j * ld + N]);
    }
    c
}

#[inline(always)]
fn store<const N: usize>(c: &[[f64; N]; N], a: &mut DMatrix<f64>) {
    let ld = a.nrows();
    let s = a.as_mut_slice();
    for (j, col) in c.iter().enumerate() {
        s[j * ld..j * ld + N].copy_from_slice(col);
    }
}

// Index loops with constant bounds: the textbook recurrences, unrolled by the compiler.
#[allow(clippy::needless_range_loop)]
fn cholesky_fixed<const N: usize>(a: &mut DMatrix<f64>) -> Result<(), NotPositiveDefinite> {
    let mut c = load::<N>(a);
    // Right-looking elimination on the unscaled Schur complements (A − a aᵀ/d, as in L D Lᵀ):
    // only a division lies on the pivots' chain; the square roots come after, all at once.
    let mut recip = [0.0; N];
    for j in 0..N {
        let d = c[j][j];
        if !(d > 0.0 && d.is_finite()) {
            return Err(NotPositiveDefinite { index: j, pivot: d });
        }
        let r = 1.0 / d;
        recip[j] = r;
        for k in (j + 1)..N {
            let u = c[j][k] * r;
            for i in k..N {
                c[k][i] -= c[j][i] * u;
            }
        }
    }
    // L = L₁ √D: Lᵢⱼ = aᵢⱼ / √dⱼ = aᵢⱼ √dⱼ (1/dⱼ).
    for j in 0..N {
        let root = c[j][j].sqrt();
        let inv = root * recip[j];
        c[j][j] = root;
        for i in (j + 1)..N {
            c[j][i] *= inv;
            c[i][j] = 0.0;
        }
    }
    store(&c, a);
    Ok(())
}

// Index loops with constant bounds: the textbook recurrences, unrolled by the compiler.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn lower_inverse_fixed<const N: usize>(c: &[[f64; N]; N]) -> [[f64; N]; N] {
    // w[j][i] = W(i, j), W = L⁻¹ column by column; the strict upper triangle stays zero.
    let mut w = [[0.0; N]; N];
    for j in 0..N {
        w[j][j] = 1.0 / c[j][j];
    }
    for j in 0..N {
        for i in (j + 1)..N {
            let mut s = 0.0;
            for k in j..i {
                s -= c[k][i] * w[j][k];
            }
            w[j][i] = s * w[i][i];
        }
    }
    w
}

// Index loops with constant bounds: the textbook recurrences, unrolled by the compiler.
#[allow(clippy::needless_range_loop)]
fn inverse_fixed<const N: usize>(l: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    // W = L⁻¹ (w[j][i] = W(i, j)), then A⁻¹ = Wᵀ W.
    let w = lower_inverse_fixed::<N>(&load::<N>(l));
    let mut r = [[0.0; N]; N];
    for j in 0..N {
        for i in 0..=j {
            let mut s = 0.0;
            for k in j..N {
                s += w[i][k] * w[j][k];
            }
            r[j][i] = s;
            r[i][j] = s;
        }
    }
    store(&r, out);
}

/// Right-looking Cholesky on contiguous column slices, for sizes beyond the fixed ones.
fn cholesky_dynamic(a: &mut DMatrix<f64>, n: usize) -> Result<(), NotPositiveDefinite> {
    let ld = a.nrows();
    let s = a.as_mut_slice();
    for j in 0..n {
        let (head, tail) = s.split_at_mut((j + 1) * ld);
        let col = &mut head[j * ld..j * ld + n];
        let d = col[j];
        if !(d > 0.0 && d.is_finite()) {
            return Err(NotPositiveDefinite { index: j, pivot: d });
        }
        let d = d.sqrt();
        col[j] = d;
        let inv = 1.0 / d;
        for x in col[j + 1..n].iter_mut() {
            *x *= inv;
        }
        // Trailing update of the lower triangle: A[k.., k] −= L[k.., j] L[k, j].
        for k in (j + 1)..n {
            let lkj = col[k];
            let ck = &mut tail[(k - j - 1) * ld..(k - j - 1) * ld + n];
            for (x, l) in ck[k..n].iter_mut().zip(&col[k..n]) {
                *x -= l * lkj;
            }
        }
    }
    for j in 1..n {
        for i in 0..j {
            s[j * ld + i] = 0.0;
        }
    }
    Ok(())
}

/// [`lower_inverse`] on the matrices, for sizes beyond the fixed ones.
fn lower_inverse_dynamic(l: &DMatrix<f64>, n: usize, out: &mut DMatrix<f64>) {
    let (ldl, ldo) = (l.nrows(), out.nrows());
    let ls = l.as_slice();
    let o = out.as_mut_slice();
    // Column j of W = L⁻¹ is L⁻¹ eⱼ by forward substitution (axpy form).
    for j in 0..n {
        let w = &mut o[j * ldo..j * ldo + n];
        w.fill(0.0);
        w[j] = 1.0;
        for k in j..n {
            let lk = &ls[k * ldl..k * ldl + n];
            let wk = w[k] / lk[k];
            w[k] = wk;
            for (x, lik) in w[k + 1..n].iter_mut().zip(&lk[k + 1..n]) {
                *x -= lik * wk;
            }
        }
    }
}

/// [`cholesky_inverse`] on the matrices, for sizes beyond the fixed ones.
fn inverse_dynamic(l: &DMatrix<f64>, n: usize, out: &mut DMatrix<f64>) {
    lower_inverse_dynamic(l, n, out);
    let ldo = out.nrows();
    let o = out.as_mut_slice();
    // A⁻¹ = Wᵀ W: (i, j) = Σ_{k ≥ j} W[k, i] W[k, j] for i ≤ j, written to the upper triangle
    // (W lives in the lower one and on the diagonal; (i, i) is written last in its column).
    for j in 0..n {
        for i in 0..=j {
            let s: f64 = (j..n).map(|k| o[i * ldo + k] * o[j * ldo + k]).sum();
            if i < j {
                o[j * ldo + i] = s;
            } else {
                o[j * ldo + j] = s;
            }
        }
    }
    for j in 0..n {
        for i in (j + 1)..n {
            o[j * ldo + i] = o[i * ldo + j];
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
        let mut inv = DMatrix::zeros(5, 5);
        cholesky_inverse(&l, 5, &mut inv);
        assert!((&inv * &a - DMatrix::identity(5, 5)).norm() < 1e-10);
        let mut x = DMatrix::from_fn(5, 1, |i, _| i as f64);
        let rhs = x.clone();
        forward_substitute(&l, 5, &mut x, 1);
        backward_substitute(&l, 5, &mut x, 1);
        assert!((&a * x - rhs).norm() < 1e-10);
    }

    #[test]
    fn fixed_and_dynamic_paths_agree_for_every_size() {
        for n in 1..=10 {
            let b = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 5) as f64 * 0.3 - 0.4);
            let a = &b * b.transpose() + DMatrix::identity(n, n) * 0.5;
            let mut l = a.clone();
            cholesky_in_place(&mut l, n).unwrap();
            let mut l2 = a.clone();
            cholesky_dynamic(&mut l2, n).unwrap();
            assert!((&l - &l2).abs().max() < 1e-13, "n = {n}");
            assert!((&l * l.transpose() - &a).abs().max() < 1e-12);
            let (mut i1, mut i2) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
            cholesky_inverse(&l, n, &mut i1);
            inverse_dynamic(&l, n, &mut i2);
            assert!((&i1 - &i2).abs().max() < 1e-12, "n = {n}");
            assert!((&i1 * &a - DMatrix::identity(n, n)).abs().max() < 1e-10);
            let (mut w1, mut w2) = (DMatrix::from_element(n, n, 9.0), DMatrix::zeros(n, n));
            lower_inverse(&l, n, &mut w1);
            lower_inverse_dynamic(&l, n, &mut w2);
            assert!((&w1 - &w2).abs().max() < 1e-12, "n = {n}");
            assert!((&w1 * &l - DMatrix::identity(n, n)).abs().max() < 1e-12);
            assert!((w1.transpose() * &w1 - &i1).abs().max() < 1e-10);
            // L⁻ᵀ X against the product.
            let mut xb = DMatrix::from_fn(n, 2, |i, j| (i as f64 + 0.5 * j as f64).cos());
            let want = w1.transpose() * &xb;
            backward_substitute(&l, n, &mut xb, 2);
            assert!((&xb - &want).abs().max() < 1e-12, "n = {n}");
            // X ← L⁻¹ X, fixed and dynamic, one column and two, against the product (a third
            // column untouched).
            let x0 = DMatrix::from_fn(n, 3, |i, j| (i as f64 - 1.5 * j as f64).sin());
            for cols in [1, 2] {
                let (mut x1, mut x2) = (x0.clone(), x0.clone());
                forward_substitute(&l, n, &mut x1, cols);
                forward_dynamic(&l, n, &mut x2, cols);
                let want = &w1 * x0.columns(0, cols);
                assert!((x1.columns(0, cols) - &want).abs().max() < 1e-12, "n = {n}");
                assert!((x2.columns(0, cols) - &want).abs().max() < 1e-12, "n = {n}");
                assert_eq!(x1.column(2), x0.column(2));
            }
            assert_eq!(
                w1.upper_triangle() - DMatrix::from_diagonal(&w1.diagonal()),
                DMatrix::zeros(n, n)
            );
        }
        // a block of a larger buffer
        let mut big = DMatrix::from_element(6, 6, 7.0);
        big.view_mut((0, 0), (2, 2))
            .copy_from(&DMatrix::from_row_slice(2, 2, &[4.0, 2.0, 2.0, 3.0]));
        cholesky_in_place(&mut big, 2).unwrap();
        assert_eq!(big[(0, 0)], 2.0);
        assert_eq!(big[(3, 3)], 7.0, "outside the block untouched");
    }

    #[test]
    fn indefinite_matrix_is_rejected() {
        let mut a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        let e = cholesky_in_place(&mut a, 2).unwrap_err();
        assert_eq!(e.index, 1);
    }
}
