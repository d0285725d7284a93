//! Many CRBA calls on the iiwa7, for profiling: `perf record target/release/examples/profile_crba`.
fn main() {
    let model = rbd::builtin::iiwa7(0.06);
    let mut data = rbd::Data::new(&model);
    let q0 = rbd::builtin::iiwa7_home();
    let mut acc = 0.0;
    for k in 0..3_000_000 {
        let q = q0.map(|x| x + 1e-3 * (k % 17) as f64);
        acc += rbd::crba(&model, &mut data, &q)[(0, 0)];
    }
    println!("{acc}");
}
