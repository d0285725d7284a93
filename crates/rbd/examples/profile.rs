//! Runs one algorithm many times, for instruction-count profiling:
//! `valgrind --tool=callgrind target/release/examples/profile crba`.
use nalgebra::DVector;

fn main() {
    let which = std::env::args().nth(1).unwrap_or_else(|| "crba".into());
    let model = rbd::builtin::iiwa7(0.06);
    let mut data = rbd::Data::new(&model);
    let qs: Vec<DVector<f64>> = (0..16)
        .map(|k| rbd::builtin::iiwa7_home().map(|x| x + 0.01 * k as f64))
        .collect();
    let v = DVector::from_element(7, 0.3);
    let mut acc = 0.0;
    for k in 0..100_000 {
        let q = &qs[k % 16];
        acc += match which.as_str() {
            "fk" => {
                rbd::forward_kinematics(&model, &mut data, q);
                data.body_poses[6].translation.x
            }
            "crba" => rbd::crba(&model, &mut data, q)[(0, 0)],
            "minv" => rbd::minv(&model, &mut data, q).unwrap()[(0, 0)],
            "aba" => rbd::aba(&model, &mut data, q, &v, &v)[0],
            "rnea" => rbd::rnea(&model, &mut data, q, &v, &v)[0],
            _ => panic!("unknown algorithm"),
        };
    }
    println!("{acc}");
}
