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
    let w2 = (2.0 * std::f64::consts::PI * 0.5_f64).powi(2);
    for j in 0..3 {
        assert!((c.joint.stiffness[j] - w2 * m[(j, j)]).abs() < 1e-12);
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
}
