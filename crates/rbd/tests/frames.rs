//! The default task frame: the tip of the longest chain.

use rbd::{builtin, load_urdf_str};

#[test]
fn the_tip_is_the_end_of_the_longest_revolute_chain() {
    let name = |m: &rbd::Model| m.frames[m.tip_frame()].name.clone();
    assert_eq!(name(&builtin::iiwa7(0.06)), "tool");
    assert_eq!(name(&builtin::iiwa7_explicit(0.06)), "tool");
    assert_eq!(name(&builtin::planar3r()), "tip");
    // A gripper: two prismatic fingers hang from the hand; the hand's last frame is the tip,
    // not a finger, and a fixed TCP frame on the hand wins over the hand itself.
    let link = |n: &str| {
        format!(
            r#"<link name="{n}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>"#
        )
    };
    let joint = |n: &str, p: &str, c: &str, t: &str| {
        format!(
            r#"<joint name="{n}" type="{t}"><parent link="{p}"/><child link="{c}"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#
        )
    };
    let text = format!(
        "<robot name=\"g\">{}{}{}{}{}{}{}{}{}{}{}{}</robot>",
        link("base"),
        link("l1"),
        joint("j1", "base", "l1", "revolute"),
        link("hand"),
        joint("j2", "l1", "hand", "revolute"),
        link("tcp"),
        joint("tcp_joint", "hand", "tcp", "fixed"),
        link("finger_a"),
        joint("fa", "hand", "finger_a", "prismatic"),
        link("finger_b"),
        joint("fb", "hand", "finger_b", "prismatic"),
        "",
    );
    let m = load_urdf_str(&text, "gripper.urdf").unwrap();
    assert_eq!(m.nv(), 4);
    assert_eq!(name(&m), "tcp");
}

#[test]
fn the_inertia_bound_holds_everywhere_and_is_not_loose_by_orders() {
    let dir = env!("CARGO_MANIFEST_DIR");
    let models = [
        builtin::iiwa7(0.06),
        builtin::iiwa7_explicit(0.06),
        builtin::planar3r(),
        rbd::load_urdf_file(format!("{dir}/tests/models/branched.urdf")).unwrap(),
        rbd::load_urdf_file(format!("{dir}/tests/models/awkward.urdf")).unwrap(),
    ];
    for model in models {
        let bound = rbd::inertia_bound(&model);
        assert!(bound.is_finite(), "{}", model.name);
        let mut data = rbd::Data::new(&model);
        let mut worst: f64 = 0.0;
        let mut seed = 12345u64;
        for _ in 0..300 {
            let q = nalgebra::DVector::from_fn(model.nv(), |j, _| {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
                let l = &model.joints[j].limits;
                let (lo, hi) = (l.lower.max(-3.1), l.upper.min(3.1));
                lo + (hi - lo) * u
            });
            let m = rbd::crba(&model, &mut data, &q).clone();
            let top = m.symmetric_eigenvalues().max();
            assert!(
                top <= bound,
                "{}: λmax {top} above the bound {bound}",
                model.name
            );
            worst = worst.max(top);
        }
        assert!(
            bound < 100.0 * worst,
            "{}: bound {bound} vs λmax {worst}",
            model.name
        );
    }
}

#[test]
fn the_articulated_minv_is_the_inverse_of_m() {
    let dir = env!("CARGO_MANIFEST_DIR");
    let models = [
        builtin::iiwa7_explicit(0.06),
        rbd::load_urdf_file(format!("{dir}/tests/models/branched.urdf")).unwrap(),
        rbd::load_urdf_file(format!("{dir}/tests/models/awkward.urdf")).unwrap(),
        rbd::load_urdf_str(&builtin::spatial_chain_urdf(15), "c").unwrap(),
        rbd::load_urdf_str(&builtin::spatial_chain_urdf(60), "c").unwrap(),
    ];
    for mut model in models {
        let n = model.nv();
        model.armature = (0..n).map(|j| 0.01 * j as f64).collect();
        let mut data = rbd::Data::new(&model);
        let q = nalgebra::DVector::from_fn(n, |j, _| 0.3 * ((j * 7 % 5) as f64 - 2.0));
        let m = rbd::crba(&model, &mut data, &q).clone();
        rbd::forward_kinematics(&model, &mut data, &q);
        rbd::minv_articulated(&model, &mut data).expect("depth-first");
        let product = &m * &data.mass_inverse;
        let err = (product - nalgebra::DMatrix::<f64>::identity(n, n))
            .abs()
            .max();
        let cond = m.clone().symmetric_eigenvalues();
        let kappa = cond.max() / cond.min();
        assert!(
            err < 1e-13 * kappa,
            "{}: |M M⁻¹ − I| = {err:e} (κ = {kappa:e})",
            model.name
        );
        assert_eq!(
            data.mass_inverse,
            data.mass_inverse.transpose(),
            "symmetric"
        );
    }
}
