//! The built-in Exp[licit] iiwa7 against the numbers its source states
//! (`shared/data/iiwa7-explicit.md`, computed there with Pinocchio from the toolbox's parameters).

use nalgebra::DMatrix;
use rbd::builtin;

#[test]
fn explicit_iiwa7_natural_frequencies_match_the_data_file() {
    let model = builtin::iiwa7_explicit(0.06);
    assert_eq!(model.nv(), 7);
    let mut data = rbd::Data::new(&model);
    let m = rbd::crba(&model, &mut data, &builtin::iiwa7_q0()).clone();
    let kq = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        10.0, 10.0, 10.0, 10.0, 5.0, 5.0, 1.0,
    ]));
    let f = rbd::natural_frequencies(&m, &kq).expect("M is SPD");
    let expected = [0.292, 0.399, 0.743, 1.004, 2.483, 3.690, 7.133];
    for (a, b) in f.iter().zip(expected) {
        assert!((a - b).abs() < 6e-4, "{f:?} vs {expected:?}");
    }
}

#[test]
fn explicit_iiwa7_mass_and_flange() {
    let model = builtin::iiwa7_explicit(0.0);
    let total: f64 = model.inertias.iter().map(|i| i.mass).sum();
    assert!((total - 19.4348).abs() < 1e-9, "total mass {total}");
    // At q = 0 the flange sits above the base: Σ z increments + 0.0314.
    let q = nalgebra::DVector::zeros(7);
    let tool = model.frame_id("tool").unwrap();
    let p = rbd::frame_pose_at(&model, tool, &q).translation;
    let z = 0.1525 + 0.1875 + 0.2125 + 0.1875 + 0.2125 + 0.1875 + 0.0796 + 0.0314;
    assert!(
        (p.z - z).abs() < 1e-12 && p.x.abs() < 1e-12 && p.y.abs() < 1e-12,
        "{p}"
    );
    assert!(builtin::by_name("iiwa7-explicit", 0.06).is_some());
    assert!(builtin::by_name("ur5", 0.06).is_none());
}
