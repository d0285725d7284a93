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
    let mut p = 0.0;
    for (ci, _) in dirs.rows().enumerate() {
        let mut lam_xd = 0.0;
        for (cj, rj) in dirs.rows().enumerate() {
            let mut xd = 0.0;
            for k in 0..n {
                xd += jacobian[(rj, k)] * qd[k];
            }
            lam_xd += data.task_inertia[(ci, cj)] * xd;
        }
        let mut f = 0.0;
        for k in 0..n {
            f += data.minv_jt[(k, ci)] * tau2[k];
        }
        p += lam_xd * f;
    }
    Ok(p)
}
