//! The energy tank below Task 1: its booking against a hand-derived 2-link case, its valve,
//! its ceiling, every key of `[controller.tank]`, and a fuzz where a tank that never empties
//! leaves every torque bit for bit as without it.

use control::*;
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

/// A 2-link planar arm (two 0.5 m, 0.5 kg rods about z, no gravity) with a 1D task along x,
/// W = `w`, the joint spring pulling to (0.3, 1.2) rad, and `tank` as its config.
fn two_link(w: &str, tank: &str) -> (rbd::Model, Controller) {
    let model = rbd::builtin::planar_chain(2, 1.0, 1.0);
    let text = format!(
        "[task]\nframe = \"tip\"\ndirections = [\"x\"]\nstiffness = [400.0]\ndamping = [20.0]\n\
         [joint]\nstiffness = [6.0, 4.0]\ndamping = [0.5, 0.3]\nrest_deg = [17.188733853924695, 68.75493541569878]\n\
         [projector]\nweighting = \"{w}\"\n[trajectory]\nkind = \"hold\"\n{tank}"
    );
    let cfg = ControllerConfig::from_toml(&text).unwrap();
    let c = cfg.build(&model).unwrap();
    (model, c)
}

#[test]
fn the_tank_books_the_work_the_projected_joint_torque_does_as_derived_by_hand() {
    // q = (0.6, 0.9), q̇ = (0.9, 0.2), held for T = 5 ms. With J = ∂x/∂q =
    // (−l₁ sin q₁ − l₂ sin(q₁ + q₂), −l₂ sin(q₁ + q₂)) and W = I, N = I − Jᵀ J / (J Jᵀ); the tank
    // gives the work of N τ_q over the period, T q̇ᵀ N τ_q = T (q̇ᵀ τ_q − (J q̇)(J τ_q) / |J|²):
    // the joint spring's own power less the conflict term the projection removes.
    let (_, mut c) = two_link("I", "[tank]\ninitial = 5.0\nceiling = 10.0\n");
    let (q1, q2) = (0.6f64, 0.9f64);
    let q = DVector::from_vec(vec![q1, q2]);
    let qd = DVector::from_vec(vec![0.9, 0.2]);
    let period = 0.005;
    let (l1, l2) = (0.5, 0.5);
    let j = [-l1 * q1.sin() - l2 * (q1 + q2).sin(), -l2 * (q1 + q2).sin()];
    let tau_q = [
        6.0 * (0.3 - q1) - 0.5 * qd[0],
        4.0 * (1.2 - q2) - 0.3 * qd[1],
    ];
    let jqd = j[0] * qd[0] + j[1] * qd[1];
    let jtau = j[0] * tau_q[0] + j[1] * tau_q[1];
    let jj = j[0] * j[0] + j[1] * j[1];
    let own = qd[0] * tau_q[0] + qd[1] * tau_q[1];
    let conflict = jqd * jtau / jj;
    let by_hand = period * (own - conflict);
    c.step(&q, &qd, 0.0).unwrap();
    assert_eq!(c.command().tank_energy, Some(5.0));
    assert!(conflict.abs() > 0.5 * own.abs(), "the case has a conflict");
    let q_next = &q + &qd * period;
    c.step(&q_next, &qd, period).unwrap();
    let drawn = 5.0 - c.command().tank_energy.unwrap();
    assert!((drawn - by_hand).abs() < 1e-14, "{drawn} vs {by_hand}");
    assert!((c.tank.as_ref().unwrap().drawn() - drawn).abs() < 1e-15);
}

#[test]
fn with_w_equal_m_the_conflict_term_is_dietrichs_conflict_power() {
    // W = M: the projection removes (I − N_M) τ_q, and q̇ᵀ (I − N_M) τ_q = w₂ᵀ τ_q with
    // w₂ = M⁻¹ Jᵀ Λ J q̇, the joint velocity Task 1 imposes (docs/conflict-power.md).
    let (model, mut c) = two_link("M", "[tank]\ninitial = 5.0\n");
    let q = DVector::from_vec(vec![0.6, 0.9]);
    let qd = DVector::from_vec(vec![0.4, -0.7]);
    let period = 0.005;
    c.step(&q, &qd, 0.0).unwrap();
    let tau_q = c.command().tau_joint.clone();
    let q_next = &q + &qd * period;
    c.step(&q_next, &qd, period).unwrap();
    let drawn = 5.0 - c.command().tank_energy.unwrap();
    let mut data = rbd::Data::new(&model);
    rbd::forward_kinematics(&model, &mut data, &q);
    rbd::frame_jacobian(
        &model,
        &mut data,
        model.frame_id("tip").unwrap(),
        rbd::Reference::Base,
    );
    let jac = DMatrix::from_fn(1, 2, |_, k| data.jacobian[(0, k)]);
    let m = rbd::crba(&model, &mut data, &q).clone();
    let minv = m.try_inverse().unwrap();
    let lambda = (&jac * &minv * jac.transpose()).try_inverse().unwrap();
    let w2 = &minv * jac.transpose() * lambda * &jac * &qd;
    let p_conf = w2.dot(&tau_q);
    let by_hand = period * (qd.dot(&tau_q) - p_conf);
    assert!((drawn - by_hand).abs() < 1e-13, "{drawn} vs {by_hand}");
    assert!(p_conf.abs() > 1e-3);
}

#[test]
fn the_valve_closes_as_the_tank_reaches_its_floor_and_the_ceiling_spills() {
    let q = DVector::from_vec(vec![0.6, 0.9]);
    // Moving along τ_q: the joint level would put energy in (q̇ᵀ N τ_q > 0).
    let (_, mut probe) = two_link("I", "");
    probe.step(&q, &DVector::zeros(2), 0.0).unwrap();
    let qd = probe.command().tau_joint_projected.clone() * 0.5;
    let power = {
        probe.step(&q, &qd, 0.0).unwrap();
        probe.command().tau_joint_projected.dot(&qd)
    };
    assert!(power > 0.0);
    let period = 0.005;
    // At its floor the valve shuts: nothing below Task 1 is applied.
    let (_, mut c) = two_link("I", "[tank]\ninitial = 0.1\nfloor = 0.1\n");
    c.step(&q, &qd, 0.0).unwrap();
    c.step(&q, &qd, period).unwrap();
    assert_eq!(c.command().tank_valve, 0.0);
    assert!(c.command().tau_joint_projected.iter().all(|x| *x == 0.0));
    // With half a period's draw of room, it opens halfway.
    let initial = 0.1 + 0.5 * power * period;
    let (_, mut c) = two_link("I", &format!("[tank]\ninitial = {initial}\nfloor = 0.1\n"));
    c.step(&q, &qd, 0.0).unwrap();
    let open = c.command().tau_joint_projected.clone();
    // The same state again: the first period did no work (q did not move).
    c.step(&q, &qd, period).unwrap();
    assert!((c.command().tank_valve - 0.5).abs() < 1e-12);
    assert!((&c.command().tau_joint_projected - open * 0.5).norm() < 1e-12);
    // Moving against τ_q returns energy; beyond the ceiling it is spilled.
    let (_, mut c) = two_link("I", "[tank]\ninitial = 1.0\nceiling = 1.0\n");
    let back = -&qd;
    c.step(&q, &back, 0.0).unwrap();
    let q_next = &q + &back * period;
    c.step(&q_next, &back, period).unwrap();
    assert_eq!(c.command().tank_energy, Some(1.0));
    assert!(c.tank.as_ref().unwrap().spilled() > 0.0);
    // A new motion refills it.
    c.reset();
    assert_eq!(c.tank.as_ref().unwrap().energy(), 1.0);
}

#[test]
fn every_key_changes_what_it_names_and_bad_values_are_refused() {
    let (_, c) = two_link("I", "");
    assert!(c.tank.is_none(), "no [tank]: none");
    let (_, c) = two_link("I", "[tank]\n");
    let t = c.tank.unwrap();
    assert_eq!((t.initial, t.floor, t.ceiling), (1.0, 0.1, 10.0));
    for (key, value, get) in [
        (
            "initial",
            2.5,
            (|t: &EnergyTank| t.initial) as fn(&EnergyTank) -> f64,
        ),
        ("floor", 0.5, |t: &EnergyTank| t.floor),
        ("ceiling", 4.0, |t: &EnergyTank| t.ceiling),
    ] {
        let (_, c) = two_link("I", &format!("[tank]\n{key} = {value}\n"));
        assert_eq!(get(c.tank.as_ref().unwrap()), value, "{key}");
    }
    let model = rbd::builtin::planar_chain(2, 1.0, 1.0);
    for (text, needle) in [
        ("[tank]\ninitial = -1.0\n", "tank.initial"),
        ("[tank]\nfloor = 2.0\n", "floor ≤ initial ≤ ceiling"),
        ("[tank]\ninitial = 20.0\n", "floor ≤ initial ≤ ceiling"),
        ("[tank]\nceiling = inf\n", "tank.ceiling"),
    ] {
        let e = ControllerConfig::from_toml(text)
            .and_then(|c| c.build(&model))
            .unwrap_err()
            .to_string();
        assert!(e.contains(needle), "{text}: {e}");
    }
    let e = ControllerConfig::from_toml("[tank]\nsize = 3.0\n")
        .unwrap_err()
        .to_string();
    assert!(e.contains("size"), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn a_tank_that_never_empties_changes_no_torque(
        q in proptest::collection::vec(-2.5f64..2.5, 7),
        qd in proptest::collection::vec(-1.0f64..1.0, 7),
        kq in 0.5f64..50.0,
        w in prop::sample::select(vec!["0", "I", "M", "B", "K"]),
    ) {
        let model = rbd::builtin::iiwa7(0.06);
        let mut cfg = ControllerConfig::generic(&model);
        cfg.joint.stiffness = vec![kq; 7];
        cfg.joint.damping = Some(vec![0.1 * kq; 7]);
        cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
        let mut plain = cfg.build(&model).unwrap();
        cfg.tank = Some(TankConfig { initial: 1e9, floor: 0.0, ceiling: 1e12 });
        let mut tanked = cfg.build(&model).unwrap();
        let q = DVector::from_vec(q);
        let qd = DVector::from_vec(qd);
        for k in 0..4 {
            let qk = &q + &qd * (0.005 * k as f64);
            plain.step(&qk, &qd, 0.005 * k as f64).unwrap();
            tanked.step(&qk, &qd, 0.005 * k as f64).unwrap();
            prop_assert_eq!(&plain.command().tau, &tanked.command().tau);
            prop_assert_eq!(tanked.command().tank_valve, 1.0);
        }
    }
}
