//! The built-in Exp[licit] iiwa7 against the numbers its source states (`docs/models.md`).

use rbd::builtin;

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
