//! The sampled damping's guard. A damping D held between steps for a period T acts on the
//! velocity as v⁺ = (I − T M⁻¹ D) v, which diverges once T λ_max(M⁻¹ D) > 2. Gains sized or
//! tuned at one pose can pass that bound at another: a light joint turned into the task's
//! direction raises its mobility many times (a published arm's jaw, `bench/example_robot_data.sh`).
//! Each step estimates λ_max for the task's and the joint impedance's damping,
//! D = Jᵀ Bₓ J + B_q, and where T λ_max exceeds the bound scales both dampings by
//! bound / (T λ_max) for that step.

use nalgebra::{DMatrix, DVector, Vector6};
use rbd::Directions;

/// Power iterations from the last step's vector: the pose moves little in a period, so the
/// iteration carries on across steps.
const WARM_ITERATIONS: usize = 1;
/// Power iterations from scratch.
const COLD_ITERATIONS: usize = 40;

/// The guard's state: its bound and the running estimate of the dominant eigenvector of
/// S = L⁻¹ D L⁻ᵀ (M = L Lᵀ), which has the eigenvalues of M⁻¹ D. Allocates nothing per step.
#[derive(Clone, Debug)]
pub struct DampingGuard {
    /// The largest T λ_max(M⁻¹ D) allowed.
    pub bound: f64,
    u: DVector<f64>,
    x: DVector<f64>,
    y: DVector<f64>,
    /// 1/Lᵢᵢ: the substitutions' chains then multiply, and the divisions run side by side.
    inv_diag: DVector<f64>,
    warm: bool,
}

impl DampingGuard {
    /// The default bound (ours): half the divergence bound 2 of a held damper.
    pub const DEFAULT_BOUND: f64 = 1.0;

    /// A guard for `n` joints.
    pub fn new(n: usize, bound: f64) -> Self {
        Self {
            bound,
            u: DVector::zeros(n),
            x: DVector::zeros(n),
            y: DVector::zeros(n),
            inv_diag: DVector::zeros(n),
            warm: false,
        }
    }

    /// Starts the estimate afresh (after a jump in the pose).
    pub fn reset(&mut self) {
        self.warm = false;
    }

    /// λ_max(M⁻¹ D) [1/s], D = Jᵀ diag(b) J over the rows `dirs` of the 6 × n `jacobian` plus
    /// diag(`joint_damping`); `l` holds the Cholesky factor of M in its lower triangle. Power
    /// iteration on S: ‖S u‖ for the unit iterate u, which is at most λ_max and converges to it.
    pub fn rate(
        &mut self,
        l: &DMatrix<f64>,
        jacobian: &DMatrix<f64>,
        dirs: Directions,
        task_damping: &Vector6<f64>,
        joint_damping: &DVector<f64>,
    ) -> f64 {
        let n = self.u.len();
        let iterations = if self.warm {
            WARM_ITERATIONS
        } else {
            self.u.fill(1.0 / (n as f64).sqrt());
            COLD_ITERATIONS
        };
        // Column-major slices: L[(k, i)] = ls[i ld + k], J[(r, k)] = js[6 k + r].
        let (ld, ls, js) = (l.nrows(), l.as_slice(), jacobian.as_slice());
        let mut b = [0.0; 6];
        for r in dirs.rows() {
            b[r] = task_damping[r];
        }
        let (u, x, y, inv) = (
            self.u.as_mut_slice(),
            self.x.as_mut_slice(),
            self.y.as_mut_slice(),
            self.inv_diag.as_mut_slice(),
        );
        for (i, r) in inv.iter_mut().enumerate() {
            *r = 1.0 / ls[i * ld + i];
        }
        let mut lambda = 0.0;
        for _ in 0..iterations {
            // x = L⁻ᵀ u
            for i in (0..n).rev() {
                let col = &ls[i * ld..i * ld + n];
                let mut s = u[i];
                for k in i + 1..n {
                    s -= col[k] * x[k];
                }
                x[i] = s * inv[i];
            }
            // y = D x = Jᵀ (b ⊙ J x) + B_q x
            let mut f = [0.0; 6];
            for (k, c) in js.chunks_exact(6).take(n).enumerate() {
                for r in 0..6 {
                    f[r] += c[r] * x[k];
                }
            }
            for r in 0..6 {
                f[r] *= b[r];
            }
            for (j, c) in js.chunks_exact(6).take(n).enumerate() {
                let mut s = joint_damping[j] * x[j];
                for r in 0..6 {
                    s += c[r] * f[r];
                }
                y[j] = s;
            }
            // u ← L⁻¹ y, normalised
            let mut norm2 = 0.0;
            for i in 0..n {
                let mut s = y[i];
                for k in 0..i {
                    s -= ls[k * ld + i] * u[k];
                }
                u[i] = s * inv[i];
                norm2 += u[i] * u[i];
            }
            lambda = norm2.sqrt();
            if !(lambda.is_finite() && lambda > 0.0) {
                self.warm = false;
                return if lambda.is_finite() {
                    0.0
                } else {
                    f64::INFINITY
                };
            }
            let scale = 1.0 / lambda;
            for v in u.iter_mut() {
                *v *= scale;
            }
        }
        self.warm = true;
        lambda
    }

    /// The factor (≤ 1) for the dampings held for `period` [s] at rate λ_max = `rate`.
    pub fn scale(&self, period: f64, rate: f64) -> f64 {
        let held = period * rate;
        if held > self.bound {
            self.bound / held
        } else {
            1.0
        }
    }
}
