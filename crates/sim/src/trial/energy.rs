//! The trial's energy account, booked per control period (`docs/energy-tanks.md`). The command
//! is held over a period, so the work each of its parts does on the arm from qₖ to qₖ₊₁ is
//! exactly τₖᵀ (qₖ₊₁ − qₖ); the springs' energies and the arm's are read at every step. Nothing
//! allocates after setup.

use control::{Controller, Target};
use nalgebra::DVector;
use serde::{Deserialize, Serialize};

/// What the energy did over a trial's kept periods [J] (within each motion; the first period
/// of a motion starts at its first step).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergyAccount {
    /// Σ τᵀ Δq of the whole command, on the true q.
    pub command_work_j: f64,
    /// Σ (Jᵀf)ᵀ Δq: Task 1's part.
    pub task_work_j: f64,
    /// Σ τ₂ᵀ Δq: the part below Task 1 as applied (projected, through the tank's valve).
    pub lower_work_j: f64,
    /// Σ ΔE of the plant: the arm's kinetic and gravity's energy (true model) and what the
    /// environment stores (a handle's mass and springs, a plane's or a spring's compression).
    pub plant_energy_change_j: f64,
    /// What else did work: ΔE − the command's work — the environment's and the joints'
    /// dissipation, the stops, the drive's lag and noise, and the integration error (only the
    /// last on the ideal plant in free space; never positive there with a passive environment).
    pub other_work_j: f64,
    /// Σ [V_x(xₖ₊₁, x₀,ₖ₊₁) − V_x(xₖ₊₁, x₀,ₖ)]: what the moving target put into Task 1's spring.
    pub trajectory_input_j: f64,
    /// Σ [(Jᵀf)ᵀ Δq + V_x(xₖ₊₁, x₀,ₖ) − V_x(xₖ, x₀,ₖ)]: what Task 1 gave the arm beyond its
    /// spring's release — minus its damper's dissipation, plus what holding the force for a
    /// period adds (a sampled spring is not passive).
    pub task_excess_j: f64,
    /// Σ [τ₂ᵀ Δq + V_q(qₖ₊₁) − V_q(qₖ)]: what the level below Task 1 gave beyond its joint
    /// spring's release. Superposition makes it minus the joint damper's dissipation;
    /// projection adds the conflict term, and where it is positive the level injected energy.
    pub lower_excess_j: f64,
    /// The largest rise of the running [`lower_excess_j`](Self::lower_excess_j): the most the
    /// level injected over any stretch of the trial.
    pub lower_excess_peak_j: f64,
    /// With a tank: Σ |Tₖ₊₁ − Tₖ + τ₂ᵀ Δqₘ + spilled| over the periods, Δqₘ on the q the
    /// controller measured: the tank's own balance, to rounding.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tank_residual_j: Option<f64>,
}

/// The account's running sums and the last step's values.
pub struct EnergyLedger {
    account: EnergyAccount,
    last: Last,
    booked: bool,
    lowest_excess: f64,
}

struct Last {
    motion: usize,
    q: DVector<f64>,
    qm: DVector<f64>,
    tau: DVector<f64>,
    tau_task: DVector<f64>,
    tau_lower: DVector<f64>,
    arm: f64,
    v_x: f64,
    v_q: f64,
    target: Target,
    tank: f64,
    spilled: f64,
}

impl EnergyLedger {
    /// A ledger for `controller`'s arm.
    pub fn new(controller: &Controller) -> Self {
        let n = controller.model().nv();
        let z = || DVector::zeros(n);
        Self {
            account: EnergyAccount {
                tank_residual_j: controller.tank.as_ref().map(|_| 0.0),
                ..EnergyAccount::default()
            },
            last: Last {
                motion: 0,
                q: z(),
                qm: z(),
                tau: z(),
                tau_task: z(),
                tau_lower: z(),
                arm: 0.0,
                v_x: 0.0,
                v_q: 0.0,
                target: controller.command().target,
                tank: 0.0,
                spilled: 0.0,
            },
            booked: false,
            lowest_excess: 0.0,
        }
    }

    /// Books the period that ended at this step (if `keep` and in the same motion), then
    /// remembers the step: the plant's energy `arm` ([`crate::Simulator::energy`]) and true q,
    /// the q the controller measured, and the controller after its step.
    pub fn add(
        &mut self,
        keep: bool,
        motion: usize,
        arm: f64,
        q: &DVector<f64>,
        qm: &DVector<f64>,
        controller: &Controller,
    ) {
        let cmd = controller.command();
        let v_x = controller.task.potential(&cmd.pose, &cmd.target);
        let v_q = controller.joint.potential(qm);
        let (tank, spilled) = controller
            .tank
            .as_ref()
            .map_or((0.0, 0.0), |t| (t.energy(), t.spilled()));
        let l = &mut self.last;
        if self.booked && keep && l.motion == motion {
            let a = &mut self.account;
            let (mut w, mut w_task, mut w_lower, mut w_lower_m) = (0.0, 0.0, 0.0, 0.0);
            for j in 0..q.len() {
                let dq = q[j] - l.q[j];
                w += l.tau[j] * dq;
                w_task += l.tau_task[j] * dq;
                w_lower += l.tau_lower[j] * dq;
                w_lower_m += l.tau_lower[j] * (qm[j] - l.qm[j]);
            }
            let held = controller.task.potential(&cmd.pose, &l.target);
            a.command_work_j += w;
            a.task_work_j += w_task;
            a.lower_work_j += w_lower;
            a.plant_energy_change_j += arm - l.arm;
            a.other_work_j += arm - l.arm - w;
            a.trajectory_input_j += v_x - held;
            a.task_excess_j += w_task + held - l.v_x;
            let excess = w_lower + v_q - l.v_q;
            a.lower_excess_j += excess;
            self.lowest_excess = self.lowest_excess.min(a.lower_excess_j);
            a.lower_excess_peak_j = a
                .lower_excess_peak_j
                .max(a.lower_excess_j - self.lowest_excess);
            if let Some(residual) = a.tank_residual_j.as_mut() {
                *residual += (tank - l.tank + w_lower_m + (spilled - l.spilled)).abs();
            }
        }
        self.booked = true;
        l.motion = motion;
        l.q.copy_from(q);
        l.qm.copy_from(qm);
        l.tau.copy_from(&cmd.tau);
        l.tau_task.copy_from(&cmd.tau_task);
        l.tau_lower.copy_from(&cmd.tau_joint_projected);
        (l.arm, l.v_x, l.v_q, l.target, l.tank, l.spilled) =
            (arm, v_x, v_q, cmd.target, tank, spilled);
    }

    /// The account so far.
    pub fn finish(&self) -> EnergyAccount {
        self.account.clone()
    }
}
