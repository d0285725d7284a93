//! Conflict power: how hard the joint level pushes against the task (Dietrich et al., "Passive
//! Hierarchical Impedance Control via Energy Tanks", RA-L 2017; `docs/conflict-power.md`).

use nalgebra::{DMatrix, DVector};
use rbd::{Data, Directions, NotPositiveDefinite};

/// P_conf = ẋᵀ Λ J M⁻¹ τ₂ [W], with ẋ = J q̇ and Λ = (J M⁻¹ Jᵀ)⁻¹ on the task rows `dirs` of
/// the 6 × n `jacobian`: the power the task's motion pushes through the lower level's torque
/// τ₂ (the joint impedance's, projected or not). Zero when τ₂ is dynamically consistent with
/// the task (J M⁻¹ τ₂ = 0, as W = M makes it); a velocity paired with a force, so it does not
/// depend on the task's units.
///
/// `data` must hold the factored M(q) ([`rbd::factor_mass_matrix`]); its task buffers are
/// overwritten. Allocates nothing.
pub fn conflict_power(
    data: &mut Data,
    jacobian: &DMatrix<f64>,
    dirs: Directions,
    qd: &DVector<f64>,
    tau2: &DVector<f64>,
) -> Result<f64, NotPositiveDefinite> {
    let n = qd.len();
    rbd::task_inertia(data, jacobian, dirs)?;
    // (Λ ẋ)ᵀ (J M⁻¹ τ₂), with J M⁻¹ τ₂ = (M⁻¹ Jᵀ)ᵀ τ₂ from the buffer task_inertia filled.
    let (jac, ld) = (jacobian.as_slice(), jacobian.nrows());
    let mut xd = [0.0; 6];
    for (c, r) in dirs.rows().enumerate() {
        xd[c] = (0..n).map(|k| jac[k * ld + r] * qd[k]).sum();
    }
    let m = dirs.len();
    let (lam, ldl) = (data.task_inertia.as_slice(), data.task_inertia.nrows());
    let (minv_jt, ldm) = (data.minv_jt.as_slice(), data.minv_jt.nrows());
    let mut p = 0.0;
    for ci in 0..m {
        // Λ symmetric: its column ci is its row.
        let lam_xd: f64 = (0..m).map(|cj| lam[ci * ldl + cj] * xd[cj]).sum();
        let f: f64 = minv_jt[ci * ldm..ci * ldm + n]
            .iter()
            .zip(tau2.iter())
            .map(|(a, b)| a * b)
            .sum();
        p += lam_xd * f;
    }
    Ok(p)
}
