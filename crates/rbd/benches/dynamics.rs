//! Criterion benchmarks of the iiwa7 algorithms, side by side with bench/pinocchio_bench.cpp.
//! Run: cargo bench -p rbd --bench dynamics

use criterion::{criterion_group, criterion_main, Criterion};
use rbd::*;
use std::hint::black_box;

mod common;
use common::states;

fn bench(c: &mut Criterion) {
    let model = builtin::iiwa7(builtin::DEFAULT_TOOL_LENGTH);
    let mut data = Data::new(&model);
    let tool = model.frame_id("tool").unwrap();
    // One seed for all three, as before: q, q̇ and q̈ are the same vectors.
    let qs = states(7, 64, 0x2545_f491_4f6c_dd1d);
    let (vs, as_) = (qs.clone(), qs.clone());
    let mut k = 0usize;
    let mut next = || {
        k = (k + 1) % 64;
        k
    };
    let mut g = c.benchmark_group("iiwa7");
    g.bench_function("fk", |b| {
        b.iter(|| forward_kinematics(&model, &mut data, black_box(&qs[next()])))
    });
    g.bench_function("fk_jacobian", |b| {
        b.iter(|| {
            let i = next();
            compute_frame_jacobian(&model, &mut data, black_box(&qs[i]), tool, Reference::Base);
            black_box(data.jacobian[(0, 0)]);
        })
    });
    g.bench_function("rnea", |b| {
        b.iter(|| {
            let i = next();
            black_box(rnea(&model, &mut data, &qs[i], &vs[i], &as_[i])[0]);
        })
    });
    g.bench_function("crba", |b| {
        b.iter(|| black_box(crba(&model, &mut data, &qs[next()])[(0, 0)]))
    });
    g.bench_function("aba", |b| {
        b.iter(|| {
            let i = next();
            black_box(aba(&model, &mut data, &qs[i], &vs[i], &as_[i])[0]);
        })
    });
    g.bench_function("minv", |b| {
        b.iter(|| black_box(minv(&model, &mut data, &qs[next()]).unwrap()[(0, 0)]))
    });
    // The factor M = L Lᵀ alone (the W = M projector's and the damping guard's), on the 64 M(q).
    let ms: Vec<_> = qs
        .iter()
        .map(|q| crba(&model, &mut data, q).clone())
        .collect();
    g.bench_function("cholesky", |b| {
        b.iter(|| {
            data.mass_matrix.copy_from(black_box(&ms[next()]));
            factor_mass_matrix(&mut data).unwrap();
            black_box(data.mass_cholesky[(6, 6)]);
        })
    });
    g.bench_function("gravity", |b| {
        b.iter(|| black_box(gravity(&model, &mut data, &qs[next()])[0]))
    });
    g.bench_function("nle", |b| {
        b.iter(|| {
            let i = next();
            black_box(nonlinear_effects(&model, &mut data, &qs[i], &vs[i])[0]);
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
