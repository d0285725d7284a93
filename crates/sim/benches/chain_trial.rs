//! A general trial (13 s simulated, the model's generic controller along its default circle,
//! the hardware-like plant, nothing recorded) on generated spatial chains of 7, 15, 30 and 60
//! joints: how a whole trial scales with n (bench/scaling.sh puts it beside the algorithms').
//! The ideal plant is not used: without rotor inertia the generic controller's sampled damping
//! on the chain's light distal links is unstable at 5 ms (BENCHMARKS.md, "Scaling").
//! Run: cargo bench -p sim --bench chain_trial

use criterion::{criterion_group, criterion_main, Criterion};
use sim::{run_trial, TrialConfig};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("chain_trial");
    g.sample_size(10);
    let dir = std::env::temp_dir().join(format!("redundancy-chain-trial-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for n in [7usize, 15, 30, 60] {
        let path = dir.join(format!("chain{n}.urdf"));
        std::fs::write(&path, rbd::builtin::spatial_chain_urdf(n)).unwrap();
        let mut cfg = TrialConfig::new(path.to_str().unwrap(), 13.0);
        cfg.plant.insert("kind".into(), "hardware".into());
        cfg.record_every = 0;
        let probe = run_trial(&cfg, &mut |_| {}).unwrap().summary;
        eprintln!(
            "chain {n}: {} integration steps ({} rejected), task RMSE {:?} m",
            probe.counts.physics_steps, probe.counts.rejected_steps, probe.measures.task_rmse_m
        );
        g.bench_function(format!("hardware_13s/{n}"), |b| {
            b.iter(|| {
                black_box(
                    run_trial(&cfg, &mut |_| {})
                        .unwrap()
                        .summary
                        .counts
                        .physics_steps,
                )
            })
        });
    }
    g.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, bench);
criterion_main!(benches);
