//! Agreement with Pinocchio 4.1 on ≥ 20 random states of the iiwa7 and of an awkward arm
//! (fixtures made by `scripts/make_rbd_fixtures.py`).

use nalgebra::{DMatrix, DVector};
use rbd::*;
use serde_json::Value;

const TOL: f64 = 1e-9;

fn fixture(name: &str) -> Value {
    let path = format!(
        "{}/../../fixtures/rbd/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(&path).expect("fixture exists")).unwrap()
}

fn vector(v: &Value) -> DVector<f64> {
    DVector::from_iterator(
        v.as_array().unwrap().len(),
        v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()),
    )
}

fn matrix(v: &Value) -> DMatrix<f64> {
    let rows: Vec<DVector<f64>> = v.as_array().unwrap().iter().map(vector).collect();
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

/// |a − b| ≤ TOL · max(1, |b|) elementwise: relative, absolute near zero.
fn close(what: &str, state: usize, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= TOL * w.abs().max(1.0),
            "state {state}: {what}[{k}] = {g}, Pinocchio says {w} (diff {:e})",
            g - w
        );
    }
}

fn close_m(what: &str, state: usize, got: &DMatrix<f64>, want: &DMatrix<f64>) {
    assert_eq!(got.shape(), want.shape(), "{what}: shape");
    close(what, state, got.as_slice(), want.as_slice());
}

fn check(model: &Model, name: &str) {
    let fx = fixture(name);
    let mut data = Data::new(model);
    let names: Vec<&str> = fx["joint_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    let ours: Vec<&str> = model.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ours, "joint order");
    let tool = model.frame_id(fx["tool"].as_str().unwrap()).unwrap();
    let states = fx["states"].as_array().unwrap();
    assert!(states.len() >= 20);
    for (s, st) in states.iter().enumerate() {
        let (q, v, a, tau) = (
            vector(&st["q"]),
            vector(&st["v"]),
            vector(&st["a"]),
            vector(&st["tau"]),
        );
        forward_kinematics(model, &mut data, &q);
        update_frame_poses(model, &mut data);
        for (fname, pose) in st["frames"].as_object().unwrap() {
            let f = model.frame_id(fname).unwrap();
            let p = &data.frame_poses[f];
            close(
                &format!("{fname} position"),
                s,
                p.translation.as_slice(),
                vector(&pose["position"]).as_slice(),
            );
            close_m(
                &format!("{fname} rotation"),
                s,
                &DMatrix::from_column_slice(3, 3, p.rotation.as_slice()),
                &matrix(&pose["rotation"]),
            );
        }
        frame_jacobian(model, &mut data, tool, Reference::Base);
        close_m(
            "jacobian (base)",
            s,
            &data.jacobian,
            &matrix(&st["jacobian_base"]),
        );
        let j_base = data.jacobian.clone();
        frame_jacobian(model, &mut data, tool, Reference::Local);
        close_m(
            "jacobian (local)",
            s,
            &data.jacobian,
            &matrix(&st["jacobian_local"]),
        );
        let jdqd = frame_jdot_qdot(model, &mut data, &q, &v, tool);
        close(
            "J̇q̇",
            s,
            jdqd.as_slice(),
            vector(&st["jdot_qdot"]).as_slice(),
        );
        crba(model, &mut data, &q);
        close_m("M", s, &data.mass_matrix, &matrix(&st["mass_matrix"]));
        minv(model, &mut data, &q).unwrap();
        close_m("M⁻¹", s, &data.mass_inverse, &matrix(&st["mass_inverse"]));
        for (dirs, key) in [
            (Directions::ALL, "task_inertia_6d"),
            (Directions::TRANSLATION, "task_inertia_translation"),
        ] {
            // Absent where the task's rows are dependent (a tree's hand).
            if st.get(key).is_none() {
                continue;
            }
            // Λ inverts J M⁻¹ Jᵀ: both sides lose digits in proportion to its condition number.
            let lam = task_inertia(&mut data, &j_base, dirs)
                .unwrap()
                .clone_owned();
            let want = matrix(&st[key]);
            let sv = want.singular_values();
            let kappa = sv.max() / sv.min();
            let scale = want.abs().max();
            let err = (&lam - &want).abs().max();
            assert!(
                err <= TOL * kappa * scale,
                "state {s}: {key} off by {err:e} (κ = {kappa:e})"
            );
            // The task force Λ J M⁻¹ τ, formed without Λ, against Pinocchio's Λ and M⁻¹.
            let rows: Vec<usize> = dirs.rows().collect();
            let jm = DMatrix::from_fn(rows.len(), q.len(), |i, j| j_base[(rows[i], j)]);
            let want_f = &want * (&jm * (matrix(&st["mass_inverse"]) * &tau));
            crba(model, &mut data, &q);
            factor_mass_matrix(&mut data).unwrap();
            let f = task_force(&mut data, &j_base, dirs, &tau).unwrap();
            let scale = want_f.abs().max();
            for (c, w) in want_f.iter().enumerate() {
                assert!(
                    (f[c] - w).abs() <= TOL * kappa * scale,
                    "state {s}: {key} force {c}: {} vs {w} (κ = {kappa:e})",
                    f[c]
                );
            }
            assert!(f.iter().skip(rows.len()).all(|x| *x == 0.0));
        }
        gravity(model, &mut data, &q);
        close(
            "g",
            s,
            data.gravity_torque.as_slice(),
            vector(&st["gravity"]).as_slice(),
        );
        rnea(model, &mut data, &q, &v, &a);
        close(
            "RNEA",
            s,
            data.tau.as_slice(),
            vector(&st["rnea"]).as_slice(),
        );
        nonlinear_effects(model, &mut data, &q, &v);
        close(
            "C q̇ + g",
            s,
            data.tau.as_slice(),
            vector(&st["nonlinear_effects"]).as_slice(),
        );
        aba(model, &mut data, &q, &v, &tau);
        close("ABA", s, data.ddq.as_slice(), vector(&st["aba"]).as_slice());
        let t = kinetic_energy(model, &mut data, &q, &v);
        close(
            "kinetic energy",
            s,
            &[t],
            &[st["kinetic_energy"].as_f64().unwrap()],
        );
        let u = potential_energy(model, &mut data, &q);
        close(
            "potential energy",
            s,
            &[u],
            &[st["potential_energy"].as_f64().unwrap()],
        );
        // The Coriolis matrix is not unique, but C q̇ is.
        coriolis_matrix(model, &mut data, &q, &v);
        let cqd = &data.coriolis * &v;
        let want = vector(&st["nonlinear_effects"]) - vector(&st["gravity"]);
        close("C(q, q̇) q̇", s, cqd.as_slice(), want.as_slice());
    }
}

#[test]
fn iiwa7_agrees_with_pinocchio() {
    check(&builtin::iiwa7(builtin::DEFAULT_TOOL_LENGTH), "iiwa7");
}

#[test]
fn a_branched_tree_loads_as_pinocchio_loads_it() {
    // Joints in Pinocchio's order (depth first, children by name), although the file lists the
    // right arm first; visuals, materials (one with an empty texture), gazebo and transmission
    // elements ignored; a tiny negative antenna inertia loaded with a warning.
    let path = format!("{}/tests/models/branched.urdf", env!("CARGO_MANIFEST_DIR"));
    let model = load_urdf_file(path).unwrap();
    assert_eq!(model.warnings.len(), 1, "{:?}", model.warnings);
    assert!(
        model.warnings[0].contains("antenna"),
        "{:?}",
        model.warnings
    );
    check(&model, "branched");
}

#[test]
fn awkward_arm_agrees_with_pinocchio() {
    let path = format!("{}/tests/models/awkward.urdf", env!("CARGO_MANIFEST_DIR"));
    check(&load_urdf_file(path).unwrap(), "awkward");
}

#[test]
fn generated_chains_agree_with_pinocchio() {
    let fx = fixture("planar_chains");
    for (family, chains) in [
        ("planar", &fx["chains"]),
        ("spatial", &fx["spatial_chains"]),
    ] {
        for chain in chains.as_array().unwrap() {
            let n = chain["n"].as_u64().unwrap() as usize;
            let model = match family {
                "planar" => builtin::planar_chain(n, 1.0, 1.0),
                _ => load_urdf_str(&builtin::spatial_chain_urdf(n), "chain").unwrap(),
            };
            assert_eq!(model.nv(), n);
            let mut data = Data::new(&model);
            let tip = model.frame_id("tip").unwrap();
            for (s, st) in chain["states"].as_array().unwrap().iter().enumerate() {
                let what = |x: &str| format!("{family} n = {n}: {x}");
                let (q, v, a) = (vector(&st["q"]), vector(&st["v"]), vector(&st["a"]));
                let p = frame_pose_at(&model, tip, &q).translation;
                close(&what("tip"), s, p.as_slice(), vector(&st["tip"]).as_slice());
                crba(&model, &mut data, &q);
                close_m(
                    &what("M"),
                    s,
                    &data.mass_matrix,
                    &matrix(&st["mass_matrix"]),
                );
                let r = rnea(&model, &mut data, &q, &v, &a).clone();
                close(
                    &what("RNEA"),
                    s,
                    r.as_slice(),
                    vector(&st["rnea"]).as_slice(),
                );
                if st.get("aba").is_some() {
                    let d = aba(&model, &mut data, &q, &v, &vector(&st["tau"])).clone();
                    close(&what("ABA"), s, d.as_slice(), vector(&st["aba"]).as_slice());
                }
            }
        }
    }
}
