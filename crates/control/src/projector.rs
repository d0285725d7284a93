//! Nullspace projection (3), (5), (16): N = I − Jᵀ(J#)ᵀ with J# = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹, for every
//! weighting matrix (0, I, M, B, K or any SPD W), with a damped inverse that fades in near singularities.

use nalgebra::{DMatrix, DVector};
use rbd::linalg::{cholesky_in_place, forward_substitute, lower_inverse};

/// The weighting matrix W of the nullspace projector.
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
    /// Its symbol: 0, I, M, B, K, or W.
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
    /// The Cholesky factor of a custom W.
    w_chol: DMatrix<f64>,
    /// … and of M(q), as of the last update.
    mass_l: DMatrix<f64>,
    x: DMatrix<f64>,
    a: DMatrix<f64>,
    a_l_inv: DMatrix<f64>,
    a_ok: bool,
    n: DMatrix<f64>,
    jt: DMatrix<f64>,
    m: usize,
    n_valid: bool,
    inv_sqrt: DVector<f64>,
    w: DMatrix<f64>,
    s: DVector<f64>,
    t: DVector<f64>,
    u: DVector<f64>,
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
    Shape {
        /// The number of joints.
        n: usize,
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
    },
    /// Not symmetric.
    #[error("W is not symmetric: W[{i}][{j}] = {a} but W[{j}][{i}] = {b}")]
    NotSymmetric {
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// W[i][j].
        a: f64,
        /// W[j][i].
        b: f64,
    },
    /// Not positive definite.
    #[error("W is not positive definite (Cholesky pivot {index} is {pivot:e})")]
    NotPositiveDefinite {
        /// The row or entry.
        index: usize,
        /// The pivot's value.
        pivot: f64,
    },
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
            a_l_inv: DMatrix::zeros(max_rows, max_rows),
            u: DVector::zeros(max_rows),
            a_ok: true,
            n: DMatrix::identity(n, n),
            jt: DMatrix::zeros(max_rows, n),
            m: 0,
            n_valid: true,
            inv_sqrt: DVector::from_element(n, 1.0),
            w: DMatrix::zeros(n, 1),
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
        // Copy J (rows of a column-major buffer) into self.jt, and Jᵀ into the columns of X.
        let (ld_in, ld_jt, ld_x) = (jt.nrows(), self.jt.nrows(), self.x.nrows());
        let (src, dst, x) = (jt.as_slice(), self.jt.as_mut_slice(), self.x.as_mut_slice());
        for j in 0..n {
            dst[j * ld_jt..j * ld_jt + m].copy_from_slice(&src[j * ld_in..j * ld_in + m]);
            for c in 0..m {
                x[c * ld_x + j] = src[j * ld_in + c];
            }
        }
        if matches!(
            self.weighting,
            WeightingMatrix::JointDamping | WeightingMatrix::JointStiffness
        ) {
            for c in 0..m {
                let col = &mut x[c * ld_x..c * ld_x + n];
                col.iter_mut()
                    .zip(self.inv_sqrt.iter())
                    .for_each(|(v, s)| *v *= s);
            }
        }
        match &self.weighting {
            WeightingMatrix::MassMatrix => forward_substitute(mass_cholesky, n, &mut self.x, m),
            WeightingMatrix::Custom(_) => forward_substitute(&self.w_chol, n, &mut self.x, m),
            _ => {}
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

    /// A = Xᵀ X + δ I, Cholesky-factored in `a`, with the factor's inverse in `a_l_inv`
    /// (A⁻¹ = L⁻ᵀ L⁻¹, never formed). Returns tr(Xᵀ X);
    /// `a_ok` tells whether the factorisation succeeded.
    fn factor_a(&mut self, m: usize, n: usize, damping: f64) -> f64 {
        let (ld, lda) = (self.x.nrows(), self.a.nrows());
        let x = self.x.as_slice();
        let a = self.a.as_mut_slice();
        let mut trace = 0.0;
        for r in 0..m {
            let xr = &x[r * ld..r * ld + n];
            for c in 0..=r {
                let xc = &x[c * ld..c * ld + n];
                let s: f64 = xr.iter().zip(xc).map(|(p, q)| p * q).sum();
                a[c * lda + r] = s;
                a[r * lda + c] = s;
            }
            trace += a[r * lda + r];
            a[r * lda + r] += damping;
        }
        self.a_ok = cholesky_in_place(&mut self.a, m).is_ok();
        if self.a_ok {
            lower_inverse(&self.a, m, &mut self.a_l_inv);
        }
        trace
    }

    /// ρ = 1 / (tr A · tr A⁻¹); 0 if A is singular.
    fn reciprocal_condition(&self, m: usize, trace: f64, damping: f64) -> f64 {
        if !self.a_ok {
            return 0.0;
        }
        // tr A⁻¹ = tr(L⁻ᵀ L⁻¹) = ‖L⁻¹‖²_F, over its lower triangle.
        let (ld, w) = (self.a_l_inv.nrows(), self.a_l_inv.as_slice());
        let trace_inv: f64 = (0..m)
            .map(|c| w[c * ld + c..c * ld + m].iter().map(|x| x * x).sum::<f64>())
            .sum();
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
        self.w.column_mut(0).copy_from(tau);
        match &self.weighting {
            WeightingMatrix::JointDamping | WeightingMatrix::JointStiffness => {
                self.w.column_mut(0).component_mul_assign(&self.inv_sqrt)
            }
            WeightingMatrix::MassMatrix => forward_substitute(&self.mass_l, n, &mut self.w, 1),
            WeightingMatrix::Custom(_) => forward_substitute(&self.w_chol, n, &mut self.w, 1),
            _ => {}
        }
        let (ld, lda, ldj) = (self.x.nrows(), self.a_l_inv.nrows(), self.jt.nrows());
        let (x, w) = (self.x.as_slice(), &self.w.as_slice()[..n]);
        let (l_inv, jt) = (self.a_l_inv.as_slice(), self.jt.as_slice());
        let s = &mut self.s.as_mut_slice()[..m];
        let (t, u) = (
            &mut self.t.as_mut_slice()[..m],
            &mut self.u.as_mut_slice()[..m],
        );
        // s = Xᵀ w, then t = A⁻¹ s = L⁻ᵀ (L⁻¹ s) with L⁻¹ lower triangular (columns
        // contiguous), then N τ = τ − Jᵀ t.
        for (c, sc) in s.iter_mut().enumerate() {
            *sc = dot(&x[c * ld..c * ld + n], w);
        }
        u.fill(0.0);
        for (k, sk) in s.iter().enumerate() {
            for (ui, lik) in u[k..].iter_mut().zip(&l_inv[k * lda + k..k * lda + m]) {
                *ui += lik * sk;
            }
        }
        for (r, tr) in t.iter_mut().enumerate() {
            *tr = dot(&l_inv[r * lda + r..r * lda + m], &u[r..]);
        }
        for (j, o) in out.iter_mut().enumerate() {
            *o -= dot(&jt[j * ldj..j * ldj + m], t);
        }
    }
}

/// Σ aᵢ bᵢ, in order.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}
