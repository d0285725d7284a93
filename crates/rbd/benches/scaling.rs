//! The algorithms on generated spatial chains of 7, 15, 30 and 60 joints
//! (`builtin::spatial_chain_urdf`), side by side with Pinocchio on the same URDFs
//! (`bash bench/scaling.sh`). Run alone: cargo bench -p rbd --bench scaling

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rbd::*;
use std::hint::black_box;

mod common;
use common::states;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("chain");
    for n in [7usize, 15, 30, 60] {
        let model = load_urdf_str(&builtin::spatial_chain_urdf(n), "chain").unwrap();
        let mut data = Data::new(&model);
        let tip = model.frame_id("tip").unwrap();
        let (qs, vs, as_) = (states(n, 64, 1), states(n, 64, 2), states(n, 64, 3));
        let mut k = 0usize;
        let mut next = || {
            k = (k + 1) % 64;
            k
        };
        g.bench_function(BenchmarkId::new("fk_jacobian", n), |b| {
            b.iter(|| {
                let i = next();
                compute_frame_jacobian(&model, &mut data, black_box(&qs[i]), tip, Reference::Base);
                black_box(data.jacobian[(0, 0)]);
            })
        });
        g.bench_function(BenchmarkId::new("rnea", n), |b| {
            b.iter(|| {
                let i = next();
                black_box(rnea(&model, &mut data, &qs[i], &vs[i], &as_[i])[0]);
            })
        });
        g.bench_function(BenchmarkId::new("crba", n), |b| {
            b.iter(|| black_box(crba(&model, &mut data, &qs[next()])[(0, 0)]))
        });
        g.bench_function(BenchmarkId::new("aba", n), |b| {
            b.iter(|| {
                let i = next();
                black_box(aba(&model, &mut data, &qs[i], &vs[i], &as_[i])[0]);
            })
        });
        g.bench_function(BenchmarkId::new("minv", n), |b| {
            b.iter(|| black_box(minv(&model, &mut data, &qs[next()]).unwrap()[(0, 0)]))
        });
        g.bench_function(BenchmarkId::new("minv_articulated", n), |b| {
            b.iter(|| {
                forward_kinematics(&model, &mut data, &qs[next()]);
                minv_articulated(&model, &mut data).unwrap();
                black_box(data.mass_inverse[(0, 0)]);
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
