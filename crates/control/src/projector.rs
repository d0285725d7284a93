//! Nullspace projection (3), (5), (16): N = I − Jᵀ(J#)ᵀ with J# = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹, for every
//! weighting matrix of Table I, with a damped inverse that fades in near singularities.

use nalgebra::{DMatrix, DVector};
use rbd::linalg::cholesky_in_place;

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
    mass_l: DMatrix<f64>,
    x: DMatrix<f64>,
    a: DMatrix<f64>,
    a_ok: bool,
    n: DMatrix<f64>,
    jt: DMatrix<f64>,
    m: usize,
    n_valid: bool,
    inv_sqrt: DVector<f64>,
    w: DVector<f64>,
    s: DVector<f64>,
    t: DVector<f64>,
    e: DVector<f64>,
    col: DVector<f64>,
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
            mass_l: DMatrix::zeros(n, n),
            x: DMatrix::zeros(n, max_rows),
            a: DMatrix::zeros(max_rows, max_rows),
            a_ok: true,
            n: DMatrix::identity(n, n),
            jt: DMatrix::zeros(max_rows, n),
            m: 0,
            n_valid: true,
            inv_sqrt: DVector::from_element(n, 1.0),
            w: DVector::zeros(n),
            s: DVector::zeros(max_rows),
            t: DVector::zeros(max_rows),
            e: DVector::zeros(n),
            col: DVector::zeros(n),
            status: ProjectorStatus {
                reciprocal_condition: 1.0,
                damping: 0.0,
            },
        })
    }

    /// The projector N of the last update, formed on demand column by column as N eᵢ (the
    /// control step itself only needs N τ).
    pub fn matrix(&mut self) -> &DMatrix<f64> {
        if !self.n_valid {
            let n = self.n.nrows();
            let mut e = std::mem::take(&mut self.e);
            let mut col = std::mem::take(&mut self.col);
            for i in 0..n {
                e.fill(0.0);
                e[i] = 1.0;
                self.project(&e, &mut col);
                self.n.set_column(i, &col);
            }
            self.e = e;
            self.col = col;
            self.n_valid = true;
        }
        &self.n
    }

    /// The status of the last update.
    pub fn status(&self) -> ProjectorStatus {
        self.status
    }

    /// Recomputes the projector for the task Jacobian given as the first `m` rows of `jt`
    /// (m × n in a buffer of at least `m` rows). `mass_cholesky` is the factor of M(q) (used for
    /// W = M); `kq`, `bq` the joint gains in use (for W = K_q, B_q).
    ///
    /// With W = L Lᵀ and X = L⁻¹ Jᵀ: A = J W⁻¹ Jᵀ = Xᵀ X, and N τ = τ − Jᵀ A⁻¹ Xᵀ L⁻¹ τ.
    pub fn update(
        &mut self,
        jt: &DMatrix<f64>,
        m: usize,
        mass_cholesky: &DMatrix<f64>,
        kq: &DVector<f64>,
        bq: &DVector<f64>,
    ) -> ProjectorStatus {
        let n = self.n.nrows();
        self.n_valid = false;
        self.m = m;
        if self.weighting == WeightingMatrix::Superposition {
            self.status = ProjectorStatus {
                reciprocal_condition: 1.0,
                damping: 0.0,
            };
            return self.status;
        }
        match &self.weighting {
            WeightingMatrix::JointDamping => {
                self.inv_sqrt.zip_apply(bq, |s, b| *s = 1.0 / b.sqrt())
            }
            WeightingMatrix::JointStiffness => {
                self.inv_sqrt.zip_apply(kq, |s, k| *s = 1.0 / k.sqrt())
            }
            _ => {}
        }
        if self.weighting == WeightingMatrix::MassMatrix {
            self.mass_l.copy_from(mass_cholesky);
        }
        let ld = self.x.nrows();
        for c in 0..m {
            for j in 0..n {
                self.jt[(c, j)] = jt[(c, j)];
            }
            let col = &mut self.x.as_mut_slice()[c * ld..c * ld + n];
            for (j, x) in col.iter_mut().enumerate() {
                *x = jt[(c, j)];
            }
            apply_l_inverse(
                &self.weighting,
                mass_cholesky,
                &self.w_chol,
                &self.inv_sqrt,
                col,
            );
        }
        let trace = self.factor_a(m, n, 0.0);
        let rho = self.reciprocal_condition(m, trace, 0.0);
        let rho0 = self.min_reciprocal_condition;
        let mut damping = 0.0;
        if rho < rho0 {
            damping = rho0 * trace.max(f64::MIN_POSITIVE) * (1.0 - rho / rho0).powi(2);
            self.factor_a(m, n, damping);
            self.reciprocal_condition(m, trace, damping);
        }
        self.status = ProjectorStatus {
            reciprocal_condition: rho,
            damping,
        };
        self.status
    }

    /// A = Xᵀ X + δ I, Cholesky-factored, then L_A⁻¹ in place (lower triangle of `a`).
    /// Returns tr(Xᵀ X); `a_ok` tells whether the factorisation succeeded.
    fn factor_a(&mut self, m: usize, n: usize, damping: f64) -> f64 {
        let ld = self.x.nrows();
        let x = self.x.as_slice();
        let mut trace = 0.0;
        for r in 0..m {
            let xr = &x[r * ld..r * ld + n];
            for c in 0..=r {
                let xc = &x[c * ld..c * ld + n];
                let s: f64 = xr.iter().zip(xc).map(|(a, b)| a * b).sum();
                self.a[(r, c)] = s;
            }
            trace += self.a[(r, r)];
            self.a[(r, r)] += damping;
        }
        for r in 0..m {
            for c in (r + 1)..m {
                self.a[(r, c)] = self.a[(c, r)];
            }
        }
        self.a_ok = cholesky_in_place(&mut self.a, m).is_ok();
        if self.a_ok {
            lower_inverse_in_place(&mut self.a, m);
        }
        trace
    }

    /// ρ = 1 / (tr A · tr A⁻¹), with tr A⁻¹ = ‖L_A⁻¹‖²_F; 0 if A is singular.
    fn reciprocal_condition(&self, m: usize, trace: f64, damping: f64) -> f64 {
        if !self.a_ok {
            return 0.0;
        }
        let mut trace_inv = 0.0;
        for c in 0..m {
            for r in c..m {
                trace_inv += self.a[(r, c)] * self.a[(r, c)];
            }
        }
        let rho = 1.0 / ((trace + m as f64 * damping) * trace_inv);
        if rho.is_finite() {
            rho
        } else {
            0.0
        }
    }

    /// N τ = τ − Jᵀ A⁻¹ Xᵀ L⁻¹ τ into `out`, without forming N.
    pub fn project(&mut self, tau: &DVector<f64>, out: &mut DVector<f64>) {
        out.copy_from(tau);
        // A + δI with δ > 0 fails to factor only when A = 0, i.e. J = 0: nothing to project out.
        if self.weighting == WeightingMatrix::Superposition || !self.a_ok {
            return;
        }
        let (n, m) = (tau.len(), self.m);
        self.w.copy_from(tau);
        apply_l_inverse(
            &self.weighting,
            &self.mass_l,
            &self.w_chol,
            &self.inv_sqrt,
            self.w.as_mut_slice(),
        );
        let ld = self.x.nrows();
        let x = self.x.as_slice();
        // s = Xᵀ w, then u = A⁻¹ s = W_Aᵀ (W_A s) with W_A = L_A⁻¹ lower triangular.
        for c in 0..m {
            self.s[c] = x[c * ld..c * ld + n]
                .iter()
                .zip(self.w.iter())
                .map(|(a, b)| a * b)
                .sum();
        }
        for r in 0..m {
            self.t[r] = (0..=r).map(|k| self.a[(r, k)] * self.s[k]).sum();
        }
        for r in 0..m {
            self.s[r] = (r..m).map(|k| self.a[(k, r)] * self.t[k]).sum();
        }
        for (j, o) in out.iter_mut().enumerate() {
            *o -= (0..m).map(|r| self.jt[(r, j)] * self.s[r]).sum::<f64>();
        }
    }
}

/// x ← L⁻¹ x for W = L Lᵀ: identity, a diagonal (1/√d given), or a Cholesky factor.
fn apply_l_inverse(
    weighting: &WeightingMatrix,
    mass_l: &DMatrix<f64>,
    w_l: &DMatrix<f64>,
    inv_sqrt: &DVector<f64>,
    x: &mut [f64],
) {
    match weighting {
        WeightingMatrix::Identity | WeightingMatrix::Superposition => {}
        WeightingMatrix::JointDamping | WeightingMatrix::JointStiffness => {
            x.iter_mut().zip(inv_sqrt.iter()).for_each(|(v, s)| *v *= s)
        }
        WeightingMatrix::MassMatrix => forward_substitute(mass_l, x),
        WeightingMatrix::Custom(_) => forward_substitute(w_l, x),
    }
}

/// x ← L⁻¹ x (L in the lower triangle of `l`, column-major).
fn forward_substitute(l: &DMatrix<f64>, x: &mut [f64]) {
    let n = x.len();
    let ld = l.nrows();
    let ls = l.as_slice();
    for j in 0..n {
        let col = &ls[j * ld..j * ld + n];
        let v = x[j] / col[j];
        x[j] = v;
        for i in (j + 1)..n {
            x[i] -= col[i] * v;
        }
    }
}

/// L ← L⁻¹ in place for the lower-triangular top-left `m × m` block (upper part untouched).
fn lower_inverse_in_place(a: &mut DMatrix<f64>, m: usize) {
    for j in 0..m {
        a[(j, j)] = 1.0 / a[(j, j)];
        for i in (j + 1)..m {
            let mut s = 0.0;
            for k in j..i {
                s -= a[(i, k)] * a[(k, j)];
            }
            a[(i, j)] = s / a[(i, i)];
        }
    }
}
