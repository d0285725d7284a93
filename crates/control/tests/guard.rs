//! The damping guard: its estimate of λ_max(M⁻¹ D) against an eigen-solver, what it does to
//! the torque when it acts and when it does not, and the key `limits.damping_rate`.

use control::*;
use nalgebra::{DMatrix, DVector, Vector6};

mod common;

/// λ_max(M⁻¹ D) by nalgebra's symmetric eigenvalues of L⁻¹ D L⁻ᵀ.
fn exact_rate(m: &DMatrix<f64>, d: &DMatrix<f64>) -> f64 {
    let l = m.clone().cholesky().unwrap().l();
    let li = l.clone().try_inverse().unwrap();
    let s = &li * d * li.transpose();
    ((&s + s.transpose()) * 0.5).symmetric_eigenvalues().max()
}

fn pose(n: usize, k: usize) -> DVector<f64> {
    DVector::from_fn(n, |j, _| {
        (0.7 * (j + 1) as f64 + 1.3 * k as f64).sin() * 1.2
    })
}

#[test]
fn the_estimate_is_the_largest_eigenvalue_cold_and_warm() {
    let model = rbd::builtin::iiwa7(0.06);
    let n = model.nv();
    let tool = model.frame_id("tool").unwrap();
    let dirs = rbd::Directions::from_rows(&[0, 1, 2, 3, 4, 5]).unwrap();
    let bx = Vector6::new(40.0, 60.0, 30.0, 2.0, 3.0, 1.5);
    let bq = DVector::from_fn(n, |j, _| 0.5 + 0.1 * j as f64);
    let mut data = rbd::Data::new(&model);
    let mut guard = DampingGuard::new(n, 1.0);
    // Cold at the first pose, then warm along a path whose pose moves 0.01 rad per step.
    for k in 0..200 {
        let q = pose(n, 0) + DVector::from_element(n, 0.01 * k as f64);
        rbd::forward_kinematics(&model, &mut data, &q);
        rbd::frame_jacobian(&model, &mut data, tool, rbd::Reference::Base);
        rbd::crba_from_kinematics(&model, &mut data);
        rbd::factor_mass_matrix(&mut data).unwrap();
        let rate = guard.rate(&data.mass_cholesky, &data.jacobian, dirs, &bx, &bq);
        let j = &data.jacobian;
        let d =
            j.transpose() * DMatrix::from_diagonal(&DVector::from_column_slice(bx.as_slice())) * j
                + DMatrix::from_diagonal(&bq);
        let exact = exact_rate(&data.mass_matrix, &d);
        // Power iteration never overshoots; it tracks within 1 % once warm.
        assert!(rate <= exact * (1.0 + 1e-9), "{k}: {rate} > {exact}");
        let tol = if k == 0 { 1e-6 } else { 1e-2 };
        assert!(rate >= exact * (1.0 - tol), "{k}: {rate} vs {exact}");
    }
}

/// A generic controller on the iiwa7 with a task damping `scale` × the sized one and the
/// guard's bound `bound` (the generic controller's if None).
fn controller(bound: Option<f64>, scale: f64) -> Controller {
    let model = rbd::builtin::iiwa7(0.06);
    let mut cfg = common::config(&model, 6);
    for b in cfg.task.damping.as_mut().unwrap() {
        *b *= scale;
    }
    if bound.is_some() {
        cfg.limits.damping_rate = bound;
    }
    cfg.build(&model).unwrap()
}

#[test]
fn where_it_acts_the_damping_is_scaled_to_the_bound_and_elsewhere_nothing_changes() {
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_fn(7, |j, _| 0.2 * (j as f64).cos());
    let (t0, t1) = (0.0, 0.005);
    // The sized gains at home: the guard does not act and the torque is bit for bit that of
    // the controller without it.
    let mut on = controller(None, 1.0);
    let mut off = controller(Some(0.0), 1.0);
    for c in [&mut on, &mut off] {
        c.step(&q, &qd, t0).unwrap();
        c.step(&q, &qd, t1).unwrap();
    }
    assert_eq!(on.command().damping_scale, 1.0);
    assert!(on.command().damping_rate > 0.0 && (t1 - t0) * on.command().damping_rate < 1.0);
    assert_eq!(off.command().damping_rate, 0.0);
    assert_eq!(on.command().tau, off.command().tau);
    // 30 × the damping: the guard scales both dampings by 1 / (T λ_max), and the torque is
    // that of a guard-less controller whose dampings were scaled so.
    let mut on = controller(None, 30.0);
    on.step(&q, &qd, t0).unwrap();
    assert_eq!(
        on.command().damping_scale,
        1.0,
        "no period before the first step"
    );
    on.step(&q, &qd, t1).unwrap();
    let (rate, s) = (on.command().damping_rate, on.command().damping_scale);
    assert!((t1 - t0) * rate > 1.0, "{rate}");
    assert!((s - 1.0 / ((t1 - t0) * rate)).abs() < 1e-15, "{s}");
    let mut manual = controller(Some(0.0), 30.0);
    manual.task.damping *= s;
    manual.joint.damping *= s;
    manual.step(&q, &qd, t1).unwrap();
    assert_eq!(on.command().tau, manual.command().tau);
    // A stricter bound scales further, in proportion.
    let mut strict = controller(Some(0.5), 30.0);
    strict.step(&q, &qd, t0).unwrap();
    strict.step(&q, &qd, t1).unwrap();
    assert!((strict.command().damping_scale - 0.5 * s).abs() < 1e-12);
    // The gains themselves are left as configured.
    assert_eq!(on.task.damping, controller(Some(0.0), 30.0).task.damping);
}

#[test]
fn the_guard_is_on_where_a_gain_is_sized_and_off_where_all_are_given() {
    let model = rbd::builtin::iiwa7(0.06);
    let generic = ControllerConfig::generic(&model);
    assert_eq!(
        generic.limits.damping_rate,
        Some(DampingGuard::DEFAULT_BOUND)
    );
    let on = |c: &ControllerConfig| c.build(&model).unwrap().damping_guard.is_some();
    assert!(on(&generic));
    assert!(on(&ControllerConfig::from_toml("").unwrap()));
    // Every gain given, the key left out: off (the gains may have been tuned on a robot the
    // model does not describe well); the key asks for it.
    let mut given = generic.clone();
    given.limits.damping_rate = None;
    assert!(!on(&given));
    given.limits.damping_rate = Some(0.7);
    assert_eq!(
        given.build(&model).unwrap().damping_guard.unwrap().bound,
        0.7
    );
    // One of the two left out: sized, so on.
    let mut half = generic;
    half.limits.damping_rate = None;
    half.joint.stiffness.clear();
    half.joint.damping = None;
    assert!(on(&half));
}

#[test]
fn the_key_is_checked() {
    let model = rbd::builtin::iiwa7(0.06);
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let mut cfg = common::config(&model, 3);
        cfg.limits.damping_rate = Some(bad);
        let e = cfg.build(&model).unwrap_err().to_string();
        assert!(e.contains("limits.damping_rate"), "{e}");
    }
    // With levels the guard is off; asking for it there is an error that says so.
    let text = "[[levels]]\nframe = \"link_4\"\ndirections = [\"x\"]\n";
    let cfg = ControllerConfig::from_toml(text).unwrap();
    assert!(cfg.build(&model).unwrap().damping_guard.is_none());
    let cfg =
        ControllerConfig::from_toml(&format!("{text}[limits]\ndamping_rate = 1.0\n")).unwrap();
    let e = cfg.build(&model).unwrap_err().to_string();
    assert!(e.contains("levels"), "{e}");
    let cfg =
        ControllerConfig::from_toml(&format!("{text}[limits]\ndamping_rate = 0.0\n")).unwrap();
    assert!(cfg.build(&model).unwrap().damping_guard.is_none());
}
