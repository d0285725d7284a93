//! A default rest pose away from singularities: where a model's home leaves its generic task
//! singular (a straight elbow, aligned wrist axes), the fewest joints are moved to a pose whose
//! task Jacobian is well conditioned, within the joint limits.

use nalgebra::{DMatrix, DVector};
use rbd::{JointType, Model};

/// σ_min/σ_max of the task Jacobian below which a rest pose is singular (ours: 1e-2; a published
/// arm's home at 3.3e-3 still left gains sized there chattering in the 200 Hz loop,
/// `bench/example_robot_data.sh`).
pub const SINGULAR_REST: f64 = 1e-2;

/// σ_min/σ_max the search for a default rest stops at (ours): the first number of moved
/// joints whose best pose reaches it wins.
pub const WELL_CONDITIONED_REST: f64 = 0.05;

/// The moves a joint may make from home [deg] (clamped to a tenth of its range inside it).
const MOVES_DEG: [f64; 10] = [
    15.0, -15.0, 30.0, -30.0, 45.0, -45.0, 60.0, -60.0, 90.0, -90.0,
];

/// σ_min/σ_max of the rows `rows` of `frame`'s Jacobian (base axes) at q; 0 when it vanishes.
pub fn task_conditioning(model: &Model, frame: usize, rows: &[usize], q: &DVector<f64>) -> f64 {
    let mut data = rbd::Data::new(model);
    rbd::forward_kinematics(model, &mut data, q);
    rbd::frame_jacobian(model, &mut data, frame, rbd::Reference::Base);
    let j = DMatrix::from_fn(rows.len(), model.nv(), |i, k| data.jacobian[(rows[i], k)]);
    let sv = j.singular_values();
    let max = sv.max();
    if max > 0.0 {
        sv.min() / max
    } else {
        0.0
    }
}

/// The rows (0–5) the frame can move in near `home`, at most n: those it moves in at home or
/// at home + 0.3 rad on every joint (0.03 m prismatic, inside the limits). A direction lost at
/// a singular home (a straight elbow with aligned wrist axes takes one) is still one the task
/// must control.
fn generic_rows(model: &Model, frame: usize, home: &DVector<f64>) -> Vec<usize> {
    let n = model.nv();
    let nudged = DVector::from_fn(n, |j, _| {
        let joint = &model.joints[j];
        let step = if joint.joint_type == JointType::Prismatic {
            0.03
        } else {
            0.3
        };
        let q = home[j] + step;
        if q <= joint.limits.upper {
            q
        } else {
            (home[j] - step).max(joint.limits.lower)
        }
    });
    let mut data = rbd::Data::new(model);
    let mut rows = Vec::new();
    for q in [home, &nudged] {
        rbd::forward_kinematics(model, &mut data, q);
        rbd::frame_jacobian(model, &mut data, frame, rbd::Reference::Base);
        rows.extend(control::sizing::movable_rows(&data.jacobian, n));
    }
    rows.sort_unstable();
    rows.dedup();
    rows.truncate(n);
    rows
}

/// A rest for `model`'s generic task (its tip frame, the rows it can move at home) if home is
/// singular for it: the pose that moves one revolute joint (then two) from home by one of
/// ±15…90° inside its limits and conditions the task best, the first to reach
/// [`WELL_CONDITIONED_REST`] (else the best found, if better than home). `None` if home is
/// not singular or nothing better is found; else the pose, its conditioning and home's.
pub fn nonsingular_rest(model: &Model) -> Option<(DVector<f64>, f64, f64)> {
    let n = model.nv();
    let home = control::default_rest(model);
    let frame = model.tip_frame();
    let rows = generic_rows(model, frame, &home);
    let at_home = task_conditioning(model, frame, &rows, &home);
    if rows.is_empty() || at_home >= SINGULAR_REST {
        return None;
    }
    let moves = |j: usize| -> Vec<f64> {
        let joint = &model.joints[j];
        if joint.joint_type == JointType::Prismatic {
            return Vec::new();
        }
        let (lo, hi) = (joint.limits.lower, joint.limits.upper);
        let margin = if (hi - lo).is_finite() {
            0.1 * (hi - lo)
        } else {
            0.0
        };
        MOVES_DEG
            .iter()
            .map(|d| home[j] + d.to_radians())
            .filter(|q| *q >= lo + margin && *q <= hi - margin)
            .collect()
    };
    let mut best = (home.clone(), at_home);
    let consider = |best: &mut (DVector<f64>, f64), q: DVector<f64>| {
        let c = task_conditioning(model, frame, &rows, &q);
        if c > best.1 {
            *best = (q, c);
        }
    };
    for j in 0..n {
        for v in moves(j) {
            let mut q = home.clone();
            q[j] = v;
            consider(&mut best, q);
        }
    }
    if best.1 < WELL_CONDITIONED_REST {
        for j in 0..n {
            for k in j + 1..n {
                for a in moves(j) {
                    for b in moves(k) {
                        let mut q = home.clone();
                        (q[j], q[k]) = (a, b);
                        consider(&mut best, q);
                    }
                }
            }
        }
    }
    (best.1 > at_home).then_some((best.0, best.1, at_home))
}
