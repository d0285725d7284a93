//! The paper's open question: does a larger nullspace make plain impedance superposition as good
//! as projection, and how does that scale with the number of joints?
//!
//! Quasi-static, as the paper's standard condition and Appendix B are: the arm follows a slowly
//! moving target through static equilibria of τ_task(q) + P τ_q(q) = 0 (no gravity; on the iiwa7
//! gravity is compensated exactly), solved by Newton continuation along one revolution of a
//! 0.1 m circle about the end-effector's position at the rest pose. P is the identity
//! (superposition), an exact nullspace projector (at equilibrium N τ_q = 0 for every W, so W = I
//! and W = M coincide quasi-statically: they differ only in the dynamics), or franka_ros's
//! always-damped pseudo-inverse N_λ = I − Jᵀ (J Jᵀ + λ² I)⁻¹ J, λ = 0.2. Measures: the task's
//! RMSE in the controlled translational directions, the joint impedance's own error, and the
//! energy the joint impedance pushes through the task, ∫ |P_conf| dt with
//! P_conf = ẋᵀ Λ J M⁻¹ τ₂ (Dietrich et al., RA-L 2017; `docs/conflict-power.md`), τ₂
//! the joint level's torque as applied, ẋ the task velocity along the path.

use control::{JointImpedance, Target, TaskImpedance};
use nalgebra::{DMatrix, DVector, Vector3, Vector6};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use rbd::{Directions, Model, Reference};
use serde::Serialize;

pub mod dynamic;
mod output;
pub use output::write;

/// The damping λ of franka_ros's `cartesian_impedance_example_controller` pseudo-inverse.
pub const FRANKA_LAMBDA: f64 = 0.2;
/// The paper's 'small' position difference (§III-E) [m].
pub const SMALL_M: f64 = 1.5e-3;
/// … and force difference [N].
pub const SMALL_N: f64 = 1.0;
/// Samples per revolution.
const SAMPLES: usize = 120;
/// The circle's radius [m] and the nominal period of a revolution [s] (for P_conf; the
/// integrated energy of a quasi-static path does not depend on it).
const RADIUS: f64 = 0.1;
const PERIOD: f64 = 13.0;

/// How the joint impedance is composed with the task.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Method {
    /// W⁻¹ = 0: τ = τ_task + τ_q.
    Superposition,
    /// Any exact projector (W = I, M, …): τ = τ_task + N τ_q.
    Projection,
    /// franka_ros: τ = τ_task + N_λ τ_q.
    DampedPseudoInverse,
}

impl Method {
    /// All three.
    pub const ALL: [Method; 3] = [
        Method::Superposition,
        Method::Projection,
        Method::DampedPseudoInverse,
    ];

    /// As text.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Superposition => "superposition",
            Method::Projection => "projection (any W)",
            Method::DampedPseudoInverse => "damped pseudo-inverse (λ = 0.2)",
        }
    }
}

/// One arm and task of the study.
#[derive(Clone, Debug)]
pub struct Case {
    /// Arm family, e.g. `planar, 2D task` or `iiwa7`.
    pub family: String,
    /// Joints.
    pub n: usize,
    /// Controlled rows of the 6-row Jacobian.
    pub rows: Vec<usize>,
    /// Rest pose index.
    pub pose: usize,
    /// Scale of the joint stiffness.
    pub kq_scale: f64,
}

/// One row of `nullspace.csv`.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// Arm family.
    pub family: String,
    /// Joints.
    pub n: usize,
    /// Task dimension.
    pub task_dims: usize,
    /// n − task dimension.
    pub nullspace_dim: usize,
    /// Method.
    pub method: &'static str,
    /// Joint stiffness scale.
    pub kq_scale: f64,
    /// Rest pose.
    pub pose: usize,
    /// Task RMSE in the controlled translational directions [m] (`None`: no equilibrium path).
    pub task_rmse_m: Option<f64>,
    /// Its worst sample [m].
    pub task_peak_m: Option<f64>,
    /// RMS of |q − q₀| [rad].
    pub joint_rmse_rad: Option<f64>,
    /// ∫ |P_conf| dt over the revolution [J].
    pub conflict_energy_j: Option<f64>,
    /// RMSE of f_expected − f_n against the circular constraint over the revolution [N]
    /// (`None` for a task that does not control both x and y, or without an equilibrium path).
    pub force_rmse_n: Option<f64>,
    /// The largest excursion of the free path beyond a joint limit [rad] (0: within the
    /// limits throughout; a real arm would stop there). `None` without a path.
    pub limit_excess_rad: Option<f64>,
}

/// The circular constraint of the forceful condition: radius [m] and normal stiffness [N/m],
/// the InMotion's (docs/design.md §4), about the circle's centre.
const CONSTRAINT_RADIUS: f64 = 0.08;
const CONSTRAINT_STIFFNESS: f64 = 2500.0;

/// A two-sided circular constraint in x–y about `center` with stiffness `k` (0: off).
#[derive(Clone, Copy)]
struct Constraint {
    center: Vector3<f64>,
    k: f64,
}

impl Constraint {
    /// The force on the end-effector at `p` and its normal component f_n = k (ρ − r_c), the
    /// push the end-effector exerts outward.
    fn force(&self, p: &Vector3<f64>) -> (Vector3<f64>, f64) {
        let d = Vector3::new(p.x - self.center.x, p.y - self.center.y, 0.0);
        let rho = d.norm();
        if rho < 1e-12 || self.k == 0.0 {
            return (Vector3::zeros(), 0.0);
        }
        let f_n = self.k * (rho - CONSTRAINT_RADIUS);
        (-d / rho * f_n, f_n)
    }
}

/// The arm of a case: the model, the task frame, the gains and the rest pose.
struct Arm {
    model: Model,
    frame: usize,
    task: TaskImpedance,
    joint: JointImpedance,
}

fn arm(case: &Case, seed: u64) -> Arm {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ (case.n as u64) << 8 ^ case.pose as u64);
    let (model, kx, kq, q0) = if case.family.starts_with("iiwa7") {
        let model = rbd::builtin::iiwa7_explicit(rbd::builtin::DEFAULT_TOOL_LENGTH);
        let preset = crate::experiment::table2::preset("paper-1d").expect("preset");
        let kx = Vector6::new(1800.0, 1800.0, 2000.0, 260.0, 260.0, 100.0);
        let q0 = DVector::from_fn(7, |j, _| {
            let d = if case.pose == 0 {
                0.0
            } else {
                rng.random_range(-0.25..0.25)
            };
            crate::experiment::table2::q0()[j] + d
        });
        (model, kx, DVector::from_vec(preset.joint.stiffness), q0)
    } else {
        let n = case.n;
        let model = rbd::builtin::planar_chain(n, 1.0, 1.0);
        // Table IV: 500 N/m, 10 N·m/rad, 5 N·m/rad per joint. The rest pose is the same kind of
        // shape whatever n: an arc turning by Θ ∈ [2.5, 3.5] rad in all (its chord, where the
        // circle is centred, lies 0.56–0.76 m from the base, so the circle stays reachable),
        // each joint's share Θ/n perturbed by up to ±30 %, the base turned at random.
        let turn: f64 = rng.random_range(2.5..3.5) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
        let q0 = DVector::from_fn(n, |j, _| {
            let share = turn / n as f64 * rng.random_range(0.7..1.3);
            if j == 0 {
                rng.random_range(-std::f64::consts::PI..std::f64::consts::PI) + share / 2.0
            } else {
                share
            }
        });
        (
            model,
            Vector6::new(500.0, 500.0, 0.0, 0.0, 0.0, 10.0),
            DVector::from_element(n, 5.0),
            q0,
        )
    };
    let n = model.nv();
    let frame = model.tip_frame();
    let directions = Directions::from_rows(&case.rows).expect("rows");
    let task = TaskImpedance {
        frame,
        directions,
        stiffness: kx,
        damping: Vector6::zeros(),
        track_target_velocity: false,
    };
    let joint = JointImpedance {
        stiffness: kq * case.kq_scale,
        damping: DVector::zeros(n),
        rest: q0,
        avoidance: None,
    };
    Arm {
        model,
        frame,
        task,
        joint,
    }
}

impl Arm {
    /// (x, J_s) at q: the frame's pose and the controlled rows of its Jacobian.
    fn jacobian(&self, data: &mut rbd::Data, q: &DVector<f64>) -> (rbd::Pose, DMatrix<f64>) {
        let pose = rbd::compute_frame_jacobian(&self.model, data, q, self.frame, Reference::Base);
        let rows: Vec<usize> = self.task.directions.rows().collect();
        let js = DMatrix::from_fn(rows.len(), q.len(), |i, j| data.jacobian[(rows[i], j)]);
        (pose, js)
    }

    /// The joint level's torque as applied: τ_q, N τ_q or N_λ τ_q.
    fn joint_torque(
        &self,
        method: Method,
        js: &DMatrix<f64>,
        tau_q: &DVector<f64>,
    ) -> DVector<f64> {
        let lambda2 = match method {
            Method::Superposition => return tau_q.clone(),
            Method::Projection => 0.0,
            Method::DampedPseudoInverse => FRANKA_LAMBDA * FRANKA_LAMBDA,
        };
        let a = js * js.transpose() + DMatrix::identity(js.nrows(), js.nrows()) * lambda2;
        match a.cholesky() {
            Some(c) => tau_q - js.transpose() * c.solve(&(js * tau_q)),
            None => tau_q.clone(),
        }
    }

    /// The static torque balance at q, with the constraint's force if any.
    fn residual(
        &self,
        data: &mut rbd::Data,
        q: &DVector<f64>,
        target: &Target,
        method: Method,
        env: Option<Constraint>,
    ) -> DVector<f64> {
        let n = q.len();
        let zero = DVector::zeros(n);
        let (pose, js) = self.jacobian(data, q);
        let jac = data.jacobian.clone();
        let (mut tau_task, mut tau_q) = (DVector::zeros(n), DVector::zeros(n));
        self.task.torque(&jac, &pose, &zero, target, &mut tau_task);
        self.joint.torque(q, &zero, &mut tau_q);
        let mut r = tau_task + self.joint_torque(method, &js, &tau_q);
        if let Some(c) = env {
            let (f, _) = c.force(&pose.translation);
            for j in 0..n {
                r[j] += jac[(0, j)] * f.x + jac[(1, j)] * f.y;
            }
        }
        r
    }

    /// Damped Newton from `q` on the static balance with a central-difference Jacobian.
    fn solve(
        &self,
        data: &mut rbd::Data,
        q: &DVector<f64>,
        target: &Target,
        method: Method,
        env: Option<Constraint>,
    ) -> Option<DVector<f64>> {
        let mut f = |q: &DVector<f64>| self.residual(data, q, target, method, env);
        match rbd::damped_newton(&mut f, q.clone(), 1e-10, 40, 1e-6) {
            Ok((q, r)) if r < 1e-8 => Some(q),
            _ => None,
        }
    }
}

/// P_conf = ẋᵀ Λ J M⁻¹ τ₂ with ẋ = J q̇ and Λ = (J M⁻¹ Jᵀ)⁻¹: the power that the task's motion
/// pushes through the joint level's torque τ₂ [W]. It pairs a velocity with a force, so it
/// does not depend on the units or the scaling of the task coordinates.
pub fn conflict_power(
    js: &DMatrix<f64>,
    mass: &DMatrix<f64>,
    tau2: &DVector<f64>,
    qd: &DVector<f64>,
) -> f64 {
    let Some(m) = mass.clone().cholesky() else {
        return f64::NAN;
    };
    let minv_jt = m.solve(&js.transpose());
    let Some(a) = (js * &minv_jt).cholesky() else {
        return f64::NAN;
    };
    let xd = js * qd;
    // ẋᵀ Λ (J M⁻¹ τ₂) = (Λ ẋ)ᵀ (J M⁻¹ τ₂); J M⁻¹ τ₂ = (M⁻¹ Jᵀ)ᵀ τ₂.
    a.solve(&xd).dot(&(minv_jt.transpose() * tau2))
}

/// One case, every method: its rows.
pub fn run_case(case: &Case, seed: u64) -> Vec<Row> {
    let arm = arm(case, seed);
    let mut data = rbd::Data::new(&arm.model);
    let q0 = arm.joint.rest.clone();
    let start = rbd::frame_pose_at(&arm.model, arm.frame, &q0);
    let center = start.translation;
    let at = |phi: f64| {
        Target::fixed(
            center + Vector3::new(RADIUS * phi.cos(), RADIUS * phi.sin(), 0.0),
            start.rotation,
        )
    };
    let translation: Vec<usize> = case.rows.iter().copied().filter(|r| *r < 3).collect();
    let mut out = Vec::new();
    for method in Method::ALL {
        // From q₀ (target at the centre) out to the circle's start, then once round.
        let mut q = q0.clone();
        let mut path = Vec::with_capacity(SAMPLES + 1);
        let mut ok = true;
        for k in 1..=20 {
            let s = k as f64 / 20.0;
            let t = Target::fixed(center + Vector3::new(RADIUS * s, 0.0, 0.0), start.rotation);
            match arm.solve(&mut data, &q, &t, method, None) {
                Some(x) => q = x,
                None => ok = false,
            }
        }
        let at_start = q.clone();
        for k in 0..=SAMPLES {
            if !ok {
                break;
            }
            let phi = 2.0 * std::f64::consts::PI * k as f64 / SAMPLES as f64;
            match arm.solve(&mut data, &q, &at(phi), method, None) {
                Some(x) => {
                    q = x;
                    path.push((phi, q.clone()));
                }
                None => ok = false,
            }
        }
        let force_rmse_n = if ok && case.rows.contains(&0) && case.rows.contains(&1) {
            force_rmse(&arm, &mut data, at_start, &at, center, method)
        } else {
            None
        };
        let excess = path
            .iter()
            .flat_map(|(_, q)| {
                arm.model
                    .joints
                    .iter()
                    .zip(q.iter())
                    .map(|(j, x)| (j.limits.lower - x).max(x - j.limits.upper).max(0.0))
            })
            .fold(0.0, f64::max);
        let row =
            |task_rmse_m, task_peak_m, joint_rmse_rad, conflict_energy_j, limit_excess_rad| Row {
                family: case.family.clone(),
                n: case.n,
                task_dims: case.rows.len(),
                nullspace_dim: case.n - case.rows.len(),
                method: method.name(),
                kq_scale: case.kq_scale,
                pose: case.pose,
                task_rmse_m,
                task_peak_m,
                joint_rmse_rad,
                conflict_energy_j,
                force_rmse_n,
                limit_excess_rad,
            };
        if !ok {
            out.push(row(None, None, None, None, None));
            continue;
        }
        let (mut e2, mut peak, mut j2, mut energy) = (0.0, 0.0f64, 0.0, 0.0);
        let dt = PERIOD / SAMPLES as f64;
        for (k, (phi, q)) in path.iter().enumerate() {
            let x = rbd::frame_pose_at(&arm.model, arm.frame, q).translation;
            let e = at(*phi).position - x;
            let err2: f64 = translation.iter().map(|&r| e[r] * e[r]).sum();
            if k < SAMPLES {
                e2 += err2;
                j2 += (q - &q0).norm_squared();
                peak = peak.max(err2.sqrt());
                let mid = (q + &path[k + 1].1) * 0.5;
                let qd = (&path[k + 1].1 - q) / dt;
                let (_, js) = arm.jacobian(&mut data, &mid);
                let mass = rbd::crba(&arm.model, &mut data, &mid).clone();
                let mut tau_q = DVector::zeros(case.n);
                arm.joint.torque(&mid, &DVector::zeros(case.n), &mut tau_q);
                let tau2 = arm.joint_torque(method, &js, &tau_q);
                energy += conflict_power(&js, &mass, &tau2, &qd).abs() * dt;
            }
        }
        let s = SAMPLES as f64;
        out.push(row(
            Some((e2 / s).sqrt()),
            Some(peak),
            Some((j2 / s).sqrt()),
            Some(energy),
            Some(excess),
        ));
    }
    out
}

/// The forceful condition: from the free equilibrium at φ = 0 the constraint's stiffness ramps
/// up, then the target goes once round; RMSE of f_expected − f_n with f_expected the series
/// springs' (r₀ − r_c) k_x k_c / (k_x + k_c).
fn force_rmse(
    arm: &Arm,
    data: &mut rbd::Data,
    mut q: DVector<f64>,
    at: &dyn Fn(f64) -> Target,
    center: Vector3<f64>,
    method: Method,
) -> Option<f64> {
    let kx = arm.task.stiffness[0];
    let expected =
        (RADIUS - CONSTRAINT_RADIUS) * kx * CONSTRAINT_STIFFNESS / (kx + CONSTRAINT_STIFFNESS);
    for k in 1..=20 {
        let env = Constraint {
            center,
            k: CONSTRAINT_STIFFNESS * k as f64 / 20.0,
        };
        q = arm.solve(data, &q, &at(0.0), method, Some(env))?;
    }
    let env = Constraint {
        center,
        k: CONSTRAINT_STIFFNESS,
    };
    let mut e2 = 0.0;
    for k in 0..SAMPLES {
        let phi = 2.0 * std::f64::consts::PI * k as f64 / SAMPLES as f64;
        q = arm.solve(data, &q, &at(phi), method, Some(env))?;
        let p = rbd::frame_pose_at(&arm.model, arm.frame, &q).translation;
        let (_, f_n) = env.force(&p);
        e2 += (expected - f_n).powi(2);
    }
    Some((e2 / SAMPLES as f64).sqrt())
}

/// The cases: planar chains of `ns` joints with 1, 2 and 3 task dimensions, and the iiwa7 with
/// 6 … 1 task directions; `poses` rest poses each; the joint stiffness scaled by `kq_scales`.
pub fn cases(ns: &[usize], poses: usize, kq_scales: &[f64], iiwa: bool) -> Vec<Case> {
    let mut out = Vec::new();
    for &kq_scale in kq_scales {
        for pose in 0..poses {
            for &n in ns {
                for (d, rows) in [(1, vec![0]), (2, vec![0, 1]), (3, vec![0, 1, 5])] {
                    if n > d {
                        out.push(Case {
                            family: format!("planar, {d}D task"),
                            n,
                            rows,
                            pose,
                            kq_scale,
                        });
                    }
                }
            }
            if iiwa {
                for rows in [
                    vec![0, 1, 2, 3, 4, 5],
                    vec![0, 1, 2, 3, 4],
                    vec![0, 1, 2, 5],
                    vec![0, 1, 2],
                    vec![0, 1],
                    vec![0],
                ] {
                    out.push(Case {
                        family: "iiwa7".into(),
                        n: 7,
                        rows,
                        pose,
                        kq_scale,
                    });
                }
            }
        }
    }
    out
}

/// Every case in parallel; rows in case order.
pub fn run(cases: &[Case], seed: u64) -> Vec<Row> {
    cases
        .par_iter()
        .flat_map_iter(|c| run_case(c, seed))
        .collect()
}

/// The smallest nullspace dimension of a family from which on (for every larger one swept)
/// superposition's mean task RMSE over the poses stays below [`SMALL_M`] at a stiffness scale.
pub fn threshold_dimension(rows: &[Row], family: &str, kq_scale: f64) -> Option<usize> {
    threshold_dimension_by(rows, family, kq_scale, |r| r.task_rmse_m, SMALL_M)
}

/// The same for any measure and limit (e.g. the force RMSE against [`SMALL_N`]).
pub fn threshold_dimension_by(
    rows: &[Row],
    family: &str,
    kq_scale: f64,
    measure: fn(&Row) -> Option<f64>,
    limit: f64,
) -> Option<usize> {
    // The dimensions where the measure exists (a force needs a task in x and y).
    let mut dims: Vec<usize> = rows
        .iter()
        .filter(|r| r.family == family && r.kq_scale == kq_scale && measure(r).is_some())
        .map(|r| r.nullspace_dim)
        .collect();
    dims.sort();
    dims.dedup();
    let below = |d: usize| {
        mean(
            rows,
            family,
            kq_scale,
            d,
            Method::Superposition.name(),
            measure,
        )
        .is_some_and(|m| m < limit)
    };
    let mut answer = None;
    for &d in dims.iter().rev() {
        if below(d) {
            answer = Some(d);
        } else {
            break;
        }
    }
    answer
}

/// (mean, min, max) of a measure over the poses of a cell; `None` if any pose failed.
pub fn stats(
    rows: &[Row],
    family: &str,
    kq: f64,
    dim: usize,
    method: &str,
    f: impl Fn(&Row) -> Option<f64>,
) -> Option<(f64, f64, f64)> {
    let v: Option<Vec<f64>> = rows
        .iter()
        .filter(|r| {
            r.family == family && r.kq_scale == kq && r.nullspace_dim == dim && r.method == method
        })
        .map(&f)
        .collect();
    let v = v.filter(|v| !v.is_empty())?;
    let m = v.iter().sum::<f64>() / v.len() as f64;
    Some((
        m,
        v.iter().copied().fold(f64::INFINITY, f64::min),
        v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ))
}

fn mean(
    rows: &[Row],
    family: &str,
    kq: f64,
    dim: usize,
    method: &str,
    f: impl Fn(&Row) -> Option<f64>,
) -> Option<f64> {
    stats(rows, family, kq, dim, method, f).map(|s| s.0)
}
