//! Prints the URDF of a generated spatial chain of N revolute joints (axes z, y, x in turn, links
//! of 1/N m and 1/N kg as thin rods along z, a `tip` frame at the end), for the scaling
//! benchmarks on both sides: `cargo run --release -p rbd --example chain_urdf -- 30 > chain30.urdf`.

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .filter(|n| *n >= 1)
        .unwrap_or_else(|| {
            eprintln!("usage: chain_urdf N (N ≥ 1)");
            std::process::exit(2)
        });
    print!("{}", rbd::builtin::spatial_chain_urdf(n));
}
