//! One controller step, and one stack evaluation, allocate nothing.

use alloc_counter::allocations;
use control::*;
use nalgebra::DVector;

mod common;

#[global_allocator]
static GLOBAL: alloc_counter::Counting = alloc_counter::Counting;

#[test]
fn controller_step_does_not_allocate() {
    let model = rbd::builtin::iiwa7(0.06);
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_element(7, 0.1);
    for preset in [6, 3] {
        for w in ["0", "I", "M", "B", "K"] {
            let mut cfg = common::config(&model, preset);
            cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
            cfg.limits.torque_rate = Some(1e4);
            cfg.compensation.friction = Some(FrictionConfig {
                coulomb: vec![0.5; 7],
                viscous: vec![0.1; 7],
                velocity_scale: 0.01,
            });
            cfg.limit_avoidance = Some(LimitAvoidanceConfig::default());
            cfg.tank = Some(TankConfig::default());
            let mut c = cfg.build(&model).unwrap();
            let mut near_limit = q.clone();
            near_limit[3] = model.lower_limits()[3] + 0.01;
            let mut bad = q.clone();
            bad[0] = f64::NAN;
            let singular = DVector::zeros(7);
            let before = allocations();
            for k in 0..5 {
                c.step(&q, &qd, k as f64 * 0.005).unwrap();
                c.conflict_power(&qd).unwrap();
            }
            c.step(&near_limit, &qd, 0.9).unwrap();
            c.step(&bad, &qd, 1.0).unwrap_err();
            c.step(&singular, &qd, 1.1).unwrap(); // damped fallback
            let n = allocations() - before;
            assert_eq!(n, 0, "{preset}D task W={w}: {n} allocations");
        }
    }
}

#[test]
fn a_step_the_damping_guard_acts_in_does_not_allocate() {
    let model = rbd::builtin::iiwa7(0.06);
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_element(7, 0.1);
    for w in ["0", "I", "M"] {
        let mut cfg = common::config(&model, 6);
        cfg.projector.weighting = WeightingSpec::Name(w.parse().unwrap());
        for b in cfg.task.damping.as_mut().unwrap() {
            *b *= 30.0;
        }
        let mut c = cfg.build(&model).unwrap();
        c.step(&q, &qd, 0.0).unwrap();
        let before = allocations();
        for k in 1..5 {
            c.step(&q, &qd, k as f64 * 0.005).unwrap();
            assert!(c.command().damping_scale < 1.0);
            c.conflict_power(&qd).unwrap();
        }
        let n = allocations() - before;
        assert_eq!(n, 0, "W={w}: {n} allocations");
    }
}

#[test]
fn stack_does_not_allocate() {
    let model = rbd::builtin::iiwa7(0.06);
    let mut data = rbd::Data::new(&model);
    let tool = model.frame_id("tool").unwrap();
    let task = |dirs| TaskImpedance {
        frame: tool,
        directions: dirs,
        stiffness: nalgebra::Vector6::from_element(100.0),
        damping: nalgebra::Vector6::from_element(1.0),
        track_target_velocity: false,
    };
    let target = TargetSource::Fixed(Target::fixed(
        Default::default(),
        nalgebra::Matrix3::identity(),
    ));
    let levels = vec![
        Level::Task(task(rbd::Directions::TRANSLATION), target.clone()),
        Level::Task(task(rbd::Directions::from_rows(&[5]).unwrap()), target),
        Level::Joint(JointImpedance {
            stiffness: DVector::from_element(7, 1.0),
            damping: DVector::from_element(7, 0.1),
            rest: DVector::zeros(7),
            avoidance: None,
        }),
    ];
    let mut stack = Stack::new(
        levels,
        StackMethod::Augmented,
        WeightingMatrix::MassMatrix,
        7,
    )
    .unwrap();
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::zeros(7);
    let mut tau = DVector::zeros(7);
    let before = allocations();
    for _ in 0..3 {
        stack.torque(&model, &mut data, &q, &qd, 0.0, &mut tau);
    }
    assert_eq!(allocations() - before, 0);
}

#[test]
fn controller_step_with_an_intermediate_level_does_not_allocate() {
    let model = rbd::builtin::iiwa7(0.06);
    let text = "[task]\nframe = \"tool\"\ndirections = [\"x\", \"y\", \"z\"]\n\
                [[levels]]\nframe = \"link_4\"\ndirections = [\"x\", \"y\"]\n\
                [projector]\nweighting = \"M\"\n";
    let mut c = ControllerConfig::from_toml(text)
        .unwrap()
        .build(&model)
        .unwrap();
    let q = rbd::builtin::iiwa7_home();
    let qd = DVector::from_element(7, 0.1);
    c.step(&q, &qd, 0.0).unwrap();
    let before = allocations();
    for k in 1..6 {
        c.step(&q, &qd, k as f64 * 0.005).unwrap();
    }
    assert_eq!(allocations() - before, 0);
}
