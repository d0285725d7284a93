//! After `Data::new`, the algorithms allocate nothing (counting global allocator).

use nalgebra::DVector;
use rbd::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts this thread's allocations (tests run in parallel threads).
struct Counting;
thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCS.with(|c| c.get())
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn algorithms_do_not_allocate() {
    let model = builtin::iiwa7(0.06);
    let mut data = Data::new(&model);
    let tool = model.frame_id("tool").unwrap();
    let q = builtin::iiwa7_q0();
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
