//! One controller step (FK, Jacobian, M(q) and its Cholesky where needed, projection, all
//! impedances, gravity, the damping guard) on the iiwa7, for each W and both nullspace
//! dimensions, and without the guard for the 6D task.
//! Run: cargo bench -p control --bench step

use control::{ControllerConfig, WeightingSpec};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::DVector;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let model = rbd::builtin::iiwa7(0.06);
    let q0 = rbd::builtin::iiwa7_home();
    let qs: Vec<DVector<f64>> = (0..32)
        .map(|k| q0.map(|x| x + 0.01 * (k as f64).sin()))
        .collect();
    let qd = DVector::from_element(7, 0.05);
    let mut g = c.benchmark_group("controller_step");
    for (dims, dim) in [(6, "1d"), (3, "4d")] {
        for w in ["0", "I", "M", "B", "K"] {
            // The generic controller on the 6D pose (1D nullspace) or the translation (4D).
            let mut cfg = ControllerConfig::generic(&model);
            cfg.task.directions.truncate(dims);
            cfg.task.stiffness.truncate(dims);
            if let Some(b) = cfg.task.damping.as_mut() {
                b.truncate(dims);
            }
            cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
            // With the damping guard (the generic controller's default) and, for the 6D task,
            // without it (the cost of the guard: for W ≠ M it factors M).
            for guard in [true, false] {
                if !guard && dims != 6 {
                    continue;
                }
                cfg.limits.damping_rate = Some(if guard { 1.0 } else { 0.0 });
                let mut ctl = cfg.build(&model).unwrap();
                let mut k = 0;
                let name = format!("{dim}_W={w}{}", if guard { "" } else { "_unguarded" });
                g.bench_function(name, |b| {
                    b.iter(|| {
                        k = (k + 1) % 32;
                        ctl.step(black_box(&qs[k]), &qd, k as f64 * 0.005).unwrap();
                        black_box(ctl.command().tau[0]);
                    })
                });
            }
        }
    }
    g.finish();
    // One step of the generic controller (6D task on the tip) on generated spatial chains.
    let mut g = c.benchmark_group("chain_step");
    for n in [7usize, 15, 30, 60] {
        let model = rbd::load_urdf_str(&rbd::builtin::spatial_chain_urdf(n), "chain").unwrap();
        let qs: Vec<DVector<f64>> = (0..32)
            .map(|k| DVector::from_fn(n, |j, _| 0.3 + 0.01 * ((k * n + j) as f64).sin()))
            .collect();
        let qd = DVector::from_element(n, 0.05);
        for w in ["I", "M"] {
            let mut cfg = ControllerConfig::generic(&model);
            cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
            let mut ctl = cfg.build(&model).unwrap();
            let mut k = 0;
            g.bench_function(format!("W={w}/{n}"), |b| {
                b.iter(|| {
                    k = (k + 1) % 32;
                    ctl.step(black_box(&qs[k]), &qd, k as f64 * 0.005).unwrap();
                    black_box(ctl.command().tau[0]);
                })
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
