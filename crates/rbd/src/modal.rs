//! Modal analysis of a joint-space stiffness.

use nalgebra::DMatrix;

/// Natural frequencies [Hz], ascending, of M⁻¹K of a joint impedance: the
/// generalized eigenproblem K a = ω² M a, solved as the symmetric L⁻¹ K L⁻ᵀ with M = L Lᵀ.
/// `None` if M is not positive definite. Allocates: for analysis, not for control loops.
pub fn natural_frequencies(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Option<Vec<f64>> {
    let l_inv = mass.clone().cholesky()?.l().try_inverse()?;
    let a = &l_inv * stiffness * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut f: Vec<f64> = a
        .symmetric_eigenvalues()
        .iter()
        .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    Some(f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_mass_one_spring() {
        let m = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![2.0, 0.5]));
        let k = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![8.0, 2.0]));
        let f = natural_frequencies(&m, &k).unwrap();
        // ω = √(k/m) = 2 rad/s for both
        for x in f {
            assert!((x - 2.0 / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
        }
    }
}
