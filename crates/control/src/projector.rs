//! Nullspace projection (3), (5), (16): N = I − Jᵀ(J#)ᵀ with J# = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹, for every
//! weighting matrix of Table I, with a damped inverse that fades in near singularities.

use nalgebra::{DMatrix, DVector};
use rbd::linalg::{cholesky_in_place, cholesky_inverse_in_place, cholesky_solve_column};

/// The weighting matrix W of the nullspace projector (Table I).
#[derive(Clone, Debug, PartialEq)]
pub enum WeightingMatrix {
    /// W⁻¹ = 0: N = I, plain superposition (7).
    Superposition,
    /// W = I: least velocity norm (Moore–Penrose).
    Identity,
    /// W = M(q): least kinetic energy, dynamically consistent.
    MassMatrix,
    /// W = B_q: least energy dissipation (the joint damping in use).
    JointDamping,
    /// W = K_q: least potential energy (the joint stiffness in use).
    JointStiffness,
    /// Any symmetric positive definite W given by the user.
    Custom(DMatrix<f64>),
}

impl WeightingMatrix {
    /// The paper's symbol: 0, I, M, B, K, or W.
    pub fn symbol(&self) -> &'static str {
        match self {
            Self::Superposition => "0",
            Self::Identity => "I",
            Self::MassMatrix => "M",
            Self::JointDamping => "B",
            Self::JointStiffness => "K",
            Self::Custom(_) => "W",
        }
    }
}

/// How the projector was computed at the last update: never silent about damping.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct ProjectorStatus {
    /// ρ = 1 / (tr(A) tr(A⁻¹)) for A = J W⁻¹ Jᵀ: a lower bound on λ_min/λ_max (within a factor
    /// m²), 0 when A is singular. 1 for superposition.
    pub reciprocal_condition: f64,
    /// The damping δ added to A (0 when the exact projector was used).
    pub damping: f64,
}

impl ProjectorStatus {
    /// Whether the damped inverse was used.
    pub fn is_damped(&self) -> bool {
        self.damping > 0.0
    }
}

/// The nullspace projector N and its workspace, for tasks of up to `max_rows` rows.
///
/// Exact by default. When ρ falls below `min_reciprocal_condition` = ρ₀ (J loses rank, or W⁻¹
/// makes A badly conditioned), A is replaced by A + δ I with δ = ρ₀ tr(A) (1 − ρ/ρ₀)², which is
/// zero at ρ = ρ₀ with zero slope, so the torque changes smoothly as the arm nears the
/// singularity; [`ProjectorStatus`] reports ρ and δ at every update. Only there does the
/// projected torque leak into the task directions.
#[derive(Clone, Debug)]
pub struct Projector {
    /// The weighting matrix.
    pub weighting: WeightingMatrix,
    /// ρ₀, below which the damped inverse fades in.
    pub min_reciprocal_condition: f64,
    w_chol: DMatrix<f64>,
    y: DMatrix<f64>,
    a: DMatrix<f64>,
    z: DMatrix<f64>,
    n: DMatrix<f64>,
    status: ProjectorStatus,
}

/// Default ρ₀: the damped inverse fades in when cond(J W⁻¹ Jᵀ) exceeds about 10⁸.
pub const DEFAULT_MIN_RECIPROCAL_CONDITION: f64 = 1e-8;

/// A weighting matrix that is not symmetric positive definite.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WeightingError {
    /// Wrong size.
    #[error("W must be {n}×{n}, got {rows}×{cols}")]
    Shape { n: usize, rows: usize, cols: usize },
    /// Not symmetric.
    #[error("W is not symmetric: W[{i}][{j}] = {a} but W[{j}][{i}] = {b}")]
    NotSymmetric { i: usize, j: usize, a: f64, b: f64 },
    /// Not positive definite.
    #[error("W is not positive definite (Cholesky pivot {index} is {pivot:e})")]
    NotPositiveDefinite { index: usize, pivot: f64 },
}

impl Projector {
    /// A projector for an arm with `n` joints and tasks of at most `max_rows` rows.
    pub fn new(
        weighting: WeightingMatrix,
        n: usize,
        max_rows: usize,
    ) -> Result<Self, WeightingError> {
        let mut w_chol = DMatrix::zeros(n, n);
        if let WeightingMatrix::Custom(w) = &weighting {
            if w.shape() != (n, n) {
                return Err(WeightingError::Shape {
                    n,
                    rows: w.nrows(),
                    cols: w.ncols(),
                });
            }
            for i in 0..n {
                for j in 0..i {
                    let (a, b) = (w[(i, j)], w[(j, i)]);
                    if (a - b).abs() > 1e-12 * (a.abs() + b.abs()).max(1e-300) || !a.is_finite() {
                        return Err(WeightingError::NotSymmetric { i, j, a, b });
                    }
                }
            }
            w_chol.copy_from(w);
            cholesky_in_place(&mut w_chol, n).map_err(|e| WeightingError::NotPositiveDefinite {
                index: e.index,
                pivot: e.pivot,
            })?;
        }
        Ok(Self {
            weighting,
            min_reciprocal_condition: DEFAULT_MIN_RECIPROCAL_CONDITION,
            w_chol,
            y: DMatrix::zeros(n, max_rows),
            a: DMatrix::zeros(max_rows, max_rows),
            z: DMatrix::zeros(max_rows, n),
            n: DMatrix::identity(n, n),
            status: ProjectorStatus {
                reciprocal_condition: 1.0,
                damping: 0.0,
            },
        })
    }

    /// The projector N from the last update.
    pub fn matrix(&self) -> &DMatrix<f64> {
        &self.n
    }

    /// The status of the last update.
    pub fn status(&self) -> ProjectorStatus {
        self.status
    }

    /// Recomputes N for the task Jacobian given as the first `m` rows of `jt` (m × n in a
    /// buffer of at least `m` rows). `mass_cholesky` is the factor of M(q) (used for W = M);
    /// `kq`, `bq` the joint gains in use (for W = K_q, B_q).
    pub fn update(
        &mut self,
        jt: &DMatrix<f64>,
        m: usize,
        mass_cholesky: &DMatrix<f64>,
        kq: &DVector<f64>,
        bq: &DVector<f64>,
    ) -> ProjectorStatus {
        let n = self.n.nrows();
        if self.weighting == WeightingMatrix::Superposition {
            self.status = ProjectorStatus {
                reciprocal_condition: 1.0,
                damping: 0.0,
            };
            return self.status;
        }
        // Y = W⁻¹ Jᵀ (n × m)
        for c in 0..m {
            for j in 0..n {
                self.y[(j, c)] = jt[(c, j)];
            }
            match &self.weighting {
                WeightingMatrix::Identity | WeightingMatrix::Superposition => {}
                WeightingMatrix::JointDamping => (0..n).for_each(|j| self.y[(j, c)] /= bq[j]),
                WeightingMatrix::JointStiffness => (0..n).for_each(|j| self.y[(j, c)] /= kq[j]),
                WeightingMatrix::MassMatrix => {
                    cholesky_solve_column(mass_cholesky, n, &mut self.y, c)
                }
                WeightingMatrix::Custom(_) => {
                    cholesky_solve_column(&self.w_chol, n, &mut self.y, c)
                }
            }
        }
        // A = J Y (m × m), symmetric.
        let mut trace = 0.0;
        for r in 0..m {
            for c in 0..=r {
                let s: f64 = (0..n).map(|j| jt[(r, j)] * self.y[(j, c)]).sum();
                self.a[(r, c)] = s;
                self.a[(c, r)] = s;
            }
            trace += self.a[(r, r)];
        }
        let rho = self.invert_a(m, trace, 0.0);
        let rho0 = self.min_reciprocal_condition;
        let mut damping = 0.0;
        if rho < rho0 {
            damping = rho0 * trace.max(f64::MIN_POSITIVE) * (1.0 - rho / rho0).powi(2);
            // Rebuild A from J Y (the inverse overwrote it) and damp it.
            for r in 0..m {
                for c in 0..=r {
                    let s: f64 = (0..n).map(|j| jt[(r, j)] * self.y[(j, c)]).sum();
                    self.a[(r, c)] = s;
                    self.a[(c, r)] = s;
                }
            }
            self.invert_a(m, trace, damping);
        }
        // Z = A⁻¹ Yᵀ (m × n), N = I − Jᵀ Z.
        for r in 0..m {
            for j in 0..n {
                self.z[(r, j)] = (0..m).map(|k| self.a[(r, k)] * self.y[(j, k)]).sum();
            }
        }
        for i in 0..n {
            for j in 0..n {
                let s: f64 = (0..m).map(|r| jt[(r, i)] * self.z[(r, j)]).sum();
                self.n[(i, j)] = if i == j { 1.0 - s } else { -s };
            }
        }
        self.status = ProjectorStatus {
            reciprocal_condition: rho,
            damping,
        };
        self.status
    }

    /// Replaces the top-left m × m block of `a` (+ δ I) by its inverse; returns ρ (0 if singular).
    fn invert_a(&mut self, m: usize, trace: f64, damping: f64) -> f64 {
        for r in 0..m {
            self.a[(r, r)] += damping;
        }
        if cholesky_in_place(&mut self.a, m).is_err() {
            return 0.0;
        }
        cholesky_inverse_in_place(&mut self.a, m);
        let trace_inv: f64 = (0..m).map(|r| self.a[(r, r)]).sum();
        let rho = 1.0 / ((trace + m as f64 * damping) * trace_inv);
        if rho.is_finite() {
            rho
        } else {
            0.0
        }
    }

    /// N τ into `out`.
    pub fn project(&self, tau: &DVector<f64>, out: &mut DVector<f64>) {
        if self.weighting == WeightingMatrix::Superposition {
            out.copy_from(tau);
            return;
        }
        self.n.mul_to(tau, out);
    }
}
