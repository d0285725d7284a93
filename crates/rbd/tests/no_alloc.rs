//! After `Data::new`, the algorithms allocate nothing (counting global allocator).

use alloc_counter::allocations;
use nalgebra::DVector;
use rbd::*;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

#[test]
fn algorithms_do_not_allocate() {
    let model = builtin::iiwa7(0.06);
    let mut data = Data::new(&model);
    let tool = model.frame_id("tool").unwrap();
    let q = builtin::iiwa7_home();
    let v = DVector::from_element(7, 0.3);
    let a = DVector::from_element(7, -0.2);
    compute_frame_jacobian(&model, &mut data, &q, tool, Reference::Base);
    let jac = data.jacobian.clone();
    let before = allocations();
    for _ in 0..3 {
        forward_kinematics(&model, &mut data, &q);
        update_frame_poses(&model, &mut data);
        frame_jacobian(&model, &mut data, tool, Reference::Base);
        frame_jacobian(&model, &mut data, tool, Reference::Local);
        frame_jdot_qdot(&model, &mut data, &q, &v, tool);
        rnea(&model, &mut data, &q, &v, &a);
        gravity(&model, &mut data, &q);
        nonlinear_effects(&model, &mut data, &q, &v);
        coriolis_torque(&model, &mut data, &q, &v);
        crba(&model, &mut data, &q);
        coriolis_matrix(&model, &mut data, &q, &v);
        minv(&model, &mut data, &q).unwrap();
        task_inertia(&mut data, &jac, Directions::TRANSLATION).unwrap();
        task_force(&mut data, &jac, Directions::ALL, &v).unwrap();
        aba(&model, &mut data, &q, &v, &a);
        kinetic_energy(&model, &mut data, &q, &v);
        potential_energy(&model, &mut data, &q);
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "the algorithms allocated {} times",
        after - before
    );
}

#[test]
fn long_chains_allocate_nothing_either() {
    // 30 joints: the O(n²) M⁻¹ and the dynamic-size paths.
    let model = load_urdf_str(&builtin::spatial_chain_urdf(30), "chain").unwrap();
    let mut data = Data::new(&model);
    let q = nalgebra::DVector::from_element(30, 0.2);
    let v = nalgebra::DVector::from_element(30, -0.1);
    let before = allocations();
    for _ in 0..3 {
        minv(&model, &mut data, &q).unwrap();
        crba(&model, &mut data, &q);
        aba(&model, &mut data, &q, &v, &v);
        rnea(&model, &mut data, &q, &v, &v);
    }
    assert_eq!(allocations() - before, 0);
}

/// A task of more rows than the arm has joints (the planar 3R's 6D task): J M⁻¹ Jᵀ is singular,
/// and the task force says so or stays finite, never indexes past its buffers.
#[test]
fn a_task_force_of_more_rows_than_joints_is_refused_or_finite() {
    let model = builtin::planar3r();
    let mut data = Data::new(&model);
    let q = DVector::from_vec(vec![0.3, -0.5, 0.8]);
    crba(&model, &mut data, &q);
    factor_mass_matrix(&mut data).unwrap();
    let tip = model.frame_id("tip").unwrap();
    compute_frame_jacobian(&model, &mut data, &q, tip, Reference::Base);
    let jac = data.jacobian.clone();
    let tau = DVector::from_vec(vec![1.0, -2.0, 0.5]);
    if let Ok(f) = task_force(&mut data, &jac, Directions::ALL, &tau) {
        assert!(f.iter().all(|x| x.is_finite()), "{f}");
    }
    // Its translation in the plane's two rows is well posed.
    let dirs = Directions::from_rows(&[0, 1]).unwrap();
    let f = task_force(&mut data, &jac, dirs, &tau).unwrap();
    assert!(f.iter().all(|x| x.is_finite()) && f.iter().skip(2).all(|x| *x == 0.0));
}
