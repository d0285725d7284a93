//! A priority stack of three or more levels (eq. 6 generalised): each level a
//! task impedance or a joint impedance, each projected into the nullspace of those above it.
//! With [`WeightingMatrix::Superposition`] every projector is I and the stack is the plain
//! superposition (7) of any number of task and joint impedances.

use crate::controller::TargetSource;
use crate::impedance::{JointImpedance, TaskImpedance};
use crate::projector::{Projector, ProjectorStatus, WeightingError, WeightingMatrix};
use nalgebra::{DMatrix, DVector};
use rbd::{Data, Model, Reference};

/// One priority level.
#[derive(Clone, Debug)]
pub enum Level {
    /// A task impedance with its target.
    Task(TaskImpedance, TargetSource),
    /// A joint impedance; its Jacobian is I, so it leaves no nullspace below it.
    Joint(JointImpedance),
}

impl Level {
    fn rows(&self, n: usize) -> usize {
        match self {
            Level::Task(t, _) => t.directions.len(),
            Level::Joint(_) => n,
        }
    }
}

/// How lower levels are projected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StackMethod {
    /// τ = τ₁ + N₁(τ₂ + N₂(τ₃ + …)), Nᵢ the projector of level i alone.
    Successive,
    /// τ = τ₁ + Σᵢ N₁…ᵢ₋₁ τᵢ, N₁…ᵢ₋₁ the projector of the stacked Jacobian of levels 1 … i−1.
    Augmented,
}

/// The stack and its workspace.
#[derive(Clone, Debug)]
pub struct Stack {
    levels: Vec<Level>,
    method: StackMethod,
    projectors: Vec<Projector>,
    jt: DMatrix<f64>,
    tau: Vec<DVector<f64>>,
    acc: DVector<f64>,
    tmp: DVector<f64>,
    status: Vec<ProjectorStatus>,
    kq: DVector<f64>,
    bq: DVector<f64>,
}

impl Stack {
    /// A stack for an arm of `n` joints; every projector uses `weighting` (for W = B_q or K_q,
    /// the gains of the lowest joint level, or I if there is none).
    pub fn new(
        levels: Vec<Level>,
        method: StackMethod,
        weighting: WeightingMatrix,
        n: usize,
    ) -> Result<Self, WeightingError> {
        let max_rows: usize = levels.iter().map(|l| l.rows(n)).sum();
        let (kq, bq) = levels
            .iter()
            .rev()
            .find_map(|l| match l {
                Level::Joint(j) => Some((j.stiffness.clone(), j.damping.clone())),
                Level::Task(..) => None,
            })
            .unwrap_or_else(|| (DVector::from_element(n, 1.0), DVector::from_element(n, 1.0)));
        let projectors = (0..levels.len().saturating_sub(1))
            .map(|_| Projector::new(weighting.clone(), n, max_rows))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            tau: vec![DVector::zeros(n); levels.len()],
            status: vec![ProjectorStatus::default(); projectors.len()],
            levels,
            method,
            kq,
            bq,
            projectors,
            jt: DMatrix::zeros(max_rows, n),
            acc: DVector::zeros(n),
            tmp: DVector::zeros(n),
        })
    }

    /// Sets ρ₀ of every projector's damped fallback.
    pub fn set_min_reciprocal_condition(&mut self, rho0: f64) {
        for p in &mut self.projectors {
            p.min_reciprocal_condition = rho0;
        }
    }

    /// The levels, highest priority first.
    pub fn levels(&self) -> &[Level] {
        &self.levels
    }

    /// The projector above level i + 1 (after [`torque`](Self::torque)).
    pub fn projector(&mut self, i: usize) -> &DMatrix<f64> {
        self.projectors[i].matrix()
    }

    /// Each level's own torque τᵢ, before projection (after [`torque`](Self::torque)).
    pub fn level_torque(&self, i: usize) -> &DVector<f64> {
        &self.tau[i]
    }

    /// The projector statuses of the last call.
    pub fn status(&self) -> &[ProjectorStatus] {
        &self.status
    }

    /// The stack's torque at (q, q̇, t) into `out` (no gravity compensation).
    pub fn torque(
        &mut self,
        model: &Model,
        data: &mut Data,
        q: &DVector<f64>,
        qd: &DVector<f64>,
        t: f64,
        out: &mut DVector<f64>,
    ) {
        let n = model.nv();
        rbd::forward_kinematics(model, data, q);
        if self
            .projectors
            .iter()
            .any(|p| p.weighting == WeightingMatrix::MassMatrix)
        {
            rbd::crba_from_kinematics(model, data);
            // M of a model with mass is positive definite; a massless chain fails later, finitely.
            let _ = rbd::factor_mass_matrix(data);
        }
        let mut rows = 0;
        for (i, level) in self.levels.iter().enumerate() {
            // This level's torque and (stacked) Jacobian rows.
            let start = if self.method == StackMethod::Successive {
                0
            } else {
                rows
            };
            let m = match level {
                Level::Task(task, target) => {
                    let pose = rbd::frame_jacobian(model, data, task.frame, Reference::Base);
                    task.torque(&data.jacobian, &pose, qd, &target.at(t), &mut self.tau[i]);
                    for (k, r) in task.directions.rows().enumerate() {
                        for j in 0..n {
                            self.jt[(start + k, j)] = data.jacobian[(r, j)];
                        }
                    }
                    task.directions.len()
                }
                Level::Joint(joint) => {
                    joint.torque(q, qd, &mut self.tau[i]);
                    for k in 0..n {
                        for j in 0..n {
                            self.jt[(start + k, j)] = if k == j { 1.0 } else { 0.0 };
                        }
                    }
                    n
                }
            };
            rows = start + m;
            if i < self.projectors.len() {
                self.status[i] = self.projectors[i].update(
                    &self.jt,
                    rows,
                    &data.mass_cholesky,
                    &self.kq,
                    &self.bq,
                );
            }
        }
        let last = self.levels.len() - 1;
        match self.method {
            StackMethod::Successive => {
                self.acc.copy_from(&self.tau[last]);
                for i in (0..last).rev() {
                    self.projectors[i].project(&self.acc, &mut self.tmp);
                    self.acc.copy_from(&self.tau[i]);
                    self.acc += &self.tmp;
                }
            }
            StackMethod::Augmented => {
                self.acc.copy_from(&self.tau[0]);
                for i in 1..=last {
                    self.projectors[i - 1].project(&self.tau[i], &mut self.tmp);
                    self.acc += &self.tmp;
                }
            }
        }
        out.copy_from(&self.acc);
    }
}
