//! A whole slow trial (2 × 3 revolutions of 13 s = 78 s simulated) and one physics step.
//! Run: cargo bench -p hermus2021 --bench trial

use criterion::{criterion_group, criterion_main, Criterion};
use hermus2021::experiment::crank::*;
use nalgebra::DVector;
use sim::{FreeSpace, Plant, PlantKind, Simulator};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sim");
    g.sample_size(10);
    // Each plant at its default integration (the ideal one ROS34PW2 at a step a period), and
    // the ideal plant also at Dormand–Prince, the default before it.
    for (w, plant, dopri5) in [
        ("I", PlantKind::Ideal, false),
        ("I", PlantKind::Ideal, true),
        ("I", PlantKind::Hardware, false),
        ("M", PlantKind::Hardware, false),
    ] {
        let mut cfg = Condition {
            weighting: w.parse().unwrap(),
            nullspace: Nullspace::OneD,
            controller: ControllerKind::Standard,
            constrained: true,
            plant,
            seed: 1,
            replicate: 0,
        }
        .job();
        cfg.config.record_every = 0;
        if dopri5 {
            cfg.config.integrator = sim::IntegratorKind::Dopri5;
            cfg.config.physics_dt = sim::DEFAULT_STEP;
        }
        let name = if dopri5 { "_dopri5" } else { "" };
        g.bench_function(format!("slow_trial_78s_W={w}_{plant:?}{name}"), |b| {
            b.iter(|| {
                black_box(
                    run_trial(&cfg, &mut |_| {})
                        .unwrap()
                        .summary
                        .crank()
                        .rmse_mean,
                )
            })
        });
    }
    g.finish();
    let nominal = rbd::builtin::iiwa7(0.06);
    let plant = Plant::new(&nominal, &plant::ideal(), 0, 0);
    let frame = plant.model.frame_id("tool").unwrap();
    let mut s = Simulator::new(
        plant,
        Box::new(FreeSpace),
        frame,
        0.001,
        &hermus2021::experiment::table2::q0(),
        0,
    );
    s.qd.copy_from(&DVector::from_element(7, 0.1));
    s.plant.stops = sim::JointStops::none(7);
    c.bench_function("physics_step_rk4_1ms_free_arm", |b| {
        b.iter(|| {
            s.step().unwrap();
            black_box(s.q[0])
        })
    });
    // The plant alone over a slow trial's 78 s, from the state of bench/mujoco_bench.c (whose
    // 78 s of mj_step it is compared with): at the default integration, and at the linearly
    // implicit method a whole period a step (as the ideal plant runs; nothing stiff here: an
    // order-3 method that dissipates, BENCHMARKS.md).
    let mut free = s;
    let qd0 = DVector::from_vec(vec![0.3, -0.2, 0.4, 0.1, -0.5, 0.6, -0.8]);
    let q0 = hermus2021::experiment::table2::q0();
    let mut g = c.benchmark_group("sim");
    g.sample_size(10);
    for (name, integrator, dt) in [
        (
            "dopri5",
            sim::Integrator::Dopri5 {
                tolerance: sim::DEFAULT_TOLERANCE,
            },
            sim::DEFAULT_STEP,
        ),
        (
            "rosenbrock",
            sim::Integrator::Rosenbrock {
                tolerance: sim::ROSENBROCK_TOLERANCE,
            },
            0.005,
        ),
    ] {
        free.integrator = integrator;
        free.dt = dt;
        g.bench_function(format!("plant_78s_free_arm_{name}"), |b| {
            b.iter(|| {
                free.q.copy_from(&q0);
                free.qd.copy_from(&qd0);
                free.t = 0.0;
                for _ in 0..15_600 {
                    free.advance(0.005).unwrap();
                }
                black_box(free.q[0])
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
