//! Nothing a trial accepts is ignored: every leaf of the crank trial's full configuration (as
//! `redundancy run --print-config` writes it, every plant, handle, sensor, client and
//! controller key explicit), each number and each element of a list moved and each switch
//! flipped, either changes the trial (its summary or series) or is refused with a message.
//! The keys whose effect is conditional on a state a short trial does not reach are listed
//! with that state, must be without effect here, and must act in that state.

use hermus2021::experiment::crank::*;
use sim::PlantKind;
use toml::{Table, Value};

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
        || {
            let mut t = base();
            plant::robot_joint_impedance(&mut t.config, 50.0);
            t
        },
    ),
    (
        "client.position_filter",
        "with a set point stiffness",
        || {
            let mut t = base();
            plant::robot_joint_impedance(&mut t.config, 50.0);
            t
        },
    ),
];

/// The trial: a short hardware-like crank condition (one motion of two revolutions of 4 s),
/// every sample recorded, unconstrained.
fn base() -> Trial {
    at(false)
}

fn at(constrained: bool) -> Trial {
    let mut t = Condition {
        weighting: Weighting::Identity,
        nullspace: Nullspace::OneD,
        controller: ControllerKind::Fast,
        constrained,
        plant: PlantKind::Hardware,
        seed: 1,
        replicate: 0,
    }
    .job();
    t.config.motions = 1;
    set_revolutions(&mut t.config, 2);
    t.config.record_every = 1;
    t
}

/// What a trial gives: its result, or its error's message.
fn outcome(t: &Trial) -> Result<sim::TrialResult, String> {
    run_trial(t, &mut |_| {}).map_err(|e| e.to_string())
}

/// The keys (`path` or `path[i]`) of `trial`'s configuration that, moved, leave its outcome
/// as it was (those refused when parsed are not: they are named by the parser). A string is
/// moved to each of the other names its parser lists, or to a name it does not know.
fn without_effect(trial: &Trial, only: Option<&str>) -> Vec<String> {
    let reference = outcome(trial);
    let table: Table = toml::from_str(&toml::to_string(&trial.config).unwrap()).unwrap();
    let mut all = Vec::new();
    leaves("", &Value::Table(table.clone()), &mut all);
    let mut ignored = Vec::new();
    for (path, index) in all.iter().filter(|(p, _)| only.is_none_or(|o| p == o)) {
        for value in moves(&table, path, *index) {
            let mut t = table.clone();
            *leaf(&mut t, path, *index) = value.clone();
            let Ok(config) = sim::TrialConfig::from_toml(&toml::to_string(&t).unwrap()) else {
                continue;
            };
            let moved = Trial {
                condition: trial.condition.clone(),
                config,
            };
            if outcome(&moved) == reference {
                ignored.push(match index {
                    Some(i) => format!("{path}[{i}]"),
                    None => format!("{path} = {value}"),
                });
            }
        }
    }
    ignored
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
    let key = |k: &String| k.split(['[', ' ']).next().unwrap().to_string();
    let ignored: Vec<String> = without_effect(&trial, None);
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
        let still: Vec<String> = without_effect(&reach(), Some(name));
        assert!(still.is_empty(), "{state}, {still:?} still without effect");
    }
}
