//! Runs many controller steps, for profiling: `valgrind --tool=callgrind target/release/examples/profile_step`.
use control::{ControllerConfig, WeightingSpec};
use nalgebra::DVector;

fn main() {
    let w = std::env::args().nth(1).unwrap_or_else(|| "M".into());
    let model = rbd::builtin::iiwa7(0.06);
    let mut cfg = ControllerConfig::generic(&model);
    cfg.projector.weighting = WeightingSpec::Name(w.parse().expect("a weighting: 0, I, M, B or K"));
    let mut c = cfg.build(&model).unwrap();
    let q0 = rbd::builtin::iiwa7_home();
    let qd = DVector::from_element(7, 0.05);
    let mut acc = 0.0;
    for k in 0..20000 {
        let q = q0.map(|x| x + 1e-3 * (k % 17) as f64);
        c.step(&q, &qd, k as f64 * 0.005).unwrap();
        acc += c.command().tau[0];
    }
    println!("{acc}");
}
