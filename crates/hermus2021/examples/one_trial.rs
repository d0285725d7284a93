//! Runs one trial and prints its summary: `cargo run --release -p hermus2021 --example one_trial -- I 1d standard ideal [constrained]`.
use hermus2021::experiment::crank::*;
use sim::PlantKind;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let get = |i: usize, d: &str| a.get(i).cloned().unwrap_or_else(|| d.to_string());
    let condition = Condition {
        weighting: get(1, "I").parse().expect("0, I, M, B or K"),
        nullspace: if get(2, "1d") == "1d" {
            Nullspace::OneD
        } else {
            Nullspace::FourD
        },
        controller: match get(3, "standard").as_str() {
            "fast" => ControllerKind::Fast,
            "low" => ControllerKind::Low,
            _ => ControllerKind::Standard,
        },
        constrained: get(5, "") == "constrained",
        plant: if get(4, "ideal") == "ideal" {
            PlantKind::Ideal
        } else {
            PlantKind::Hardware
        },
        seed: 1,
        replicate: 0,
    };
    let mut cfg = condition.job();
    cfg.config.record_every = 0;
    let t0 = std::time::Instant::now();
    match run_trial(&cfg, &mut |_| {}) {
        Ok(r) => println!("{:.3} s wall\n{:#?}", t0.elapsed().as_secs_f64(), r.summary),
        Err(e) => println!("error: {e}"),
    }
}
