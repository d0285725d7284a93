//! Conflict power: how hard the joint level pushes against the task (Dietrich et al., "Passive
//! Hierarchical Impedance Control via Energy Tanks", RA-L 2017; `docs/conflict-power.md`).

use nalgebra::{DMatrix, DVector};
use rbd::{Data, Directions, NotPositiveDefinite};

/// P_conf = ẋᵀ Λ J M⁻¹ τ₂ [W], with ẋ = J q̇ and Λ = (J M⁻¹ Jᵀ)⁻¹ on the task rows `dirs` of
/// the 6 × n `jacobian`: the power the task's motion pushes through the lower level's torque
/// τ₂ (the joint impedance's, projected or not). Zero when τ₂ is dynamically consistent with
/// the task (J M⁻¹ τ₂ = 0, as W = M makes it); a velocity paired with a force, so it does not
/// depend on the task's units. ẋ paired with the task force Λ J M⁻¹ τ₂ of
/// [`rbd::task_force`].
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
    let force = rbd::task_force(data, jacobian, dirs, tau2)?;
    let (jac, ld) = (jacobian.as_slice(), jacobian.nrows());
    Ok(dirs
        .rows()
        .enumerate()
        .map(|(c, r)| {
            let xd: f64 = (0..qd.len()).map(|k| jac[k * ld + r] * qd[k]).sum();
            xd * force[c]
        })
        .sum())
}
