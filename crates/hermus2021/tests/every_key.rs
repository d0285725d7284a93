//! Nothing a trial accepts is ignored: every leaf of the crank trial's full configuration (as
//! `redundancy run --print-config` writes it, every plant, handle, sensor, client and
//! controller key explicit), each number and each element of a list moved and each switch
//! flipped, either changes the trial (its summary or series) or is refused with a message.
//! The keys whose effect is conditional on a state a short trial does not reach are listed
//! with that state, must be without effect here, and must act in that state.

use hermus2021::experiment::crank::*;
use sim::PlantKind;
use toml::{Table, Value};

mod common;

/// Keys that act only in a state this short trial does not reach: the key, the state, and
/// the trial in that state, where the key must act.
type Conditional = (&'static str, &'static str, fn() -> Trial);
const CONDITIONAL: [Conditional; 7] = [
    // The projector regularises only where its reciprocal condition falls below this floor.
    (
        "controller.projector.min_reciprocal_condition",
        "with the floor above the task's reciprocal condition",
        || {
            let mut t = base();
            let mut c = t.config.controller.clone().unwrap();
            c.projector.min_reciprocal_condition = 1.0;
            t.config.controller = Some(c);
            t
        },
    ),
    // A trial fails beyond this share of faulted control steps; none fault here.
    ("max_fault_share", "when control steps fault", || {
        let mut t = base();
        t.config.faults.nan_state_every = 80; // 1.25 % of the steps
        t
    }),
    // The handle's constraint acts only when the condition renders it.
    (
        "environment.params.constraint_radius",
        "when constrained",
        || at(true),
    ),
    (
        "environment.params.constraint_stiffness",
        "when constrained",
        || at(true),
    ),
    (
        "environment.params.constraint_damping",
        "when constrained",
        || at(true),
    ),
    // The robot's own joint impedance is off (no set point stiffness): its damping ratio
    // sizes a stiffness that is zero, and the set point it pulls to is not used.
    (
        "plant.setpoint_damping_ratio",
        "with a set point stiffness",
        with_setpoint_stiffness,
    ),
    (
        "client.position_filter",
        "with a set point stiffness",
        with_setpoint_stiffness,
    ),
];

/// The trial: a short hardware-like crank condition (W = I, fast: one motion of two
/// revolutions of 4 s), every sample recorded, unconstrained.
fn base() -> Trial {
    at(false)
}

fn at(constrained: bool) -> Trial {
    let mut t = common::short_trial("I", PlantKind::Hardware, constrained, ControllerKind::Fast);
    t.config.record_every = 1;
    t
}

/// The trial with the robot's own joint impedance on (50 N·m/rad about the client's set
/// point).
fn with_setpoint_stiffness() -> Trial {
    let mut t = base();
    plant::robot_joint_impedance(&mut t.config, 50.0);
    t
}

/// What a trial gives: its result, or its error's message.
type Outcome = Result<sim::TrialResult, String>;

/// A crank trial's outcome (its condition's checks, then the general trial).
fn crank(trial: &Trial) -> impl Fn(sim::TrialConfig) -> Outcome + '_ {
    move |config| {
        let t = Trial {
            condition: trial.condition.clone(),
            config,
        };
        run_trial(&t, &mut |_| {}).map_err(|e| e.to_string())
    }
}

/// A general trial's outcome.
fn general(config: sim::TrialConfig) -> Outcome {
    sim::run_trial(&config, &mut |_| {}).map_err(|e| e.to_string())
}

/// The keys (`path[i]`, or `path = value` for the value it was moved to) of `config` that,
/// moved, leave the outcome of `run` as it was (those refused when parsed are not: they are
/// named by the parser). A string is moved to each of the other names its parser lists, or
/// to a name it does not know.
fn without_effect(
    config: &sim::TrialConfig,
    run: impl Fn(sim::TrialConfig) -> Outcome,
    only: Option<&str>,
) -> Vec<String> {
    let reference = run(config.clone());
    let table: Table = toml::from_str(&toml::to_string(config).unwrap()).unwrap();
    let mut all = Vec::new();
    leaves("", &Value::Table(table.clone()), &mut all);
    let mut ignored = Vec::new();
    for (path, index) in all.iter().filter(|(p, _)| only.is_none_or(|o| p == o)) {
        for value in moves(&table, path, *index) {
            let mut t = table.clone();
            *leaf(&mut t, path, *index) = value.clone();
            let Ok(moved) = sim::TrialConfig::from_toml(&toml::to_string(&t).unwrap()) else {
                continue;
            };
            if run(moved) == reference {
                ignored.push(match index {
                    Some(i) => format!("{path}[{i}]"),
                    None => format!("{path} = {value}"),
                });
            }
        }
    }
    ignored
}

/// The key of an entry of [`without_effect`].
fn key(entry: &str) -> &str {
    entry.split(['[', ' ']).next().unwrap()
}

/// Every numeric, boolean or string leaf of `v` under `path`; lists of numbers element by
/// element.
fn leaves(path: &str, v: &Value, out: &mut Vec<(String, Option<usize>)>) {
    match v {
        Value::Table(t) => {
            for (k, v) in t {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                leaves(&p, v, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                if matches!(x, Value::Float(_) | Value::Integer(_)) {
                    out.push((path.to_string(), Some(i)));
                }
            }
        }
        Value::Float(_) | Value::Integer(_) | Value::Boolean(_) | Value::String(_) => {
            out.push((path.to_string(), None))
        }
        _ => {}
    }
}

/// The values a leaf is moved to: a float by half of itself (0.1 from zero), an integer by
/// one, a switch flipped; a string to every other name its parser lists, or, where any
/// string parses, to one nothing names.
fn moves(table: &Table, path: &str, index: Option<usize>) -> Vec<Value> {
    let mut t = table.clone();
    let v = leaf(&mut t, path, index);
    match v.clone() {
        Value::Float(0.0) => vec![Value::Float(0.1)],
        Value::Float(x) => vec![Value::Float(1.5 * x)],
        Value::Integer(i) => vec![Value::Integer(i + 1)],
        Value::Boolean(b) => vec![Value::Boolean(!b)],
        Value::String(current) => {
            let unknown = "no-such-name";
            *v = Value::String(unknown.into());
            match sim::TrialConfig::from_toml(&toml::to_string(&t).unwrap()) {
                Ok(_) => vec![Value::String(unknown.into())],
                Err(e) => names(&e)
                    .into_iter()
                    .filter(|n| *n != current)
                    .map(Value::String)
                    .collect(),
            }
        }
        _ => Vec::new(),
    }
}

/// The names an error lists: serde's "expected `a`, `b` or `c`", or ours, "is not a, b or c".
fn names(error: &str) -> Vec<String> {
    if let Some((_, list)) = error.split_once("expected") {
        return list
            .split('`')
            .skip(1)
            .step_by(2)
            .map(String::from)
            .collect();
    }
    match error.split_once("is not ") {
        Some((_, list)) => list
            .split(" (")
            .next()
            .unwrap()
            .split([',', ' '])
            .filter(|n| !n.is_empty() && *n != "or")
            .map(String::from)
            .collect(),
        None => Vec::new(),
    }
}

/// The leaf at `path` (element `index` of a list).
fn leaf<'t>(table: &'t mut Table, path: &str, index: Option<usize>) -> &'t mut Value {
    let (parents, last) = path.rsplit_once('.').unwrap_or(("", path));
    let mut t = table;
    for k in parents.split('.').filter(|k| !k.is_empty()) {
        t = t.get_mut(k).unwrap().as_table_mut().unwrap();
    }
    let v = t.get_mut(last).unwrap();
    match index {
        Some(i) => &mut v.as_array_mut().unwrap()[i],
        None => v,
    }
}

#[test]
fn every_key_of_the_full_configuration_changes_the_trial_or_is_refused() {
    let trial = base();
    let text = toml::to_string(&trial.config).unwrap();
    let mut all = Vec::new();
    leaves("", &toml::from_str::<Value>(&text).unwrap(), &mut all);
    assert!(all.len() > 100, "{} leaves", all.len());
    let ignored = without_effect(&trial.config, crank(&trial), None);
    let unexplained: Vec<&String> = ignored
        .iter()
        .filter(|k| !CONDITIONAL.iter().any(|c| c.0 == key(k)))
        .collect();
    assert!(
        unexplained.is_empty(),
        "accepted and without effect: {unexplained:?}"
    );
    for (name, state, reach) in CONDITIONAL {
        assert!(
            ignored.iter().any(|k| key(k) == name),
            "{name} is listed as acting only {state}, but acts here"
        );
        let t = reach();
        let still = without_effect(&t.config, crank(&t), Some(name));
        assert!(still.is_empty(), "{state}, {still:?} still without effect");
    }
}

/// Keys of a general trial that act only in a state it does not reach: the key, the state,
/// and the change that brings the trial there, where the key must act.
type GeneralConditional = (&'static str, &'static str, fn(&mut sim::TrialConfig));
const GENERAL_CONDITIONAL: [GeneralConditional; 4] = [
    (
        "controller.projector.min_reciprocal_condition",
        "with the floor above the task's reciprocal condition",
        |c| {
            let ctl = c.controller.as_mut().unwrap();
            ctl.projector.min_reciprocal_condition = 1.0;
        },
    ),
    (
        "client.position_filter",
        "with a set point stiffness",
        |c| {
            c.plant
                .insert("setpoint_stiffness".into(), vec![50.0; 7].into());
            c.plant.insert("setpoint_damping_ratio".into(), 0.7.into());
        },
    ),
    (
        "controller.limit_avoidance.zone",
        "with a joint in the zone",
        |c| {
            let ctl = c.controller.as_mut().unwrap();
            ctl.limit_avoidance = Some(toml::from_str("zone = 0.3").unwrap());
        },
    ),
    (
        "controller.limits.damping_rate",
        "where the damping guard's bound binds",
        |c| {
            let ctl = c.controller.as_mut().unwrap();
            ctl.limits.damping_rate = Some(0.01);
        },
    ),
];

/// Moves that leave a plane the same plane (its normal here is z): they must change nothing.
const SAME_PLANE: [(&str, &str); 3] = [
    (
        "environment.normal[2]",
        "the normal is a direction: its length is not read",
    ),
    (
        "environment.offset[0]",
        "a point of the plane moved within the plane",
    ),
    (
        "environment.offset[1]",
        "a point of the plane moved within the plane",
    ),
];

/// The general trial's sections the crank trial leaves out (a spring, a line, a plane, a
/// minimum-jerk path, the joint-limit zone, the limits' damping guard), on the hardware-like
/// plant: every key moved changes the trial or is refused, but for those that act only in a
/// state it does not reach, which act there.
#[test]
fn every_key_of_a_general_trial_changes_it_or_is_refused() {
    let model = rbd::builtin::by_name("iiwa7", 0.0).unwrap();
    for (environment, trajectory) in [
        (
            "kind = \"spring\"\nanchor = [0.01, 0.0, 0.0]\nstiffness = 500.0\ndamping = 20.0",
            "kind = \"line\"\nperiod = 1.0\ndisplacement = [0.05, 0.0, 0.02]",
        ),
        (
            "kind = \"plane\"\noffset = [0.0, 0.0, 0.01]",
            "kind = \"minimum_jerk\"\nduration = 0.5\ndisplacement = [0.0, 0.05, 0.0]",
        ),
    ] {
        let what = format!("{environment} / {trajectory}").replace('\n', ", ");
        let text = format!(
            "duration = 1.0\n[robot]\nmodel = \"iiwa7\"\n[plant]\nkind = \"hardware\"\n[environment]\n{environment}\n"
        );
        let mut c = sim::TrialConfig::from_toml(&text).unwrap();
        let mut ctl = c.controller_config(&model);
        ctl.trajectory = toml::from_str(trajectory).unwrap();
        ctl.limit_avoidance = Some(toml::from_str("zone = 0.1").unwrap());
        c.controller = Some(ctl);
        let ignored = without_effect(&c, general, None);
        let unexplained: Vec<&String> = ignored
            .iter()
            .filter(|k| !GENERAL_CONDITIONAL.iter().any(|g| g.0 == key(k)))
            .filter(|k| !SAME_PLANE.iter().any(|p| p.0 == k.as_str()))
            .collect();
        if environment.contains("plane") {
            for (k, why) in SAME_PLANE {
                assert!(ignored.iter().any(|i| i == k), "{k} acts, though {why}");
            }
        }
        assert!(
            unexplained.is_empty(),
            "{what}: accepted and without effect: {unexplained:?}"
        );
        for (name, state, reach) in GENERAL_CONDITIONAL {
            let mut there = c.clone();
            reach(&mut there);
            let still = without_effect(&there, general, Some(name));
            assert!(
                still.is_empty(),
                "{what}: {state}, {still:?} still without effect"
            );
        }
    }
}
