//! The nullspace-dimension study: the physics it rests on, and its quick run.

use hermus2021::experiment::nullspace_dimension::{
    cases, conflict_power, run, threshold_dimension, Method, Row,
};
use nalgebra::{DMatrix, DVector};

fn cell<'a>(rows: &'a [Row], r: &Row, m: Method) -> &'a Row {
    rows.iter()
        .find(|x| {
            x.family == r.family
                && x.n == r.n
                && x.pose == r.pose
                && x.kq_scale == r.kq_scale
                && x.method == m.name()
        })
        .unwrap()
}

#[test]
fn projection_removes_the_conflict_superposition_has_and_the_damped_one_leaks_part() {
    let rows = run(&cases(&[3, 6, 12], 2, &[1.0], false), 7);
    assert_eq!(rows.len(), 3 * 8 * 2);
    for r in rows
        .iter()
        .filter(|r| r.method == Method::Superposition.name())
    {
        let sup = r.task_rmse_m.expect("a path");
        let proj = cell(&rows, r, Method::Projection);
        let damped = cell(&rows, r, Method::DampedPseudoInverse);
        let (p, d) = (proj.task_rmse_m.unwrap(), damped.task_rmse_m.unwrap());
        assert!(p < 1e-6, "{} n={}: projection leaves {p} m", r.family, r.n);
        assert!(sup > 1e-4, "superposition conflicts: {sup}");
        assert!(d > p && d < sup, "damped pinv between: {p} < {d} < {sup}");
        // At a projected equilibrium N τ_q = 0: no power goes through the task.
        let (es, ep) = (
            r.conflict_energy_j.unwrap(),
            proj.conflict_energy_j.unwrap(),
        );
        assert!(
            ep < 1e-3 * es,
            "projection's conflict energy {ep} vs superposition's {es}"
        );
        // Against the constraint: projection gives the series springs' force exactly,
        // superposition leaks, the damped projector less (tasks in x and y only).
        match r.task_dims {
            1 => assert!(r.force_rmse_n.is_none()),
            _ => {
                let (fs, fp, fd) = (
                    r.force_rmse_n.unwrap(),
                    proj.force_rmse_n.unwrap(),
                    damped.force_rmse_n.unwrap(),
                );
                assert!(fp < 1e-6 && fd > fp && fd < fs, "{fp} < {fd} < {fs}");
            }
        }
        // Projection holds the task by moving the joints further from their rest.
        assert!(proj.joint_rmse_rad.unwrap() >= r.joint_rmse_rad.unwrap() * 0.999);
    }
    // Superposition's conflict shrinks as the nullspace grows (2D task, 3 → 12 joints).
    let mean = |n: usize| {
        let v: Vec<f64> = rows
            .iter()
            .filter(|r| {
                r.family == "planar, 2D task"
                    && r.n == n
                    && r.method == Method::Superposition.name()
            })
            .map(|r| r.task_rmse_m.unwrap())
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    assert!(
        mean(12) < mean(6) && mean(6) < mean(3),
        "{} {} {}",
        mean(3),
        mean(6),
        mean(12)
    );
    // The same inputs give the same numbers.
    let again = run(&cases(&[3, 6, 12], 2, &[1.0], false), 7);
    assert_eq!(
        rows.iter().map(|r| r.task_rmse_m).collect::<Vec<_>>(),
        again.iter().map(|r| r.task_rmse_m).collect::<Vec<_>>()
    );
    let _ = threshold_dimension(&rows, "planar, 1D task", 1.0);
}

#[test]
fn conflict_power_is_invariant_to_task_units_and_zero_for_the_dynamically_consistent_projector() {
    let model = rbd::builtin::planar_chain(5, 1.0, 1.0);
    let mut data = rbd::Data::new(&model);
    let q = DVector::from_vec(vec![0.3, 0.5, -0.4, 0.7, 0.2]);
    let qd = DVector::from_vec(vec![0.1, -0.2, 0.05, 0.3, -0.1]);
    let tip = model.frame_id("tip").unwrap();
    rbd::compute_frame_jacobian(&model, &mut data, &q, tip, rbd::Reference::Base);
    let js = DMatrix::from_fn(2, 5, |i, j| data.jacobian[(i, j)]);
    let mass = rbd::crba(&model, &mut data, &q).clone();
    let tau = DVector::from_vec(vec![0.5, -0.3, 0.2, 0.1, -0.4]);
    let p = conflict_power(&js, &mass, &tau, &qd);
    assert!(p.abs() > 1e-6);
    // Millimetres instead of metres for x, and a mixed reparametrisation: the same power.
    let scale = DMatrix::from_row_slice(2, 2, &[1000.0, 0.0, 3.0, 0.5]);
    let p2 = conflict_power(&(&scale * &js), &mass, &tau, &qd);
    assert!((p - p2).abs() < 1e-9 * p.abs(), "{p} vs {p2}");
    // N_M τ with W = M: τ − Jᵀ Λ J M⁻¹ τ pushes no power through the task; W = I does.
    let minv = mass.clone().try_inverse().unwrap();
    let lam = (&js * &minv * js.transpose()).try_inverse().unwrap();
    let n_m = DMatrix::identity(5, 5) - js.transpose() * &lam * &js * &minv;
    assert!(conflict_power(&js, &mass, &(&n_m * &tau), &qd).abs() < 1e-12);
    let n_i = DMatrix::identity(5, 5)
        - js.transpose() * (&js * js.transpose()).try_inverse().unwrap() * &js;
    assert!(conflict_power(&js, &mass, &(&n_i * &tau), &qd).abs() > 1e-6);
}

#[test]
fn the_controllers_conflict_power_agrees_with_the_studys() {
    // control::conflict_power (the trial's, on rbd's workspace) against the study's own
    // dense computation, on a chain and a task of two rows.
    let model = rbd::builtin::planar_chain(5, 1.0, 1.0);
    let mut data = rbd::Data::new(&model);
    let q = DVector::from_vec(vec![0.3, 0.5, -0.4, 0.7, 0.2]);
    let qd = DVector::from_vec(vec![0.1, -0.2, 0.05, 0.3, -0.1]);
    let tau = DVector::from_vec(vec![0.5, -0.3, 0.2, 0.1, -0.4]);
    let tip = model.frame_id("tip").unwrap();
    rbd::compute_frame_jacobian(&model, &mut data, &q, tip, rbd::Reference::Base);
    let jac = data.jacobian.clone();
    let js = DMatrix::from_fn(2, 5, |i, j| jac[(i, j)]);
    let mass = rbd::crba(&model, &mut data, &q).clone();
    rbd::factor_mass_matrix(&mut data).unwrap();
    let dirs = rbd::Directions::from_rows(&[0, 1]).unwrap();
    let a = control::conflict_power(&mut data, &jac, dirs, &qd, &tau).unwrap();
    let b = conflict_power(&js, &mass, &tau, &qd);
    assert!((a - b).abs() < 1e-12 * b.abs().max(1.0), "{a} vs {b}");
}

#[test]
fn under_the_dynamics_projection_beats_superposition_on_the_iiwa7_and_w_m_does_no_conflict_work() {
    let all = cases(&[3], 1, &[1.0], true);
    let six: Vec<_> = all
        .into_iter()
        .filter(|c| c.family == "iiwa7" && (c.rows.len() == 6 || c.rows.len() == 3))
        .collect();
    let rows = hermus2021::experiment::nullspace_dimension::dynamic::run(&six, 1);
    assert_eq!(rows.len(), 6);
    for dims in [6, 3] {
        let get = |w: &str| {
            rows.iter()
                .find(|r| r.task_dims == dims && r.weighting == w)
                .unwrap()
        };
        let (s, i, m) = (get("0"), get("I"), get("M"));
        for r in [s, i, m] {
            assert!(r.error.is_none(), "{r:?}");
        }
        let (s, i, m) = (
            s.task_rmse_m.unwrap(),
            i.task_rmse_m.unwrap(),
            m.task_rmse_m.unwrap(),
        );
        assert!(i < s && m < s, "{dims}D: 0 {s}, I {i}, M {m}");
        assert!(get("M").conflict_energy_j.unwrap() < 1e-6);
        assert!(get("0").conflict_energy_j.unwrap() > 1e-3);
    }
}
