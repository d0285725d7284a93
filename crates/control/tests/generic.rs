//! The generic controller: sized from any model, it builds and drives the task it can.

use control::ControllerConfig;
use nalgebra::DVector;

#[test]
fn generic_gains_follow_the_model() {
    // A bent planar arm moves in x, y and about z; the iiwa7 in all six directions.
    let mut planar = rbd::builtin::planar3r();
    planar.home = vec![0.3, 0.8, 0.6];
    let c = ControllerConfig::generic(&planar);
    assert_eq!(c.task.frame.as_deref(), Some("tip"));
    assert_eq!(c.task.directions, ["x", "y", "rz"]);
    let mut data = rbd::Data::new(&planar);
    let m = rbd::crba(&planar, &mut data, &DVector::from_vec(planar.home.clone())).clone();
    let minv = m.clone().try_inverse().unwrap();
    let w = 2.0 * std::f64::consts::PI * 0.5;
    let damping = c.joint.damping.as_ref().unwrap();
    for j in 0..3 {
        // k = ω² / (M⁻¹)_jj and b = 2 ζ ω / (M⁻¹)_jj: joint j alone, the others free, swings at
        // 0.5 Hz with ζ = 0.7.
        assert!((c.joint.stiffness[j] * minv[(j, j)] - w * w).abs() < 1e-9);
        assert!((damping[j] * minv[(j, j)] - 1.4 * w).abs() < 1e-9);
        // planar3r gives no effort limits: no floor applies.
    }
    // The task directions likewise at 5 Hz on their mobility (J M⁻¹ Jᵀ)_ii.
    rbd::forward_kinematics(&planar, &mut data, &DVector::from_vec(planar.home.clone()));
    let frame = planar.frame_id("tip").unwrap();
    rbd::frame_jacobian(&planar, &mut data, frame, rbd::Reference::Base);
    let jac = data.jacobian.clone();
    let wt = 2.0 * std::f64::consts::PI * 5.0;
    for (i, r) in [0usize, 1, 5].into_iter().enumerate() {
        let row = jac.row(r).transpose();
        let a = row.dot(&(&minv * &row));
        assert!(
            (c.task.stiffness[i] * a - wt * wt).abs() < 1e-6 * wt * wt,
            "{i}"
        );
    }
    let mut ctl = c.build(&planar).unwrap();
    let q = DVector::from_vec(vec![0.35, 0.7, 0.65]);
    ctl.step(&q, &DVector::zeros(3), 1.0).unwrap();
    assert!(ctl.command().tau.iter().all(|x| x.is_finite()));
    let iiwa = rbd::builtin::iiwa7_explicit(0.06);
    let c = ControllerConfig::generic(&iiwa);
    assert_eq!(c.task.frame.as_deref(), Some("tool"));
    assert_eq!(c.task.directions.len(), 6);
    // At the paper's q₀ the joint spring sized from M is of the order of Table II's K_q.
    assert!(
        c.joint.stiffness.iter().all(|k| *k > 0.001 && *k < 100.0),
        "{:?}",
        c.joint.stiffness
    );
    c.build(&iiwa).unwrap();
    // The iiwa7's light wrist gets the floor 0.01 τ̄_j (40 N·m → 0.4 N·m/rad) or more.
    assert!(
        c.joint.stiffness[6] >= 0.4 - 1e-12,
        "{:?}",
        c.joint.stiffness
    );
}
